//! Fabrication view: what a real spring for each rod has to do over the gait cycle.

use crate::sim::{Outputs, Simulator};
use serde::{Deserialize, Serialize};

/// One spring's requirements.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpringSpec {
    /// Rod number (1-based).
    pub rod: usize,
    /// Stiffness (N/m).
    pub k_n_per_m: f64,
    /// Unstretched length L0 (m).
    pub unstretched_length_m: f64,
    /// L0 < 0: works as a cable over a pulley at the anchor (always in tension).
    pub needs_pulley: bool,
    /// Tension ever below zero: the spring must also push (a guided compression spring).
    pub ever_pushes: bool,
    /// Length range over the run (m).
    pub length_range_m: [f64; 2],
    /// Tension range over the run (N, negative = compression).
    pub tension_range_n: [f64; 2],
    /// Largest |tension| (N).
    pub peak_force_n: f64,
}

/// Spring requirements from a recorded run (rods with k = 0 are skipped).
pub fn springs(sim: &Simulator, rows: &[Outputs]) -> Vec<SpringSpec> {
    let dev = sim.device();
    dev.rods
        .iter()
        .enumerate()
        .filter(|(_, r)| r.k > 0.0)
        .map(|(i, r)| {
            let (mut lmin, mut lmax, mut tmin, mut tmax) = (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            );
            for o in rows {
                let s = &o.springs[i];
                lmin = lmin.min(s.length_m);
                lmax = lmax.max(s.length_m);
                tmin = tmin.min(s.tension_n);
                tmax = tmax.max(s.tension_n);
            }
            SpringSpec {
                rod: i + 1,
                k_n_per_m: r.k,
                unstretched_length_m: r.l0,
                needs_pulley: r.l0 < 0.0,
                ever_pushes: tmin < 0.0,
                length_range_m: [lmin, lmax],
                tension_range_n: [tmin, tmax],
                peak_force_n: tmin.abs().max(tmax.abs()),
            }
        })
        .collect()
}
