//! Settings of the optimizer ([`CmaesConfig`], [`RestartStrategy`]) and their validation.

use serde::{Deserialize, Serialize};

use crate::error::CmaesError;

/// Restart strategy applied when a run meets one of its termination criteria. Spelled
/// `none`, `ipop`, `bipop` (serde and [`std::str::FromStr`] alike; the capitalized `None`,
/// `Ipop`, `Bipop` of older files are read too).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum RestartStrategy {
    /// A single run: the optimization ends with the first run.
    #[serde(alias = "None")]
    None,
    /// IPOP-CMA-ES (Auger & Hansen 2005): each restart doubles the population size.
    #[serde(alias = "Ipop")]
    Ipop,
    /// BIPOP-CMA-ES (Hansen 2009): interleaves IPOP runs with runs of small, random
    /// population and smaller, random initial step size, with equal budgets.
    #[default]
    #[serde(alias = "Bipop")]
    Bipop,
}

impl RestartStrategy {
    /// Every strategy, in the order of their spellings.
    pub const ALL: [RestartStrategy; 3] = [
        RestartStrategy::None,
        RestartStrategy::Ipop,
        RestartStrategy::Bipop,
    ];

    /// The spelling of files and command lines: `none`, `ipop`, `bipop`.
    pub const fn name(self) -> &'static str {
        match self {
            RestartStrategy::None => "none",
            RestartStrategy::Ipop => "ipop",
            RestartStrategy::Bipop => "bipop",
        }
    }
}

impl std::str::FromStr for RestartStrategy {
    type Err = CmaesError;

    /// `none`, `ipop` or `bipop`, in any case.
    fn from_str(s: &str) -> Result<Self, CmaesError> {
        Self::ALL
            .into_iter()
            .find(|r| r.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| CmaesError::UnknownRestart {
                given: s.to_string(),
            })
    }
}

/// Settings of the optimizer. Every field has a default (`#[serde(default)]`), so a
/// configuration file only needs the fields it changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CmaesConfig {
    /// Initial mean of the first run in user coordinates; `None` means the box centre.
    /// Restarts start from a point drawn uniformly in the box.
    pub initial_mean: Option<Vec<f64>>,
    /// Initial step size as a fraction of the box width (normalized coordinates).
    /// Default 0.3.
    pub initial_sigma: f64,
    /// Population size λ of the first run; `None` means `4 + ⌊3 ln n⌋`.
    pub population_size: Option<usize>,
    /// Restart strategy. Default [`RestartStrategy::Bipop`].
    pub restart: RestartStrategy,
    /// Hard cap on the number of objective evaluations, over all restarts. Default 20 000.
    pub max_evals: u64,
    /// Seed of the random number generator. Default 0.
    pub seed: u64,
    /// Stop everything as soon as a value `≤ target_f` has been found. Default `None`.
    pub target_f: Option<f64>,
    /// `TolFun`: a run ends when the range of the best values of the last
    /// `10 + ⌈30 n / λ⌉` generations and of all values of the current generation is below
    /// this. Default 1e-11.
    pub tol_fun: f64,
    /// `TolFunHist`: a run ends when the range of the best values of the last
    /// `10 + ⌈30 n / λ⌉` generations is below this. Default 1e-12.
    pub tol_fun_hist: f64,
    /// `TolX`: a run ends when `σ √C_ii` and `σ |p_c,i|` are below this for every `i`,
    /// in normalized coordinates (fraction of the box width). Default 1e-11.
    pub tol_x: f64,
    /// `TolUpX`: a run ends when `σ max(D)` exceeds this factor times its initial `σ`
    /// (divergence, pycma's `tolfacupx`). Default 1e3.
    pub tol_up_x: f64,
    /// `ConditionCov`: a run ends when the condition number of `C` exceeds this.
    /// Default 1e14.
    pub tol_condition: f64,
    /// Number of resampling attempts for a candidate rejected by the feasibility hook.
    /// Default 100.
    pub max_resamples: u32,
    /// Largest population an IPOP/BIPOP large run may use before the doubling starts
    /// again from the default; `None` means `max(10 n², 8 λ_def)`.
    pub max_population: Option<usize>,
}

impl Default for CmaesConfig {
    fn default() -> Self {
        Self {
            initial_mean: None,
            initial_sigma: 0.3,
            population_size: None,
            restart: RestartStrategy::default(),
            max_evals: 20_000,
            seed: 0,
            target_f: None,
            tol_fun: 1e-11,
            tol_fun_hist: 1e-12,
            tol_x: 1e-11,
            tol_up_x: 1e3,
            tol_condition: 1e14,
            max_resamples: 100,
            max_population: None,
        }
    }
}

impl CmaesConfig {
    /// Checks the settings that do not depend on the bounds, for a search space of
    /// dimension `n`, and returns the population size of the first run. The initial mean
    /// is checked against the box by `BoxBounds::initial_genotype`.
    pub(crate) fn validate(&self, n: usize) -> Result<usize, CmaesError> {
        if self.max_evals == 0 {
            return Err(CmaesError::ZeroBudget);
        }
        if !(self.initial_sigma.is_finite() && self.initial_sigma > 0.0) {
            return Err(CmaesError::InvalidSigma {
                sigma: self.initial_sigma,
            });
        }
        let lambda = self.population_size.unwrap_or(default_population(n));
        if lambda < 2 {
            return Err(CmaesError::InvalidPopulation {
                population_size: lambda,
            });
        }
        for (name, value) in [
            ("tol_fun", self.tol_fun),
            ("tol_fun_hist", self.tol_fun_hist),
            ("tol_x", self.tol_x),
            ("tol_up_x", self.tol_up_x),
            ("tol_condition", self.tol_condition),
        ] {
            if value.is_nan() || value < 0.0 {
                return Err(CmaesError::InvalidTolerance { name, value });
            }
        }
        if let Some(target) = self.target_f {
            if target.is_nan() {
                return Err(CmaesError::InvalidTolerance {
                    name: "target_f",
                    value: target,
                });
            }
        }
        Ok(lambda)
    }
}

/// Default population size `4 + ⌊3 ln n⌋` (tutorial, Table 1).
pub(crate) fn default_population(n: usize) -> usize {
    4 + (3.0 * (n as f64).ln()).floor() as usize
}
