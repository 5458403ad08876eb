//! The controller's one ordered variable table (value reference = position), the units it
//! uses, and where each value lives ([`Access`]).
//!
//! Inputs carry the names of the pelvis FMU's outputs they are connected to (`pelvis.psi`,
//! `reference.psi_dot`, `hip.torque_needed_x`, …), so every connection of the SSP system
//! joins two equal names except the torque: `hip.torque_x` → `input.hip_torque_x`.

use fmi_glue::{Causality, Initial, VarType, Variability};
use std::sync::OnceLock;

/// A row of this FMU's table.
pub type Variable = fmi_glue::Variable<Access>;

/// Angle names, in the order ψ, θ, φ.
pub const ANGLES: [&str; 3] = ["psi", "theta", "phi"];
/// N-frame axis names.
pub const AXES: [&str; 3] = ["x", "y", "z"];

/// Largest |angle| of a pelvis or reference angle input (rad): two turns, far beyond any gait
/// (the pelvis FMU stops as diverged at its divergence limit, at most a quarter turn).
pub const MAX_ANGLE_RAD: f64 = 2.0 * std::f64::consts::TAU;
/// Largest |rate| of a pelvis or reference rate input (rad/s).
pub const MAX_RATE_RAD_S: f64 = 1000.0;
/// Largest |τ_d| input (N·m): the pelvis FMU's bound of its hip torque input.
pub const MAX_TORQUE_NM: f64 = 10_000.0;
/// Largest proportional gain (N·m/rad): 40× the default's largest.
pub const MAX_KP_NM_PER_RAD: f64 = 1.0e6;
/// Largest derivative gain (N·m·s/rad).
pub const MAX_KD_NMS_PER_RAD: f64 = 1.0e5;

/// The parameters, in table order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamId {
    /// `subject.ability`.
    Ability,
    /// `gain.kp_<angle>` (0 = ψ, 1 = θ, 2 = φ).
    Kp(usize),
    /// `gain.kd_<angle>`.
    Kd(usize),
}

/// The inputs, in table order (their position is [`InputId::index`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputId {
    /// `pelvis.<angle>` (rad).
    Angle(usize),
    /// `pelvis.<angle>_dot` (rad/s).
    Rate(usize),
    /// `reference.<angle>` (rad).
    RefAngle(usize),
    /// `reference.<angle>_dot` (rad/s).
    RefRate(usize),
    /// `hip.torque_needed_<axis>` (N·m).
    TauD(usize),
}

/// Number of inputs.
pub const N_INPUTS: usize = 15;

impl InputId {
    /// Position among the inputs (and in the model's input array).
    pub fn index(self) -> usize {
        match self {
            InputId::Angle(j) => j,
            InputId::Rate(j) => 3 + j,
            InputId::RefAngle(j) => 6 + j,
            InputId::RefRate(j) => 9 + j,
            InputId::TauD(k) => 12 + k,
        }
    }
}

/// Where a variable's value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// `time`.
    Time,
    /// A parameter.
    Param(ParamId),
    /// An input.
    Input(InputId),
    /// `hip.torque_<axis>` (N frame axis 0, 1, 2).
    Torque(usize),
}

fn row(
    name: String,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    description: String,
    access: Access,
) -> Variable {
    let display_unit = unit.and_then(fmi_glue::units::display_unit);
    Variable {
        name,
        value_reference: 0,
        ty: VarType::Float64,
        causality,
        variability,
        initial: match causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output => Some(Initial::Calculated),
            _ => None,
        },
        description,
        unit,
        display_unit,
        start: None,
        min: None,
        max: None,
        nominal: None,
        access,
    }
}

fn param(name: String, unit: Option<&'static str>, d: String, id: ParamId, start: f64) -> Variable {
    Variable {
        start: Some(start),
        min: Some(0.0),
        max: Some(match id {
            ParamId::Ability => 1.0,
            ParamId::Kp(_) => MAX_KP_NM_PER_RAD,
            ParamId::Kd(_) => MAX_KD_NMS_PER_RAD,
        }),
        ..row(
            name,
            Causality::Parameter,
            Variability::Tunable,
            unit,
            d,
            Access::Param(id),
        )
    }
}

fn input(name: String, unit: &'static str, d: String, id: InputId) -> Variable {
    let bound = match id {
        InputId::Angle(_) | InputId::RefAngle(_) => MAX_ANGLE_RAD,
        InputId::Rate(_) | InputId::RefRate(_) => MAX_RATE_RAD_S,
        InputId::TauD(_) => MAX_TORQUE_NM,
    };
    Variable {
        start: Some(0.0),
        min: Some(-bound),
        max: Some(bound),
        ..row(
            name,
            Causality::Input,
            Variability::Continuous,
            Some(unit),
            d,
            Access::Input(id),
        )
    }
}

fn build() -> Vec<Variable> {
    let mut v = vec![row(
        "time".into(),
        Causality::Independent,
        Variability::Continuous,
        Some("s"),
        "simulation time (the communication time)".into(),
        Access::Time,
    )];
    v.push(param(
        "subject.ability".into(),
        None,
        "pelvic ability a of the patient: the controller's feedforward is a·τ_d (0 = none, \
         1 = healthy); in the SSP system the pelvis FMU's own subject.ability is 0"
            .into(),
        ParamId::Ability,
        crate::DEFAULT_ABILITY,
    ));
    for (j, a) in ANGLES.iter().enumerate() {
        v.push(param(
            format!("gain.kp_{a}"),
            Some("N.m/rad"),
            format!(
                "proportional gain K_p on {a}_d − {a} (rad), torque on the N frame's {} axis",
                AXES[crate::AXIS_OF_ANGLE[j]]
            ),
            ParamId::Kp(j),
            crate::DEFAULT_KP[j],
        ));
    }
    for (j, a) in ANGLES.iter().enumerate() {
        v.push(param(
            format!("gain.kd_{a}"),
            Some("N.m.s/rad"),
            format!(
                "derivative gain K_d on {a}_dot_d − {a}_dot (rad/s), torque on the N frame's {} \
                 axis",
                AXES[crate::AXIS_OF_ANGLE[j]]
            ),
            ParamId::Kd(j),
            crate::DEFAULT_KD[j],
        ));
    }
    for (j, a) in ANGLES.iter().enumerate() {
        v.push(input(
            format!("pelvis.{a}"),
            "rad",
            format!("pelvis angle {a} (connect the pelvis FMU's pelvis.{a})"),
            InputId::Angle(j),
        ));
    }
    for (j, a) in ANGLES.iter().enumerate() {
        v.push(input(
            format!("pelvis.{a}_dot"),
            "rad/s",
            format!("pelvis rate of {a} (connect pelvis.{a}_dot)"),
            InputId::Rate(j),
        ));
    }
    for (j, a) in ANGLES.iter().enumerate() {
        v.push(input(
            format!("reference.{a}"),
            "rad",
            format!("desired {a} of the healthy reference gait (connect reference.{a})"),
            InputId::RefAngle(j),
        ));
    }
    for (j, a) in ANGLES.iter().enumerate() {
        v.push(input(
            format!("reference.{a}_dot"),
            "rad/s",
            format!("desired rate of {a} (connect reference.{a}_dot)"),
            InputId::RefRate(j),
        ));
    }
    for (k, x) in AXES.iter().enumerate() {
        v.push(input(
            format!("hip.torque_needed_{x}"),
            "N.m",
            format!(
                "healthy stance-hip torque τ_d of the reference gait, {x} (N frame; connect \
                 hip.torque_needed_{x})"
            ),
            InputId::TauD(k),
        ));
    }
    for (k, x) in AXES.iter().enumerate() {
        v.push(row(
            format!("hip.torque_{x}"),
            Causality::Output,
            Variability::Continuous,
            Some("N.m"),
            format!(
                "stance-hip torque of the patient on the pelvis, {x} (N frame): a·τ_d + PD \
                 feedback, from the current inputs (connect to input.hip_torque_{x})"
            ),
            Access::Torque(k),
        ));
    }
    for (i, x) in v.iter_mut().enumerate() {
        x.value_reference = i as u32;
    }
    v
}

/// The ordered variable table.
pub fn variables() -> &'static [Variable] {
    static T: OnceLock<Vec<Variable>> = OnceLock::new();
    T.get_or_init(build)
}

/// The variable called `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

/// The inputs (their positions among the inputs) output `hip.torque_<axis>` depends on:
/// the angle fed back on that axis, its rate, their references and τ_d on the axis.
pub fn torque_dependencies(axis: usize) -> &'static [usize] {
    static D: OnceLock<[Vec<usize>; 3]> = OnceLock::new();
    &D.get_or_init(|| {
        [0, 1, 2].map(|k| {
            let j = crate::AXIS_OF_ANGLE
                .iter()
                .position(|&a| a == k)
                .expect("every axis has an angle");
            let mut d = vec![
                InputId::Angle(j).index(),
                InputId::Rate(j).index(),
                InputId::RefAngle(j).index(),
                InputId::RefRate(j).index(),
                InputId::TauD(k).index(),
            ];
            d.sort_unstable();
            d
        })
    })[axis]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_sit_at_their_index() {
        let inputs: Vec<&Variable> = variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .collect();
        assert_eq!(inputs.len(), N_INPUTS);
        for (i, v) in inputs.iter().enumerate() {
            match v.access {
                Access::Input(id) => assert_eq!(id.index(), i, "{}", v.name),
                _ => panic!("{} is not an input", v.name),
            }
        }
        assert_eq!(torque_dependencies(0), &[2, 5, 8, 11, 12]);
        assert_eq!(torque_dependencies(2), &[0, 3, 6, 9, 14]);
    }
}
