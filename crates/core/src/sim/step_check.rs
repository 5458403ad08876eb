//! The continuous run between accepted steps (docs/MODEL.md §4–5): an accepted RK4 step's cubic
//! Hermite interpolant of the angles and of the prescribed COM, on which the divergence limit
//! and the 1 mm spring rule are decided and their crossing times located (to 1e-7 s, far
//! inside the ≤ 0.1 ms the objective asks for). Stage states are never used: they are not
//! points of the solution.

use crate::model::dynamics::{Device, TimeSample};
use crate::model::kinematics::PelvisKinematics;
use crate::model::springs::rod_length_and_rate;
use nalgebra::Vector3;

/// Time resolution of a located crossing (s).
const TIME_TOL_S: f64 = 1e-7;
/// Samples of the interpolant per step where an event is possible.
const SAMPLES: usize = 32;

/// The cubic Hermite interpolant of one accepted step [ta, tb]: angles from (q, q̇) at both
/// ends, the COM from (r_G, ṙ_G) at both ends (fourth-order accurate, like the step).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepInterpolant {
    ta: f64,
    h: f64,
    q: [Vector3<f64>; 2],
    qd: [Vector3<f64>; 2],
    r_g: [Vector3<f64>; 2],
    v_g: [Vector3<f64>; 2],
}

/// Hermite basis values and derivatives (per unit of s) at s ∈ [0, 1].
fn basis(s: f64) -> ([f64; 4], [f64; 4]) {
    let (s2, s3) = (s * s, s * s * s);
    (
        [
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            -2.0 * s3 + 3.0 * s2,
            s3 - s2,
        ],
        [
            6.0 * s2 - 6.0 * s,
            3.0 * s2 - 4.0 * s + 1.0,
            -6.0 * s2 + 6.0 * s,
            3.0 * s2 - 2.0 * s,
        ],
    )
}

impl StepInterpolant {
    /// From the states `ya`, `yb` (q, q̇ first) at the time samples `sa`, `sb` of the ends.
    pub(crate) fn new(ya: &[f64], yb: &[f64], sa: &TimeSample, sb: &TimeSample) -> Self {
        let v = |y: &[f64], i: usize| Vector3::new(y[i], y[i + 1], y[i + 2]);
        StepInterpolant {
            ta: sa.t,
            h: sb.t - sa.t,
            q: [v(ya, 0), v(yb, 0)],
            qd: [v(ya, 3), v(yb, 3)],
            r_g: [sa.r_g, sb.r_g],
            v_g: [sa.v_g, sb.v_g],
        }
    }

    fn eval(&self, p: &[Vector3<f64>; 2], d: &[Vector3<f64>; 2], t: f64) -> [Vector3<f64>; 2] {
        let s = ((t - self.ta) / self.h).clamp(0.0, 1.0);
        let (b, db) = basis(s);
        let h = self.h;
        [
            p[0] * b[0] + d[0] * (h * b[1]) + p[1] * b[2] + d[1] * (h * b[3]),
            (p[0] * db[0] + p[1] * db[2]) / h + d[0] * db[1] + d[1] * db[3],
        ]
    }

    /// Angles and rates at `t` (rad, rad/s).
    pub(crate) fn state(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let [q, qd] = self.eval(&self.q, &self.qd, t);
        (q, qd)
    }

    /// COM position and velocity at `t` (m, m/s).
    fn com(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let [r, v] = self.eval(&self.r_g, &self.v_g, t);
        (r, v)
    }

    fn tb(&self) -> f64 {
        self.ta + self.h
    }
}

/// Something the continuous run meets inside a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum StepEvent {
    /// Angle `angle` (0, 1, 2 = ψ, θ, φ) reaches the limit at `time_s`.
    Diverged {
        /// Located crossing time (s).
        time_s: f64,
        /// Which angle.
        angle: usize,
        /// Its value there (rad).
        value_rad: f64,
    },
    /// Rod `rod` (0-based) gets shorter than the 1 mm rule at `time_s`.
    Collapsed {
        /// Located crossing time (s).
        time_s: f64,
        /// Which rod.
        rod: usize,
        /// Its length there (m).
        length_m: f64,
    },
}

impl StepEvent {
    fn time_s(&self) -> f64 {
        match self {
            StepEvent::Diverged { time_s, .. } | StepEvent::Collapsed { time_s, .. } => *time_s,
        }
    }
}

/// The first time in (ta, tb] where `margin` < 0, given margin(ta) ≥ 0: samples, then a
/// golden-section search for a dip between samples, then bisection to [`TIME_TOL_S`].
fn first_negative(margin: &dyn Fn(f64) -> f64, ta: f64, tb: f64) -> Option<f64> {
    let dt = (tb - ta) / SAMPLES as f64;
    let at = |k: usize| if k == SAMPLES { tb } else { ta + k as f64 * dt };
    let mut prev = ta;
    let (mut k_min, mut m_min) = (0, margin(ta));
    for k in 1..=SAMPLES {
        let t = at(k);
        let m = margin(t);
        if m < 0.0 {
            return Some(bisect(margin, prev, t));
        }
        if m < m_min {
            (k_min, m_min) = (k, m);
        }
        prev = t;
    }
    // A dip between samples around the smallest one.
    if k_min == 0 || k_min == SAMPLES {
        return None;
    }
    let (mut a, mut b) = (at(k_min - 1), at(k_min + 1));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (margin(c), margin(d));
    while b - a > TIME_TOL_S {
        if fc.min(fd) < 0.0 {
            break;
        }
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = margin(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = margin(d);
        }
    }
    let (t_low, m_low) = if fc < fd { (c, fc) } else { (d, fd) };
    (m_low < 0.0).then(|| bisect(margin, at(k_min - 1), t_low))
}

/// Bisection of a sign change margin(a) ≥ 0 > margin(b) to [`TIME_TOL_S`]: the first time
/// found negative.
fn bisect(margin: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    while b - a > TIME_TOL_S {
        let m = 0.5 * (a + b);
        if margin(m) < 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    b
}

/// A bound on |L̇| of a rod with its attachment at distance |s| from G along the interpolant of
/// the step (m/s): |ṙ_G| + |ω|·|s|, with |ω| ≤ Σ_j |q̇_j| (the columns of E are unit vectors)
/// and the derivative of a cubic Hermite bounded by 1.5|Δp|/h + |v_a| + |v_b|. Returned as its
/// two rod-independent parts, computed once per step: the COM's bound (m/s) and the bound on |ω|
/// (rad/s); a rod's bound is `com + rate·|s|`.
fn speed_bound_parts(ip: &StepInterpolant) -> (f64, f64) {
    let h = ip.h;
    let com = 1.5 * (ip.r_g[1] - ip.r_g[0]).norm() / h + ip.v_g[0].norm() + ip.v_g[1].norm();
    let rate: f64 = (0..3)
        .map(|j| 1.5 * (ip.q[1][j] - ip.q[0][j]).abs() / h + ip.qd[0][j].abs() + ip.qd[1][j].abs())
        .sum();
    (com, rate)
}

/// The first event of the continuous run over the step of `ip`: an angle beyond `limit_rad`,
/// or an acting rod of `dev` shorter than `min_length_m` (m). Cheap when nothing is near: an
/// angle or a rod is examined only when its values and rates at the ends allow it to cross.
/// `shortest` holds per rod a lower bound of its length at the step's start (m; −∞ when
/// unknown) and is advanced to the step's end: a rod whose bound minus the step's largest
/// travel stays above `min_length_m` needs no kinematics.
pub(crate) fn first_event(
    dev: &Device,
    ip: &StepInterpolant,
    limit_rad: f64,
    min_length_m: f64,
    shortest: &mut [f64],
) -> Option<StepEvent> {
    let (ta, tb, h) = (ip.ta, ip.tb(), ip.h);
    let mut first: Option<StepEvent> = None;
    let mut keep = |e: StepEvent| {
        if first.is_none_or(|f| e.time_s() < f.time_s()) {
            first = Some(e);
        }
    };
    for j in 0..3 {
        let reach = ip.q[0][j].abs().max(ip.q[1][j].abs())
            + 2.0 * h * ip.qd[0][j].abs().max(ip.qd[1][j].abs());
        if reach <= limit_rad {
            continue;
        }
        let margin = |t: f64| limit_rad - ip.state(t).0[j].abs();
        if let Some(time_s) = first_negative(&margin, ta, tb) {
            keep(StepEvent::Diverged {
                time_s,
                angle: j,
                value_rad: ip.state(time_s).0[j],
            });
        }
    }
    let mut ends = None;
    // The rod-independent parts of the speed bound, once per step (only when a rod acts).
    let mut speed = None;
    for (i, rod) in dev.rods.iter().enumerate() {
        if !rod.acts() {
            continue;
        }
        let (com, rate) = *speed.get_or_insert_with(|| speed_bound_parts(ip));
        let travel = h * (com + rate * rod.attach_p.norm());
        if shortest[i] - travel > min_length_m {
            shortest[i] -= travel;
            continue;
        }
        let ends = ends.get_or_insert_with(|| {
            [ta, tb].map(|t| {
                let (q, qd) = ip.state(t);
                let (r, v) = ip.com(t);
                (PelvisKinematics::new(&q, &qd), r, v)
            })
        });
        let [la, lb] =
            [&ends[0], &ends[1]].map(|(kin, r, v)| rod_length_and_rate(rod, kin, r, v).0);
        shortest[i] = if lb.is_nan() { f64::NEG_INFINITY } else { lb };
        // L(t) ≥ max(L_a − (t − ta)·V, L_b − (tb − t)·V) ≥ (L_a + L_b − h·V)/2 over the step.
        if 0.5 * (la + lb - travel) > min_length_m {
            continue;
        }
        let length = |t: f64| {
            let (q, qd) = ip.state(t);
            let (r, v) = ip.com(t);
            rod_length_and_rate(rod, &PelvisKinematics::new(&q, &qd), &r, &v).0
        };
        let margin = |t: f64| {
            let l = length(t);
            if l.is_nan() {
                -1.0
            } else {
                l - min_length_m
            }
        };
        if let Some(time_s) = first_negative(&margin, ta, tb) {
            keep(StepEvent::Collapsed {
                time_s,
                rod: i,
                length_m: length(time_s),
            });
        }
    }
    first
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dip_between_samples_is_found_and_located() {
        // A narrow parabola dipping below zero between two samples, at t = 0.3 ± 1e-4.
        let m = |t: f64| (t - 0.3).powi(2) / 1e-8 - 1.0;
        let t = first_negative(&m, 0.0, 1.0).unwrap();
        assert!((t - (0.3 - 1e-4)).abs() <= 2.0 * TIME_TOL_S, "{t}");
        // The same parabola staying above zero is no event.
        let up = |t: f64| (t - 0.3).powi(2) / 1e-8 + 1e-3;
        assert_eq!(first_negative(&up, 0.0, 1.0), None);
    }

    #[test]
    fn the_interpolant_is_exact_for_cubics() {
        let f = |t: f64| 1.0 + 2.0 * t - 3.0 * t * t + 0.5 * t * t * t;
        let df = |t: f64| 2.0 - 6.0 * t + 1.5 * t * t;
        let (ta, tb) = (0.2, 0.5);
        let sample = |t: f64| TimeSample {
            t,
            stance: crate::model::kinematics::Side::Right,
            r_g: Vector3::zeros(),
            v_g: Vector3::zeros(),
            a_g: Vector3::zeros(),
            q_d: Vector3::zeros(),
            qd_d: Vector3::zeros(),
            tau_d: Vector3::zeros(),
            swing: crate::model::mass::MassTensors::default(),
        };
        let y = |t: f64| [f(t), 0.0, 0.0, df(t), 0.0, 0.0];
        let ip = StepInterpolant::new(&y(ta), &y(tb), &sample(ta), &sample(tb));
        for k in 0..=10 {
            let t = ta + (tb - ta) * k as f64 / 10.0;
            let (q, qd) = ip.state(t);
            assert!((q.x - f(t)).abs() < 1e-14 && (qd.x - df(t)).abs() < 1e-13);
        }
    }
}
