//! Co-Simulation stepping, and the functions this glue does not support (their capability
//! flags are false, or the FMU has none of what they act on): `fmi3Error` with a message
//! naming the flag, after the state machine's check.

use super::*;

/// A function that is not supported: `fmi3Error` with `capability` in the message (once the
/// guard found the call legal).
fn not_supported<M: FmuModel>(
    c: Fmi3Instance,
    func: Func,
    args: impl FnOnce() -> String,
    capability: &'static str,
) -> Fmi3Status {
    with_instance::<M>(c, func, args, |_| Err(Error::NotSupported { capability }))
}

// -------------------------------------------------------------------------------------------
// Co-Simulation: stepping.

/// `fmi3EnterStepMode`: from Event Mode to Step Mode. Co-Simulation instances of this FMU
/// never are in Event Mode (`eventModeUsed` is refused and `fmi3ExitInitializationMode` goes
/// to Step Mode), so this is an illegal call in practice.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3EnterStepMode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    with_instance::<M>(c, Func::EnterStepMode, String::new, |i| i.enter_step_mode())
}

/// `fmi3DoStep`: simulate from `currentCommunicationPoint` (± 1e-9·max(1, |t|), s) to
/// `currentCommunicationPoint + communicationStepSize` (s). Never an event nor an early
/// return (`eventHandlingNeeded`, `earlyReturn` false); `terminateSimulation` says whether
/// the simulation ended and `lastSuccessfulTime` (s) the time reached. A divergence is
/// `fmi3Discard` (with `terminateSimulation` true); the instance then allows no further step.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; the four outputs are null or writable.
pub unsafe fn fmi3DoStep<M: FmuModel>(
    c: Fmi3Instance,
    currentCommunicationPoint: Fmi3Float64,
    communicationStepSize: Fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: Fmi3Boolean,
    eventHandlingNeeded: *mut Fmi3Boolean,
    terminateSimulation: *mut Fmi3Boolean,
    earlyReturn: *mut Fmi3Boolean,
    lastSuccessfulTime: *mut Fmi3Float64,
) -> Fmi3Status {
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
        |inst| {
            non_null(&[
                ("eventHandlingNeeded", eventHandlingNeeded.is_null()),
                ("terminateSimulation", terminateSimulation.is_null()),
                ("earlyReturn", earlyReturn.is_null()),
                ("lastSuccessfulTime", lastSuccessfulTime.is_null()),
            ])?;
            let status = inst.do_step(currentCommunicationPoint, communicationStepSize)?;
            // SAFETY: all four are non-null, and the host passes writable values.
            unsafe {
                eventHandlingNeeded.write(false);
                earlyReturn.write(false);
                terminateSimulation.write(inst.terminated());
                lastSuccessfulTime.write(inst.last_successful_time());
            }
            Ok(status)
        },
    )
}

/// `fmi3GetOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3GetOutputDerivatives<M: FmuModel>(
    c: Fmi3Instance,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    orders: *const Fmi3Int32,
    values: *mut Fmi3Float64,
    nValues: usize,
) -> Fmi3Status {
    let _ = (orders, values);
    not_supported::<M>(
        c,
        Func::GetOutputDerivatives,
        || {
            format!(
                "{}, nValues={nValues}",
                vrs_text(valueReferences, nValueReferences)
            )
        },
        "maxOutputDerivativeOrder = 0",
    )
}

/// `fmi3ActivateModelPartition`: Scheduled Execution only, which this FMU does not offer
/// (never legal on its instances).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3ActivateModelPartition<M: FmuModel>(
    c: Fmi3Instance,
    clockReference: Fmi3ValueReference,
    activationTime: Fmi3Float64,
) -> Fmi3Status {
    not_supported::<M>(
        c,
        Func::ActivateModelPartition,
        || format!("clockReference={clockReference}, activationTime={activationTime}"),
        "no <ScheduledExecution> element (Scheduled Execution is not offered)",
    )
}

// -------------------------------------------------------------------------------------------
// Not supported, common to both interfaces.

/// `fmi3GetNumberOfVariableDependencies`: not supported (providesPerElementDependencies =
/// false; the ModelStructure lists the dependencies).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3GetNumberOfVariableDependencies<M: FmuModel>(
    c: Fmi3Instance,
    valueReference: Fmi3ValueReference,
    nDependencies: *mut usize,
) -> Fmi3Status {
    let _ = nDependencies;
    not_supported::<M>(
        c,
        Func::GetNumberOfVariableDependencies,
        || format!("valueReference={valueReference}"),
        PER_ELEMENT_DEPENDENCIES,
    )
}

const PER_ELEMENT_DEPENDENCIES: &str =
    "providesPerElementDependencies = false (the ModelStructure lists the dependencies)";

/// `fmi3GetVariableDependencies`: not supported (providesPerElementDependencies = false).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3GetVariableDependencies<M: FmuModel>(
    c: Fmi3Instance,
    dependent: Fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut Fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut Fmi3DependencyKind,
    nDependencies: usize,
) -> Fmi3Status {
    let _ = (elementIndicesOfDependent, independents);
    let _ = (elementIndicesOfIndependents, dependencyKinds);
    not_supported::<M>(
        c,
        Func::GetVariableDependencies,
        || format!("dependent={dependent}, nDependencies={nDependencies}"),
        PER_ELEMENT_DEPENDENCIES,
    )
}

/// `fmi3GetDirectionalDerivative`: not supported (providesDirectionalDerivatives = false).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3GetDirectionalDerivative<M: FmuModel>(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const Fmi3ValueReference,
    nKnowns: usize,
    seed: *const Fmi3Float64,
    nSeed: usize,
    sensitivity: *mut Fmi3Float64,
    nSensitivity: usize,
) -> Fmi3Status {
    let _ = (unknowns, knowns, seed, sensitivity);
    let n = [nUnknowns, nKnowns, nSeed, nSensitivity];
    derivatives::<M>(
        c,
        Func::GetDirectionalDerivative,
        n,
        "providesDirectionalDerivatives = false",
    )
}

/// `fmi3GetAdjointDerivative`: not supported (providesAdjointDerivatives = false).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3GetAdjointDerivative<M: FmuModel>(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const Fmi3ValueReference,
    nKnowns: usize,
    seed: *const Fmi3Float64,
    nSeed: usize,
    sensitivity: *mut Fmi3Float64,
    nSensitivity: usize,
) -> Fmi3Status {
    let _ = (unknowns, knowns, seed, sensitivity);
    let n = [nUnknowns, nKnowns, nSeed, nSensitivity];
    derivatives::<M>(
        c,
        Func::GetAdjointDerivative,
        n,
        "providesAdjointDerivatives = false",
    )
}

/// The partial-derivative functions: `n` = [nUnknowns, nKnowns, nSeed, nSensitivity].
fn derivatives<M: FmuModel>(
    c: Fmi3Instance,
    func: Func,
    n: [usize; 4],
    capability: &'static str,
) -> Fmi3Status {
    let [u, k, s, e] = n;
    let args = || format!("nUnknowns={u}, nKnowns={k}, nSeed={s}, nSensitivity={e}");
    not_supported::<M>(c, func, args, capability)
}

/// `fmi3EnterConfigurationMode`: not supported (the FMU has no structural parameters, so the
/// standard forbids the call).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3EnterConfigurationMode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    not_supported::<M>(
        c,
        Func::EnterConfigurationMode,
        String::new,
        "no structural parameters (Configuration Mode must not be entered)",
    )
}

/// `fmi3ExitConfigurationMode`: never legal (Configuration Mode is never entered).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3ExitConfigurationMode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    not_supported::<M>(
        c,
        Func::ExitConfigurationMode,
        String::new,
        "no structural parameters (Configuration Mode is never entered)",
    )
}

/// `fmi3EvaluateDiscreteStates`: not supported (providesEvaluateDiscreteStates = false).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3EvaluateDiscreteStates<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    not_supported::<M>(
        c,
        Func::EvaluateDiscreteStates,
        String::new,
        "providesEvaluateDiscreteStates = false",
    )
}

const NO_CLOCKS: &str = "the FMU has no Clock variables";

/// The clock interval and shift functions: the FMU has no clocks.
macro_rules! clock_function {
    ($(#[$doc:meta])* $name:ident, $func:expr, $($arg:ident: $t:ty),*) => {
        $(#[$doc])*
        #[doc = ""]
        #[doc = "Not supported: the FMU has no Clock variables."]
        ///
        /// # Safety
        /// `c` comes from `fmi3Instantiate*`.
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi3Instance,
            valueReferences: *const Fmi3ValueReference,
            nValueReferences: usize,
            $($arg: $t),*
        ) -> Fmi3Status {
            $(let _ = $arg;)*
            not_supported::<M>(c, $func, || vrs_text(valueReferences, nValueReferences), NO_CLOCKS)
        }
    };
}

clock_function!(
    /// `fmi3GetIntervalDecimal`.
    fmi3GetIntervalDecimal, Func::GetIntervalDecimal,
    intervals: *mut Fmi3Float64, qualifiers: *mut Fmi3IntervalQualifier
);
clock_function!(
    /// `fmi3GetIntervalFraction`.
    fmi3GetIntervalFraction, Func::GetIntervalFraction,
    counters: *mut Fmi3UInt64, resolutions: *mut Fmi3UInt64,
    qualifiers: *mut Fmi3IntervalQualifier
);
clock_function!(
    /// `fmi3GetShiftDecimal`.
    fmi3GetShiftDecimal, Func::GetShiftDecimal, shifts: *mut Fmi3Float64
);
clock_function!(
    /// `fmi3GetShiftFraction`.
    fmi3GetShiftFraction, Func::GetShiftFraction,
    counters: *mut Fmi3UInt64, resolutions: *mut Fmi3UInt64
);
clock_function!(
    /// `fmi3SetIntervalDecimal`.
    fmi3SetIntervalDecimal, Func::SetIntervalDecimal, intervals: *const Fmi3Float64
);
clock_function!(
    /// `fmi3SetIntervalFraction`.
    fmi3SetIntervalFraction, Func::SetIntervalFraction,
    counters: *const Fmi3UInt64, resolutions: *const Fmi3UInt64
);
clock_function!(
    /// `fmi3SetShiftDecimal`.
    fmi3SetShiftDecimal, Func::SetShiftDecimal, shifts: *const Fmi3Float64
);
clock_function!(
    /// `fmi3SetShiftFraction`.
    fmi3SetShiftFraction, Func::SetShiftFraction,
    counters: *const Fmi3UInt64, resolutions: *const Fmi3UInt64
);
