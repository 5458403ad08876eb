//! The Model Exchange functions of FMI 3.0 (and `fmi3UpdateDiscreteStates`, which Event Mode
//! of either interface has): events, time and continuous states, the model equations. Each
//! checks its pointer arguments and goes through the guard; the glue's [`Instance`] checks the
//! lengths and values and calls the model.

use super::*;

/// `fmi3UpdateDiscreteStates`: one event iteration; the answers go into the six outputs
/// (`nextEventTime` in s, 0 when none is defined).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; the outputs are null or writable.
pub unsafe fn fmi3UpdateDiscreteStates<M: FmuModel>(
    c: Fmi3Instance,
    discreteStatesNeedUpdate: *mut Fmi3Boolean,
    terminateSimulation: *mut Fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut Fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut Fmi3Boolean,
    nextEventTimeDefined: *mut Fmi3Boolean,
    nextEventTime: *mut Fmi3Float64,
) -> Fmi3Status {
    with_instance::<M>(c, Func::UpdateDiscreteStates, String::new, |inst| {
        non_null(&[
            (
                "discreteStatesNeedUpdate",
                discreteStatesNeedUpdate.is_null(),
            ),
            ("terminateSimulation", terminateSimulation.is_null()),
            (
                "nominalsOfContinuousStatesChanged",
                nominalsOfContinuousStatesChanged.is_null(),
            ),
            (
                "valuesOfContinuousStatesChanged",
                valuesOfContinuousStatesChanged.is_null(),
            ),
            ("nextEventTimeDefined", nextEventTimeDefined.is_null()),
            ("nextEventTime", nextEventTime.is_null()),
        ])?;
        let u = inst.update_discrete_states()?;
        // SAFETY: all six are non-null, and the host passes writable values.
        unsafe {
            discreteStatesNeedUpdate.write(u.discrete_states_need_update);
            terminateSimulation.write(u.terminate_simulation);
            nominalsOfContinuousStatesChanged.write(u.nominals_changed);
            valuesOfContinuousStatesChanged.write(u.values_changed);
            nextEventTimeDefined.write(u.next_event_time_s.is_some());
            nextEventTime.write(u.next_event_time_s.unwrap_or(0.0));
        }
        Ok(Status::Ok)
    })
}

/// `fmi3EnterContinuousTimeMode`.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3EnterContinuousTimeMode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(c, Func::EnterContinuousTimeMode, String::new, |i| {
        i.enter_continuous_time_mode()
    })
}

/// `fmi3CompletedIntegratorStep`.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `enterEventMode` and `terminateSimulation` are null or
/// writable.
pub unsafe fn fmi3CompletedIntegratorStep<M: FmuModel>(
    c: Fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: Fmi3Boolean,
    enterEventMode: *mut Fmi3Boolean,
    terminateSimulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::CompletedIntegratorStep,
        || format!("noSetFMUStatePriorToCurrentPoint={noSetFMUStatePriorToCurrentPoint}"),
        |inst| {
            non_null(&[
                ("enterEventMode", enterEventMode.is_null()),
                ("terminateSimulation", terminateSimulation.is_null()),
            ])?;
            let (event, terminate) = inst.completed_integrator_step()?;
            // SAFETY: both non-null, and the host passes writable values.
            unsafe {
                enterEventMode.write(event);
                terminateSimulation.write(terminate);
            }
            Ok(Status::Ok)
        },
    )
}

/// `fmi3SetTime` (s).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3SetTime<M: FmuModel>(c: Fmi3Instance, time: Fmi3Float64) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SetTime,
        || format!("time={time}"),
        |i| i.set_time(time),
    )
}

/// `fmi3SetContinuousStates`.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `continuousStates` holds `nContinuousStates` values
/// (or is null when it is 0).
pub unsafe fn fmi3SetContinuousStates<M: FmuModel>(
    c: Fmi3Instance,
    continuousStates: *const Fmi3Float64,
    nContinuousStates: usize,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SetContinuousStates,
        || format!("continuousStates={continuousStates:p}, nContinuousStates={nContinuousStates}"),
        |inst| {
            // SAFETY: the caller passes nContinuousStates values.
            let x = unsafe { slice(continuousStates, nContinuousStates, "continuousStates[]") }?;
            inst.set_continuous_states(x)
        },
    )
}

abi_common::vector_getters! { Fmi3Instance, Fmi3Status, "fmi3Instantiate*";
    /// `fmi3GetContinuousStateDerivatives`: the state derivatives at the time and states set.
    fmi3GetContinuousStateDerivatives, Func::GetContinuousStateDerivatives, "derivatives[]",
    nContinuousStates, get_derivatives;
    /// `fmi3GetEventIndicators`.
    fmi3GetEventIndicators, Func::GetEventIndicators, "eventIndicators[]", nEventIndicators,
    get_event_indicators;
    /// `fmi3GetContinuousStates`.
    fmi3GetContinuousStates, Func::GetContinuousStates, "continuousStates[]", nContinuousStates,
    get_continuous_states;
    /// `fmi3GetNominalsOfContinuousStates`.
    fmi3GetNominalsOfContinuousStates, Func::GetNominalsOfContinuousStates, "nominals[]",
    nContinuousStates, get_nominals;
}

/// `fmi3GetNumberOfEventIndicators`: the number of `<EventIndicator>` elements.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `nEventIndicators` is null or writable.
pub unsafe fn fmi3GetNumberOfEventIndicators<M: FmuModel>(
    c: Fmi3Instance,
    nEventIndicators: *mut usize,
) -> Fmi3Status {
    with_instance::<M>(c, Func::GetNumberOfEventIndicators, String::new, |_| {
        let n = M::event_indicators().len();
        // SAFETY: the host passes null or a writable size_t.
        unsafe { put(nEventIndicators, n, "nEventIndicators") }?;
        Ok(Status::Ok)
    })
}

/// `fmi3GetNumberOfContinuousStates`: the number of `<ContinuousStateDerivative>` elements.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `nContinuousStates` is null or writable.
pub unsafe fn fmi3GetNumberOfContinuousStates<M: FmuModel>(
    c: Fmi3Instance,
    nContinuousStates: *mut usize,
) -> Fmi3Status {
    with_instance::<M>(c, Func::GetNumberOfContinuousStates, String::new, |_| {
        let n = M::continuous_states().len();
        // SAFETY: the host passes null or a writable size_t.
        unsafe { put(nContinuousStates, n, "nContinuousStates") }?;
        Ok(Status::Ok)
    })
}
