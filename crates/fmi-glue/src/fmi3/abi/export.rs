//! [`export_fmi3!`](crate::export_fmi3): the 75 functions under their C names in a cdylib.

/// Exports the 75 FMI 3.0 functions of a model from the cdylib it is invoked in:
/// `fmi_glue::export_fmi3!(MyModel);` expands to `#[no_mangle] pub extern "C" fn fmi3*`,
/// each a one-line call of the generic function of [`crate::fmi3::abi`] for `MyModel`. It can
/// stand beside [`export_fmi2!`](crate::export_fmi2) in the same module: one library then
/// holds both versions (their names do not clash).
///
/// `#[no_mangle]` and the forwarding `unsafe` blocks count as unsafe code: invoke the macro
/// in one module with `#[allow(unsafe_code)]` and nothing else in it.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// `fmi3GetVersion`: "3.0".
        #[no_mangle]
        pub extern "C" fn fmi3GetVersion() -> *const ::core::ffi::c_char {
            $crate::fmi3::abi::fmi3GetVersion()
        }

        $crate::__export_forward! { $model; fmi3;
            fmi3SetDebugLogging(c: $crate::fmi3::abi::Fmi3Instance,
                loggingOn: $crate::fmi3::abi::Fmi3Boolean, nCategories: usize,
                categories: *const $crate::fmi3::abi::Fmi3String)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3InstantiateModelExchange(instanceName: $crate::fmi3::abi::Fmi3String,
                instantiationToken: $crate::fmi3::abi::Fmi3String,
                resourcePath: $crate::fmi3::abi::Fmi3String,
                visible: $crate::fmi3::abi::Fmi3Boolean,
                loggingOn: $crate::fmi3::abi::Fmi3Boolean,
                instanceEnvironment: $crate::fmi3::abi::Fmi3InstanceEnvironment,
                logMessage: $crate::fmi3::abi::Fmi3LogMessageCallback)
                -> $crate::fmi3::abi::Fmi3Instance;
            fmi3InstantiateCoSimulation(instanceName: $crate::fmi3::abi::Fmi3String,
                instantiationToken: $crate::fmi3::abi::Fmi3String,
                resourcePath: $crate::fmi3::abi::Fmi3String,
                visible: $crate::fmi3::abi::Fmi3Boolean,
                loggingOn: $crate::fmi3::abi::Fmi3Boolean,
                eventModeUsed: $crate::fmi3::abi::Fmi3Boolean,
                earlyReturnAllowed: $crate::fmi3::abi::Fmi3Boolean,
                requiredIntermediateVariables: *const $crate::fmi3::abi::Fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: $crate::fmi3::abi::Fmi3InstanceEnvironment,
                logMessage: $crate::fmi3::abi::Fmi3LogMessageCallback,
                intermediateUpdate: $crate::fmi3::abi::Fmi3IntermediateUpdateCallback)
                -> $crate::fmi3::abi::Fmi3Instance;
            fmi3InstantiateScheduledExecution(instanceName: $crate::fmi3::abi::Fmi3String,
                instantiationToken: $crate::fmi3::abi::Fmi3String,
                resourcePath: $crate::fmi3::abi::Fmi3String,
                visible: $crate::fmi3::abi::Fmi3Boolean,
                loggingOn: $crate::fmi3::abi::Fmi3Boolean,
                instanceEnvironment: $crate::fmi3::abi::Fmi3InstanceEnvironment,
                logMessage: $crate::fmi3::abi::Fmi3LogMessageCallback,
                clockUpdate: $crate::fmi3::abi::Fmi3ClockUpdateCallback,
                lockPreemption: $crate::fmi3::abi::Fmi3PreemptionCallback,
                unlockPreemption: $crate::fmi3::abi::Fmi3PreemptionCallback)
                -> $crate::fmi3::abi::Fmi3Instance;
            fmi3FreeInstance(c: $crate::fmi3::abi::Fmi3Instance) -> ();
            fmi3EnterInitializationMode(c: $crate::fmi3::abi::Fmi3Instance,
                toleranceDefined: $crate::fmi3::abi::Fmi3Boolean,
                tolerance: $crate::fmi3::abi::Fmi3Float64,
                startTime: $crate::fmi3::abi::Fmi3Float64,
                stopTimeDefined: $crate::fmi3::abi::Fmi3Boolean,
                stopTime: $crate::fmi3::abi::Fmi3Float64) -> $crate::fmi3::abi::Fmi3Status;
            fmi3ExitInitializationMode(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3EnterEventMode(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3Terminate(c: $crate::fmi3::abi::Fmi3Instance) -> $crate::fmi3::abi::Fmi3Status;
            fmi3Reset(c: $crate::fmi3::abi::Fmi3Instance) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetFloat32(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Float32,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetFloat64(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Float64,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetInt8(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Int8,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetUInt8(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3UInt8,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetInt16(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Int16,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetUInt16(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3UInt16,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetInt32(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Int32,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetUInt32(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3UInt32,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetInt64(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Int64,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetUInt64(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3UInt64,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetBoolean(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Boolean,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetString(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3String,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetBinary(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, valueSizes: *mut usize,
                values: *mut $crate::fmi3::abi::Fmi3Binary, nValues: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetClock(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *mut $crate::fmi3::abi::Fmi3Clock)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetFloat32(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Float32,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetFloat64(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Float64,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetInt8(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Int8,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetUInt8(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3UInt8,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetInt16(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Int16,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetUInt16(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3UInt16,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetInt32(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Int32,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetUInt32(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3UInt32,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetInt64(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Int64,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetUInt64(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3UInt64,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetBoolean(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Boolean,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetString(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3String,
                nValues: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetBinary(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, valueSizes: *const usize,
                values: *const $crate::fmi3::abi::Fmi3Binary, nValues: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetClock(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, values: *const $crate::fmi3::abi::Fmi3Clock)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetNumberOfVariableDependencies(c: $crate::fmi3::abi::Fmi3Instance,
                valueReference: $crate::fmi3::abi::Fmi3ValueReference, nDependencies: *mut usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetVariableDependencies(c: $crate::fmi3::abi::Fmi3Instance,
                dependent: $crate::fmi3::abi::Fmi3ValueReference,
                elementIndicesOfDependent: *mut usize,
                independents: *mut $crate::fmi3::abi::Fmi3ValueReference,
                elementIndicesOfIndependents: *mut usize,
                dependencyKinds: *mut $crate::fmi3::abi::Fmi3DependencyKind,
                nDependencies: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetFMUState(c: $crate::fmi3::abi::Fmi3Instance,
                FMUState: *mut $crate::fmi3::abi::Fmi3FmuState)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetFMUState(c: $crate::fmi3::abi::Fmi3Instance,
                FMUState: $crate::fmi3::abi::Fmi3FmuState) -> $crate::fmi3::abi::Fmi3Status;
            fmi3FreeFMUState(c: $crate::fmi3::abi::Fmi3Instance,
                FMUState: *mut $crate::fmi3::abi::Fmi3FmuState)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SerializedFMUStateSize(c: $crate::fmi3::abi::Fmi3Instance,
                FMUState: $crate::fmi3::abi::Fmi3FmuState, size: *mut usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SerializeFMUState(c: $crate::fmi3::abi::Fmi3Instance,
                FMUState: $crate::fmi3::abi::Fmi3FmuState,
                serializedState: *mut $crate::fmi3::abi::Fmi3Byte, size: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3DeserializeFMUState(c: $crate::fmi3::abi::Fmi3Instance,
                serializedState: *const $crate::fmi3::abi::Fmi3Byte, size: usize,
                FMUState: *mut $crate::fmi3::abi::Fmi3FmuState)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetDirectionalDerivative(c: $crate::fmi3::abi::Fmi3Instance,
                unknowns: *const $crate::fmi3::abi::Fmi3ValueReference, nUnknowns: usize,
                knowns: *const $crate::fmi3::abi::Fmi3ValueReference, nKnowns: usize,
                seed: *const $crate::fmi3::abi::Fmi3Float64, nSeed: usize,
                sensitivity: *mut $crate::fmi3::abi::Fmi3Float64, nSensitivity: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetAdjointDerivative(c: $crate::fmi3::abi::Fmi3Instance,
                unknowns: *const $crate::fmi3::abi::Fmi3ValueReference, nUnknowns: usize,
                knowns: *const $crate::fmi3::abi::Fmi3ValueReference, nKnowns: usize,
                seed: *const $crate::fmi3::abi::Fmi3Float64, nSeed: usize,
                sensitivity: *mut $crate::fmi3::abi::Fmi3Float64, nSensitivity: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3EnterConfigurationMode(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3ExitConfigurationMode(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetIntervalDecimal(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, intervals: *mut $crate::fmi3::abi::Fmi3Float64,
                qualifiers: *mut $crate::fmi3::abi::Fmi3IntervalQualifier)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetIntervalFraction(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, counters: *mut $crate::fmi3::abi::Fmi3UInt64,
                resolutions: *mut $crate::fmi3::abi::Fmi3UInt64,
                qualifiers: *mut $crate::fmi3::abi::Fmi3IntervalQualifier)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetShiftDecimal(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, shifts: *mut $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetShiftFraction(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, counters: *mut $crate::fmi3::abi::Fmi3UInt64,
                resolutions: *mut $crate::fmi3::abi::Fmi3UInt64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetIntervalDecimal(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, intervals: *const $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetIntervalFraction(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, counters: *const $crate::fmi3::abi::Fmi3UInt64,
                resolutions: *const $crate::fmi3::abi::Fmi3UInt64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetShiftDecimal(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, shifts: *const $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetShiftFraction(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, counters: *const $crate::fmi3::abi::Fmi3UInt64,
                resolutions: *const $crate::fmi3::abi::Fmi3UInt64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3EvaluateDiscreteStates(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3UpdateDiscreteStates(c: $crate::fmi3::abi::Fmi3Instance,
                discreteStatesNeedUpdate: *mut $crate::fmi3::abi::Fmi3Boolean,
                terminateSimulation: *mut $crate::fmi3::abi::Fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut $crate::fmi3::abi::Fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut $crate::fmi3::abi::Fmi3Boolean,
                nextEventTimeDefined: *mut $crate::fmi3::abi::Fmi3Boolean,
                nextEventTime: *mut $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3EnterContinuousTimeMode(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3CompletedIntegratorStep(c: $crate::fmi3::abi::Fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: $crate::fmi3::abi::Fmi3Boolean,
                enterEventMode: *mut $crate::fmi3::abi::Fmi3Boolean,
                terminateSimulation: *mut $crate::fmi3::abi::Fmi3Boolean)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetTime(c: $crate::fmi3::abi::Fmi3Instance, time: $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3SetContinuousStates(c: $crate::fmi3::abi::Fmi3Instance,
                continuousStates: *const $crate::fmi3::abi::Fmi3Float64,
                nContinuousStates: usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetContinuousStateDerivatives(c: $crate::fmi3::abi::Fmi3Instance,
                values: *mut $crate::fmi3::abi::Fmi3Float64, nContinuousStates: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetEventIndicators(c: $crate::fmi3::abi::Fmi3Instance,
                values: *mut $crate::fmi3::abi::Fmi3Float64, nEventIndicators: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetContinuousStates(c: $crate::fmi3::abi::Fmi3Instance,
                values: *mut $crate::fmi3::abi::Fmi3Float64, nContinuousStates: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetNominalsOfContinuousStates(c: $crate::fmi3::abi::Fmi3Instance,
                values: *mut $crate::fmi3::abi::Fmi3Float64, nContinuousStates: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetNumberOfEventIndicators(c: $crate::fmi3::abi::Fmi3Instance,
                nEventIndicators: *mut usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetNumberOfContinuousStates(c: $crate::fmi3::abi::Fmi3Instance,
                nContinuousStates: *mut usize) -> $crate::fmi3::abi::Fmi3Status;
            fmi3EnterStepMode(c: $crate::fmi3::abi::Fmi3Instance)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3GetOutputDerivatives(c: $crate::fmi3::abi::Fmi3Instance,
                valueReferences: *const $crate::fmi3::abi::Fmi3ValueReference,
                nValueReferences: usize, orders: *const $crate::fmi3::abi::Fmi3Int32,
                values: *mut $crate::fmi3::abi::Fmi3Float64, nValues: usize)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3DoStep(c: $crate::fmi3::abi::Fmi3Instance,
                currentCommunicationPoint: $crate::fmi3::abi::Fmi3Float64,
                communicationStepSize: $crate::fmi3::abi::Fmi3Float64,
                noSetFMUStatePriorToCurrentPoint: $crate::fmi3::abi::Fmi3Boolean,
                eventHandlingNeeded: *mut $crate::fmi3::abi::Fmi3Boolean,
                terminateSimulation: *mut $crate::fmi3::abi::Fmi3Boolean,
                earlyReturn: *mut $crate::fmi3::abi::Fmi3Boolean,
                lastSuccessfulTime: *mut $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
            fmi3ActivateModelPartition(c: $crate::fmi3::abi::Fmi3Instance,
                clockReference: $crate::fmi3::abi::Fmi3ValueReference,
                activationTime: $crate::fmi3::abi::Fmi3Float64)
                -> $crate::fmi3::abi::Fmi3Status;
        }
    };
}
