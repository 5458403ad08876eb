//! [`export_fmi2!`](crate::export_fmi2): the 34 functions under their C names in a cdylib.

// -------------------------------------------------------------------------------------------
// Exports.

/// Exports the 34 FMI 2.0 functions of a model from the cdylib it is invoked in:
/// `fmi2_glue::export_fmi2!(MyModel);` expands to `#[no_mangle] pub extern "C" fn fmi2*`,
/// each a one-line call of the generic function of [`crate::abi`] for `MyModel`.
///
/// `#[no_mangle]` and the forwarding `unsafe` blocks count as unsafe code: invoke the macro
/// in one module with `#[allow(unsafe_code)]` and nothing else in it.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// `fmi2GetTypesPlatform`: "default".
        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::core::ffi::c_char {
            $crate::abi::fmi2GetTypesPlatform()
        }

        /// `fmi2GetVersion`: "2.0".
        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::core::ffi::c_char {
            $crate::abi::fmi2GetVersion()
        }

        $crate::__export_fmi2_forward! { $model;
            fmi2SetDebugLogging(c: $crate::abi::Fmi2Component, loggingOn: $crate::abi::Fmi2Boolean,
                nCategories: usize, categories: *const $crate::abi::Fmi2String)
                -> $crate::abi::Fmi2Status;
            fmi2Instantiate(instanceName: $crate::abi::Fmi2String, fmuType: ::core::ffi::c_int,
                fmuGUID: $crate::abi::Fmi2String, fmuResourceLocation: $crate::abi::Fmi2String,
                functions: *const $crate::abi::Fmi2CallbackFunctions,
                visible: $crate::abi::Fmi2Boolean, loggingOn: $crate::abi::Fmi2Boolean)
                -> $crate::abi::Fmi2Component;
            fmi2FreeInstance(c: $crate::abi::Fmi2Component) -> ();
            fmi2SetupExperiment(c: $crate::abi::Fmi2Component,
                toleranceDefined: $crate::abi::Fmi2Boolean, tolerance: $crate::abi::Fmi2Real,
                startTime: $crate::abi::Fmi2Real, stopTimeDefined: $crate::abi::Fmi2Boolean,
                stopTime: $crate::abi::Fmi2Real) -> $crate::abi::Fmi2Status;
            fmi2EnterInitializationMode(c: $crate::abi::Fmi2Component) -> $crate::abi::Fmi2Status;
            fmi2ExitInitializationMode(c: $crate::abi::Fmi2Component) -> $crate::abi::Fmi2Status;
            fmi2Terminate(c: $crate::abi::Fmi2Component) -> $crate::abi::Fmi2Status;
            fmi2Reset(c: $crate::abi::Fmi2Component) -> $crate::abi::Fmi2Status;
            fmi2GetReal(c: $crate::abi::Fmi2Component, vr: *const $crate::abi::Fmi2ValueReference,
                nvr: usize, value: *mut $crate::abi::Fmi2Real) -> $crate::abi::Fmi2Status;
            fmi2GetInteger(c: $crate::abi::Fmi2Component,
                vr: *const $crate::abi::Fmi2ValueReference, nvr: usize,
                value: *mut $crate::abi::Fmi2Integer) -> $crate::abi::Fmi2Status;
            fmi2GetBoolean(c: $crate::abi::Fmi2Component,
                vr: *const $crate::abi::Fmi2ValueReference, nvr: usize,
                value: *mut $crate::abi::Fmi2Boolean) -> $crate::abi::Fmi2Status;
            fmi2GetString(c: $crate::abi::Fmi2Component, vr: *const $crate::abi::Fmi2ValueReference,
                nvr: usize, value: *mut $crate::abi::Fmi2String) -> $crate::abi::Fmi2Status;
            fmi2SetReal(c: $crate::abi::Fmi2Component, vr: *const $crate::abi::Fmi2ValueReference,
                nvr: usize, value: *const $crate::abi::Fmi2Real) -> $crate::abi::Fmi2Status;
            fmi2SetInteger(c: $crate::abi::Fmi2Component,
                vr: *const $crate::abi::Fmi2ValueReference, nvr: usize,
                value: *const $crate::abi::Fmi2Integer) -> $crate::abi::Fmi2Status;
            fmi2SetBoolean(c: $crate::abi::Fmi2Component,
                vr: *const $crate::abi::Fmi2ValueReference, nvr: usize,
                value: *const $crate::abi::Fmi2Boolean) -> $crate::abi::Fmi2Status;
            fmi2SetString(c: $crate::abi::Fmi2Component, vr: *const $crate::abi::Fmi2ValueReference,
                nvr: usize, value: *const $crate::abi::Fmi2String) -> $crate::abi::Fmi2Status;
            fmi2GetFMUstate(c: $crate::abi::Fmi2Component, FMUstate: *mut $crate::abi::Fmi2FmuState)
                -> $crate::abi::Fmi2Status;
            fmi2SetFMUstate(c: $crate::abi::Fmi2Component, FMUstate: $crate::abi::Fmi2FmuState)
                -> $crate::abi::Fmi2Status;
            fmi2FreeFMUstate(c: $crate::abi::Fmi2Component,
                FMUstate: *mut $crate::abi::Fmi2FmuState) -> $crate::abi::Fmi2Status;
            fmi2SerializedFMUstateSize(c: $crate::abi::Fmi2Component,
                FMUstate: $crate::abi::Fmi2FmuState, size: *mut usize) -> $crate::abi::Fmi2Status;
            fmi2SerializeFMUstate(c: $crate::abi::Fmi2Component,
                FMUstate: $crate::abi::Fmi2FmuState, serializedState: *mut $crate::abi::Fmi2Byte,
                size: usize) -> $crate::abi::Fmi2Status;
            fmi2DeSerializeFMUstate(c: $crate::abi::Fmi2Component,
                serializedState: *const $crate::abi::Fmi2Byte, size: usize,
                FMUstate: *mut $crate::abi::Fmi2FmuState) -> $crate::abi::Fmi2Status;
            fmi2GetDirectionalDerivative(c: $crate::abi::Fmi2Component,
                vUnknown_ref: *const $crate::abi::Fmi2ValueReference, nUnknown: usize,
                vKnown_ref: *const $crate::abi::Fmi2ValueReference, nKnown: usize,
                dvKnown: *const $crate::abi::Fmi2Real, dvUnknown: *mut $crate::abi::Fmi2Real)
                -> $crate::abi::Fmi2Status;
            fmi2SetRealInputDerivatives(c: $crate::abi::Fmi2Component,
                vr: *const $crate::abi::Fmi2ValueReference, nvr: usize,
                order: *const $crate::abi::Fmi2Integer, value: *const $crate::abi::Fmi2Real)
                -> $crate::abi::Fmi2Status;
            fmi2GetRealOutputDerivatives(c: $crate::abi::Fmi2Component,
                vr: *const $crate::abi::Fmi2ValueReference, nvr: usize,
                order: *const $crate::abi::Fmi2Integer, value: *mut $crate::abi::Fmi2Real)
                -> $crate::abi::Fmi2Status;
            fmi2DoStep(c: $crate::abi::Fmi2Component, currentCommunicationPoint: $crate::abi::Fmi2Real,
                communicationStepSize: $crate::abi::Fmi2Real,
                noSetFMUStatePriorToCurrentPoint: $crate::abi::Fmi2Boolean)
                -> $crate::abi::Fmi2Status;
            fmi2CancelStep(c: $crate::abi::Fmi2Component) -> $crate::abi::Fmi2Status;
            fmi2GetStatus(c: $crate::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::abi::Fmi2Status) -> $crate::abi::Fmi2Status;
            fmi2GetRealStatus(c: $crate::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::abi::Fmi2Real) -> $crate::abi::Fmi2Status;
            fmi2GetIntegerStatus(c: $crate::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::abi::Fmi2Integer) -> $crate::abi::Fmi2Status;
            fmi2GetBooleanStatus(c: $crate::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::abi::Fmi2Boolean) -> $crate::abi::Fmi2Status;
            fmi2GetStringStatus(c: $crate::abi::Fmi2Component, s: ::core::ffi::c_int,
                value: *mut $crate::abi::Fmi2String) -> $crate::abi::Fmi2Status;
        }
    };
}

/// The 32 functions of [`export_fmi2!`](crate::export_fmi2) that take pointers: each an
/// `unsafe extern "C"` function forwarding its arguments to the generic one of the same name.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_forward {
    ($model:ty; $($name:ident($($arg:ident: $t:ty),* $(,)?) -> $ret:ty;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`, forwarded to `fmi2_glue::abi::",
                stringify!($name), "` for `", stringify!($model), "`.")]
            ///
            /// # Safety
            /// The FMI 2.0 calling contract of this function (`fmi2FunctionTypes.h`).
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $t),*) -> $ret {
                // SAFETY: the host's guarantees under the FMI 2.0 contract are exactly the
                // contract of the generic function, passed on unchanged.
                unsafe { $crate::abi::$name::<$model>($($arg),*) }
            }
        )*
    };
}
