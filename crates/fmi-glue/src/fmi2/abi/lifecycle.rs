//! Platform and version, creation and destruction, initialization, termination, reset,
//! debug logging.

use super::*;
use std::panic::{catch_unwind, AssertUnwindSafe};

// -------------------------------------------------------------------------------------------
// Inquire platform and version number of the header files.

/// `fmi2GetTypesPlatform`: "default".
pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `categories` holds `nCategories` C strings (or is null
/// when `nCategories` is 0).
pub unsafe fn fmi2SetDebugLogging<M: FmuModel>(
    c: Fmi2Component,
    loggingOn: Fmi2Boolean,
    nCategories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetDebugLogging,
        || format!("loggingOn={loggingOn}, nCategories={nCategories}"),
        // SAFETY: the caller passes nCategories strings.
        |inst| unsafe {
            abi_common::set_debug_logging(inst, loggingOn != 0, nCategories, categories)
        },
    )
}

// -------------------------------------------------------------------------------------------
// Creation and destruction.

/// `fmi2Instantiate`: a Co-Simulation or (when the model offers it) Model Exchange
/// instance, or null (with a logged reason) for a null or empty instance name, another
/// `fmi2Type`, a wrong GUID or null callbacks.
///
/// # Safety
/// The strings are null or NUL-terminated; `functions` is null or points to an
/// `fmi2CallbackFunctions` (its logger, if any, stays callable while the instance lives).
pub unsafe fn fmi2Instantiate<M: FmuModel>(
    instanceName: Fmi2String,
    fmuType: c_int,
    fmuGUID: Fmi2String,
    fmuResourceLocation: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    visible: Fmi2Boolean,
    loggingOn: Fmi2Boolean,
) -> Fmi2Component {
    let _ = (fmuResourceLocation, visible);
    let run = || -> Fmi2Component {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, and the host passes a valid fmi2CallbackFunctions.
        let f = unsafe { *functions };
        // SAFETY: the host passes NUL-terminated strings or null.
        let name = unsafe { text(instanceName) }.unwrap_or_default();
        let log = sink(f.logger, f.component_environment, &name);
        let checks = || {
            let interface = match fmuType {
                FMI2_CO_SIMULATION => Interface::CoSimulation,
                FMI2_MODEL_EXCHANGE if M::info().model_exchange => Interface::ModelExchange,
                FMI2_MODEL_EXCHANGE => {
                    return Err("fmuType = fmi2ModelExchange, but this FMU implements \
                                Co-Simulation only"
                        .into())
                }
                other => return Err(format!("fmuType = {other} is not an fmi2Type")),
            };
            // SAFETY: as above.
            let guid = unsafe { text(fmuGUID) };
            if let Some(g) = &guid {
                M::select_variant(g)?;
            }
            abi_common::check_token(guid, M::description().guid(), "GUID", "guid")?;
            Ok(interface)
        };
        let trace = || {
            let ty = match fmuType {
                FMI2_MODEL_EXCHANGE => "fmi2ModelExchange",
                _ => "fmi2CoSimulation",
            };
            format!("fmi2Instantiate(instanceName={name}, fmuType={ty}, loggingOn={loggingOn})")
        };
        abi_common::new_instance::<M>(
            FMI2,
            Func::Instantiate,
            &name,
            log,
            loggingOn != 0,
            checks,
            trace,
        )
    };
    catch_unwind(AssertUnwindSafe(run)).unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still owns. Null is ignored.
///
/// # Safety
/// `c` is null or comes from `fmi2Instantiate` and is not used afterwards.
pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: Fmi2Component) {
    // SAFETY: the caller's contract is that of `free_instance`.
    unsafe { abi_common::free_instance::<M>(c, FMI2, Func::FreeInstance) }
}

// -------------------------------------------------------------------------------------------
// Initialization, termination, reset.

/// `fmi2SetupExperiment` (the tolerance goes to the model).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2SetupExperiment<M: FmuModel>(
    c: Fmi2Component,
    toleranceDefined: Fmi2Boolean,
    tolerance: Fmi2Real,
    startTime: Fmi2Real,
    stopTimeDefined: Fmi2Boolean,
    stopTime: Fmi2Real,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetupExperiment,
        || {
            format!(
                "toleranceDefined={toleranceDefined}, tolerance={tolerance}, startTime={startTime}, \
                 stopTimeDefined={stopTimeDefined}, stopTime={stopTime}"
            )
        },
        |inst| {
            inst.setup_experiment(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            )
        },
    )
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2EnterInitializationMode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::EnterInitializationMode, String::new, |i| {
        i.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`: the model checks its parameters; Co-Simulation then
/// steps, Model Exchange is in Event Mode.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2ExitInitializationMode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::ExitInitializationMode, String::new, |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2Terminate<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::Terminate, String::new, Instance::<M>::terminate)
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2Reset<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::Reset, String::new, Instance::<M>::reset)
}
