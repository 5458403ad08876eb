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
//! panics across the C ABI and nothing aborts the host.
//!
//! Enumerations coming from C (`fmi2Type`, `fmi2StatusKind`) are taken as `c_int` so that an
//! out-of-range value is an error, not undefined behaviour.
//!
//! C types come from `core::ffi`, not `libc`: `core::ffi::c_int`, `c_uint`, `c_char` and
//! `c_void` are the very types `libc` re-exports, so the ABI is the same and no dependency is
//! needed.
#![allow(non_snake_case)]

use super::Func;
use crate::error::Error;
use crate::fmu_state::{deserialize_state, serialize_state, FmuState};
use crate::instance::Instance;
use crate::logging::{Category, LogSink};
use crate::mode::{Function, Interface, Status};
use crate::variables::Family;
use crate::FmuModel;
use core::ffi::{c_char, c_int, c_uint, c_void, CStr};
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};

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

/// Marks a live [`Component`]; zeroed when it is freed.
const MAGIC: u64 = 0x464d_4932_494e_5354; // "FMI2INST"
/// Marks a live [`StateBox`].
const STATE_MAGIC: u64 = 0x464d_4932_5354_4154; // "FMI2STAT"

/// The magic of a live instance of `M` (distinct per model: a component of another FMU in
/// the same process is refused).
const fn magic<M: FmuModel>() -> u64 {
    MAGIC ^ u64::from_le_bytes(M::STATE_MAGIC)
}

/// What an `fmi2Component` points to.
#[repr(C)]
struct Component<M: FmuModel> {
    magic: u64,
    inst: Instance<M>,
}

/// What an `fmi2FMUstate` points to.
#[repr(C)]
struct StateBox<S> {
    magic: u64,
    state: FmuState<S>,
}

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

/// A C string from Rust text (interior NULs become spaces).
fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("no interior NUL left")
}

/// Text of a C string, if not null.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string.
unsafe fn text(p: Fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller guarantees a NUL-terminated string.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// The guard: resolve `c` to its instance and run `body` through [`Instance::call`]. A null
/// pointer, or one that does not point to a live instance of this FMU, is `fmi2Error`
/// (nothing can be logged without an instance). Runs under `catch_unwind` as a whole.
fn with_instance<M: FmuModel>(
    c: Fmi2Component,
    func: Func,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, Error>,
) -> Fmi2Status {
    let run = || {
        if c.is_null() {
            return Status::Error;
        }
        // SAFETY: per the FMI contract a non-null fmi2Component passed to the FMU is one that
        // fmi2Instantiate returned and fmi2FreeInstance has not freed, i.e. a live, aligned
        // `Component`, used by one thread at a time. The magic number (zeroed at free) is a
        // defence in depth against stale or foreign pointers, not a proof.
        let comp = unsafe { &mut *(c as *mut Component<M>) };
        if comp.magic != magic::<M>() {
            return Status::Error;
        }
        comp.inst.call(func, args, body)
    };
    catch_unwind(AssertUnwindSafe(run)).unwrap_or(Status::Fatal) as Fmi2Status
}

/// A slice from a C array; null is allowed for an empty array and an error otherwise.
///
/// # Safety
/// When not null, `p` points to `n` initialized values valid for the call.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &'static str) -> Result<&'a [T], Error> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Error::NullArray {
            array: what,
            len: n,
        });
    }
    // SAFETY: non-null, and the caller guarantees n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array (see [`slice`]).
///
/// # Safety
/// When not null, `p` points to `n` writable values valid for the call, not aliased.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &'static str) -> Result<&'a mut [T], Error> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Error::NullArray {
            array: what,
            len: n,
        });
    }
    // SAFETY: non-null, and the caller guarantees n writable, unaliased elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The state `s` if this instance created it and has not freed it.
fn own_state<'a, M: FmuModel>(
    inst: &Instance<M>,
    s: Fmi2FmuState,
) -> Result<&'a mut StateBox<M::Snapshot>, Error> {
    if s.is_null() {
        return Err(Error::NullState);
    }
    if !inst.states.contains(&(s as usize)) {
        return Err(Error::ForeignState {
            address: s as usize,
            instance: inst.name().to_string(),
        });
    }
    // SAFETY: the address is in the instance's registry, so it is a live `StateBox` that this
    // instance allocated with Box::into_raw and has not freed; the FMI contract gives the
    // calling thread exclusive use of the instance and its states during the call.
    let b = unsafe { &mut *(s as *mut StateBox<M::Snapshot>) };
    debug_assert_eq!(b.magic, STATE_MAGIC);
    Ok(b)
}

/// Store `state` in `*slot`: overwrite the state there if it is one of ours, else allocate a
/// new one and register it.
///
/// # Safety
/// `slot` is not null and points to a writable `fmi2FMUstate`.
unsafe fn put_state<M: FmuModel>(
    inst: &mut Instance<M>,
    slot: *mut Fmi2FmuState,
    state: FmuState<M::Snapshot>,
) -> Result<(), Error> {
    // SAFETY: the caller guarantees a valid, writable slot.
    let current = unsafe { *slot };
    if current.is_null() {
        let b = Box::into_raw(Box::new(StateBox {
            magic: STATE_MAGIC,
            state,
        }));
        inst.states.insert(b as usize);
        // SAFETY: as above.
        unsafe { *slot = b as Fmi2FmuState };
    } else {
        own_state(inst, current)?.state = state;
    }
    Ok(())
}

/// The arguments of a call with value references, for the call log.
fn vrs_text(vr: *const Fmi2ValueReference, nvr: usize) -> String {
    format!("vr={vr:p}, nvr={nvr}")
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
