//! The 10 Model Exchange functions of FMI 2.0: events, time and continuous states, the
//! model equations. Each checks its array arguments and goes through the guard; the glue's
//! [`Instance`] checks the lengths and values and calls the model.

use super::*;

/// `fmi2EventInfo` (FMI 2.0.4 §3.2.2).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct Fmi2EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub new_discrete_states_needed: Fmi2Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: Fmi2Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_of_continuous_states_changed: Fmi2Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub values_of_continuous_states_changed: Fmi2Boolean,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: Fmi2Boolean,
    /// `nextEventTime` (s).
    pub next_event_time: Fmi2Real,
}

/// `fmi2EnterEventMode`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2EnterEventMode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::EnterEventMode, String::new, |i| {
        i.enter_event_mode()
    })
}

/// `fmi2NewDiscreteStates`: one event iteration; the answer goes into `*eventInfo`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `eventInfo` is null or writable.
pub unsafe fn fmi2NewDiscreteStates<M: FmuModel>(
    c: Fmi2Component,
    eventInfo: *mut Fmi2EventInfo,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::NewDiscreteStates,
        || format!("eventInfo={eventInfo:p}"),
        |inst| {
            if eventInfo.is_null() {
                return Err(Error::NullArgument {
                    argument: "eventInfo",
                });
            }
            let u = inst.update_discrete_states()?;
            let b = |x: bool| Fmi2Boolean::from(x);
            let info = Fmi2EventInfo {
                new_discrete_states_needed: b(u.discrete_states_need_update),
                terminate_simulation: b(u.terminate_simulation),
                nominals_of_continuous_states_changed: b(u.nominals_changed),
                values_of_continuous_states_changed: b(u.values_changed),
                next_event_time_defined: b(u.next_event_time_s.is_some()),
                next_event_time: u.next_event_time_s.unwrap_or(0.0),
            };
            // SAFETY: non-null, and the host passes a writable fmi2EventInfo.
            unsafe { *eventInfo = info };
            Ok(Status::Ok)
        },
    )
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2EnterContinuousTimeMode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::EnterContinuousTimeMode, String::new, |i| {
        i.enter_continuous_time_mode()
    })
}

/// `fmi2CompletedIntegratorStep`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `enterEventMode` and `terminateSimulation` are null or
/// writable.
pub unsafe fn fmi2CompletedIntegratorStep<M: FmuModel>(
    c: Fmi2Component,
    noSetFMUStatePriorToCurrentPoint: Fmi2Boolean,
    enterEventMode: *mut Fmi2Boolean,
    terminateSimulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::CompletedIntegratorStep,
        || format!("noSetFMUStatePriorToCurrentPoint={noSetFMUStatePriorToCurrentPoint}"),
        |inst| {
            if enterEventMode.is_null() {
                return Err(Error::NullArgument {
                    argument: "enterEventMode",
                });
            }
            if terminateSimulation.is_null() {
                return Err(Error::NullArgument {
                    argument: "terminateSimulation",
                });
            }
            let (event, terminate) = inst.completed_integrator_step()?;
            // SAFETY: both non-null, and the host passes writable fmi2Booleans.
            unsafe {
                *enterEventMode = Fmi2Boolean::from(event);
                *terminateSimulation = Fmi2Boolean::from(terminate);
            }
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SetTime`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2SetTime<M: FmuModel>(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetTime,
        || format!("time={time}"),
        |i| i.set_time(time),
    )
}

/// `fmi2SetContinuousStates`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `x` holds `nx` values (or is null when `nx` is 0).
pub unsafe fn fmi2SetContinuousStates<M: FmuModel>(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetContinuousStates,
        || format!("x={x:p}, nx={nx}"),
        |inst| {
            // SAFETY: the caller passes nx values.
            let x = unsafe { slice(x, nx, "x[]") }?;
            inst.set_continuous_states(x)
        },
    )
}

abi_common::vector_getters! { Fmi2Component, Fmi2Status, "fmi2Instantiate";
    /// `fmi2GetDerivatives`: the state derivatives at the time and states set.
    fmi2GetDerivatives, Func::GetDerivatives, "derivatives[]", nx, get_derivatives;
    /// `fmi2GetEventIndicators`.
    fmi2GetEventIndicators, Func::GetEventIndicators, "eventIndicators[]", ni,
    get_event_indicators;
    /// `fmi2GetContinuousStates`.
    fmi2GetContinuousStates, Func::GetContinuousStates, "x[]", nx, get_continuous_states;
    /// `fmi2GetNominalsOfContinuousStates`.
    fmi2GetNominalsOfContinuousStates, Func::GetNominalsOfContinuousStates, "x_nominal[]", nx,
    get_nominals;
}
