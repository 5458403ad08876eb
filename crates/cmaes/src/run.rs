//! One CMA-ES run in genotype coordinates: sampling, the update of the distribution
//! (active CMA, cumulative step-size adaptation, lazy eigendecomposition) and the run-level
//! termination criteria.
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
//!   longer dominates, and the optimizer's overhead stays near 9–12 µs of CPU per
//!   evaluation (see `benches/cmaes.rs` and the README), while `C` changes by less than 1% between two
//!   decompositions. Samples are drawn with the (possibly stale) factor, and the updates
//!   use the very same factor, so the algorithm stays consistent: `C^{-1/2} y = B z`
//!   exactly.
//!
//! A run ends on the termination criteria of the tutorial's appendix B.3 and of pycma (see
//! `Termination`): `TolFun`, `TolFunHist`, `TolX`, `TolUpX`, stagnation, condition number
//! of `C` above `tol_condition`, no effect of an axis or of a coordinate.

use std::collections::VecDeque;

use nalgebra::{DMatrix, DVector, DVectorView, SymmetricEigen};

use crate::config::CmaesConfig;
use crate::params::Params;
use crate::result::{Regime, RunSummary, Termination};
use crate::rng::Xoshiro256;

/// Longest history (generations) kept for the stagnation test (tutorial appendix B.3).
const STAGNATION_MAX_WINDOW: usize = 20_000;

/// State of one CMA-ES run, in genotype coordinates.
#[derive(Debug, Clone)]
pub(crate) struct RunState {
    /// Index of the run: 0 for the first run, `k` for the `k`-th restart.
    pub(crate) index: usize,
    /// Restart regime of the run.
    pub(crate) regime: Regime,
    /// Strategy parameters for this run's dimension and population.
    pub(crate) p: Params,
    /// Mean of the search distribution (genotype).
    pub(crate) mean: DVector<f64>,
    /// Step size σ, as a fraction of the box width.
    pub(crate) sigma: f64,
    /// Initial step size of the run.
    sigma0: f64,
    /// Covariance matrix `C = B D² Bᵀ`.
    c: DMatrix<f64>,
    /// Eigenvectors of `C` at the last decomposition.
    b: DMatrix<f64>,
    /// Square roots of the eigenvalues of `C` at the last decomposition.
    d: DVector<f64>,
    /// `B · diag(D)`, the sampling factor.
    bd: DMatrix<f64>,
    /// Evolution path of the covariance matrix.
    pc: DVector<f64>,
    /// Conjugate evolution path of the step size.
    ps: DVector<f64>,
    /// Completed (updating) generations.
    generation: u64,
    /// Generations including a truncated last one.
    pub(crate) generations_seen: u64,
    /// Generation of the last eigendecomposition.
    last_eigen: u64,
    /// Objective evaluations of this run.
    pub(crate) evaluations: u64,
    /// Evaluation budget of a BIPOP small run.
    eval_cap: Option<u64>,
    /// Best value found in this run.
    pub(crate) best_f: f64,
    /// `C` or `σ` became non-finite, or the eigensolver failed.
    numerical_error: bool,
    /// Best value of each recent generation, for `TolFun` / `TolFunHist`.
    fun_hist: VecDeque<f64>,
    /// Best and median values per generation, for the stagnation test.
    stag_best: VecDeque<f64>,
    stag_median: VecDeque<f64>,
}

impl RunState {
    /// A fresh run: identity covariance, zero paths, population `lambda`, mean and step
    /// size as given, and an evaluation budget `eval_cap` for a BIPOP small run.
    pub(crate) fn new(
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

    /// The run's summary as reported in the result.
    pub(crate) fn summary(&self, termination: Option<Termination>) -> RunSummary {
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

    /// Draws `k` standard normal vectors `z` (the columns of an n×k matrix, filled in
    /// column-major order) and their images `y = B D z` under the current factor.
    pub(crate) fn sample(&self, rng: &mut Xoshiro256, k: usize) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.mean.len();
        let mut z = DMatrix::<f64>::zeros(n, k);
        for v in z.iter_mut() {
            *v = rng.normal();
        }
        let mut y = DMatrix::<f64>::zeros(n, k);
        y.gemm(1.0, &self.bd, &z, 0.0);
        (z, y)
    }

    /// Draws column `j` of `z` afresh and recomputes column `j` of `y` (resampling of a
    /// candidate rejected by the feasibility hook).
    pub(crate) fn resample(
        &self,
        rng: &mut Xoshiro256,
        z: &mut DMatrix<f64>,
        y: &mut DMatrix<f64>,
        j: usize,
    ) {
        for v in z.column_mut(j).iter_mut() {
            *v = rng.normal();
        }
        let yj = &self.bd * z.column(j);
        y.set_column(j, &yj);
    }

    /// Genotype `m + σ y` of the candidate with sample `y`.
    pub(crate) fn genotype(&self, y: DVectorView<'_, f64>) -> Vec<f64> {
        self.mean
            .iter()
            .zip(y.iter())
            .map(|(m, yi)| m + self.sigma * yi)
            .collect()
    }

    /// One CMA-ES update from a complete generation: `z` (n×λ) standard normal samples,
    /// `y = B D z`, `f` their sanitized values (no NaN).
    pub(crate) fn update(&mut self, z: &DMatrix<f64>, y: &DMatrix<f64>, f: &[f64]) {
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
    pub(crate) fn check(&self, f: &[f64], cfg: &CmaesConfig) -> Option<Termination> {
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

/// Smallest and largest of `values` (`(+∞, −∞)` if there are none).
fn min_max(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// Upper median of a non-empty list.
fn median(mut v: Vec<f64>) -> f64 {
    let k = v.len() / 2;
    let (_, m, _) = v.select_nth_unstable_by(k, f64::total_cmp);
    *m
}
