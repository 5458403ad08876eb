//! `pelvic-assist stability --subjects fukuchi`: one device, many patients. The robustness check
//! of one design (docs/MODEL.md §9.3) on each of the 8 Fukuchi subjects' own gait reference,
//! body mass, height, treadmill speed and stride time, the support kept at the same fraction of
//! each subject's body weight (`pelvic_core::analysis::subjects`, which also says what "stable"
//! is); one line per subject, then how many subjects the design stays stable for.

use std::path::Path;

use pelvic_core::analysis::robustness::RobustnessSpec;
pub use pelvic_core::analysis::subjects::SubjectsReport;
use pelvic_core::analysis::subjects::{self, SubjectCheck};
use pelvic_core::case::Case;
use pelvic_core::model::Design;

use crate::error::Result;
use crate::files::{result_json, write_text};

/// Which subject list `--subjects` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum SubjectSet {
    /// The 8 Fukuchi 2018 subjects whose curves make the embedded gait reference.
    Fukuchi,
}

impl SubjectSet {
    /// The core's set of the same name.
    pub(crate) fn core(self) -> pelvic_core::subjects::SubjectSet {
        match self {
            SubjectSet::Fukuchi => pelvic_core::subjects::SubjectSet::Fukuchi,
        }
    }
}

/// One subject's line.
fn say_row(row: &SubjectCheck) {
    let r = &row.robustness;
    let rho = row
        .rho()
        .map_or("no periodic gait found".into(), |v| format!("ρ {v:.3}"));
    let rms = r.long_run_last_rms_deg.map_or("–".into(), |v| {
        format!("{:.2} / {:.2} / {:.2}°", v[0], v[1], v[2])
    });
    say!(
        "  {}: {:.1} kg, stride {:.3} s: {rho}, basin {}/{}, {}/{} cycles, RMS of the last ψ/θ/φ {rms}{}",
        row.subject,
        row.mass_kg,
        row.stride_time_s,
        r.returned,
        r.starts.len(),
        r.long_run_cycles_completed,
        r.long_run_cycles,
        if row.stable { "; stable" } else { "; NOT stable" }
    );
}

/// Check `design` at pelvic `ability` on each subject of `set` over the base `case` (its
/// integrator and options; the subject settings are the subject's own) with the check's
/// settings `spec`; print one line per subject and the count, and write the report to `out` if
/// given.
pub(super) fn check_subjects(
    set: SubjectSet,
    design: &Design,
    ability: f64,
    case: &Case,
    spec: &RobustnessSpec,
    out: Option<&Path>,
) -> Result<SubjectsReport> {
    let base_bw_n = case.context(false)?.model.body_weight_n();
    let n = set.core().subjects()?.len();
    say!(
        "one device on {n} subjects' own gait, mass, height and stride time (support {:.1} % of each one's body weight)",
        100.0 * design.f_g_n / base_bw_n
    );
    let report = subjects::check(set.core(), case, design, ability, spec, &mut say_row)?;
    say!(
        "stable (ρ < 1, every perturbed start back, every cycle held) for {} of {} subjects",
        report.stable_count,
        report.subjects.len()
    );
    if let Some(path) = out {
        write_text(path, &result_json(path, &report)?)?;
        say!("wrote {}", path.display());
    }
    Ok(report)
}

/// `stability --subjects SET --study DIR`: every damped stable optimum of the study in `dir` on
/// each subject (the study's `subjects.json` and report written again).
pub(super) fn check_study(dir: Option<&Path>, set: Option<SubjectSet>) -> Result<()> {
    // clap requires both (`--study` needs `--subjects`, `--design` is required without it).
    let (Some(dir), Some(set)) = (dir, set) else {
        return Err(crate::error::Error::Usage(
            "give --design, or --study DIR with --subjects SET".into(),
        ));
    };
    let (s, rewritten) =
        crate::study::subjects::add_to_study(dir, set.core(), &mut |line| say!("{line}"))?;
    let all = s
        .designs
        .iter()
        .filter(|d| d.check.stable_count == d.check.rows.len())
        .count();
    say!(
        "{} of {} damped optima stable on every subject; wrote {}, {}{}",
        all,
        s.designs.len(),
        dir.join(crate::results::SUBJECTS_FILE).display(),
        dir.join(crate::study::subjects::SUBJECTS_MARKDOWN)
            .display(),
        if rewritten {
            format!(" and {}", dir.join("report.md").display())
        } else {
            " (no study.json: report.md not rewritten)".into()
        }
    );
    Ok(())
}
