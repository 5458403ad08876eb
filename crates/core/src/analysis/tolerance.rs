//! The manufacturing tolerance model (the paper's Table 3): one definition shared by the
//! study's sensitivity analyses and the robustness check of a design.

use crate::model::device::Design;
use crate::quantity::{DesignValue, RodValue};
use bipop_cmaes::rng::SplitMix64;

/// Table 3 of the paper: tolerances (fraction of the value) for β, x_o, y_o, z_o, k, δ, m, d_m,
/// d_s, in the order of a rod's values in `Design::to_vec`. Table 3 has no damper: a damper
/// coefficient is taken as exact.
pub const TABLE3_TOLERANCE: [f64; 9] = [0.02, 0.03, 0.01, 0.05, 0.04, 0.02, 0.01, 0.03, 0.02];

/// Tolerance assumed for the support force (fraction; not in Table 3).
pub const SUPPORT_TOLERANCE: f64 = 0.01;

/// Scale the values of `base` at the indices of `changes` by (1 + fraction) and bring them back
/// into the bounds (body weight `bw_n`, N) and outside the keep-out.
pub fn perturbed(base: &Design, changes: &[(usize, f64)], bw_n: f64) -> Design {
    let mut v = base.to_vec();
    let n = base.rods.len();
    let (lo, hi) = Design::bounds(n, bw_n);
    for &(i, f) in changes {
        v[i] = (v[i] * (1.0 + f)).clamp(lo[i], hi[i]);
    }
    Design::from_slice(&v)
        .expect("same length")
        .pushed_out_of_keep_out()
}

/// One Monte Carlo draw of relative changes for a device of `rods` rods: every value uniform
/// within ± its tolerance, in design-vector order (no draw for the dampers, so a damper-free
/// design sees the same samples as before dampers existed).
pub fn random_changes(rng: &mut SplitMix64, rods: usize) -> Vec<(usize, f64)> {
    DesignValue::all(rods)
        .filter_map(|v| {
            let tol = match v {
                DesignValue::SupportForce => SUPPORT_TOLERANCE,
                DesignValue::Rod(_, RodValue::C) => return None,
                DesignValue::Rod(_, rv) => TABLE3_TOLERANCE[rv.index()],
            };
            Some((v.index(rods), tol * (2.0 * rng.uniform() - 1.0)))
        })
        .collect()
}
