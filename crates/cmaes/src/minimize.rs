//! Parallel drivers: a whole optimization with each generation evaluated on the current
//! rayon pool, in the candidates' order, so that results do not depend on the thread count.

use std::ops::ControlFlow;

use rayon::prelude::*;

use crate::config::CmaesConfig;
use crate::error::CmaesError;
use crate::optimizer::Cmaes;
use crate::result::{CmaesResult, Progress};

impl Cmaes {
    /// Runs the optimization to its end, evaluating each generation in parallel on the
    /// current rayon pool through `objective` (which must not panic), and calling `progress`
    /// once per generation; `ControlFlow::Break(())` stops early (e.g. on Ctrl-C) with
    /// the best point so far.
    pub fn minimize<F, P>(&mut self, objective: F, progress: P) -> CmaesResult
    where
        F: Fn(&[f64]) -> f64 + Sync + Send,
        P: FnMut(&Progress) -> ControlFlow<()>,
    {
        self.minimize_with_state(|| (), |_: &mut (), x: &[f64]| objective(x), progress)
    }

    /// Like [`minimize`](Self::minimize), with per-worker state: `init` builds a state (e.g.
    /// a scratch buffer or a model instance) for each rayon work item split through
    /// `map_init`, and `objective` borrows it mutably; a state is never shared between
    /// threads at once.
    /// For identical results whatever the thread count, the value must depend only on the
    /// point, not on what the state evaluated before.
    pub fn minimize_with_state<S, I, F, P>(
        &mut self,
        init: I,
        objective: F,
        mut progress: P,
    ) -> CmaesResult
    where
        I: Fn() -> S + Sync + Send,
        F: Fn(&mut S, &[f64]) -> f64 + Sync + Send,
        P: FnMut(&Progress) -> ControlFlow<()>,
    {
        while !self.is_finished() {
            let xs = self.ask();
            if xs.is_empty() {
                break;
            }
            let fs: Vec<f64> = xs
                .par_iter()
                .map_init(&init, |state, x| objective(state, x))
                .collect();
            if self.tell(&fs).is_err() {
                break;
            }
            if progress(&self.progress()).is_break() {
                self.stop();
            }
        }
        self.result()
    }
}

/// Minimizes `objective` on the box `[lower, upper]` with the given configuration,
/// evaluating each generation in parallel on the current rayon pool.
/// See [`Cmaes::minimize`].
pub fn minimize<F>(
    lower: &[f64],
    upper: &[f64],
    config: &CmaesConfig,
    objective: F,
) -> Result<CmaesResult, CmaesError>
where
    F: Fn(&[f64]) -> f64 + Sync + Send,
{
    Ok(Cmaes::new(lower, upper, config)?.minimize(objective, |_| ControlFlow::Continue(())))
}

/// Minimizes with per-worker state (one state per rayon work split), evaluating each
/// generation in parallel on the current rayon pool.
/// See [`Cmaes::minimize_with_state`].
pub fn minimize_with_state<S, I, F>(
    lower: &[f64],
    upper: &[f64],
    config: &CmaesConfig,
    init: I,
    objective: F,
) -> Result<CmaesResult, CmaesError>
where
    I: Fn() -> S + Sync + Send,
    F: Fn(&mut S, &[f64]) -> f64 + Sync + Send,
{
    Ok(Cmaes::new(lower, upper, config)?
        .minimize_with_state(init, objective, |_| ControlFlow::Continue(())))
}
