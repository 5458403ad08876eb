//! The outputs of a run: every output at one instant ([`Outputs`], computed once per instant
//! by [`Simulator::outputs`] from one [`crate::model::dynamics::Pose`]), and each output defined
//! once ([`Output`]: its name, the CSV column and the co-simulation variable, its unit, what it is and how
//! it is read).

use crate::model::dynamics::SpringState;
use crate::model::kinematics::Side;
use crate::quantity::{Unit, ANGLE_IDS};
use crate::sim::run::Status;
use crate::sim::simulator::Simulator;
use nalgebra::Vector3;

/// Every output of the model at one instant (SI; angles in rad).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Time (s).
    pub t: f64,
    /// Stance side (right = 1 leg in stance for s ∈ [0, ½)).
    pub stance: Side,
    /// Pelvis angles ψ, θ, φ (rad).
    pub q: Vector3<f64>,
    /// Rates (rad/s).
    pub qd: Vector3<f64>,
    /// Accelerations (rad/s²); zero when the run has ended.
    pub qdd: Vector3<f64>,
    /// Desired angles (rad).
    pub q_d: Vector3<f64>,
    /// Desired rates (rad/s).
    pub qd_d: Vector3<f64>,
    /// Tracking error q − q_d (rad).
    pub error: Vector3<f64>,
    /// Running objective since t0.
    pub objective: f64,
    /// Patient's stance-hip torque a·τ_d + external (N·m, N frame).
    pub tau_patient_n: Vector3<f64>,
    /// Healthy (needed) stance-hip torque τ_d (N·m, N frame).
    pub tau_needed_n: Vector3<f64>,
    /// Device moment on the pelvis about G (springs, N·m, N frame).
    pub device_moment_n: Vector3<f64>,
    /// Device net force on the pelvis (springs and dampers, N, N frame).
    pub device_force_n: Vector3<f64>,
    /// Per spring: length (m), tension (N).
    pub springs: Vec<SpringState>,
    /// Force of the stance thigh on the pelvis at the hip (N, N frame).
    pub hip_force_n: Vector3<f64>,
    /// Ground reaction on the stance foot (N, N frame).
    pub ground_reaction_n: Vector3<f64>,
    /// Stance knee flexion (rad).
    pub stance_knee_rad: f64,
    /// Stance ankle angles (about belt X, about shank y) (rad).
    pub stance_ankle_rad: [f64; 2],
    /// Stance hip flexion, adduction, rotation (rad).
    pub stance_hip_rad: [f64; 3],
    /// Stance hip–ankle distance / leg length (> 1: out of reach; knee straight from 1.02 on).
    pub reach_ratio: f64,
}

impl Simulator {
    /// All outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let model = &self.ctx.model;
        let t = self.t;
        let stance = model.stance(t).side;
        let ts = model.time_sample(t, stance);
        let tau_patient = self.hip_torque_n(&ts);
        let pose = model.pose(&self.device, &ts, &self.q, &self.qd);
        let kin = &pose.kin;
        let mut springs = vec![SpringState::default(); self.device.rods.len()];
        let running = self.status == Status::Running;
        let balance = model.balance_at(&self.device, &pose, self.f_ext_n, Some(&mut springs));
        let qdd = match balance {
            Ok((m, b)) if running => model
                .solve_at(&pose, &m, &b, &tau_patient)
                .unwrap_or_else(|_| Vector3::zeros()),
            _ => Vector3::zeros(),
        };
        let device_moment_n = springs
            .iter()
            .zip(&self.device.rods)
            .map(|(s, r)| (kin.r * r.attach_p).cross(&s.force_n))
            .sum();
        let device_force_n: Vector3<f64> = springs.iter().map(|s| s.force_n).sum();
        let hip_force_n = model.hip_force(&self.device, &pose, &qdd, self.f_ext_n, &springs);
        let leg = model.stance_pose(t, stance, &ts.r_g, &kin.r);
        let ground_reaction_n =
            model.ground_reaction(t, stance, &self.q, &self.qd, &qdd, &hip_force_n);
        let clean = |v: Vector3<f64>| v.map(|x| if x.is_finite() { x } else { 0.0 });
        let springs = springs
            .into_iter()
            .map(|s| {
                let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
                SpringState {
                    length_m: finite(s.length_m),
                    tension_n: finite(s.tension_n),
                    length_rate_m_s: finite(s.length_rate_m_s),
                    damper_n: finite(s.damper_n),
                    force_n: clean(s.force_n),
                }
            })
            .collect();
        Outputs {
            t,
            stance,
            q: self.q,
            qd: self.qd,
            qdd: clean(qdd),
            q_d: ts.q_d,
            qd_d: ts.qd_d,
            error: self.q - ts.q_d,
            objective: self.quad.objective,
            tau_patient_n: tau_patient,
            tau_needed_n: ts.tau_d,
            device_moment_n: clean(device_moment_n),
            device_force_n: clean(device_force_n),
            springs,
            hip_force_n: clean(hip_force_n),
            ground_reaction_n: clean(ground_reaction_n),
            stance_knee_rad: leg.knee_flexion,
            stance_ankle_rad: leg.ankle,
            stance_hip_rad: leg.hip,
            reach_ratio: leg.reach_ratio,
        }
    }
}

/// Axis names of N-frame vector components.
const AXES: [&str; 3] = ["x", "y", "z"];

const ANGLE_WORDS: [&str; 3] = [
    "ψ, pelvis rotation about Z (+ = right side forward)",
    "θ, pelvis obliquity (+ = right side drops)",
    "φ, pelvis tilt (+ = front rises, posterior tilt)",
];

/// One output of the model (index `j` of a vector: 0, 1, 2 for ψ, θ, φ or x, y, z).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Output {
    /// Pelvis angle j (rad).
    Angle(usize),
    /// Pelvis angle rate j (rad/s).
    Rate(usize),
    /// Pelvis angle acceleration j (rad/s²).
    Acceleration(usize),
    /// Desired angle j (rad).
    Desired(usize),
    /// Desired rate j (rad/s).
    DesiredRate(usize),
    /// Tracking error j = angle − desired (rad).
    TrackingError(usize),
    /// Running objective since the start.
    Objective,
    /// Stance side (1 = right, 2 = left).
    StanceSide,
    /// Patient's stance-hip torque component (N·m, N frame).
    TorquePatient(usize),
    /// Healthy (needed) stance-hip torque component (N·m, N frame).
    TorqueNeeded(usize),
    /// Stance hip force on the pelvis, component (N, N frame).
    HipForce(usize),
    /// Device moment on the pelvis about its COM, component (N·m, N frame).
    DeviceMoment(usize),
    /// Spring length of rod i (m), 0-based.
    SpringLength(usize),
    /// Spring tension of rod i (N), 0-based.
    SpringTension(usize),
    /// Ground reaction on the stance foot, component (N, N frame).
    GroundReaction(usize),
    /// Stance knee flexion (rad).
    Knee,
    /// Stance ankle angle k (rad): 0 about the belt's X, 1 about the shank's y.
    Ankle(usize),
    /// Stance hip angle k (rad): flexion, adduction, rotation.
    HipAngle(usize),
    /// Stance hip–ankle distance / leg length.
    ReachRatio,
    /// Rate of change of the spring length of rod i (m/s), 0-based (trajectory CSV only).
    SpringRate(usize),
    /// Device net force on the pelvis, component (N, N frame) (trajectory CSV only).
    DeviceForce(usize),
}

impl Output {
    /// Every output of a device with `rods` rods, in the order of the CSV columns and the co-simulation
    /// output variables.
    pub fn all(rods: usize) -> Vec<Output> {
        let mut v = Vec::with_capacity(50 + 2 * rods);
        let three = |f: fn(usize) -> Output| (0..3).map(f);
        v.extend(three(Output::Angle));
        v.extend(three(Output::Rate));
        v.extend(three(Output::Acceleration));
        v.extend(three(Output::Desired));
        v.extend(three(Output::DesiredRate));
        v.extend(three(Output::TrackingError));
        v.push(Output::Objective);
        v.push(Output::StanceSide);
        v.extend(three(Output::TorquePatient));
        v.extend(three(Output::TorqueNeeded));
        v.extend(three(Output::HipForce));
        v.extend(three(Output::DeviceMoment));
        for i in 0..rods {
            v.push(Output::SpringLength(i));
            v.push(Output::SpringTension(i));
        }
        v.extend(three(Output::GroundReaction));
        v.push(Output::Knee);
        v.push(Output::Ankle(0));
        v.push(Output::Ankle(1));
        v.extend(three(Output::HipAngle));
        v.push(Output::ReachRatio);
        v
    }

    /// The outputs the trajectory CSV adds after [`Output::all`] (not co-simulation variables:
    /// appending them to the FMU would move the value references of its later variables):
    /// each spring's length rate, the device's net force.
    pub fn csv_extra(rods: usize) -> Vec<Output> {
        let mut v: Vec<Output> = (0..rods).map(Output::SpringRate).collect();
        v.extend((0..3).map(Output::DeviceForce));
        v
    }

    /// The name: the CSV column and the co-simulation variable (`pelvis.psi`, `device.rod[2].tension`).
    pub fn name(self) -> String {
        let a = |j: usize| ANGLE_IDS[j];
        match self {
            Output::Angle(j) => format!("pelvis.{}", a(j)),
            Output::Rate(j) => format!("pelvis.{}_dot", a(j)),
            Output::Acceleration(j) => format!("pelvis.{}_ddot", a(j)),
            Output::Desired(j) => format!("reference.{}", a(j)),
            Output::DesiredRate(j) => format!("reference.{}_dot", a(j)),
            Output::TrackingError(j) => format!("error.{}", a(j)),
            Output::Objective => "objective.value".into(),
            Output::StanceSide => "stance.side".into(),
            Output::TorquePatient(j) => format!("hip.torque_patient_{}", AXES[j]),
            Output::TorqueNeeded(j) => format!("hip.torque_needed_{}", AXES[j]),
            Output::HipForce(j) => format!("hip.force_{}", AXES[j]),
            Output::DeviceMoment(j) => format!("device.moment_{}", AXES[j]),
            Output::SpringLength(i) => format!("device.rod[{}].length", i + 1),
            Output::SpringTension(i) => format!("device.rod[{}].tension", i + 1),
            Output::GroundReaction(j) => format!("stance.ground_reaction_{}", AXES[j]),
            Output::Knee => "stance.knee".into(),
            Output::Ankle(k) => format!("stance.ankle_{}", AXES[k]),
            Output::HipAngle(k) => format!("stance.hip_{}", HIP_WORDS[k]),
            Output::ReachRatio => "stance.reach_ratio".into(),
            Output::SpringRate(i) => format!("device.rod[{}].rate", i + 1),
            Output::DeviceForce(j) => format!("device.force_{}", AXES[j]),
        }
    }

    /// SI unit (`N.m` for torques).
    pub fn unit(self) -> Option<&'static str> {
        let u = match self {
            Output::Angle(_)
            | Output::Desired(_)
            | Output::TrackingError(_)
            | Output::Knee
            | Output::Ankle(_)
            | Output::HipAngle(_) => Unit::Rad.symbol(),
            Output::Rate(_) | Output::DesiredRate(_) => "rad/s",
            Output::Acceleration(_) => "rad/s2",
            Output::TorquePatient(_) | Output::TorqueNeeded(_) | Output::DeviceMoment(_) => "N.m",
            Output::HipForce(_) | Output::GroundReaction(_) | Output::SpringTension(_) => {
                Unit::N.symbol()
            }
            Output::SpringLength(_) => Unit::M.symbol(),
            Output::SpringRate(_) => "m/s",
            Output::DeviceForce(_) => Unit::N.symbol(),
            Output::Objective | Output::StanceSide | Output::ReachRatio => return None,
        };
        Some(u)
    }

    /// What it is.
    pub fn description(self) -> String {
        let a = |j: usize| ANGLE_IDS[j];
        match self {
            Output::Angle(j) => format!("pelvis angle {}", ANGLE_WORDS[j]),
            Output::Rate(j) => format!("rate of {}", a(j)),
            Output::Acceleration(j) => format!(
                "acceleration of {} (forward dynamics at the current state and inputs; 0 \
                 after a divergence)",
                a(j)
            ),
            Output::Desired(j) => format!("desired {} of the healthy reference gait", a(j)),
            Output::DesiredRate(j) => format!("desired rate of {}", a(j)),
            Output::TrackingError(j) => format!("tracking error {0} − {0}_d", a(j)),
            Output::Objective => {
                "running objective ∫ Σ ((q − q_d)/d)^n dt since the start time".into()
            }
            Output::StanceSide => "stance leg (1 = right, 2 = left)".into(),
            Output::TorquePatient(j) => format!(
                "stance-hip torque on the pelvis, a·τ_d + external input, {} (N frame)",
                AXES[j]
            ),
            Output::TorqueNeeded(j) => format!(
                "healthy (needed) stance-hip torque τ_d of the reference gait without device, \
                 {} (N frame)",
                AXES[j]
            ),
            Output::HipForce(j) => format!(
                "force of the stance thigh on the pelvis at the hip, {} (N frame)",
                AXES[j]
            ),
            Output::DeviceMoment(j) => format!(
                "moment of the springs on the pelvis about its COM, {} (N frame)",
                AXES[j]
            ),
            Output::SpringLength(i) => {
                format!("spring length of rod {} (anchor to attachment)", i + 1)
            }
            Output::SpringTension(i) => format!(
                "spring tension of rod {} (k·(L − L0); negative = compression)",
                i + 1
            ),
            Output::GroundReaction(j) => {
                format!("ground reaction on the stance foot, {} (N frame)", AXES[j])
            }
            Output::Knee => {
                "stance knee flexion (0 = full extension; straightens smoothly from reach ratio \
                 0.99, straight from 1.02 on)"
                    .into()
            }
            Output::Ankle(0) => "stance ankle angle about the belt's X axis".into(),
            Output::Ankle(_) => "stance ankle angle about the shank's y axis".into(),
            Output::HipAngle(k) => format!("stance hip {} relative to the pelvis", HIP_WORDS[k]),
            Output::SpringRate(i) => format!(
                "rate of change of the spring length of rod {} (+ = lengthening)",
                i + 1
            ),
            Output::DeviceForce(j) => format!(
                "net force of the springs and dampers on the pelvis, {} (N frame)",
                AXES[j]
            ),
            Output::ReachRatio => "stance hip–ankle distance / leg length (> 1: the leg cannot \
                                   reach, knee reported straight from 1.02 on)"
                .into(),
        }
    }

    /// Whether the value is a whole number (the stance side), written without a fraction.
    pub fn is_integer(self) -> bool {
        self == Output::StanceSide
    }

    /// The value in `o`; never NaN or infinite (non-finite values read as 0).
    pub fn value(self, o: &Outputs) -> f64 {
        let v = match self {
            Output::Angle(j) => o.q[j],
            Output::Rate(j) => o.qd[j],
            Output::Acceleration(j) => o.qdd[j],
            Output::Desired(j) => o.q_d[j],
            Output::DesiredRate(j) => o.qd_d[j],
            Output::TrackingError(j) => o.error[j],
            Output::Objective => o.objective,
            Output::StanceSide => o.stance.number() as f64,
            Output::TorquePatient(j) => o.tau_patient_n[j],
            Output::TorqueNeeded(j) => o.tau_needed_n[j],
            Output::DeviceMoment(j) => o.device_moment_n[j],
            Output::SpringLength(i) => o.springs.get(i).map_or(0.0, |s| s.length_m),
            Output::SpringTension(i) => o.springs.get(i).map_or(0.0, |s| s.tension_n),
            Output::HipForce(j) => o.hip_force_n[j],
            Output::GroundReaction(j) => o.ground_reaction_n[j],
            Output::Knee => o.stance_knee_rad,
            Output::Ankle(k) => o.stance_ankle_rad[k],
            Output::HipAngle(k) => o.stance_hip_rad[k],
            Output::ReachRatio => o.reach_ratio,
            Output::SpringRate(i) => o.springs.get(i).map_or(0.0, |s| s.length_rate_m_s),
            Output::DeviceForce(j) => o.device_force_n[j],
        };
        if v.is_finite() {
            v
        } else {
            0.0
        }
    }
}

const HIP_WORDS: [&str; 3] = ["flexion", "adduction", "rotation"];
