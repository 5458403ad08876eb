//! The 75 FMI 3.0 functions of `fmi3Functions.h`, with the exact C signatures of
//! `fmi3FunctionTypes.h`, generic over the model, and [`export_fmi3!`](crate::export_fmi3),
//! which exports them under their C names from a model's cdylib (beside the FMI 2.0 ones:
//! the names do not clash). With the FMI 2.0 layer ([`crate::fmi2::abi`]) the only `unsafe`
//! code of an FMU built on this crate; every block says why it is sound.
//!
//! Every function that takes an instance goes through one guard, `with_instance` (the one of
//! FMI 2.0, with this version's magic number): a null or foreign instance pointer is refused,
//! then [`Instance::call`] checks the state machine ([`Func`]'s masks), runs the body under
//! `catch_unwind`, logs and maps the result to an `fmi3Status`. Nothing panics across the C
//! ABI and nothing aborts the host.
//!
//! Files: [`lifecycle`] (version, logging, instantiation, initialization, termination),
//! [`values`] (get and set of every type), [`states`] (FMU states), [`model_exchange`]
//! (continuous states, events), [`step`] (Co-Simulation and what is not supported).
//!
//! `fmi3Boolean` is C99 `bool`, one byte, which Rust's `bool` matches; the Boolean arrays a
//! host passes in are read as bytes (any non-zero byte is true), so that a byte other than 0
//! or 1 is not undefined behaviour. C enumerations given to the FMU (none are: every
//! `fmi3DependencyKind` and `fmi3IntervalQualifier` is an output) would be `c_int`.
#![allow(non_snake_case)]
// The argument lists are those of fmi3FunctionTypes.h, up to 12 arguments.
#![allow(clippy::too_many_arguments)]

use super::Func;
use crate::abi_common::{self, c_string, no_variables, slice, slice_mut, text, vrs_text};
use crate::error::Error;
use crate::instance::Instance;
use crate::logging::{Category, LogSink};
use crate::mode::{Interface, Status};
use crate::variables::Family;
use crate::FmuModel;
use core::ffi::{c_char, c_int, c_void};

/// `fmi3Instance`.
pub type Fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`.
pub type Fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`.
pub type Fmi3FmuState = *mut c_void;
/// `fmi3ValueReference` (`uint32_t`).
pub type Fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type Fmi3Float32 = f32;
/// `fmi3Float64`.
pub type Fmi3Float64 = f64;
/// `fmi3Int8`.
pub type Fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type Fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type Fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type Fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type Fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type Fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type Fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type Fmi3UInt64 = u64;
/// `fmi3Boolean` (C99 `bool`).
pub type Fmi3Boolean = bool;
/// `fmi3Char`.
pub type Fmi3Char = c_char;
/// `fmi3String`.
pub type Fmi3String = *const Fmi3Char;
/// `fmi3Byte`.
pub type Fmi3Byte = u8;
/// `fmi3Binary`.
pub type Fmi3Binary = *const Fmi3Byte;
/// `fmi3Clock` (C99 `bool`).
pub type Fmi3Clock = bool;
/// `fmi3Status` as returned to C (a C enumeration: `int`).
pub type Fmi3Status = c_int;
/// `fmi3DependencyKind` (a C enumeration: `int`).
pub type Fmi3DependencyKind = c_int;
/// `fmi3IntervalQualifier` (a C enumeration: `int`).
pub type Fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback`: no variadic arguments, the message is the text itself.
pub type Fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: Fmi3InstanceEnvironment,
        status: Fmi3Status,
        category: Fmi3String,
        message: Fmi3String,
    ),
>;

/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate = false`).
pub type Fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: Fmi3InstanceEnvironment,
        intermediateUpdateTime: Fmi3Float64,
        intermediateVariableSetRequested: Fmi3Boolean,
        intermediateVariableGetAllowed: Fmi3Boolean,
        intermediateStepFinished: Fmi3Boolean,
        canReturnEarly: Fmi3Boolean,
        earlyReturnRequested: *mut Fmi3Boolean,
        earlyReturnTime: *mut Fmi3Float64,
    ),
>;

/// `fmi3ClockUpdateCallback` (Scheduled Execution: never called).
pub type Fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: Fmi3InstanceEnvironment)>;

/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (Scheduled Execution:
/// never called).
pub type Fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;

/// The magic number of this version's instances ("FMI3INST"): a pointer from
/// `fmi2Instantiate` given to an `fmi3*` function is refused like a foreign one.
const FMI3: u64 = 0x464d_4933_494e_5354;

/// A logger bound to the host's callback and environment (FMI 3.0 passes no instance name:
/// the environment identifies the instance).
fn sink(logger: Fmi3LogMessageCallback, env: Fmi3InstanceEnvironment) -> LogSink {
    Box::new(move |status: Status, category: Category, text: &str| {
        let Some(log) = logger else { return };
        let text = c_string(text);
        let category = c_string(category.name());
        // SAFETY: `log` is the host's fmi3LogMessageCallback, called with the environment it
        // gave us and NUL-terminated strings that outlive the call (the host copies what it
        // keeps). The callback is not variadic: the text is never a format string.
        unsafe { log(env, status as Fmi3Status, category.as_ptr(), text.as_ptr()) }
    })
}

/// The guard (`abi_common::with_instance` with this version's magic): resolve `c` to its
/// instance and run `body` through [`Instance::call`]. A null pointer, or one that does not
/// point to a live FMI 3.0 instance of this FMU, is `fmi3Error`.
fn with_instance<M: FmuModel>(
    c: Fmi3Instance,
    func: Func,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, Error>,
) -> Fmi3Status {
    abi_common::with_instance(c, FMI3, func, args, body) as Fmi3Status
}

/// An output argument: `*p = v`, or an error naming the argument when `p` is null.
///
/// # Safety
/// `p` is null or points to a writable `T`.
unsafe fn put<T>(p: *mut T, v: T, argument: &'static str) -> Result<(), Error> {
    if p.is_null() {
        return Err(Error::NullArgument { argument });
    }
    // SAFETY: non-null, and the host passes a writable value.
    unsafe { p.write(v) };
    Ok(())
}

/// Null output pointers, by argument name: the first one found is the error.
fn non_null(args: &[(&'static str, bool)]) -> Result<(), Error> {
    match args.iter().find(|(_, null)| *null) {
        Some((argument, _)) => Err(Error::NullArgument { argument }),
        None => Ok(()),
    }
}

/// `nValues` must equal `nValueReferences` (every variable is a scalar).
fn check_counts(nvr: usize, n_values: usize) -> Result<(), Error> {
    if nvr == n_values {
        Ok(())
    } else {
        Err(Error::ValueCountMismatch {
            n_value_references: nvr,
            n_values,
        })
    }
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
