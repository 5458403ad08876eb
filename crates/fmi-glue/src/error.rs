//! [`Error`]: every failure the glue detects itself (call sequence, arguments, value
//! references, values, FMU states), and the model's own errors wrapped whole.
//!
//! The guard of [`Instance::call`](crate::Instance::call) logs an error as
//! `"<fmi2Function>: <Display of the error>"` to the host's logger, so each message names
//! what a host needs to fix the call (variable name and value reference, value, bounds and
//! unit, expected and given type, ...); the same facts are fields for Rust callers.

use crate::mode::Mode;
use crate::variables::{EnumType, Family};
use std::fmt;

/// A failure of an FMI call, as the glue reports it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The function is not allowed in the instance's current mode.
    #[error("illegal call sequence: not allowed in state {mode:?} (allowed in {allowed:?})")]
    IllegalCall {
        /// The function called (its C name).
        func: &'static str,
        /// The mode the instance was in.
        mode: Mode,
        /// The modes it is allowed in (for this instance's interface).
        allowed: Vec<Mode>,
    },
    /// A C array argument is NULL although its length is not 0.
    #[error("{array} is NULL but nvr = {len}")]
    NullArray {
        /// The argument, e.g. `vr[]`.
        array: &'static str,
        /// The length passed with it.
        len: usize,
    },
    /// A pointer argument is NULL.
    #[error("the {argument} argument is NULL")]
    NullArgument {
        /// The argument's name in the FMI header, e.g. `FMUstate`.
        argument: &'static str,
    },
    /// An entry of the `categories` argument of `fmi2SetDebugLogging` is NULL.
    #[error("categories[{index}] is NULL")]
    NullCategory {
        /// Its index.
        index: usize,
    },
    /// A value reference that is not in the table.
    #[error("unknown value reference {vr} (this FMU has 0..{})", .count.saturating_sub(1))]
    UnknownValueReference {
        /// The value reference given.
        vr: u32,
        /// The number of variables.
        count: usize,
    },
    /// A value reference of a variable of another type than the function's.
    #[error("value reference {vr} is `{name}`, a {given} variable, not {}", .expected.name())]
    WrongType {
        /// The value reference given.
        vr: u32,
        /// The variable's name.
        name: String,
        /// The variable's type (XML element name).
        given: &'static str,
        /// The family of the function called.
        expected: Family,
    },
    /// A value reference given to a get or set of a type the FMU has no variables of
    /// (`fmi2GetString`, `fmi3GetFloat32`, ...).
    #[error("value reference {vr}: this FMU has no {type_name} variables")]
    NoVariablesOfType {
        /// The first value reference given.
        vr: u32,
        /// The type (`String`, `Float32`, ...).
        type_name: &'static str,
    },
    /// An FMI 3.0 get or set whose `nValues` differs from `nValueReferences` (every variable
    /// of this FMU is a scalar: one value per value reference).
    #[error(
        "nValues = {n_values} but nValueReferences = {n_value_references}: every variable of \
         this FMU is a scalar (one value per value reference)"
    )]
    ValueCountMismatch {
        /// `nValueReferences`.
        n_value_references: usize,
        /// `nValues`.
        n_values: usize,
    },
    /// A fixed parameter set after initialization.
    #[error(
        "`{name}` is a fixed parameter: it can only be set before initialization mode is \
         exited (only tunable parameters change between steps)"
    )]
    FixedParameter {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
    },
    /// An output given to `fmi2Set*`.
    #[error("`{name}` is an output and cannot be set")]
    OutputNotSettable {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
    },
    /// The independent variable given to `fmi2Set*`.
    #[error("`{name}` is the independent variable and cannot be set")]
    IndependentNotSettable {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
    },
    /// A NaN or infinite value.
    #[error("`{name}` cannot be set to {value}: not a finite number")]
    NotFinite {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
        /// The value given.
        value: f64,
    },
    /// A value that is not an item of the variable's enumeration type.
    #[error(
        "`{name}` = {value} is not an item of {} ({})",
        .enum_type.type_name(),
        EnumItems(.enum_type)
    )]
    NotAnEnumItem {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
        /// The value given.
        value: f64,
        /// The variable's enumeration type.
        enum_type: &'static EnumType,
    },
    /// An FMI 2.0 Boolean that is neither fmi2False (0) nor fmi2True (1): refused rather than
    /// read as true (FMI 3.0's `bool` can hold nothing else).
    #[error("`{name}` = {value}: a Boolean is fmi2False (0) or fmi2True (1)")]
    NotABoolean {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
        /// The value given.
        value: f64,
    },
    /// A value below the variable's minimum.
    #[error("`{name}` = {value}{} is below its minimum {min}{}", Unit(.unit), Unit(.unit))]
    BelowMinimum {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
        /// The value given.
        value: f64,
        /// The minimum.
        min: f64,
        /// The variable's unit.
        unit: Option<&'static str>,
    },
    /// A value above the variable's maximum.
    #[error("`{name}` = {value}{} is above its maximum {max}{}", Unit(.unit), Unit(.unit))]
    AboveMaximum {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
        /// The value given.
        value: f64,
        /// The maximum.
        max: f64,
        /// The variable's unit.
        unit: Option<&'static str>,
    },
    /// A tunable parameter set in Continuous-Time Mode (Model Exchange changes parameters at
    /// events only).
    #[error(
        "`{name}` is a tunable parameter: in Model Exchange it can only be changed in Event \
         Mode, not in Continuous-Time Mode"
    )]
    TunableOutsideEventMode {
        /// The variable's name.
        name: String,
        /// Its value reference.
        vr: u32,
    },
    /// An array argument of the wrong length (Model Exchange).
    #[error("{array} has {given} elements, this FMU has {expected}")]
    WrongLength {
        /// The argument, e.g. `x[]`.
        array: &'static str,
        /// The length given.
        given: usize,
        /// The length expected.
        expected: usize,
    },
    /// A continuous state set to NaN or infinity.
    #[error("continuous state x[{index}] = {value} is not a finite number")]
    StateNotFinite {
        /// Its index in the state vector.
        index: usize,
        /// The value given.
        value: f64,
    },
    /// A time set to NaN or infinity.
    #[error("the time {t_s} s is not a finite number")]
    TimeNotFinite {
        /// The time given (s).
        t_s: f64,
    },
    /// A function of a capability the FMU does not have (its flag is false).
    #[error("not supported: {capability}")]
    NotSupported {
        /// The capability flag and why, e.g. `providesDirectionalDerivative = false`.
        capability: &'static str,
    },
    /// `fmi2SetupExperiment` with a NaN or infinite start time.
    #[error("start time {start_s} is not a finite number")]
    StartTimeNotFinite {
        /// The start time given (s).
        start_s: f64,
    },
    /// `fmi2SetupExperiment` with a stop time that is not finite or before the start.
    #[error("stop time {stop_s} s must be a finite number ≥ the start time {start_s} s")]
    InvalidStopTime {
        /// The start time given (s).
        start_s: f64,
        /// The stop time given (s).
        stop_s: f64,
    },
    /// `fmi2DoStep` with a NaN or infinite communication point or step size.
    #[error("communication point {t_s} s and step size {h_s} s must be finite numbers")]
    StepNotFinite {
        /// `currentCommunicationPoint` (s).
        t_s: f64,
        /// `communicationStepSize` (s).
        h_s: f64,
    },
    /// `fmi2DoStep` with a step size ≤ 0.
    #[error("the communication step size must be > 0 s, got {h_s} s")]
    StepNotPositive {
        /// `communicationStepSize` (s).
        h_s: f64,
    },
    /// `fmi2DoStep` from another time than the FMU's.
    #[error(
        "currentCommunicationPoint = {t_s} s does not match the FMU's time {now_s} s \
         (difference {:e} s, tolerance {:e} s)",
        .t_s - .now_s,
        crate::instance::time_tolerance(*.now_s)
    )]
    TimeMismatch {
        /// `currentCommunicationPoint` (s).
        t_s: f64,
        /// The FMU's time (s).
        now_s: f64,
    },
    /// A step past the stop time of the experiment.
    #[error(
        "the step to t = {target_s} s goes past the stop time {stop_s} s of the experiment \
         (fmi2SetupExperiment, fmi3EnterInitializationMode)"
    )]
    PastStopTime {
        /// The end of the step (s).
        target_s: f64,
        /// The stop time (s).
        stop_s: f64,
    },
    /// `fmi2CancelStep`: there never is a step in progress.
    #[error("fmi2DoStep never returns fmi2Pending, so there is no step to cancel")]
    NoStepToCancel,
    /// An `fmi2FMUstate` argument that is NULL.
    #[error("the FMU state is NULL")]
    NullState,
    /// An `fmi2FMUstate` that this instance did not create, or has freed.
    #[error(
        "{address:#x} is not an FMU state of this instance (created by GetFMUState or \
         DeserializeFMUState of instance `{instance}` and not freed)"
    )]
    ForeignState {
        /// The pointer given.
        address: usize,
        /// The instance's name.
        instance: String,
    },
    /// `fmi2SerializeFMUstate` with a size other than `fmi2SerializedFMUstateSize`'s.
    #[error(
        "size = {given}, but the serialized state has {actual} bytes (SerializedFMUStateSize)"
    )]
    StateSizeMismatch {
        /// The size given.
        given: usize,
        /// The size of the serialized state.
        actual: usize,
    },
    /// Fewer bytes than a serialized state's header.
    #[error("a serialized FMU state has at least {header} bytes, got {len}")]
    StateTooShort {
        /// The number of bytes given.
        len: usize,
        /// The header's length.
        header: usize,
    },
    /// Bytes that do not start with this model's magic number.
    #[error("not a serialized state of this FMU (bad magic number)")]
    StateBadMagic,
    /// A serialized state of a framing format this glue does not read.
    #[error(
        "serialized state format {format} is {} than this FMU's format {supported}, which is \
         the only one it reads",
        Age(*.format, *.supported)
    )]
    StateFormat {
        /// The format in the header.
        format: u32,
        /// The format this glue writes and reads.
        supported: u32,
    },
    /// A serialized state whose model snapshot has another version than this model's
    /// ([`FmuModel::STATE_VERSION`](crate::FmuModel::STATE_VERSION)).
    #[error(
        "serialized state version {version} is {} than this FMU's state version {supported}, \
         which is the only one it reads (the model's state changed between them)",
        Age(*.version, *.supported)
    )]
    StateVersion {
        /// The version in the header.
        version: u32,
        /// The version this model writes and reads.
        supported: u32,
    },
    /// A serialized state of another FMU (other instantiation token).
    #[error("the serialized state was written by a different FMU (instantiation token mismatch)")]
    StateTokenMismatch,
    /// A serialized state whose length differs from its header's.
    #[error("serialized state is {len} bytes, its header says {header_says}")]
    StateLength {
        /// The number of bytes given.
        len: usize,
        /// The length the header gives (header included).
        header_says: u64,
    },
    /// A serialized state whose payload does not match its checksum.
    #[error("serialized state is corrupt (checksum mismatch)")]
    StateChecksum,
    /// A serialized state whose payload does not decode.
    #[error("serialized state does not decode: {0}")]
    StateDecode(#[source] postcard::Error),
    /// An error of the model itself ([`FmuModel::Error`](crate::FmuModel::Error)), boxed
    /// once when it leaves the model; its text is the model's.
    #[error(transparent)]
    Model(Box<dyn std::error::Error + Send + Sync + 'static>),
}

impl Error {
    /// Wrap an error of the model.
    pub fn model(e: impl std::error::Error + Send + Sync + 'static) -> Self {
        Error::Model(Box::new(e))
    }

    /// The model's error, if this is one of type `E`.
    pub fn model_error<E: std::error::Error + 'static>(&self) -> Option<&E> {
        match self {
            Error::Model(e) => e.downcast_ref::<E>(),
            _ => None,
        }
    }
}

/// "older" or "newer": a version compared with the supported one.
struct Age(u32, u32);

impl fmt::Display for Age {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.0 < self.1 { "older" } else { "newer" })
    }
}

/// ` unit` after a number, or nothing.
struct Unit<'a>(&'a Option<&'static str>);

impl fmt::Display for Unit<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self.0 {
            Some(u) => write!(f, " {u}"),
            None => Ok(()),
        }
    }
}

/// The items of an enumeration type: `1 = a, 2 = b`.
struct EnumItems<'a>(&'a EnumType);

impl fmt::Display for EnumItems<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, (name, value, _)) in self.0.items().iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{value} = {name}")?;
        }
        Ok(())
    }
}
