//! The scalar type of the state-dependent kernel (docs/MODEL.md §9.2): the pelvis kinematics
//! from (q, q̇), the springs' and dampers' moment, the balance b, the 3×3 solves and the RK4
//! stage arithmetic are written once, generic over [`Real`]. Its instances are `f64` (every
//! simulation), [`Dual6`] (the same computation carrying six tangent directions: the
//! derivative of the cycle map through the same steps) and [`F64x4`] (four start states of
//! one design in lockstep). Time-only data (mass tensors, prescribed COM motion, τ_d) stays
//! `f64`.
//!
//! [`F64x4`]: crate::model::lanes::F64x4
//!
//! The vector helpers below sum in the order nalgebra's own `f64` operations do (`dot`,
//! `norm`, matrix × vector, `cross`), so the `f64` instance computes bit for bit what the model
//! computed before it was generic, and a [`Dual6`] computation has that same real part.

use crate::model::dual::Dual6;
use nalgebra::{Matrix3, Vector3};
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A scalar of the state-dependent kernel: `f64`, [`Dual6`] or
/// [`F64x4`](crate::model::lanes::F64x4).
pub trait Real:
    Copy
    + Debug
    + PartialEq
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant.
    fn from_f64(v: f64) -> Self;
    /// The value (the real part).
    fn re(self) -> f64;
    /// The first value for which `pred` holds, if any: the kernel's value tests (a collapsed
    /// spring, the gimbal singularity, a non-finite q̈) ask it, so that a type carrying
    /// several values ([`F64x4`](crate::model::lanes::F64x4)) fails when any of them does.
    /// For one value: `re` if `pred(re)`.
    #[inline(always)]
    fn find_value(self, pred: impl Fn(f64) -> bool) -> Option<f64> {
        let v = self.re();
        pred(v).then_some(v)
    }
    /// (sin, cos).
    fn sin_cos(self) -> (Self, Self);
    /// Square root.
    fn sqrt(self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
}

impl Real for Dual6 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        Dual6::constant(v)
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        Dual6::sin_cos(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Dual6::sqrt(self)
    }
}

/// The zero vector.
#[inline(always)]
pub fn zeros<S: Real>() -> Vector3<S> {
    let z = S::from_f64(0.0);
    Vector3::new(z, z, z)
}

/// A constant vector.
#[inline(always)]
pub fn lift<S: Real>(v: &Vector3<f64>) -> Vector3<S> {
    Vector3::new(S::from_f64(v.x), S::from_f64(v.y), S::from_f64(v.z))
}

/// The values (real parts) of a vector.
#[inline(always)]
pub fn re<S: Real>(v: &Vector3<S>) -> Vector3<f64> {
    Vector3::new(v.x.re(), v.y.re(), v.z.re())
}

/// a + b, b constant.
#[inline(always)]
pub fn add_f<S: Real>(a: &Vector3<S>, b: &Vector3<f64>) -> Vector3<S> {
    Vector3::new(a.x + b.x, a.y + b.y, a.z + b.z)
}

/// a − b, b constant.
#[inline(always)]
pub fn sub_f<S: Real>(a: &Vector3<S>, b: &Vector3<f64>) -> Vector3<S> {
    Vector3::new(a.x - b.x, a.y - b.y, a.z - b.z)
}

/// a·s, a constant.
#[inline(always)]
pub fn scale_f<S: Real>(a: &Vector3<f64>, s: S) -> Vector3<S> {
    Vector3::new(s * a.x, s * a.y, s * a.z)
}

/// a·s, s constant.
#[inline(always)]
pub fn mul_f<S: Real>(a: &Vector3<S>, s: f64) -> Vector3<S> {
    Vector3::new(a.x * s, a.y * s, a.z * s)
}

/// a · b (nalgebra's order: (a₀b₀ + a₁b₁) + a₂b₂).
#[inline(always)]
pub fn dot<S: Real>(a: &Vector3<S>, b: &Vector3<S>) -> S {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// |a| = √(a · a).
#[inline(always)]
pub fn norm<S: Real>(a: &Vector3<S>) -> S {
    dot(a, a).sqrt()
}

/// a × b (nalgebra's formula).
#[inline(always)]
pub fn cross<S: Real>(a: &Vector3<S>, b: &Vector3<S>) -> Vector3<S> {
    Vector3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// a × b, a constant.
#[inline(always)]
pub fn cross_f<S: Real>(a: &Vector3<f64>, b: &Vector3<S>) -> Vector3<S> {
    Vector3::new(
        b.z * a.y - b.y * a.z,
        b.x * a.z - b.z * a.x,
        b.y * a.x - b.x * a.y,
    )
}

/// a × b, b constant.
#[inline(always)]
pub fn cross_by_f<S: Real>(a: &Vector3<S>, b: &Vector3<f64>) -> Vector3<S> {
    Vector3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// M·v (nalgebra's order: column by column).
#[inline(always)]
pub fn mat_vec<S: Real>(m: &Matrix3<S>, v: &Vector3<S>) -> Vector3<S> {
    Vector3::new(
        m[(0, 0)] * v.x + m[(0, 1)] * v.y + m[(0, 2)] * v.z,
        m[(1, 0)] * v.x + m[(1, 1)] * v.y + m[(1, 2)] * v.z,
        m[(2, 0)] * v.x + m[(2, 1)] * v.y + m[(2, 2)] * v.z,
    )
}

/// M·v, v constant.
#[inline(always)]
pub fn mat_vec_f<S: Real>(m: &Matrix3<S>, v: &Vector3<f64>) -> Vector3<S> {
    Vector3::new(
        m[(0, 0)] * v.x + m[(0, 1)] * v.y + m[(0, 2)] * v.z,
        m[(1, 0)] * v.x + m[(1, 1)] * v.y + m[(1, 2)] * v.z,
        m[(2, 0)] * v.x + m[(2, 1)] * v.y + m[(2, 2)] * v.z,
    )
}

/// Mᵀ·v, v constant.
#[inline(always)]
pub fn mat_t_vec_f<S: Real>(m: &Matrix3<S>, v: &Vector3<f64>) -> Vector3<S> {
    Vector3::new(
        m[(0, 0)] * v.x + m[(1, 0)] * v.y + m[(2, 0)] * v.z,
        m[(0, 1)] * v.x + m[(1, 1)] * v.y + m[(2, 1)] * v.z,
        m[(0, 2)] * v.x + m[(1, 2)] * v.y + m[(2, 2)] * v.z,
    )
}

/// M·v, M constant.
#[inline(always)]
pub fn f_mat_vec<S: Real>(m: &Matrix3<f64>, v: &Vector3<S>) -> Vector3<S> {
    Vector3::new(
        v.x * m[(0, 0)] + v.y * m[(0, 1)] + v.z * m[(0, 2)],
        v.x * m[(1, 0)] + v.y * m[(1, 1)] + v.z * m[(1, 2)],
        v.x * m[(2, 0)] + v.y * m[(2, 1)] + v.z * m[(2, 2)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The helpers compute bit for bit what nalgebra computes in f64 (the f64 instance of
    /// the kernel stays the model it was), on values whose sums round.
    #[test]
    fn f64_helpers_are_nalgebras_arithmetic() {
        let mut s = 0.3_f64;
        let mut next = || {
            s = (s * 7.123_456_789 + 0.1).fract();
            s * 2.0 - 1.0
        };
        for _ in 0..200 {
            let a = Vector3::new(next(), next() * 1e3, next() * 1e-3);
            let b = Vector3::new(next() * 1e-2, next(), next() * 1e5);
            let m = Matrix3::from_fn(|_, _| next() * 10.0);
            assert_eq!(dot(&a, &b), a.dot(&b));
            assert_eq!(norm(&a), a.norm());
            assert_eq!(dot(&a, &a), a.norm_squared());
            assert_eq!(cross(&a, &b), a.cross(&b));
            assert_eq!(cross_f(&a, &b), a.cross(&b));
            assert_eq!(cross_by_f(&a, &b), a.cross(&b));
            assert_eq!(mat_vec(&m, &a), m * a);
            assert_eq!(mat_vec_f(&m, &a), m * a);
            assert_eq!(f_mat_vec(&m, &a), m * a);
            assert_eq!(mat_t_vec_f(&m, &a), m.transpose() * a);
        }
    }
}
