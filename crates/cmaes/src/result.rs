//! What the optimizer reports: why it stopped ([`Termination`]), each run ([`RunSummary`],
//! [`Regime`]), the outcome ([`CmaesResult`]) and the per-generation [`Progress`].

use serde::{Deserialize, Serialize};

/// Why a run, or the whole optimization, stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Termination {
    /// A value `≤ target_f` was found (ends the optimization).
    TargetReached,
    /// The evaluation budget `max_evals` is spent (ends the optimization).
    MaxEvals,
    /// The progress callback returned `Break`, or [`Cmaes::stop`](crate::Cmaes::stop) was
    /// called (ends the optimization).
    UserStop,
    /// A BIPOP small-population run spent its budget share (half the evaluations used in
    /// the large regime so far).
    RunBudget,
    /// Range of recent best values and of the current generation below `tol_fun`.
    TolFun,
    /// Range of recent best values below `tol_fun_hist`.
    TolFunHist,
    /// Search distribution and `p_c` smaller than `tol_x` in every coordinate.
    TolX,
    /// Step size grew beyond `tol_up_x` times its initial value.
    TolUpX,
    /// No improvement of the median of the best and of the median values over a window of
    /// generations (tutorial appendix B.3, "Stagnation").
    Stagnation,
    /// Condition number of `C` above `tol_condition`.
    ConditionCov,
    /// Adding 0.1 standard deviation along a principal axis does not change the mean.
    NoEffectAxis,
    /// Adding 0.2 standard deviation in some coordinate does not change the mean.
    NoEffectCoord,
    /// The covariance matrix or the step size became non-finite, or its eigensolver failed.
    NumericalError,
}

impl Termination {
    /// Every reason, in declaration order.
    pub const ALL: [Termination; 13] = [
        Self::TargetReached,
        Self::MaxEvals,
        Self::UserStop,
        Self::RunBudget,
        Self::TolFun,
        Self::TolFunHist,
        Self::TolX,
        Self::TolUpX,
        Self::Stagnation,
        Self::ConditionCov,
        Self::NoEffectAxis,
        Self::NoEffectCoord,
        Self::NumericalError,
    ];

    /// A stable snake_case word for files and reports (`max_evals`, `user_stop`, …), which does
    /// not change when the enum's Rust spelling does.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::TargetReached => "target_reached",
            Self::MaxEvals => "max_evals",
            Self::UserStop => "user_stop",
            Self::RunBudget => "run_budget",
            Self::TolFun => "tol_fun",
            Self::TolFunHist => "tol_fun_hist",
            Self::TolX => "tol_x",
            Self::TolUpX => "tol_up_x",
            Self::Stagnation => "stagnation",
            Self::ConditionCov => "condition_cov",
            Self::NoEffectAxis => "no_effect_axis",
            Self::NoEffectCoord => "no_effect_coord",
            Self::NumericalError => "numerical_error",
        }
    }

    /// Whether this reason ends the whole optimization (as opposed to one run, which a
    /// restart strategy may follow with another).
    pub fn is_final(self) -> bool {
        matches!(self, Self::TargetReached | Self::MaxEvals | Self::UserStop)
    }
}

/// Which restart regime a run belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Regime {
    /// The first run, with the configured population and step size.
    Initial,
    /// An IPOP run (increasing population), also BIPOP's large regime.
    Large,
    /// A BIPOP small-population run.
    Small,
}

/// Summary of one run (the first run or one restart).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// Index of the run: 0 for the first run, `k` for the `k`-th restart.
    pub restart: usize,
    /// Restart regime of the run.
    pub regime: Regime,
    /// Population size λ.
    pub population_size: usize,
    /// Initial step size, as a fraction of the box width.
    pub initial_sigma: f64,
    /// Generations of this run (a truncated last generation included).
    pub generations: u64,
    /// Objective evaluations of this run.
    pub evaluations: u64,
    /// Best value found in this run (`+∞` if none).
    pub best_f: f64,
    /// Why the run ended; `None` while it is still going.
    pub termination: Option<Termination>,
}

/// Outcome of an optimization.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CmaesResult {
    /// Best evaluated point, in user coordinates (always inside the box). If nothing was
    /// evaluated yet, the initial mean.
    pub best_x: Vec<f64>,
    /// Its objective value (NaN is reported as `+∞`); `+∞` if nothing was evaluated.
    pub best_f: f64,
    /// Exact number of objective evaluations, `≤ max_evals`.
    pub evaluations: u64,
    /// Number of generations over all runs.
    pub generations: u64,
    /// Number of restarts (runs after the first one).
    pub restarts: usize,
    /// Why the optimization ended; `None` if it is still going.
    pub termination: Option<Termination>,
    /// One entry per run, in order.
    pub runs: Vec<RunSummary>,
    /// Best value of each generation, over all runs (its running minimum is the best so
    /// far).
    pub history: Vec<f64>,
    /// Evaluated candidates that the feasibility hook still rejected after
    /// `max_resamples` resamplings.
    pub infeasible_evaluations: u64,
}

/// What the progress callback sees, once per generation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Progress {
    /// Generations so far, over all runs.
    pub generation: u64,
    /// Objective evaluations so far.
    pub evaluations: u64,
    /// Best value so far.
    pub best_f: f64,
    /// Best value of the last generation.
    pub generation_best_f: f64,
    /// Current step size σ, as a fraction of the box width.
    pub sigma: f64,
    /// Index of the current run (0 = first run).
    pub restart: usize,
    /// Population size of the current run.
    pub population_size: usize,
}

#[cfg(test)]
mod termination_words {
    use super::Termination;

    #[test]
    fn every_termination_has_its_own_snake_case_word() {
        let words: Vec<&str> = Termination::ALL.iter().map(|t| t.as_str()).collect();
        for w in &words {
            assert!(w.chars().all(|c| c.is_ascii_lowercase() || c == '_'), "{w}");
        }
        let mut unique = words.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), words.len());
    }
}
