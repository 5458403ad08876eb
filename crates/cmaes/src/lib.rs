//! Bounded, derivative-free CMA-ES with active covariance update and IPOP/BIPOP restarts.
//!
//! The optimizer knows nothing of the objective: it proposes points inside a box, is told
//! their values, and adapts a multivariate normal search distribution from their ranking.
//!
//! # Algorithm
//!
//! One *run* is the (μ/μ_w, λ)-CMA-ES of Hansen's tutorial ("The CMA Evolution Strategy:
//! A Tutorial", arXiv:1604.00772, Table 1 and eqs. (39)–(47)), with the default strategy
//! parameters given there:
//!
//! * **active CMA**: the λ−μ worst candidates get negative recombination weights in the
//!   rank-μ update, scaled by `min(α_μ⁻, α_μeff⁻, α_posdef⁻)` (tutorial eq. (53)) and, per
//!   candidate, by `n / ‖C^{-1/2} y‖²` (eq. (46)) so that the covariance matrix stays
//!   positive definite;
//! * rank-one update through the evolution path `p_c`, with the `h_σ` stall;
//! * cumulative step-size adaptation (CSA) through the conjugate path `p_σ`; the exponent
//!   of the step-size change is capped at 1 per generation as a safeguard;
//! * the eigendecomposition `C = B D² Bᵀ` is refreshed lazily, every
//!   `max(1, 0.3 / (n (c₁ + c_μ)))` generations: the tutorial's choice
//!   `1 / (10 n (c₁ + c_μ))` (appendix B.2, 0.7 generation at n = 55, i.e. every
//!   generation) multiplied by three, so that at n = 55 with the default population it
//!   happens every third generation: the eigendecomposition (~0.3 ms at n = 55) then no
//!   longer dominates, and the optimizer's overhead stays near 12 µs of CPU per evaluation
//!   (see `benches/cmaes.rs`), while `C` changes by less than 1% between two
//!   decompositions. Samples are drawn with the (possibly stale) factor, and the updates
//!   use the very same factor, so the algorithm stays consistent: `C^{-1/2} y = B z`
//!   exactly.
//!
//! # Restarts
//!
//! A run ends on the termination criteria of the tutorial's appendix B.3 and of pycma
//! (see [`Termination`]): `TolFun`, `TolFunHist`, `TolX`, `TolUpX`, stagnation,
//! condition number of `C` above `tol_condition` (1e14), no effect of an axis or of a
//! coordinate. With [`RestartStrategy::Ipop`] (Auger & Hansen 2005, "A restart CMA
//! evolution strategy with increasing population size") the next run doubles the
//! population. With [`RestartStrategy::Bipop`] (Hansen 2009, "Benchmarking a
//! BI-population CMA-ES on the BBOB-2009 function testbed") two regimes are interleaved:
//!
//! * *large*: IPOP with `λ = 2^k λ_def` (`k` = number of large runs so far) and the
//!   default initial step size;
//! * *small*: `λ_s = ⌊λ_def (λ_l / λ_def)^{U²}⌋` with `λ_l` the last large population
//!   (i.e. `λ_def (½ λ_next / λ_def)^{U²}` in the paper's words), initial step size
//!   `σ₀ 10^{-2U'}` (`U, U'` uniform on [0, 1]), and a run budget of half the evaluations
//!   spent so far in the large regime.
//!
//! Each restart launches the regime that has used fewer evaluations so far; the first
//! run (default population) is booked on the small regime's account, as pycma does, so the
//! first restart is a large one. Every restart starts from a mean drawn uniformly in the
//! box. The population of a large run is capped at `max_population` (default
//! `max(10 n², 8 λ_def)`); past it the doubling starts again from `λ_def` (Liao & Stützle
//! 2013, "Bounding the population size of IPOP-CMA-ES").
//!
//! # Bounds
//!
//! The user gives a box `[lo, hi]`. The optimizer works in normalized coordinates
//! `y ∈ [0, 1]ⁿ` with `x = lo + (hi − lo) y`, and the search distribution lives in an
//! unbounded *genotype* space that is mapped into `[0, 1]` coordinate-wise by a
//! linear–quadratic periodic transformation, the same idea as pycma's `BoundTransform`
//! (Hansen's `BoxConstraintsLinQuadTransformation`), written here from its description:
//! the identity on `[a, 1 − a]` (`a = 0.05`), a quadratic `(g + a)² / 4a` that reaches the
//! bound with zero slope at `g = −a` (mirror image at the upper bound), reflection about
//! `−a` and `1 + a`, hence periodic with period `2 (1 + 2a)`. The map is C¹, so an optimum
//! on the boundary becomes a smooth interior minimum in genotype space and is located to
//! full precision. The point passed to the objective is always inside the box (clamped
//! against rounding) and is exactly the point that is reported. The step size `σ` is
//! therefore expressed as a fraction of the box width.
//!
//! # Feasibility hook
//!
//! [`Cmaes::with_constraint`] installs a test `Fn(&[f64]) -> bool` on user coordinates
//! (for instance a radial keep-out `x² + y² ≥ r²`). A candidate that fails it is resampled
//! from the same distribution, up to `max_resamples` (default 100) times; if it is still
//! infeasible it is passed to the objective anyway, which is expected to penalize it
//! (counted in [`CmaesResult::infeasible_evaluations`]). Resampling happens in
//! [`Cmaes::ask`] and never costs an objective evaluation.
//!
//! # Budget
//!
//! The total number of objective evaluations over all restarts never exceeds
//! `max_evals`: when fewer than λ evaluations remain, the last generation is *truncated*
//! to the remaining count. Its points are evaluated and can become the best point, but the
//! distribution is not updated from a partial generation (the budget is then spent anyway).
//! [`Cmaes::evaluations`] and [`CmaesResult::evaluations`] report the exact count.
//!
//! # Determinism
//!
//! Randomness comes only from the self-contained xoshiro256** generator (seeded through
//! splitmix64, normal deviates by Marsaglia's polar method), used only in [`Cmaes::ask`] on
//! the calling thread. Parallel evaluation in [`Cmaes::minimize`] keeps the candidates'
//! order, so the same seed gives bit-identical results whatever the number of threads.
//! Objective values that are NaN are ranked as `+∞` (worse than everything).

#![deny(unsafe_code)]
#![deny(missing_docs)]

mod boundary;
mod config;
mod error;
mod minimize;
mod optimizer;
mod params;
mod restart;
mod result;
pub mod rng;
mod run;

pub use config::{CmaesConfig, RestartStrategy};
pub use error::CmaesError;
pub use minimize::{minimize, minimize_with_state};
pub use optimizer::Cmaes;
pub use result::{CmaesResult, Progress, Regime, RunSummary, Termination};
