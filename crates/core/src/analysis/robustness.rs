//! The robustness check of a design (docs/MODEL.md §9.3, outside the objective): its periodic gait
//! and multipliers; the 62 perturbed starts (12 on the axes, ±2° per angle and ±10°/s per
//! rate, and 50 seeded random ones in that box) and whether each returns to within 0.1° of x*
//! at the heel strike ending the 20th cycle with no divergence on the way; 100 cycles from the
//! reference start with the RMS of the last one; ρ at ±5 % stride time; and a Monte Carlo over
//! the Table 3 tolerances (the share of samples with ρ < 1). Runs are independent and
//! evaluated in parallel (rayon), each with its own simulator: the results do not depend on the
//! thread count.

use crate::analysis::periodic::{self, PeriodicGait};
use crate::analysis::tolerance;
use crate::case::Case;
use crate::model::{Design, ModelError};
use crate::quantity::CaseValue;
use crate::sim::{SimContext, Simulator};
use bipop_cmaes::rng::SplitMix64;
use nalgebra::Vector3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The settings of a check (the defaults are docs/MODEL.md §9.3's).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobustnessSpec {
    /// Perturbation of each angle (rad): 2°.
    pub angle_rad: f64,
    /// Perturbation of each rate (rad/s): 10°/s.
    pub rate_rad_s: f64,
    /// Random starts inside the box besides the 12 axis ones.
    pub random_starts: usize,
    /// Cycles a perturbed start has to return.
    pub return_cycles: usize,
    /// How close every angle must be to x*'s after them (rad): 0.1°.
    pub return_tol_rad: f64,
    /// Cycles of the long run from the reference start.
    pub long_cycles: usize,
    /// Relative change of the stride time (±).
    pub stride_change: f64,
    /// Monte Carlo samples over the Table 3 tolerances.
    pub tolerance_samples: usize,
    /// Seed of the random starts and the Monte Carlo.
    pub seed: u64,
}

impl Default for RobustnessSpec {
    fn default() -> Self {
        RobustnessSpec {
            angle_rad: 2f64.to_radians(),
            rate_rad_s: 10f64.to_radians(),
            random_starts: 50,
            return_cycles: 20,
            return_tol_rad: 0.1f64.to_radians(),
            long_cycles: 100,
            stride_change: 0.05,
            tolerance_samples: 100,
            seed: 1,
        }
    }
}

/// One perturbed start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PerturbedStart {
    /// The perturbation of x* (rad, rad/s).
    pub delta: [f64; 6],
    /// Whether it returned (every angle within the tolerance of x*'s, no divergence).
    pub returned: bool,
    /// Cycles completed (≤ the return cycles).
    pub cycles_completed: usize,
    /// |q − q*| per angle at the heel strike after each completed cycle (degrees).
    pub error_deg_per_cycle: Vec<[f64; 3]>,
}

/// ρ of the design at one stride time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrideVariant {
    /// Stride time (s).
    pub stride_time_s: f64,
    /// Floquet radius of its periodic gait; `None` without one.
    pub spectral_radius: Option<f64>,
}

/// The report of [`check`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Robustness {
    /// The settings used.
    pub spec: RobustnessSpec,
    /// The periodic gait (x*, multipliers, det DP, …); `None` without one.
    pub gait: Option<PeriodicGait>,
    /// Why there is none.
    pub orbit_error: Option<String>,
    /// Perturbed starts that returned, of `starts.len()` (62 by default; 0 without a gait).
    pub returned: usize,
    /// The perturbed starts.
    pub starts: Vec<PerturbedStart>,
    /// Cycles completed of the long run from the reference start.
    pub long_run_cycles_completed: usize,
    /// Cycles of the long run.
    pub long_run_cycles: usize,
    /// RMS error of the last completed cycle of the long run, ψ, θ, φ (degrees); `None` when
    /// not one cycle completed.
    pub long_run_last_rms_deg: Option<[f64; 3]>,
    /// ρ at (1 − change)·T and (1 + change)·T.
    pub stride: Vec<StrideVariant>,
    /// Monte Carlo samples over the Table 3 tolerances.
    pub tolerance_samples: usize,
    /// Their share with a periodic gait of ρ < 1 (`None` without samples).
    pub tolerance_stable_share: Option<f64>,
}

/// The 12 axis perturbations and `n` seeded random ones in the box ±(angle, rate).
pub fn perturbations(spec: &RobustnessSpec) -> Vec<[f64; 6]> {
    let scale = |i: usize| {
        if i < 3 {
            spec.angle_rad
        } else {
            spec.rate_rad_s
        }
    };
    let mut out = Vec::with_capacity(12 + spec.random_starts);
    for i in 0..6 {
        for sign in [1.0, -1.0] {
            let mut d = [0.0; 6];
            d[i] = sign * scale(i);
            out.push(d);
        }
    }
    let mut rng = SplitMix64::new(spec.seed ^ 0xBA51);
    for _ in 0..spec.random_starts {
        out.push(std::array::from_fn(|i| {
            scale(i) * (2.0 * rng.uniform() - 1.0)
        }));
    }
    out
}

/// Run `spec.return_cycles` cycles of `proto` (a simulator at t0) from x* + `delta`.
fn perturbed_start(
    proto: &Simulator,
    x: &[f64; 6],
    delta: &[f64; 6],
    spec: &RobustnessSpec,
) -> PerturbedStart {
    let mut sim = proto.clone();
    let s: [f64; 6] = std::array::from_fn(|i| x[i] + delta[i]);
    sim.set_state(
        Vector3::new(s[0], s[1], s[2]),
        Vector3::new(s[3], s[4], s[5]),
    );
    let period = sim.model().period();
    let mut errors = Vec::new();
    for c in 1..=spec.return_cycles {
        if sim.advance_to(c as f64 * period).is_err() {
            break;
        }
        let q = sim.q();
        errors.push([0, 1, 2].map(|j| (q[j] - x[j]).abs().to_degrees()));
    }
    let returned = errors.len() == spec.return_cycles
        && errors
            .last()
            .is_some_and(|e| e.iter().all(|v| v.to_radians() <= spec.return_tol_rad));
    PerturbedStart {
        delta: *delta,
        returned,
        cycles_completed: errors.len(),
        error_deg_per_cycle: errors,
    }
}

/// The robustness check of `design` at pelvic `ability` in `case`.
pub fn check(
    case: &Case,
    design: &Design,
    ability: f64,
    spec: &RobustnessSpec,
) -> Result<Robustness, ModelError> {
    check_warm(case, design, ability, spec, None)
}

/// [`check`], the design's gait sought from `warm` first when given
/// ([`periodic::find_warm`]: the gait an optimizer's warm-started search scored; a design can
/// have several). The stride-time variants and the tolerance samples are other designs and
/// cases: their gaits are sought from the reference start.
pub fn check_warm(
    case: &Case,
    design: &Design,
    ability: f64,
    spec: &RobustnessSpec,
    warm: Option<&periodic::WarmStart>,
) -> Result<Robustness, ModelError> {
    let ctx = case.context(true)?;
    let proto = Simulator::new(ctx.clone(), design, ability, 0.0)?;
    let found = periodic::find_warm(&ctx, design, ability, warm);
    let (gait, orbit_error) = match found {
        Ok(g) => (Some(g), None),
        Err(e) => (None, Some(e.to_string())),
    };
    let starts: Vec<PerturbedStart> = match &gait {
        Some(g) => perturbations(spec)
            .par_iter()
            .map(|d| perturbed_start(&proto, &g.state, d, spec))
            .collect(),
        None => Vec::new(),
    };
    let mut long = proto.clone();
    let run = long.run_cycles(spec.long_cycles, None);
    let stride = [1.0 - spec.stride_change, 1.0 + spec.stride_change]
        .par_iter()
        .map(|f| -> Result<StrideVariant, ModelError> {
            let mut c = case.clone();
            let t = f * case.get(CaseValue::StrideTime, 0);
            c.set(CaseValue::StrideTime, 0, t);
            let ctx = c.context(false)?;
            Ok(StrideVariant {
                stride_time_s: t,
                spectral_radius: periodic::find(&ctx, design, ability)
                    .ok()
                    .map(|g| g.spectral_radius),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let tolerance_stable_share = tolerance_share(&ctx, design, ability, spec);
    Ok(Robustness {
        spec: *spec,
        returned: starts.iter().filter(|s| s.returned).count(),
        starts,
        gait,
        orbit_error,
        long_run_cycles_completed: run.per_cycle.len(),
        long_run_cycles: spec.long_cycles,
        long_run_last_rms_deg: run.per_cycle.last().map(|c| c.rms_deg),
        stride,
        tolerance_samples: spec.tolerance_samples,
        tolerance_stable_share,
    })
}

/// The share of Table 3 tolerance samples around `design` with a periodic gait of ρ < 1.
fn tolerance_share(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    spec: &RobustnessSpec,
) -> Option<f64> {
    if spec.tolerance_samples == 0 {
        return None;
    }
    let bw = ctx.model.body_weight_n();
    let mut rng = SplitMix64::new(spec.seed ^ 0x70_1E);
    let samples: Vec<Design> = (0..spec.tolerance_samples)
        .map(|_| {
            let changes = tolerance::random_changes(&mut rng, design.rods.len());
            tolerance::perturbed(design, &changes, bw)
        })
        .collect();
    // Single shooting only: it finds the gaits with ρ < 1 (its plain iterations converge there)
    // and multiple shooting's fallback, for strongly unstable gaits, would only add cost to the
    // samples without one.
    let stable = samples
        .par_iter()
        .filter(|d| periodic::find_single(ctx, d, ability).is_ok_and(|g| g.spectral_radius < 1.0))
        .count();
    Some(stable as f64 / spec.tolerance_samples as f64)
}
