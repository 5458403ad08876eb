//! Four `f64` lanes computed in lockstep: [`F64x4`], an instance of the kernel's scalar
//! [`Real`] (docs/MODEL.md §9.2), so one integration of the state-dependent kernel advances
//! four start states of the same design at once (the cycle map at four points:
//! line-search trials, difference columns, shooting segments).
//!
//! Every operation is the same IEEE operation lane by lane (`sin_cos` and `sqrt` are `f64`'s
//! per lane), so lane i of a computation in `F64x4` is, bit for bit, the same computation in
//! `f64` on lane i's inputs. The arithmetic is written lane-wise on a 32-byte aligned array so
//! that LLVM vectorizes it (two SSE2 operations per lane operation on the default x86-64
//! target). Control flow cannot depend on a lane: the kernel's value tests go through
//! [`Real::find_value`], which asks every lane.

use crate::model::scalar::Real;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Number of lanes.
pub const LANES: usize = 4;

/// Four `f64` values computed in lockstep.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct F64x4(pub [f64; LANES]);

impl F64x4 {
    /// The same value in every lane.
    #[inline(always)]
    pub const fn splat(v: f64) -> Self {
        F64x4([v; LANES])
    }

    /// Lane `i`'s value.
    #[inline(always)]
    pub fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
}

macro_rules! lanewise {
    ($tr:ident, $f:ident, $op:tt, $tra:ident, $fa:ident) => {
        impl $tr for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $f(self, o: F64x4) -> F64x4 {
                let (a, b) = (self.0, o.0);
                F64x4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
        impl $tr<f64> for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $f(self, o: f64) -> F64x4 {
                let a = self.0;
                F64x4([a[0] $op o, a[1] $op o, a[2] $op o, a[3] $op o])
            }
        }
        impl $tra for F64x4 {
            #[inline(always)]
            fn $fa(&mut self, o: F64x4) {
                *self = *self $op o;
            }
        }
        impl $tra<f64> for F64x4 {
            #[inline(always)]
            fn $fa(&mut self, o: f64) {
                *self = *self $op o;
            }
        }
    };
}
lanewise!(Add, add, +, AddAssign, add_assign);
lanewise!(Sub, sub, -, SubAssign, sub_assign);
lanewise!(Mul, mul, *, MulAssign, mul_assign);
lanewise!(Div, div, /, DivAssign, div_assign);

impl Neg for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn neg(self) -> F64x4 {
        let a = self.0;
        F64x4([-a[0], -a[1], -a[2], -a[3]])
    }
}

impl Real for F64x4 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        F64x4::splat(v)
    }
    /// Lane 0's value. The kernel reads `re` only to write the spring states of an `f64`
    /// evaluation (the lockstep run passes none); its value tests use
    /// [`Real::find_value`], which asks every lane.
    #[inline(always)]
    fn re(self) -> f64 {
        self.0[0]
    }
    #[inline(always)]
    fn find_value(self, pred: impl Fn(f64) -> bool) -> Option<f64> {
        self.0.into_iter().find(|v| pred(*v))
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let a = self.0;
        let [(s0, c0), (s1, c1), (s2, c2), (s3, c3)] = [
            a[0].sin_cos(),
            a[1].sin_cos(),
            a[2].sin_cos(),
            a[3].sin_cos(),
        ];
        (F64x4([s0, s1, s2, s3]), F64x4([c0, c1, c2, c3]))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let a = self.0;
        F64x4([a[0].sqrt(), a[1].sqrt(), a[2].sqrt(), a[3].sqrt()])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each lane of every operation is the `f64` operation on that lane, bit for bit, and
    /// `find_value` asks every lane (NaN included).
    #[test]
    fn each_lane_is_the_f64_arithmetic() {
        let a = [0.123_456_789, -9.876_543_21, 1e-300, 7.0e5];
        let b = [3.3, 0.1, -2.5e-3, 1.0 / 3.0];
        let (x, y) = (F64x4(a), F64x4(b));
        for i in 0..LANES {
            assert_eq!((x + y).lane(i), a[i] + b[i]);
            assert_eq!((x - y).lane(i), a[i] - b[i]);
            assert_eq!((x * y).lane(i), a[i] * b[i]);
            assert_eq!((x / y).lane(i), a[i] / b[i]);
            assert_eq!((-x).lane(i), -a[i]);
            assert_eq!((x * 0.7 + 0.2).lane(i), a[i] * 0.7 + 0.2);
            assert_eq!((x / 3.0 - 1.0).lane(i), a[i] / 3.0 - 1.0);
            assert_eq!(x.sin_cos().0.lane(i), a[i].sin());
            assert_eq!(x.sin_cos().1.lane(i), a[i].cos());
            assert_eq!(y.sqrt().lane(i).to_bits(), b[i].sqrt().to_bits());
        }
        let mut z = x;
        z += y;
        z *= 2.0;
        z -= x;
        z /= y;
        for i in 0..LANES {
            assert_eq!(z.lane(i), ((a[i] + b[i]) * 2.0 - a[i]) / b[i]);
        }
        // Lane 2 alone is negative under its square root: the NaN is found there.
        assert!(y.sqrt().find_value(|v| !v.is_finite()).unwrap().is_nan());
        assert_eq!(x.find_value(|v| v > 1e5), Some(7.0e5));
        assert_eq!(x.find_value(|v| v > 1e6), None);
        assert_eq!(std::mem::align_of::<F64x4>(), 32);
    }
}
