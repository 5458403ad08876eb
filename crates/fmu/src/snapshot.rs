//! The FMU state of this model as data: what an `fmi2FMUstate` holds besides the mode (the
//! glue keeps that), the check of a state that did not come through `fmi2Set*`, and its
//! serde layout ([`STATE_VERSION`]). How an instance captures and restores it, and its byte
//! form (the glue's framing with this model's magic number), are [`crate::state_io`]'s: this
//! file imports nothing of the instance.

use crate::error::PelvisError;
use crate::step::check_time;
use crate::variables::{variables, Access, Params, N_INPUTS};
use fmi_glue::instance::time_tolerance;
use pelvic_core::model::ModelError;
use pelvic_core::sim::SimSnapshot;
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
    /// The parameters (SI units, as the variable table says).
    pub(crate) params: Params,
    /// The inputs: hip torque x, y, z (N·m) and the support force (N).
    pub(crate) inputs: [f64; N_INPUTS],
    /// The `fmi2SetupExperiment` values.
    pub(crate) experiment: Experiment,
    /// The communication time (s).
    pub(crate) time_s: f64,
    /// The simulator's snapshot (`None` before initialization or while parameters changed).
    pub(crate) sim: Option<SimSnapshot>,
    /// The run's bookkeeping.
    pub(crate) run: RunInfo,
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
