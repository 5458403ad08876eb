//! Truncated Fourier series in the gait phase s ∈ [0, 1) with analytic derivatives.
//!
//! y(s) = a0 + Σ_{k=1..N} (a_k cos 2πks + b_k sin 2πks). Time derivatives follow from
//! s = t/T: d/dt = (1/T)·d/ds. Harmonics are evaluated with the angle-addition recurrence, so one
//! `sin_cos` per evaluation serves every harmonic and every signal at the same phase.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// A periodic signal as a truncated Fourier series over one gait cycle (phase s ∈ [0, 1)).
/// The unit is the signal's own (m or rad), stated by whoever owns the series.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FourierSeries {
    /// Mean value a0 (signal unit).
    pub a0: f64,
    /// Cosine coefficients a_1..a_N (signal unit).
    pub a: Vec<f64>,
    /// Sine coefficients b_1..b_N (signal unit).
    pub b: Vec<f64>,
}

/// Value and first two derivatives with respect to **time** (unit, unit/s, unit/s²).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pva {
    /// Value (signal unit).
    pub p: f64,
    /// First time derivative (signal unit / s).
    pub v: f64,
    /// Second time derivative (signal unit / s²).
    pub a: f64,
}

/// cos(2πks), sin(2πks) for k = 1..N at one phase, shared by all series evaluated there.
#[derive(Clone, Debug)]
pub struct Harmonics {
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl Harmonics {
    /// Harmonics 1..=n at phase `s` (cycles; any real, periodic with period 1).
    pub fn new(s: f64, n: usize) -> Self {
        let (s1, c1) = (TAU * s).sin_cos();
        let mut cos = Vec::with_capacity(n);
        let mut sin = Vec::with_capacity(n);
        let (mut ck, mut sk) = (c1, s1);
        for k in 0..n {
            if k > 0 {
                // Recompute exactly every 8 harmonics to keep the recurrence's round-off small.
                if k % 8 == 0 {
                    let (sx, cx) = (TAU * s * (k + 1) as f64).sin_cos();
                    ck = cx;
                    sk = sx;
                } else {
                    let (cn, sn) = (ck * c1 - sk * s1, sk * c1 + ck * s1);
                    ck = cn;
                    sk = sn;
                }
            }
            cos.push(ck);
            sin.push(sk);
        }
        Harmonics { cos, sin }
    }

    /// Number of harmonics held.
    pub fn len(&self) -> usize {
        self.cos.len()
    }

    /// True when no harmonic is held.
    pub fn is_empty(&self) -> bool {
        self.cos.is_empty()
    }
}

impl FourierSeries {
    /// A constant signal.
    pub fn constant(a0: f64) -> Self {
        FourierSeries {
            a0,
            a: vec![],
            b: vec![],
        }
    }

    /// Number of harmonics.
    pub fn harmonics(&self) -> usize {
        self.a.len()
    }

    /// The same series keeping only the first `n` harmonics (all if it has fewer).
    pub fn truncated(&self, n: usize) -> Self {
        let n = n.min(self.a.len());
        FourierSeries {
            a0: self.a0,
            a: self.a[..n].to_vec(),
            b: self.b[..n].to_vec(),
        }
    }

    /// Value at phase `s` (cycles).
    pub fn value(&self, s: f64) -> f64 {
        self.eval_with(&Harmonics::new(s, self.harmonics()), 1.0).p
    }

    /// Value and time derivatives with precomputed harmonics (`h.len() ≥ self.harmonics()`),
    /// for a cycle of `period_s` seconds.
    pub fn eval_with(&self, h: &Harmonics, period_s: f64) -> Pva {
        let w = TAU / period_s;
        let (mut p, mut v, mut a) = (self.a0, 0.0, 0.0);
        for k in 0..self.a.len() {
            let wk = w * (k + 1) as f64;
            let (c, s) = (h.cos[k], h.sin[k]);
            let (ak, bk) = (self.a[k], self.b[k]);
            let y = ak * c + bk * s;
            p += y;
            v += wk * (bk * c - ak * s);
            a -= wk * wk * y;
        }
        Pva { p, v, a }
    }

    /// Value and time derivatives at time `t_s` for a cycle of `period_s` seconds.
    pub fn eval(&self, t_s: f64, period_s: f64) -> Pva {
        self.eval_with(&Harmonics::new(t_s / period_s, self.harmonics()), period_s)
    }

    /// Least-squares fit of `n` harmonics to samples `y[i]` taken at phases `s[i]`.
    ///
    /// Solved with a QR decomposition of the design matrix (for equispaced samples over one
    /// period this reproduces the discrete Fourier transform, but it works for any sampling).
    /// Returns `None` when the system is rank deficient (fewer samples than 2n + 1, say).
    pub fn fit(s: &[f64], y: &[f64], n: usize) -> Option<Self> {
        let m = s.len();
        let cols = 2 * n + 1;
        if m != y.len() || m < cols {
            return None;
        }
        let a = DMatrix::from_fn(m, cols, |i, j| {
            if j == 0 {
                1.0
            } else {
                let k = j.div_ceil(2);
                let arg = TAU * k as f64 * s[i];
                if j % 2 == 1 {
                    arg.cos()
                } else {
                    arg.sin()
                }
            }
        });
        let rhs = DVector::from_column_slice(y);
        let qr = a.clone().qr();
        let qtb = qr.q().transpose() * rhs;
        let x = qr.r().solve_upper_triangular(&qtb)?;
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(FourierSeries {
            a0: x[0],
            a: (0..n).map(|k| x[1 + 2 * k]).collect(),
            b: (0..n).map(|k| x[2 + 2 * k]).collect(),
        })
    }
}
