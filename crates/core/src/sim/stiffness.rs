//! How fast a design's fastest linear mode can be: a bound on the largest |λ| (1/s) of the
//! right-hand side's Jacobian J = ∂(q̇, q̈)/∂(q, q̇) along the reference motion. RK4 resolves a
//! mode only while h·|λ| stays well inside its stability region (|hλ| ≲ 2.8), so the
//! optimizer's search step (`DesignProblem::with_search_step`) is used only for
//! designs whose bound allows it (docs/MODEL.md, "Search step").
//!
//! J = [[0, I], [A, B]] with A = ∂q̈/∂q (1/s²) and B = ∂q̈/∂q̇ (1/s), exact (the kernel in
//! [`Dual6`], seeded with the identity at the state). An eigenvector (v, λv) of J has
//! λ²v = A v + λ B v, so in any induced norm |λ|² ≤ ‖A‖ + |λ|‖B‖, i.e.
//! |λ| ≤ (‖B‖ + √(‖B‖² + 4‖A‖))/2: an upper bound on every eigenvalue, from the row sums of A
//! and B (the ∞-norm), with no eigen-decomposition. On the study's optima it lies 1.0–1.4×
//! above the largest |λ|. It is taken at [`RATE_SAMPLES`] instants, each the middle of a
//! quarter cycle (two per stance side, away from the switches), at the reference state
//! (q_d(t), q̇_d(t)), with the design's springs, dampers and masses and the patient's share of
//! the healthy hip torque.

use crate::model::dual::Dual6;
use crate::model::error::ModelError;
use crate::model::kinematics::Side;
use crate::sim::{SimContext, Simulator, TimeSample};
use nalgebra::{Matrix3, Vector3};

/// Instants of the cycle at which the bound is taken.
pub const RATE_SAMPLES: usize = 4;

/// The ∞-norm (largest row sum of moduli) of a 3×3 matrix.
fn norm_inf(m: &Matrix3<f64>) -> f64 {
    (0..3)
        .map(|i| m.row(i).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The bound (1/s) on every |λ| of J = [[0, I], [A, B]] (the module's doc).
pub fn rate_bound_per_s(a_per_s2: &Matrix3<f64>, b_per_s: &Matrix3<f64>) -> f64 {
    let (na, nb) = (norm_inf(a_per_s2), norm_inf(b_per_s));
    0.5 * (nb + (nb * nb + 4.0 * na).sqrt())
}

impl Simulator {
    /// The blocks (A = ∂q̈/∂q in 1/s², B = ∂q̈/∂q̇ in 1/s) of the right-hand side's Jacobian at
    /// time `t_s` of the canonical grid's cycle (stance by half cycle), at the reference state.
    pub fn rhs_jacobian_blocks(
        &self,
        t_s: f64,
    ) -> Result<(Matrix3<f64>, Matrix3<f64>), ModelError> {
        let model = self.model();
        let half = (t_s / (0.5 * model.period())).floor() as i64;
        self.blocks_at(&model.time_sample(t_s, Side::of_half_cycle(half)))
    }

    /// [`Simulator::rhs_jacobian_blocks`] at the time sample `ts`.
    fn blocks_at(&self, ts: &TimeSample) -> Result<(Matrix3<f64>, Matrix3<f64>), ModelError> {
        let q = Vector3::from_fn(|i, _| Dual6::variable(ts.q_d[i], i));
        let qd = Vector3::from_fn(|i, _| Dual6::variable(ts.qd_d[i], i + 3));
        let tau = ts.tau_d * self.ability();
        let qdd = self
            .model()
            .forward_min(self.device(), ts, &q, &qd, &tau, 0.0, 0.0)?;
        let a = Matrix3::from_fn(|i, j| qdd[i].eps[j]);
        let b = Matrix3::from_fn(|i, j| qdd[i].eps[j + 3]);
        Ok((a, b))
    }

    /// The bound (1/s) on the fastest linear rate of the design over one cycle: the largest
    /// of [`rate_bound_per_s`] at the [`RATE_SAMPLES`] instants (the module's doc). An error
    /// when the right-hand side fails there (a collapsed spring, a singular balance) or the
    /// bound is not finite.
    pub fn fastest_rate_bound_per_s(&self) -> Result<f64, ModelError> {
        let period = self.model().period();
        let table = self.context().table.as_ref();
        let mut rate: f64 = 0.0;
        for k in 0..RATE_SAMPLES {
            let t_s = (k as f64 + 0.5) * period / RATE_SAMPLES as f64;
            let half = (t_s / (0.5 * period)).floor() as i64;
            // The gait table's sample at the step nearest below t_s when there is a table (the
            // optimizer's case; the instants only need to be spread over the cycle).
            let ts = match table {
                Some(tab) => {
                    let into_half = t_s / (0.5 * period) - half as f64;
                    let step = ((into_half * tab.steps_per_half as f64) as usize)
                        .min(tab.steps_per_half - 1);
                    tab.step(half, step)[0]
                }
                None => self.model().time_sample(t_s, Side::of_half_cycle(half)),
            };
            let (a, b) = self.blocks_at(&ts)?;
            rate = rate.max(rate_bound_per_s(&a, &b));
        }
        if rate.is_finite() {
            Ok(rate)
        } else {
            Err(ModelError::NotFinite {
                name: "fastest_rate_bound_per_s".into(),
                value: rate,
            })
        }
    }
}

/// Whether RK4 at the largest step of `ctx` resolves a design whose
/// [`Simulator::fastest_rate_bound_per_s`] is `rate_per_s`: h·rate ≤ `max_h_rate`.
pub fn step_resolves(ctx: &SimContext, rate_per_s: f64, max_h_rate: f64) -> bool {
    ctx.config.max_step_s * rate_per_s <= max_h_rate
}
