//! The version-neutral vocabulary of an instance's life: the status codes (the same numbers
//! in FMI 2.0 and 3.0), the interface an instance was made for, its modes, and what a
//! version's function table must say about each of its functions ([`Function`]). The
//! per-version tables with their allowed-mode masks are [`crate::fmi2::Func`] and
//! [`crate::fmi3::Func`].

use serde::{Deserialize, Serialize};

/// Return status of an FMI function: `fmi2Status` and `fmi3Status` have the same values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// `fmi2OK` / `fmi3OK`.
    Ok = 0,
    /// `fmi2Warning` / `fmi3Warning`.
    Warning = 1,
    /// `fmi2Discard` / `fmi3Discard`.
    Discard = 2,
    /// `fmi2Error` / `fmi3Error`.
    Error = 3,
    /// `fmi2Fatal` / `fmi3Fatal`.
    Fatal = 4,
    /// `fmi2Pending` (FMI 2.0 only; never returned: the FMU steps synchronously).
    Pending = 5,
}

impl Status {
    /// The FMI 2.0 C name.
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

/// The interface an instance was instantiated for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    /// Model Exchange: the host integrates the continuous states.
    ModelExchange,
    /// Co-Simulation: the FMU integrates itself between communication points.
    CoSimulation,
}

/// Mode (state) of an instance, for every version and interface. (The order is that of
/// serialized FMU states: new modes are appended.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// After instantiation or reset.
    Instantiated,
    /// Between entering and exiting initialization mode.
    InitializationMode,
    /// Co-Simulation: ready for a step (FMI 2.0 stepComplete, FMI 3.0 Step Mode).
    StepComplete,
    /// A step is running asynchronously (never: steps are synchronous).
    StepInProgress,
    /// Co-Simulation: a step returned Discard (the simulation diverged; FMI 3.0 calls it
    /// Step Discarded).
    StepFailed,
    /// A step was cancelled (never).
    StepCanceled,
    /// After terminate.
    Terminated,
    /// A function returned Error: only diagnostics, setting an FMU state, reset and free
    /// are allowed.
    Error,
    /// A function returned Fatal (an internal error): only free.
    Fatal,
    /// Model Exchange: Event Mode (discrete states are updated).
    EventMode,
    /// Model Exchange: Continuous-Time Mode (the host integrates).
    ContinuousTimeMode,
}

impl Mode {
    /// Every mode, in declaration order.
    pub const ALL: [Mode; 11] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepComplete,
        Mode::StepInProgress,
        Mode::StepFailed,
        Mode::StepCanceled,
        Mode::Terminated,
        Mode::Error,
        Mode::Fatal,
        Mode::EventMode,
        Mode::ContinuousTimeMode,
    ];

    /// The mode's bit in an allowed-mode mask.
    pub const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// Whether the instance has been initialized and not terminated (it runs).
    pub fn running(self) -> bool {
        matches!(
            self,
            Mode::StepComplete | Mode::StepFailed | Mode::EventMode | Mode::ContinuousTimeMode
        )
    }
}

/// Allowed-mode masks, combined with `|` in the version tables.
pub mod mask {
    use super::Mode;
    /// [`Mode::Instantiated`].
    pub const INSTANTIATED: u16 = Mode::Instantiated.bit();
    /// [`Mode::InitializationMode`].
    pub const INIT: u16 = Mode::InitializationMode.bit();
    /// [`Mode::StepComplete`].
    pub const STEP_COMPLETE: u16 = Mode::StepComplete.bit();
    /// [`Mode::StepInProgress`].
    pub const STEP_IN_PROGRESS: u16 = Mode::StepInProgress.bit();
    /// [`Mode::StepFailed`].
    pub const STEP_FAILED: u16 = Mode::StepFailed.bit();
    /// [`Mode::StepCanceled`].
    pub const STEP_CANCELED: u16 = Mode::StepCanceled.bit();
    /// [`Mode::Terminated`].
    pub const TERMINATED: u16 = Mode::Terminated.bit();
    /// [`Mode::Error`].
    pub const ERROR: u16 = Mode::Error.bit();
    /// [`Mode::Fatal`].
    pub const FATAL: u16 = Mode::Fatal.bit();
    /// [`Mode::EventMode`].
    pub const EVENT: u16 = Mode::EventMode.bit();
    /// [`Mode::ContinuousTimeMode`].
    pub const CONTINUOUS: u16 = Mode::ContinuousTimeMode.bit();
    /// Every mode.
    pub const ANY: u16 = !0;
}

/// One function of a version's C API, as the guard needs it: its C name and the modes it
/// may be called in for an instance of the given interface.
pub trait Function: Copy + std::fmt::Debug + 'static {
    /// The exported C symbol (`fmi2DoStep`, `fmi3DoStep`).
    fn name(self) -> &'static str;
    /// The allowed-mode mask (see [`mask`]) for an instance of `interface`.
    fn mask(self, interface: Interface) -> u16;
    /// Whether the function may be called in `mode`.
    fn allowed_in(self, mode: Mode, interface: Interface) -> bool {
        self.mask(interface) & mode.bit() != 0
    }
    /// The modes the function is allowed in, for messages.
    fn allowed_modes(self, interface: Interface) -> Vec<Mode> {
        Mode::ALL
            .into_iter()
            .filter(|m| self.allowed_in(*m, interface))
            .collect()
    }
}
