//! One-at-a-time sensitivity (the paper's Table 3 analysis): rod 1's values perturbed by ± their
//! tolerance, one at a time.

use std::sync::Arc;

use pelvic_core::model::device::Design;
use pelvic_core::quantity::{DesignValue, RodValue};
use pelvic_core::sim::{SimContext, Simulator};

use crate::results::SensitivityRow;
pub use pelvic_core::analysis::tolerance::{perturbed, TABLE3_TOLERANCE};

/// One cycle of `design` at pelvic `ability`: the RMS errors ψ, θ, φ (deg) and whether it failed
/// (NaN errors when the simulator rejects the design).
pub(super) fn rms_of(ctx: &Arc<SimContext>, design: &Design, ability: f64) -> ([f64; 3], bool) {
    match Simulator::new(ctx.clone(), design, ability, 0.0) {
        Ok(mut s) => {
            let r = s.run_cycles(1, None);
            (r.total.rms_deg, r.failure.is_some())
        }
        Err(_) => ([f64::NAN; 3], true),
    }
}

/// Rod 1's nine values of `d0`, each perturbed by ± its Table 3 tolerance, one cycle each.
pub(super) fn one_at_a_time(
    ctx: &Arc<SimContext>,
    d0: &Design,
    ability: f64,
    bw_n: f64,
) -> Vec<SensitivityRow> {
    (0..9)
        .map(|p| {
            let tol = TABLE3_TOLERANCE[p];
            let (plus, dp) = rms_of(ctx, &perturbed(d0, &[(p, tol)], bw_n), ability);
            let (minus, dm) = rms_of(ctx, &perturbed(d0, &[(p, -tol)], bw_n), ability);
            SensitivityRow {
                parameter: DesignValue::Rod(0, RodValue::ALL[p]).name(),
                tolerance: tol,
                plus_rms_deg: plus,
                minus_rms_deg: minus,
                diverged: [dp, dm],
            }
        })
        .collect()
}
