//! Integrator and objective settings of a run.

use crate::model::error::ModelError;
use crate::quantity::{self, CaseValue, Named};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The tracking "tunnel" of the objective (docs/MODEL.md §6): f = ∫ Σ_j ((q_j − q_dj)/d_j)^(n_j) dt.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tunnel {
    /// Half-widths d_j for (ψ, θ, φ) (rad).
    pub width_rad: [f64; 3],
    /// Exponents n_j (|x|^n is used, so odd exponents are allowed too).
    pub exponent: [i32; 3],
}

impl Default for Tunnel {
    fn default() -> Self {
        Tunnel {
            width_rad: [0.01, 0.005, 0.005],
            exponent: [6, 6, 6],
        }
    }
}

impl Tunnel {
    /// Integrand Σ_j |e_j/d_j|^n_j for tracking error `e` (rad).
    #[inline]
    pub fn integrand(&self, e: &Vector3<f64>) -> f64 {
        (0..3)
            .map(|j| (e[j] / self.width_rad[j]).abs().powi(self.exponent[j]))
            .sum()
    }
}

/// Integrator and run settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// Largest RK4 step (s). Default 7.2 ms, 1/100 of a half cycle at T = 1.44 s, from the
    /// convergence study in the README: about 1e-7 rad over one cycle of the Table 2 design
    /// against a tight run, under the 1e-6 rad goal with a margin for stiffer designs.
    pub max_step_s: f64,
    /// A run stops as diverged when |ψ|, |θ| or |φ| exceeds this (rad); default 60°.
    pub divergence_limit_rad: f64,
    /// Objective tunnel.
    pub tunnel: Tunnel,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            max_step_s: 0.0072,
            divergence_limit_rad: 60f64.to_radians(),
            tunnel: Tunnel::default(),
        }
    }
}

impl SimConfig {
    /// Check the settings against the admissible ranges of their [`CaseValue`]s.
    pub fn validate(&self) -> Result<(), ModelError> {
        let check =
            |q: CaseValue, j: usize, v: f64| quantity::check_admissible(Named::Case(q, j), v);
        check(CaseValue::MaxStep, 0, self.max_step_s)?;
        check(CaseValue::DivergenceLimit, 0, self.divergence_limit_rad)?;
        for j in 0..3 {
            check(CaseValue::TunnelWidth, j, self.tunnel.width_rad[j])?;
            check(
                CaseValue::TunnelExponent,
                j,
                f64::from(self.tunnel.exponent[j]),
            )?;
        }
        Ok(())
    }
}
