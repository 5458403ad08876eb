//! This model's parameters: where each lives ([`ParamId`]), the values of one instance
//! ([`Params`], with the design preset logic) and the key of the simulation context they fix.

use crate::variables::{variables, Access, N_DESIGN};
use pelvic_core::model::device::{Design, PRESETS};
use pelvic_core::model::gait::{DEFAULT_BELT_SPEED_M_S, DEFAULT_HARMONICS, DEFAULT_STRIDE_TIME_S};
use pelvic_core::model::subject::Subject;
use pelvic_core::sim::SimConfig;
use serde::{Deserialize, Serialize};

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
