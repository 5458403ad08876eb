//! Everything of the host that is `unsafe`: the FMI 2.0 C types, the logger given to the FMU,
//! loading the binary and binding its functions, and the calls an [`Inst`] makes. Every block
//! has its `// SAFETY:` comment.
//!
//! The calls pass the FMU whatever the test asks for, wrong values and foreign FMU-state
//! pointers included: checking them is the FMU's part of the C ABI (what the suites test). The
//! host's part is that every instance pointer it passes is one `fmi2Instantiate` returned and
//! that every array it passes holds the number of elements it says.
#![allow(unsafe_code)]

use crate::{Fmu, Log, Msg};
use libloading::Library;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::Path;

/// `fmi2Component`.
pub type Comp = *mut c_void;
/// `fmi2FMUstate`.
pub type State = *mut c_void;
/// `fmi2ValueReference`.
pub type Vr = c_uint;

/// `fmi2OK`.
pub const OK: c_int = 0;
/// `fmi2Warning`.
pub const WARNING: c_int = 1;
/// `fmi2Discard`.
pub const DISCARD: c_int = 2;
/// `fmi2Error`.
pub const ERROR: c_int = 3;
/// `fmi2Fatal`.
pub const FATAL: c_int = 4;
/// `fmi2ModelExchange`.
pub const MODEL_EXCHANGE: c_int = 0;
/// `fmi2CoSimulation`.
pub const CO_SIMULATION: c_int = 1;
/// `fmi2LastSuccessfulTime` (an `fmi2StatusKind`).
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
/// `fmi2Terminated` (an `fmi2StatusKind`).
pub const TERMINATED: c_int = 3;

/// The variadic `fmi2CallbackLogger` type.
pub type LoggerFn =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct Callbacks {
    /// `logger`.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory`.
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory`.
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished`.
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    /// `componentEnvironment`.
    pub env: *mut c_void,
}

/// The text of a C string the FMU passed, `<null>` for a null pointer.
#[cfg(any(
    all(
        target_os = "linux",
        any(target_arch = "x86_64", target_arch = "aarch64")
    ),
    all(target_os = "windows", target_arch = "x86_64")
))]
fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<null>".into()
    } else {
        // SAFETY: a non-null string argument of the logger is NUL-terminated and valid for
        // the call (the FMI 2.0 logger's contract).
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger given to the FMU. Rust cannot define C-variadic functions on stable, so it is
/// defined with exactly the arguments the FMUs on fmi-glue pass: the four fixed ones, the
/// format and one `char*` variadic argument (they always call `logger(env, name, status,
/// category, "%s", text)`). On the x86-64 System V, AArch64 Linux (AAPCS64) and x64 Windows
/// ABIs a variadic call with one pointer argument passes it exactly where this non-variadic
/// definition reads it (on x64 Windows the fifth and sixth arguments are in the same stack
/// slots, variadic or not); on others it need not (Apple's AArch64 passes every variadic
/// argument on the stack), so there [`logger`] panics instead.
#[cfg(any(
    all(
        target_os = "linux",
        any(target_arch = "x86_64", target_arch = "aarch64")
    ),
    all(target_os = "windows", target_arch = "x86_64")
))]
extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the componentEnvironment this host passed to fmi2Instantiate: the `Log`
    // boxed in the `Inst` (or, for a refused instantiation, in `Fmu::instantiate`), alive
    // for as long as the FMU may call the logger for that instance.
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push(Msg {
        instance: text(instance),
        status,
        category: text(category),
        format: text(format),
        text: text(message),
    });
}

/// The recording logger as an `fmi2CallbackLogger`; its `componentEnvironment` must be a
/// [`Log`].
#[cfg(any(
    all(
        target_os = "linux",
        any(target_arch = "x86_64", target_arch = "aarch64")
    ),
    all(target_os = "windows", target_arch = "x86_64")
))]
pub fn logger() -> LoggerFn {
    // SAFETY: see `record`: on these ABIs the FMU's only call shape (five fixed arguments
    // and one pointer as the variadic one) passes the arguments where `record` reads them;
    // both are `extern "C"` function pointers of the same size.
    unsafe {
        std::mem::transmute::<
            extern "C" fn(
                *mut c_void,
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                *const c_char,
            ),
            LoggerFn,
        >(record)
    }
}

/// The recording logger: not on this platform, whose C ABI passes a variadic argument
/// elsewhere than the sixth argument of a non-variadic function (see `record`). Panics.
#[cfg(not(any(
    all(
        target_os = "linux",
        any(target_arch = "x86_64", target_arch = "aarch64")
    ),
    all(target_os = "windows", target_arch = "x86_64")
)))]
pub fn logger() -> LoggerFn {
    panic!(
        "the test logger is defined for x86-64 and AArch64 Linux and x64 Windows only: \
         this platform passes variadic arguments differently"
    )
}

macro_rules! api {
    ($($name:ident : $t:ty),* $(,)?) => {
        /// Every FMI 2.0 function of a loaded binary (the library stays loaded while this
        /// lives).
        #[allow(non_snake_case, missing_docs)]
        pub struct Api { _lib: Library, $(pub $name: $t,)* }
        /// The names of the functions of [`Api`]: FMI 2.0's Co-Simulation functions and the
        /// common ones (34).
        pub const NAMES: &[&str] = &[$(stringify!($name)),*];
        impl Api {
            /// Load the binary at `path` and bind every function of [`NAMES`]; the names it
            /// does not export, if any.
            #[allow(non_snake_case)]
            pub(crate) fn load(path: &Path) -> Result<Api, Vec<&'static str>> {
                let lib = open(path);
                let missing = missing_in(&lib);
                if !missing.is_empty() {
                    return Err(missing);
                }
                $(
                    // SAFETY: the symbol is exported (checked above) and is the FMI 2.0
                    // function of that name, whose C signature is the declared type
                    // (fmi2FunctionTypes.h); the pointer is used only while `_lib` keeps the
                    // library loaded.
                    let $name: $t = *unsafe { lib.get::<$t>(stringify!($name).as_bytes()) }
                        .unwrap_or_else(|e| panic!("{} is not exported: {e}", stringify!($name)));
                )*
                Ok(Api { _lib: lib, $($name,)* })
            }
        }
    };
}

api! {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    fmi2SetDebugLogging: unsafe extern "C" fn(Comp, c_int, usize, *const *const c_char) -> c_int,
    fmi2Instantiate: unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> Comp,
    fmi2FreeInstance: unsafe extern "C" fn(Comp),
    fmi2SetupExperiment: unsafe extern "C" fn(Comp, c_int, f64, f64, c_int, f64) -> c_int,
    fmi2EnterInitializationMode: unsafe extern "C" fn(Comp) -> c_int,
    fmi2ExitInitializationMode: unsafe extern "C" fn(Comp) -> c_int,
    fmi2Terminate: unsafe extern "C" fn(Comp) -> c_int,
    fmi2Reset: unsafe extern "C" fn(Comp) -> c_int,
    fmi2GetReal: unsafe extern "C" fn(Comp, *const Vr, usize, *mut f64) -> c_int,
    fmi2GetInteger: unsafe extern "C" fn(Comp, *const Vr, usize, *mut c_int) -> c_int,
    fmi2GetBoolean: unsafe extern "C" fn(Comp, *const Vr, usize, *mut c_int) -> c_int,
    fmi2GetString: unsafe extern "C" fn(Comp, *const Vr, usize, *mut *const c_char) -> c_int,
    fmi2SetReal: unsafe extern "C" fn(Comp, *const Vr, usize, *const f64) -> c_int,
    fmi2SetInteger: unsafe extern "C" fn(Comp, *const Vr, usize, *const c_int) -> c_int,
    fmi2SetBoolean: unsafe extern "C" fn(Comp, *const Vr, usize, *const c_int) -> c_int,
    fmi2SetString: unsafe extern "C" fn(Comp, *const Vr, usize, *const *const c_char) -> c_int,
    fmi2GetFMUstate: unsafe extern "C" fn(Comp, *mut State) -> c_int,
    fmi2SetFMUstate: unsafe extern "C" fn(Comp, State) -> c_int,
    fmi2FreeFMUstate: unsafe extern "C" fn(Comp, *mut State) -> c_int,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(Comp, State, *mut usize) -> c_int,
    fmi2SerializeFMUstate: unsafe extern "C" fn(Comp, State, *mut c_char, usize) -> c_int,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(Comp, *const c_char, usize, *mut State) -> c_int,
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(Comp, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> c_int,
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(Comp, *const Vr, usize, *const c_int, *const f64) -> c_int,
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(Comp, *const Vr, usize, *const c_int, *mut f64) -> c_int,
    fmi2DoStep: unsafe extern "C" fn(Comp, f64, f64, c_int) -> c_int,
    fmi2CancelStep: unsafe extern "C" fn(Comp) -> c_int,
    fmi2GetStatus: unsafe extern "C" fn(Comp, c_int, *mut c_int) -> c_int,
    fmi2GetRealStatus: unsafe extern "C" fn(Comp, c_int, *mut f64) -> c_int,
    fmi2GetIntegerStatus: unsafe extern "C" fn(Comp, c_int, *mut c_int) -> c_int,
    fmi2GetBooleanStatus: unsafe extern "C" fn(Comp, c_int, *mut c_int) -> c_int,
    fmi2GetStringStatus: unsafe extern "C" fn(Comp, c_int, *mut *const c_char) -> c_int,
}

/// Load the shared library at `path`.
fn open(path: &Path) -> Library {
    // SAFETY: loading a library runs its initialisers. The binaries loaded are the FMUs under
    // test (this workspace's Rust cdylibs have none); as for any FMU importer, loading one is
    // trusting it. The library is unloaded only when the `Library` is dropped, after every
    // function pointer bound from it (see `Api`).
    unsafe { Library::new(path) }.unwrap_or_else(|e| panic!("load {}: {e}", path.display()))
}

/// The names of [`NAMES`] that `lib` does not export.
fn missing_in(lib: &Library) -> Vec<&'static str> {
    NAMES
        .iter()
        .copied()
        // SAFETY: only looks the symbol up; the address is neither read nor called.
        .filter(|n| unsafe { lib.get::<*const c_void>(n.as_bytes()) }.is_err())
        .collect()
}

/// The functions of [`NAMES`] that the shared library at `path` does not export.
pub fn missing_exports(path: &Path) -> Vec<&'static str> {
    missing_in(&open(path))
}

impl Fmu {
    /// `fmi2Instantiate` with explicit arguments (`None` passes a null pointer), the resource
    /// location of this FMU and the recording logger: the instance, or the messages the FMU
    /// logged refusing it (a null `fmi2Component`).
    pub fn instantiate(
        &self,
        name: Option<&str>,
        ty: c_int,
        guid: Option<&str>,
        logging_on: bool,
    ) -> Result<Inst<'_>, Box<Log>> {
        let log: Box<Log> = Box::default();
        // Boxed and kept with the instance: the FMU may keep the pointer to the callbacks.
        let callbacks = Box::new(Callbacks {
            logger: Some(logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            env: &*log as *const Log as *mut c_void,
        });
        let name = name.map(|n| CString::new(n).unwrap());
        let guid = guid.map(|g| CString::new(g).unwrap());
        let location = CString::new(self.resource_location()).unwrap();
        // SAFETY: C strings (or null) valid for the call; the callbacks and the log they
        // point to live in the returned `Inst` (or are dropped only after a null return, when
        // there is no instance to call them).
        let c = unsafe {
            (self.api.fmi2Instantiate)(
                name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
                ty,
                guid.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
                location.as_ptr(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        if c.is_null() {
            Err(log)
        } else {
            Ok(Inst {
                fmu: self,
                c,
                log,
                _callbacks: callbacks,
            })
        }
    }
}

/// `fmi2SetInteger` and `fmi2SetBoolean`.
type SetInts = unsafe extern "C" fn(Comp, *const Vr, usize, *const c_int) -> c_int;
/// `fmi2GetInteger` and `fmi2GetBoolean`.
type GetInts = unsafe extern "C" fn(Comp, *const Vr, usize, *mut c_int) -> c_int;

/// An instance driven through the C ABI, with the messages it logged; freed
/// (`fmi2FreeInstance`) on drop.
pub struct Inst<'a> {
    fmu: &'a Fmu,
    /// A non-null `fmi2Component` of `fmu`, live until drop.
    c: Comp,
    log: Box<Log>,
    _callbacks: Box<Callbacks>,
}

impl Inst<'_> {
    /// The `fmi2Component`, for calls the helpers do not cover.
    pub fn c(&self) -> Comp {
        self.c
    }

    fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// Messages logged so far.
    pub fn messages(&self) -> Vec<Msg> {
        self.log.lock().unwrap().clone()
    }

    /// The text of the last message logged with status fmi2Error ("" when none was).
    pub fn last_error(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .iter()
            .rev()
            .find(|m| m.status == ERROR)
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    /// Whether some message contains `text`.
    pub fn logged(&self, text: &str) -> bool {
        self.log
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.text.contains(text))
    }

    /// Forget the messages logged so far.
    pub fn clear_messages(&self) {
        self.log.lock().unwrap().clear();
    }

    /// `fmi2SetupExperiment` without tolerance, from `start`, to `stop` if given.
    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
        // SAFETY: `self.c` is a live instance of the loaded FMU; only numbers are passed.
        unsafe {
            (self.api().fmi2SetupExperiment)(
                self.c,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_init(&self) -> c_int {
        // SAFETY: `self.c` is a live instance of the loaded FMU.
        unsafe { (self.api().fmi2EnterInitializationMode)(self.c) }
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_init(&self) -> c_int {
        // SAFETY: `self.c` is a live instance of the loaded FMU.
        unsafe { (self.api().fmi2ExitInitializationMode)(self.c) }
    }

    /// [`Inst::setup`] + [`Inst::enter_init`] + [`Inst::exit_init`], asserting each returns
    /// `fmi2OK`.
    pub fn init(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), OK, "{:?}", self.messages());
        assert_eq!(self.enter_init(), OK, "{:?}", self.messages());
        assert_eq!(self.exit_init(), OK, "{:?}", self.messages());
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> c_int {
        // SAFETY: `self.c` is a live instance of the loaded FMU.
        unsafe { (self.api().fmi2Terminate)(self.c) }
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> c_int {
        // SAFETY: `self.c` is a live instance of the loaded FMU.
        unsafe { (self.api().fmi2Reset)(self.c) }
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        // SAFETY: `self.c` is a live instance of the loaded FMU; only numbers are passed.
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, 1) }
    }

    /// `fmi2SetReal`; `vr` and `v` have the same length.
    pub fn set_real(&self, vr: &[Vr], v: &[f64]) -> c_int {
        assert_eq!(vr.len(), v.len());
        // SAFETY: a live instance; both arrays hold `vr.len()` elements and live for the
        // call.
        unsafe { (self.api().fmi2SetReal)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    /// `fmi2SetReal` of the variable `name`.
    pub fn set_real_by(&self, name: &str, v: f64) -> c_int {
        self.set_real(&[self.fmu.vr(name)], &[v])
    }

    /// `fmi2SetReal` of the variables `names`.
    pub fn set_reals_by(&self, names: &[&str], v: &[f64]) -> c_int {
        let vr: Vec<Vr> = names.iter().map(|n| self.fmu.vr(n)).collect();
        self.set_real(&vr, v)
    }

    /// `fmi2GetReal`: the status and the values (NaN where the FMU wrote nothing).
    pub fn get_real(&self, vr: &[Vr]) -> (c_int, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        // SAFETY: a live instance; `vr` and `out` hold `vr.len()` elements, `out` writable.
        let s =
            unsafe { (self.api().fmi2GetReal)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// `fmi2GetReal` of the variables `names`.
    pub fn get_reals_by(&self, names: &[&str]) -> (c_int, Vec<f64>) {
        let vr: Vec<Vr> = names.iter().map(|n| self.fmu.vr(n)).collect();
        self.get_real(&vr)
    }

    /// The value of the Real `name`, asserting `fmi2GetReal` returns `fmi2OK`.
    pub fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get_real(&[self.fmu.vr(name)]);
        assert_eq!(s, OK, "get {name}: {:?}", self.messages());
        v[0]
    }

    /// `fmi2SetInteger`; `vr` and `v` have the same length.
    pub fn set_integer(&self, vr: &[Vr], v: &[c_int]) -> c_int {
        self.set_ints(self.api().fmi2SetInteger, vr, v)
    }

    /// `fmi2GetInteger`: the status and the values (-1 where the FMU wrote nothing).
    pub fn get_integer(&self, vr: &[Vr]) -> (c_int, Vec<c_int>) {
        self.get_ints(self.api().fmi2GetInteger, vr)
    }

    /// `fmi2SetBoolean`; `vr` and `v` have the same length.
    pub fn set_boolean(&self, vr: &[Vr], v: &[c_int]) -> c_int {
        self.set_ints(self.api().fmi2SetBoolean, vr, v)
    }

    /// `fmi2GetBoolean`: the status and the values (-1 where the FMU wrote nothing).
    pub fn get_boolean(&self, vr: &[Vr]) -> (c_int, Vec<c_int>) {
        self.get_ints(self.api().fmi2GetBoolean, vr)
    }

    /// `fmi2SetInteger` or `fmi2SetBoolean` (both take `fmi2Integer`-sized values).
    fn set_ints(&self, set: SetInts, vr: &[Vr], v: &[c_int]) -> c_int {
        assert_eq!(vr.len(), v.len());
        // SAFETY: a live instance and a setter of the loaded FMU; both arrays hold `vr.len()`
        // elements and live for the call.
        unsafe { set(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    /// `fmi2GetInteger` or `fmi2GetBoolean`.
    fn get_ints(&self, get: GetInts, vr: &[Vr]) -> (c_int, Vec<c_int>) {
        let mut out = vec![-1; vr.len()];
        // SAFETY: a live instance and a getter of the loaded FMU; `vr` and `out` hold
        // `vr.len()` elements, `out` writable.
        let s = unsafe { get(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// `fmi2GetFMUstate` into `state` (null: a new state; else overwritten in place).
    pub fn get_state(&self, state: &mut State) -> c_int {
        // SAFETY: a live instance; `state` is a writable `fmi2FMUstate`.
        unsafe { (self.api().fmi2GetFMUstate)(self.c, state) }
    }

    /// `fmi2SetFMUstate` (any pointer: the FMU refuses one that is not its own).
    ///
    /// Like [`Inst::serialize`], this passes the test's state pointer on unchecked: an FMU on
    /// fmi-glue looks it up among its own states and never dereferences a foreign one (what
    /// the suites test, foreign and forged pointers included); with an FMU that dereferences
    /// whatever it is given, a pointer that is not its state would be undefined behaviour.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, state: State) -> c_int {
        // SAFETY: a live instance; the state pointer is the FMU's to check (the host never
        // dereferences it).
        unsafe { (self.api().fmi2SetFMUstate)(self.c, state) }
    }

    /// `fmi2FreeFMUstate` of `state` (which the FMU sets to null).
    pub fn free_state(&self, state: &mut State) -> c_int {
        // SAFETY: a live instance; `state` is a writable `fmi2FMUstate`, checked by the FMU.
        unsafe { (self.api().fmi2FreeFMUstate)(self.c, state) }
    }

    /// The bytes of `state` (`fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`,
    /// asserting both return `fmi2OK`); `state` is passed on unchecked, see
    /// [`Inst::set_state`].
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, state: State) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: a live instance; `n` is writable; the state is the FMU's to check.
        let s = unsafe { (self.api().fmi2SerializedFMUstateSize)(self.c, state, &mut n) };
        assert_eq!(s, OK, "{:?}", self.messages());
        let mut buf = vec![0u8; n];
        // SAFETY: a live instance; `buf` holds the `n` writable bytes passed as the size.
        let s = unsafe {
            (self.api().fmi2SerializeFMUstate)(self.c, state, buf.as_mut_ptr().cast(), n)
        };
        assert_eq!(s, OK, "{:?}", self.messages());
        buf
    }

    /// `fmi2DeSerializeFMUstate` of `bytes` into `state`.
    pub fn deserialize(&self, bytes: &[u8], state: &mut State) -> c_int {
        // SAFETY: a live instance; `bytes` holds the `bytes.len()` bytes passed as the size;
        // `state` is a writable `fmi2FMUstate`.
        unsafe {
            (self.api().fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), state)
        }
    }

    /// `fmi2GetRealStatus` of `kind`: the status and the value.
    pub fn real_status(&self, kind: c_int) -> (c_int, f64) {
        let mut v = f64::NAN;
        // SAFETY: a live instance; `v` is writable.
        let s = unsafe { (self.api().fmi2GetRealStatus)(self.c, kind, &mut v) };
        (s, v)
    }

    /// `fmi2GetBooleanStatus` of `kind`: the status and the value.
    pub fn boolean_status(&self, kind: c_int) -> (c_int, c_int) {
        let mut v = -1;
        // SAFETY: a live instance; `v` is writable.
        let s = unsafe { (self.api().fmi2GetBooleanStatus)(self.c, kind, &mut v) };
        (s, v)
    }

    /// `fmi2SetDebugLogging(on, categories)`.
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> c_int {
        let cs: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ps: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: a live instance; `ps` holds `ps.len()` C strings, alive (in `cs`) for the
        // call.
        unsafe { (self.api().fmi2SetDebugLogging)(self.c, c_int::from(on), ps.len(), ps.as_ptr()) }
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        // SAFETY: `self.c` is a live instance, freed once here and never used afterwards; the
        // log and the callbacks are dropped after this call.
        unsafe { (self.fmu.api.fmi2FreeInstance)(self.c) }
    }
}

/// The page size of this system (bytes).
#[cfg(target_os = "linux")]
pub(crate) fn page_size() -> u64 {
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
    u64::try_from(page).expect("a page size")
}
