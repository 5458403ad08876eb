//! Forward-mode dual numbers with six tangent directions: `re + Σ_j eps_j·ε_j`, ε_j ε_k = 0.
//!
//! One [`Dual6`] carries a value and its derivatives along six directions (here the six
//! components of the start state x = (q, q̇) of a cycle map, so that one integration of the
//! cycle in this scalar type yields P(x) and DP(x) at once, docs/MODEL.md §9.2). Plain data:
//! `Copy`, no heap. The arithmetic of the real part is exactly that of `f64` (each operation's
//! real part is the same IEEE operation on the real parts), so a computation in `Dual6` has
//! the same real part, bit for bit, as the same computation in `f64`.

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Number of tangent directions.
pub const DIRECTIONS: usize = 6;

/// A dual number with six tangent directions.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual6 {
    /// The value.
    pub re: f64,
    /// The derivative along each direction.
    pub eps: [f64; DIRECTIONS],
}

impl Dual6 {
    /// A constant (no derivatives).
    #[inline(always)]
    pub const fn constant(re: f64) -> Self {
        Dual6 {
            re,
            eps: [0.0; DIRECTIONS],
        }
    }

    /// The variable along direction `j`: value `re`, derivative 1 along j, 0 along the others.
    pub fn variable(re: f64, j: usize) -> Self {
        let mut eps = [0.0; DIRECTIONS];
        eps[j] = 1.0;
        Dual6 { re, eps }
    }

    /// The chain rule for a function of one variable: value `f`, derivative `df` at `self.re`.
    #[inline(always)]
    fn chain(self, f: f64, df: f64) -> Self {
        let mut eps = self.eps;
        for e in &mut eps {
            *e *= df;
        }
        Dual6 { re: f, eps }
    }

    /// (sin x, cos x).
    #[inline(always)]
    pub fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }

    /// √x (derivative 1/(2√x); infinite at 0, as the function's).
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, 0.5 / r)
    }
}

impl Add for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn add(self, o: Dual6) -> Dual6 {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(&o.eps) {
            *e += b;
        }
        Dual6 {
            re: self.re + o.re,
            eps,
        }
    }
}

impl Sub for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn sub(self, o: Dual6) -> Dual6 {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(&o.eps) {
            *e -= b;
        }
        Dual6 {
            re: self.re - o.re,
            eps,
        }
    }
}

impl Mul for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn mul(self, o: Dual6) -> Dual6 {
        let mut eps = [0.0; DIRECTIONS];
        for (j, e) in eps.iter_mut().enumerate() {
            *e = self.eps[j] * o.re + self.re * o.eps[j];
        }
        Dual6 {
            re: self.re * o.re,
            eps,
        }
    }
}

impl Div for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn div(self, o: Dual6) -> Dual6 {
        let re = self.re / o.re;
        let inv = 1.0 / o.re;
        let mut eps = [0.0; DIRECTIONS];
        for (j, e) in eps.iter_mut().enumerate() {
            *e = (self.eps[j] - re * o.eps[j]) * inv;
        }
        Dual6 { re, eps }
    }
}

impl Neg for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn neg(self) -> Dual6 {
        let mut eps = self.eps;
        for e in &mut eps {
            *e = -*e;
        }
        Dual6 { re: -self.re, eps }
    }
}

impl Add<f64> for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn add(self, o: f64) -> Dual6 {
        Dual6 {
            re: self.re + o,
            eps: self.eps,
        }
    }
}

impl Sub<f64> for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn sub(self, o: f64) -> Dual6 {
        Dual6 {
            re: self.re - o,
            eps: self.eps,
        }
    }
}

impl Mul<f64> for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn mul(self, o: f64) -> Dual6 {
        let mut eps = self.eps;
        for e in &mut eps {
            *e *= o;
        }
        Dual6 {
            re: self.re * o,
            eps,
        }
    }
}

impl Div<f64> for Dual6 {
    type Output = Dual6;
    #[inline(always)]
    fn div(self, o: f64) -> Dual6 {
        let mut eps = self.eps;
        for e in &mut eps {
            *e /= o;
        }
        Dual6 {
            re: self.re / o,
            eps,
        }
    }
}

macro_rules! assign {
    ($tr:ident, $f:ident, $op:ident) => {
        impl $tr for Dual6 {
            #[inline(always)]
            fn $f(&mut self, o: Dual6) {
                *self = (*self).$op(o);
            }
        }
        impl $tr<f64> for Dual6 {
            #[inline(always)]
            fn $f(&mut self, o: f64) {
                *self = (*self).$op(o);
            }
        }
    };
}
assign!(AddAssign, add_assign, add);
assign!(SubAssign, sub_assign, sub);
assign!(MulAssign, mul_assign, mul);
assign!(DivAssign, div_assign, div);

#[cfg(test)]
mod tests {
    use super::*;

    /// x along direction 0, y along direction 1.
    fn xy(x: f64, y: f64) -> (Dual6, Dual6) {
        (Dual6::variable(x, 0), Dual6::variable(y, 1))
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() <= 1e-14 * (1.0 + b.abs()), "{a} vs {b}");
    }

    #[test]
    fn derivatives_match_the_closed_forms() {
        let (x, y) = xy(0.7, -1.3);
        // d(x·y) = (y, x); d(x/y) = (1/y, −x/y²).
        let p = x * y;
        close(p.eps[0], -1.3);
        close(p.eps[1], 0.7);
        let q = x / y;
        close(q.re, 0.7 / -1.3);
        close(q.eps[0], 1.0 / -1.3);
        close(q.eps[1], -0.7 / (1.3 * 1.3));
        // sin, cos, sqrt of a compound argument (chain rule): u = x·y + 2.
        let u = x * y + 2.0;
        let (s, c) = u.sin_cos();
        close(s.re, u.re.sin());
        close(s.eps[0], u.re.cos() * -1.3);
        close(c.eps[1], -u.re.sin() * 0.7);
        let r = u.sqrt();
        close(r.eps[0], 0.5 / u.re.sqrt() * -1.3);
        // sin² + cos² = 1 has zero derivative.
        let one = s * s + c * c;
        close(one.re, 1.0);
        close(one.eps[0], 0.0);
        close(one.eps[1], 0.0);
        // Directions that were never seeded stay zero; negation and f64 operands.
        let v = -(x * 3.0 - 1.0) / 2.0;
        close(v.eps[0], -1.5);
        assert!(v.eps[2..].iter().all(|e| *e == 0.0));
    }

    #[test]
    fn derivatives_match_difference_quotients() {
        // f(x, y) = sqrt(x² + y²)·sin(x/y) − cos(x·y)/(1 + x²)
        let f = |x: Dual6, y: Dual6| {
            (x * x + y * y).sqrt() * (x / y).sin_cos().0 - (x * y).sin_cos().1 / (x * x + 1.0)
        };
        let (x0, y0) = (0.4, 1.7);
        let (x, y) = xy(x0, y0);
        let d = f(x, y);
        let h = 1e-6;
        let g = |a: f64, b: f64| f(Dual6::constant(a), Dual6::constant(b)).re;
        let dx = (g(x0 + h, y0) - g(x0 - h, y0)) / (2.0 * h);
        let dy = (g(x0, y0 + h) - g(x0, y0 - h)) / (2.0 * h);
        assert!((d.eps[0] - dx).abs() < 1e-8, "{} vs {dx}", d.eps[0]);
        assert!((d.eps[1] - dy).abs() < 1e-8, "{} vs {dy}", d.eps[1]);
    }

    #[test]
    fn the_real_part_is_the_f64_arithmetic() {
        let (a, b) = (0.123_456_789_f64, 9.876_543_21_f64);
        let (x, y) = xy(a, b);
        assert_eq!((x / y).re, a / b);
        assert_eq!((x * y - x).re, a * b - a);
        assert_eq!(x.sin_cos().0.re, a.sin());
        assert_eq!(y.sqrt().re, b.sqrt());
    }
}
