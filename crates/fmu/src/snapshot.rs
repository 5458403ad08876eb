//! The FMU state of this model: what an `fmi2FMUstate` holds besides the mode (the glue
//! keeps that), how it is captured and restored, and its serialized form (the glue's framing
//! with this model's magic number and checks).

use crate::error::{PelvisError, Stage};
use crate::instance::PelvisFmu;
use crate::step::check_time;
use crate::variables::{variables, Access, Params, N_INPUTS};
use fmi_glue::instance::time_tolerance;
use fmi_glue::{Mode, Status};
use pelvic_core::model::ModelError;
use pelvic_core::sim::{SimSnapshot, Simulator};
use serde::{Deserialize, Serialize};

/// `fmi2SetupExperiment` values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    /// Start time (s).
    pub start_s: f64,
    /// Stop time (s), when defined: `fmi2DoStep` refuses to step past it.
    pub stop_s: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_s: 0.0,
            stop_s: None,
        }
    }
}

/// Run bookkeeping for the status functions and the once-per-run warnings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// `fmi2LastSuccessfulTime` (s).
    pub last_successful_time_s: f64,
    /// `fmi2Terminated`: the slave wants the simulation to end (it diverged).
    pub terminated: bool,
    /// The cause of the end of the run, if it ended.
    pub failure: Option<String>,
    /// The out-of-reach warning was given.
    pub reach_warned: bool,
    /// Model Exchange: the stance half cycle k of [k·T/2, (k + 1)·T/2) the run is in (its
    /// discrete state: it changes at the time events only).
    pub stance_half: i64,
}

impl RunInfo {
    /// A run that starts at `t` (s).
    pub fn new(t: f64) -> Self {
        RunInfo {
            last_successful_time_s: t,
            terminated: false,
            failure: None,
            reach_warned: false,
            stance_half: 0,
        }
    }
}

/// A copy of everything that makes up the model's state: the parameters, the inputs, the
/// experiment, the time and the simulator's snapshot. Field order is the serialized layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    params: Params,
    inputs: [f64; N_INPUTS],
    experiment: Experiment,
    time_s: f64,
    sim: Option<SimSnapshot>,
    run: RunInfo,
}

impl Snapshot {
    /// The communication time of the state (s).
    pub fn time(&self) -> f64 {
        self.time_s
    }

    /// Check a snapshot that did not come through `fmi2Set*` (a deserialized state) as
    /// strictly as set values: every parameter and input against the table (finite, min,
    /// max); every time finite and within ±[`TIME_LIMIT_S`](crate::step::TIME_LIMIT_S) s; the simulator's angles finite
    /// and within ±π rad, its rates, quadratures, inputs and ability finite (the ability in
    /// [0, 1]); its time that of the state (so the next `fmi2DoStep` steps from there).
    pub fn check(&self) -> Result<(), PelvisError> {
        self.params.validate()?;
        for v in variables() {
            if let Access::Input(k) = v.access {
                v.check_value(self.inputs[k])
                    .map_err(PelvisError::StateInput)?;
            }
        }
        let times = [
            ("time", Some(self.time_s)),
            ("startTime", Some(self.experiment.start_s)),
            ("stopTime", self.experiment.stop_s),
            (
                "fmi2LastSuccessfulTime",
                Some(self.run.last_successful_time_s),
            ),
        ];
        for (what, t) in times {
            let Some(t) = t else { continue };
            finite(what, t)?;
            check_time(what, t)?;
        }
        if let Some(stop) = self.experiment.stop_s {
            if stop < self.experiment.start_s || self.time_s > stop + time_tolerance(stop) {
                return Err(PelvisError::StateInvalid {
                    what: format!(
                        "time {} s and stopTime {stop} s: the stop time must be ≥ startTime {} \
                         s and ≥ the time",
                        self.time_s, self.experiment.start_s
                    ),
                });
            }
        }
        if let Some(sim) = &self.sim {
            check_sim(sim, self.time_s)?;
        }
        Ok(())
    }
}

/// A finite number, else [`PelvisError::StateNotFinite`] naming it.
fn finite(what: &str, x: f64) -> Result<(), PelvisError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(PelvisError::StateNotFinite {
            what: format!("{what} ({x})"),
        })
    }
}

/// The simulator's part of a deserialized state: the core's own check of its values, then its
/// times against the FMU's admissible range and the state's time.
fn check_sim(sim: &SimSnapshot, time_s: f64) -> Result<(), PelvisError> {
    sim.validate().map_err(|e| match e {
        ModelError::NotFinite { name, value } => PelvisError::StateNotFinite {
            what: format!("{name} = {value}"),
        },
        other => PelvisError::StateInvalid {
            what: other.to_string(),
        },
    })?;
    let t = sim.time_s();
    check_time("the simulator's time", t)?;
    if (t - time_s).abs() > time_tolerance(time_s) {
        return Err(PelvisError::StateInvalid {
            what: format!(
                "the simulator's time {t} s differs from the state's time {time_s} s (tolerance \
                 {:e} s)",
                time_tolerance(time_s)
            ),
        });
    }
    check_time("the simulator's start time", sim.start_s())
}

/// The version of [`Snapshot`]'s serialized layout
/// ([`FmuModel::STATE_VERSION`](fmi_glue::FmuModel::STATE_VERSION)).
/// 3 adds the stance half cycle of a Model Exchange run (`RunInfo::stance_half`).
pub const STATE_VERSION: u32 = 3;

/// An FMU state of this FMU: the mode and the [`Snapshot`].
pub type FmuState = fmi_glue::FmuState<Snapshot>;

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
