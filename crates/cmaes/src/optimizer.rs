//! The optimizer [`Cmaes`]: the ask/tell interface over a sequence of runs, the best point,
//! the exact evaluation budget and the feasibility hook.
//!
//! **Budget.** The total number of objective evaluations over all restarts never exceeds
//! `max_evals`: when fewer than λ evaluations remain, the last generation is *truncated* to
//! the remaining count. Its points are evaluated and can become the best point, but the
//! distribution is not updated from a partial generation (the budget is then spent anyway).
//!
//! **Feasibility hook.** [`Cmaes::with_constraint`] installs a test on user coordinates. A
//! candidate that fails it is resampled from the same distribution, up to `max_resamples`
//! times; if it is still infeasible it is passed to the objective anyway, which is expected
//! to penalize it. Resampling happens in [`Cmaes::ask`] and never costs an evaluation.
//!
//! **Randomness** is drawn only in [`Cmaes::ask`] and at restarts, on the calling thread,
//! so that the evaluation of a generation may be parallel without changing anything.

use nalgebra::DMatrix;

use crate::boundary::BoxBounds;
use crate::config::CmaesConfig;
use crate::error::CmaesError;
use crate::restart::Restarts;
use crate::result::{CmaesResult, Progress, Regime, RunSummary, Termination};
use crate::rng::Xoshiro256;
use crate::run::RunState;

/// A generation handed out by [`Cmaes::ask`] and not yet told.
#[derive(Debug, Clone)]
struct Pending {
    z: DMatrix<f64>,
    y: DMatrix<f64>,
    x: Vec<Vec<f64>>,
    /// Candidates still infeasible after the resampling attempts.
    infeasible: u64,
}

/// Type of the feasibility hook.
type Constraint = Box<dyn Fn(&[f64]) -> bool + Send + Sync>;

/// Bounded CMA-ES with restarts, driven by [`ask`](Cmaes::ask) / [`tell`](Cmaes::tell) or
/// by the parallel drivers [`minimize`](Cmaes::minimize) and
/// [`minimize_with_state`](Cmaes::minimize_with_state). See the [crate
/// documentation](crate) for the algorithm.
pub struct Cmaes {
    n: usize,
    bounds: BoxBounds,
    config: CmaesConfig,
    rng: Xoshiro256,
    constraint: Option<Constraint>,
    run: RunState,
    pending: Option<Pending>,
    evaluations: u64,
    generations: u64,
    best_x: Option<Vec<f64>>,
    best_f: f64,
    history: Vec<f64>,
    runs: Vec<RunSummary>,
    finished: Option<Termination>,
    infeasible: u64,
    /// IPOP/BIPOP accounting and choice of the next run.
    restarts: Restarts,
}

impl std::fmt::Debug for Cmaes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Cmaes")
            .field("dimension", &self.n)
            .field("evaluations", &self.evaluations)
            .field("generations", &self.generations)
            .field("restart", &self.run.index)
            .field("sigma", &self.run.sigma)
            .field("best_f", &self.best_f)
            .field("finished", &self.finished)
            .field("has_constraint", &self.constraint.is_some())
            .finish()
    }
}

impl Cmaes {
    /// Creates an optimizer on the box `[lower, upper]` (user coordinates).
    ///
    /// Errors: empty or mismatched bounds, non-finite bounds, `lower ≥ upper`, initial mean
    /// of the wrong length or outside the box, zero budget, invalid sigma, population or
    /// tolerance.
    pub fn new(lower: &[f64], upper: &[f64], config: &CmaesConfig) -> Result<Self, CmaesError> {
        let bounds = BoxBounds::new(lower, upper)?;
        let n = bounds.dimension();
        let lambda = config.validate(n)?;
        let mean = bounds.initial_genotype(config.initial_mean.as_deref())?;
        let run = RunState::new(0, Regime::Initial, lambda, mean, config.initial_sigma, None);
        Ok(Self {
            n,
            bounds,
            config: config.clone(),
            rng: Xoshiro256::new(config.seed),
            constraint: None,
            run,
            pending: None,
            evaluations: 0,
            generations: 0,
            best_x: None,
            best_f: f64::INFINITY,
            history: Vec::new(),
            runs: Vec::new(),
            finished: None,
            infeasible: 0,
            restarts: Restarts::new(config, n, lambda),
        })
    }

    /// Installs a feasibility test on user coordinates. Candidates it rejects are
    /// resampled up to `max_resamples` times, then evaluated anyway (the objective should
    /// penalize them).
    pub fn with_constraint(
        mut self,
        feasible: impl Fn(&[f64]) -> bool + Send + Sync + 'static,
    ) -> Self {
        self.constraint = Some(Box::new(feasible));
        self
    }

    /// Dimension `n` of the search space.
    pub fn dimension(&self) -> usize {
        self.n
    }

    /// Objective evaluations so far (candidates told), over all restarts.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Generations so far, over all restarts.
    pub fn generations(&self) -> u64 {
        self.generations
    }

    /// Restarts so far (index of the current run).
    pub fn restarts(&self) -> usize {
        self.run.index
    }

    /// Current step size, as a fraction of the box width.
    pub fn sigma(&self) -> f64 {
        self.run.sigma
    }

    /// Population size of the current run.
    pub fn population_size(&self) -> usize {
        self.run.p.lambda
    }

    /// Current mean of the search distribution, mapped into the box (user coordinates).
    pub fn mean(&self) -> Vec<f64> {
        self.bounds.to_user(self.run.mean.as_slice())
    }

    /// Best evaluated point and its value, if any point was evaluated.
    pub fn best(&self) -> Option<(&[f64], f64)> {
        self.best_x.as_deref().map(|x| (x, self.best_f))
    }

    /// Why the optimization ended, or `None` while it goes on.
    pub fn termination(&self) -> Option<Termination> {
        self.finished
    }

    /// Whether the optimization has ended ([`ask`](Self::ask) then returns no candidate).
    pub fn is_finished(&self) -> bool {
        self.finished.is_some()
    }

    /// Ends the optimization now ([`Termination::UserStop`]); a pending generation is
    /// dropped. The best point so far stays available through [`result`](Self::result).
    pub fn stop(&mut self) {
        if self.finished.is_none() {
            self.pending = None;
            self.finish(Termination::UserStop);
        }
    }

    /// Progress figures after the last generation.
    pub fn progress(&self) -> Progress {
        Progress {
            generation: self.generations,
            evaluations: self.evaluations,
            best_f: self.best_f,
            generation_best_f: self.history.last().copied().unwrap_or(f64::INFINITY),
            sigma: self.run.sigma,
            restart: self.run.index,
            population_size: self.run.p.lambda,
        }
    }

    /// The candidate, in user coordinates, of sample `y` of the current run.
    fn candidate(&self, y: nalgebra::DVectorView<'_, f64>) -> Vec<f64> {
        self.bounds.to_user(&self.run.genotype(y))
    }

    /// Proposes a generation of candidates in user coordinates, every one inside the box.
    ///
    /// It has λ candidates, fewer if fewer evaluations remain in the budget (truncated last
    /// generation), none once the optimization has ended. Calling `ask` again before
    /// [`tell`](Self::tell) discards the previous generation.
    pub fn ask(&mut self) -> Vec<Vec<f64>> {
        if self.finished.is_some() {
            self.pending = None;
            return Vec::new();
        }
        let remaining = self.config.max_evals - self.evaluations;
        let k = (self.run.p.lambda as u64).min(remaining) as usize;
        let (mut z, mut y) = self.run.sample(&mut self.rng, k);
        let mut xs = Vec::with_capacity(k);
        let mut infeasible = 0;
        for j in 0..k {
            let mut x = self.candidate(y.column(j));
            if let Some(feasible) = &self.constraint {
                let mut tries = 0;
                let mut ok = feasible(&x);
                while !ok && tries < self.config.max_resamples {
                    tries += 1;
                    self.run.resample(&mut self.rng, &mut z, &mut y, j);
                    x = self.candidate(y.column(j));
                    ok = feasible(&x);
                }
                infeasible += u64::from(!ok);
            }
            xs.push(x);
        }
        self.pending = Some(Pending {
            z,
            y,
            x: xs.clone(),
            infeasible,
        });
        xs
    }

    /// Reports the objective values of the last [`ask`](Self::ask), in the same order.
    /// NaN counts as `+∞`. Updates the distribution, tests termination and restarts as
    /// configured.
    ///
    /// Errors: no pending generation, or a length different from the generation's.
    pub fn tell(&mut self, fitness: &[f64]) -> Result<(), CmaesError> {
        let Some(pending) = self.pending.take() else {
            return Err(CmaesError::NoPendingGeneration);
        };
        let k = pending.x.len();
        if fitness.len() != k {
            let found = fitness.len();
            self.pending = Some(pending);
            return Err(CmaesError::DimensionMismatch {
                what: "fitness values",
                expected: k,
                found,
            });
        }
        let f: Vec<f64> = fitness
            .iter()
            .map(|&v| if v.is_nan() { f64::INFINITY } else { v })
            .collect();
        self.infeasible += pending.infeasible;
        self.evaluations += k as u64;
        self.generations += 1;
        self.run.evaluations += k as u64;
        self.run.generations_seen += 1;
        let mut gen_best = 0;
        for j in 1..k {
            if f[j] < f[gen_best] {
                gen_best = j;
            }
        }
        let fb = f[gen_best];
        self.history.push(fb);
        self.run.best_f = self.run.best_f.min(fb);
        if self.best_x.is_none() || fb < self.best_f {
            self.best_f = fb;
            self.best_x = Some(pending.x[gen_best].clone());
        }

        if k < self.run.p.lambda {
            // Truncated last generation: the budget is spent.
            self.finish(Termination::MaxEvals);
            return Ok(());
        }
        self.run.update(&pending.z, &pending.y, &f);

        if self.config.target_f.is_some_and(|t| self.best_f <= t) {
            self.finish(Termination::TargetReached);
        } else if self.evaluations >= self.config.max_evals {
            self.finish(Termination::MaxEvals);
        } else if let Some(reason) = self.run.check(&f, &self.config) {
            self.end_run(reason);
        }
        Ok(())
    }

    /// Records the current run as ended and the whole optimization as finished.
    fn finish(&mut self, reason: Termination) {
        self.book_run();
        self.runs.push(self.run.summary(Some(reason)));
        self.finished = Some(reason);
    }

    /// Adds the current run's evaluations to its BIPOP regime account.
    fn book_run(&mut self) {
        self.restarts.book(&self.run);
    }

    /// Ends the current run for `reason` and starts the next one, if the strategy restarts.
    fn end_run(&mut self, reason: Termination) {
        if !self.restarts.enabled() {
            self.finish(reason);
            return;
        }
        self.book_run();
        self.runs.push(self.run.summary(Some(reason)));
        let index = self.run.index + 1;
        self.run = self.restarts.next_run(index, self.n, &mut self.rng);
    }

    /// Snapshot of the outcome so far (final once [`is_finished`](Self::is_finished)).
    pub fn result(&self) -> CmaesResult {
        let mut runs = self.runs.clone();
        if self.finished.is_none() {
            runs.push(self.run.summary(None));
        }
        CmaesResult {
            best_x: self.best_x.clone().unwrap_or_else(|| self.mean()),
            best_f: self.best_f,
            evaluations: self.evaluations,
            generations: self.generations,
            restarts: runs.len() - 1,
            termination: self.finished,
            runs,
            history: self.history.clone(),
            infeasible_evaluations: self.infeasible,
        }
    }
}
