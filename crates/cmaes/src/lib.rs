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
#![warn(missing_docs)]

use std::collections::VecDeque;
use std::ops::ControlFlow;

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Width of the quadratic zone of the boundary transformation, in normalized coordinates.
const MARGIN: f64 = 0.05;
/// Multiplier of the tutorial's lazy eigendecomposition gap `1 / (10 n (c1 + cmu))`.
const LAZY_GAP_FACTOR: f64 = 3.0;
/// Longest history (generations) kept for the stagnation test (tutorial appendix B.3).
const STAGNATION_MAX_WINDOW: usize = 20_000;

// ---------------------------------------------------------------------------------------
// Public configuration, results, errors
// ---------------------------------------------------------------------------------------

/// Restart strategy applied when a run meets one of its termination criteria.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum RestartStrategy {
    /// A single run: the optimization ends with the first run.
    None,
    /// IPOP-CMA-ES (Auger & Hansen 2005): each restart doubles the population size.
    Ipop,
    /// BIPOP-CMA-ES (Hansen 2009): interleaves IPOP runs with runs of small, random
    /// population and smaller, random initial step size, with equal budgets.
    #[default]
    Bipop,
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

/// Why a run, or the whole optimization, stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Termination {
    /// A value `≤ target_f` was found (ends the optimization).
    TargetReached,
    /// The evaluation budget `max_evals` is spent (ends the optimization).
    MaxEvals,
    /// The progress callback returned `Break`, or [`Cmaes::stop`] was called (ends the
    /// optimization).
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

/// Invalid input to the optimizer. No function of this module panics on bad input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CmaesError {
    /// The bounds have no component.
    #[error("the search space is empty: bounds have no component")]
    EmptyBounds,
    /// Two inputs that must have the same length do not.
    #[error("dimension mismatch in {what}: expected {expected}, found {found}")]
    DimensionMismatch {
        /// Which input is wrong.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A bound, or the width `upper − lower`, is not finite.
    #[error("bounds of coordinate {index} are not finite: [{lower}, {upper}]")]
    NonFiniteBound {
        /// Coordinate.
        index: usize,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },
    /// `lower ≥ upper`.
    #[error("bounds of coordinate {index} are empty: lower {lower} >= upper {upper}")]
    EmptyInterval {
        /// Coordinate.
        index: usize,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },
    /// The initial mean is outside the box (or not finite).
    #[error("initial mean coordinate {index} = {value} is outside [{lower}, {upper}]")]
    MeanOutsideBox {
        /// Coordinate.
        index: usize,
        /// Value given.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// `max_evals` is zero.
    #[error("the evaluation budget max_evals is zero")]
    ZeroBudget,
    /// The initial step size is not a finite positive number.
    #[error("initial sigma {sigma} must be finite and positive")]
    InvalidSigma {
        /// Value given.
        sigma: f64,
    },
    /// The population size is below 2.
    #[error("population size {population_size} is below 2")]
    InvalidPopulation {
        /// Value given.
        population_size: usize,
    },
    /// A tolerance is negative or NaN.
    #[error("tolerance {name} = {value} must be a non-negative number")]
    InvalidTolerance {
        /// Name of the configuration field.
        name: &'static str,
        /// Value given.
        value: f64,
    },
    /// [`Cmaes::tell`] was called without a generation pending from [`Cmaes::ask`].
    #[error("tell called without a pending generation from ask")]
    NoPendingGeneration,
}

// ---------------------------------------------------------------------------------------
// Random numbers: xoshiro256** seeded by splitmix64, Marsaglia polar normal deviates
// ---------------------------------------------------------------------------------------

/// xoshiro256** (Blackman & Vigna 2018), self-contained so that results never depend on a
/// dependency's version.
#[derive(Debug, Clone)]
struct Rng {
    s: [u64; 4],
    spare: Option<f64>,
}

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    fn new(seed: u64) -> Self {
        let mut st = seed;
        let s = [
            splitmix64(&mut st),
            splitmix64(&mut st),
            splitmix64(&mut st),
            splitmix64(&mut st),
        ];
        Self { s, spare: None }
    }

    fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform on [0, 1) with 53 random bits.
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal deviate (Marsaglia's polar method, the second deviate is cached).
    fn normal(&mut self) -> f64 {
        if let Some(v) = self.spare.take() {
            return v;
        }
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let f = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v * f);
                return u * f;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Boundary transformation (normalized coordinates)
// ---------------------------------------------------------------------------------------

/// Maps a genotype coordinate onto [0, 1]: periodic reflection into `[−a, 1 + a]`, then the
/// identity on `[a, 1 − a]` and quadratic ramps reaching the bounds with zero slope.
fn to_unit(g: f64) -> f64 {
    if !g.is_finite() {
        return 0.5;
    }
    let lo = -MARGIN;
    let span = 1.0 + 2.0 * MARGIN;
    let mut y = g;
    if !(lo..=lo + span).contains(&y) {
        let period = 2.0 * span;
        let mut t = (y - lo) % period;
        if t < 0.0 {
            t += period;
        }
        if t > span {
            t = period - t;
        }
        y = lo + t;
    }
    let u = if y < MARGIN {
        (y + MARGIN) * (y + MARGIN) / (4.0 * MARGIN)
    } else if y > 1.0 - MARGIN {
        1.0 - (1.0 + MARGIN - y) * (1.0 + MARGIN - y) / (4.0 * MARGIN)
    } else {
        y
    };
    u.clamp(0.0, 1.0)
}

/// Inverse of [`to_unit`] on [0, 1] (the branch in `[−a, 1 + a]`).
fn from_unit(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    if u < MARGIN {
        -MARGIN + 2.0 * (MARGIN * u).sqrt()
    } else if u > 1.0 - MARGIN {
        1.0 + MARGIN - 2.0 * (MARGIN * (1.0 - u)).sqrt()
    } else {
        u
    }
}

// ---------------------------------------------------------------------------------------
// Strategy parameters and the state of one run
// ---------------------------------------------------------------------------------------

/// Default strategy parameters of the tutorial (Table 1, eq. (49)–(55)) for `n` and `λ`.
#[derive(Debug, Clone)]
struct Params {
    lambda: usize,
    mu: usize,
    /// Recombination weights by rank: μ positive summing to 1, then the negative ones.
    weights: Vec<f64>,
    weights_sum: f64,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chi_n: f64,
    /// Generations between two eigendecompositions.
    lazy_gap: f64,
    /// History length of `TolFun` and `TolFunHist`: `10 + ⌈30 n / λ⌉`.
    hist_len: usize,
    /// Shortest stagnation window: `120 + ⌈30 n / λ⌉`.
    stagnation_min: usize,
}

impl Params {
    fn new(n: usize, lambda: usize) -> Self {
        let nf = n as f64;
        let lf = lambda as f64;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=lambda)
            .map(|i| ((lf + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let (pos, neg) = raw.split_at(mu);
        let sum_pos: f64 = pos.iter().sum();
        let sum_pos_sq: f64 = pos.iter().map(|w| w * w).sum();
        let mueff = sum_pos * sum_pos / sum_pos_sq;
        let sum_neg: f64 = neg.iter().sum();
        let sum_neg_sq: f64 = neg.iter().map(|w| w * w).sum();
        let mueff_neg = if sum_neg_sq > 0.0 {
            sum_neg * sum_neg / sum_neg_sq
        } else {
            0.0
        };

        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3) * (nf + 1.3) + mueff);
        let cmu = (1.0 - c1)
            .min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0) * (nf + 2.0) + mueff))
            .max(0.0);
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;

        let alpha_mueff = 1.0 + 2.0 * mueff_neg / (mueff + 2.0);
        let alpha_neg = if cmu > 0.0 {
            let alpha_mu = 1.0 + c1 / cmu;
            let alpha_posdef = (1.0 - c1 - cmu) / (nf * cmu);
            alpha_mu.min(alpha_mueff).min(alpha_posdef)
        } else {
            0.0
        };
        let neg_scale = if sum_neg < 0.0 {
            alpha_neg / -sum_neg
        } else {
            0.0
        };
        let weights: Vec<f64> = pos
            .iter()
            .map(|w| w / sum_pos)
            .chain(neg.iter().map(|w| w * neg_scale))
            .collect();
        let weights_sum = weights.iter().sum();

        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let lazy_gap = (LAZY_GAP_FACTOR / (10.0 * nf * (c1 + cmu))).max(1.0);
        let tail = (30.0 * nf / lf).ceil() as usize;
        Self {
            lambda,
            mu,
            weights,
            weights_sum,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
            lazy_gap,
            hist_len: 10 + tail,
            stagnation_min: 120 + tail,
        }
    }
}

/// State of one CMA-ES run, in genotype coordinates.
#[derive(Debug, Clone)]
struct RunState {
    index: usize,
    regime: Regime,
    p: Params,
    mean: DVector<f64>,
    sigma: f64,
    sigma0: f64,
    c: DMatrix<f64>,
    b: DMatrix<f64>,
    d: DVector<f64>,
    /// `B · diag(D)`, the sampling factor.
    bd: DMatrix<f64>,
    pc: DVector<f64>,
    ps: DVector<f64>,
    /// Completed (updating) generations.
    generation: u64,
    /// Generations including a truncated last one.
    generations_seen: u64,
    last_eigen: u64,
    evaluations: u64,
    eval_cap: Option<u64>,
    best_f: f64,
    numerical_error: bool,
    /// Best value of each recent generation, for `TolFun` / `TolFunHist`.
    fun_hist: VecDeque<f64>,
    /// Best and median values per generation, for the stagnation test.
    stag_best: VecDeque<f64>,
    stag_median: VecDeque<f64>,
}

impl RunState {
    fn new(
        index: usize,
        regime: Regime,
        lambda: usize,
        mean: DVector<f64>,
        sigma: f64,
        eval_cap: Option<u64>,
    ) -> Self {
        let n = mean.len();
        let p = Params::new(n, lambda);
        Self {
            index,
            regime,
            fun_hist: VecDeque::with_capacity(p.hist_len + 1),
            p,
            mean,
            sigma,
            sigma0: sigma,
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            bd: DMatrix::identity(n, n),
            pc: DVector::zeros(n),
            ps: DVector::zeros(n),
            generation: 0,
            generations_seen: 0,
            last_eigen: 0,
            evaluations: 0,
            eval_cap,
            best_f: f64::INFINITY,
            numerical_error: false,
            stag_best: VecDeque::new(),
            stag_median: VecDeque::new(),
        }
    }

    fn summary(&self, termination: Option<Termination>) -> RunSummary {
        RunSummary {
            restart: self.index,
            regime: self.regime,
            population_size: self.p.lambda,
            initial_sigma: self.sigma0,
            generations: self.generations_seen,
            evaluations: self.evaluations,
            best_f: self.best_f,
            termination,
        }
    }

    /// One CMA-ES update from a complete generation: `z` (n×λ) standard normal samples,
    /// `y = B D z`, `f` their sanitized values (no NaN).
    fn update(&mut self, z: &DMatrix<f64>, y: &DMatrix<f64>, f: &[f64]) {
        let n = self.mean.len();
        let nf = n as f64;
        let lambda = self.p.lambda;
        let mut order: Vec<usize> = (0..lambda).collect();
        order.sort_by(|&i, &j| f[i].total_cmp(&f[j]).then(i.cmp(&j)));

        // Bookkeeping for the termination tests.
        let best = f[order[0]];
        let median = if lambda % 2 == 1 {
            f[order[lambda / 2]]
        } else {
            0.5 * (f[order[lambda / 2 - 1]] + f[order[lambda / 2]])
        };
        self.fun_hist.push_back(best);
        if self.fun_hist.len() > self.p.hist_len {
            self.fun_hist.pop_front();
        }
        self.stag_best.push_back(best);
        self.stag_median.push_back(median);
        if self.stag_best.len() > STAGNATION_MAX_WINDOW {
            self.stag_best.pop_front();
            self.stag_median.pop_front();
        }

        // Recombination (positive weights) of z and y.
        let mut zw = DVector::<f64>::zeros(n);
        let mut yw = DVector::<f64>::zeros(n);
        for (rank, &j) in order.iter().take(self.p.mu).enumerate() {
            let w = self.p.weights[rank];
            zw.axpy(w, &z.column(j), 1.0);
            yw.axpy(w, &y.column(j), 1.0);
        }
        self.mean.axpy(self.sigma, &yw, 1.0);

        // Step-size path: C^{-1/2} y_w = B z_w, since y = B D z.
        let cs = self.p.cs;
        let bz = &self.b * &zw;
        self.ps
            .axpy((cs * (2.0 - cs) * self.p.mueff).sqrt(), &bz, 1.0 - cs);
        let ps_norm = self.ps.norm();
        let gen = (self.generation + 1) as f64;
        let ps_corr = (1.0 - (1.0 - cs).powf(2.0 * gen)).sqrt().max(1e-300);
        let hsig = ps_norm / ps_corr / self.p.chi_n < 1.4 + 2.0 / (nf + 1.0);

        // Covariance path.
        let cc = self.p.cc;
        let pc_rate = if hsig {
            (cc * (2.0 - cc) * self.p.mueff).sqrt()
        } else {
            0.0
        };
        self.pc.axpy(pc_rate, &yw, 1.0 - cc);

        // Active rank-mu weights per column: negative ones rescaled by n / |C^{-1/2} y|^2,
        // and |C^{-1/2} y| = |B z| = |z|.
        let mut scaled = y.clone();
        for (rank, &j) in order.iter().enumerate() {
            let w = self.p.weights[rank];
            let w = if w >= 0.0 {
                w
            } else {
                w * nf / z.column(j).norm_squared().max(1e-300)
            };
            scaled.column_mut(j).scale_mut(self.p.cmu * w);
        }
        let c1 = self.p.c1;
        let delta = if hsig { 0.0 } else { cc * (2.0 - cc) };
        let decay = 1.0 + c1 * delta - c1 - self.p.cmu * self.p.weights_sum;
        let yt = y.transpose();
        self.c.gemm(1.0, &scaled, &yt, decay);
        self.c.ger(c1, &self.pc, &self.pc, 1.0);

        // Cumulative step-size adaptation.
        let expo = (cs / self.p.damps * (ps_norm / self.p.chi_n - 1.0)).min(1.0);
        self.sigma *= expo.exp();
        if !self.sigma.is_finite() || self.sigma <= 0.0 {
            self.numerical_error = true;
        }

        self.generation += 1;
        if (self.generation - self.last_eigen) as f64 >= self.p.lazy_gap {
            self.decompose();
        }
    }

    /// Refreshes `B`, `D` and `B D` from `C` (symmetrized first).
    fn decompose(&mut self) {
        self.last_eigen = self.generation;
        let n = self.c.nrows();
        for j in 0..n {
            for i in (j + 1)..n {
                let v = 0.5 * (self.c[(i, j)] + self.c[(j, i)]);
                self.c[(i, j)] = v;
                self.c[(j, i)] = v;
            }
        }
        if self.c.iter().any(|v| !v.is_finite()) {
            self.numerical_error = true;
            return;
        }
        let Some(eig) = SymmetricEigen::try_new(self.c.clone(), f64::EPSILON, 10_000 * n) else {
            self.numerical_error = true;
            return;
        };
        let max_ev = eig.eigenvalues.max();
        if !(max_ev > 0.0 && max_ev.is_finite()) {
            self.numerical_error = true;
            return;
        }
        // Rounding may leave tiny negative eigenvalues; such a C is ill-conditioned anyway
        // and the condition test ends the run.
        let floor = max_ev * 1e-20;
        self.d = eig.eigenvalues.map(|v| v.max(floor).sqrt());
        self.b = eig.eigenvectors;
        self.bd = self.b.clone();
        for (j, &dj) in self.d.iter().enumerate() {
            self.bd.column_mut(j).scale_mut(dj);
        }
    }

    /// Run-level termination tests (tutorial appendix B.3 and pycma), after an update.
    fn check(&self, f: &[f64], cfg: &CmaesConfig) -> Option<Termination> {
        if self.numerical_error {
            return Some(Termination::NumericalError);
        }
        if let Some(cap) = self.eval_cap {
            if self.evaluations >= cap {
                return Some(Termination::RunBudget);
            }
        }
        let n = self.mean.len();
        if self.fun_hist.len() >= self.p.hist_len {
            let (lo, hi) = min_max(self.fun_hist.iter().copied());
            let hist_range = hi - lo;
            let (glo, ghi) = min_max(f.iter().copied());
            let range = hi.max(ghi) - lo.min(glo);
            if range < cfg.tol_fun {
                return Some(Termination::TolFun);
            }
            if hist_range < cfg.tol_fun_hist {
                return Some(Termination::TolFunHist);
            }
        }
        let tolx = (0..n).all(|i| {
            self.sigma * self.c[(i, i)].max(0.0).sqrt() < cfg.tol_x
                && self.sigma * self.pc[i].abs() < cfg.tol_x
        });
        if tolx {
            return Some(Termination::TolX);
        }
        let d_max = self.d.max();
        let d_min = self.d.min();
        if self.sigma * d_max > cfg.tol_up_x * self.sigma0 {
            return Some(Termination::TolUpX);
        }
        if (d_max / d_min).powi(2) > cfg.tol_condition {
            return Some(Termination::ConditionCov);
        }
        let axis = (self.generation % n as u64) as usize;
        let step = 0.1 * self.sigma * self.d[axis];
        if (0..n).all(|i| self.mean[i] + step * self.b[(i, axis)] == self.mean[i]) {
            return Some(Termination::NoEffectAxis);
        }
        if (0..n).any(|i| {
            self.mean[i] + 0.2 * self.sigma * self.c[(i, i)].max(0.0).sqrt() == self.mean[i]
        }) {
            return Some(Termination::NoEffectCoord);
        }
        if self.stagnated() {
            return Some(Termination::Stagnation);
        }
        None
    }

    /// Stagnation (tutorial appendix B.3): over a window of the last 20% of the generations
    /// (at least `120 + 30 n / λ`, at most 20 000), the median of the most recent 30% of
    /// both the best and the median values is not better than that of the first 30%.
    fn stagnated(&self) -> bool {
        let gens = self.generation as usize;
        if gens < self.p.stagnation_min {
            return false;
        }
        let window = (gens / 5)
            .max(self.p.stagnation_min)
            .min(STAGNATION_MAX_WINDOW)
            .min(self.stag_best.len());
        let part = ((window as f64 * 0.3) as usize).max(1);
        let stalled = |hist: &VecDeque<f64>| {
            let start = hist.len() - window;
            let first: Vec<f64> = hist.range(start..start + part).copied().collect();
            let last: Vec<f64> = hist.range(hist.len() - part..).copied().collect();
            median(first) <= median(last)
        };
        stalled(&self.stag_best) && stalled(&self.stag_median)
    }
}

fn min_max(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

fn median(mut v: Vec<f64>) -> f64 {
    let k = v.len() / 2;
    let (_, m, _) = v.select_nth_unstable_by(k, f64::total_cmp);
    *m
}

// ---------------------------------------------------------------------------------------
// The optimizer
// ---------------------------------------------------------------------------------------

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
/// [`minimize_with_state`](Cmaes::minimize_with_state). See the [module
/// documentation](self) for the algorithm.
pub struct Cmaes {
    n: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    width: Vec<f64>,
    config: CmaesConfig,
    default_lambda: usize,
    max_population: usize,
    rng: Rng,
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
    /// BIPOP accounting: evaluations spent in the small regime (first run included) and in
    /// the large regime, and the last large population.
    evals_small: u64,
    evals_large: u64,
    large_lambda: usize,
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
        let n = lower.len();
        if n == 0 {
            return Err(CmaesError::EmptyBounds);
        }
        if upper.len() != n {
            return Err(CmaesError::DimensionMismatch {
                what: "upper bounds",
                expected: n,
                found: upper.len(),
            });
        }
        let mut width = Vec::with_capacity(n);
        for (index, (&lo, &hi)) in lower.iter().zip(upper).enumerate() {
            if !lo.is_finite() || !hi.is_finite() || !(hi - lo).is_finite() {
                return Err(CmaesError::NonFiniteBound {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            if lo >= hi {
                return Err(CmaesError::EmptyInterval {
                    index,
                    lower: lo,
                    upper: hi,
                });
            }
            width.push(hi - lo);
        }
        if config.max_evals == 0 {
            return Err(CmaesError::ZeroBudget);
        }
        if !(config.initial_sigma.is_finite() && config.initial_sigma > 0.0) {
            return Err(CmaesError::InvalidSigma {
                sigma: config.initial_sigma,
            });
        }
        let default_lambda = 4 + (3.0 * (n as f64).ln()).floor() as usize;
        let lambda = config.population_size.unwrap_or(default_lambda);
        if lambda < 2 {
            return Err(CmaesError::InvalidPopulation {
                population_size: lambda,
            });
        }
        for (name, value) in [
            ("tol_fun", config.tol_fun),
            ("tol_fun_hist", config.tol_fun_hist),
            ("tol_x", config.tol_x),
            ("tol_up_x", config.tol_up_x),
            ("tol_condition", config.tol_condition),
        ] {
            if value.is_nan() || value < 0.0 {
                return Err(CmaesError::InvalidTolerance { name, value });
            }
        }
        if let Some(target) = config.target_f {
            if target.is_nan() {
                return Err(CmaesError::InvalidTolerance {
                    name: "target_f",
                    value: target,
                });
            }
        }
        let mean = match &config.initial_mean {
            None => DVector::from_element(n, 0.5),
            Some(m) => {
                if m.len() != n {
                    return Err(CmaesError::DimensionMismatch {
                        what: "initial mean",
                        expected: n,
                        found: m.len(),
                    });
                }
                let mut g = DVector::zeros(n);
                for (index, &value) in m.iter().enumerate() {
                    let (lo, hi) = (lower[index], upper[index]);
                    if !(value >= lo && value <= hi) {
                        return Err(CmaesError::MeanOutsideBox {
                            index,
                            value,
                            lower: lo,
                            upper: hi,
                        });
                    }
                    g[index] = from_unit((value - lo) / width[index]);
                }
                g
            }
        };
        let max_population = config
            .max_population
            .unwrap_or((10 * n * n).max(8 * default_lambda))
            .max(lambda);
        let run = RunState::new(0, Regime::Initial, lambda, mean, config.initial_sigma, None);
        Ok(Self {
            n,
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            width,
            config: config.clone(),
            default_lambda: lambda,
            max_population,
            rng: Rng::new(config.seed),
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
            evals_small: 0,
            evals_large: 0,
            large_lambda: lambda,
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
        self.to_user(self.run.mean.as_slice())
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

    /// Maps a genotype point to user coordinates, inside the box.
    fn to_user(&self, g: &[f64]) -> Vec<f64> {
        g.iter()
            .zip(self.lower.iter().zip(&self.upper).zip(&self.width))
            .map(|(&gi, ((&lo, &hi), &w))| (lo + w * to_unit(gi)).clamp(lo, hi))
            .collect()
    }

    fn candidate(&self, y: nalgebra::DVectorView<'_, f64>) -> Vec<f64> {
        let g: Vec<f64> = self
            .run
            .mean
            .iter()
            .zip(y.iter())
            .map(|(m, yi)| m + self.run.sigma * yi)
            .collect();
        self.to_user(&g)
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
        let n = self.n;
        let remaining = self.config.max_evals - self.evaluations;
        let k = (self.run.p.lambda as u64).min(remaining) as usize;
        let mut z = DMatrix::<f64>::zeros(n, k);
        for v in z.iter_mut() {
            *v = self.rng.normal();
        }
        let mut y = DMatrix::<f64>::zeros(n, k);
        y.gemm(1.0, &self.run.bd, &z, 0.0);
        let mut xs = Vec::with_capacity(k);
        let mut infeasible = 0;
        for j in 0..k {
            let mut x = self.candidate(y.column(j));
            if let Some(feasible) = &self.constraint {
                let mut tries = 0;
                let mut ok = feasible(&x);
                while !ok && tries < self.config.max_resamples {
                    tries += 1;
                    for v in z.column_mut(j).iter_mut() {
                        *v = self.rng.normal();
                    }
                    let yj = &self.run.bd * z.column(j);
                    y.set_column(j, &yj);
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
        match self.run.regime {
            Regime::Initial | Regime::Small => self.evals_small += self.run.evaluations,
            Regime::Large => self.evals_large += self.run.evaluations,
        }
    }

    /// Ends the current run for `reason` and starts the next one, if the strategy restarts.
    fn end_run(&mut self, reason: Termination) {
        if self.config.restart == RestartStrategy::None {
            self.finish(reason);
            return;
        }
        self.book_run();
        self.runs.push(self.run.summary(Some(reason)));
        let index = self.run.index + 1;
        let sigma0 = self.config.initial_sigma;
        let small =
            self.config.restart == RestartStrategy::Bipop && self.evals_small < self.evals_large;
        let (regime, lambda, sigma, cap) = if small {
            let u = self.rng.uniform();
            let ratio = self.large_lambda as f64 / self.default_lambda as f64;
            let lambda = ((self.default_lambda as f64 * ratio.powf(u * u)).floor() as usize)
                .max(self.default_lambda);
            let sigma = sigma0 * 10f64.powf(-2.0 * self.rng.uniform());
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
        let mean = DVector::from_fn(self.n, |_, _| from_unit(self.rng.uniform()));
        self.run = RunState::new(index, regime, lambda, mean, sigma, cap);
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

    /// Like [`minimize`](Self::minimize), with per-worker state: `init` builds a state
    /// (e.g. a simulator) for each rayon work item split through `map_init`, and
    /// `objective` borrows it mutably; a state is never shared between threads at once.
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

/// Minimizes with per-worker state (one simulator per rayon work split).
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_transform_is_inside_continuous_and_inverted() {
        for i in -2000..=2000 {
            let g = i as f64 * 0.0037;
            let u = to_unit(g);
            assert!((0.0..=1.0).contains(&u));
            let u2 = to_unit(g + 1e-9);
            assert!((u2 - u).abs() <= 1.1e-9, "continuity at {g}");
        }
        for i in 0..=100 {
            let u = i as f64 / 100.0;
            assert!((to_unit(from_unit(u)) - u).abs() < 1e-14);
        }
        assert_eq!(to_unit(-MARGIN), 0.0);
        assert_eq!(to_unit(1.0 + MARGIN), 1.0);
        assert_eq!(to_unit(0.3), 0.3);
    }

    #[test]
    fn rng_is_reproducible_and_normal() {
        let mut a = Rng::new(42);
        let mut b = Rng::new(42);
        let n = 200_000;
        let mut sum = 0.0;
        let mut sq = 0.0;
        for _ in 0..n {
            let x = a.normal();
            assert_eq!(x.to_bits(), b.normal().to_bits());
            sum += x;
            sq += x * x;
        }
        let mean = sum / n as f64;
        let var = sq / n as f64 - mean * mean;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
            "{mean} {var}"
        );
    }

    #[test]
    fn weights_follow_the_tutorial() {
        let p = Params::new(10, 10);
        assert_eq!(p.mu, 5);
        let pos: f64 = p.weights[..5].iter().sum();
        assert!((pos - 1.0).abs() < 1e-12);
        assert!(p.weights[5..].iter().all(|&w| w <= 0.0));
        assert!(p.weights.windows(2).all(|w| w[0] >= w[1]));
        assert!(p.mueff > 3.0 && p.mueff < 3.3);
    }
}
