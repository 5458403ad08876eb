//! A simulation case: subject, gait, physics options, integrator and objective settings, as one
//! serde object with one [`Default`], so the command line, job files, the optimizer, the study
//! and co-simulation hosts build models alike. Radians inside; the bounds of every setting are those of
//! its [`CaseValue`] definition.

use crate::model::dynamics::{Model, Options};
use crate::model::error::ModelError;
use crate::model::gait::{
    embedded_coefficients, GaitCoefficients, GaitReference, DEFAULT_BELT_SPEED_M_S,
    DEFAULT_HARMONICS, DEFAULT_STRIDE_TIME_S,
};
use crate::model::gait_params::{coefficient_ids, CoefficientId};
use crate::model::subject::{Subject, DEFAULT_MASS_KG, REFERENCE_HEIGHT_M};
use crate::quantity::{self, CaseValue, Named, ANGLE_IDS};
use crate::sim::{SimConfig, SimContext, Tunnel};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Everything but the design and the ability that a run depends on. Defaults: docs/MODEL.md.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Case {
    /// Body mass (kg); default 70.
    pub mass_kg: f64,
    /// Body height (m); default 1.74.
    pub height_m: f64,
    /// Treadmill speed (m/s); default 0.6.
    pub belt_speed_m_s: f64,
    /// Stride time (s); default 1.44.
    pub stride_time_s: f64,
    /// Harmonics of the prescribed signals; default 8.
    pub harmonics: usize,
    /// Add the upper body's inertial force at G (default off: weight only, as the paper).
    pub upper_body_inertia: bool,
    /// Gravity (m/s²); default 9.81.
    pub gravity_m_s2: f64,
    /// Largest RK4 step (s); default 7.2 ms.
    pub max_step_s: f64,
    /// Divergence limit on |ψ|, |θ|, |φ| (rad); default 60° = 1.047 rad.
    pub divergence_limit_rad: f64,
    /// Tunnel half-widths for ψ, θ, φ (rad); default (0.01, 0.005, 0.005).
    pub tunnel_width_rad: [f64; 3],
    /// Tunnel exponents; default (6, 6, 6).
    pub tunnel_exponent: [i32; 3],
    /// The gait reference, in the shape of `data/gait_reference.json` (a measured trial's fit,
    /// `crate::trial`); absent or null: the embedded Fukuchi mean. It makes a job file
    /// self-contained (a worker needs no trial file).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference: Option<GaitCoefficients>,
}

impl Default for Case {
    fn default() -> Self {
        let c = SimConfig::default();
        let o = Options::default();
        Case {
            mass_kg: DEFAULT_MASS_KG,
            height_m: REFERENCE_HEIGHT_M,
            belt_speed_m_s: DEFAULT_BELT_SPEED_M_S,
            stride_time_s: DEFAULT_STRIDE_TIME_S,
            harmonics: DEFAULT_HARMONICS,
            upper_body_inertia: o.upper_body_inertia,
            gravity_m_s2: o.gravity_m_s2,
            max_step_s: c.max_step_s,
            divergence_limit_rad: c.divergence_limit_rad,
            tunnel_width_rad: c.tunnel.width_rad,
            tunnel_exponent: c.tunnel.exponent,
            reference: None,
        }
    }
}

impl Case {
    /// Every numeric setting with its place: the angle (0, 1, 2 for ψ, θ, φ) of the tunnel's
    /// per-angle values, else 0. `Named::Case(q, j)` names it (`stride_time`, `width_psi`).
    pub fn entries() -> Vec<(CaseValue, usize)> {
        let mut v = Vec::with_capacity(14);
        for q in CaseValue::ALL {
            if matches!(q, CaseValue::TunnelWidth | CaseValue::TunnelExponent) {
                v.extend((0..ANGLE_IDS.len()).map(|j| (q, j)));
            } else {
                v.push((q, 0));
            }
        }
        v
    }

    /// The value of setting `q` (angle `j` for the tunnel's), SI units.
    pub fn get(&self, q: CaseValue, j: usize) -> f64 {
        match q {
            CaseValue::Mass => self.mass_kg,
            CaseValue::Height => self.height_m,
            CaseValue::BeltSpeed => self.belt_speed_m_s,
            CaseValue::StrideTime => self.stride_time_s,
            CaseValue::Harmonics => self.harmonics as f64,
            CaseValue::Gravity => self.gravity_m_s2,
            CaseValue::MaxStep => self.max_step_s,
            CaseValue::DivergenceLimit => self.divergence_limit_rad,
            CaseValue::TunnelWidth => self.tunnel_width_rad[j],
            CaseValue::TunnelExponent => f64::from(self.tunnel_exponent[j]),
        }
    }

    /// Set setting `q` (angle `j` for the tunnel's) to `x` (SI units; whole numbers for the
    /// harmonics and exponents, which are truncated, and checked by [`Case::validate`]).
    pub fn set(&mut self, q: CaseValue, j: usize, x: f64) {
        match q {
            CaseValue::Mass => self.mass_kg = x,
            CaseValue::Height => self.height_m = x,
            CaseValue::BeltSpeed => self.belt_speed_m_s = x,
            CaseValue::StrideTime => self.stride_time_s = x,
            CaseValue::Harmonics => self.harmonics = x as usize,
            CaseValue::Gravity => self.gravity_m_s2 = x,
            CaseValue::MaxStep => self.max_step_s = x,
            CaseValue::DivergenceLimit => self.divergence_limit_rad = x,
            CaseValue::TunnelWidth => self.tunnel_width_rad[j] = x,
            CaseValue::TunnelExponent => self.tunnel_exponent[j] = x as i32,
        }
    }

    /// Check every setting against its admissible range (the error names the setting, its
    /// value, unit and range).
    pub fn validate(&self) -> Result<(), ModelError> {
        for (q, j) in Self::entries() {
            quantity::check_admissible(Named::Case(q, j), self.get(q, j))?;
        }
        Ok(())
    }

    /// RK4 steps of one gait cycle at this case's stride time and largest step.
    pub fn steps_per_cycle(&self) -> f64 {
        2.0 * ((0.5 * self.stride_time_s / self.max_step_s) * (1.0 - 1e-12)).ceil()
    }

    /// Refuse, before any work, `runs` runs of `cycles` cycles each when they would take more
    /// than `limit` integrator steps (`what` names the request in the error).
    pub fn check_work(
        &self,
        what: &'static str,
        runs: u64,
        cycles: u64,
        limit: f64,
    ) -> Result<(), ModelError> {
        let steps = runs as f64 * cycles as f64 * self.steps_per_cycle();
        if steps > limit {
            return Err(ModelError::TooMuchWork {
                what,
                amount: steps,
                unit: "integrator steps",
                limit,
            });
        }
        Ok(())
    }

    /// The model of this case.
    pub fn model(&self) -> Result<Model, ModelError> {
        self.validate()?;
        let subject = Subject::from_mass_height(self.mass_kg, self.height_m)?;
        let gait = match &self.reference {
            None => {
                GaitReference::embedded(self.harmonics, self.stride_time_s, self.belt_speed_m_s)?
            }
            Some(c) => GaitReference::from_coefficients(
                c,
                self.harmonics,
                self.stride_time_s,
                self.belt_speed_m_s,
            )?,
        };
        let options = Options {
            gravity_m_s2: self.gravity_m_s2,
            upper_body_inertia: self.upper_body_inertia,
            ..Options::default()
        };
        Model::new(subject, gait, options)
    }

    /// The reference's coefficient `id` (the embedded one's when the case has none).
    pub fn reference_coefficient(&self, id: CoefficientId) -> f64 {
        match &self.reference {
            Some(c) => id.get(c),
            None => embedded_coefficients().map_or(0.0, |c| id.get(c)),
        }
    }

    /// Set the reference's coefficient `id` to `v` (a case without a reference gets a copy
    /// of the embedded one first; setting the value it has changes nothing).
    pub fn set_reference_coefficient(&mut self, id: CoefficientId, v: f64) {
        if self.reference_coefficient(id) == v {
            return;
        }
        if self.reference.is_none() {
            self.reference = embedded_coefficients().ok().cloned();
        }
        if let Some(c) = &mut self.reference {
            id.set(c, v);
        }
    }

    /// The structured names and values (SI units) of what differs from the default case:
    /// the numeric settings (`gait.stride_time`) and, with a reference, all its coefficients
    /// (`gait.series.psi_d.a[1]`): an FMU's start values for this case.
    pub fn structured_values(&self) -> std::collections::BTreeMap<String, f64> {
        let d = Case::default();
        let mut out: std::collections::BTreeMap<String, f64> = Self::entries()
            .into_iter()
            .filter(|&(q, j)| self.get(q, j) != d.get(q, j))
            .map(|(q, j)| (Named::Case(q, j).structured_name(), self.get(q, j)))
            .collect();
        if self.reference.is_some() {
            out.extend(
                coefficient_ids().map(|id| (id.structured_name(), self.reference_coefficient(id))),
            );
        }
        out
    }

    /// Integrator and objective settings of this case.
    pub fn sim_config(&self) -> SimConfig {
        SimConfig {
            max_step_s: self.max_step_s,
            divergence_limit_rad: self.divergence_limit_rad,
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

/// `#[serde(with = "pelvic_core::case::as_json")]`: a case as its JSON text, for formats that
/// are not self-describing (postcard, in FMU states), where a field skipped when absent
/// (the reference) would not read back.
pub mod as_json {
    use super::Case;
    use serde::{de::Error as _, ser::Error as _, Deserialize, Deserializer, Serializer};

    /// Write the case as a JSON string.
    pub fn serialize<S: Serializer>(c: &Case, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&serde_json::to_string(c).map_err(S::Error::custom)?)
    }

    /// Read the case from a JSON string.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Case, D::Error> {
        let text = String::deserialize(d)?;
        serde_json::from_str(&text).map_err(D::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_setting_reads_back_what_was_set() {
        let mut c = Case::default();
        let settings = Case::entries();
        for (k, &(q, j)) in settings.iter().enumerate() {
            c.set(q, j, (k + 2) as f64);
        }
        for (k, &(q, j)) in settings.iter().enumerate() {
            assert_eq!(c.get(q, j), (k + 2) as f64);
        }
        assert_eq!(Case::entries().len(), 14);
    }

    #[test]
    fn the_default_case_is_valid_and_every_setting_is_checked() {
        assert!(Case::default().validate().is_ok());
        let c = Case {
            stride_time_s: 1e6,
            ..Case::default()
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("stride_time") && e.contains("s"), "{e}");
        let c = Case {
            tunnel_width_rad: [0.01, f64::NAN, 0.005],
            ..Case::default()
        };
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("width_theta"), "{e}");
    }

    #[test]
    fn a_case_without_reference_reads_and_writes_as_before_and_one_with_it_uses_it() {
        let json = serde_json::to_string(&Case::default()).unwrap();
        assert!(!json.contains("reference"));
        let c: Case = serde_json::from_str(r#"{"reference": null}"#).unwrap();
        assert_eq!(c, Case::default());
        let mut coeffs: GaitCoefficients =
            serde_json::from_str(crate::model::gait::EMBEDDED_COEFFICIENTS).unwrap();
        coeffs.signals.get_mut("psi_d_rad").unwrap().series.a0 = 0.05;
        let c = Case {
            reference: Some(coeffs),
            ..Case::default()
        };
        let back: Case = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
        assert_eq!(back, c);
        let s = c.model().unwrap().gait.sample(0.3);
        let d = Case::default().model().unwrap().gait.sample(0.3);
        assert!((s.q_d.x - d.q_d.x - 0.05).abs() < 1e-12);
    }
}
