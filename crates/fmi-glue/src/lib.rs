//! Generic FMI glue, kept apart from any model the way the Modelica Reference-FMUs keep
//! their `fmi2Functions.c` / `fmi3Functions.c` apart from each `model.c`: one
//! version-neutral core that a model implements once, and thin per-version layers.
//!
//! A model implements [`FmuModel`] (its identifier, variable table, metadata, instantiate /
//! reset, get / set by value reference, `do_step` for Co-Simulation, the continuous states,
//! derivatives, event indicators and event update for Model Exchange, its state snapshot) in
//! safe Rust; this crate supplies everything FMI around it.
//!
//! The version-neutral core:
//! * [`mode`]: status codes, interfaces, modes, and the [`mode::Function`] trait of a
//!   version's function table.
//! * [`instance`]: one instance: the guard (state check, `catch_unwind`, status → log →
//!   Error/Fatal mode), the value-reference dispatch of get/set, the Co-Simulation step
//!   checks and the Model Exchange calls, for every version.
//! * [`variables`]: the vocabulary of a variable table (types, causality, variability,
//!   enumerations, units, value checks); [`units`]: the one SI catalogue.
//! * [`logging`]: log categories, debug-logging switches, the log sink.
//! * [`fmu_state`]: FMU states and their serialized form (header, checksum).
//! * [`description`]: the rendered model descriptions and their tokens (GUID).
//! * [`package`]: the `.fmu` archive; [`doc`]: its HTML documentation and variable tables.
//! * [`error`]: [`Error`], every failure the glue detects, and the model's errors wrapped.
//!
//! The versions, each its function table, its `modelDescription.xml` writer and its C
//! functions (the only `unsafe` code of an FMU built on this crate):
//! * [`fmi2`]: FMI 2.0 Model Exchange and Co-Simulation ([`export_fmi2!`]);
//! * [`fmi3`]: FMI 3.0 Model Exchange and Co-Simulation ([`export_fmi3!`]).
//!
//! What the two C layers share (the guard that resolves an instance pointer, instantiation's
//! checks, C strings and arrays, the FMU-state boxes) is one crate-private module.
#![deny(unsafe_code)]
#![deny(missing_docs)]

#[allow(unsafe_code)]
mod abi_common;
pub mod description;
pub mod doc;
pub mod error;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod mode;
pub mod package;
pub mod units;
pub mod variables;

pub use description::Description;
pub use error::Error;
pub use fmu_state::FmuState;
pub use instance::{Context, Instance};
pub use logging::{Category, LogSink};
pub use mode::{Interface, Mode, Status};
pub use variables::{
    Causality, EnumType, Family, Initial, UnitDef, VarType, Variability, Variable,
};

use serde::de::DeserializeOwned;
use serde::Serialize;

/// `DefaultExperiment` of modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    /// `startTime` (s).
    pub start_s: f64,
    /// `stopTime` (s).
    pub stop_s: f64,
    /// `stepSize` (s).
    pub step_s: f64,
}

/// What modelDescription.xml says about a model beyond its variables (both versions).
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `description`.
    pub description: &'static str,
    /// `version`.
    pub version: &'static str,
    /// `license`.
    pub license: &'static str,
    /// `generationTool`.
    pub generation_tool: String,
    /// Whether the FMU offers Model Exchange beside Co-Simulation (the model implements the
    /// Model Exchange methods of [`FmuModel`]).
    pub model_exchange: bool,
    /// `canHandleVariableCommunicationStepSize` of CoSimulation (FMI 2.0; FMI 3.0 always
    /// can).
    pub can_handle_variable_communication_step_size: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    pub can_be_instantiated_only_once_per_process: bool,
    /// The unit definitions the table may use (only the used ones are written).
    pub units: &'static [UnitDef],
    /// The enumeration types (TypeDefinitions), in declaration order.
    pub enum_types: &'static [&'static EnumType],
    /// The description of each log category.
    pub log_category_description: fn(Category) -> &'static str,
    /// `DefaultExperiment`.
    pub default_experiment: DefaultExperiment,
}

/// The experiment set before initialization: `fmi2SetupExperiment`'s arguments, or those of
/// `fmi3EnterInitializationMode`; already checked by the glue (a finite start, a finite
/// stop ≥ the start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// The tolerance the host asks for, if any (relative).
    pub tolerance: Option<f64>,
    /// The start time (s).
    pub start_s: f64,
    /// The stop time (s), if any.
    pub stop_s: Option<f64>,
}

/// A continuous state of a Model Exchange model: the variables of the state and of its
/// derivative (value references), in the order of the state vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContinuousState {
    /// The state's variable.
    pub state_vr: u32,
    /// Its derivative's variable.
    pub derivative_vr: u32,
}

/// What an event update (`fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`) tells the host.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct EventUpdate {
    /// Another event iteration is needed.
    pub discrete_states_need_update: bool,
    /// The simulation must end (the reason was logged).
    pub terminate_simulation: bool,
    /// The nominal values of the continuous states changed.
    pub nominals_changed: bool,
    /// The values of the continuous states changed (the host must read them again).
    pub values_changed: bool,
    /// The next time event (s), if any.
    pub next_event_time_s: Option<f64>,
}

/// A model that the glue turns into an FMU of every version: Co-Simulation always, Model
/// Exchange when [`ModelInfo::model_exchange`] is set.
///
/// Every method runs inside the guard of [`Instance::call`]: the state machine has been
/// checked, an `Err(e)` is logged (its `Display`, after the function's name) and moves the
/// instance to the Error mode, a panic to Fatal. The glue owns the mode; `ctx` gives the
/// model the mode, the interface, the instance name and the logger.
///
/// # Errors
///
/// The fallible methods return the model's own [`FmuModel::Error`]; the glue wraps it once,
/// on the error path, in [`Error::Model`] (boxed), so [`Instance`]'s methods all return the
/// glue's [`Error`]. An associated type rather than the glue's enum in the model's
/// signatures, because it is the simpler of the two for the next model: it writes its
/// failures as one enum of its own and returns them with `?`, with no `From` impl into the
/// glue's type and no `Error::model(..)` at each site, and its own tests match on its own
/// variants; a model that cannot fail says `type Error = std::convert::Infallible`. Checks
/// the glue does (types, causality, bounds, state headers, array lengths) never reach the
/// model.
pub trait FmuModel: Sized + 'static {
    /// Where the model keeps the value of a variable (the table's dispatch key).
    type Access: Copy + std::fmt::Debug + PartialEq + 'static;
    /// The model's part of an FMU state, serialized with postcard.
    type Snapshot: Clone + std::fmt::Debug + PartialEq + Serialize + DeserializeOwned;
    /// The model's failures (logged through their `Display`).
    type Error: std::error::Error + Send + Sync + 'static;

    /// `modelIdentifier`: the binary's name inside the `.fmu`.
    const MODEL_IDENTIFIER: &'static str;
    /// The first 8 bytes of a serialized FMU state of this model.
    const STATE_MAGIC: [u8; 8];
    /// The version of [`FmuModel::Snapshot`]'s serialized layout, written in every serialized
    /// state's header: increase it whenever the snapshot's fields change (a state of another
    /// version is refused with both versions named).
    const STATE_VERSION: u32;

    /// The ordered variable table (value reference = position).
    fn variables() -> &'static [Variable<Self::Access>];
    /// The metadata of modelDescription.xml.
    fn info() -> ModelInfo;
    /// The rendered model descriptions and tokens, computed once: implement as
    /// `static D: OnceLock<Description> = OnceLock::new(); D.get_or_init(Description::of::<Self>)`.
    fn description() -> &'static Description;
    /// Called by instantiation with the host's token (FMI 2.0 GUID or FMI 3.0
    /// instantiationToken) before it is checked against [`FmuModel::description`]: a model
    /// whose one binary serves several model descriptions (variants, such as a device's part
    /// count) selects the variant of that token here, so that [`FmuModel::description`] and
    /// [`FmuModel::variables`] describe it from then on. An unknown token is no error here
    /// (the check that follows names the expected one); `Err` refuses the instantiation
    /// with its message. The default serves one description.
    fn select_variant(_token: &str) -> Result<(), String> {
        Ok(())
    }
    /// The inputs (their positions among the table's inputs, in table order) an output
    /// depends on directly (ModelStructure `dependencies`; with Model Exchange every output
    /// is also listed as depending on every continuous state).
    fn output_dependencies(access: Self::Access) -> &'static [usize];

    /// A new instance with every start value (instantiation has checked its arguments).
    fn instantiate(ctx: &Context) -> Self;
    /// Reset: back to every start value.
    fn reset(&mut self, ctx: &Context) -> Result<Status, Self::Error>;
    /// The experiment (before initialization).
    fn set_experiment(&mut self, ctx: &Context, e: Experiment) -> Result<Status, Self::Error>;
    /// Entering initialization mode.
    fn enter_initialization_mode(&mut self, ctx: &Context) -> Result<Status, Self::Error>;
    /// Exiting initialization mode (the glue then moves to StepComplete for
    /// Co-Simulation, EventMode for Model Exchange).
    fn exit_initialization_mode(&mut self, ctx: &Context) -> Result<Status, Self::Error>;
    /// Terminate.
    fn terminate(&mut self, _ctx: &Context) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// The value of `v` (integers and booleans as f64; the family was checked).
    fn get(&mut self, ctx: &Context, v: &Variable<Self::Access>) -> Result<f64, Self::Error>;
    /// Apply `values` (already checked: type, causality, variability in this mode, min/max;
    /// booleans as 0/1) atomically: on `Err` nothing may change.
    fn set<'a>(
        &mut self,
        ctx: &Context,
        values: impl Iterator<Item = (&'a Variable<Self::Access>, f64)>,
    ) -> Result<Status, Self::Error>;
    /// Co-Simulation step `(t, h)`, its arguments already checked by the glue: `t` and `h`
    /// finite, `h` > 0, `t` the model's [`time`](FmuModel::time) within
    /// [`time_tolerance`](instance::time_tolerance), `t + h` not past the
    /// [`stop_time`](FmuModel::stop_time). `Ok(Status::Discard)` moves the instance to
    /// StepFailed.
    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<Status, Self::Error>;
    /// The model's time (s): the communication time for Co-Simulation (where the next step
    /// must start), the time last set for Model Exchange.
    fn time(&self) -> f64;
    /// The stop time of the experiment (s), if any.
    fn stop_time(&self) -> Option<f64>;
    /// The last time a Co-Simulation step reached (s).
    fn last_successful_time(&self) -> f64;
    /// Whether the simulation has ended (a step was discarded, or an event asked to
    /// terminate).
    fn terminated(&self) -> bool;
    /// A copy of the model's state.
    fn snapshot(&self) -> Self::Snapshot;
    /// Continue from `s`; `mode` is the mode the instance returns to when this succeeds.
    fn restore(
        &mut self,
        ctx: &Context,
        mode: Mode,
        s: &Self::Snapshot,
    ) -> Result<Status, Self::Error>;
    /// Check a deserialized snapshot (it did not come through set).
    fn check_snapshot(_s: &Self::Snapshot) -> Result<(), Self::Error> {
        Ok(())
    }

    // ---------------------------------------------------------------------------------------
    // Model Exchange (only called when `info().model_exchange`; the defaults describe a model
    // without continuous states or event indicators).

    /// The continuous states, in the order of the state vector.
    fn continuous_states() -> &'static [ContinuousState] {
        &[]
    }
    /// The event-indicator variables (value references; FMI 3.0 lists them, FMI 2.0 counts
    /// them).
    fn event_indicators() -> &'static [u32] {
        &[]
    }
    /// The time (s), already checked finite.
    fn set_time(&mut self, _ctx: &Context, _t_s: f64) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// The continuous state vector (length checked, every value finite).
    fn set_continuous_states(&mut self, _ctx: &Context, _x: &[f64]) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// Write the continuous state vector into `x` (its length checked).
    fn get_continuous_states(
        &mut self,
        _ctx: &Context,
        _x: &mut [f64],
    ) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// Write the state derivatives into `dx` (its length checked).
    fn get_derivatives(&mut self, _ctx: &Context, _dx: &mut [f64]) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// Write the event indicators into `z` (its length checked).
    fn get_event_indicators(
        &mut self,
        _ctx: &Context,
        _z: &mut [f64],
    ) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// Write the nominal value of each continuous state into `x` (its length checked).
    fn get_nominals(&self, x: &mut [f64]) {
        x.fill(1.0);
    }
    /// Entering Event Mode (after initialization, a time event, a state event or a step
    /// event).
    fn enter_event_mode(&mut self, _ctx: &Context) -> Result<Status, Self::Error> {
        Ok(Status::Ok)
    }
    /// One event iteration (`fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`).
    fn update_discrete_states(&mut self, _ctx: &Context) -> Result<EventUpdate, Self::Error> {
        Ok(EventUpdate::default())
    }
    /// The host completed an integrator step: `Ok((enter_event_mode, terminate_simulation))`.
    fn completed_integrator_step(&mut self, _ctx: &Context) -> Result<(bool, bool), Self::Error> {
        Ok((false, false))
    }
}
