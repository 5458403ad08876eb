//! FMI 3.0, Model Exchange and Co-Simulation: the function table with its allowed-mode
//! masks (the state machines of FMI 3.0.2 §2.3, §3.2 and §4.2), the `modelDescription.xml`
//! writer ([`schema`]) and the C functions ([`abi`], with
//! [`export_fmi3!`](crate::export_fmi3)).
//!
//! The version-neutral [`Mode`](crate::Mode)s stand for FMI 3.0's states: Step Mode is
//! [`Mode::StepComplete`](crate::Mode::StepComplete), and a step that returned `fmi3Discard`
//! leaves the instance in [`Mode::StepFailed`](crate::Mode::StepFailed) (FMI 3.0 has no state
//! of its own for it: the FMU cannot continue from a diverged step, so it allows what Step
//! Mode allows but `fmi3DoStep` and the setters). FMI 3.0 has no Error state either: "if any
//! function returns `fmi3Error`, the FMU enters state Terminated", so every mask that holds
//! Terminated holds [`Mode::Error`](crate::Mode::Error) too. Configuration, Reconfiguration,
//! Clock Activation and Intermediate Update Mode are never entered (no structural parameters,
//! no clocks, no Scheduled Execution, no intermediate update): the functions that only they
//! allow are always an illegal call, and Co-Simulation never enters Event Mode
//! (`eventModeUsed` is refused at instantiation, `hasEventMode = false`).

use crate::mode::mask::*;
use crate::mode::{Function, Interface};

#[allow(unsafe_code)]
pub mod abi;
pub mod schema;

/// The function table: each variant documented with its C name.
macro_rules! functions {
    ($($variant:ident = $name:literal,)*) => {
        /// The 75 functions of `fmi3Functions.h`, in its order.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Func {
            $(
                #[doc = concat!("`", $name, "`.")]
                $variant,
            )*
        }

        impl Func {
            /// Every function, in the order of `fmi3Functions.h`.
            pub const ALL: [Func; 75] = [$(Func::$variant),*];

            fn c_name(self) -> &'static str {
                match self {
                    $(Func::$variant => $name,)*
                }
            }
        }
    };
}

functions! {
    GetVersion = "fmi3GetVersion",
    SetDebugLogging = "fmi3SetDebugLogging",
    InstantiateModelExchange = "fmi3InstantiateModelExchange",
    InstantiateCoSimulation = "fmi3InstantiateCoSimulation",
    InstantiateScheduledExecution = "fmi3InstantiateScheduledExecution",
    FreeInstance = "fmi3FreeInstance",
    EnterInitializationMode = "fmi3EnterInitializationMode",
    ExitInitializationMode = "fmi3ExitInitializationMode",
    EnterEventMode = "fmi3EnterEventMode",
    Terminate = "fmi3Terminate",
    Reset = "fmi3Reset",
    GetFloat32 = "fmi3GetFloat32",
    GetFloat64 = "fmi3GetFloat64",
    GetInt8 = "fmi3GetInt8",
    GetUInt8 = "fmi3GetUInt8",
    GetInt16 = "fmi3GetInt16",
    GetUInt16 = "fmi3GetUInt16",
    GetInt32 = "fmi3GetInt32",
    GetUInt32 = "fmi3GetUInt32",
    GetInt64 = "fmi3GetInt64",
    GetUInt64 = "fmi3GetUInt64",
    GetBoolean = "fmi3GetBoolean",
    GetString = "fmi3GetString",
    GetBinary = "fmi3GetBinary",
    GetClock = "fmi3GetClock",
    SetFloat32 = "fmi3SetFloat32",
    SetFloat64 = "fmi3SetFloat64",
    SetInt8 = "fmi3SetInt8",
    SetUInt8 = "fmi3SetUInt8",
    SetInt16 = "fmi3SetInt16",
    SetUInt16 = "fmi3SetUInt16",
    SetInt32 = "fmi3SetInt32",
    SetUInt32 = "fmi3SetUInt32",
    SetInt64 = "fmi3SetInt64",
    SetUInt64 = "fmi3SetUInt64",
    SetBoolean = "fmi3SetBoolean",
    SetString = "fmi3SetString",
    SetBinary = "fmi3SetBinary",
    SetClock = "fmi3SetClock",
    GetNumberOfVariableDependencies = "fmi3GetNumberOfVariableDependencies",
    GetVariableDependencies = "fmi3GetVariableDependencies",
    GetFmuState = "fmi3GetFMUState",
    SetFmuState = "fmi3SetFMUState",
    FreeFmuState = "fmi3FreeFMUState",
    SerializedFmuStateSize = "fmi3SerializedFMUStateSize",
    SerializeFmuState = "fmi3SerializeFMUState",
    DeserializeFmuState = "fmi3DeserializeFMUState",
    GetDirectionalDerivative = "fmi3GetDirectionalDerivative",
    GetAdjointDerivative = "fmi3GetAdjointDerivative",
    EnterConfigurationMode = "fmi3EnterConfigurationMode",
    ExitConfigurationMode = "fmi3ExitConfigurationMode",
    GetIntervalDecimal = "fmi3GetIntervalDecimal",
    GetIntervalFraction = "fmi3GetIntervalFraction",
    GetShiftDecimal = "fmi3GetShiftDecimal",
    GetShiftFraction = "fmi3GetShiftFraction",
    SetIntervalDecimal = "fmi3SetIntervalDecimal",
    SetIntervalFraction = "fmi3SetIntervalFraction",
    SetShiftDecimal = "fmi3SetShiftDecimal",
    SetShiftFraction = "fmi3SetShiftFraction",
    EvaluateDiscreteStates = "fmi3EvaluateDiscreteStates",
    UpdateDiscreteStates = "fmi3UpdateDiscreteStates",
    EnterContinuousTimeMode = "fmi3EnterContinuousTimeMode",
    CompletedIntegratorStep = "fmi3CompletedIntegratorStep",
    SetTime = "fmi3SetTime",
    SetContinuousStates = "fmi3SetContinuousStates",
    GetContinuousStateDerivatives = "fmi3GetContinuousStateDerivatives",
    GetEventIndicators = "fmi3GetEventIndicators",
    GetContinuousStates = "fmi3GetContinuousStates",
    GetNominalsOfContinuousStates = "fmi3GetNominalsOfContinuousStates",
    GetNumberOfEventIndicators = "fmi3GetNumberOfEventIndicators",
    GetNumberOfContinuousStates = "fmi3GetNumberOfContinuousStates",
    EnterStepMode = "fmi3EnterStepMode",
    GetOutputDerivatives = "fmi3GetOutputDerivatives",
    DoStep = "fmi3DoStep",
    ActivateModelPartition = "fmi3ActivateModelPartition",
}

/// Terminated, which an `fmi3Error` leads to as well (FMI 3.0 has no Error state).
const TERM: u16 = TERMINATED | ERROR;
/// The super state Initialized: after `fmi3ExitInitializationMode`, before `fmi3Terminate`.
const INITIALIZED: u16 = EVENT | CONTINUOUS | STEP_COMPLETE | STEP_FAILED;
/// The super state FMU State Settable: every state from instantiation until Fatal
/// (`fmi3SetDebugLogging`, `fmi3Reset` and the FMU-state functions).
const SETTABLE: u16 = INSTANTIATED | INIT | INITIALIZED | TERM;
/// Where values can be read: start values in Instantiated, everything after (Terminated after
/// an error for diagnostics).
const GET: u16 = INSTANTIATED | INIT | INITIALIZED | TERM;
/// Where float variables can be set (continuous inputs and states in Continuous-Time Mode too;
/// the instance refuses the others there).
const SET_FLOAT: u16 = INSTANTIATED | INIT | EVENT | CONTINUOUS | STEP_COMPLETE;
/// Where the other types (integers, Booleans, strings, binaries) can be set: none of them is
/// continuous, so not in Continuous-Time Mode.
const SET_DISCRETE: u16 = INSTANTIATED | INIT | EVENT | STEP_COMPLETE;
/// Where the model equations can be evaluated (Model Exchange).
const EQUATIONS: u16 = INIT | EVENT | CONTINUOUS | TERM;
/// Where partial derivatives can be asked for.
const DERIVATIVES: u16 = INIT | EVENT | CONTINUOUS | STEP_COMPLETE | TERM;

impl Function for Func {
    fn name(self) -> &'static str {
        self.c_name()
    }

    /// Modes in which the function may be called on an instance. The instantiation functions
    /// and `fmi3GetVersion` take no instance; `fmi3FreeInstance` is accepted in every mode
    /// (even after `fmi3Fatal`, so that the memory can be released). The Model Exchange
    /// functions are illegal on a Co-Simulation instance and the reverse.
    fn mask(self, interface: Interface) -> u16 {
        let me = interface == Interface::ModelExchange;
        let cs = !me;
        let only = |on: bool, m: u16| if on { m } else { 0 };
        match self {
            Func::GetVersion => ANY,
            Func::InstantiateModelExchange
            | Func::InstantiateCoSimulation
            | Func::InstantiateScheduledExecution => 0,
            Func::FreeInstance => ANY,
            Func::SetDebugLogging | Func::Reset => SETTABLE,
            Func::EnterInitializationMode => INSTANTIATED,
            Func::ExitInitializationMode => INIT,
            // Co-Simulation: only with eventModeUsed, which is refused.
            Func::EnterEventMode => only(me, CONTINUOUS),
            Func::Terminate => INITIALIZED,
            Func::GetFloat32
            | Func::GetFloat64
            | Func::GetInt8
            | Func::GetUInt8
            | Func::GetInt16
            | Func::GetUInt16
            | Func::GetInt32
            | Func::GetUInt32
            | Func::GetInt64
            | Func::GetUInt64
            | Func::GetBoolean
            | Func::GetString
            | Func::GetBinary => GET,
            Func::SetFloat32 | Func::SetFloat64 => SET_FLOAT,
            Func::SetInt8
            | Func::SetUInt8
            | Func::SetInt16
            | Func::SetUInt16
            | Func::SetInt32
            | Func::SetUInt32
            | Func::SetInt64
            | Func::SetUInt64
            | Func::SetBoolean
            | Func::SetString
            | Func::SetBinary => SET_DISCRETE,
            // Clocks are active in Event Mode only.
            Func::GetClock | Func::SetClock => EVENT,
            Func::GetNumberOfVariableDependencies | Func::GetVariableDependencies => SETTABLE,
            Func::GetFmuState
            | Func::SetFmuState
            | Func::FreeFmuState
            | Func::SerializedFmuStateSize
            | Func::SerializeFmuState
            | Func::DeserializeFmuState => SETTABLE,
            Func::GetDirectionalDerivative | Func::GetAdjointDerivative => DERIVATIVES,
            // To Configuration Mode from Instantiated, to Reconfiguration Mode from Event Mode
            // (ME) or Step Mode (CS).
            Func::EnterConfigurationMode => {
                INSTANTIATED | only(me, EVENT) | only(cs, STEP_COMPLETE)
            }
            // Only in (Re)Configuration Mode, never entered.
            Func::ExitConfigurationMode => 0,
            Func::GetIntervalDecimal | Func::GetIntervalFraction => INIT | EVENT,
            Func::GetShiftDecimal
            | Func::GetShiftFraction
            | Func::SetIntervalDecimal
            | Func::SetIntervalFraction
            | Func::SetShiftDecimal
            | Func::SetShiftFraction => INIT,
            Func::EvaluateDiscreteStates | Func::UpdateDiscreteStates => EVENT,
            Func::EnterContinuousTimeMode => only(me, EVENT),
            // fmi3SetTime is listed for Continuous-Time Mode only (FMI 2.0 allowed Event Mode
            // too; the Reference FMUs still do).
            Func::CompletedIntegratorStep | Func::SetContinuousStates | Func::SetTime => {
                only(me, CONTINUOUS)
            }
            Func::GetContinuousStateDerivatives
            | Func::GetEventIndicators
            | Func::GetContinuousStates
            | Func::GetNominalsOfContinuousStates => only(me, EQUATIONS),
            Func::GetNumberOfEventIndicators | Func::GetNumberOfContinuousStates => {
                only(me, INSTANTIATED | EVENT)
            }
            // From Event Mode (CS with eventModeUsed only: never).
            Func::EnterStepMode => only(cs, EVENT),
            Func::GetOutputDerivatives => only(cs, STEP_COMPLETE | STEP_FAILED | TERM),
            Func::DoStep => only(cs, STEP_COMPLETE),
            // Clock Activation Mode (Scheduled Execution): never.
            Func::ActivateModelPartition => 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mode::Mode;
    use Interface::{CoSimulation as CS, ModelExchange as ME};
    use Mode::*;

    /// (function, mode, interface, allowed), from the state machines of FMI 3.0.2.
    const CASES: &[(Func, Mode, Interface, bool)] = &[
        // Co-Simulation: Step Mode is StepComplete; a discarded step ends stepping.
        (Func::DoStep, StepComplete, CS, true),
        (Func::DoStep, Instantiated, CS, false),
        (Func::DoStep, InitializationMode, CS, false),
        (Func::DoStep, StepFailed, CS, false),
        (Func::DoStep, ContinuousTimeMode, ME, false),
        (Func::GetFloat64, StepFailed, CS, true),
        (Func::Terminate, StepFailed, CS, true),
        (Func::SetFloat64, StepFailed, CS, false),
        (Func::GetOutputDerivatives, StepComplete, CS, true),
        (Func::GetOutputDerivatives, EventMode, ME, false),
        // No Event Mode in Co-Simulation: neither in nor out.
        (Func::EnterEventMode, StepComplete, CS, false),
        (Func::EnterStepMode, InitializationMode, CS, false),
        (Func::EnterStepMode, EventMode, CS, true),
        (Func::EnterStepMode, EventMode, ME, false),
        // Values: start values are readable in Instantiated (unlike FMI 2.0).
        (Func::GetFloat64, Instantiated, CS, true),
        (Func::GetBoolean, InitializationMode, ME, true),
        (Func::SetFloat64, ContinuousTimeMode, ME, true),
        (Func::SetInt32, ContinuousTimeMode, ME, false),
        (Func::SetBoolean, Terminated, CS, false),
        (Func::SetInt64, StepComplete, CS, true),
        (Func::GetClock, StepComplete, CS, false),
        (Func::GetClock, EventMode, ME, true),
        // An error leaves the FMU in Terminated: diagnostics, states, reset and free only.
        (Func::GetFloat64, Error, CS, true),
        (Func::GetFmuState, Error, CS, true),
        (Func::SetFmuState, Error, ME, true),
        (Func::Reset, Error, CS, true),
        (Func::FreeInstance, Error, CS, true),
        (Func::Terminate, Error, CS, false),
        (Func::Terminate, Terminated, CS, false),
        (Func::DoStep, Error, CS, false),
        (Func::SetDebugLogging, Terminated, ME, true),
        // Model Exchange.
        (Func::ExitInitializationMode, InitializationMode, ME, true),
        (Func::EnterEventMode, ContinuousTimeMode, ME, true),
        (Func::EnterEventMode, EventMode, ME, false),
        (Func::UpdateDiscreteStates, EventMode, ME, true),
        (Func::UpdateDiscreteStates, ContinuousTimeMode, ME, false),
        (Func::EnterContinuousTimeMode, EventMode, ME, true),
        (Func::EnterContinuousTimeMode, EventMode, CS, false),
        (Func::CompletedIntegratorStep, ContinuousTimeMode, ME, true),
        (Func::CompletedIntegratorStep, EventMode, ME, false),
        (Func::SetContinuousStates, EventMode, ME, false),
        (Func::SetTime, ContinuousTimeMode, ME, true),
        (Func::SetTime, EventMode, ME, false),
        (Func::GetContinuousStateDerivatives, Terminated, ME, true),
        (Func::GetContinuousStateDerivatives, StepComplete, CS, false),
        (Func::GetNominalsOfContinuousStates, EventMode, ME, true),
        (Func::GetNumberOfContinuousStates, Instantiated, ME, true),
        (Func::GetNumberOfContinuousStates, Instantiated, CS, false),
        (Func::EnterConfigurationMode, Instantiated, CS, true),
        (Func::EnterConfigurationMode, StepComplete, ME, false),
    ];

    #[test]
    fn masks_follow_the_standard() {
        for &(f, mode, interface, allowed) in CASES {
            assert_eq!(
                f.allowed_in(mode, interface),
                allowed,
                "{f:?} in {mode:?} ({interface:?})"
            );
        }
        for f in Func::ALL {
            for i in [CS, ME] {
                // After Fatal only free (and the version, which takes no instance).
                let free = matches!(f, Func::FreeInstance | Func::GetVersion);
                assert_eq!(f.allowed_in(Fatal, i), free, "{f:?}");
                // Modes never entered by FMI 3.0 instances.
                assert!(!f.allowed_in(StepInProgress, i) || free, "{f:?}");
            }
        }
        // The functions of modes never entered, and those without an instance.
        for f in [
            Func::ExitConfigurationMode,
            Func::ActivateModelPartition,
            Func::InstantiateCoSimulation,
            Func::InstantiateModelExchange,
            Func::InstantiateScheduledExecution,
        ] {
            assert_eq!(f.mask(CS) | f.mask(ME), 0, "{f:?}");
        }
        let names: std::collections::HashSet<_> = Func::ALL.iter().map(|f| f.name()).collect();
        assert_eq!(names.len(), Func::ALL.len());
        assert!(names.iter().all(|n| n.starts_with("fmi3")));
    }
}
