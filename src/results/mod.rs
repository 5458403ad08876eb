//! What the study finds, as data: the options it ran with, the paper's cases, and every result
//! type `study.json` holds ([`StudyResult`] and its parts), with the constants their fields'
//! meaning depends on. The study ([`crate::study`]) computes these and writes them; the report
//! ([`crate::report`]) reads them; neither imports the other's code through this module.
//!
//! What it may import: `pelvic_core`, serde and [`crate::error`] (the options' check); never
//! [`crate::study`], [`crate::report`] or [`crate::cli`]. Moving a type here changes no JSON:
//! field names, order and serde attributes are those `study.json` files were written with.

use pelvic_core::optimize::job::OptimizeResult;
use serde::{Deserialize, Serialize};

mod analyses;
mod cases;
mod lasting;
mod options;
mod subjects;
mod validation;

pub use analyses::{MonteCarlo, OptimizeResultLite, SensitivityRow};
pub use cases::{paper_cases, PaperCase};
pub use lasting::{LastingRow, SEED_STRIDE, START_DAMPING_N_S_PER_M};
pub use options::{StudyOptions, DEFAULT_EVALS_PER_CASE, STUDY_SEARCH_STEPS};
pub use pelvic_core::analysis::tolerance::{SUPPORT_TOLERANCE, TABLE3_TOLERANCE};
pub use subjects::{DesignSubjects, StudySubjects, SUBJECTS_FILE};
pub use validation::{GrfValidation, GrfWindow};

/// Everything the study found.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyResult {
    /// Options used.
    pub options: StudyOptions,
    /// Per case (paper objective), and with the periodic objective when asked.
    pub cases: Vec<(PaperCase, OptimizeResult)>,
    /// The periodic-objective optima (same order), when asked.
    pub periodic_cases: Vec<(PaperCase, OptimizeResult)>,
    /// The section "gaits that last": per case, its paper (and periodic) optimum and the
    /// stable-objective optima without and with dampers, each with its robustness check.
    #[serde(default)]
    pub lasting: Vec<LastingRow>,
    /// The stable-objective optima of that section, without and with dampers (every seed), in
    /// the order they ran: each with the same files and report tables as the paper's optima.
    #[serde(default)]
    pub stable_cases: Vec<(PaperCase, OptimizeResult)>,
    /// The paper's Table 2 design in our model at ability 0: one cycle's statistics, stability
    /// and springs (`None` when the study was interrupted before it).
    pub table2: Option<OptimizeResultLite>,
    /// Sensitivity of the 0 % optimum to rod 1's tolerances (`None` when interrupted before).
    pub sensitivity: Option<Vec<SensitivityRow>>,
    /// Monte Carlo over every design value (`None` when interrupted before).
    pub monte_carlo: Option<MonteCarlo>,
    /// What Ctrl-C left undone: the parts not run, in order (`None`: the study ran whole).
    pub interrupted: Option<Vec<String>>,
    /// The model's stance ground reaction against the trial's measured one (a trial with
    /// force data only).
    #[serde(default)]
    pub grf_validation: Option<GrfValidation>,
    /// Total wall time (s).
    pub wall_time_s: f64,
}
