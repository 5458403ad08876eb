//! The 34 FMI 2.0 functions (25 common, 9 Co-Simulation), with the exact C signatures of
//! `fmi2FunctionTypes.h`, generic over the model, and [`export_fmi2!`](crate::export_fmi2),
//! which exports them under their C names from a model's cdylib. This module and nothing
//! else of an FMU built on this crate holds `unsafe` code; every block says why it is sound.
//!
//! Every function that takes an instance goes through one guard, [`with_instance`]: a null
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

use crate::fmu_state::{deserialize_state, serialize_state, FmuState};
use crate::instance::Instance;
use crate::logging::{Category, LogSink};
use crate::state::{Func, Status};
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
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, String>,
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
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but nvr = {n}"));
    }
    // SAFETY: non-null, and the caller guarantees n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array (see [`slice`]).
///
/// # Safety
/// When not null, `p` points to `n` writable values valid for the call, not aliased.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but nvr = {n}"));
    }
    // SAFETY: non-null, and the caller guarantees n writable, unaliased elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The state `s` if this instance created it and has not freed it.
fn own_state<'a, M: FmuModel>(
    inst: &Instance<M>,
    s: Fmi2FmuState,
) -> Result<&'a mut StateBox<M::Snapshot>, String> {
    if s.is_null() {
        return Err("the FMU state is NULL".into());
    }
    if !inst.states.contains(&(s as usize)) {
        return Err(format!(
            "{s:p} is not an FMU state of this instance (created by fmi2GetFMUstate or \
             fmi2DeSerializeFMUstate of instance `{}` and not freed)",
            inst.name()
        ));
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
) -> Result<(), String> {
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
                names.push(unsafe { text(*p) }.ok_or_else(|| format!("categories[{i}] is NULL"))?);
            }
            inst.set_debug_logging(loggingOn != 0, &names)
        },
    )
}

// -------------------------------------------------------------------------------------------
// Creation and destruction.

/// `fmi2Instantiate`: a Co-Simulation instance, or null (with a logged reason) for a null or
/// empty instance name, `fmi2ModelExchange` (or any other type), a wrong GUID or null
/// callbacks.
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
        match fmuType {
            FMI2_CO_SIMULATION => {}
            FMI2_MODEL_EXCHANGE => {
                return refuse(
                    "fmuType = fmi2ModelExchange, but this FMU implements Co-Simulation only"
                        .into(),
                )
            }
            other => return refuse(format!("fmuType = {other} is not an fmi2Type")),
        }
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
        let inst = Instance::<M>::new(&name, log, loggingOn != 0);
        inst.debug(Category::FmiCall, || {
            format!(
                "fmi2Instantiate(instanceName={name}, fmuType=fmi2CoSimulation, loggingOn={loggingOn})"
            )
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

/// `fmi2SetupExperiment` (the tolerance is ignored: fixed-step RK4).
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

/// `fmi2ExitInitializationMode`: builds the model and checks the design (keep-out,
/// f_g ≤ body weight).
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

// -------------------------------------------------------------------------------------------
// Getting and setting variable values.

fn vrs_text(vr: *const Fmi2ValueReference, nvr: usize) -> String {
    format!("vr={vr:p}, nvr={nvr}")
}

macro_rules! getter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $family:expr, $t:ty, $conv:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements (or are null
        /// when `nvr` is 0).
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> Fmi2Status {
            with_instance::<M>(c, $func, || vrs_text(vr, nvr), |inst| {
                // SAFETY: the caller passes nvr value references and nvr writable values.
                let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
                // SAFETY: as above.
                let out = unsafe { slice_mut(value, nvr, "value[]") }?;
                let conv = $conv;
                inst.get_values($family, vrs, |i, x| out[i] = conv(x))
            })
        }
    };
}

getter!(
    /// `fmi2GetReal`.
    fmi2GetReal, Func::GetReal, Family::Real, Fmi2Real, |x: f64| x
);
getter!(
    /// `fmi2GetInteger` (Integer and Enumeration variables).
    fmi2GetInteger, Func::GetInteger, Family::Integer, Fmi2Integer, |x: f64| x as Fmi2Integer
);
getter!(
    /// `fmi2GetBoolean`.
    fmi2GetBoolean, Func::GetBoolean, Family::Boolean, Fmi2Boolean,
    |x: f64| Fmi2Boolean::from(x != 0.0)
);

macro_rules! setter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $family:expr, $t:ty) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements (or are null
        /// when `nvr` is 0).
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> Fmi2Status {
            with_instance::<M>(c, $func, || vrs_text(vr, nvr), |inst| {
                // SAFETY: the caller passes nvr value references and nvr values.
                let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
                // SAFETY: as above.
                let vals = unsafe { slice(value, nvr, "value[]") }?;
                inst.set_values($family, vrs, vals)
            })
        }
    };
}

setter!(
    /// `fmi2SetReal` (parameters, inputs). Atomic: on error nothing changes.
    fmi2SetReal, Func::SetReal, Family::Real, Fmi2Real
);
setter!(
    /// `fmi2SetInteger` (Integer and Enumeration parameters).
    fmi2SetInteger, Func::SetInteger, Family::Integer, Fmi2Integer
);
setter!(
    /// `fmi2SetBoolean`.
    fmi2SetBoolean, Func::SetBoolean, Family::Boolean, Fmi2Boolean
);

/// The answer of `fmi2GetString`/`fmi2SetString`: fine for no value reference, an error
/// naming the first one otherwise (the FMU has no String variables).
fn no_string_variables(vrs: &[Fmi2ValueReference]) -> Result<Status, String> {
    match vrs.first() {
        None => Ok(Status::Ok),
        Some(v) => Err(format!(
            "value reference {v}: this FMU has no String variables"
        )),
    }
}

/// `fmi2GetString`: the FMU has no String variables, so any value reference is an error.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2GetString<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::GetString,
        || vrs_text(vr, nvr),
        |_| {
            // SAFETY: the caller passes nvr value references.
            let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
            // SAFETY: as above.
            unsafe { slice_mut(value, nvr, "value[]") }?;
            no_string_variables(vrs)
        },
    )
}

/// `fmi2SetString`: the FMU has no String variables, so any value reference is an error.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2SetString<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetString,
        || vrs_text(vr, nvr),
        |_| {
            // SAFETY: the caller passes nvr value references.
            let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
            // SAFETY: as above.
            unsafe { slice(value, nvr, "value[]") }?;
            no_string_variables(vrs)
        },
    )
}

// -------------------------------------------------------------------------------------------
// FMU state.

/// `fmi2GetFMUstate`: a new state in `*FMUstate`, or the state already there (one of this
/// instance's) overwritten.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `FMUstate` is null or points to a writable
/// `fmi2FMUstate`.
pub unsafe fn fmi2GetFMUstate<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::GetFmuState,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            if FMUstate.is_null() {
                return Err("the FMUstate argument is NULL".into());
            }
            let state = inst.capture_state();
            // SAFETY: non-null, and the host passes a writable slot.
            unsafe { put_state(inst, FMUstate, state) }?;
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SetFMUstate`: continue from a state of this instance.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: Fmi2Component, FMUstate: Fmi2FmuState) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetFmuState,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            let state = own_state(inst, FMUstate)?.state.clone();
            inst.restore_state(&state)
        },
    )
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to null; null is ignored.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `FMUstate` is null or points to an `fmi2FMUstate`.
pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::FreeFmuState,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            if FMUstate.is_null() {
                return Ok(Status::Ok);
            }
            // SAFETY: non-null, and the host passes a valid slot.
            let s = unsafe { *FMUstate };
            if s.is_null() {
                return Ok(Status::Ok);
            }
            own_state(inst, s)?;
            inst.states.remove(&(s as usize));
            // SAFETY: `s` was registered, so it is a live box of ours; it is unregistered now and
            // the slot is cleared, so it cannot be freed twice through this instance.
            drop(unsafe { Box::from_raw(s as *mut StateBox<M::Snapshot>) });
            // SAFETY: as above.
            unsafe { *FMUstate = std::ptr::null_mut() };
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `size` is null or writable.
pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SerializedFmuStateSize,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            let b = own_state(inst, FMUstate)?;
            if size.is_null() {
                return Err("the size argument is NULL".into());
            }
            let n = serialize_state::<M>(&b.state).len();
            // SAFETY: non-null, and the host passes a writable size_t.
            unsafe { *size = n };
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SerializeFMUstate`: `size` must be what `fmi2SerializedFMUstateSize` returned.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `serializedState` holds `size` writable bytes.
pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    serializedState: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SerializeFmuState,
        || format!("FMUstate={FMUstate:p}, size={size}"),
        |inst| {
            let b = own_state(inst, FMUstate)?;
            let bytes = serialize_state::<M>(&b.state);
            if size != bytes.len() {
                return Err(format!(
                "size = {size}, but the serialized state has {} bytes (fmi2SerializedFMUstateSize)",
                bytes.len()
            ));
            }
            // SAFETY: the host passes `size` writable bytes.
            let out = unsafe { slice_mut(serializedState.cast::<u8>(), size, "serializedState") }?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        },
    )
}

/// `fmi2DeSerializeFMUstate`: a state of this instance from bytes written by any instance of
/// this FMU (header and checksum are checked).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `serializedState` holds `size` bytes; `FMUstate` points
/// to a writable `fmi2FMUstate`.
pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: Fmi2Component,
    serializedState: *const Fmi2Byte,
    size: usize,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::DeSerializeFmuState,
        || format!("size={size}, FMUstate={FMUstate:p}"),
        |inst| {
            if FMUstate.is_null() {
                return Err("the FMUstate argument is NULL".into());
            }
            // SAFETY: the host passes `size` readable bytes.
            let bytes = unsafe { slice(serializedState.cast::<u8>(), size, "serializedState") }?;
            let state = deserialize_state::<M>(bytes)?;
            // SAFETY: non-null, and the host passes a writable slot.
            unsafe { put_state(inst, FMUstate, state) }?;
            Ok(Status::Ok)
        },
    )
}

// -------------------------------------------------------------------------------------------
// Not supported (capability flags false): fmi2Error with a message.

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative = false).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: Fmi2Component,
    vUnknown_ref: *const Fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const Fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const Fmi2Real,
    dvUnknown: *mut Fmi2Real,
) -> Fmi2Status {
    let _ = (vUnknown_ref, vKnown_ref, dvKnown, dvUnknown);
    with_instance::<M>(
        c,
        Func::GetDirectionalDerivative,
        || format!("nUnknown={nUnknown}, nKnown={nKnown}"),
        |_| Err("not supported: providesDirectionalDerivative = false".into()),
    )
}

/// `fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs = false).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    let _ = (order, value);
    with_instance::<M>(
        c,
        Func::SetRealInputDerivatives,
        || vrs_text(vr, nvr),
        |_| {
            Err(
                "not supported: canInterpolateInputs = false (inputs are held over each step)"
                    .into(),
            )
        },
    )
}

/// `fmi2GetRealOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    let _ = (order, value);
    with_instance::<M>(
        c,
        Func::GetRealOutputDerivatives,
        || vrs_text(vr, nvr),
        |_| Err("not supported: maxOutputDerivativeOrder = 0".into()),
    )
}

/// `fmi2CancelStep`: only legal while a step is in progress, which never happens
/// (`fmi2DoStep` is synchronous), so it is always an illegal call.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2CancelStep<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, Func::CancelStep, String::new, |_| {
        Err("fmi2DoStep never returns fmi2Pending, so there is no step to cancel".into())
    })
}

// -------------------------------------------------------------------------------------------
// Co-Simulation: stepping and status.

/// `fmi2DoStep`: simulate from `currentCommunicationPoint` (± 1e-9·max(1, |t|)) to
/// `currentCommunicationPoint + communicationStepSize`. A divergence is `fmi2Discard`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: Fmi2Component,
    currentCommunicationPoint: Fmi2Real,
    communicationStepSize: Fmi2Real,
    noSetFMUStatePriorToCurrentPoint: Fmi2Boolean,
) -> Fmi2Status {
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
        |inst| inst.do_step(currentCommunicationPoint, communicationStepSize),
    )
}

fn kind_name(s: c_int) -> String {
    match s {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus".into(),
        FMI2_PENDING_STATUS => "fmi2PendingStatus".into(),
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime".into(),
        FMI2_TERMINATED => "fmi2Terminated".into(),
        other => format!("fmi2StatusKind {other}"),
    }
}

/// A status kind this function cannot deliver: `fmi2Discard` with an explanation.
fn no_status<M: FmuModel>(inst: &Instance<M>, func: Func, s: c_int) -> Result<Status, String> {
    inst.report(
        Status::Discard,
        Category::StatusWarning,
        &format!(
            "{}: {} is not available (the FMU steps synchronously; fmi2GetRealStatus gives \
             fmi2LastSuccessfulTime, fmi2GetBooleanStatus gives fmi2Terminated)",
            func.name(),
            kind_name(s)
        ),
    );
    Ok(Status::Discard)
}

macro_rules! status_fn {
    ($(#[$doc:meta])* $name:ident, $func:expr, $t:ty, |$inst:ident, $s:ident| $get:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi2Instantiate`; `value` is null or writable.
        pub unsafe fn $name<M: FmuModel>(c: Fmi2Component, s: c_int, value: *mut $t) -> Fmi2Status {
            with_instance::<M>(c, $func, || kind_name(s), |$inst| {
                if value.is_null() {
                    return Err("the value argument is NULL".into());
                }
                let $s = s;
                let got: Option<$t> = $get;
                match got {
                    Some(v) => {
                        // SAFETY: non-null, and the host passes a writable value.
                        unsafe { *value = v };
                        Ok(Status::Ok)
                    }
                    None => no_status($inst, $func, s),
                }
            })
        }
    };
}

status_fn!(
    /// `fmi2GetStatus`: nothing to report (no asynchronous steps): `fmi2Discard`.
    fmi2GetStatus, Func::GetStatus, Fmi2Status, |inst, s| { let _ = (&inst, s); None }
);
status_fn!(
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    fmi2GetRealStatus, Func::GetRealStatus, Fmi2Real,
    |inst, s| (s == FMI2_LAST_SUCCESSFUL_TIME).then(|| inst.last_successful_time())
);
status_fn!(
    /// `fmi2GetIntegerStatus`: no integer status kinds: `fmi2Discard`.
    fmi2GetIntegerStatus, Func::GetIntegerStatus, Fmi2Integer, |inst, s| { let _ = (&inst, s); None }
);
status_fn!(
    /// `fmi2GetBooleanStatus`: `fmi2Terminated` (true once the simulation diverged).
    fmi2GetBooleanStatus, Func::GetBooleanStatus, Fmi2Boolean,
    |inst, s| (s == FMI2_TERMINATED).then(|| Fmi2Boolean::from(inst.terminated()))
);
status_fn!(
    /// `fmi2GetStringStatus`: no string status (`fmi2PendingStatus` needs asynchronous
    /// steps): `fmi2Discard`.
    fmi2GetStringStatus, Func::GetStringStatus, Fmi2String, |inst, s| { let _ = (&inst, s); None }
);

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
