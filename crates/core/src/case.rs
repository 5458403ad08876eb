//! A simulation case: subject, gait, physics options and integrator settings, as one serde
//! object, so the command line, job files, the optimizer and reports build models alike.

use crate::model::dynamics::{Model, Options};
use crate::model::error::ModelError;
use crate::model::gait::{
    GaitReference, DEFAULT_BELT_SPEED_M_S, DEFAULT_HARMONICS, DEFAULT_STRIDE_TIME_S,
};
use crate::model::subject::Subject;
use crate::sim::{SimConfig, SimContext, Tunnel};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Everything but the design and the ability that a run depends on. Defaults: MODEL.md.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Case {
    /// Body mass (kg).
    pub mass_kg: f64,
    /// Body height (m).
    pub height_m: f64,
    /// Treadmill speed (m/s).
    pub belt_speed_m_s: f64,
    /// Stride time (s).
    pub stride_time_s: f64,
    /// Harmonics of the prescribed signals.
    pub harmonics: usize,
    /// Add the upper body's inertial force at G (default off: weight only, as the paper).
    pub upper_body_inertia: bool,
    /// Gravity (m/s²).
    pub gravity_m_s2: f64,
    /// Largest RK4 step (s).
    pub max_step_s: f64,
    /// Divergence limit (degrees, for people; radians inside).
    pub divergence_limit_deg: f64,
    /// Tunnel half-widths for ψ, θ, φ (rad).
    pub tunnel_width_rad: [f64; 3],
    /// Tunnel exponents.
    pub tunnel_exponent: [i32; 3],
}

impl Default for Case {
    fn default() -> Self {
        let c = SimConfig::default();
        let o = Options::default();
        Case {
            mass_kg: 70.0,
            height_m: 1.74,
            belt_speed_m_s: DEFAULT_BELT_SPEED_M_S,
            stride_time_s: DEFAULT_STRIDE_TIME_S,
            harmonics: DEFAULT_HARMONICS,
            upper_body_inertia: o.upper_body_inertia,
            gravity_m_s2: o.gravity_m_s2,
            max_step_s: c.max_step_s,
            divergence_limit_deg: c.divergence_limit_rad.to_degrees(),
            tunnel_width_rad: c.tunnel.width_rad,
            tunnel_exponent: c.tunnel.exponent,
        }
    }
}

impl Case {
    /// The model of this case.
    pub fn model(&self) -> Result<Model, ModelError> {
        let subject = Subject::from_mass_height(self.mass_kg, self.height_m)?;
        let gait =
            GaitReference::embedded(self.harmonics, self.stride_time_s, self.belt_speed_m_s)?;
        let options = Options {
            gravity_m_s2: self.gravity_m_s2,
            upper_body_inertia: self.upper_body_inertia,
            ..Options::default()
        };
        Model::new(subject, gait, options)
    }

    /// Integrator and objective settings of this case.
    pub fn sim_config(&self) -> SimConfig {
        SimConfig {
            max_step_s: self.max_step_s,
            divergence_limit_rad: self.divergence_limit_deg.to_radians(),
            tunnel: Tunnel {
                width_rad: self.tunnel_width_rad,
                exponent: self.tunnel_exponent,
            },
        }
    }

    /// A shared simulation context (`tabulate` for many runs on the canonical grid).
    pub fn context(&self, tabulate: bool) -> Result<Arc<SimContext>, ModelError> {
        SimContext::new(self.model()?, self.sim_config(), tabulate)
    }
}
