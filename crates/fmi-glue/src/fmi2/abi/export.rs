//! [`export_fmi2!`](crate::export_fmi2): the 44 functions under their C names in a cdylib.

// -------------------------------------------------------------------------------------------
// Exports.

/// Exports the 44 FMI 2.0 functions of a model from the cdylib it is invoked in:
/// `fmi_glue::export_fmi2!(MyModel);` expands to `#[no_mangle] pub extern "C" fn fmi2*`,
/// each a one-line call of the generic function of [`crate::fmi2::abi`] for `MyModel`.
///
/// `#[no_mangle]` and the forwarding `unsafe` blocks count as unsafe code: invoke the macro
/// in one module with `#[allow(unsafe_code)]` and nothing else in it.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// `fmi2GetTypesPlatform`: "default".
        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::core::ffi::c_char {
            $crate::fmi2::abi::fmi2GetTypesPlatform()
        }

        /// `fmi2GetVersion`: "2.0".
        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::core::ffi::c_char {
            $crate::fmi2::abi::fmi2GetVersion()
        }

        $crate::__export_forward! { $model; fmi2;
            fmi2SetDebugLogging(c: $crate::fmi2::abi::Fmi2Component, loggingOn: $crate::fmi2::abi::Fmi2Boolean,
                nCategories: usize, categories: *const $crate::fmi2::abi::Fmi2String)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2Instantiate(instanceName: $crate::fmi2::abi::Fmi2String, fmuType: ::core::ffi::c_int,
                fmuGUID: $crate::fmi2::abi::Fmi2String, fmuResourceLocation: $crate::fmi2::abi::Fmi2String,
                functions: *const $crate::fmi2::abi::Fmi2CallbackFunctions,
                visible: $crate::fmi2::abi::Fmi2Boolean, loggingOn: $crate::fmi2::abi::Fmi2Boolean)
                -> $crate::fmi2::abi::Fmi2Component;
            fmi2FreeInstance(c: $crate::fmi2::abi::Fmi2Component) -> ();
            fmi2SetupExperiment(c: $crate::fmi2::abi::Fmi2Component,
                toleranceDefined: $crate::fmi2::abi::Fmi2Boolean, tolerance: $crate::fmi2::abi::Fmi2Real,
                startTime: $crate::fmi2::abi::Fmi2Real, stopTimeDefined: $crate::fmi2::abi::Fmi2Boolean,
                stopTime: $crate::fmi2::abi::Fmi2Real) -> $crate::fmi2::abi::Fmi2Status;
            fmi2EnterInitializationMode(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2ExitInitializationMode(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2Terminate(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2Reset(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetReal(c: $crate::fmi2::abi::Fmi2Component, vr: *const $crate::fmi2::abi::Fmi2ValueReference,
                nvr: usize, value: *mut $crate::fmi2::abi::Fmi2Real) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetInteger(c: $crate::fmi2::abi::Fmi2Component,
                vr: *const $crate::fmi2::abi::Fmi2ValueReference, nvr: usize,
                value: *mut $crate::fmi2::abi::Fmi2Integer) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetBoolean(c: $crate::fmi2::abi::Fmi2Component,
                vr: *const $crate::fmi2::abi::Fmi2ValueReference, nvr: usize,
                value: *mut $crate::fmi2::abi::Fmi2Boolean) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetString(c: $crate::fmi2::abi::Fmi2Component, vr: *const $crate::fmi2::abi::Fmi2ValueReference,
                nvr: usize, value: *mut $crate::fmi2::abi::Fmi2String) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetReal(c: $crate::fmi2::abi::Fmi2Component, vr: *const $crate::fmi2::abi::Fmi2ValueReference,
                nvr: usize, value: *const $crate::fmi2::abi::Fmi2Real) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetInteger(c: $crate::fmi2::abi::Fmi2Component,
                vr: *const $crate::fmi2::abi::Fmi2ValueReference, nvr: usize,
                value: *const $crate::fmi2::abi::Fmi2Integer) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetBoolean(c: $crate::fmi2::abi::Fmi2Component,
                vr: *const $crate::fmi2::abi::Fmi2ValueReference, nvr: usize,
                value: *const $crate::fmi2::abi::Fmi2Boolean) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetString(c: $crate::fmi2::abi::Fmi2Component, vr: *const $crate::fmi2::abi::Fmi2ValueReference,
                nvr: usize, value: *const $crate::fmi2::abi::Fmi2String) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetFMUstate(c: $crate::fmi2::abi::Fmi2Component, FMUstate: *mut $crate::fmi2::abi::Fmi2FmuState)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetFMUstate(c: $crate::fmi2::abi::Fmi2Component, FMUstate: $crate::fmi2::abi::Fmi2FmuState)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2FreeFMUstate(c: $crate::fmi2::abi::Fmi2Component,
                FMUstate: *mut $crate::fmi2::abi::Fmi2FmuState) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SerializedFMUstateSize(c: $crate::fmi2::abi::Fmi2Component,
                FMUstate: $crate::fmi2::abi::Fmi2FmuState, size: *mut usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SerializeFMUstate(c: $crate::fmi2::abi::Fmi2Component,
                FMUstate: $crate::fmi2::abi::Fmi2FmuState, serializedState: *mut $crate::fmi2::abi::Fmi2Byte,
                size: usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2DeSerializeFMUstate(c: $crate::fmi2::abi::Fmi2Component,
                serializedState: *const $crate::fmi2::abi::Fmi2Byte, size: usize,
                FMUstate: *mut $crate::fmi2::abi::Fmi2FmuState) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetDirectionalDerivative(c: $crate::fmi2::abi::Fmi2Component,
                vUnknown_ref: *const $crate::fmi2::abi::Fmi2ValueReference, nUnknown: usize,
                vKnown_ref: *const $crate::fmi2::abi::Fmi2ValueReference, nKnown: usize,
                dvKnown: *const $crate::fmi2::abi::Fmi2Real, dvUnknown: *mut $crate::fmi2::abi::Fmi2Real)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2EnterEventMode(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2NewDiscreteStates(c: $crate::fmi2::abi::Fmi2Component,
                eventInfo: *mut $crate::fmi2::abi::Fmi2EventInfo) -> $crate::fmi2::abi::Fmi2Status;
            fmi2EnterContinuousTimeMode(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2CompletedIntegratorStep(c: $crate::fmi2::abi::Fmi2Component,
                noSetFMUStatePriorToCurrentPoint: $crate::fmi2::abi::Fmi2Boolean,
                enterEventMode: *mut $crate::fmi2::abi::Fmi2Boolean,
                terminateSimulation: *mut $crate::fmi2::abi::Fmi2Boolean) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetTime(c: $crate::fmi2::abi::Fmi2Component, time: $crate::fmi2::abi::Fmi2Real)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetContinuousStates(c: $crate::fmi2::abi::Fmi2Component, x: *const $crate::fmi2::abi::Fmi2Real,
                nx: usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetDerivatives(c: $crate::fmi2::abi::Fmi2Component, values: *mut $crate::fmi2::abi::Fmi2Real,
                nx: usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetEventIndicators(c: $crate::fmi2::abi::Fmi2Component,
                values: *mut $crate::fmi2::abi::Fmi2Real, ni: usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetContinuousStates(c: $crate::fmi2::abi::Fmi2Component,
                values: *mut $crate::fmi2::abi::Fmi2Real, nx: usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetNominalsOfContinuousStates(c: $crate::fmi2::abi::Fmi2Component,
                values: *mut $crate::fmi2::abi::Fmi2Real, nx: usize) -> $crate::fmi2::abi::Fmi2Status;
            fmi2SetRealInputDerivatives(c: $crate::fmi2::abi::Fmi2Component,
                vr: *const $crate::fmi2::abi::Fmi2ValueReference, nvr: usize,
                order: *const $crate::fmi2::abi::Fmi2Integer, value: *const $crate::fmi2::abi::Fmi2Real)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetRealOutputDerivatives(c: $crate::fmi2::abi::Fmi2Component,
                vr: *const $crate::fmi2::abi::Fmi2ValueReference, nvr: usize,
                order: *const $crate::fmi2::abi::Fmi2Integer, value: *mut $crate::fmi2::abi::Fmi2Real)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2DoStep(c: $crate::fmi2::abi::Fmi2Component, currentCommunicationPoint: $crate::fmi2::abi::Fmi2Real,
                communicationStepSize: $crate::fmi2::abi::Fmi2Real,
                noSetFMUStatePriorToCurrentPoint: $crate::fmi2::abi::Fmi2Boolean)
                -> $crate::fmi2::abi::Fmi2Status;
            fmi2CancelStep(c: $crate::fmi2::abi::Fmi2Component) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetStatus(c: $crate::fmi2::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::fmi2::abi::Fmi2Status) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetRealStatus(c: $crate::fmi2::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::fmi2::abi::Fmi2Real) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetIntegerStatus(c: $crate::fmi2::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::fmi2::abi::Fmi2Integer) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetBooleanStatus(c: $crate::fmi2::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::fmi2::abi::Fmi2Boolean) -> $crate::fmi2::abi::Fmi2Status;
            fmi2GetStringStatus(c: $crate::fmi2::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::fmi2::abi::Fmi2String) -> $crate::fmi2::abi::Fmi2Status;
        }
    };
}

/// The functions of [`export_fmi2!`](crate::export_fmi2) and
/// [`export_fmi3!`](crate::export_fmi3) that take pointers: each an `unsafe extern "C"`
/// function forwarding its arguments to the generic one of the same name in
/// `fmi_glue::<version>::abi`.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_forward {
    ($model:ty; $version:ident; $($name:ident($($arg:ident: $t:ty),* $(,)?) -> $ret:ty;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`, forwarded to `fmi_glue::",
                stringify!($version), "::abi::", stringify!($name), "` for `",
                stringify!($model), "`.")]
            ///
            /// # Safety
            /// The calling contract of this function in the FMI headers
            /// (`fmi2FunctionTypes.h`, `fmi3FunctionTypes.h`).
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $t),*) -> $ret {
                // SAFETY: the host's guarantees under the FMI contract are exactly the
                // contract of the generic function, passed on unchanged.
                unsafe { $crate::$version::abi::$name::<$model>($($arg),*) }
            }
        )*
    };
}
