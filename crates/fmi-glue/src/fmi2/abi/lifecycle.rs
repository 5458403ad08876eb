//! Platform and version, creation and destruction, initialization, termination, reset,
//! debug logging.

use super::*;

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
        |inst| {
            // SAFETY: the caller passes nCategories strings.
            let cats = unsafe { slice(categories, nCategories, "categories[]") }?;
            let mut names = Vec::with_capacity(cats.len());
            for (i, p) in cats.iter().enumerate() {
                // SAFETY: each entry is a C string or null.
                names.push(unsafe { text(*p) }.ok_or(Error::NullCategory { index: i })?);
            }
            inst.set_debug_logging(loggingOn != 0, &names)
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
        let refuse = |why: String| {
            log(
                Status::Error,
                Category::StatusError,
                &format!("fmi2Instantiate: {why}"),
            );
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return refuse("the instance name is NULL or empty".into());
        }
        let interface = match fmuType {
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE if M::info().model_exchange => Interface::ModelExchange,
            FMI2_MODEL_EXCHANGE => {
                return refuse(
                    "fmuType = fmi2ModelExchange, but this FMU implements Co-Simulation only"
                        .into(),
                )
            }
            other => return refuse(format!("fmuType = {other} is not an fmi2Type")),
        };
        // SAFETY: as above.
        match unsafe { text(fmuGUID) } {
            None => {
                return refuse(format!(
                    "the GUID is NULL (expected {})",
                    M::description().guid()
                ))
            }
            Some(g) if g != M::description().guid() => {
                return refuse(format!(
                    "wrong GUID {g}: this binary belongs to the modelDescription.xml with guid {}",
                    M::description().guid()
                ))
            }
            Some(_) => {}
        }
        let inst = Instance::<M>::with_interface(&name, log, loggingOn != 0, interface);
        inst.debug(Category::FmiCall, || {
            let ty = match interface {
                Interface::CoSimulation => "fmi2CoSimulation",
                Interface::ModelExchange => "fmi2ModelExchange",
            };
            format!("fmi2Instantiate(instanceName={name}, fmuType={ty}, loggingOn={loggingOn})")
        });
        Box::into_raw(Box::new(Component {
            magic: magic::<M>(),
            inst,
        })) as Fmi2Component
    };
    catch_unwind(AssertUnwindSafe(run)).unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still owns. Null is ignored.
///
/// # Safety
/// `c` is null or comes from `fmi2Instantiate` and is not used afterwards.
pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: Fmi2Component) {
    let run = || {
        if c.is_null() {
            return;
        }
        // SAFETY: see `with_instance`.
        let comp = unsafe { &mut *(c as *mut Component<M>) };
        if comp.magic != magic::<M>() {
            return;
        }
        comp.inst
            .call(Func::FreeInstance, String::new, |_| Ok(Status::Ok));
        for s in comp.inst.states.drain() {
            // SAFETY: registered addresses are live boxes this instance allocated.
            drop(unsafe { Box::from_raw(s as *mut StateBox<M::Snapshot>) });
        }
        comp.magic = 0;
        // SAFETY: `c` was allocated by fmi2Instantiate with Box::into_raw and the host does not
        // use it after this call.
        drop(unsafe { Box::from_raw(c as *mut Component<M>) });
    };
    let _ = catch_unwind(AssertUnwindSafe(run));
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
