//! The FMU state between an instance and its data: `fmi2GetFMUstate` / `fmi2SetFMUstate` (an
//! instance's [`Snapshot`] captured, and an instance restored from one, bit for bit) and the
//! state's byte form for `fmi2SerializeFMUstate` (the glue's framing with this model's magic
//! number, version and checks). It imports both [`crate::instance`] and [`crate::snapshot`],
//! so that the state's data needs nothing of the instance (which imports it).

use crate::error::{PelvisError, Stage};
use crate::instance::PelvisFmu;
use crate::snapshot::{FmuState, Snapshot};
use fmi_glue::{Mode, Status};
use pelvic_core::sim::Simulator;

/// Serialize a state (the glue's header with the magic "PELVFMU\0", then postcard).
pub fn serialize_state(s: &FmuState) -> Vec<u8> {
    fmi_glue::fmu_state::serialize_state::<PelvisFmu>(s)
}

/// Read a state written by [`serialize_state`]; every header field is checked, and so is the
/// snapshot ([`Snapshot::check`], its error in [`fmi_glue::Error::Model`]).
pub fn deserialize_state(bytes: &[u8]) -> Result<FmuState, fmi_glue::Error> {
    fmi_glue::fmu_state::deserialize_state::<PelvisFmu>(bytes)
}

impl PelvisFmu {
    /// `fmi2GetFMUstate`: a copy of the model's state.
    pub(crate) fn capture(&self) -> Snapshot {
        Snapshot {
            params: self.params.clone(),
            inputs: self.inputs,
            experiment: self.experiment,
            time_s: self.time_s,
            sim: if self.sim_stale {
                None
            } else {
                self.sim.as_ref().map(Simulator::snapshot)
            },
            run: self.run.clone(),
        }
    }

    /// `fmi2SetFMUstate`: continue from `s`, entering `mode`. The simulator is rebuilt from
    /// the state's parameters and restored from its snapshot, bit for bit.
    pub(crate) fn restore_from(&mut self, mode: Mode, s: &Snapshot) -> Result<Status, PelvisError> {
        s.params.validate()?;
        let sim = match &s.sim {
            Some(snap) => {
                let ctx = self.context(&s.params)?;
                let mut sim = Simulator::new(
                    ctx,
                    &s.params.design(),
                    s.params.ability,
                    s.experiment.start_s,
                )
                .map_err(PelvisError::while_building(Stage::StateDevice))?;
                sim.restore(snap)?;
                Some(sim)
            }
            None => None,
        };
        if sim.is_none()
            && !matches!(
                mode,
                Mode::Instantiated | Mode::InitializationMode | Mode::Error
            )
        {
            return Err(PelvisError::StateWithoutSimulator { mode });
        }
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.experiment = s.experiment;
        self.time_s = s.time_s;
        self.sim_stale = sim.is_none();
        self.sim = sim;
        self.outputs = None;
        self.run = s.run.clone();
        Ok(Status::Ok)
    }
}
