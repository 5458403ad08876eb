//! Is the gait a design produces periodic and stable? Many cycles from the reference start,
//! and the Floquet multipliers of its periodic gait ([`crate::analysis::periodic`]), or of the
//! cycle map at the reference start when there is none.

use crate::analysis::periodic::{self, OrbitError};
use crate::model::Design;
use crate::sim::{SimContext, Simulator};
use nalgebra::Matrix6;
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
    /// det DP = Π λ at the same point (0 when there are no multipliers).
    #[serde(default)]
    pub det_dp: f64,
    /// A periodic orbit was found and all multipliers lie inside the unit circle.
    pub stable: bool,
}

impl Stability {
    /// The Floquet radius ρ of the periodic gait; `None` when no periodic gait was found (the
    /// `spectral_radius` field then holds the cycle map's radius at the reference start, or
    /// −1, which is no gait's radius and must not be shown as one).
    pub fn floquet_radius(&self) -> Option<f64> {
        (self.periodic_orbit_found && self.spectral_radius >= 0.0).then_some(self.spectral_radius)
    }

    /// ρ with its verdict for people: `0.931 stable`, `1.575 unstable`, or `no periodic gait
    /// found`.
    pub fn floquet_words(&self) -> String {
        match self.floquet_radius() {
            Some(r) if self.stable => format!("{r:.3} stable"),
            Some(r) => format!("{r:.3} unstable"),
            None => "no periodic gait found".into(),
        }
    }
}

/// Simulate `cycles` cycles from the reference start and analyse the cycle map.
pub fn analyze(ctx: &Arc<SimContext>, design: &Design, ability: f64, cycles: usize) -> Stability {
    analyze_warm(ctx, design, ability, cycles, None)
}

/// [`analyze`], the orbit search started at `warm` when given (the gait an optimizer's warm
/// start scored: [`periodic::find_warm`]).
pub fn analyze_warm(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    cycles: usize,
    warm: Option<&periodic::WarmStart>,
) -> Stability {
    let mut rms = Vec::new();
    let mut diverged_at_s = None;
    if let Ok(mut sim) = Simulator::new(ctx.clone(), design, ability, 0.0) {
        let s = sim.run_cycles(cycles, None);
        rms = s.per_cycle.iter().map(|c| c.rms_deg).collect();
        diverged_at_s = s.failure.as_ref().map(|_| s.duration_s);
    }
    // The periodic gait (analysis::periodic); without one, the multipliers of the cycle map
    // at the reference start, for scale.
    let found = periodic::find_warm(ctx, design, ability, warm);
    let (m, residual, offset, det_dp) = match &found {
        Ok(g) => (
            Some(Matrix6::from_fn(|i, j| g.monodromy[i][j])),
            g.residual,
            g.offset_from_reference,
            g.det_dp,
        ),
        Err(e) => {
            let at_ref = periodic::CycleMap::new(ctx, design, ability)
                .ok()
                .and_then(|map| {
                    let x = map.reference();
                    let px = map.apply(&x).ok()?;
                    map.jacobian_forward(&x, &px).ok()
                });
            let residual = match e {
                OrbitError::NotFound {
                    smallest_residual, ..
                } => *smallest_residual,
                _ => -1.0,
            };
            let det = at_ref.map_or(f64::NAN, |m| m.determinant());
            (at_ref, residual, -1.0, det)
        }
    };
    let found = found.is_ok();
    let (multipliers, spectral_radius) = match m {
        Some(m) => {
            let (mult, rho, _) = periodic::multipliers_of(&m);
            (mult, rho)
        }
        None => (Vec::new(), f64::NAN),
    };
    Stability {
        cycles,
        cycles_completed: rms.len(),
        rms_deg_per_cycle: rms,
        diverged_at_s,
        periodic_orbit_found: found,
        fixed_point_residual: if residual.is_finite() { residual } else { -1.0 },
        orbit_offset_from_reference: offset,
        multipliers,
        det_dp: if det_dp.is_finite() { det_dp } else { 0.0 },
        spectral_radius: if spectral_radius.is_finite() {
            spectral_radius
        } else {
            -1.0
        },
        stable: found && spectral_radius < 1.0,
    }
}
