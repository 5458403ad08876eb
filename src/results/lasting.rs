//! The rows of the section "gaits that last" (docs/MODEL.md §9) and the constants their `seed` and
//! `started_from` come from: each damped stable job is warm-started with one damper coefficient
//! of [`START_DAMPING_N_S_PER_M`] on every rod, and its replicates' seeds are [`SEED_STRIDE`]
//! apart.

use pelvic_core::analysis::robustness::Robustness;
use pelvic_core::model::Design;
use serde::{Deserialize, Serialize};

/// The damper coefficients c (N·s/m, the same on every rod) tried on each candidate start of a
/// damped stable job: 0 (the optimum as found) up to half the bound, where over-damping already
/// slows the slowest mode (docs/MODEL.md §9.1).
pub const START_DAMPING_N_S_PER_M: [f64; 7] = [0.0, 5.0, 10.0, 20.0, 30.0, 50.0, 100.0];

/// Seed offset between the replicates of a damped stable job: replicate r of case k uses
/// `seed + k + SEED_STRIDE·r`, so no two jobs of one study share a seed.
pub const SEED_STRIDE: u64 = 100;

/// One design of the section: its objective's variant and what its periodic gait does.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LastingRow {
    /// The paper case.
    pub case: String,
    /// `paper`, `periodic`, `stable` or `stable + dampers`.
    pub variant: String,
    /// Which run of the variant: 0 for the study's own seed, r ≥ 1 for the extra seeds of the
    /// damped job (`--stable-seeds`).
    #[serde(default)]
    pub replicate: usize,
    /// The optimizer's seed of the stable job (0 for the designs it starts from).
    #[serde(default)]
    pub seed: u64,
    /// Where the stable job started (`paper optimum, c = 10 N·s/m`; empty for the others).
    #[serde(default)]
    pub started_from: String,
    /// RMS error per angle over one cycle from the reference start, the paper's measure
    /// (degrees; `None` when that cycle fails).
    #[serde(default)]
    pub one_cycle_rms_deg: Option<[f64; 3]>,
    /// The design.
    pub design: Design,
    /// Support f_g as a fraction of the body weight.
    pub support_fraction_bw: f64,
    /// RMS error per angle over one cycle on the periodic gait (degrees); `None` without one.
    pub rms_on_gait_deg: Option<[f64; 3]>,
    /// Total mean power the dampers dissipate over one cycle on the periodic gait (W).
    pub damper_power_w: f64,
    /// The robustness check.
    pub robustness: Robustness,
    /// Evaluations of the stable-objective job (0 for the designs it starts from).
    pub evaluations: u64,
    /// Wall time of the job (s).
    pub wall_time_s: f64,
}
