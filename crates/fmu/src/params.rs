//! This model's parameters: where each lives ([`ParamId`]) and the values of one instance
//! ([`Params`]: the design with the preset logic, the ability, and the one [`Case`] that
//! fixes the model and the integrator).

use crate::error::PelvisError;
use crate::variables::{n_design, n_rods, variables, Access};
use pelvic_core::case::Case;
use pelvic_core::model::device::{Design, PRESETS};
use pelvic_core::model::gait_params::CoefficientId;
use pelvic_core::quantity::CaseValue;
use serde::{Deserialize, Serialize};

/// Identity of a parameter: where [`Params`] keeps it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamId {
    /// Design-vector entry (rod i's ten values at 10(i−1).., f_g last).
    Design(usize),
    /// The design preset (`PelvicAssist.Preset`).
    Preset,
    /// Pelvic ability a ∈ [0, 1].
    Ability,
    /// Add the upper body's inertial force at the pelvis COM.
    UpperBodyInertia,
    /// A numeric setting of the case (angle `.1` for the tunnel's, else 0).
    Case(CaseValue, usize),
    /// A Fourier coefficient of the gait reference (`gait.series.*`; default the embedded
    /// reference's).
    GaitCoefficient(CoefficientId),
}

/// Every parameter value of one instance (the start values are [`Params::default`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Design vector (10 per rod + f_g), SI units.
    pub design: Vec<f64>,
    /// Which design values were set explicitly (the preset does not overwrite those).
    pub design_set: Vec<bool>,
    /// Preset item value (0 = table2, 1 = none).
    pub preset: i32,
    /// Pelvic ability a.
    pub ability: f64,
    /// Subject, gait, integrator and objective: the same [`Case`] as the command line's
    /// (in a state as its JSON text: postcard cannot skip its absent reference).
    #[serde(with = "pelvic_core::case::as_json")]
    pub case: Case,
}

impl Default for Params {
    /// The paper's Table 2 case: design `table2` (f_g = 675.6 N; of n rods its first n,
    /// padded with inactive ones), ability 0, and `Case::default()`.
    fn default() -> Self {
        Params {
            design: Design::table2().with_rod_count(n_rods()).to_vec(),
            design_set: vec![false; n_design()],
            preset: 0,
            ability: 0.0,
            case: Case::default(),
        }
    }
}

/// The design of preset item `value` (0 = table2, 1 = none), of the rod count described now
/// (the preset's first n rods, padded with inactive ones).
pub fn preset_design(value: i32) -> Option<Design> {
    usize::try_from(value)
        .ok()
        .and_then(|i| PRESETS.get(i))
        .and_then(|name| Design::preset(name))
        .map(|d| d.with_rod_count(n_rods()))
}

impl Params {
    /// The value of parameter `id` (integers and booleans as f64).
    pub fn get(&self, id: ParamId) -> f64 {
        match id {
            ParamId::Design(i) => self.design[i],
            ParamId::Preset => self.preset as f64,
            ParamId::Ability => self.ability,
            ParamId::UpperBodyInertia => f64::from(u8::from(self.case.upper_body_inertia)),
            ParamId::Case(q, j) => self.case.get(q, j),
            ParamId::GaitCoefficient(c) => self.case.reference_coefficient(c),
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
            ParamId::UpperBodyInertia => self.case.upper_body_inertia = v != 0.0,
            ParamId::Case(q, j) => self.case.set(q, j, v),
            ParamId::GaitCoefficient(c) => self.case.set_reference_coefficient(c, v),
        }
    }

    /// The design as a [`Design`].
    pub fn design(&self) -> Design {
        Design::from_slice(&self.design).expect("the FMU's design vector has 10n + 1 values")
    }

    /// Check every value against the table (type, min, max) and the vector lengths: for
    /// parameters that did not come through `fmi2Set*` (a deserialized FMU state).
    pub fn validate(&self) -> Result<(), PelvisError> {
        let expected = n_design();
        if self.design.len() != expected || self.design_set.len() != expected {
            return Err(PelvisError::StateDesignLength {
                got: self.design.len(),
                expected,
            });
        }
        for v in variables() {
            if let Access::Param(id) = v.access {
                v.check_value(self.get(id))
                    .map_err(PelvisError::StateParameter)?;
            }
        }
        Ok(())
    }
}
