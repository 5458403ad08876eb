//! The table itself: every variable of the FMU, in ModelVariables order (value reference =
//! position), built once from the model's parameter metadata.

use crate::outputs::OutputId;
use crate::params::{ParamId, Params};
use crate::variables::preset_enum;
use crate::variables::{
    Access, Causality, Initial, LocalId, VarType, Variability, Variable, ANGLE_NAMES, AXES,
    GRAVITY_M_S2, MAX_INPUT_HIP_TORQUE_NM, MAX_INPUT_SUPPORT_FORCE_N, MAX_SUBJECT_MASS_KG, SIDE,
};
use fmi_glue::units::display_unit;
use pelvic_core::model::gait_params::{coefficient_ids, Coefficient};
use pelvic_core::quantity::{
    self, CaseValue, DesignValue, Named, Quantity, RodValue, Unit, ABILITY,
};

/// `tunable` for values a fitted device or a running experiment may change, else `fixed`.
fn variability_of(q: &Quantity) -> Variability {
    if q.tunable {
        Variability::Tunable
    } else {
        Variability::Fixed
    }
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
            display_unit: unit.and_then(display_unit),
            start: Some(start),
            min: bounds.0,
            max: bounds.1,
            nominal,
            access: Access::Param(id),
        });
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
            VarType::Float64 => Variability::Continuous,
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
            display_unit: unit.and_then(display_unit),
            start: None,
            min: None,
            max: None,
            nominal: None,
            access: Access::Output(id),
        });
    }
}

/// Build the table (see [`crate::variables::variables`], which keeps it).
pub(crate) fn build(rods: usize) -> Vec<Variable> {
    let mut b = Builder { vars: Vec::new() };
    b.push(Variable {
        name: "time".into(),
        value_reference: 0,
        ty: VarType::Float64,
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

    // --- Device design: the paper's 9 values per rod, then f_g (docs/MODEL.md §4, Table 1); the
    // dampers' coefficients (docs/MODEL.md §9.1) come after every other variable, so the value
    // references of the paper's FMU are unchanged. ---
    for v in DesignValue::all(rods).filter(|v| !is_damper(*v)) {
        design_param(&mut b, v, rods);
    }
    b.param(
        "device.preset".into(),
        VarType::Enumeration(preset_enum()),
        Variability::Fixed,
        "design preset: sets every device.* design value that is not set explicitly \
         (0 = table2, 1 = none)"
            .into(),
        None,
        (None, None),
        None,
        ParamId::Preset,
    );

    // --- Subject, gait, objective and integrator: the case's settings. ---
    b.param(
        ABILITY.structured_name(),
        VarType::Float64,
        variability_of(&ABILITY),
        ABILITY.description.into(),
        None,
        (
            Some(ABILITY.admissible.lower),
            Some(ABILITY.admissible.upper),
        ),
        None,
        ParamId::Ability,
    );
    let setting = |b: &mut Builder, q: CaseValue, j: usize| {
        let def = q.quantity();
        let whole = matches!(q, CaseValue::Harmonics | CaseValue::TunnelExponent);
        let angle = match q {
            CaseValue::TunnelWidth | CaseValue::TunnelExponent => {
                format!(", for {}", ANGLE_NAMES[j])
            }
            _ => String::new(),
        };
        b.param(
            Named::Case(q, j).structured_name(),
            if whole {
                VarType::Int32
            } else {
                VarType::Float64
            },
            variability_of(def),
            format!("{}{angle}", def.description),
            (def.unit != Unit::One).then_some(def.unit.symbol()),
            (Some(def.admissible.lower), Some(def.admissible.upper)),
            None,
            ParamId::Case(q, j),
        );
    };
    setting(&mut b, CaseValue::Mass, 0);
    setting(&mut b, CaseValue::Height, 0);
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
    for q in [
        CaseValue::BeltSpeed,
        CaseValue::StrideTime,
        CaseValue::Harmonics,
    ] {
        setting(&mut b, q, 0);
    }
    for q in [CaseValue::TunnelWidth, CaseValue::TunnelExponent] {
        for j in 0..3 {
            setting(&mut b, q, j);
        }
    }
    setting(&mut b, CaseValue::MaxStep, 0);
    setting(&mut b, CaseValue::DivergenceLimit, 0);

    // --- Inputs. ---
    for (k, axis) in AXES.iter().enumerate() {
        b.push(Variable {
            name: format!("input.hip_torque_{axis}"),
            value_reference: 0,
            ty: VarType::Float64,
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
            min: Some(-MAX_INPUT_HIP_TORQUE_NM),
            max: Some(MAX_INPUT_HIP_TORQUE_NM),
            nominal: Some(10.0),
            access: Access::Input(k),
        });
    }
    b.push(Variable {
        name: "input.support_force".into(),
        value_reference: 0,
        ty: VarType::Float64,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        description: "extra vertical (upward) support force at the pelvis COM, added to f_g; \
                      held over each communication step"
            .into(),
        unit: Some("N"),
        display_unit: None,
        start: Some(0.0),
        min: Some(-MAX_INPUT_SUPPORT_FORCE_N),
        max: Some(MAX_INPUT_SUPPORT_FORCE_N),
        nominal: Some(100.0),
        access: Access::Input(3),
    });

    // --- Outputs: the core's, in its order (the command line's CSV columns). ---
    for o in OutputId::all(rods) {
        let ty = match o {
            OutputId::StanceSide => VarType::Enumeration(&SIDE),
            _ => VarType::Float64,
        };
        b.output(o.name(), ty, o.description(), o.unit(), o);
    }

    // --- Appended: the dampers (default 0 = the paper's device). ---
    for r in 0..rods {
        design_param(&mut b, DesignValue::Rod(r, RodValue::C), rods);
    }

    // --- Appended: the gait reference's Fourier coefficients (a patient's own gait; the
    // start values are the embedded reference's, so the default FMU is unchanged). ---
    for c in coefficient_ids() {
        let which = match c.coefficient {
            Coefficient::Mean => "mean a0".to_string(),
            Coefficient::Cos(k) => format!("cosine coefficient a_{k}"),
            Coefficient::Sin(k) => format!("sine coefficient b_{k}"),
        };
        b.param(
            c.structured_name(),
            VarType::Float64,
            Variability::Fixed,
            format!(
                "gait reference {}: {which} ({}) of y(s) = a0 + Σ a_k cos 2πks + b_k sin 2πks, s = t/T from right heel strike (`pelvic-assist gait` writes a trial's)",
                c.signal_name(),
                c.unit()
            ),
            Some(c.unit()),
            {
                // The quantity table's bound of the signal, and of this coefficient.
                let bound = quantity::reference_signal_bound(c.signal_name());
                let r = quantity::reference_coefficient_range(
                    bound,
                    matches!(c.coefficient, Coefficient::Mean),
                );
                (Some(r.lower), Some(r.upper))
            },
            None,
            ParamId::GaitCoefficient(c),
        );
    }

    // --- Appended: the locals of Model Exchange (a state derivative, the event indicators;
    // crate::model_exchange). ---
    let mut local = |name: String, description: String, unit: Option<&'static str>, id| {
        b.push(Variable {
            name,
            value_reference: 0,
            ty: VarType::Float64,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            description,
            unit,
            display_unit: None,
            start: None,
            min: None,
            max: None,
            nominal: None,
            access: Access::Local(id),
        })
    };
    local(
        "objective.rate".into(),
        "d(objective.value)/dt: the objective's integrand Σ ((q − q_d)/d)^n (the state \
         derivative of objective.value in Model Exchange)"
            .into(),
        None,
        LocalId::ObjectiveRate,
    );
    for (j, angle) in ANGLE_NAMES.iter().enumerate() {
        local(
            format!("event.divergence_margin_{angle}"),
            format!("event indicator: divergence limit − |{angle}| (a run ends when it crosses 0)"),
            Some("rad"),
            LocalId::AngleMargin(j),
        );
    }
    for i in 0..rods {
        local(
            format!("device.rod[{}].length_margin", i + 1),
            format!(
                "event indicator: spring length of rod {} − 1 mm (a run ends when it crosses \
                 0); 1 m for a rod with neither spring nor damper",
                i + 1
            ),
            Some("m"),
            LocalId::LengthMargin(i),
        );
    }
    b.vars
}

/// Whether `v` is a damper coefficient (appended at the end of the table).
fn is_damper(v: DesignValue) -> bool {
    matches!(v, DesignValue::Rod(_, RodValue::C))
}

/// The parameter row of design value `v`.
fn design_param(b: &mut Builder, v: DesignValue, rods: usize) {
    let q = v.quantity();
    let unit = Some(q.unit.symbol());
    let id = ParamId::Design(v.index(rods));
    match v {
        DesignValue::Rod(rod, rv) => b.param(
            v.structured_name(),
            VarType::Float64,
            variability_of(q),
            format!(
                "rod {} {} ({}): {}",
                rod + 1,
                q.id,
                q.unit.symbol(),
                q.description
            ),
            unit,
            (Some(q.admissible.lower), Some(q.admissible.upper)),
            match rv {
                RodValue::K => Some(100.0),
                RodValue::C => Some(30.0),
                _ => None,
            },
            id,
        ),
        DesignValue::SupportForce => b.param(
            v.structured_name(),
            VarType::Float64,
            variability_of(q),
            format!(
                "{} (N); at most the subject's body weight M·g, checked at initialization \
                 (686.7 N for 70 kg)",
                q.description
            ),
            unit,
            (Some(0.0), Some(MAX_SUBJECT_MASS_KG * GRAVITY_M_S2)),
            Some(500.0),
            id,
        ),
    }
}
