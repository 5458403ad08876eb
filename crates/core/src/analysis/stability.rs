//! Is the gait a design produces periodic and stable? Many cycles, and the Floquet multipliers
//! of the cycle map (the monodromy matrix of the 6-state system, by central finite
//! differences), at its fixed point when Newton's method finds one.

use crate::model::Design;
use crate::sim::{SimContext, Simulator};
use nalgebra::{Matrix6, Vector6};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Stability report of one design.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stability {
    /// Cycles asked for.
    pub cycles: usize,
    /// Cycles completed before any divergence.
    pub cycles_completed: usize,
    /// RMS error per cycle, ψ, θ, φ (degrees).
    pub rms_deg_per_cycle: Vec<[f64; 3]>,
    /// Time of divergence (s), if any.
    pub diverged_at_s: Option<f64>,
    /// Whether Newton's method found a periodic orbit (fixed point of the cycle map).
    pub periodic_orbit_found: bool,
    /// |P(x) − x| at the point the multipliers were computed (rad, rad/s).
    pub fixed_point_residual: f64,
    /// Distance of the periodic orbit's start from the reference start (rad, rad/s).
    pub orbit_offset_from_reference: f64,
    /// Floquet multipliers (re, im), largest modulus first.
    pub multipliers: Vec<[f64; 2]>,
    /// Largest multiplier modulus: < 1 means a stable periodic gait.
    pub spectral_radius: f64,
    /// A periodic orbit was found and all multipliers lie inside the unit circle.
    pub stable: bool,
}

/// The cycle map: state at t0 = 0 → state one cycle later (`None` if the run fails).
fn cycle_map(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    x: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    let mut sim = Simulator::new(ctx.clone(), design, ability, 0.0).ok()?;
    sim.set_state(x.fixed_rows::<3>(0).into(), x.fixed_rows::<3>(3).into());
    sim.advance_to(ctx.model.period()).ok()?;
    Some(Vector6::from_row_slice(&sim.state6()))
}

/// Monodromy matrix ∂P/∂x by central differences (steps 1e-6 rad, 1e-5 rad/s).
fn monodromy(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    x: &Vector6<f64>,
) -> Option<Matrix6<f64>> {
    let mut m = Matrix6::zeros();
    for j in 0..6 {
        let h = if j < 3 { 1e-6 } else { 1e-5 };
        let mut xp = *x;
        let mut xm = *x;
        xp[j] += h;
        xm[j] -= h;
        let col = (cycle_map(ctx, design, ability, &xp)? - cycle_map(ctx, design, ability, &xm)?)
            / (2.0 * h);
        m.set_column(j, &col);
    }
    Some(m)
}

/// Simulate `cycles` cycles from the reference start and analyse the cycle map.
pub fn analyze(ctx: &Arc<SimContext>, design: &Design, ability: f64, cycles: usize) -> Stability {
    let mut rms = Vec::new();
    let mut diverged_at_s = None;
    if let Ok(mut sim) = Simulator::new(ctx.clone(), design, ability, 0.0) {
        let s = sim.run_cycles(cycles, None);
        rms = s.per_cycle.iter().map(|c| c.rms_deg).collect();
        diverged_at_s = s.failure.as_ref().map(|_| s.duration_s);
    }
    let g = ctx.model.gait.sample(0.0);
    let x_ref = Vector6::new(g.q_d.x, g.q_d.y, g.q_d.z, g.qd_d.x, g.qd_d.y, g.qd_d.z);
    // Newton on P(x) − x = 0 from the reference start.
    let mut x = x_ref;
    let mut found = false;
    let mut residual = f64::INFINITY;
    let mut jac = None;
    for _ in 0..10 {
        let (Some(px), Some(m)) = (
            cycle_map(ctx, design, ability, &x),
            monodromy(ctx, design, ability, &x),
        ) else {
            break;
        };
        let r = px - x;
        residual = r.norm();
        jac = Some(m);
        if residual < 1e-9 {
            found = true;
            break;
        }
        let Some(step) = (m - Matrix6::identity()).lu().solve(&(-r)) else {
            break;
        };
        // Damped: never jump more than 0.2 (rad, rad/s) at once.
        let scale = (0.2 / step.amax()).min(1.0);
        x += step * scale;
    }
    let m = if found {
        jac
    } else {
        monodromy(ctx, design, ability, &x_ref)
    };
    let mut multipliers: Vec<[f64; 2]> = m
        .map(|m| {
            m.complex_eigenvalues()
                .iter()
                .map(|c| [c.re, c.im])
                .collect()
        })
        .unwrap_or_default();
    multipliers.sort_by(|a, b| b[0].hypot(b[1]).total_cmp(&a[0].hypot(a[1])));
    let spectral_radius = multipliers
        .first()
        .map(|c| c[0].hypot(c[1]))
        .unwrap_or(f64::INFINITY);
    Stability {
        cycles,
        cycles_completed: rms.len(),
        rms_deg_per_cycle: rms,
        diverged_at_s,
        periodic_orbit_found: found,
        fixed_point_residual: if residual.is_finite() { residual } else { -1.0 },
        orbit_offset_from_reference: if found { (x - x_ref).norm() } else { -1.0 },
        multipliers,
        spectral_radius: if spectral_radius.is_finite() {
            spectral_radius
        } else {
            -1.0
        },
        stable: found && spectral_radius < 1.0,
    }
}
