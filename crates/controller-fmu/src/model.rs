//! One instance of the controller in safe Rust: parameters, inputs, the communication time,
//! get/set, and [`FmuModel`] for the glue (which owns the mode, the guard and the logger).
//! The outputs are evaluated from the current inputs when read ([`crate::hip_torque`]);
//! `fmi2DoStep` only advances the time.

use crate::error::ControllerError;
use crate::variables::{self, Access, InputId, ParamId, Variable, N_INPUTS};
use crate::{hip_torque, Gains, Measured};
use fmi_glue::{
    Category, Context, DefaultExperiment, Description, Experiment, FmuModel, Mode, ModelInfo,
    Status,
};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// One FMU instance: the glue's instance around this model.
pub type Instance = fmi_glue::Instance<HipController>;

/// The default experiment's stride time T (s): the pelvis FMU's default `gait.stride_time`.
pub const STRIDE_TIME_S: f64 = 1.44;
/// The default communication step (s): T/400 = 3.6 ms, inside the coupled system's
/// stability limit (between T/300 and T/200 with the default gains; docs/FMU.md).
pub const DEFAULT_STEP_S: f64 = STRIDE_TIME_S / 400.0;

/// The controller's whole state: parameters, inputs, the experiment and the time. It is
/// also the FMU state's payload (`fmi2GetFMUstate`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HipController {
    ability: f64,
    kp: [f64; 3],
    kd: [f64; 3],
    inputs: [f64; N_INPUTS],
    start_s: f64,
    stop_s: Option<f64>,
    time_s: f64,
}

impl Default for HipController {
    /// Every start value.
    fn default() -> Self {
        let g = Gains::default();
        HipController {
            ability: g.ability,
            kp: g.kp,
            kd: g.kd,
            inputs: [0.0; N_INPUTS],
            start_s: 0.0,
            stop_s: None,
            time_s: 0.0,
        }
    }
}

impl HipController {
    /// The gains and the ability.
    pub fn gains(&self) -> Gains {
        Gains {
            ability: self.ability,
            kp: self.kp,
            kd: self.kd,
        }
    }

    /// The current inputs.
    pub fn measured(&self) -> Measured {
        let x = |f: fn(usize) -> InputId| [0, 1, 2].map(|j| self.inputs[f(j).index()]);
        Measured {
            q: x(InputId::Angle),
            qd: x(InputId::Rate),
            q_ref: x(InputId::RefAngle),
            qd_ref: x(InputId::RefRate),
            tau_d: x(InputId::TauD),
        }
    }

    fn param(&self, id: ParamId) -> f64 {
        match id {
            ParamId::Ability => self.ability,
            ParamId::Kp(j) => self.kp[j],
            ParamId::Kd(j) => self.kd[j],
        }
    }

    fn param_mut(&mut self, id: ParamId) -> &mut f64 {
        match id {
            ParamId::Ability => &mut self.ability,
            ParamId::Kp(j) => &mut self.kp[j],
            ParamId::Kd(j) => &mut self.kd[j],
        }
    }
}

/// The enumeration types (TypeDefinitions): none.
static ENUM_TYPES: [&fmi_glue::EnumType; 0] = [];

/// The metadata of modelDescription.xml.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_exchange: false,
        model_name: crate::MODEL_IDENTIFIER,
        description: "Stance-hip controller of a patient walking on a treadmill: the torque \
                      on the pelvis is the patient's share a·τ_d of the healthy hip torque \
                      plus PD feedback of the pelvis angles ψ, θ, φ on the N frame's z, y, x \
                      axes; stateless, for coupling with PelvicAssist.fmu",
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT",
        generation_tool: format!("pelvic-assist {}", env!("CARGO_PKG_VERSION")),
        can_handle_variable_communication_step_size: true,
        can_be_instantiated_only_once_per_process: false,
        units: &fmi_glue::units::SI,
        enum_types: &ENUM_TYPES,
        log_category_description: Category::generic_description,
        default_experiment: DefaultExperiment {
            start_s: 0.0,
            stop_s: 2.0 * STRIDE_TIME_S,
            step_s: DEFAULT_STEP_S,
        },
    }
}

impl FmuModel for HipController {
    type Error = ControllerError;

    type Access = Access;
    type Snapshot = HipController;

    const MODEL_IDENTIFIER: &'static str = crate::MODEL_IDENTIFIER;
    const STATE_MAGIC: [u8; 8] = *b"HIPCTRL\0";
    const STATE_VERSION: u32 = 1;

    fn variables() -> &'static [Variable] {
        variables::variables()
    }

    fn info() -> ModelInfo {
        info()
    }

    fn description() -> &'static Description {
        static D: OnceLock<Description> = OnceLock::new();
        D.get_or_init(Description::of::<Self>)
    }

    fn output_dependencies(access: Access) -> &'static [usize] {
        match access {
            Access::Torque(k) => variables::torque_dependencies(k),
            _ => &[],
        }
    }

    fn instantiate(_ctx: &Context) -> Self {
        HipController::default()
    }

    fn reset(&mut self, _ctx: &Context) -> Result<Status, ControllerError> {
        *self = HipController::default();
        Ok(Status::Ok)
    }

    /// The tolerance is not used (the controller has no integrator).
    fn set_experiment(&mut self, _ctx: &Context, e: Experiment) -> Result<Status, ControllerError> {
        self.start_s = e.start_s;
        self.stop_s = e.stop_s;
        self.time_s = e.start_s;
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self, _ctx: &Context) -> Result<Status, ControllerError> {
        self.time_s = self.start_s;
        Ok(Status::Ok)
    }

    fn exit_initialization_mode(&mut self, _ctx: &Context) -> Result<Status, ControllerError> {
        Ok(Status::Ok)
    }

    fn get(&mut self, _ctx: &Context, v: &Variable) -> Result<f64, ControllerError> {
        Ok(match v.access {
            Access::Time => self.time_s,
            Access::Param(id) => self.param(id),
            Access::Input(id) => self.inputs[id.index()],
            Access::Torque(k) => {
                // Bounded inputs and gains keep the law finite; never an infinite torque with
                // fmi2OK all the same.
                let tau = hip_torque(&self.gains(), &self.measured())[k];
                if !tau.is_finite() {
                    return Err(ControllerError::TorqueNotFinite {
                        name: v.name.clone(),
                    });
                }
                tau
            }
        })
    }

    /// Every value was checked by the glue (causality, variability, bounds), so applying
    /// cannot fail half-way.
    fn set<'a>(
        &mut self,
        _ctx: &Context,
        values: impl Iterator<Item = (&'a Variable, f64)>,
    ) -> Result<Status, ControllerError> {
        let mut next = self.clone();
        for (v, x) in values {
            match v.access {
                Access::Param(id) => *next.param_mut(id) = x,
                Access::Input(id) => next.inputs[id.index()] = x,
                Access::Time | Access::Torque(_) => {
                    return Err(ControllerError::NotSettable {
                        name: v.name.clone(),
                    });
                }
            }
        }
        *self = next;
        Ok(Status::Ok)
    }

    /// From the communication point `t` (checked by the glue) to
    /// `t + h`; the outputs stay the law applied to the inputs.
    fn do_step(&mut self, _ctx: &Context, t: f64, h: f64) -> Result<Status, ControllerError> {
        self.time_s = t + h;
        Ok(Status::Ok)
    }

    fn time(&self) -> f64 {
        self.time_s
    }

    fn stop_time(&self) -> Option<f64> {
        self.stop_s
    }

    fn last_successful_time(&self) -> f64 {
        self.time_s
    }

    /// Never: the controller cannot fail.
    fn terminated(&self) -> bool {
        false
    }

    fn snapshot(&self) -> HipController {
        self.clone()
    }

    fn restore(
        &mut self,
        _ctx: &Context,
        _mode: Mode,
        s: &HipController,
    ) -> Result<Status, ControllerError> {
        *self = s.clone();
        Ok(Status::Ok)
    }

    /// Every parameter and input finite and within its bounds, the time finite.
    fn check_snapshot(s: &HipController) -> Result<(), ControllerError> {
        for v in variables::variables() {
            let x = match v.access {
                Access::Param(id) => s.param(id),
                Access::Input(id) => s.inputs[id.index()],
                Access::Time | Access::Torque(_) => continue,
            };
            v.check_value(x).map_err(ControllerError::StateValue)?;
        }
        if !s.time_s.is_finite() || !s.start_s.is_finite() {
            return Err(ControllerError::StateTimeNotFinite);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::by_name;
    use fmi_glue::fmu_state::{deserialize_state, serialize_state};
    use fmi_glue::Family;

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().value_reference
    }

    fn initialized() -> Instance {
        let mut i = Instance::new("test", Box::new(|_, _, _| {}), false);
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    fn get(i: &mut Instance, name: &str) -> f64 {
        let mut x = f64::NAN;
        i.get_values(Family::Real, &[vr(name)], |_, v| x = v)
            .unwrap();
        x
    }

    #[test]
    fn outputs_follow_the_inputs_and_gains_are_tunable() {
        let mut i = initialized();
        assert_eq!(get(&mut i, "hip.torque_x"), 0.0);
        i.set_values(
            Family::Real,
            &[
                vr("pelvis.phi"),
                vr("hip.torque_needed_x"),
                vr("gain.kp_phi"),
            ],
            &[0.01, 10.0, 1000.0],
        )
        .unwrap();
        assert_eq!(get(&mut i, "hip.torque_x"), 0.6 * 10.0 - 1000.0 * 0.01);
        assert_eq!(get(&mut i, "hip.torque_y"), 0.0);
        // A rejected call changes nothing.
        let e = i
            .set_values(
                Family::Real,
                &[vr("gain.kp_phi"), vr("subject.ability")],
                &[1.0, 2.0],
            )
            .unwrap_err();
        assert!(e.to_string().contains("above its maximum"), "{e}");
        assert_eq!(get(&mut i, "gain.kp_phi"), 1000.0);
        i.do_step(0.0, 0.5).unwrap();
        assert_eq!(get(&mut i, "time"), 0.5);
        assert!(i
            .do_step(0.4, 0.1)
            .unwrap_err()
            .to_string()
            .contains("does not match"));
    }

    #[test]
    fn state_round_trip() {
        let mut i = initialized();
        i.set_values(Family::Real, &[vr("pelvis.psi")], &[0.2])
            .unwrap();
        i.do_step(0.0, 0.25).unwrap();
        let s = i.capture_state();
        let bytes = serialize_state::<HipController>(&s);
        let back = deserialize_state::<HipController>(&bytes).unwrap();
        assert_eq!(back, s);
        let mut j = Instance::new("other", Box::new(|_, _, _| {}), false);
        j.restore_state(&back).unwrap();
        assert_eq!(get(&mut j, "hip.torque_z"), get(&mut i, "hip.torque_z"));
        assert_eq!(get(&mut j, "time"), 0.25);
    }
}
