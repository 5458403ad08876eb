//! The 44 FMI 2.0 functions (25 common, 10 Model Exchange, 9 Co-Simulation), with the exact
//! C signatures of `fmi2FunctionTypes.h`, generic over the model, and
//! [`export_fmi2!`](crate::export_fmi2), which exports them under their C names from a
//! model's cdylib. This module (with its files: [`lifecycle`], [`values`], [`states`],
//! [`step`], [`model_exchange`], `export`) and the FMI 3.0 one ([`crate::fmi3::abi`]) are the
//! only ones of an FMU built on this crate that hold `unsafe` code (the macro's expansion is
//! written here too); every block says why it is sound.
//!
//! Every function that takes an instance goes through one guard, `with_instance`: a null
//! or foreign instance pointer is refused, then [`Instance::call`] checks the state machine,
//! runs the body under `catch_unwind`, logs and maps the result to an `fmi2Status`. Nothing
//! panics across the C ABI and nothing aborts the host. The guard, the instance and FMU-state
//! boxes, C strings and arrays are shared with FMI 3.0 (`crate::abi_common`); this module
//! keeps the FMI 2.0 types, the variadic logger and the `fmi2*` functions.
//!
//! Enumerations coming from C (`fmi2Type`, `fmi2StatusKind`) are taken as `c_int` so that an
//! out-of-range value is an error, not undefined behaviour.
//!
//! C types come from `core::ffi`, not `libc`: `core::ffi::c_int`, `c_uint`, `c_char` and
//! `c_void` are the very types `libc` re-exports, so the ABI is the same and no dependency is
//! needed.
#![allow(non_snake_case)]

use super::Func;
use crate::abi_common::{self, c_string, no_variables, slice, slice_mut, text, vrs_text};
use crate::error::Error;
use crate::instance::Instance;
use crate::logging::{Category, LogSink};
use crate::mode::{Function, Interface, Status};
use crate::variables::Family;
use crate::FmuModel;
use core::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`.
pub type Fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type Fmi2Real = f64;
/// `fmi2Integer`.
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0).
pub type Fmi2Boolean = c_int;
/// `fmi2String`.
pub type Fmi2String = *const c_char;
/// `fmi2Byte`.
pub type Fmi2Byte = c_char;
/// `fmi2Status` as returned to C.
pub type Fmi2Status = c_int;

/// `fmi2CallbackLogger`: a C variadic function; the FMU always passes `"%s"` as the message
/// and the text as the one variadic argument, so no text is ever used as a format string.
pub type Fmi2CallbackLogger = unsafe extern "C" fn(
    Fmi2ComponentEnvironment,
    Fmi2String,
    Fmi2Status,
    Fmi2String,
    Fmi2String,
    ...
);

/// `fmi2CallbackFunctions` (FMI 2.0.1 layout, without `const` fields).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    /// Logger (may be null: then nothing is logged).
    pub logger: Option<Fmi2CallbackLogger>,
    /// Not used: the FMU allocates with Rust's allocator (canNotUseMemoryManagementFunctions).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// Not used (see `allocate_memory`).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// Not used: `fmi2DoStep` never returns `fmi2Pending`.
    pub step_finished: Option<unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status)>,
    /// Passed back to the logger.
    pub component_environment: Fmi2ComponentEnvironment,
}

const FMI2_MODEL_EXCHANGE: c_int = 0;
const FMI2_CO_SIMULATION: c_int = 1;
const FMI2_DO_STEP_STATUS: c_int = 0;
const FMI2_PENDING_STATUS: c_int = 1;
const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
const FMI2_TERMINATED: c_int = 3;

/// The magic number of this version's instances ("FMI2INST"): a pointer from
/// `fmi3Instantiate*` given to an `fmi2*` function is refused like a foreign one.
const FMI2: u64 = 0x464d_4932_494e_5354;

/// A logger bound to the host's callback, environment and instance name.
fn sink(
    logger: Option<Fmi2CallbackLogger>,
    env: Fmi2ComponentEnvironment,
    instance_name: &str,
) -> LogSink {
    let name = c_string(instance_name);
    Box::new(move |status: Status, category: Category, text: &str| {
        let Some(log) = logger else { return };
        let text = c_string(text);
        let category = c_string(category.name());
        // SAFETY: `log` is the host's fmi2CallbackLogger, called with the environment it gave
        // us and NUL-terminated strings that outlive the call. The message argument is the
        // literal "%s" and the text is passed as its variadic argument, so the text is never
        // interpreted as a format string.
        unsafe {
            log(
                env,
                name.as_ptr(),
                status as Fmi2Status,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        }
    })
}

/// The guard ([`abi_common::with_instance`] for this version): resolve `c` to its instance
/// and run `body` through [`Instance::call`]. A null pointer, or one that does not point to a
/// live FMI 2.0 instance of this FMU, is `fmi2Error`.
fn with_instance<M: FmuModel>(
    c: Fmi2Component,
    func: Func,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, Error>,
) -> Fmi2Status {
    abi_common::with_instance(c, FMI2, func, args, body) as Fmi2Status
}

mod export;
pub mod lifecycle;
pub mod model_exchange;
pub mod states;
pub mod step;
pub mod values;

pub use lifecycle::*;
pub use model_exchange::*;
pub use states::*;
pub use step::*;
pub use values::*;
