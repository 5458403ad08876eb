//! The table itself: every variable of the FMU, in ModelVariables order (value reference =
//! position), built once from the model's parameter metadata.

use crate::outputs::OutputId;
use crate::params::{ParamId, Params};
use crate::variables::{
    Access, Causality, Initial, VarType, Variability, Variable, ANGLE_NAMES, ANGLE_WORDS, AXES,
    GRAVITY_M_S2, MAX_SUBJECT_MASS_KG, N_RODS, PRESET, ROD_FMI_NAMES, SIDE,
};
use pelvic_core::model::device::{F_G_INFO, ROD_PARAMS};
use pelvic_core::model::gait::{GaitCoefficients, EMBEDDED_COEFFICIENTS};
use std::sync::OnceLock;

/// Unit of a per-rod parameter from its SI unit in [`ROD_PARAMS`].
fn display_unit_for(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        "rad/s2" => Some("deg/s2"),
        _ => None,
    }
}

fn static_unit(unit: &str) -> &'static str {
    match unit {
        "rad" => "rad",
        "m" => "m",
        "N/m" => "N/m",
        "kg" => "kg",
        "N" => "N",
        other => panic!("unit {other} has no UnitDefinition"),
    }
}

/// Largest harmonic count stored in the embedded gait coefficients.
pub fn max_harmonics() -> usize {
    static MAX: OnceLock<usize> = OnceLock::new();
    *MAX.get_or_init(|| {
        let c: GaitCoefficients = serde_json::from_str(EMBEDDED_COEFFICIENTS)
            .expect("the embedded gait coefficients parse");
        c.signals
            .values()
            .map(|s| s.series.harmonics())
            .min()
            .unwrap_or(0)
    })
}

struct Builder {
    vars: Vec<Variable>,
}

impl Builder {
    fn push(&mut self, mut v: Variable) {
        v.value_reference = self.vars.len() as u32;
        self.vars.push(v);
    }

    #[allow(clippy::too_many_arguments)]
    fn param(
        &mut self,
        name: String,
        ty: VarType,
        variability: Variability,
        description: String,
        unit: Option<&'static str>,
        bounds: (Option<f64>, Option<f64>),
        nominal: Option<f64>,
        id: ParamId,
    ) {
        let start = Params::default().get(id);
        self.push(Variable {
            name,
            value_reference: 0,
            ty,
            causality: Causality::Parameter,
            variability,
            initial: Some(Initial::Exact),
            description,
            unit,
            display_unit: unit.and_then(display_unit_for),
            start: Some(start),
            min: bounds.0,
            max: bounds.1,
            nominal,
            access: Access::Param(id),
        });
    }

    fn fixed_real(
        &mut self,
        name: &str,
        description: &str,
        unit: Option<&'static str>,
        bounds: (f64, f64),
        id: ParamId,
    ) {
        self.param(
            name.into(),
            VarType::Real,
            Variability::Fixed,
            description.into(),
            unit,
            (Some(bounds.0), Some(bounds.1)),
            None,
            id,
        );
    }

    fn output(
        &mut self,
        name: String,
        ty: VarType,
        description: String,
        unit: Option<&'static str>,
        id: OutputId,
    ) {
        let variability = match ty {
            VarType::Real => Variability::Continuous,
            _ => Variability::Discrete,
        };
        self.push(Variable {
            name,
            value_reference: 0,
            ty,
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            description,
            unit,
            display_unit: unit.and_then(display_unit_for),
            start: None,
            min: None,
            max: None,
            nominal: None,
            access: Access::Output(id),
        });
    }

    fn real_out(&mut self, name: String, description: String, unit: &'static str, id: OutputId) {
        self.output(name, VarType::Real, description, Some(unit), id);
    }
}

/// Build the table (see [`crate::variables::variables`], which keeps it).
pub(crate) fn build() -> Vec<Variable> {
    let mut b = Builder { vars: Vec::new() };
    b.push(Variable {
        name: "time".into(),
        value_reference: 0,
        ty: VarType::Real,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: None,
        description: "simulation time (the communication time)".into(),
        unit: Some("s"),
        display_unit: None,
        start: None,
        min: None,
        max: None,
        nominal: None,
        access: Access::Time,
    });

    // --- Device design: 9 values per rod, then f_g (MODEL.md §4, Table 1). ---
    for rod in 0..N_RODS {
        for (k, info) in ROD_PARAMS.iter().enumerate() {
            let unit = static_unit(info.unit);
            let nominal = match info.name {
                "k" => Some(100.0),
                _ => None,
            };
            b.param(
                format!("device.rod[{}].{}", rod + 1, ROD_FMI_NAMES[k]),
                VarType::Real,
                if info.tunable {
                    Variability::Tunable
                } else {
                    Variability::Fixed
                },
                format!(
                    "rod {} {} ({}): {}",
                    rod + 1,
                    info.name,
                    info.unit,
                    info.description
                ),
                Some(unit),
                (Some(info.lower), Some(info.upper)),
                nominal,
                ParamId::Design(9 * rod + k),
            );
        }
    }
    b.param(
        "device.f_g".into(),
        VarType::Real,
        if F_G_INFO.tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        },
        format!(
            "{} (N); at most the subject's body weight M·g, checked at initialization \
             (686.7 N for 70 kg)",
            F_G_INFO.description
        ),
        Some("N"),
        (
            Some(F_G_INFO.lower),
            Some(MAX_SUBJECT_MASS_KG * GRAVITY_M_S2),
        ),
        Some(500.0),
        ParamId::Design(9 * N_RODS),
    );
    b.param(
        "device.preset".into(),
        VarType::Enumeration(&PRESET),
        Variability::Fixed,
        "design preset: sets every device.* design value that is not set explicitly \
         (0 = table2, 1 = none)"
            .into(),
        None,
        (None, None),
        None,
        ParamId::Preset,
    );

    // --- Subject and gait. ---
    b.param(
        "subject.ability".into(),
        VarType::Real,
        Variability::Tunable,
        "pelvic ability a: the patient produces a·τ_d of the healthy stance-hip torque τ_d \
         (0 = none, 1 = healthy)"
            .into(),
        None,
        (Some(0.0), Some(1.0)),
        None,
        ParamId::Ability,
    );
    b.fixed_real(
        "subject.mass",
        "body mass M (segment masses scale with it, Winter 2009)",
        Some("kg"),
        (10.0, MAX_SUBJECT_MASS_KG),
        ParamId::Mass,
    );
    b.fixed_real(
        "subject.height",
        "body height H (segment lengths scale with it)",
        Some("m"),
        (0.8, 2.5),
        ParamId::Height,
    );
    b.param(
        "subject.upper_body_inertia".into(),
        VarType::Boolean,
        Variability::Fixed,
        "add the upper body's inertial force −m_u·a_G at the pelvis COM (false: its weight \
         only, the paper's choice); applies to the healthy torque τ_d as well"
            .into(),
        None,
        (None, None),
        None,
        ParamId::UpperBodyInertia,
    );
    b.fixed_real(
        "gait.belt_speed",
        "treadmill belt speed v (the belt surface moves towards −Y)",
        Some("m/s"),
        (0.0, 3.0),
        ParamId::BeltSpeed,
    );
    b.fixed_real(
        "gait.stride_time",
        "stride time T (one gait cycle; right stance for the first half)",
        Some("s"),
        (0.4, 4.0),
        ParamId::StrideTime,
    );
    b.param(
        "gait.harmonics".into(),
        VarType::Integer,
        Variability::Fixed,
        "Fourier harmonics of every prescribed gait signal (8 ≈ a 6 Hz low-pass at T = 1.44 s)"
            .into(),
        None,
        (Some(1.0), Some(max_harmonics() as f64)),
        None,
        ParamId::Harmonics,
    );

    // --- Objective and integrator. ---
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.fixed_real(
            &format!("objective.width_{}", angle),
            &format!(
                "tunnel half-width d of {} in the objective ∫ Σ ((q − q_d)/d)^n dt",
                angle
            ),
            Some("rad"),
            (1e-6, 1.0),
            ParamId::TunnelWidth(j),
        );
    }
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.param(
            format!("objective.exponent_{}", angle),
            VarType::Integer,
            Variability::Fixed,
            format!("tunnel exponent n of {} in the objective (|x|^n)", angle),
            None,
            (Some(1.0), Some(12.0)),
            None,
            ParamId::TunnelExponent(j),
        );
    }
    b.fixed_real(
        "solver.max_step",
        "largest step of the fixed-step RK4 integrator; every communication step is cut into \
         equal steps no longer than this, landing on every stance switch",
        Some("s"),
        (1e-6, 0.1),
        ParamId::MaxStep,
    );
    b.fixed_real(
        "solver.divergence_limit",
        "the run stops as diverged (fmi2Discard) when |ψ|, |θ| or |φ| exceeds this",
        Some("rad"),
        (1f64.to_radians(), 85f64.to_radians()),
        ParamId::DivergenceLimit,
    );

    // --- Inputs. ---
    for (k, axis) in AXES.iter().enumerate() {
        b.push(Variable {
            name: format!("input.hip_torque_{axis}"),
            value_reference: 0,
            ty: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            description: format!(
                "external stance-hip torque, {axis} component (N frame), added to the \
                 patient's a·τ_d; held over each communication step"
            ),
            unit: Some("N.m"),
            display_unit: None,
            start: Some(0.0),
            min: None,
            max: None,
            nominal: Some(10.0),
            access: Access::Input(k),
        });
    }
    b.push(Variable {
        name: "input.support_force".into(),
        value_reference: 0,
        ty: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        description: "extra vertical (upward) support force at the pelvis COM, added to f_g; \
                      held over each communication step"
            .into(),
        unit: Some("N"),
        display_unit: None,
        start: Some(0.0),
        min: None,
        max: None,
        nominal: Some(100.0),
        access: Access::Input(3),
    });

    // --- Outputs. ---
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.real_out(
            format!("pelvis.{}", angle),
            format!("pelvis angle {}", ANGLE_WORDS[j]),
            "rad",
            OutputId::Angle(j),
        );
    }
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.real_out(
            format!("pelvis.{}_dot", angle),
            format!("rate of {}", angle),
            "rad/s",
            OutputId::Rate(j),
        );
    }
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.real_out(
            format!("pelvis.{}_ddot", angle),
            format!(
                "acceleration of {} (forward dynamics at the current state and inputs; 0 \
                 after a divergence)",
                angle
            ),
            "rad/s2",
            OutputId::Acceleration(j),
        );
    }
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.real_out(
            format!("reference.{}", angle),
            format!("desired {} of the healthy reference gait", angle),
            "rad",
            OutputId::Desired(j),
        );
    }
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.real_out(
            format!("reference.{}_dot", angle),
            format!("desired rate of {}", angle),
            "rad/s",
            OutputId::DesiredRate(j),
        );
    }
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        b.real_out(
            format!("error.{}", angle),
            format!("tracking error {0} − {0}_d", angle),
            "rad",
            OutputId::TrackingError(j),
        );
    }
    b.output(
        "objective.value".into(),
        VarType::Real,
        "running objective ∫ Σ ((q − q_d)/d)^n dt since the start time".into(),
        None,
        OutputId::Objective,
    );
    b.output(
        "stance.side".into(),
        VarType::Enumeration(&SIDE),
        "stance leg (1 = right, 2 = left)".into(),
        None,
        OutputId::StanceSide,
    );
    for (j, axis) in AXES.iter().enumerate() {
        b.real_out(
            format!("hip.torque_patient_{axis}"),
            format!("stance-hip torque on the pelvis, a·τ_d + external input, {axis} (N frame)"),
            "N.m",
            OutputId::TorquePatient(j),
        );
    }
    for (j, axis) in AXES.iter().enumerate() {
        b.real_out(
            format!("hip.torque_needed_{axis}"),
            format!(
                "healthy (needed) stance-hip torque τ_d of the reference gait without device, \
                 {axis} (N frame)"
            ),
            "N.m",
            OutputId::TorqueNeeded(j),
        );
    }
    for (j, axis) in AXES.iter().enumerate() {
        b.real_out(
            format!("hip.force_{axis}"),
            format!("force of the stance thigh on the pelvis at the hip, {axis} (N frame)"),
            "N",
            OutputId::HipForce(j),
        );
    }
    for (j, axis) in AXES.iter().enumerate() {
        b.real_out(
            format!("device.moment_{axis}"),
            format!("moment of the springs on the pelvis about its COM, {axis} (N frame)"),
            "N.m",
            OutputId::DeviceMoment(j),
        );
    }
    for rod in 0..N_RODS {
        b.real_out(
            format!("device.rod[{}].length", rod + 1),
            format!("spring length of rod {} (anchor to attachment)", rod + 1),
            "m",
            OutputId::SpringLength(rod),
        );
        b.real_out(
            format!("device.rod[{}].tension", rod + 1),
            format!(
                "spring tension of rod {} (k·(L − L0); negative = compression)",
                rod + 1
            ),
            "N",
            OutputId::SpringTension(rod),
        );
    }
    for (j, axis) in AXES.iter().enumerate() {
        b.real_out(
            format!("stance.ground_reaction_{axis}"),
            format!("ground reaction on the stance foot, {axis} (N frame)"),
            "N",
            OutputId::GroundReaction(j),
        );
    }
    b.real_out(
        "stance.knee".into(),
        "stance knee flexion (full extension = 0 when the leg cannot reach)".into(),
        "rad",
        OutputId::Knee,
    );
    b.real_out(
        "stance.ankle_x".into(),
        "stance ankle angle about the belt's X axis".into(),
        "rad",
        OutputId::Ankle(0),
    );
    b.real_out(
        "stance.ankle_y".into(),
        "stance ankle angle about the shank's y axis".into(),
        "rad",
        OutputId::Ankle(1),
    );
    for (k, what) in ["flexion", "adduction", "rotation"].iter().enumerate() {
        b.real_out(
            format!("stance.hip_{what}"),
            format!("stance hip {what} relative to the pelvis"),
            "rad",
            OutputId::HipAngle(k),
        );
    }
    b.output(
        "stance.reach_ratio".into(),
        VarType::Real,
        "stance hip–ankle distance / leg length (> 1: the leg cannot reach, knee reported \
         straight)"
            .into(),
        None,
        OutputId::ReachRatio,
    );
    b.vars
}
