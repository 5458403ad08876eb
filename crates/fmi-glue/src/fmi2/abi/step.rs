//! Co-Simulation stepping and status, and the functions this glue does not support
//! (capability flags false: `fmi2Error` with a message).

use super::*;

// -------------------------------------------------------------------------------------------
// Not supported (capability flags false): fmi2Error with a message.

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative = false).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: Fmi2Component,
    vUnknown_ref: *const Fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const Fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const Fmi2Real,
    dvUnknown: *mut Fmi2Real,
) -> Fmi2Status {
    let _ = (vUnknown_ref, vKnown_ref, dvKnown, dvUnknown);
    with_instance::<M>(
        c,
        Func::GetDirectionalDerivative,
        || format!("nUnknown={nUnknown}, nKnown={nKnown}"),
        |_| {
            Err(Error::NotSupported {
                capability: "providesDirectionalDerivative = false",
            })
        },
    )
}

/// `fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs = false).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    let _ = (order, value);
    with_instance::<M>(
        c,
        Func::SetRealInputDerivatives,
        || vrs_text(vr, nvr),
        |_| {
            Err(Error::NotSupported {
                capability: "canInterpolateInputs = false (inputs are held over each step)",
            })
        },
    )
}

/// `fmi2GetRealOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    let _ = (order, value);
    with_instance::<M>(
        c,
        Func::GetRealOutputDerivatives,
        || vrs_text(vr, nvr),
        |_| {
            Err(Error::NotSupported {
                capability: "maxOutputDerivativeOrder = 0",
            })
        },
    )
}

/// `fmi2CancelStep`: only legal while a step is in progress, which never happens
/// (`fmi2DoStep` is synchronous), so it is always an illegal call.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2CancelStep<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::CancelStep, String::new, |_| {
        Err(Error::NoStepToCancel)
    })
}

// -------------------------------------------------------------------------------------------
// Co-Simulation: stepping and status.

/// `fmi2DoStep`: simulate from `currentCommunicationPoint` (± 1e-9·max(1, |t|)) to
/// `currentCommunicationPoint + communicationStepSize`. A divergence is `fmi2Discard`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: Fmi2Component,
    currentCommunicationPoint: Fmi2Real,
    communicationStepSize: Fmi2Real,
    noSetFMUStatePriorToCurrentPoint: Fmi2Boolean,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::DoStep,
        || {
            format!(
                "currentCommunicationPoint={currentCommunicationPoint}, \
                 communicationStepSize={communicationStepSize}, \
                 noSetFMUStatePriorToCurrentPoint={noSetFMUStatePriorToCurrentPoint}"
            )
        },
        |inst| inst.do_step(currentCommunicationPoint, communicationStepSize),
    )
}

fn kind_name(s: c_int) -> String {
    match s {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus".into(),
        FMI2_PENDING_STATUS => "fmi2PendingStatus".into(),
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime".into(),
        FMI2_TERMINATED => "fmi2Terminated".into(),
        other => format!("fmi2StatusKind {other}"),
    }
}

/// A status kind this function cannot deliver: `fmi2Discard` with an explanation.
fn no_status<M: FmuModel>(inst: &Instance<M>, func: Func, s: c_int) -> Result<Status, Error> {
    inst.report(
        Status::Discard,
        Category::StatusWarning,
        &format!(
            "{}: {} is not available (the FMU steps synchronously; fmi2GetRealStatus gives \
             fmi2LastSuccessfulTime, fmi2GetBooleanStatus gives fmi2Terminated)",
            func.name(),
            kind_name(s)
        ),
    );
    Ok(Status::Discard)
}

macro_rules! status_fn {
    ($(#[$doc:meta])* $name:ident, $func:expr, $t:ty, |$inst:ident, $s:ident| $get:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi2Instantiate`; `value` is null or writable.
        pub unsafe fn $name<M: FmuModel>(c: Fmi2Component, s: c_int, value: *mut $t) -> Fmi2Status {
            with_instance::<M>(c, $func, || kind_name(s), |$inst| {
                if value.is_null() {
                    return Err(Error::NullArgument { argument: "value" });
                }
                let $s = s;
                let got: Option<$t> = $get;
                match got {
                    Some(v) => {
                        // SAFETY: non-null, and the host passes a writable value.
                        unsafe { *value = v };
                        Ok(Status::Ok)
                    }
                    None => no_status($inst, $func, s),
                }
            })
        }
    };
}

status_fn!(
    /// `fmi2GetStatus`: nothing to report (no asynchronous steps): `fmi2Discard`.
    fmi2GetStatus, Func::GetStatus, Fmi2Status, |inst, s| { let _ = (&inst, s); None }
);
status_fn!(
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    fmi2GetRealStatus, Func::GetRealStatus, Fmi2Real,
    |inst, s| (s == FMI2_LAST_SUCCESSFUL_TIME).then(|| inst.last_successful_time())
);
status_fn!(
    /// `fmi2GetIntegerStatus`: no integer status kinds: `fmi2Discard`.
    fmi2GetIntegerStatus, Func::GetIntegerStatus, Fmi2Integer, |inst, s| { let _ = (&inst, s); None }
);
status_fn!(
    /// `fmi2GetBooleanStatus`: `fmi2Terminated` (true once the simulation diverged).
    fmi2GetBooleanStatus, Func::GetBooleanStatus, Fmi2Boolean,
    |inst, s| (s == FMI2_TERMINATED).then(|| Fmi2Boolean::from(inst.terminated()))
);
status_fn!(
    /// `fmi2GetStringStatus`: no string status (`fmi2PendingStatus` needs asynchronous
    /// steps): `fmi2Discard`.
    fmi2GetStringStatus, Func::GetStringStatus, Fmi2String, |inst, s| { let _ = (&inst, s); None }
);
