//! Newton–Euler dynamics of the pelvis with its point masses and the swing leg (docs/MODEL.md §5).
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

use crate::model::device::MAX_RODS;
use crate::model::error::ModelError;
use crate::model::gait::{
    GaitReference, GaitSample, DEFAULT_BELT_SPEED_M_S, DEFAULT_HARMONICS, DEFAULT_STRIDE_TIME_S,
};
use crate::model::kinematics::{swing_leg, LegGeometry, PelvisKinematics, RelativeBody, Side};
use crate::model::scalar::{self, Real};
use crate::model::subject::Subject;
use nalgebra::{Matrix3, Vector3};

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

pub use crate::model::mass::MassTensors;
pub use crate::model::springs::{Device, DeviceRod, SpringState};

/// The read-only model: subject, prescribed motion, options and what follows from them.
#[derive(Clone, Debug)]
pub struct Model {
    /// The subject.
    pub subject: Subject,
    /// The prescribed motion.
    pub gait: GaitReference,
    /// Physics options.
    pub options: Options,
    /// Right and left leg geometry (from the subject).
    pub(crate) legs: [LegGeometry; 2],
    /// The pelvis alone as a rigid body at G (P frame).
    pub(crate) pelvis: MassTensors,
    /// Stance-ankle height H_a below the mean pelvis COM (m).
    pub(crate) ankle_height_m: f64,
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
    /// Pelvis COM velocity (m/s, N).
    pub v_g: Vector3<f64>,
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
/// dynamics, the hip force and the outputs. The state-dependent part is in the kernel's scalar
/// type `S` ([`Real`]); the bodies are time-only.
#[derive(Clone, Copy, Debug)]
pub struct Pose<'a, S = f64> {
    /// The time-only data of the instant (prescribed motion, τ_d, swing leg).
    pub ts: &'a TimeSample,
    /// Rotation, angular velocity and Ė_P·q̇ of the pelvis.
    pub kin: PelvisKinematics<S>,
    /// The bodies of S: pelvis, point masses and swing leg (P frame).
    pub bodies: MassTensors,
}

/// The time-only terms of the balance (★) of the bodies of S at one instant (P frame): M and
/// the combinations of the mass tensors with the stance hip r_H that b needs. Computed once per
/// instant ([`BalanceTerms::new`]), each exactly as the balance writes it, and read by every
/// right-hand side at that instant.
#[derive(Clone, Copy, Debug)]
pub struct BalanceTerms {
    /// Stance hip joint centre r_H (m, P frame).
    pub hip_p: Vector3<f64>,
    /// M = (tr Q − r_H·c)·1 − Q + c r_Hᵀ + ΣI (kg·m²): τ^P = M α + b.
    pub m: Matrix3<f64>,
    /// a_G + g e_z: the prescribed COM acceleration with gravity (m/s², N frame).
    pub a_up_n: Vector3<f64>,
    /// Q − r_H cᵀ (kg·m²).
    pub qr: Matrix3<f64>,
    /// c − r_H m (kg·m).
    pub c_rel: Vector3<f64>,
    /// r_H × c (kg·m²).
    pub hip_x_c: Vector3<f64>,
    /// p₁ − r_H·p_v (kg·m²/s).
    pub p1_rel: f64,
    /// W_v − p_v r_Hᵀ (kg·m²/s).
    pub wv_rel: Matrix3<f64>,
    /// r_H × p_a (N·m).
    pub hip_x_pa: Vector3<f64>,
    /// The upper body's inertial force m_u·a_G (N, N frame), subtracted at G with
    /// [`Options::upper_body_inertia`].
    pub upper_inertial_n: Vector3<f64>,
}

impl BalanceTerms {
    /// The terms of the bodies `tot` at time sample `ts` of `model`.
    #[inline]
    pub fn new(model: &Model, tot: &MassTensors, ts: &TimeSample) -> Self {
        let g = model.options.gravity_m_s2;
        let rh = model.hip(ts.stance);
        BalanceTerms {
            hip_p: rh,
            m: Matrix3::identity() * (tot.q.trace() - rh.dot(&tot.c)) - tot.q
                + tot.c * rh.transpose()
                + tot.inertia,
            a_up_n: ts.a_g + Vector3::new(0.0, 0.0, g),
            qr: tot.q - rh * tot.c.transpose(),
            c_rel: tot.c - rh * tot.m,
            hip_x_c: rh.cross(&tot.c),
            p1_rel: tot.p1 - rh.dot(&tot.pv),
            wv_rel: tot.wv - tot.pv * rh.transpose(),
            hip_x_pa: rh.cross(&tot.pa),
            upper_inertial_n: ts.a_g * model.subject.upper_body_mass_kg,
        }
    }
}

/// The time-only data of one rod at an instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct RodInstant {
    /// A_i − r_G: the anchor relative to the pelvis COM (m, N frame).
    pub anchor_rel_n: Vector3<f64>,
    /// s_i − r_H: the attachment relative to the stance hip (m, P frame).
    pub attach_rel_hip_p: Vector3<f64>,
}

/// The per-instant data of a device at one time sample, in the spirit of pinocchio's `Data`
/// (the [`Model`] stays read-only): everything of the right-hand side that depends on the
/// device and the time only, not on the state (q, q̇). Built once per distinct instant by
/// [`Model::instant`] (or renewed in place, [`Instant::update`]) and read by
/// [`Model::forward_at`] at every stage there (an RK4 step needs
/// two new instants, its middle and its end, the end being the next step's start).
#[derive(Clone, Debug)]
pub struct Instant<'a> {
    /// The device.
    pub dev: &'a Device,
    /// Time of the sample (s).
    pub t: f64,
    /// Pelvis COM position r_G (m, N frame).
    pub r_g: Vector3<f64>,
    /// Pelvis COM velocity (m/s, N frame).
    pub v_g: Vector3<f64>,
    /// The bodies of S: the device's fixed tensors plus the swing leg's (P frame).
    pub bodies: MassTensors,
    /// The time-only terms of the balance.
    pub terms: BalanceTerms,
    /// M⁻¹ (1/(kg·m²)), `None` where M is singular (an error of the forward dynamics there).
    pub m_inv: Option<Matrix3<f64>>,
    /// The first [`MAX_RODS`] rods' time-only data (a hand-built device with more rods has the
    /// rest computed where they are read).
    pub rods: [RodInstant; MAX_RODS],
}

impl Instant<'_> {
    /// Make this the instant of its device at time sample `ts` of `model`, in place (what
    /// [`Model::instant`] builds, without moving a new one into place: an RK4 step renews two).
    #[inline]
    pub fn update(&mut self, model: &Model, ts: &TimeSample) {
        self.t = ts.t;
        self.r_g = ts.r_g;
        self.v_g = ts.v_g;
        self.bodies = self.dev.fixed;
        self.bodies += &ts.swing;
        self.terms = BalanceTerms::new(model, &self.bodies, ts);
        self.m_inv = self.terms.m.try_inverse();
        self.fill_rods();
    }

    /// The rods' time-only data from the COM position and the stance hip.
    #[inline]
    fn fill_rods(&mut self) {
        for (r, rod) in self.rods.iter_mut().zip(&self.dev.rods) {
            *r = RodInstant {
                anchor_rel_n: rod.anchor_n - self.r_g,
                attach_rel_hip_p: rod.attach_p - self.terms.hip_p,
            };
        }
    }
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
            v_g: g.v_g,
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
    /// springs' moment about H (P frame). Returns (M, b): M is time-only, b depends on the
    /// state (in the kernel's scalar `S`).
    #[inline]
    pub fn balance<S: Real>(
        &self,
        tot: &MassTensors,
        ts: &TimeSample,
        kin: &PelvisKinematics<S>,
        f_up_n: f64,
        spring_moment_p: Vector3<S>,
    ) -> (Matrix3<f64>, Vector3<S>) {
        let terms = BalanceTerms::new(self, tot, ts);
        let b = self.balance_bias(tot, &terms, kin, f_up_n, spring_moment_p);
        (terms.m, b)
    }

    /// b of the balance τ^P = M α + b (N·m, P frame) from the bodies `tot` and their time-only
    /// `terms` at the state `kin`, with `f_up_n` and `spring_moment_p` as in
    /// [`Model::balance`].
    #[inline]
    fn balance_bias<S: Real>(
        &self,
        tot: &MassTensors,
        terms: &BalanceTerms,
        kin: &PelvisKinematics<S>,
        f_up_n: f64,
        spring_moment_p: Vector3<S>,
    ) -> Vector3<S> {
        let g = self.options.gravity_m_s2;
        let rh = terms.hip_p;
        let w = kin.omega_p;
        let a_rel = scalar::mat_t_vec_f(&kin.r, &terms.a_up_n);
        // The sum in its written order (term by term, as the f64 model always summed it).
        let mut bias = scalar::cross_f(&terms.c_rel, &a_rel)
            + scalar::cross(&scalar::f_mat_vec(&terms.qr, &w), &w);
        bias += scalar::scale_f(&terms.hip_x_c, scalar::dot(&w, &w));
        bias += scalar::mul_f(
            &(scalar::mul_f(&w, terms.p1_rel) - scalar::f_mat_vec(&terms.wv_rel, &w)),
            2.0,
        );
        bias = scalar::add_f(&bias, &tot.ha);
        bias = scalar::sub_f(&bias, &terms.hip_x_pa);
        bias += scalar::cross(&w, &scalar::f_mat_vec(&tot.inertia, &w));
        bias += scalar::f_mat_vec(&tot.lm, &w);
        bias = scalar::add_f(&bias, &tot.k0);
        // Vertical forces at G: support f_g (+ external) up, upper-body weight down, and with the
        // option the upper body's inertial force.
        let mut f_g_n = Vector3::new(0.0, 0.0, f_up_n - self.subject.upper_body_mass_kg * g);
        if self.options.upper_body_inertia {
            f_g_n -= terms.upper_inertial_n;
        }
        let f_g_p = scalar::mat_t_vec_f(&kin.r, &f_g_n);
        bias - spring_moment_p + scalar::cross_f(&rh, &f_g_p)
    }

    /// The per-instant data of device `dev` at time sample `ts` ([`Instant`]): its bodies,
    /// M and M⁻¹, the balance's time-only terms and the rods' relative positions.
    #[inline]
    pub fn instant<'a>(&self, dev: &'a Device, ts: &TimeSample) -> Instant<'a> {
        let mut bodies = dev.fixed;
        bodies += &ts.swing;
        self.instant_of_bodies(dev, ts, bodies)
    }

    /// [`Model::instant`] with the bodies of S given (those of a [`Pose`]).
    #[inline]
    fn instant_of_bodies<'a>(
        &self,
        dev: &'a Device,
        ts: &TimeSample,
        bodies: MassTensors,
    ) -> Instant<'a> {
        let terms = BalanceTerms::new(self, &bodies, ts);
        let mut inst = Instant {
            dev,
            t: ts.t,
            r_g: ts.r_g,
            v_g: ts.v_g,
            bodies,
            m_inv: terms.m.try_inverse(),
            terms,
            rods: [RodInstant::default(); MAX_RODS],
        };
        inst.fill_rods();
        inst
    }
    /// The per-instant data of a device at (ts, q, q̇): built once, read by forward and
    /// inverse dynamics, the hip force and the outputs.
    #[inline]
    pub fn pose<'a, S: Real>(
        &self,
        dev: &Device,
        ts: &'a TimeSample,
        q: &Vector3<S>,
        qd: &Vector3<S>,
    ) -> Pose<'a, S> {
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
    #[inline]
    pub fn balance_at(
        &self,
        dev: &Device,
        pose: &Pose,
        f_extra_n: f64,
        springs: Option<&mut [SpringState]>,
    ) -> Result<(Matrix3<f64>, Vector3<f64>), ModelError> {
        let min = self.options.spring_min_length_m;
        self.balance_at_min(dev, pose, f_extra_n, springs, min)
    }

    /// [`Model::balance_at`] with springs shorter than `min_length_m` (m) counted as collapsed.
    #[inline]
    fn balance_at_min<S: Real>(
        &self,
        dev: &Device,
        pose: &Pose<S>,
        f_extra_n: f64,
        springs: Option<&mut [SpringState]>,
        min_length_m: f64,
    ) -> Result<(Matrix3<f64>, Vector3<S>), ModelError> {
        let inst = self.instant_of_bodies(dev, pose.ts, pose.bodies);
        let b = self.balance_bias_at(&inst, &pose.kin, f_extra_n, springs, min_length_m)?;
        Ok((inst.terms.m, b))
    }

    /// b of the balance at instant `inst` and state `kin` with the extra upward force
    /// `f_extra_n` (N); each spring's state is written into `springs` when given, springs shorter
    /// than `min_length_m` (m) are collapsed (an error).
    #[inline]
    fn balance_bias_at<S: Real>(
        &self,
        inst: &Instant,
        kin: &PelvisKinematics<S>,
        f_extra_n: f64,
        springs: Option<&mut [SpringState]>,
        min_length_m: f64,
    ) -> Result<Vector3<S>, ModelError> {
        let sm = self.spring_moment(inst, kin, springs, min_length_m)?;
        let f_up_n = inst.dev.f_g_n + f_extra_n;
        Ok(self.balance_bias(&inst.bodies, &inst.terms, kin, f_up_n, sm))
    }

    /// q̈ (rad/s²) from the balance (M, b) at `pose` for a stance hip torque `tau_n` (N·m, N).
    #[inline]
    pub fn solve_at<S: Real>(
        &self,
        pose: &Pose<S>,
        m: &Matrix3<f64>,
        b: &Vector3<S>,
        tau_n: &Vector3<f64>,
    ) -> Result<Vector3<S>, ModelError> {
        let singular = || ModelError::Singular { time_s: pose.ts.t };
        let m_inv = m.try_inverse().ok_or_else(singular)?;
        self.solve_with_inverse(pose.ts.t, &pose.kin, &m_inv, b, tau_n)
    }

    /// q̈ (rad/s²) at time `t_s` (s, for the error) and state `kin` from M⁻¹ `m_inv`
    /// (1/(kg·m²)) and b (N·m) for a stance hip torque `tau_n` (N·m, N frame).
    #[inline]
    fn solve_with_inverse<S: Real>(
        &self,
        t_s: f64,
        kin: &PelvisKinematics<S>,
        m_inv: &Matrix3<f64>,
        b: &Vector3<S>,
        tau_n: &Vector3<f64>,
    ) -> Result<Vector3<S>, ModelError> {
        let singular = || ModelError::Singular { time_s: t_s };
        let rhs = scalar::mat_t_vec_f(&kin.r, tau_n) - b;
        let alpha = scalar::f_mat_vec(m_inv, &rhs);
        let qdd = kin.e_p_solve(&(alpha - kin.edot_qd)).ok_or_else(singular)?;
        if qdd
            .iter()
            .all(|v| v.find_value(|x| !x.is_finite()).is_none())
        {
            Ok(qdd)
        } else {
            Err(singular())
        }
    }

    /// Forward dynamics: q̈ (rad/s²) at time sample `ts`, state (q, q̇), for a device, a stance
    /// hip torque `tau_n` (N·m, N frame) and an extra upward force at G `f_extra_n` (N).
    /// A point of a solution: a spring shorter than the 1 mm rule (`Options`) is collapsed.
    pub fn forward(
        &self,
        dev: &Device,
        ts: &TimeSample,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        tau_n: &Vector3<f64>,
        f_extra_n: f64,
    ) -> Result<Vector3<f64>, ModelError> {
        let min = self.options.spring_min_length_m;
        self.forward_min(dev, ts, q, qd, tau_n, f_extra_n, min)
    }

    /// [`Model::forward`] with springs shorter than `min_length_m` (m) counted as collapsed: the
    /// integrator's intermediate stages pass 0 (a stage state is not a point of the solution,
    /// docs/MODEL.md §4; only a length of zero, where ℓ/L has no direction, stops it there).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn forward_min<S: Real>(
        &self,
        dev: &Device,
        ts: &TimeSample,
        q: &Vector3<S>,
        qd: &Vector3<S>,
        tau_n: &Vector3<f64>,
        f_extra_n: f64,
        min_length_m: f64,
    ) -> Result<Vector3<S>, ModelError> {
        let inst = self.instant(dev, ts);
        self.forward_at(&inst, q, qd, tau_n, f_extra_n, min_length_m)
    }

    /// [`Model::forward_min`] at the per-instant data `inst` of its device and time sample
    /// (built once by [`Model::instant`] and shared by every stage at that instant): q̈
    /// (rad/s²) at the state (q, q̇) (rad, rad/s) for a stance hip torque `tau_n` (N·m, N
    /// frame) and an extra upward force at G `f_extra_n` (N), springs shorter than
    /// `min_length_m` (m) collapsed. Bit for bit what `forward_min` computes, with the same
    /// errors in the same order (a collapsed spring before a singular M).
    #[inline]
    pub fn forward_at<S: Real>(
        &self,
        inst: &Instant,
        q: &Vector3<S>,
        qd: &Vector3<S>,
        tau_n: &Vector3<f64>,
        f_extra_n: f64,
        min_length_m: f64,
    ) -> Result<Vector3<S>, ModelError> {
        let kin = PelvisKinematics::new(q, qd);
        let b = self.balance_bias_at(inst, &kin, f_extra_n, None, min_length_m)?;
        let m_inv = inst
            .m_inv
            .as_ref()
            .ok_or(ModelError::Singular { time_s: inst.t })?;
        self.solve_with_inverse(inst.t, &kin, m_inv, &b, tau_n)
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
}
