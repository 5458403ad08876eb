//! Kinematics: pelvis orientation and angular velocity from q = (ψ, θ, φ), the swing leg
//! relative to the pelvis, and the stance leg's inverse kinematics (docs/MODEL.md §1, §3).

use crate::model::gait::LegAngles;
use crate::model::knee_lock::knee_placement_distance;
use crate::model::scalar::Real;
use nalgebra::{Matrix3, Vector3};

/// Elementary rotation about x by `a` (rad).
pub fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Elementary rotation about y by `a` (rad).
pub fn rot_y(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Elementary rotation about z by `a` (rad).
pub fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Skew-symmetric matrix [v]× with [v]× w = v × w.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// The pelvis rotation R = Rz(ψ)·Ry(θ)·Rx(φ) of q = (ψ, θ, φ) (rad): N coordinates = R · P
/// coordinates.
pub fn rotation(q: &Vector3<f64>) -> Matrix3<f64> {
    let (sps, cps) = q.x.sin_cos();
    let (sth, cth) = q.y.sin_cos();
    let (sph, cph) = q.z.sin_cos();
    rotation_of(sps, cps, sth, cth, sph, cph)
}

/// R = Rz(ψ) Ry(θ) Rx(φ), written out from the sines and cosines of ψ, θ, φ.
#[inline]
fn rotation_of<S: Real>(sps: S, cps: S, sth: S, cth: S, sph: S, cph: S) -> Matrix3<S> {
    Matrix3::new(
        cps * cth,
        cps * sth * sph - sps * cph,
        cps * sth * cph + sps * sph,
        sps * cth,
        sps * sth * sph + cps * cph,
        sps * sth * cph - cps * sph,
        -sth,
        cth * sph,
        cth * cph,
    )
}

/// Pelvis angles and the maps from their rates to the angular velocity, in the kernel's scalar
/// type `S` (`f64`, or [`crate::model::dual::Dual6`] for the cycle map's derivatives).
#[derive(Clone, Copy, Debug)]
pub struct PelvisKinematics<S = f64> {
    /// R = Rz(ψ)·Ry(θ)·Rx(φ): N coordinates = R · P coordinates.
    pub r: Matrix3<S>,
    /// Angular velocity in P coordinates (rad/s).
    pub omega_p: Vector3<S>,
    /// Ė_P·q̇ (rad/s²): α_P = E_P·q̈ + Ė_P·q̇.
    pub edot_qd: Vector3<S>,
    sin_phi: S,
    cos_phi: S,
    sin_theta: S,
    cos_theta: S,
}

impl<S: Real> PelvisKinematics<S> {
    /// From q = (ψ, θ, φ) (rad) and q̇ (rad/s).
    #[inline]
    pub fn new(q: &Vector3<S>, qd: &Vector3<S>) -> Self {
        let (sps, cps) = q.x.sin_cos();
        let (sth, cth) = q.y.sin_cos();
        let (sph, cph) = q.z.sin_cos();
        let r = rotation_of(sps, cps, sth, cth, sph, cph);
        let (psid, thd, phd) = (qd.x, qd.y, qd.z);
        let omega_p = Vector3::new(
            phd - psid * sth,
            thd * cph + psid * sph * cth,
            -thd * sph + psid * cph * cth,
        );
        let edot_qd = Vector3::new(
            -psid * thd * cth,
            -thd * phd * sph + psid * phd * cph * cth - psid * thd * sph * sth,
            -thd * phd * cph - psid * phd * sph * cth - psid * thd * cph * sth,
        );
        PelvisKinematics {
            r,
            omega_p,
            edot_qd,
            sin_phi: sph,
            cos_phi: cph,
            sin_theta: sth,
            cos_theta: cth,
        }
    }

    /// E_P (columns: ψ̇, θ̇, φ̇ → ω_P).
    pub fn e_p(&self) -> Matrix3<S> {
        let (sph, cph, sth, cth) = (self.sin_phi, self.cos_phi, self.sin_theta, self.cos_theta);
        let (zero, one) = (S::from_f64(0.0), S::from_f64(1.0));
        Matrix3::new(-sth, zero, one, sph * cth, cph, zero, cph * cth, -sph, zero)
    }

    /// q̇-space vector from a P-frame angular vector w: solves E_P·x = w.
    /// `None` at the gimbal singularity cos θ = 0.
    #[inline]
    pub fn e_p_solve(&self, w: &Vector3<S>) -> Option<Vector3<S>> {
        let (sph, cph, sth, cth) = (self.sin_phi, self.cos_phi, self.sin_theta, self.cos_theta);
        if cth.find_value(|c| c.abs() < 1e-9).is_some() {
            return None;
        }
        let psi = (w.y * sph + w.z * cph) / cth;
        let theta = w.y * cph - w.z * sph;
        let phi = w.x + psi * sth;
        Some(Vector3::new(psi, theta, phi))
    }
}

/// Which leg.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum Side {
    /// Right leg (+X).
    #[default]
    Right,
    /// Left leg (−X).
    Left,
}

impl Side {
    /// +1 for right, −1 for left (the σ of docs/MODEL.md §3 and the sign of the hip's x).
    pub fn sign(self) -> f64 {
        match self {
            Side::Right => 1.0,
            Side::Left => -1.0,
        }
    }
    /// The other leg.
    pub fn other(self) -> Side {
        match self {
            Side::Right => Side::Left,
            Side::Left => Side::Right,
        }
    }
    /// The stance side of half cycle `half_index` (any integer; even = right stance).
    pub fn of_half_cycle(half_index: i64) -> Side {
        if half_index.rem_euclid(2) == 0 {
            Side::Right
        } else {
            Side::Left
        }
    }
    /// The number people and files use: 1 for right, 2 for left (the CSV `stance` column, the
    /// `stance.side` output).
    pub fn number(self) -> i32 {
        match self {
            Side::Right => 1,
            Side::Left => 2,
        }
    }
    /// 0 for right, 1 for left.
    pub fn index(self) -> usize {
        match self {
            Side::Right => 0,
            Side::Left => 1,
        }
    }
}

/// The stance interval an instant belongs to: the one function that tells the stance side
/// from time. Half cycle k = ⌊t / (T/2)⌋ spans [k·T/2, (k+1)·T/2); even k is right stance.
/// Exactly at a switch the interval that *starts* there is returned.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stance {
    /// The stance leg.
    pub side: Side,
    /// Index k of the half cycle (any integer).
    pub half_index: i64,
    /// Start k·T/2 of the interval (s).
    pub start_s: f64,
    /// Middle (k + ½)·T/2 of the interval (s): the ankle passes under the hip.
    pub mid_s: f64,
}

impl Stance {
    /// The stance interval containing `t_s` (s) in a stride of `period_s` (s).
    pub fn at(t_s: f64, period_s: f64) -> Stance {
        Stance::of_half_cycle((t_s / (0.5 * period_s)).floor() as i64, period_s)
    }

    /// Half cycle `half_index` of a stride of `period_s` (s).
    pub fn of_half_cycle(half_index: i64, period_s: f64) -> Stance {
        let half = 0.5 * period_s;
        let k = half_index as f64;
        Stance {
            side: Side::of_half_cycle(half_index),
            half_index,
            start_s: k * half,
            mid_s: (k + 0.5) * half,
        }
    }
}

/// One rigid segment of the swing leg relative to the pelvis, in P coordinates; derivatives
/// are taken in the pelvis frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct RelativeBody {
    /// Mass (kg).
    pub mass: f64,
    /// COM position relative to the pelvis COM G (m).
    pub rho: Vector3<f64>,
    /// COM velocity relative to the pelvis frame (m/s).
    pub vel: Vector3<f64>,
    /// COM acceleration relative to the pelvis frame (m/s²).
    pub acc: Vector3<f64>,
    /// Angular velocity relative to the pelvis (rad/s).
    pub omega: Vector3<f64>,
    /// Angular acceleration relative to the pelvis, P-frame derivative (rad/s²).
    pub omega_dot: Vector3<f64>,
    /// Inertia about its COM, P coordinates (kg·m²).
    pub inertia: Matrix3<f64>,
}

/// Geometry of one leg (from the subject).
#[derive(Clone, Copy, Debug)]
pub struct LegGeometry {
    /// Hip joint centre of this leg in P (m).
    pub hip: Vector3<f64>,
    /// σ: +1 right, −1 left.
    pub sigma: f64,
    /// Thigh mass (kg), length (m), COM fraction from hip, transverse and long inertia (kg·m²).
    pub thigh: (f64, f64, f64, f64, f64),
    /// Shank mass (kg), length (m), COM fraction from knee, transverse and long inertia (kg·m²).
    pub shank: (f64, f64, f64, f64, f64),
    /// Foot point mass (kg).
    pub foot_mass: f64,
}

/// Swing-leg positions and motion relative to the pelvis: thigh, shank, foot (point), plus
/// the knee and ankle positions (m, P frame).
#[derive(Clone, Copy, Debug, Default)]
pub struct SwingLeg {
    /// Thigh, shank, foot.
    pub bodies: [RelativeBody; 3],
    /// Knee position relative to G, P frame (m).
    pub knee: Vector3<f64>,
    /// Ankle (foot point) position relative to G, P frame (m).
    pub ankle: Vector3<f64>,
}

/// Swing-leg kinematics relative to the pelvis: R_thigh = Rx(f)·Ry(σγ), R_shank = R_thigh·Rx(−κ).
pub fn swing_leg(g: &LegGeometry, a: &LegAngles) -> SwingLeg {
    let ex = Vector3::x();
    let ey = Vector3::y();
    let (f, fd, fdd) = (a.flexion.p, a.flexion.v, a.flexion.a);
    let (gm, gd, gdd) = (
        g.sigma * a.adduction.p,
        g.sigma * a.adduction.v,
        g.sigma * a.adduction.a,
    );
    let (k, kd, kdd) = (a.knee.p, a.knee.v, a.knee.a);
    let rxf = rot_x(f);
    let r_t = rxf * rot_y(gm);
    let r_s = r_t * rot_x(-k);
    // Thigh angular velocity / acceleration relative to P.
    let w_add = rxf * ey * gd;
    let w_t = ex * fd + w_add;
    let wd_t = ex * fdd + rxf * ey * gdd + (ex * fd).cross(&w_add);
    // Shank.
    let w_knee = r_t * ex * (-kd);
    let w_s = w_t + w_knee;
    let wd_s = wd_t + w_t.cross(&w_knee) + r_t * ex * (-kdd);

    let (mt, lt, ct, itt, itl) = g.thigh;
    let (ms, ls, cs, ist, isl) = g.shank;
    let down = Vector3::new(0.0, 0.0, -1.0);
    let rt = r_t * down * (ct * lt);
    let rk = r_t * down * lt;
    let rs = r_s * down * (cs * ls);
    let rf = r_s * down * ls;
    let knee = g.hip + rk;
    let point = |w: &Vector3<f64>, wd: &Vector3<f64>, r: &Vector3<f64>| {
        (w.cross(r), wd.cross(r) + w.cross(&w.cross(r)))
    };
    let (vt, at) = point(&w_t, &wd_t, &rt);
    let (vk, ak) = point(&w_t, &wd_t, &rk);
    let (vs, as_) = point(&w_s, &wd_s, &rs);
    let (vf, af) = point(&w_s, &wd_s, &rf);
    let inertia = |r: &Matrix3<f64>, it: f64, il: f64| {
        r * Matrix3::from_diagonal(&Vector3::new(it, it, il)) * r.transpose()
    };
    SwingLeg {
        bodies: [
            RelativeBody {
                mass: mt,
                rho: g.hip + rt,
                vel: vt,
                acc: at,
                omega: w_t,
                omega_dot: wd_t,
                inertia: inertia(&r_t, itt, itl),
            },
            RelativeBody {
                mass: ms,
                rho: knee + rs,
                vel: vk + vs,
                acc: ak + as_,
                omega: w_s,
                omega_dot: wd_s,
                inertia: inertia(&r_s, ist, isl),
            },
            RelativeBody {
                mass: g.foot_mass,
                rho: knee + rf,
                vel: vk + vf,
                acc: ak + af,
                omega: w_s,
                omega_dot: wd_s,
                inertia: Matrix3::zeros(),
            },
        ],
        knee,
        ankle: knee + rf,
    }
}

/// Stance-leg pose from inverse kinematics (N frame).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StanceLegPose {
    /// Knee position (m).
    pub knee: Vector3<f64>,
    /// Knee flexion (rad, ≥ 0).
    pub knee_flexion: f64,
    /// Ankle angles: about the belt's X, then about the shank's y (rad).
    pub ankle: [f64; 2],
    /// Hip angles relative to the pelvis: flexion, adduction, rotation (rad).
    pub hip: [f64; 3],
    /// Hip–ankle distance / (l_t + l_s): above 1 the leg cannot reach.
    pub reach_ratio: f64,
}

/// Stance-leg inverse kinematics: hip `h` and ankle `a` (N frame, m), pelvis rotation `r_p`,
/// thigh and shank lengths (m), σ of the leg. The knee hinge axis is the projection of the
/// belt's X onto the plane normal to the shank (universal ankle joint: belt X, then shank y);
/// the knee lies ahead of the hip–ankle line. Above 0.99 of the leg length the knee straightens
/// smoothly ([`crate::model::knee_lock`]); beyond reach it is straight. Never NaN for finite
/// input.
pub fn stance_leg_ik(
    h: &Vector3<f64>,
    a: &Vector3<f64>,
    r_p: &Matrix3<f64>,
    lt: f64,
    ls: f64,
    sigma: f64,
) -> StanceLegPose {
    let reach_ratio = (h - a).norm() / (lt + ls);
    // The knee is placed for the hip–ankle distance of the smoothed approach to full
    // extension (knee_lock): the true one up to 0.99 of the leg length.
    let d_true = h - a;
    let dist = knee_placement_distance(d_true.norm(), lt, ls);
    let d = if dist == d_true.norm() {
        d_true
    } else {
        d_true * (dist / d_true.norm())
    };
    // z: unit vector from ankle to knee.
    let z = if dist >= lt + ls || dist < 1e-9 {
        if dist < 1e-9 {
            Vector3::z()
        } else {
            d / dist
        }
    } else {
        let c = (dist * dist + ls * ls - lt * lt) / (2.0 * ls);
        let zx = (d.x / c).clamp(-1.0, 1.0);
        let e = c - d.x * zx;
        let (dy, dz) = (d.y, d.z);
        let n2 = dy * dy + dz * dz;
        if n2 < 1e-18 {
            d / dist
        } else {
            let rho2 = 1.0 - zx * zx;
            let along = e / n2;
            let perp = (rho2 - e * e / n2).max(0.0).sqrt() / n2.sqrt();
            // Component along D⊥ = (−dz, dy) taken negative: the knee ahead (+Y).
            let zy = along * dy + perp * dz;
            let zz = along * dz - perp * dy;
            Vector3::new(zx, zy, zz).normalize()
        }
    };
    let knee = a + z * ls;
    // Shank frame: z_s = z, x_s = normalised projection of X, y_s = z × x.
    let mut xs = Vector3::x() - z * z.x;
    if xs.norm() < 1e-9 {
        xs = Vector3::y();
    }
    let xs = xs.normalize();
    let ys = z.cross(&xs);
    let zt = {
        let v = h - knee;
        let n = v.norm();
        if n < 1e-12 {
            z
        } else {
            v / n
        }
    };
    let yt = zt.cross(&xs);
    let knee_flexion = if dist >= lt + ls {
        0.0 // straight: reported at full extension
    } else {
        yt.dot(&z).atan2(zt.dot(&z)).max(0.0)
    };
    let ankle = [ys.z.atan2(ys.y), z.x.atan2(xs.x)];
    let r_t = Matrix3::from_columns(&[xs, yt, zt]);
    let b = r_p.transpose() * r_t;
    let add = b[(0, 2)].clamp(-1.0, 1.0).asin();
    let flex = (-b[(1, 2)]).atan2(b[(2, 2)]);
    let rot = (-b[(0, 1)]).atan2(b[(0, 0)]);
    StanceLegPose {
        knee,
        knee_flexion,
        ankle,
        hip: [flex, sigma * add, sigma * rot],
        reach_ratio,
    }
}
