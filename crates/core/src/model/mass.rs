//! Mass tensors: the mass distribution of bodies fixed in or moving relative to the pelvis,
//! reduced to the handful of sums the balance (★) needs (P coordinates, additive over bodies).

use crate::model::kinematics::{skew, RelativeBody};
use nalgebra::{Matrix3, Vector3};
use std::ops::AddAssign;

/// Mass-distribution tensors of a set of bodies moving relative to the pelvis, P coordinates.
/// Additive over bodies. ρ: COM relative to G, v, a_r: velocity and acceleration relative to
/// the pelvis frame, ω_r: relative angular velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassTensors {
    /// Σ m (kg).
    pub m: f64,
    /// Σ m ρ (kg·m).
    pub c: Vector3<f64>,
    /// Σ m ρ ρᵀ (kg·m²).
    pub q: Matrix3<f64>,
    /// Σ I_b, inertias about own COMs (kg·m²).
    pub inertia: Matrix3<f64>,
    /// Σ m ρ·v (kg·m²/s).
    pub p1: f64,
    /// Σ m v (kg·m/s).
    pub pv: Vector3<f64>,
    /// Σ m v ρᵀ (kg·m²/s).
    pub wv: Matrix3<f64>,
    /// Σ m a_r (N).
    pub pa: Vector3<f64>,
    /// Σ m ρ × a_r (N·m).
    pub ha: Vector3<f64>,
    /// Σ (−I[ω_r]× − [Iω_r]× + [ω_r]× I): the terms linear in ω (kg·m²/s).
    pub lm: Matrix3<f64>,
    /// Σ (I ω̇_r + ω_r × I ω_r) (N·m).
    pub k0: Vector3<f64>,
}

impl Default for MassTensors {
    fn default() -> Self {
        MassTensors {
            m: 0.0,
            c: Vector3::zeros(),
            q: Matrix3::zeros(),
            inertia: Matrix3::zeros(),
            p1: 0.0,
            pv: Vector3::zeros(),
            wv: Matrix3::zeros(),
            pa: Vector3::zeros(),
            ha: Vector3::zeros(),
            lm: Matrix3::zeros(),
            k0: Vector3::zeros(),
        }
    }
}

impl AddAssign<&MassTensors> for MassTensors {
    fn add_assign(&mut self, o: &MassTensors) {
        self.m += o.m;
        self.c += o.c;
        self.q += o.q;
        self.inertia += o.inertia;
        self.p1 += o.p1;
        self.pv += o.pv;
        self.wv += o.wv;
        self.pa += o.pa;
        self.ha += o.ha;
        self.lm += o.lm;
        self.k0 += o.k0;
    }
}

impl MassTensors {
    /// A point mass `m` (kg) fixed in the pelvis at `rho` (m, P frame).
    pub fn point(m: f64, rho: &Vector3<f64>) -> Self {
        MassTensors {
            m,
            c: rho * m,
            q: rho * rho.transpose() * m,
            ..Default::default()
        }
    }

    /// A rigid body fixed in the pelvis with its COM at G and inertia `inertia` (P frame).
    pub fn rigid_at_g(m: f64, inertia: Matrix3<f64>) -> Self {
        MassTensors {
            m,
            inertia,
            ..Default::default()
        }
    }

    /// Bodies moving relative to the pelvis.
    pub fn of_bodies(bodies: &[RelativeBody]) -> Self {
        let mut t = MassTensors::default();
        for b in bodies {
            let m = b.mass;
            let iw = b.inertia * b.omega;
            t.m += m;
            t.c += b.rho * m;
            t.q += b.rho * b.rho.transpose() * m;
            t.inertia += b.inertia;
            t.p1 += m * b.rho.dot(&b.vel);
            t.pv += b.vel * m;
            t.wv += b.vel * b.rho.transpose() * m;
            t.pa += b.acc * m;
            t.ha += b.rho.cross(&b.acc) * m;
            let sw = skew(&b.omega);
            t.lm += -b.inertia * sw - skew(&iw) + sw * b.inertia;
            t.k0 += b.inertia * b.omega_dot + b.omega.cross(&iw);
        }
        t
    }
}
