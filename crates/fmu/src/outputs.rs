//! This model's outputs: what each output variable reads from the simulator's [`Outputs`]
//! and which inputs it depends on directly (ModelStructure).

use pelvic_core::sim::Outputs;

/// An output of the model, read from [`Outputs`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputId {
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
    /// Stance side (`PelvicAssist.Side`).
    StanceSide,
    /// Patient's stance-hip torque component (N·m, N frame).
    TorquePatient(usize),
    /// Healthy (needed) stance-hip torque component (N·m, N frame).
    TorqueNeeded(usize),
    /// Device moment on the pelvis about its COM, component (N·m, N frame).
    DeviceMoment(usize),
    /// Spring length of rod i (m).
    SpringLength(usize),
    /// Spring tension of rod i (N).
    SpringTension(usize),
    /// Stance hip force on the pelvis, component (N, N frame).
    HipForce(usize),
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
}

impl OutputId {
    /// The value in `o`; never NaN or infinite (non-finite values read as 0).
    pub fn eval(self, o: &Outputs) -> f64 {
        let v = match self {
            OutputId::Angle(j) => o.q[j],
            OutputId::Rate(j) => o.qd[j],
            OutputId::Acceleration(j) => o.qdd[j],
            OutputId::Desired(j) => o.q_d[j],
            OutputId::DesiredRate(j) => o.qd_d[j],
            OutputId::TrackingError(j) => o.error[j],
            OutputId::Objective => o.objective,
            OutputId::StanceSide => o.stance.number() as f64,
            OutputId::TorquePatient(j) => o.tau_patient_n[j],
            OutputId::TorqueNeeded(j) => o.tau_needed_n[j],
            OutputId::DeviceMoment(j) => o.device_moment_n[j],
            OutputId::SpringLength(i) => o.springs.get(i).map_or(0.0, |s| s.length_m),
            OutputId::SpringTension(i) => o.springs.get(i).map_or(0.0, |s| s.tension_n),
            OutputId::HipForce(j) => o.hip_force_n[j],
            OutputId::GroundReaction(j) => o.ground_reaction_n[j],
            OutputId::Knee => o.stance_knee_rad,
            OutputId::Ankle(k) => o.stance_ankle_rad[k],
            OutputId::HipAngle(k) => o.stance_hip_rad[k],
            OutputId::ReachRatio => o.reach_ratio,
        };
        if v.is_finite() {
            v
        } else {
            0.0
        }
    }

    /// The inputs (0..[`crate::variables::N_INPUTS`]: hip torque x, y, z, support force) this output depends on
    /// directly at the same instant (direct feedthrough); the rest depend on the state only.
    pub fn input_dependencies(self) -> &'static [usize] {
        match self {
            // q̈ solves the balance with the input torque and force on the right-hand side;
            // the hip force and the ground reaction follow from q̈ and the support force.
            OutputId::Acceleration(_) | OutputId::HipForce(_) | OutputId::GroundReaction(_) => {
                &[0, 1, 2, 3]
            }
            // a·τ_d + τ_ext.
            OutputId::TorquePatient(0) => &[0],
            OutputId::TorquePatient(1) => &[1],
            OutputId::TorquePatient(_) => &[2],
            _ => &[],
        }
    }
}
