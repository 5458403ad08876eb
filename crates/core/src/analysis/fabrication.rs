//! Fabrication view: what a real spring, and a real damper (docs/MODEL.md §9.1), for each rod has
//! to do over the gait cycle.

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

/// One damper's requirements.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DamperSpec {
    /// Rod number (1-based).
    pub rod: usize,
    /// Damper coefficient c (N·s/m).
    pub c_n_s_per_m: f64,
    /// Largest |c·L̇| over the run (N).
    pub peak_force_n: f64,
    /// Largest |L̇| over the run (m/s): the stroke speed the damper must take.
    pub peak_speed_m_s: f64,
    /// Mean dissipated power c·L̇² over the run, trapezoidal in time (W).
    pub mean_power_w: f64,
}

/// Damper requirements from a recorded run (rods with c = 0 are skipped; an empty list for a
/// damper-free device).
pub fn dampers(sim: &Simulator, rows: &[Outputs]) -> Vec<DamperSpec> {
    sim.device()
        .rods
        .iter()
        .enumerate()
        .filter(|(_, r)| r.c > 0.0)
        .map(|(i, r)| {
            let power = |o: &Outputs| r.c * o.springs[i].length_rate_m_s.powi(2);
            let (mut energy_j, mut peak_speed) = (0.0, 0.0_f64);
            for w in rows.windows(2) {
                energy_j += 0.5 * (w[1].t - w[0].t) * (power(&w[0]) + power(&w[1]));
            }
            for o in rows {
                peak_speed = peak_speed.max(o.springs[i].length_rate_m_s.abs());
            }
            let duration_s = match (rows.first(), rows.last()) {
                (Some(a), Some(b)) if b.t > a.t => b.t - a.t,
                _ => 0.0,
            };
            DamperSpec {
                rod: i + 1,
                c_n_s_per_m: r.c,
                peak_force_n: r.c * peak_speed,
                peak_speed_m_s: peak_speed,
                mean_power_w: if duration_s > 0.0 {
                    energy_j / duration_s
                } else {
                    0.0
                },
            }
        })
        .collect()
}

/// Total mean dissipated power of the dampers (W).
pub fn total_damper_power_w(dampers: &[DamperSpec]) -> f64 {
    dampers.iter().fold(0.0, |p, d| p + d.mean_power_w)
}
