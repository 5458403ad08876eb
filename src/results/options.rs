//! The study's settings ([`StudyOptions`]), kept in `study.json` beside what they produced.

use pelvic_core::case::Case;
use pelvic_core::quantity::{self, Named, RunValue};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

use crate::error::Result;

fn one() -> f64 {
    1.0
}

fn one_seed() -> usize {
    1
}

/// The study's search step by default, in case steps: 3 (21.6 ms at the default 7.2 ms; its
/// ladder 21.6 then 14.4 ms, `pelvic_core::optimize::job::search_ladder_s`). Measured on 580
/// designs around the snapshot's 20 stable optima (each free value moved by up to a quarter of
/// its box): every design the rule admits at 21.6 ms has the tier it has at 7.2 ms, the
/// objective within 3.3e-3 relative and ρ within 5e-4; at 4 steps (28.8 ms) tiers flip and the
/// objective moves by 1e-2 (docs/MODEL.md, "Search step").
pub const STUDY_SEARCH_STEPS: f64 = 3.0;

/// Evaluations per case at `--budget 1`.
pub const DEFAULT_EVALS_PER_CASE: u64 = 100_000;

/// Settings of the study.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyOptions {
    /// Output directory (created if missing).
    pub out_dir: PathBuf,
    /// Scales the evaluation budget of every case (1 = [`DEFAULT_EVALS_PER_CASE`]); > 0.
    pub budget: f64,
    /// Seed of the first case (each case adds its index).
    pub seed: u64,
    /// Also run every case with the periodic objective over `periodic_cycles` cycles.
    pub periodic: bool,
    /// Gait cycles of the periodic objective.
    pub periodic_cycles: usize,
    /// Run the section "gaits that last": every case with the stable objective, without and
    /// with dampers, and the robustness check of every optimum.
    pub stable: bool,
    /// The stable objective's margin on the Floquet radius.
    pub rho_max: f64,
    /// Scales the stable section's budget on top of `budget` (1 = 3 000 evaluations per job at
    /// `budget` 1, the default study's; the stable objective costs 20–30 cycles per evaluation).
    #[serde(default = "one")]
    pub stable_budget: f64,
    /// Seeds of the damped stable job per case (1 = the study's seed alone; more: the
    /// spread over seeds the report shows, the first seed's optimum being the case's).
    #[serde(default = "one_seed")]
    pub stable_seeds: usize,
    /// Gait cycles of the stability check (and of the `_<n>cycles` files and figures).
    pub stability_cycles: usize,
    /// Monte Carlo samples of the sensitivity analysis.
    pub monte_carlo_samples: usize,
    /// Subject, gait and integrator (SI units, see [`Case`]).
    pub case: Case,
    /// At the end, check each damped stable optimum on each subject of this set
    /// (`subjects.json`; about 10 s per optimum); `None`: not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub check_subjects: Option<pelvic_core::subjects::SubjectSet>,
    /// The stable jobs' orbit searches start at the last generation's best stable gait
    /// (`ObjectiveSpec::warm_start`; the default); `false`: at the reference. Absent from
    /// study.json when `false` (as in studies made before it was the default).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub warm_start: bool,
    /// The search step of every optimization of the study (s; `OptimizeJob::search_step_s`):
    /// the candidates it resolves run at it, each optimum is scored again at the case's step.
    /// By default [`STUDY_SEARCH_STEPS`] times the case's step; `None`: the case's step
    /// throughout. Absent from study.json when `None` (as in studies made before the default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search_step_s: Option<f64>,
}

impl StudyOptions {
    /// The study's default search step for `case` (s): [`STUDY_SEARCH_STEPS`] times its step,
    /// `None` when that lies outside the search step's admissible range (a case step above
    /// a third of its 0.1 s bound).
    pub fn default_search_step_s(case: &Case) -> Option<f64> {
        let h = STUDY_SEARCH_STEPS * case.max_step_s;
        quantity::check_admissible(Named::Run(RunValue::SearchStep), h)
            .is_ok()
            .then_some(h)
    }

    /// Check every setting against its admissible range, before any work or file: the case,
    /// the budget scale, the periodic and stability cycles, the Monte Carlo samples.
    pub fn validate(&self) -> Result<()> {
        self.case.validate()?;
        quantity::check_admissible(Named::Run(RunValue::Budget), self.budget)?;
        quantity::check_count(Named::Run(RunValue::Cycles), self.periodic_cycles as u64)?;
        quantity::check_admissible(Named::Run(RunValue::RhoMax), self.rho_max)?;
        quantity::check_admissible(Named::Run(RunValue::Budget), self.stable_budget)?;
        quantity::check_count(Named::Run(RunValue::StableSeeds), self.stable_seeds as u64)?;
        quantity::check_count(
            Named::Run(RunValue::StabilityCycles),
            self.stability_cycles as u64,
        )?;
        quantity::check_count(
            Named::Run(RunValue::MonteCarloSamples),
            self.monte_carlo_samples as u64,
        )?;
        if let Some(h) = self.search_step_s {
            // As every job checks it (its bounds, not below the case's step).
            pelvic_core::optimize::job::OptimizeJob {
                case: self.case.clone(),
                search_step_s: Some(h),
                ..Default::default()
            }
            .validate()?;
        }
        Ok(())
    }
}

impl Default for StudyOptions {
    fn default() -> Self {
        StudyOptions {
            out_dir: PathBuf::from("results"),
            budget: 1.0,
            seed: 1,
            periodic: false,
            periodic_cycles: 5,
            stable: true,
            rho_max: pelvic_core::optimize::objective::DEFAULT_RHO_MAX,
            stable_budget: 1.0,
            stable_seeds: 1,
            stability_cycles: 10,
            monte_carlo_samples: 300,
            search_step_s: Self::default_search_step_s(&Case::default()),
            case: Case::default(),
            check_subjects: None,
            warm_start: true,
        }
    }
}
