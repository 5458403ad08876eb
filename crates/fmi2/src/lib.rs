//! Generic FMI 2.0 Co-Simulation glue, kept apart from any model the way the Modelica
//! Reference-FMUs keep their `src/fmi2Functions.c` apart from each `model.c`.
//!
//! A model implements [`FmuModel`] (its identifier, variable table, metadata, instantiate /
//! reset, get / set by value reference, `do_step`, its state snapshot) in safe Rust; this
//! crate supplies everything FMI around it:
//!
//! * [`state`]: the FMI 2.0 state machine (modes, the 34 functions, allowed-state masks) and
//!   the status codes.
//! * [`logging`]: log categories, debug-logging switches, the log sink.
//! * [`instance`]: one instance: the guard (state check, `catch_unwind`, status → log →
//!   Error/Fatal mode) and the value-reference dispatch of `fmi2Get*`/`fmi2Set*`.
//! * [`variables`]: the vocabulary of a variable table (types, causality, variability,
//!   enumerations, units, value checks).
//! * [`xml`]: `modelDescription.xml` (written with quick-xml) and the GUID derived from it.
//! * [`fmu_state`]: FMU states and their serialized form (header, checksum).
//! * [`abi`]: the 34 `fmi2*` C functions, generic over the model, and
//!   [`export_fmi2!`](crate::export_fmi2), which exports them from a cdylib: the only
//!   `unsafe` code of an FMU built on this crate.
//! * [`package`]: the `.fmu` archive; [`doc`]: its HTML documentation and variable tables.
//! * [`error`]: [`Error`], every failure the glue detects, and the model's errors wrapped.
#![deny(unsafe_code)]
#![deny(missing_docs)]

#[allow(unsafe_code)]
pub mod abi;
pub mod doc;
pub mod error;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod package;
pub mod state;
pub mod units;
pub mod variables;
pub mod xml;

pub use error::Error;
pub use fmu_state::FmuState;
pub use instance::{Context, Instance};
pub use logging::{Category, LogSink};
pub use state::{Func, Mode, Status};
pub use variables::{
    Causality, EnumType, Family, Initial, UnitDef, VarType, Variability, Variable,
};
pub use xml::Description;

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

/// What modelDescription.xml says about a model beyond its variables.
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
    /// `canHandleVariableCommunicationStepSize` of CoSimulation.
    pub can_handle_variable_communication_step_size: bool,
    /// `canBeInstantiatedOnlyOncePerProcess` of CoSimulation.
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

/// A model that the glue turns into an FMI 2.0 Co-Simulation FMU.
///
/// Every method runs inside the guard of [`Instance::call`]: the state machine has been
/// checked, an `Err(e)` is logged (its `Display`, after the function's name) and moves the
/// instance to the Error mode, a panic to Fatal. The glue owns the mode; `ctx` gives the
/// model the mode, the instance name and the logger.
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
/// the glue does (types, causality, bounds, state headers) never reach the model.
pub trait FmuModel: Sized + 'static {
    /// Where the model keeps the value of a variable (the table's dispatch key).
    type Access: Copy + std::fmt::Debug + PartialEq + 'static;
    /// The model's part of an FMU state (`fmi2GetFMUstate`), serialized with postcard.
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
    /// The rendered model description and GUID, computed once: implement as
    /// `static D: OnceLock<Description> = OnceLock::new(); D.get_or_init(Description::of::<Self>)`.
    fn description() -> &'static Description;
    /// The inputs (their positions among the table's inputs, in table order) an output
    /// depends on directly (ModelStructure `dependencies`).
    fn output_dependencies(access: Self::Access) -> &'static [usize];

    /// A new instance with every start value (`fmi2Instantiate` has checked its arguments).
    fn instantiate(ctx: &Context) -> Self;
    /// `fmi2Reset`: back to every start value.
    fn reset(&mut self, ctx: &Context) -> Result<Status, Self::Error>;
    /// `fmi2SetupExperiment`, its arguments already checked by the glue (a finite start, a
    /// finite stop ≥ the start).
    fn setup_experiment(
        &mut self,
        ctx: &Context,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<Status, Self::Error>;
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self, ctx: &Context) -> Result<Status, Self::Error>;
    /// `fmi2ExitInitializationMode` (the glue then moves to StepComplete).
    fn exit_initialization_mode(&mut self, ctx: &Context) -> Result<Status, Self::Error>;
    /// `fmi2Terminate`.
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
    /// `fmi2DoStep(t, h)`; `Ok(Status::Discard)` moves the instance to StepFailed.
    /// `fmi2DoStep(t, h)`, its arguments already checked by the glue: `t` and `h` finite,
    /// `h` > 0, `t` the model's [`time`](FmuModel::time) within
    /// [`time_tolerance`](instance::time_tolerance), `t + h` not past the
    /// [`stop_time`](FmuModel::stop_time).
    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<Status, Self::Error>;
    /// The communication time (s): where the next `fmi2DoStep` must start.
    fn time(&self) -> f64;
    /// The stop time set by `fmi2SetupExperiment` (s), if any.
    fn stop_time(&self) -> Option<f64>;
    /// `fmi2LastSuccessfulTime`.
    fn last_successful_time(&self) -> f64;
    /// `fmi2Terminated`.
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
    /// Check a deserialized snapshot (it did not come through `fmi2Set*`).
    fn check_snapshot(_s: &Self::Snapshot) -> Result<(), Self::Error> {
        Ok(())
    }
}
