//! Newton–Euler dynamics of the pelvis with its point masses and the swing leg (MODEL.md §5).
//!
//! The angular-momentum balance (★) about the stance hip H is written in the **pelvis frame P**.
//! There the swing leg's motion relative to the pelvis and the point masses are functions of time
//! (or constants) only, so they reduce to a handful of mass tensors ([`MassTensors`]) that are
//! computed once per time and shared by every design; the state enters only through the pelvis
//! rotation R and angular velocity ω. With α the angular acceleration (P coordinates):
//!
//! τ_h^P = M(t)·α + b(t, q, q̇),
//!
//! M = Σ m (ρ − ρ_H)×(·×ρ) + Σ I (not symmetric: moments about H, accelerations about G) and
//! b collecting gravity, the prescribed COM acceleration, the velocity terms, the springs and the
//! vertical forces at G. Forward dynamics solves this 3×3 system for α, inverse dynamics
//! evaluates it; q̈ = E_P⁻¹(α − Ė_P q̇).

use crate::model::device::Design;
use crate::model::error::ModelError;
use crate::model::gait::{
    GaitReference, GaitSample, DEFAULT_BELT_SPEED_M_S, DEFAULT_HARMONICS, DEFAULT_STRIDE_TIME_S,
};
use crate::model::kinematics::{
    rotation, skew, stance_leg_ik, swing_leg, LegGeometry, PelvisKinematics, RelativeBody, Side,
    Stance, StanceLegPose,
};
use crate::model::subject::Subject;
use nalgebra::{Matrix3, Vector3};
use std::ops::AddAssign;

/// Physics options of the model (SI units).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Options {
    /// Gravitational acceleration g (m/s²), acting along −Z.
    pub gravity_m_s2: f64,
    /// Add the upper body's inertial force −m_u·a_G at G (the paper: weight only). Applies to
    /// the healthy torque τ_d as well.
    pub upper_body_inertia: bool,
    /// Springs shorter than this end the run (m).
    pub spring_min_length_m: f64,
    /// The stance ankle stays within this fraction of the leg length l_t + l_s during the
    /// reference stance; fixes the ankle height H_a.
    pub ankle_reach_fraction: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            gravity_m_s2: 9.81,
            upper_body_inertia: false,
            spring_min_length_m: 1e-3,
            ankle_reach_fraction: 0.99,
        }
    }
}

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

/// The read-only model: subject, prescribed motion, options and what follows from them.
#[derive(Clone, Debug)]
pub struct Model {
    /// The subject.
    pub subject: Subject,
    /// The prescribed motion.
    pub gait: GaitReference,
    /// Physics options.
    pub options: Options,
    legs: [LegGeometry; 2],
    pelvis: MassTensors,
    ankle_height_m: f64,
}

/// Everything that depends on time only (and the stance side): the prescribed motion, the
/// healthy hip torque and the swing leg's mass tensors. Tabulated once per step grid and shared.
#[derive(Clone, Copy, Debug)]
pub struct TimeSample {
    /// Time (s).
    pub t: f64,
    /// Stance side.
    pub stance: Side,
    /// Pelvis COM position (m, N).
    pub r_g: Vector3<f64>,
    /// Pelvis COM acceleration (m/s², N).
    pub a_g: Vector3<f64>,
    /// Desired angles (rad).
    pub q_d: Vector3<f64>,
    /// Desired rates (rad/s).
    pub qd_d: Vector3<f64>,
    /// Healthy stance-hip torque τ_d (N·m, N frame).
    pub tau_d: Vector3<f64>,
    /// Swing-leg mass tensors (P frame).
    pub swing: MassTensors,
}

/// The per-instant data of the pelvis and its device at (t, q, q̇), in the spirit of
/// pinocchio's `Data`: computed once by [`Model::pose`] and read by forward and inverse
/// dynamics, the hip force and the outputs.
#[derive(Clone, Copy, Debug)]
pub struct Pose<'a> {
    /// The time-only data of the instant (prescribed motion, τ_d, swing leg).
    pub ts: &'a TimeSample,
    /// Rotation, angular velocity and Ė_P·q̇ of the pelvis.
    pub kin: PelvisKinematics,
    /// The bodies of S: pelvis, point masses and swing leg (P frame).
    pub bodies: MassTensors,
}

/// One spring of a built device: geometry in P, anchor in N, unstretched length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeviceRod {
    /// Spring attachment s_i in P (m).
    pub attach_p: Vector3<f64>,
    /// Anchor A_i in N (m).
    pub anchor_n: Vector3<f64>,
    /// Stiffness (N/m).
    pub k: f64,
    /// Unstretched length L0 = L* − δ (m); negative = pulley spring.
    pub l0: f64,
}

/// A design made ready to simulate from a start time t0: unstretched lengths fixed in the
/// reference pose at t0, the point masses reduced to mass tensors.
#[derive(Clone, Debug, PartialEq)]
pub struct Device {
    /// The springs (rods with k = 0 are kept, with zero force).
    pub rods: Vec<DeviceRod>,
    /// Body-weight support (N).
    pub f_g_n: f64,
    /// Pelvis + point masses (P frame).
    pub fixed: MassTensors,
    /// The start time the unstretched lengths refer to (s).
    pub t0: f64,
}

/// Forces of one spring at an instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpringState {
    /// Length L (m).
    pub length_m: f64,
    /// Tension T = k(L − L0) (N); negative = compression.
    pub tension_n: f64,
    /// Force on the pelvis (N, N frame).
    pub force_n: Vector3<f64>,
}

impl Model {
    /// A model for `subject`, `gait` and `options`.
    pub fn new(
        subject: Subject,
        gait: GaitReference,
        options: Options,
    ) -> Result<Self, ModelError> {
        subject.validate()?;
        if !(options.gravity_m_s2.is_finite() && options.gravity_m_s2 >= 0.0) {
            return Err(ModelError::InvalidParameter {
                name: "gravity_m_s2".into(),
                value: options.gravity_m_s2,
                reason: "must be ≥ 0".into(),
            });
        }
        if !(options.spring_min_length_m.is_finite() && options.spring_min_length_m > 0.0) {
            return Err(ModelError::InvalidParameter {
                name: "spring_min_length_m".into(),
                value: options.spring_min_length_m,
                reason: "must be > 0".into(),
            });
        }
        if !(options.ankle_reach_fraction > 0.0 && options.ankle_reach_fraction <= 1.0) {
            return Err(ModelError::InvalidParameter {
                name: "ankle_reach_fraction".into(),
                value: options.ankle_reach_fraction,
                reason: "must be in (0, 1]".into(),
            });
        }
        let s = &subject;
        let hip_r = Vector3::from(s.hip_right_m);
        let leg = |sigma: f64| LegGeometry {
            hip: Vector3::new(sigma * hip_r.x, hip_r.y, hip_r.z),
            sigma,
            thigh: (
                s.thigh_mass_kg,
                s.thigh_length_m,
                s.thigh_com_fraction,
                s.thigh_mass_kg * (s.thigh_gyration_transverse * s.thigh_length_m).powi(2),
                s.thigh_mass_kg * (s.thigh_gyration_long * s.thigh_length_m).powi(2),
            ),
            shank: (
                s.shank_mass_kg,
                s.shank_length_m,
                s.shank_com_fraction,
                s.shank_mass_kg * (s.shank_gyration_transverse * s.shank_length_m).powi(2),
                s.shank_mass_kg * (s.shank_gyration_long * s.shank_length_m).powi(2),
            ),
            foot_mass: s.foot_mass_kg,
        };
        let pelvis = MassTensors::rigid_at_g(
            s.pelvis_mass_kg,
            Matrix3::from_diagonal(&Vector3::from(s.pelvis_inertia_kgm2)),
        );
        let mut model = Model {
            legs: [leg(1.0), leg(-1.0)],
            pelvis,
            subject,
            gait,
            options,
            ankle_height_m: 0.0,
        };
        model.ankle_height_m = model.compute_ankle_height();
        Ok(model)
    }

    /// The default model: 70 kg, 1.74 m, 8 harmonics, 0.6 m/s, T = 1.44 s.
    pub fn default_model() -> Self {
        let gait = GaitReference::embedded(
            DEFAULT_HARMONICS,
            DEFAULT_STRIDE_TIME_S,
            DEFAULT_BELT_SPEED_M_S,
        )
        .expect("embedded gait reference is valid");
        Model::new(Subject::default_subject(), gait, Options::default())
            .expect("default model is valid")
    }

    /// Stride time T (s).
    pub fn period(&self) -> f64 {
        self.gait.stride_time_s
    }

    /// Body weight M·g (N).
    pub fn body_weight_n(&self) -> f64 {
        self.subject.body_weight_n(self.options.gravity_m_s2)
    }

    /// Hip joint centre of leg `side` in P (m).
    pub fn hip(&self, side: Side) -> Vector3<f64> {
        self.legs[side.index()].hip
    }

    /// Geometry of leg `side`.
    pub fn leg(&self, side: Side) -> &LegGeometry {
        &self.legs[side.index()]
    }

    /// Stance-ankle height below the mean pelvis COM, H_a (m).
    pub fn ankle_height_m(&self) -> f64 {
        self.ankle_height_m
    }

    /// The stance interval containing `t_s` (s).
    pub fn stance(&self, t_s: f64) -> Stance {
        Stance::at(t_s, self.period())
    }

    /// Stance ankle position A(t) on the belt (m, N frame) for stance `side` at `t_s`:
    /// (σ·|hip x|, v·(t_mid − t), −H_a), t_mid the middle of the stance interval.
    pub fn stance_ankle(&self, t_s: f64, side: Side) -> Vector3<f64> {
        self.ankle_at(t_s, side, self.stance(t_s).mid_s)
    }

    /// The ankle at `t_s` of a stance of `side` whose middle is `t_mid_s`, at height `−H_a`.
    fn ankle_at(&self, t_s: f64, side: Side, t_mid_s: f64) -> Vector3<f64> {
        Vector3::new(
            side.sign() * self.subject.hip_right_m[0].abs(),
            self.gait.belt_speed_m_s * (t_mid_s - t_s),
            -self.ankle_height_m,
        )
    }

    fn compute_ankle_height(&self) -> f64 {
        let reach = self.options.ankle_reach_fraction * self.subject.leg_length_m();
        let period = self.period();
        let n = 2000;
        let mut h_a = f64::INFINITY;
        for i in 0..=2 * n {
            // Both stance intervals, ends included (approached from inside).
            let frac = (i % (n + 1)) as f64 / n as f64;
            let (t, stance) = if i <= n {
                (frac * 0.5 * period, Stance::of_half_cycle(0, period))
            } else {
                (
                    (0.5 + frac * 0.5) * period,
                    Stance::of_half_cycle(1, period),
                )
            };
            let side = stance.side;
            let t_in = t.clamp(0.0, period * 0.999_999_999);
            let g = self.gait.sample(t_in);
            let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
            let hip = g.r_g + kin.r * self.hip(side);
            let dx = hip.x - side.sign() * self.subject.hip_right_m[0].abs();
            let dy = hip.y - self.gait.belt_speed_m_s * (stance.mid_s - t);
            let room = reach * reach - dx * dx - dy * dy;
            h_a = h_a.min(room.max(0.0).sqrt() - hip.z);
        }
        h_a
    }

    /// Swing-leg relative bodies at `gait` for stance `stance` (the other leg swings).
    pub fn swing_bodies(&self, gait: &GaitSample, stance: Side) -> [RelativeBody; 3] {
        let swing = stance.other();
        let angles = match swing {
            Side::Right => &gait.right,
            Side::Left => &gait.left,
        };
        swing_leg(self.leg(swing), angles).bodies
    }

    /// Everything time-only at `t_s` for stance `stance`, including the healthy hip torque.
    pub fn time_sample(&self, t_s: f64, stance: Side) -> TimeSample {
        let g = self.gait.sample(t_s);
        let swing = MassTensors::of_bodies(&self.swing_bodies(&g, stance));
        let mut ts = TimeSample {
            t: t_s,
            stance,
            r_g: g.r_g,
            a_g: g.a_g,
            q_d: g.q_d,
            qd_d: g.qd_d,
            tau_d: Vector3::zeros(),
            swing,
        };
        ts.tau_d = self.healthy_torque(&ts, &g.qdd_d);
        ts
    }

    /// τ_d: inverse dynamics along the reference motion with no device and f_g = 0 (N·m, N).
    fn healthy_torque(&self, ts: &TimeSample, qdd_d: &Vector3<f64>) -> Vector3<f64> {
        let kin = PelvisKinematics::new(&ts.q_d, &ts.qd_d);
        let mut tot = self.pelvis;
        tot += &ts.swing;
        let (m, b) = self.balance(&tot, ts, &kin, 0.0, Vector3::zeros());
        let alpha = kin.e_p() * qdd_d + kin.edot_qd;
        kin.r * (m * alpha + b)
    }

    /// The balance τ^P = M α + b without springs: `tot` the bodies of S, `f_up_n` the
    /// upward force at G besides the upper body's weight (f_g + external), `spring_moment_p` the
    /// springs' moment about H (P frame). Returns (M, b).
    pub fn balance(
        &self,
        tot: &MassTensors,
        ts: &TimeSample,
        kin: &PelvisKinematics,
        f_up_n: f64,
        spring_moment_p: Vector3<f64>,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let g = self.options.gravity_m_s2;
        let rh = self.hip(ts.stance);
        let w = kin.omega_p;
        let rt = kin.r.transpose();
        let a_rel = rt * (ts.a_g + Vector3::new(0.0, 0.0, g));
        let m = Matrix3::identity() * (tot.q.trace() - rh.dot(&tot.c)) - tot.q
            + tot.c * rh.transpose()
            + tot.inertia;
        let qr = tot.q - rh * tot.c.transpose();
        let bias = (tot.c - rh * tot.m).cross(&a_rel)
            + (qr * w).cross(&w)
            + rh.cross(&tot.c) * w.norm_squared()
            + (w * (tot.p1 - rh.dot(&tot.pv)) - (tot.wv - tot.pv * rh.transpose()) * w) * 2.0
            + tot.ha
            - rh.cross(&tot.pa)
            + w.cross(&(tot.inertia * w))
            + tot.lm * w
            + tot.k0;
        // Vertical forces at G: support f_g (+ external) up, upper-body weight down, and with the
        // option the upper body's inertial force.
        let mut f_g_n = Vector3::new(0.0, 0.0, f_up_n - self.subject.upper_body_mass_kg * g);
        if self.options.upper_body_inertia {
            f_g_n -= ts.a_g * self.subject.upper_body_mass_kg;
        }
        let f_g_p = rt * f_g_n;
        let b = bias - spring_moment_p + rh.cross(&f_g_p);
        (m, b)
    }

    /// Pelvis + point masses of a design, P frame.
    pub fn fixed_tensors(&self, design: &Design) -> MassTensors {
        let mut t = self.pelvis;
        for r in &design.rods {
            let u = Vector3::new(r.beta_rad.cos(), r.beta_rad.sin(), 0.0);
            t += &MassTensors::point(r.m_kg, &(u * r.d_m_m));
        }
        t
    }

    /// Validate `design` and fix its unstretched lengths in the reference pose at `t0_s`.
    pub fn build_device(&self, design: &Design, t0_s: f64) -> Result<Device, ModelError> {
        design.validate(self.body_weight_n())?;
        let g = self.gait.sample(t0_s);
        let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
        let rods = design
            .rods
            .iter()
            .map(|r| {
                let u = Vector3::new(r.beta_rad.cos(), r.beta_rad.sin(), 0.0);
                let attach_p = u * r.d_s_m;
                let anchor_n = Vector3::new(r.x_o_m, r.y_o_m, r.z_o_m);
                let l_star = (anchor_n - (g.r_g + kin.r * attach_p)).norm();
                DeviceRod {
                    attach_p,
                    anchor_n,
                    k: r.k_n_per_m,
                    l0: l_star - r.delta_m,
                }
            })
            .collect();
        Ok(Device {
            rods,
            f_g_n: design.f_g_n,
            fixed: self.fixed_tensors(design),
            t0: t0_s,
        })
    }

    /// Springs' moment about the stance hip (P frame, N·m); errors on a collapsed spring.
    /// Writes each spring's state into `out` when given.
    pub fn spring_moment(
        &self,
        dev: &Device,
        kin: &PelvisKinematics,
        r_g: &Vector3<f64>,
        stance: Side,
        t_s: f64,
        mut out: Option<&mut [SpringState]>,
    ) -> Result<Vector3<f64>, ModelError> {
        let rh = self.hip(stance);
        let rt = kin.r.transpose();
        let mut moment = Vector3::zeros();
        for (i, rod) in dev.rods.iter().enumerate() {
            if rod.k == 0.0 && out.is_none() {
                continue;
            }
            let ell = rt * (rod.anchor_n - r_g) - rod.attach_p;
            let len = ell.norm();
            // NaN lengths count as collapsed too.
            if rod.k != 0.0 && (len.is_nan() || len < self.options.spring_min_length_m) {
                return Err(ModelError::SpringCollapsed {
                    rod: i + 1,
                    time_s: t_s,
                    length_m: len,
                    min_length_m: self.options.spring_min_length_m,
                });
            }
            let tension = rod.k * (len - rod.l0);
            let f = if rod.k == 0.0 {
                Vector3::zeros()
            } else {
                ell * (tension / len)
            };
            moment += (rod.attach_p - rh).cross(&f);
            if let Some(o) = out.as_deref_mut() {
                o[i] = SpringState {
                    length_m: len,
                    tension_n: tension,
                    force_n: kin.r * f,
                };
            }
        }
        Ok(moment)
    }

    /// The per-instant data of a device at (ts, q, q̇): built once, read by forward and
    /// inverse dynamics, the hip force and the outputs.
    pub fn pose<'a>(
        &self,
        dev: &Device,
        ts: &'a TimeSample,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
    ) -> Pose<'a> {
        let mut bodies = dev.fixed;
        bodies += &ts.swing;
        Pose {
            ts,
            kin: PelvisKinematics::new(q, qd),
            bodies,
        }
    }

    /// The balance τ^P = M α + b at `pose` (M, b), with an extra upward force at G
    /// `f_extra_n` (N); each spring's state is written into `springs` when given. Errors on a
    /// collapsed spring.
    pub fn balance_at(
        &self,
        dev: &Device,
        pose: &Pose,
        f_extra_n: f64,
        springs: Option<&mut [SpringState]>,
    ) -> Result<(Matrix3<f64>, Vector3<f64>), ModelError> {
        let ts = pose.ts;
        let sm = self.spring_moment(dev, &pose.kin, &ts.r_g, ts.stance, ts.t, springs)?;
        Ok(self.balance(&pose.bodies, ts, &pose.kin, dev.f_g_n + f_extra_n, sm))
    }

    /// q̈ (rad/s²) from the balance (M, b) at `pose` for a stance hip torque `tau_n` (N·m, N).
    pub fn solve_at(
        &self,
        pose: &Pose,
        m: &Matrix3<f64>,
        b: &Vector3<f64>,
        tau_n: &Vector3<f64>,
    ) -> Result<Vector3<f64>, ModelError> {
        let kin = &pose.kin;
        let singular = ModelError::Singular { time_s: pose.ts.t };
        let rhs = kin.r.transpose() * tau_n - b;
        let alpha = m.try_inverse().ok_or_else(|| singular.clone())? * rhs;
        let qdd = kin
            .e_p_solve(&(alpha - kin.edot_qd))
            .ok_or_else(|| singular.clone())?;
        if qdd.iter().all(|v| v.is_finite()) {
            Ok(qdd)
        } else {
            Err(singular)
        }
    }

    /// Forward dynamics: q̈ (rad/s²) at time sample `ts`, state (q, q̇), for a device, a stance
    /// hip torque `tau_n` (N·m, N frame) and an extra upward force at G `f_extra_n` (N).
    pub fn forward(
        &self,
        dev: &Device,
        ts: &TimeSample,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        tau_n: &Vector3<f64>,
        f_extra_n: f64,
    ) -> Result<Vector3<f64>, ModelError> {
        let pose = self.pose(dev, ts, q, qd);
        let (m, b) = self.balance_at(dev, &pose, f_extra_n, None)?;
        self.solve_at(&pose, &m, &b, tau_n)
    }

    /// Inverse dynamics: the stance hip torque τ_h (N·m, N frame) that produces q̈.
    pub fn inverse(
        &self,
        dev: &Device,
        ts: &TimeSample,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        qdd: &Vector3<f64>,
        f_extra_n: f64,
    ) -> Result<Vector3<f64>, ModelError> {
        let pose = self.pose(dev, ts, q, qd);
        let (m, b) = self.balance_at(dev, &pose, f_extra_n, None)?;
        let kin = &pose.kin;
        let alpha = kin.e_p() * qdd + kin.edot_qd;
        Ok(kin.r * (m * alpha + b))
    }

    /// Force of the stance thigh on the pelvis at H (N, N frame), from the Newton equation of
    /// S at `pose` with its q̈ `qdd` (rad/s²), the extra upward force `f_extra_n` (N) and the
    /// springs' states.
    pub fn hip_force(
        &self,
        dev: &Device,
        pose: &Pose,
        qdd: &Vector3<f64>,
        f_extra_n: f64,
        springs: &[SpringState],
    ) -> Vector3<f64> {
        let g = self.options.gravity_m_s2;
        let (kin, tot, ts) = (&pose.kin, &pose.bodies, pose.ts);
        let w = kin.omega_p;
        let alpha = kin.e_p() * qdd + kin.edot_qd;
        let a_rel = kin.r.transpose() * (ts.a_g + Vector3::new(0.0, 0.0, g));
        let sum_ma_p = a_rel * tot.m
            + alpha.cross(&tot.c)
            + w.cross(&w.cross(&tot.c))
            + w.cross(&tot.pv) * 2.0
            + tot.pa;
        let mut f_at_g = Vector3::new(
            0.0,
            0.0,
            dev.f_g_n + f_extra_n - self.subject.upper_body_mass_kg * g,
        );
        if self.options.upper_body_inertia {
            f_at_g -= ts.a_g * self.subject.upper_body_mass_kg;
        }
        let f_springs: Vector3<f64> = springs.iter().map(|s| s.force_n).sum();
        kin.r * sum_ma_p - f_springs - f_at_g
    }

    /// Stance-leg pose at `t_s` for pelvis angles `q` (inverse kinematics).
    pub fn stance_pose(
        &self,
        t_s: f64,
        stance: Side,
        r_g: &Vector3<f64>,
        r_p: &Matrix3<f64>,
    ) -> StanceLegPose {
        let hip = r_g + r_p * self.hip(stance);
        let ankle = self.stance_ankle(t_s, stance);
        stance_leg_ik(
            &hip,
            &ankle,
            r_p,
            self.subject.thigh_length_m,
            self.subject.shank_length_m,
            stance.sign(),
        )
    }

    /// The stance leg's hip–ankle distance over its length (l_t + l_s) at `t_s` (s) for pelvis
    /// angles `q` (rad) on the prescribed COM path: above 1 the leg cannot reach the belt.
    pub fn reach_ratio(&self, t_s: f64, q: &Vector3<f64>) -> f64 {
        let stance = self.stance(t_s).side;
        let r_g = self.gait.com_position(t_s);
        self.stance_pose(t_s, stance, &r_g, &rotation(q))
            .reach_ratio
    }

    /// As [`Model::stance_pose`], but an error when the leg cannot reach the ankle (for callers
    /// that need a true pose; the simulator itself goes on and reports the reach ratio).
    pub fn stance_pose_checked(
        &self,
        t_s: f64,
        stance: Side,
        r_g: &Vector3<f64>,
        r_p: &Matrix3<f64>,
    ) -> Result<StanceLegPose, ModelError> {
        let p = self.stance_pose(t_s, stance, r_g, r_p);
        if p.reach_ratio > 1.0 {
            Err(ModelError::LegOutOfReach {
                time_s: t_s,
                reach_ratio: p.reach_ratio,
            })
        } else {
            Ok(p)
        }
    }

    /// Ground reaction on the stance foot (N, N frame): the stance leg's Newton equation with
    /// the hip force `f_hip_n` (on the pelvis) and segment accelerations from a central
    /// difference (±0.1 ms) along the second-order Taylor path of q.
    #[allow(clippy::too_many_arguments)]
    pub fn ground_reaction(
        &self,
        t_s: f64,
        stance: Side,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        qdd: &Vector3<f64>,
        f_hip_n: &Vector3<f64>,
    ) -> Vector3<f64> {
        let eps = 1e-4;
        let s = &self.subject;
        let ankle_ref = self.stance_ankle(t_s, stance);
        let points = |dt: f64| {
            let qq = q + qd * dt + qdd * (0.5 * dt * dt);
            let kin = PelvisKinematics::new(&qq, &Vector3::zeros());
            let g = self.gait.sample(t_s + dt);
            let hip = g.r_g + kin.r * self.hip(stance);
            let ankle = ankle_ref - Vector3::new(0.0, self.gait.belt_speed_m_s * dt, 0.0);
            let p = stance_leg_ik(
                &hip,
                &ankle,
                &kin.r,
                s.thigh_length_m,
                s.shank_length_m,
                stance.sign(),
            );
            let thigh = hip + (p.knee - hip) * s.thigh_com_fraction;
            let shank = p.knee + (ankle - p.knee) * s.shank_com_fraction;
            (thigh, shank)
        };
        let (t0, s0) = points(0.0);
        let (tp, sp) = points(eps);
        let (tm, sm) = points(-eps);
        let acc =
            |p: Vector3<f64>, c: Vector3<f64>, m: Vector3<f64>| (p - c * 2.0 + m) / (eps * eps);
        let gz = Vector3::new(0.0, 0.0, self.options.gravity_m_s2);
        // Foot: point mass at the ankle, moving with the belt (no acceleration).
        (acc(tp, t0, tm) + gz) * s.thigh_mass_kg
            + (acc(sp, s0, sm) + gz) * s.shank_mass_kg
            + gz * s.foot_mass_kg
            + f_hip_n
    }
}
