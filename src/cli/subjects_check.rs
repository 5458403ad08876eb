//! `pelvic-assist stability --subjects fukuchi`: one device, many patients. The robustness check
//! of one design (docs/MODEL.md §9.3) on each of the 8 Fukuchi subjects' own gait reference,
//! body mass, height, treadmill speed and stride time (`sweep::fukuchi`), the support kept at the
//! same fraction of each subject's body weight (the treadmill's harness is set per patient in %
//! BW; the rods, masses, springs and dampers are the one device). Per subject: ρ of the periodic
//! gait, the basin (perturbed starts back), cycles held of the long run from the reference start
//! and the RMS of its last cycle; then how many subjects the design stays stable for.

use std::path::Path;

use pelvic_core::analysis::robustness::{self, Robustness, RobustnessSpec};
use pelvic_core::case::Case;
use pelvic_core::model::Design;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::files::{result_json, write_text};
use crate::sweep::fukuchi;

/// Which subject list `--subjects` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum SubjectSet {
    /// The 8 Fukuchi 2018 subjects whose curves make the embedded gait reference.
    Fukuchi,
}

/// One subject's check of the design.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SubjectCheck {
    /// `fukuchi_S07`, …
    pub subject: String,
    /// Body mass (kg).
    pub mass_kg: f64,
    /// Stride time (s).
    pub stride_time_s: f64,
    /// The support applied (N): the design's fraction of body weight times this subject's.
    pub support_n: f64,
    /// The whole robustness report on this subject's case.
    pub robustness: Robustness,
    /// Stable with margin: a periodic gait with ρ < 1, every perturbed start back, every cycle
    /// of the long run completed.
    pub stable: bool,
}

/// The check of one design on every subject of the list.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SubjectsReport {
    /// Pelvic ability a ∈ [0, 1].
    pub ability: f64,
    /// The design's support as a fraction of the base case's body weight (1).
    pub support_fraction_bw: f64,
    /// One row per subject, in the list's order.
    pub subjects: Vec<SubjectCheck>,
    /// Subjects for which the design is stable.
    pub stable_count: usize,
}

/// `case` with one subject's own settings (the subject's values win, as in a sweep).
fn subject_case(base: &Case, s: &fukuchi::FukuchiSubject) -> Result<Case> {
    let serde_json::Value::Object(mut m) =
        serde_json::to_value(base).map_err(Error::json("case"))?
    else {
        return Err(Error::json("case")(
            <serde_json::Error as serde::ser::Error>::custom("a case is not a JSON object"),
        ));
    };
    m.extend(s.case_overrides());
    let text = serde_json::Value::Object(m).to_string();
    pelvic_core::json::from_str_strict::<Case>(&text).map_err(Error::strict_json(format!(
        "the case of subject {}",
        s.label
    )))
}

/// Check `design` at pelvic `ability` on each subject of the list over the base `case` (its
/// integrator and options; the subject settings are the subject's own); print one line per
/// subject and the count, and write the report to `out` if given.
pub(super) fn check_subjects(
    design: &Design,
    ability: f64,
    case: &Case,
    out: Option<&Path>,
) -> Result<SubjectsReport> {
    let base_bw_n = case.context(false)?.model.body_weight_n();
    let fraction = design.f_g_n / base_bw_n;
    let subjects = fukuchi::subjects()?;
    say!(
        "one device on {} subjects' own gait, mass, height and stride time (support {:.1} % of each one's body weight)",
        subjects.len(),
        100.0 * fraction
    );
    let mut rows = Vec::with_capacity(subjects.len());
    for s in &subjects {
        let c = subject_case(case, s)?;
        let bw_n = c.context(false)?.model.body_weight_n();
        let mut d = design.clone();
        d.f_g_n = fraction * bw_n;
        let r = robustness::check(&c, &d, ability, &RobustnessSpec::default())?;
        let stable = r.gait.as_ref().is_some_and(|g| g.spectral_radius < 1.0)
            && r.returned == r.starts.len()
            && r.long_run_cycles_completed == r.long_run_cycles;
        let rho = r
            .gait
            .as_ref()
            .map_or("no periodic gait found".into(), |g| {
                format!("ρ {:.3}", g.spectral_radius)
            });
        let rms = r.long_run_last_rms_deg.map_or("–".into(), |v| {
            format!("{:.2} / {:.2} / {:.2}°", v[0], v[1], v[2])
        });
        say!(
            "  {}: {:.1} kg, stride {:.3} s: {rho}, basin {}/{}, {}/{} cycles, RMS of the last ψ/θ/φ {rms}{}",
            s.label,
            s.mass_kg,
            s.stride_time_s,
            r.returned,
            r.starts.len(),
            r.long_run_cycles_completed,
            r.long_run_cycles,
            if stable { "; stable" } else { "; NOT stable" }
        );
        rows.push(SubjectCheck {
            subject: s.label.clone(),
            mass_kg: s.mass_kg,
            stride_time_s: s.stride_time_s,
            support_n: d.f_g_n,
            robustness: r,
            stable,
        });
    }
    let stable_count = rows.iter().filter(|r| r.stable).count();
    say!(
        "stable (ρ < 1, every perturbed start back, every cycle held) for {stable_count} of {} subjects",
        rows.len()
    );
    let report = SubjectsReport {
        ability,
        support_fraction_bw: fraction,
        subjects: rows,
        stable_count,
    };
    if let Some(path) = out {
        write_text(path, &result_json(path, &report)?)?;
        say!("wrote {}", path.display());
    }
    Ok(report)
}
