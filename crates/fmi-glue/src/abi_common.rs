//! What the C layers of both versions ([`crate::fmi2::abi`], [`crate::fmi3::abi`]) share:
//! the instance behind an `fmi2Component` / `fmi3Instance` and the guard that resolves it,
//! instantiation's common checks, C strings and arrays, FMU-state boxes and the bodies of
//! the six FMU-state functions and of `SetDebugLogging` (the same in both versions but for
//! the C types of their arguments, which are ABI-identical: `void*`, `size_t`, `char`).
//!
//! Each version keeps what differs: its C types, its logger callback, its function table and
//! the magic number of its instances (an instance of one version passed to a function of the
//! other is refused like a foreign pointer).

use crate::error::Error;
use crate::fmu_state::{deserialize_state, serialize_state, FmuState};
use crate::instance::Instance;
use crate::logging::{Category, LogSink};
use crate::mode::{Function, Interface, Status};
use crate::FmuModel;
use core::ffi::{c_char, c_void, CStr};
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Marks a live [`StateBox`].
const STATE_MAGIC: u64 = 0x464d_4932_5354_4154; // "FMI2STAT"

/// The magic of a live instance of `M` made through the C layer whose own magic is `version`
/// (distinct per model and version: a component of another FMU in the same process, or of
/// the other version's functions, is refused).
const fn magic<M: FmuModel>(version: u64) -> u64 {
    version ^ u64::from_le_bytes(M::STATE_MAGIC)
}

/// What an `fmi2Component` / `fmi3Instance` points to.
#[repr(C)]
struct Component<M: FmuModel> {
    magic: u64,
    inst: Instance<M>,
}

/// What an `fmi2FMUstate` / `fmi3FMUState` points to.
#[repr(C)]
struct StateBox<S> {
    magic: u64,
    state: FmuState<S>,
}

/// The live component `c` of version `version`, or `None` for null or a pointer that does not
/// carry the magic of a live instance of `M` made by that version.
///
/// # Safety
/// `c` is null or, per the FMI contract, a pointer that this version's instantiation returned
/// and `FreeInstance` has not freed, used by one thread at a time.
unsafe fn resolve<'a, M: FmuModel>(c: *mut c_void, version: u64) -> Option<&'a mut Component<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the caller's contract a non-null pointer is a live, aligned `Component`
    // used by one thread at a time. The magic number (zeroed at free) is a defence in depth
    // against stale or foreign pointers, not a proof.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    (comp.magic == magic::<M>(version)).then_some(comp)
}

/// The guard of both versions: resolve `c` to its instance and run `body` through
/// [`Instance::call`]. A null pointer, or one that does not point to a live instance of this
/// FMU made by this version, is an Error (nothing can be logged without an instance). Runs
/// under `catch_unwind` as a whole: nothing unwinds into the host.
pub(crate) fn with_instance<M: FmuModel, F: Function>(
    c: *mut c_void,
    version: u64,
    func: F,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, Error>,
) -> Status {
    let run = || {
        // SAFETY: `c` is what the host passed as the instance, see `resolve`.
        match unsafe { resolve::<M>(c, version) } {
            Some(comp) => comp.inst.call(func, args, body),
            None => Status::Error,
        }
    };
    catch_unwind(AssertUnwindSafe(run)).unwrap_or(Status::Fatal)
}

/// What an instantiation function checked, in order: the instance name (non-empty), then
/// `checks` (the interface asked for, or why it is refused). Refused: the reason goes to
/// `log` as `"<func>: <why>"` and the result is null. Accepted: a new instance of `M` for the
/// interface, its call trace (`trace`) logged when debug logging is on, boxed with the magic
/// of `version`.
pub(crate) fn new_instance<M: FmuModel>(
    version: u64,
    func: impl Function,
    name: &str,
    log: LogSink,
    logging_on: bool,
    checks: impl FnOnce() -> Result<Interface, String>,
    trace: impl FnOnce() -> String,
) -> *mut c_void {
    let run = || -> *mut c_void {
        let refuse = |why: String| {
            log(
                Status::Error,
                Category::StatusError,
                &format!("{}: {why}", func.name()),
            );
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return refuse("the instance name is NULL or empty".into());
        }
        let interface = match checks() {
            Ok(i) => i,
            Err(why) => return refuse(why),
        };
        let inst = Instance::<M>::with_interface(name, log, logging_on, interface);
        inst.debug(Category::FmiCall, trace);
        Box::into_raw(Box::new(Component {
            magic: magic::<M>(version),
            inst,
        })) as *mut c_void
    };
    catch_unwind(AssertUnwindSafe(run)).unwrap_or(std::ptr::null_mut())
}

/// The check of an instantiation token (`fmi2Instantiate`'s GUID, `fmi3Instantiate*`'s
/// `instantiationToken`): `what` names the argument, `attribute` the modelDescription.xml
/// attribute it must equal.
pub(crate) fn check_token(
    given: Option<String>,
    expected: &str,
    what: &str,
    attribute: &str,
) -> Result<(), String> {
    match given {
        None => Err(format!("the {what} is NULL (expected {expected})")),
        Some(g) if g != expected => Err(format!(
            "wrong {what} {g}: this binary belongs to the modelDescription.xml with \
             {attribute} {expected}"
        )),
        Some(_) => Ok(()),
    }
}

/// `FreeInstance` of both versions: frees the instance and every FMU state it still owns.
/// Null or a pointer that is not a live instance of this version is ignored.
///
/// # Safety
/// `c` is null or comes from this version's instantiation and is not used afterwards.
pub(crate) unsafe fn free_instance<M: FmuModel>(c: *mut c_void, version: u64, func: impl Function) {
    let run = || {
        // SAFETY: see `resolve`.
        let Some(comp) = (unsafe { resolve::<M>(c, version) }) else {
            return;
        };
        comp.inst.call(func, String::new, |_| Ok(Status::Ok));
        for s in comp.inst.states.drain() {
            // SAFETY: registered addresses are live boxes this instance allocated.
            drop(unsafe { Box::from_raw(s as *mut StateBox<M::Snapshot>) });
        }
        comp.magic = 0;
        // SAFETY: `c` was allocated by `new_instance` with Box::into_raw and the host does not
        // use it after this call.
        drop(unsafe { Box::from_raw(c as *mut Component<M>) });
    };
    let _ = catch_unwind(AssertUnwindSafe(run));
}

/// A C string from Rust text (interior NULs become spaces).
pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("no interior NUL left")
}

/// Text of a C string, if not null.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string.
pub(crate) unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller guarantees a NUL-terminated string.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// A slice from a C array; null is allowed for an empty array and an error otherwise.
///
/// # Safety
/// When not null, `p` points to `n` initialized values valid for the call.
pub(crate) unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    what: &'static str,
) -> Result<&'a [T], Error> {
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
pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], Error> {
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

/// The arguments of a call with value references, for the call log.
pub(crate) fn vrs_text<T>(vr: *const T, nvr: usize) -> String {
    format!("vr={vr:p}, nvr={nvr}")
}

/// The answer of a get or set of a type the FMU has no variables of (`fmi2GetString`,
/// `fmi3GetFloat32`, ...): fine for no value reference, an error naming the first one
/// otherwise.
pub(crate) fn no_variables(vrs: &[u32], type_name: &'static str) -> Result<Status, Error> {
    match vrs.first() {
        None => Ok(Status::Ok),
        Some(&vr) => Err(Error::NoVariablesOfType { vr, type_name }),
    }
}

/// `SetDebugLogging` of both versions.
///
/// # Safety
/// `categories` holds `n` C strings (or is null when `n` is 0).
pub(crate) unsafe fn set_debug_logging<M: FmuModel>(
    inst: &mut Instance<M>,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Result<Status, Error> {
    // SAFETY: the caller passes n strings.
    let cats = unsafe { slice(categories, n, "categories[]") }?;
    let mut names = Vec::with_capacity(cats.len());
    for (i, p) in cats.iter().enumerate() {
        // SAFETY: each entry is a C string or null.
        names.push(unsafe { text(*p) }.ok_or(Error::NullCategory { index: i })?);
    }
    inst.set_debug_logging(on, &names)
}

/// The getters of a vector of the model equations of either version (`GetDerivatives` and
/// its kin): each a `pub unsafe fn` with the version's instance type `$c` and status type
/// `$status`, going through the `with_instance` guard of the module the macro is invoked in.
macro_rules! vector_getters {
    ($c:ty, $status:ty, $instantiate:literal;
     $($(#[$doc:meta])* $name:ident, $func:expr, $array:literal, $n:ident, $method:ident;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            #[doc = concat!("`c` comes from `", $instantiate, "`; the array holds `",
                stringify!($n), "` writable values (or is null when it is 0).")]
            pub unsafe fn $name<M: FmuModel>(c: $c, values: *mut f64, $n: usize) -> $status {
                with_instance::<M>(
                    c,
                    $func,
                    || format!("{}={values:p}, {}={}", $array, stringify!($n), $n),
                    |inst| {
                        // SAFETY: the caller passes n writable values.
                        let out = unsafe { $crate::abi_common::slice_mut(values, $n, $array) }?;
                        inst.$method(out)
                    },
                )
            }
        )*
    };
}
pub(crate) use vector_getters;

// -------------------------------------------------------------------------------------------
// FMU states.

/// The state `s` if this instance created it and has not freed it.
fn own_state<'a, M: FmuModel>(
    inst: &Instance<M>,
    s: *mut c_void,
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
/// new one and register it. A null slot is an error.
///
/// # Safety
/// `slot` is null or points to a writable FMU-state pointer.
unsafe fn put_state<M: FmuModel>(
    inst: &mut Instance<M>,
    slot: *mut *mut c_void,
    state: FmuState<M::Snapshot>,
) -> Result<(), Error> {
    if slot.is_null() {
        return Err(Error::NullArgument {
            argument: "FMUstate",
        });
    }
    // SAFETY: non-null, and the caller guarantees a valid, writable slot.
    let current = unsafe { *slot };
    if current.is_null() {
        let b = Box::into_raw(Box::new(StateBox {
            magic: STATE_MAGIC,
            state,
        }));
        inst.states.insert(b as usize);
        // SAFETY: as above.
        unsafe { *slot = b as *mut c_void };
    } else {
        own_state(inst, current)?.state = state;
    }
    Ok(())
}

/// `GetFMUState`: a new state in `*slot`, or the state already there (one of this
/// instance's) overwritten.
///
/// # Safety
/// `slot` is null or points to a writable FMU-state pointer.
pub(crate) unsafe fn get_state<M: FmuModel>(
    inst: &mut Instance<M>,
    slot: *mut *mut c_void,
) -> Result<Status, Error> {
    let state = inst.capture_state();
    // SAFETY: the caller's contract.
    unsafe { put_state(inst, slot, state) }?;
    Ok(Status::Ok)
}

/// `SetFMUState`: continue from a state of this instance.
pub(crate) fn set_state<M: FmuModel>(
    inst: &mut Instance<M>,
    s: *mut c_void,
) -> Result<Status, Error> {
    let state = own_state(inst, s)?.state.clone();
    inst.restore_state(&state)
}

/// `FreeFMUState`: frees `*slot` and sets it to null; a null slot or state is ignored.
///
/// # Safety
/// `slot` is null or points to an FMU-state pointer.
pub(crate) unsafe fn free_state<M: FmuModel>(
    inst: &mut Instance<M>,
    slot: *mut *mut c_void,
) -> Result<Status, Error> {
    if slot.is_null() {
        return Ok(Status::Ok);
    }
    // SAFETY: non-null, and the caller passes a valid slot.
    let s = unsafe { *slot };
    if s.is_null() {
        return Ok(Status::Ok);
    }
    own_state(inst, s)?;
    inst.states.remove(&(s as usize));
    // SAFETY: `s` was registered, so it is a live box of ours; it is unregistered now and the
    // slot is cleared, so it cannot be freed twice through this instance.
    drop(unsafe { Box::from_raw(s as *mut StateBox<M::Snapshot>) });
    // SAFETY: as above.
    unsafe { *slot = std::ptr::null_mut() };
    Ok(Status::Ok)
}

/// `SerializedFMUStateSize` (bytes).
///
/// # Safety
/// `size` is null or writable.
pub(crate) unsafe fn state_size<M: FmuModel>(
    inst: &mut Instance<M>,
    s: *mut c_void,
    size: *mut usize,
) -> Result<Status, Error> {
    let b = own_state(inst, s)?;
    if size.is_null() {
        return Err(Error::NullArgument { argument: "size" });
    }
    let n = serialize_state::<M>(&b.state).len();
    // SAFETY: non-null, and the host passes a writable size_t.
    unsafe { *size = n };
    Ok(Status::Ok)
}

/// `SerializeFMUState`: `size` (bytes) must be what `SerializedFMUStateSize` returned.
///
/// # Safety
/// `out` holds `size` writable bytes.
pub(crate) unsafe fn serialize<M: FmuModel>(
    inst: &mut Instance<M>,
    s: *mut c_void,
    out: *mut u8,
    size: usize,
) -> Result<Status, Error> {
    let b = own_state(inst, s)?;
    let bytes = serialize_state::<M>(&b.state);
    if size != bytes.len() {
        return Err(Error::StateSizeMismatch {
            given: size,
            actual: bytes.len(),
        });
    }
    // SAFETY: the host passes `size` writable bytes.
    let out = unsafe { slice_mut(out, size, "serializedState") }?;
    out.copy_from_slice(&bytes);
    Ok(Status::Ok)
}

/// `DeserializeFMUState`: a state of this instance from bytes written by any instance of this
/// FMU, of either version (header and checksum are checked).
///
/// # Safety
/// `bytes` holds `size` bytes; `slot` is null or points to a writable FMU-state pointer.
pub(crate) unsafe fn deserialize<M: FmuModel>(
    inst: &mut Instance<M>,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> Result<Status, Error> {
    if slot.is_null() {
        return Err(Error::NullArgument {
            argument: "FMUstate",
        });
    }
    // SAFETY: the host passes `size` readable bytes.
    let bytes = unsafe { slice(bytes, size, "serializedState") }?;
    let state = deserialize_state::<M>(bytes)?;
    // SAFETY: non-null, and the host passes a writable slot.
    unsafe { put_state(inst, slot, state) }?;
    Ok(Status::Ok)
}
