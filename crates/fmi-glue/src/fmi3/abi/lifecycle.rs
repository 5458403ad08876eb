//! Version, debug logging, instantiation and freeing, initialization, events, termination,
//! reset.

use super::*;

/// `fmi3GetVersion`: "3.0".
pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `categories` holds `nCategories` C strings (or is null
/// when `nCategories` is 0).
pub unsafe fn fmi3SetDebugLogging<M: FmuModel>(
    c: Fmi3Instance,
    loggingOn: Fmi3Boolean,
    nCategories: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SetDebugLogging,
        || format!("loggingOn={loggingOn}, nCategories={nCategories}"),
        // SAFETY: the caller passes nCategories strings.
        |inst| unsafe { abi_common::set_debug_logging(inst, loggingOn, nCategories, categories) },
    )
}

// -------------------------------------------------------------------------------------------
// Creation and destruction.

/// The arguments both instantiation functions have, and what they check alike.
struct Instantiation {
    func: Func,
    name: String,
    token: Option<String>,
    resource_path: Option<String>,
    logging_on: bool,
    log: LogSink,
}

impl Instantiation {
    /// Read the common arguments.
    ///
    /// # Safety
    /// The strings are null or NUL-terminated.
    unsafe fn read(
        func: Func,
        instanceName: Fmi3String,
        instantiationToken: Fmi3String,
        resourcePath: Fmi3String,
        loggingOn: Fmi3Boolean,
        env: Fmi3InstanceEnvironment,
        logMessage: Fmi3LogMessageCallback,
    ) -> Self {
        Instantiation {
            func,
            // SAFETY: the host passes NUL-terminated strings or null.
            name: unsafe { text(instanceName) }.unwrap_or_default(),
            // SAFETY: as above.
            token: unsafe { text(instantiationToken) },
            // SAFETY: as above.
            resource_path: unsafe { text(resourcePath) },
            logging_on: loggingOn,
            log: sink(logMessage, env),
        }
    }

    /// A new instance of `M` for `interface` when the name, the token and `more` pass, else
    /// null with the reason logged. The resource path may be null (there are no resources
    /// the model reads) or end with a separator or not (the `fmi` crate passes none).
    fn instance<M: FmuModel>(
        self,
        interface: Interface,
        more: impl FnOnce() -> Result<(), String>,
        extra: impl FnOnce() -> String,
    ) -> Fmi3Instance {
        let Instantiation {
            func,
            name,
            token,
            resource_path,
            logging_on,
            log,
        } = self;
        let checks = || {
            if name.trim().is_empty() {
                return Err(format!(
                    "the instance name {name:?} has no character that is not a white space"
                ));
            }
            if interface == Interface::ModelExchange && !M::info().model_exchange {
                return Err(
                    "this FMU implements Co-Simulation only (its modelDescription.xml has no \
                     <ModelExchange> element)"
                        .into(),
                );
            }
            if let Some(t) = &token {
                M::select_variant(t)?;
            }
            abi_common::check_token(
                token,
                M::description().fmi3_token(),
                "instantiationToken",
                "instantiationToken",
            )?;
            more()?;
            Ok(interface)
        };
        let trace = || {
            format!(
                "{}(instanceName={name}, resourcePath={}, loggingOn={logging_on}{})",
                func.c_name(),
                resource_path.as_deref().unwrap_or("NULL"),
                extra()
            )
        };
        abi_common::new_instance::<M>(FMI3, func, &name, log, logging_on, checks, trace)
    }
}

/// `fmi3InstantiateModelExchange`: a Model Exchange instance when the model offers it, or
/// null (with a logged reason) for a null or blank instance name, a Co-Simulation-only model
/// or a wrong instantiation token.
///
/// # Safety
/// The strings are null or NUL-terminated; `logMessage`, if not null, stays callable with
/// `instanceEnvironment` while the instance lives.
pub unsafe fn fmi3InstantiateModelExchange<M: FmuModel>(
    instanceName: Fmi3String,
    instantiationToken: Fmi3String,
    resourcePath: Fmi3String,
    visible: Fmi3Boolean,
    loggingOn: Fmi3Boolean,
    instanceEnvironment: Fmi3InstanceEnvironment,
    logMessage: Fmi3LogMessageCallback,
) -> Fmi3Instance {
    let _ = visible;
    // SAFETY: the caller's contract on the strings.
    let args = unsafe {
        Instantiation::read(
            Func::InstantiateModelExchange,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
        )
    };
    args.instance::<M>(Interface::ModelExchange, || Ok(()), String::new)
}

/// `fmi3InstantiateCoSimulation`: a Co-Simulation instance, or null (with a logged reason)
/// for a null or blank instance name, a wrong instantiation token or `eventModeUsed`
/// (`hasEventMode = false`). `earlyReturnAllowed` is accepted and has no effect (the FMU never
/// returns early), and so are the required intermediate variables and the
/// `intermediateUpdate` callback (never called: `providesIntermediateUpdate = false`).
///
/// # Safety
/// The strings are null or NUL-terminated; `logMessage`, if not null, stays callable with
/// `instanceEnvironment` while the instance lives.
pub unsafe fn fmi3InstantiateCoSimulation<M: FmuModel>(
    instanceName: Fmi3String,
    instantiationToken: Fmi3String,
    resourcePath: Fmi3String,
    visible: Fmi3Boolean,
    loggingOn: Fmi3Boolean,
    eventModeUsed: Fmi3Boolean,
    earlyReturnAllowed: Fmi3Boolean,
    requiredIntermediateVariables: *const Fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: Fmi3InstanceEnvironment,
    logMessage: Fmi3LogMessageCallback,
    intermediateUpdate: Fmi3IntermediateUpdateCallback,
) -> Fmi3Instance {
    let _ = (visible, requiredIntermediateVariables, intermediateUpdate);
    // SAFETY: the caller's contract on the strings.
    let args = unsafe {
        Instantiation::read(
            Func::InstantiateCoSimulation,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
        )
    };
    let more = || {
        if eventModeUsed {
            Err(
                "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation \
                 (hasEventMode = false)"
                    .into(),
            )
        } else {
            Ok(())
        }
    };
    let trace = || {
        format!(
            ", eventModeUsed={eventModeUsed}, earlyReturnAllowed={earlyReturnAllowed}, \
             nRequiredIntermediateVariables={nRequiredIntermediateVariables}"
        )
    };
    args.instance::<M>(Interface::CoSimulation, more, trace)
}

/// `fmi3InstantiateScheduledExecution`: always null, the reason logged when a logger is
/// given (the FMU has no `<ScheduledExecution>` element).
///
/// # Safety
/// `logMessage`, if not null, is callable with `instanceEnvironment`.
pub unsafe fn fmi3InstantiateScheduledExecution<M: FmuModel>(
    instanceName: Fmi3String,
    instantiationToken: Fmi3String,
    resourcePath: Fmi3String,
    visible: Fmi3Boolean,
    loggingOn: Fmi3Boolean,
    instanceEnvironment: Fmi3InstanceEnvironment,
    logMessage: Fmi3LogMessageCallback,
    clockUpdate: Fmi3ClockUpdateCallback,
    lockPreemption: Fmi3PreemptionCallback,
    unlockPreemption: Fmi3PreemptionCallback,
) -> Fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
    );
    let _ = (clockUpdate, lockPreemption, unlockPreemption);
    let run = || {
        sink(logMessage, instanceEnvironment)(
            Status::Error,
            Category::StatusError,
            &format!(
                "{}: Scheduled Execution is not supported (the modelDescription.xml of {} has no \
                 <ScheduledExecution> element)",
                Func::InstantiateScheduledExecution.c_name(),
                M::MODEL_IDENTIFIER
            ),
        )
    };
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(run));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`: frees the instance and every FMU state it still owns. Null is ignored.
///
/// # Safety
/// `c` is null or comes from `fmi3Instantiate*` and is not used afterwards.
pub unsafe fn fmi3FreeInstance<M: FmuModel>(c: Fmi3Instance) {
    // SAFETY: the caller's contract is that of `free_instance`.
    unsafe { abi_common::free_instance::<M>(c, FMI3, Func::FreeInstance) }
}

// -------------------------------------------------------------------------------------------
// Initialization, events, termination, reset.

/// `fmi3EnterInitializationMode`: the experiment (tolerance, start and stop time in s,
/// checked), then Initialization Mode.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3EnterInitializationMode<M: FmuModel>(
    c: Fmi3Instance,
    toleranceDefined: Fmi3Boolean,
    tolerance: Fmi3Float64,
    startTime: Fmi3Float64,
    stopTimeDefined: Fmi3Boolean,
    stopTime: Fmi3Float64,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::EnterInitializationMode,
        || {
            format!(
                "toleranceDefined={toleranceDefined}, tolerance={tolerance}, startTime={startTime}, \
                 stopTimeDefined={stopTimeDefined}, stopTime={stopTime}"
            )
        },
        |inst| {
            inst.enter_initialization(
                toleranceDefined.then_some(tolerance),
                startTime,
                stopTimeDefined.then_some(stopTime),
            )
        },
    )
}

/// `fmi3ExitInitializationMode`: the model checks its parameters; Co-Simulation is then in
/// Step Mode, Model Exchange in Event Mode.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3ExitInitializationMode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(c, Func::ExitInitializationMode, String::new, |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi3EnterEventMode` (Model Exchange, from Continuous-Time Mode).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3EnterEventMode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(c, Func::EnterEventMode, String::new, |i| {
        i.enter_event_mode()
    })
}

/// `fmi3Terminate`.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3Terminate<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(c, Func::Terminate, String::new, Instance::<M>::terminate)
}

/// `fmi3Reset`: back to the state after instantiation (its FMU states stay valid).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3Reset<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(c, Func::Reset, String::new, Instance::<M>::reset)
}
