//! The stance knee's approach to full extension (docs/MODEL.md §3).
//!
//! The rigid inverse kinematics gives the knee flexion κ from the reach ratio
//! x = d/(l_t + l_s) (d the hip–ankle distance) through cos κ = (d² − l_t² − l_s²)/(2 l_t l_s);
//! near full reach κ ∝ √(1 − x), whose time derivatives are unbounded, and the ground reaction
//! differentiates the segment positions twice: a pelvis passing through full reach gave
//! ground reactions of 10⁵–10⁶ N. Here the knee follows the rigid inverse kinematics up to
//! the reach ratio [`KNEE_LOCK_START_REACH`] (the largest reach of the reference motion, so
//! the reference pose is untouched), then straightens along a quintic in x that matches the
//! rigid κ, dκ/dx and d²κ/dx² there and reaches κ = 0 with zero first and second derivative
//! at [`KNEE_LOCK_END_REACH`]; from there on the knee is straight, as beyond reach before.
//! The knee, and every output built on it, is twice continuously differentiable in the
//! hip–ankle distance. Within the blend the thigh, from the knee to the true hip, is longer
//! or shorter than l_t by at most ([`KNEE_LOCK_END_REACH`] − 1)·(l_t + l_s) (as beyond reach, where the straight
//! leg's thigh spans whatever the hip's distance leaves).

/// Reach ratio (hip–ankle distance / (l_t + l_s)) above which the knee no longer follows
/// the rigid inverse kinematics: the ankle-height rule's 0.99 (the largest reach of the
/// reference motion, docs/MODEL.md §3).
pub const KNEE_LOCK_START_REACH: f64 = 0.99;

/// Reach ratio from which the knee is straight. Measured over 10 cycles in 1 ms samples
/// (Table 2 and every committed study design, crates/core/tests/stance_outputs.rs): ending at
/// 1.00 left 10.8 kN (15.8 BW), at 1.01 2.0 kN (3.0 BW), at 1.02 at most 1.03 kN (1.5 BW, a
/// design about to diverge; 180 N for Table 2); a wider blend, e.g. to 1.04, no longer falls
/// monotonically (it overshoots below 0 and spikes again).
pub const KNEE_LOCK_END_REACH: f64 = 1.02;

/// The knee flexion (rad) at reach ratio `x` for thigh `lt_m` and shank `ls_m` (m): the
/// rigid inverse kinematics up to [`KNEE_LOCK_START_REACH`], the blend (module
/// documentation) up to [`KNEE_LOCK_END_REACH`], 0 from there on.
pub fn knee_flexion(x: f64, lt_m: f64, ls_m: f64) -> f64 {
    let end = KNEE_LOCK_END_REACH;
    if x >= end {
        return 0.0;
    }
    let (rigid, d1, d2) = rigid_flexion(x.min(KNEE_LOCK_START_REACH), lt_m, ls_m);
    if x <= KNEE_LOCK_START_REACH {
        return rigid;
    }
    // u = (END − x)/W ∈ (0, 1): 0 at the straight end, 1 at the start.
    let w = end - KNEE_LOCK_START_REACH;
    let u = (end - x) / w;
    // The quintic's value, slope and curvature at u = 1, relative to κ₀ (du = −dx/W).
    let (p0, p1, p2) = (1.0, -w * d1 / rigid, w * w * d2 / rigid);
    let c = 0.5 * (p2 - 6.0 * p1 + 12.0 * p0);
    let b = p1 - 3.0 * p0 - 2.0 * c;
    let a = p0 - b - c;
    rigid * u * u * u * (a + u * (b + u * c))
}

/// The rigid chain's knee flexion (rad) and its first and second derivatives in the reach
/// ratio `x` < 1.
fn rigid_flexion(x: f64, lt_m: f64, ls_m: f64) -> (f64, f64, f64) {
    let leg_m = lt_m + ls_m;
    let k = leg_m * leg_m / (2.0 * lt_m * ls_m);
    let c = (x * x * leg_m * leg_m - lt_m * lt_m - ls_m * ls_m) / (2.0 * lt_m * ls_m);
    let (c1, c2) = (2.0 * k * x, 2.0 * k);
    let s2 = 1.0 - c * c;
    let s = s2.sqrt();
    (c.acos(), -c1 / s, -c2 / s - c1 * c1 * c / (s2 * s))
}

/// The hip–ankle distance (m) for which the knee is placed when the hip is `dist_m` from the
/// ankle: `dist_m` itself where the knee follows the rigid inverse kinematics, the distance
/// of the rigid chain bent by [`knee_flexion`] within the blend, and the leg length
/// (straight) from its end on (never below `dist_m` there: beyond reach the knee stays on the
/// hip–ankle line).
pub fn knee_placement_distance(dist_m: f64, lt_m: f64, ls_m: f64) -> f64 {
    let leg_m = lt_m + ls_m;
    let x = dist_m / leg_m;
    if x.is_nan() || x <= KNEE_LOCK_START_REACH {
        return dist_m;
    }
    if x >= KNEE_LOCK_END_REACH {
        return dist_m.max(leg_m);
    }
    let kappa = knee_flexion(x, lt_m, ls_m);
    (lt_m * lt_m + ls_m * ls_m + 2.0 * lt_m * ls_m * kappa.cos()).sqrt()
}
