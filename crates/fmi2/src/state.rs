//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 §4.2.4): the modes of an instance, the
//! 34 functions and, per function, the mask of modes it may be called in.

use serde::{Deserialize, Serialize};

/// Return status of an FMI function (`fmi2Status`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// `fmi2OK`.
    Ok = 0,
    /// `fmi2Warning`.
    Warning = 1,
    /// `fmi2Discard`.
    Discard = 2,
    /// `fmi2Error`.
    Error = 3,
    /// `fmi2Fatal`.
    Fatal = 4,
    /// `fmi2Pending` (never returned: the FMU steps synchronously).
    Pending = 5,
}

impl Status {
    /// The C name.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

/// Mode (state) of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// A step is running asynchronously (never: `fmi2DoStep` is synchronous).
    StepInProgress,
    /// `fmi2DoStep` returned `fmi2Discard` (the simulation diverged).
    StepFailed,
    /// A step was cancelled (never).
    StepCanceled,
    /// After `fmi2Terminate`.
    Terminated,
    /// A function returned `fmi2Error`: only diagnostics, `fmi2SetFMUstate`, `fmi2Reset` and
    /// `fmi2FreeInstance` are allowed.
    Error,
    /// A function returned `fmi2Fatal` (an internal error): only `fmi2FreeInstance`.
    Fatal,
}

impl Mode {
    const fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

const INSTANTIATED: u16 = Mode::Instantiated.bit();
const INIT: u16 = Mode::InitializationMode.bit();
const STEP_COMPLETE: u16 = Mode::StepComplete.bit();
const STEP_IN_PROGRESS: u16 = Mode::StepInProgress.bit();
const STEP_FAILED: u16 = Mode::StepFailed.bit();
const STEP_CANCELED: u16 = Mode::StepCanceled.bit();
const TERMINATED: u16 = Mode::Terminated.bit();
const ERROR: u16 = Mode::Error.bit();
const FATAL: u16 = Mode::Fatal.bit();

const ANY_INSTANCE: u16 = INSTANTIATED
    | INIT
    | STEP_COMPLETE
    | STEP_IN_PROGRESS
    | STEP_FAILED
    | STEP_CANCELED
    | TERMINATED
    | ERROR;
const FREE: u16 =
    INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
const GET: u16 = INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
const SET: u16 = INSTANTIATED | INIT | STEP_COMPLETE;
const STATUS: u16 = STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED;

/// The 25 common and 9 Co-Simulation functions of FMI 2.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// `fmi2GetTypesPlatform`.
    GetTypesPlatform,
    /// `fmi2GetVersion`.
    GetVersion,
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2Instantiate`.
    Instantiate,
    /// `fmi2FreeInstance`.
    FreeInstance,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`.
    GetReal,
    /// `fmi2GetInteger`.
    GetInteger,
    /// `fmi2GetBoolean`.
    GetBoolean,
    /// `fmi2GetString`.
    GetString,
    /// `fmi2SetReal`.
    SetReal,
    /// `fmi2SetInteger`.
    SetInteger,
    /// `fmi2SetBoolean`.
    SetBoolean,
    /// `fmi2SetString`.
    SetString,
    /// `fmi2GetFMUstate`.
    GetFmuState,
    /// `fmi2SetFMUstate`.
    SetFmuState,
    /// `fmi2FreeFMUstate`.
    FreeFmuState,
    /// `fmi2SerializedFMUstateSize`.
    SerializedFmuStateSize,
    /// `fmi2SerializeFMUstate`.
    SerializeFmuState,
    /// `fmi2DeSerializeFMUstate`.
    DeSerializeFmuState,
    /// `fmi2GetDirectionalDerivative`.
    GetDirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetRealInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetRealOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus`.
    GetStatus,
    /// `fmi2GetRealStatus`.
    GetRealStatus,
    /// `fmi2GetIntegerStatus`.
    GetIntegerStatus,
    /// `fmi2GetBooleanStatus`.
    GetBooleanStatus,
    /// `fmi2GetStringStatus`.
    GetStringStatus,
}

impl Func {
    /// Every function, in the order of the FMI 2.0 headers.
    pub const ALL: [Func; 34] = [
        Func::GetTypesPlatform,
        Func::GetVersion,
        Func::SetDebugLogging,
        Func::Instantiate,
        Func::FreeInstance,
        Func::SetupExperiment,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::Terminate,
        Func::Reset,
        Func::GetReal,
        Func::GetInteger,
        Func::GetBoolean,
        Func::GetString,
        Func::SetReal,
        Func::SetInteger,
        Func::SetBoolean,
        Func::SetString,
        Func::GetFmuState,
        Func::SetFmuState,
        Func::FreeFmuState,
        Func::SerializedFmuStateSize,
        Func::SerializeFmuState,
        Func::DeSerializeFmuState,
        Func::GetDirectionalDerivative,
        Func::SetRealInputDerivatives,
        Func::GetRealOutputDerivatives,
        Func::DoStep,
        Func::CancelStep,
        Func::GetStatus,
        Func::GetRealStatus,
        Func::GetIntegerStatus,
        Func::GetBooleanStatus,
        Func::GetStringStatus,
    ];

    /// The exported C symbol.
    pub fn name(self) -> &'static str {
        match self {
            Func::GetTypesPlatform => "fmi2GetTypesPlatform",
            Func::GetVersion => "fmi2GetVersion",
            Func::SetDebugLogging => "fmi2SetDebugLogging",
            Func::Instantiate => "fmi2Instantiate",
            Func::FreeInstance => "fmi2FreeInstance",
            Func::SetupExperiment => "fmi2SetupExperiment",
            Func::EnterInitializationMode => "fmi2EnterInitializationMode",
            Func::ExitInitializationMode => "fmi2ExitInitializationMode",
            Func::Terminate => "fmi2Terminate",
            Func::Reset => "fmi2Reset",
            Func::GetReal => "fmi2GetReal",
            Func::GetInteger => "fmi2GetInteger",
            Func::GetBoolean => "fmi2GetBoolean",
            Func::GetString => "fmi2GetString",
            Func::SetReal => "fmi2SetReal",
            Func::SetInteger => "fmi2SetInteger",
            Func::SetBoolean => "fmi2SetBoolean",
            Func::SetString => "fmi2SetString",
            Func::GetFmuState => "fmi2GetFMUstate",
            Func::SetFmuState => "fmi2SetFMUstate",
            Func::FreeFmuState => "fmi2FreeFMUstate",
            Func::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Func::SerializeFmuState => "fmi2SerializeFMUstate",
            Func::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Func::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Func::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Func::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Func::DoStep => "fmi2DoStep",
            Func::CancelStep => "fmi2CancelStep",
            Func::GetStatus => "fmi2GetStatus",
            Func::GetRealStatus => "fmi2GetRealStatus",
            Func::GetIntegerStatus => "fmi2GetIntegerStatus",
            Func::GetBooleanStatus => "fmi2GetBooleanStatus",
            Func::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// Modes in which the function may be called on an instance. `fmi2Instantiate`,
    /// `fmi2GetVersion` and `fmi2GetTypesPlatform` take no instance; `fmi2FreeInstance` is
    /// accepted in every mode (even after `fmi2Fatal`, so that the memory can be released).
    fn mask(self) -> u16 {
        match self {
            Func::GetTypesPlatform | Func::GetVersion => ANY_INSTANCE | FATAL,
            Func::Instantiate => 0,
            Func::FreeInstance => ANY_INSTANCE | FATAL,
            Func::SetDebugLogging => ANY_INSTANCE,
            Func::SetupExperiment | Func::EnterInitializationMode => INSTANTIATED,
            Func::ExitInitializationMode => INIT,
            Func::Terminate => STEP_COMPLETE | STEP_FAILED,
            Func::Reset => FREE,
            Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => GET,
            Func::SetReal | Func::SetInteger | Func::SetBoolean | Func::SetString => SET,
            Func::GetFmuState
            | Func::SetFmuState
            | Func::FreeFmuState
            | Func::SerializedFmuStateSize
            | Func::SerializeFmuState
            | Func::DeSerializeFmuState => FREE,
            Func::GetDirectionalDerivative => GET,
            Func::SetRealInputDerivatives => SET,
            Func::GetRealOutputDerivatives => {
                STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR
            }
            Func::DoStep => STEP_COMPLETE,
            Func::CancelStep => STEP_IN_PROGRESS,
            Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => STATUS,
        }
    }

    /// Whether the function may be called in `mode`.
    pub fn allowed_in(self, mode: Mode) -> bool {
        self.mask() & mode.bit() != 0
    }

    /// The modes the function is allowed in, for messages.
    pub fn allowed_modes(self) -> Vec<Mode> {
        [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
            Mode::StepInProgress,
            Mode::StepFailed,
            Mode::StepCanceled,
            Mode::Terminated,
            Mode::Error,
            Mode::Fatal,
        ]
        .into_iter()
        .filter(|m| self.allowed_in(*m))
        .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_follow_the_standard() {
        assert!(Func::DoStep.allowed_in(Mode::StepComplete));
        assert!(!Func::DoStep.allowed_in(Mode::Instantiated));
        assert!(!Func::DoStep.allowed_in(Mode::StepFailed));
        assert!(Func::SetReal.allowed_in(Mode::Instantiated));
        assert!(!Func::SetReal.allowed_in(Mode::Terminated));
        assert!(!Func::GetReal.allowed_in(Mode::Instantiated));
        assert!(Func::GetReal.allowed_in(Mode::Error));
        assert!(Func::Terminate.allowed_in(Mode::StepFailed));
        assert!(!Func::Terminate.allowed_in(Mode::Terminated));
        assert!(Func::SetFmuState.allowed_in(Mode::Error));
        assert!(!Func::Reset.allowed_in(Mode::Fatal));
        assert!(Func::FreeInstance.allowed_in(Mode::Fatal));
        assert!(!Func::CancelStep.allowed_in(Mode::StepComplete));
        assert_eq!(Func::ALL.len(), 34);
        let names: std::collections::HashSet<_> = Func::ALL.iter().map(|f| f.name()).collect();
        assert_eq!(names.len(), 34);
    }
}
