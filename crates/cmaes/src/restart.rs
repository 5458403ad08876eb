//! Restart strategies: IPOP (Auger & Hansen 2005, "A restart CMA evolution strategy with
//! increasing population size") and BIPOP (Hansen 2009, "Benchmarking a BI-population
//! CMA-ES on the BBOB-2009 function testbed"), with their evaluation accounting.
//!
//! BIPOP interleaves two regimes:
//!
//! * *large*: IPOP with `λ = 2^k λ_def` (`k` = number of large runs so far) and the default
//!   initial step size;
//! * *small*: `λ_s = ⌊λ_def (λ_l / λ_def)^{U²}⌋` with `λ_l` the last large population (i.e.
//!   `λ_def (½ λ_next / λ_def)^{U²}` in the paper's words), initial step size `σ₀ 10^{-2U'}`
//!   (`U, U'` uniform on [0, 1]), and a run budget of half the evaluations spent so far in
//!   the large regime.
//!
//! Each restart launches the regime that has used fewer evaluations so far; the first run
//! (default population) is booked on the small regime's account, as pycma does, so the
//! first restart is a large one. Every restart starts from a mean drawn uniformly in the
//! box. The population of a large run is capped at `max_population` (default
//! `max(10 n², 8 λ_def)`); past it the doubling starts again from `λ_def` (Liao & Stützle
//! 2013, "Bounding the population size of IPOP-CMA-ES").

use nalgebra::DVector;

use crate::boundary::from_unit;
use crate::config::{default_population, CmaesConfig, RestartStrategy};
use crate::result::Regime;
use crate::rng::Xoshiro256;
use crate::run::RunState;

/// What the restart strategy needs to choose the next run.
#[derive(Debug, Clone)]
pub(crate) struct Restarts {
    strategy: RestartStrategy,
    /// Configured initial step size `σ₀`.
    initial_sigma: f64,
    /// Default population `λ_def = 4 + ⌊3 ln n⌋`.
    default_lambda: usize,
    /// Largest population of a large run.
    max_population: usize,
    /// Evaluations spent in the small regime (first run included).
    evals_small: u64,
    /// Evaluations spent in the large regime.
    evals_large: u64,
    /// Population of the last large run (of the first run before any).
    large_lambda: usize,
}

impl Restarts {
    /// Accounting for a search space of dimension `n` whose first run has population
    /// `lambda`.
    pub(crate) fn new(config: &CmaesConfig, n: usize, lambda: usize) -> Self {
        let default_lambda = default_population(n);
        let max_population = config
            .max_population
            .unwrap_or((10 * n * n).max(8 * default_lambda))
            .max(lambda);
        Self {
            strategy: config.restart,
            initial_sigma: config.initial_sigma,
            default_lambda,
            max_population,
            evals_small: 0,
            evals_large: 0,
            large_lambda: lambda,
        }
    }

    /// Whether a run that meets a run-level criterion is followed by another.
    pub(crate) fn enabled(&self) -> bool {
        self.strategy != RestartStrategy::None
    }

    /// Adds an ended run's evaluations to its regime's account.
    pub(crate) fn book(&mut self, run: &RunState) {
        match run.regime {
            Regime::Initial | Regime::Small => self.evals_small += run.evaluations,
            Regime::Large => self.evals_large += run.evaluations,
        }
    }

    /// The next run, number `index`, in a search space of dimension `n`. Draws from `rng`,
    /// in this order: for a small run `U` then `U'`, then the `n` coordinates of the mean.
    pub(crate) fn next_run(&mut self, index: usize, n: usize, rng: &mut Xoshiro256) -> RunState {
        let sigma0 = self.initial_sigma;
        let small = self.strategy == RestartStrategy::Bipop && self.evals_small < self.evals_large;
        let (regime, lambda, sigma, cap) = if small {
            let u = rng.uniform();
            let ratio = self.large_lambda as f64 / self.default_lambda as f64;
            let lambda = ((self.default_lambda as f64 * ratio.powf(u * u)).floor() as usize)
                .max(self.default_lambda);
            let sigma = sigma0 * 10f64.powf(-2.0 * rng.uniform());
            let cap = (self.evals_large / 2).max(lambda as u64);
            (Regime::Small, lambda, sigma, Some(cap))
        } else {
            let mut lambda = self.large_lambda * 2;
            if lambda > self.max_population {
                lambda = self.default_lambda;
            }
            self.large_lambda = lambda;
            (Regime::Large, lambda, sigma0, None)
        };
        let mean = DVector::from_fn(n, |_, _| from_unit(rng.uniform()));
        RunState::new(index, regime, lambda, mean, sigma, cap)
    }
}
