//! FMI 2.0, Model Exchange and Co-Simulation: the function table with its allowed-mode
//! masks (FMI 2.0.4 §3.2.3 and §4.2.4), the `modelDescription.xml` writer ([`schema`]) and
//! the C functions ([`abi`], with [`export_fmi2!`](crate::export_fmi2)).

use crate::mode::mask::*;
use crate::mode::{Function, Interface};

#[allow(unsafe_code)]
pub mod abi;
pub mod schema;

/// The 25 common, 10 Model Exchange and 9 Co-Simulation functions of FMI 2.0, in the order
/// of `fmi2Functions.h`.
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
    /// `fmi2EnterEventMode` (Model Exchange).
    EnterEventMode,
    /// `fmi2NewDiscreteStates` (Model Exchange).
    NewDiscreteStates,
    /// `fmi2EnterContinuousTimeMode` (Model Exchange).
    EnterContinuousTimeMode,
    /// `fmi2CompletedIntegratorStep` (Model Exchange).
    CompletedIntegratorStep,
    /// `fmi2SetTime` (Model Exchange).
    SetTime,
    /// `fmi2SetContinuousStates` (Model Exchange).
    SetContinuousStates,
    /// `fmi2GetDerivatives` (Model Exchange).
    GetDerivatives,
    /// `fmi2GetEventIndicators` (Model Exchange).
    GetEventIndicators,
    /// `fmi2GetContinuousStates` (Model Exchange).
    GetContinuousStates,
    /// `fmi2GetNominalsOfContinuousStates` (Model Exchange).
    GetNominalsOfContinuousStates,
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

/// A live instance of either interface (what free, reset and the FMU states accept).
const FREE: u16 = INSTANTIATED
    | INIT
    | STEP_COMPLETE
    | STEP_FAILED
    | STEP_CANCELED
    | TERMINATED
    | ERROR
    | EVENT
    | CONTINUOUS;
const ANY_INSTANCE: u16 = FREE | STEP_IN_PROGRESS;
/// Where values can be read (the Error mode for diagnostics).
const GET: u16 =
    INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR | EVENT | CONTINUOUS;
/// Where Real inputs and parameters can be set (continuous inputs in Continuous-Time Mode too).
const SET_REAL: u16 = INSTANTIATED | INIT | STEP_COMPLETE | EVENT | CONTINUOUS;
/// Where discrete (Integer, Boolean, String) values can be set.
const SET_DISCRETE: u16 = INSTANTIATED | INIT | STEP_COMPLETE | EVENT;
const STATUS: u16 = STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED;
/// Where the model equations can be evaluated (Model Exchange).
const EQUATIONS: u16 = INIT | EVENT | CONTINUOUS | TERMINATED | ERROR;

impl Func {
    /// Every function, in the order of the FMI 2.0 headers.
    pub const ALL: [Func; 44] = [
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
        Func::EnterEventMode,
        Func::NewDiscreteStates,
        Func::EnterContinuousTimeMode,
        Func::CompletedIntegratorStep,
        Func::SetTime,
        Func::SetContinuousStates,
        Func::GetDerivatives,
        Func::GetEventIndicators,
        Func::GetContinuousStates,
        Func::GetNominalsOfContinuousStates,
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
}

impl Function for Func {
    fn name(self) -> &'static str {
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
            Func::EnterEventMode => "fmi2EnterEventMode",
            Func::NewDiscreteStates => "fmi2NewDiscreteStates",
            Func::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Func::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Func::SetTime => "fmi2SetTime",
            Func::SetContinuousStates => "fmi2SetContinuousStates",
            Func::GetDerivatives => "fmi2GetDerivatives",
            Func::GetEventIndicators => "fmi2GetEventIndicators",
            Func::GetContinuousStates => "fmi2GetContinuousStates",
            Func::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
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
    /// The Co-Simulation functions are illegal on a Model Exchange instance and the reverse.
    fn mask(self, interface: Interface) -> u16 {
        let me = interface == Interface::ModelExchange;
        let cs = !me;
        let only = |on: bool, m: u16| if on { m } else { 0 };
        match self {
            Func::GetTypesPlatform | Func::GetVersion => ANY_INSTANCE | FATAL,
            Func::Instantiate => 0,
            Func::FreeInstance => ANY_INSTANCE | FATAL,
            Func::SetDebugLogging => ANY_INSTANCE,
            Func::SetupExperiment | Func::EnterInitializationMode => INSTANTIATED,
            Func::ExitInitializationMode => INIT,
            Func::Terminate => STEP_COMPLETE | STEP_FAILED | EVENT | CONTINUOUS,
            Func::Reset => FREE,
            Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => GET,
            Func::SetReal => SET_REAL,
            Func::SetInteger | Func::SetBoolean | Func::SetString => SET_DISCRETE,
            Func::GetFmuState
            | Func::SetFmuState
            | Func::FreeFmuState
            | Func::SerializedFmuStateSize
            | Func::SerializeFmuState
            | Func::DeSerializeFmuState => FREE,
            Func::GetDirectionalDerivative => GET,
            Func::EnterEventMode => only(me, EVENT | CONTINUOUS),
            Func::NewDiscreteStates | Func::EnterContinuousTimeMode => only(me, EVENT),
            Func::CompletedIntegratorStep | Func::SetContinuousStates => only(me, CONTINUOUS),
            Func::SetTime => only(me, EVENT | CONTINUOUS),
            Func::GetDerivatives | Func::GetEventIndicators | Func::GetContinuousStates => {
                only(me, EQUATIONS)
            }
            Func::GetNominalsOfContinuousStates => only(me, EQUATIONS | INSTANTIATED),
            Func::SetRealInputDerivatives => only(cs, INSTANTIATED | INIT | STEP_COMPLETE),
            Func::GetRealOutputDerivatives => only(
                cs,
                STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR,
            ),
            Func::DoStep => only(cs, STEP_COMPLETE),
            Func::CancelStep => only(cs, STEP_IN_PROGRESS),
            Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => only(cs, STATUS),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mode::Mode;

    #[test]
    fn masks_follow_the_standard() {
        let cs = Interface::CoSimulation;
        let me = Interface::ModelExchange;
        assert!(Func::DoStep.allowed_in(Mode::StepComplete, cs));
        assert!(!Func::DoStep.allowed_in(Mode::Instantiated, cs));
        assert!(!Func::DoStep.allowed_in(Mode::StepFailed, cs));
        assert!(!Func::DoStep.allowed_in(Mode::StepComplete, me));
        assert!(Func::SetReal.allowed_in(Mode::Instantiated, cs));
        assert!(!Func::SetReal.allowed_in(Mode::Terminated, cs));
        assert!(Func::SetReal.allowed_in(Mode::ContinuousTimeMode, me));
        assert!(!Func::SetInteger.allowed_in(Mode::ContinuousTimeMode, me));
        assert!(!Func::GetReal.allowed_in(Mode::Instantiated, cs));
        assert!(Func::GetReal.allowed_in(Mode::Error, cs));
        assert!(Func::Terminate.allowed_in(Mode::StepFailed, cs));
        assert!(Func::Terminate.allowed_in(Mode::ContinuousTimeMode, me));
        assert!(!Func::Terminate.allowed_in(Mode::Terminated, cs));
        assert!(Func::SetFmuState.allowed_in(Mode::Error, cs));
        assert!(!Func::Reset.allowed_in(Mode::Fatal, cs));
        assert!(Func::FreeInstance.allowed_in(Mode::Fatal, me));
        assert!(!Func::CancelStep.allowed_in(Mode::StepComplete, cs));
        assert!(Func::NewDiscreteStates.allowed_in(Mode::EventMode, me));
        assert!(!Func::NewDiscreteStates.allowed_in(Mode::ContinuousTimeMode, me));
        assert!(!Func::NewDiscreteStates.allowed_in(Mode::EventMode, cs));
        assert!(Func::SetContinuousStates.allowed_in(Mode::ContinuousTimeMode, me));
        assert!(!Func::SetContinuousStates.allowed_in(Mode::EventMode, me));
        assert!(!Func::GetDerivatives.allowed_in(Mode::StepComplete, cs));
        let names: std::collections::HashSet<_> = Func::ALL.iter().map(|f| f.name()).collect();
        assert_eq!(names.len(), Func::ALL.len());
    }
}
