//! The one ordered variable table of the FMU.
//!
//! Everything the outside world sees of a variable comes from [`variables()`]: its name, value
//! reference, type, causality, variability, initial, unit, display unit, description, start,
//! min, max, nominal and how it is read and written ([`Access`]). The get/set dispatch of the C
//! ABI, `modelDescription.xml` (with its ModelStructure indices) and the instantiation token
//! (GUID) are all derived from this table, so they cannot drift apart.
//!
//! Value references are the 0-based positions in the table (one namespace for every type); the
//! ModelStructure index of a variable is its position + 1.

use pelvic_core::model::device::{Design, DEFAULT_RODS, PRESETS};
use pelvic_core::model::gait::{
    GaitCoefficients, DEFAULT_BELT_SPEED_M_S, DEFAULT_HARMONICS, DEFAULT_STRIDE_TIME_S,
    EMBEDDED_COEFFICIENTS,
};
use pelvic_core::model::subject::Subject;
use pelvic_core::quantity::{CaseValue, DesignValue, RodValue, SUPPORT_FORCE};
use pelvic_core::sim::{Outputs, SimConfig};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Number of rods of the FMU's device (the paper's six).
pub const N_RODS: usize = DEFAULT_RODS;
/// Number of design values: 9 per rod + f_g.
pub const N_DESIGN: usize = 9 * N_RODS + 1;
/// Number of real inputs.
pub const N_INPUTS: usize = 4;

/// Largest subject mass accepted by [`Subject::from_mass_height`] (kg); sets the declared
/// maximum of `device.f_g` (the subject's body weight is checked at initialization).
const MAX_SUBJECT_MASS_KG: f64 = CaseValue::Mass.quantity().admissible.upper;
/// Gravity of the FMU's model (m/s²), `Options::default()`.
const GRAVITY_M_S2: f64 = 9.81;

/// The names of the three pelvis angles, as used in variable names.
pub const ANGLE_NAMES: [&str; 3] = ["psi", "theta", "phi"];
const ANGLE_WORDS: [&str; 3] = [
    "ψ, pelvis rotation about Z (+ = right side forward)",
    "θ, pelvis obliquity (+ = right side drops)",
    "φ, pelvis tilt (+ = front rises, posterior tilt)",
];
const AXES: [&str; 3] = ["x", "y", "z"];

/// FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// An `fmi2Integer` of a declared enumeration type.
    Enumeration(EnumType),
}

impl VarType {
    /// The XML element name.
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::Enumeration(_) => "Enumeration",
        }
    }
}

/// The enumeration types of the FMU (TypeDefinitions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnumType {
    /// `PelvicAssist.Preset`: the built-in design presets.
    Preset,
    /// `PelvicAssist.Side`: which leg is in stance.
    Side,
}

impl EnumType {
    /// Every enumeration type, in TypeDefinitions order.
    pub const ALL: [EnumType; 2] = [EnumType::Preset, EnumType::Side];

    /// Declared type name.
    pub fn type_name(self) -> &'static str {
        match self {
            EnumType::Preset => "PelvicAssist.Preset",
            EnumType::Side => "PelvicAssist.Side",
        }
    }

    /// Items: (name, value, description).
    pub fn items(self) -> &'static [(&'static str, i32, &'static str)] {
        match self {
            EnumType::Preset => &[
                (
                    "table2",
                    0,
                    "the paper's Table 2 optimum (no pelvic ability, f_g = 675.6 N)",
                ),
                (
                    "none",
                    1,
                    "no device: six inactive rods (k = 0, m = 0) and f_g = 0",
                ),
            ],
            EnumType::Side => &[
                ("right", 1, "right leg in stance (cycle phase in [0, 0.5))"),
                ("left", 2, "left leg in stance (cycle phase in [0.5, 1))"),
            ],
        }
    }

    /// Whether `v` is one of the item values.
    pub fn contains(self, v: i32) -> bool {
        self.items().iter().any(|&(_, value, _)| value == v)
    }
}

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable (time).
    Independent,
    /// A parameter.
    Parameter,
    /// An input.
    Input,
    /// An output.
    Output,
}

impl Causality {
    /// XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization only.
    Fixed,
    /// May also be changed between communication points.
    Tunable,
    /// Changes at events only.
    Discrete,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed by the FMU during initialization.
    Calculated,
}

impl Initial {
    /// XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// Identity of a parameter: where [`Params`] keeps it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamId {
    /// Design-vector entry (rod i's nine values at 9(i−1).., f_g last).
    Design(usize),
    /// The design preset (`PelvicAssist.Preset`).
    Preset,
    /// Pelvic ability a ∈ [0, 1].
    Ability,
    /// Subject body mass (kg).
    Mass,
    /// Subject body height (m).
    Height,
    /// Add the upper body's inertial force at the pelvis COM.
    UpperBodyInertia,
    /// Treadmill belt speed (m/s).
    BeltSpeed,
    /// Stride time (s).
    StrideTime,
    /// Fourier harmonics of the gait reference.
    Harmonics,
    /// Objective tunnel half-width d_j (rad), j = 0, 1, 2 for ψ, θ, φ.
    TunnelWidth(usize),
    /// Objective tunnel exponent n_j, j = 0, 1, 2.
    TunnelExponent(usize),
    /// Largest RK4 step (s).
    MaxStep,
    /// Divergence limit on |ψ|, |θ|, |φ| (rad).
    DivergenceLimit,
}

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

    /// The inputs (0..[`N_INPUTS`]: hip torque x, y, z, support force) this output depends on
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

/// How a variable is read and written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// The communication time.
    Time,
    /// A parameter kept in [`Params`].
    Param(ParamId),
    /// Input number k (0..[`N_INPUTS`]).
    Input(usize),
    /// An output computed by the simulator.
    Output(OutputId),
}

/// One row of the variable table.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name (`device.rod[1].beta`).
    pub name: String,
    /// Value reference (= position in the table).
    pub value_reference: u32,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute, when written.
    pub initial: Option<Initial>,
    /// What it is.
    pub description: String,
    /// SI unit (a UnitDefinitions name).
    pub unit: Option<&'static str>,
    /// Display unit (degrees for angles).
    pub display_unit: Option<&'static str>,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    /// Minimum (checked by `fmi2Set*`).
    pub min: Option<f64>,
    /// Maximum (checked by `fmi2Set*`).
    pub max: Option<f64>,
    /// Nominal value (scale).
    pub nominal: Option<f64>,
    /// Where the value lives.
    pub access: Access,
}

impl Variable {
    /// 1-based index in ModelVariables (what ModelStructure refers to).
    pub fn index(&self) -> usize {
        self.value_reference as usize + 1
    }

    /// Check `v` against the variable's type and bounds; the error names the variable.
    pub fn check_value(&self, v: f64) -> Result<(), String> {
        if !v.is_finite() {
            return Err(format!(
                "`{}` cannot be set to {v}: not a finite number",
                self.name
            ));
        }
        if let VarType::Enumeration(e) = self.ty {
            if !e.contains(v as i32) {
                let items: Vec<String> = e
                    .items()
                    .iter()
                    .map(|(n, k, _)| format!("{k} = {n}"))
                    .collect();
                return Err(format!(
                    "`{}` = {v} is not an item of {} ({})",
                    self.name,
                    e.type_name(),
                    items.join(", ")
                ));
            }
        }
        let unit = self.unit.map(|u| format!(" {u}")).unwrap_or_default();
        if let Some(lo) = self.min {
            if v < lo {
                return Err(format!(
                    "`{}` = {v}{unit} is below its minimum {lo}{unit}",
                    self.name
                ));
            }
        }
        if let Some(hi) = self.max {
            if v > hi {
                return Err(format!(
                    "`{}` = {v}{unit} is above its maximum {hi}{unit}",
                    self.name
                ));
            }
        }
        Ok(())
    }
}

/// Every parameter value of one instance (the start values are [`Params::default`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Design vector (9 per rod + f_g), SI units.
    pub design: Vec<f64>,
    /// Which design values were set explicitly (the preset does not overwrite those).
    pub design_set: Vec<bool>,
    /// Preset item value (0 = table2, 1 = none).
    pub preset: i32,
    /// Pelvic ability a.
    pub ability: f64,
    /// Body mass (kg).
    pub mass_kg: f64,
    /// Body height (m).
    pub height_m: f64,
    /// Upper-body inertia option.
    pub upper_body_inertia: bool,
    /// Belt speed (m/s).
    pub belt_speed_m_s: f64,
    /// Stride time (s).
    pub stride_time_s: f64,
    /// Harmonics.
    pub harmonics: i32,
    /// Tunnel half-widths (rad).
    pub tunnel_width_rad: [f64; 3],
    /// Tunnel exponents.
    pub tunnel_exponent: [i32; 3],
    /// Largest RK4 step (s).
    pub max_step_s: f64,
    /// Divergence limit (rad).
    pub divergence_limit_rad: f64,
}

impl Default for Params {
    /// The paper's Table 2 case: design `table2` (f_g = 675.6 N), ability 0, default subject,
    /// gait and integrator.
    fn default() -> Self {
        let subject = Subject::default_subject();
        let config = SimConfig::default();
        Params {
            design: Design::table2().to_vec(),
            design_set: vec![false; N_DESIGN],
            preset: 0,
            ability: 0.0,
            mass_kg: subject.mass_kg,
            height_m: subject.height_m,
            upper_body_inertia: false,
            belt_speed_m_s: DEFAULT_BELT_SPEED_M_S,
            stride_time_s: DEFAULT_STRIDE_TIME_S,
            harmonics: DEFAULT_HARMONICS as i32,
            tunnel_width_rad: config.tunnel.width_rad,
            tunnel_exponent: config.tunnel.exponent,
            max_step_s: config.max_step_s,
            divergence_limit_rad: config.divergence_limit_rad,
        }
    }
}

/// The design of preset item `value` (0 = table2, 1 = none).
pub fn preset_design(value: i32) -> Option<Design> {
    usize::try_from(value)
        .ok()
        .and_then(|i| PRESETS.get(i))
        .and_then(|name| Design::preset(name))
}

impl Params {
    /// The value of parameter `id` (integers and booleans as f64).
    pub fn get(&self, id: ParamId) -> f64 {
        match id {
            ParamId::Design(i) => self.design[i],
            ParamId::Preset => self.preset as f64,
            ParamId::Ability => self.ability,
            ParamId::Mass => self.mass_kg,
            ParamId::Height => self.height_m,
            ParamId::UpperBodyInertia => f64::from(u8::from(self.upper_body_inertia)),
            ParamId::BeltSpeed => self.belt_speed_m_s,
            ParamId::StrideTime => self.stride_time_s,
            ParamId::Harmonics => self.harmonics as f64,
            ParamId::TunnelWidth(j) => self.tunnel_width_rad[j],
            ParamId::TunnelExponent(j) => self.tunnel_exponent[j] as f64,
            ParamId::MaxStep => self.max_step_s,
            ParamId::DivergenceLimit => self.divergence_limit_rad,
        }
    }

    /// Set parameter `id` to `v` (already checked against the table). Setting a design value
    /// marks it as explicitly set; setting the preset rewrites every design value not set
    /// explicitly.
    pub fn set(&mut self, id: ParamId, v: f64) {
        match id {
            ParamId::Design(i) => {
                self.design[i] = v;
                self.design_set[i] = true;
            }
            ParamId::Preset => {
                self.preset = v as i32;
                if let Some(d) = preset_design(self.preset) {
                    for (i, x) in d.to_vec().into_iter().enumerate() {
                        if !self.design_set[i] {
                            self.design[i] = x;
                        }
                    }
                }
            }
            ParamId::Ability => self.ability = v,
            ParamId::Mass => self.mass_kg = v,
            ParamId::Height => self.height_m = v,
            ParamId::UpperBodyInertia => self.upper_body_inertia = v != 0.0,
            ParamId::BeltSpeed => self.belt_speed_m_s = v,
            ParamId::StrideTime => self.stride_time_s = v,
            ParamId::Harmonics => self.harmonics = v as i32,
            ParamId::TunnelWidth(j) => self.tunnel_width_rad[j] = v,
            ParamId::TunnelExponent(j) => self.tunnel_exponent[j] = v as i32,
            ParamId::MaxStep => self.max_step_s = v,
            ParamId::DivergenceLimit => self.divergence_limit_rad = v,
        }
    }

    /// The design as a [`Design`].
    pub fn design(&self) -> Design {
        Design::from_slice(&self.design).expect("the FMU's design vector has 9n + 1 values")
    }

    /// The parameters that fix the model and the integrator (everything but the design and
    /// the ability): two instances with equal keys can share one simulation context.
    pub fn context_key(&self) -> ContextKey {
        ContextKey {
            mass_kg: self.mass_kg,
            height_m: self.height_m,
            upper_body_inertia: self.upper_body_inertia,
            belt_speed_m_s: self.belt_speed_m_s,
            stride_time_s: self.stride_time_s,
            harmonics: self.harmonics,
            tunnel_width_rad: self.tunnel_width_rad,
            tunnel_exponent: self.tunnel_exponent,
            max_step_s: self.max_step_s,
            divergence_limit_rad: self.divergence_limit_rad,
        }
    }

    /// Check every value against the table (type, min, max) and the vector lengths: for
    /// parameters that did not come through `fmi2Set*` (a deserialized FMU state).
    pub fn validate(&self) -> Result<(), String> {
        if self.design.len() != N_DESIGN || self.design_set.len() != N_DESIGN {
            return Err(format!(
                "the design has {} values, expected {N_DESIGN}",
                self.design.len()
            ));
        }
        for v in variables() {
            if let Access::Param(id) = v.access {
                v.check_value(self.get(id))?;
            }
        }
        Ok(())
    }
}

/// See [`Params::context_key`].
#[derive(Clone, Debug, PartialEq)]
pub struct ContextKey {
    mass_kg: f64,
    height_m: f64,
    upper_body_inertia: bool,
    belt_speed_m_s: f64,
    stride_time_s: f64,
    harmonics: i32,
    tunnel_width_rad: [f64; 3],
    tunnel_exponent: [i32; 3],
    max_step_s: f64,
    divergence_limit_rad: f64,
}

/// Unit of a per-rod parameter from its SI unit in [`ROD_PARAMS`].
fn display_unit_for(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        "rad/s2" => Some("deg/s2"),
        _ => None,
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

fn build() -> Vec<Variable> {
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
    for v in DesignValue::all(N_RODS) {
        let q = v.quantity();
        let variability = if q.tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        let i = v.index(N_RODS);
        match v {
            DesignValue::Rod(rod, rv) => {
                let r = q.admissible;
                b.param(
                    v.fmi_name(),
                    VarType::Real,
                    variability,
                    format!(
                        "rod {} {} ({}): {}",
                        rod + 1,
                        q.id,
                        q.unit.symbol(),
                        q.description
                    ),
                    Some(q.unit.symbol()),
                    (Some(r.lower), Some(r.upper)),
                    (rv == RodValue::K).then_some(100.0),
                    ParamId::Design(i),
                );
            }
            DesignValue::SupportForce => b.param(
                v.fmi_name(),
                VarType::Real,
                variability,
                format!(
                    "{} (N); at most the subject's body weight M·g, checked at initialization \
                     (686.7 N for 70 kg)",
                    SUPPORT_FORCE.description
                ),
                Some(q.unit.symbol()),
                (Some(0.0), Some(MAX_SUBJECT_MASS_KG * GRAVITY_M_S2)),
                Some(500.0),
                ParamId::Design(i),
            ),
        }
    }
    b.param(
        "device.preset".into(),
        VarType::Enumeration(EnumType::Preset),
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
        VarType::Enumeration(EnumType::Side),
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

/// The variable table, in ModelVariables order.
pub fn variables() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// The variable with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    variables().get(vr as usize)
}

/// The FMU parameter name of a design name of the model (`rod3.k` → `device.rod[3].k`); any
/// other name is returned as it is.
pub fn fmi_param_name(name: &str) -> String {
    DesignValue::parse(name, N_RODS).map_or_else(|| name.to_string(), DesignValue::fmi_name)
}

/// FMU start values (variable name → value, SI units) that make an FMU run the case of
/// `design` at pelvic ability `ability`: every design parameter, `device.f_g` and
/// `subject.ability`. With fmpy: `simulate_fmu(fmu, start_values=json.load(open(file)))`.
pub fn design_start_values(
    design: &Design,
    ability: f64,
) -> std::collections::BTreeMap<String, f64> {
    let rods = design.rods.len();
    let mut m: std::collections::BTreeMap<String, f64> = DesignValue::all(rods)
        .zip(design.to_vec())
        .map(|(v, x)| (v.fmi_name(), x))
        .collect();
    m.insert("subject.ability".into(), ability);
    m
}

/// The variable named `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

/// The units used in the table: (name, SI base-unit exponents kg, m, s, rad, display units
/// (name, factor)).
pub type UnitDef = (
    &'static str,
    [(&'static str, i32); 4],
    &'static [(&'static str, f64)],
);

/// Every unit the table uses, with its SI decomposition and display units.
pub fn unit_definitions() -> Vec<UnitDef> {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    let all: [UnitDef; 10] = [
        ("s", [("kg", 0), ("m", 0), ("s", 1), ("rad", 0)], &[]),
        ("m", [("kg", 0), ("m", 1), ("s", 0), ("rad", 0)], &[]),
        ("kg", [("kg", 1), ("m", 0), ("s", 0), ("rad", 0)], &[]),
        ("m/s", [("kg", 0), ("m", 1), ("s", -1), ("rad", 0)], &[]),
        ("N", [("kg", 1), ("m", 1), ("s", -2), ("rad", 0)], &[]),
        ("N/m", [("kg", 1), ("m", 0), ("s", -2), ("rad", 0)], &[]),
        ("N.m", [("kg", 1), ("m", 2), ("s", -2), ("rad", 0)], &[]),
        (
            "rad",
            [("kg", 0), ("m", 0), ("s", 0), ("rad", 1)],
            &[("deg", DEG)],
        ),
        (
            "rad/s",
            [("kg", 0), ("m", 0), ("s", -1), ("rad", 1)],
            &[("deg/s", DEG)],
        ),
        (
            "rad/s2",
            [("kg", 0), ("m", 0), ("s", -2), ("rad", 1)],
            &[("deg/s2", DEG)],
        ),
    ];
    let used: std::collections::BTreeSet<&str> =
        variables().iter().filter_map(|v| v.unit).collect();
    all.into_iter().filter(|u| used.contains(u.0)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_consistent() {
        let vars = variables();
        for (i, v) in vars.iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
            assert_eq!(v.index(), i + 1);
            if let Some(s) = v.start {
                v.check_value(s).unwrap();
            }
        }
        let names: std::collections::HashSet<_> = vars.iter().map(|v| &v.name).collect();
        assert_eq!(names.len(), vars.len(), "names are unique");
        let params = vars
            .iter()
            .filter(|v| matches!(v.access, Access::Param(ParamId::Design(_))))
            .count();
        assert_eq!(params, 55);
        assert_eq!(
            by_name("device.f_g").unwrap().start,
            Some(675.6),
            "start values reproduce Table 2"
        );
        assert_eq!(by_name("device.rod[3].x_o").unwrap().start, Some(-0.68));
        assert_eq!(
            by_name("device.rod[1].x_o_m"),
            None,
            "structured FMI names derived from the quantity id, not the JSON keys"
        );
        for u in unit_definitions() {
            assert!(vars.iter().any(|v| v.unit == Some(u.0)));
        }
        assert!(max_harmonics() >= DEFAULT_HARMONICS);
    }

    #[test]
    fn tunable_flags_follow_the_device() {
        for rv in RodValue::ALL {
            let v = by_name(&DesignValue::Rod(1, rv).fmi_name()).unwrap();
            assert_eq!(v.variability == Variability::Tunable, rv.quantity().tunable);
        }
        assert_eq!(
            by_name("device.f_g").unwrap().variability,
            Variability::Tunable
        );
        assert_eq!(
            by_name("subject.mass").unwrap().variability,
            Variability::Fixed
        );
    }

    #[test]
    fn preset_fills_only_values_not_set() {
        let mut p = Params::default();
        p.set(ParamId::Design(4), 42.0);
        p.set(ParamId::Preset, 1.0);
        let none = Design::none().to_vec();
        assert_eq!(p.design[4], 42.0);
        assert_eq!(p.design[0], none[0]);
        assert_eq!(p.design[N_DESIGN - 1], 0.0);
        p.set(ParamId::Preset, 0.0);
        assert_eq!(p.design, {
            let mut t = Design::table2().to_vec();
            t[4] = 42.0;
            t
        });
    }
}
