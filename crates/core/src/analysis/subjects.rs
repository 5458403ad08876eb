//! One device, many patients: the robustness check of one design ([`robustness::check`],
//! docs/MODEL.md §9.3) on each subject of a set's own gait reference, body mass, height,
//! treadmill speed and stride time ([`crate::subjects`]), the support kept at the same fraction
//! of each subject's body weight (the treadmill's harness is set per patient in % BW; the rods,
//! masses, springs and dampers are the one device). Per subject: ρ of the periodic gait, the
//! basin (perturbed starts back), cycles held of the long run from the reference start and the
//! RMS of its last cycle; then how many subjects the design stays stable for, the worst ρ and the
//! worst RMS. Subjects run one after the other, each check parallel inside (rayon): the results
//! do not depend on the thread count.

use crate::analysis::robustness::{self, Robustness, RobustnessSpec};
use crate::case::Case;
use crate::model::{Design, ModelError};
use crate::subjects::SubjectSet;
use serde::{Deserialize, Serialize};

/// The check's settings for a sweep's jobs and a study's optima: docs/MODEL.md §9.3's, without
/// the Table 3 tolerance share (not part of "stable"; it would double the cost).
pub fn light_spec() -> RobustnessSpec {
    RobustnessSpec {
        tolerance_samples: 0,
        ..RobustnessSpec::default()
    }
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

impl SubjectCheck {
    /// ρ of the subject's periodic gait (`None`: no gait found).
    pub fn rho(&self) -> Option<f64> {
        self.robustness.gait.as_ref().map(|g| g.spectral_radius)
    }

    /// The worst angle's RMS of the long run's last cycle (degrees; `None`: no cycle held).
    pub fn worst_rms_deg(&self) -> Option<f64> {
        self.robustness
            .long_run_last_rms_deg
            .map(|v| v.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    }
}

/// Whether a robustness report says "stable": a periodic gait with ρ < 1, every perturbed
/// start back, every cycle of the long run completed.
pub fn is_stable(r: &Robustness) -> bool {
    r.gait.as_ref().is_some_and(|g| g.spectral_radius < 1.0)
        && r.returned == r.starts.len()
        && r.long_run_cycles_completed == r.long_run_cycles
}

/// The check of one design on every subject of a set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SubjectsReport {
    /// Pelvic ability a ∈ [0, 1].
    pub ability: f64,
    /// The design's support as a fraction of the base case's body weight (1).
    pub support_fraction_bw: f64,
    /// One row per subject, in the set's order.
    pub subjects: Vec<SubjectCheck>,
    /// Subjects for which the design is stable.
    pub stable_count: usize,
}

impl SubjectsReport {
    /// The largest ρ over the subjects; `None` when a subject has no periodic gait (then no
    /// radius bounds them all) or there are no subjects.
    pub fn worst_rho(&self) -> Option<f64> {
        let rhos: Option<Vec<f64>> = self.subjects.iter().map(SubjectCheck::rho).collect();
        rhos.and_then(|v| v.into_iter().reduce(f64::max))
    }

    /// The largest worst-angle RMS of the last cycle over the subjects (degrees); `None` when a
    /// subject held no cycle or there are no subjects.
    pub fn worst_rms_deg(&self) -> Option<f64> {
        let rms: Option<Vec<f64>> = self
            .subjects
            .iter()
            .map(SubjectCheck::worst_rms_deg)
            .collect();
        rms.and_then(|v| v.into_iter().reduce(f64::max))
    }

    /// Subjects without a periodic gait.
    pub fn without_gait(&self) -> usize {
        self.subjects.iter().filter(|s| s.rho().is_none()).count()
    }
}

/// One subject's row of a [`SubjectsSummary`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SubjectRow {
    /// `fukuchi_S07`, …
    pub subject: String,
    /// ρ of the subject's periodic gait (`None`: no gait found).
    pub spectral_radius: Option<f64>,
    /// Perturbed starts back, of `starts`.
    pub returned: usize,
    /// Perturbed starts.
    pub starts: usize,
    /// Cycles held of the long run, of `cycles`.
    pub cycles_completed: usize,
    /// Cycles of the long run.
    pub cycles: usize,
    /// RMS of the long run's last cycle, ψ, θ, φ (degrees; `None`: no cycle held).
    pub last_rms_deg: Option<[f64; 3]>,
    /// Stable ([`is_stable`]).
    pub stable: bool,
}

/// The check of one design on a set, without the runs' details: what a sweep's result and a
/// study's `subjects.json` keep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubjectsSummary {
    /// The set checked.
    pub set: SubjectSet,
    /// Subjects for which the design is stable, of `rows.len()`.
    pub stable_count: usize,
    /// The largest ρ over the subjects (`None`: a subject without a periodic gait).
    pub worst_rho: Option<f64>,
    /// The largest worst-angle RMS of the last cycle over the subjects (degrees; `None`: a
    /// subject held no cycle).
    pub worst_rms_deg: Option<f64>,
    /// One row per subject, in the set's order.
    pub rows: Vec<SubjectRow>,
}

impl SubjectsReport {
    /// The report without the runs' details.
    pub fn summary(&self, set: SubjectSet) -> SubjectsSummary {
        SubjectsSummary {
            set,
            stable_count: self.stable_count,
            worst_rho: self.worst_rho(),
            worst_rms_deg: self.worst_rms_deg(),
            rows: self
                .subjects
                .iter()
                .map(|s| SubjectRow {
                    subject: s.subject.clone(),
                    spectral_radius: s.rho(),
                    returned: s.robustness.returned,
                    starts: s.robustness.starts.len(),
                    cycles_completed: s.robustness.long_run_cycles_completed,
                    cycles: s.robustness.long_run_cycles,
                    last_rms_deg: s.robustness.long_run_last_rms_deg,
                    stable: s.stable,
                })
                .collect(),
        }
    }
}

/// The support (N) of `design` on a subject of body weight `subject_bw_n`: the design's
/// fraction of `base_bw_n`, the base case's body weight.
pub fn subject_support_n(design: &Design, base_bw_n: f64, subject_bw_n: f64) -> f64 {
    design.f_g_n / base_bw_n * subject_bw_n
}

/// Check `design` at pelvic `ability` on each subject of `set` over the base `case` (its
/// integrator and options; the subject settings are the subject's own), with the check's
/// settings `spec`; `each` sees each subject's row as it is done.
pub fn check(
    set: SubjectSet,
    case: &Case,
    design: &Design,
    ability: f64,
    spec: &RobustnessSpec,
    each: &mut dyn FnMut(&SubjectCheck),
) -> Result<SubjectsReport, ModelError> {
    let base_bw_n = case.context(false)?.model.body_weight_n();
    let mut rows = Vec::new();
    for s in &set.subjects()? {
        let c = s.case(case)?;
        let bw_n = c.context(false)?.model.body_weight_n();
        let mut d = design.clone();
        d.f_g_n = subject_support_n(design, base_bw_n, bw_n);
        let r = robustness::check(&c, &d, ability, spec)?;
        let row = SubjectCheck {
            subject: s.label.clone(),
            mass_kg: s.mass_kg,
            stride_time_s: s.stride_time_s,
            support_n: d.f_g_n,
            stable: is_stable(&r),
            robustness: r,
        };
        each(&row);
        rows.push(row);
    }
    Ok(SubjectsReport {
        ability,
        support_fraction_bw: design.f_g_n / base_bw_n,
        stable_count: rows.iter().filter(|r| r.stable).count(),
        subjects: rows,
    })
}
