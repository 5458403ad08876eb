//! Shared by the FMU tests and the benchmark: build (once per process) and unpack
//! `PelvicAssist.fmu`, load its binary with libloading, parse its modelDescription.xml with
//! quick-xml, and drive instances only through the FMI 2.0 C ABI.
//!
//! The FMU is `$PELVIC_FMU` when set; otherwise the release cdylib is built (`cargo build
//! --release -p pelvic-fmu --lib`, a no-op when up to date) and packaged with the library's own packaging
//! code into `<target>/fmu-test/<binary>/PelvicAssist.fmu`.
#![allow(dead_code, non_snake_case)]

use libloading::Library;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

pub type Comp = *mut c_void;
pub type State = *mut c_void;
pub type Vr = c_uint;

pub const OK: c_int = 0;
pub const WARNING: c_int = 1;
pub const DISCARD: c_int = 2;
pub const ERROR: c_int = 3;
pub const FATAL: c_int = 4;
pub const MODEL_EXCHANGE: c_int = 0;
pub const CO_SIMULATION: c_int = 1;
pub const LAST_SUCCESSFUL_TIME: c_int = 2;
pub const TERMINATED: c_int = 3;

/// The variadic `fmi2CallbackLogger` type.
pub type LoggerFn =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
pub struct Callbacks {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub env: *mut c_void,
}

/// One logged message.
#[derive(Clone, Debug)]
pub struct Msg {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    /// The format argument (the FMU always passes "%s").
    pub format: String,
    /// The text (the variadic argument).
    pub text: String,
}

/// Where a test instance's messages go (`componentEnvironment`).
pub type Log = Mutex<Vec<Msg>>;

fn s(p: *const c_char) -> String {
    if p.is_null() {
        "<null>".into()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger given to the FMU. Rust cannot define C-variadic functions on stable, so it is
/// defined with exactly the arguments the FMU passes: the four fixed ones, the format and one
/// `char*` variadic argument (the FMU always calls `logger(env, name, status, category, "%s",
/// text)`). On the x86-64 System V, AArch64 Linux and x64 Windows ABIs a variadic call with
/// one pointer argument passes it exactly where this non-variadic definition reads it.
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
    text: *const c_char,
) {
    // SAFETY: env is the `Log` the test passed as componentEnvironment, alive while the
    // instance lives.
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push(Msg {
        instance: s(instance),
        status,
        category: s(category),
        format: s(format),
        text: s(text),
    });
}

/// The test logger as an `fmi2CallbackLogger`.
pub fn logger() -> LoggerFn {
    // SAFETY: see `record`: the FMU's only call shape is ABI-compatible with its definition.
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

macro_rules! api {
    ($($name:ident : $t:ty),* $(,)?) => {
        /// Every FMI 2.0 function of the binary.
        pub struct Api { _lib: Library, $(pub $name: $t,)* }
        /// The 34 exported names.
        pub const NAMES: &[&str] = &[$(stringify!($name)),*];
        impl Api {
            fn load(path: &Path) -> Api {
                // SAFETY: loading the FMU's binary runs no initialisation code of ours (Rust
                // cdylibs have no constructors); the library stays loaded for the process.
                let lib = unsafe { Library::new(path) }.expect("dlopen the FMU binary");
                $(
                    // SAFETY: the symbol is the FMI 2.0 function of that name, whose C
                    // signature is the declared type (fmi2FunctionTypes.h).
                    let $name: $t = *unsafe { lib.get::<$t>(stringify!($name).as_bytes()) }
                        .unwrap_or_else(|e| panic!("{} is not exported: {e}", stringify!($name)));
                )*
                Api { _lib: lib, $($name,)* }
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

/// A variable as modelDescription.xml declares it.
#[derive(Clone, Debug, Default)]
pub struct XmlVar {
    pub index: usize,
    pub name: String,
    pub vr: Vr,
    pub ty: String,
    pub causality: String,
    pub variability: String,
    pub start: Option<String>,
}

/// The unpacked FMU.
pub struct Fmu {
    pub path: PathBuf,
    pub dir: PathBuf,
    pub so: PathBuf,
    pub xml: String,
    pub guid: String,
    pub vars: Vec<XmlVar>,
    pub by_name: HashMap<String, usize>,
    /// ModelStructure: (Outputs indices with dependencies, InitialUnknowns indices).
    pub outputs: Vec<(usize, Vec<usize>)>,
    pub initial_unknowns: Vec<usize>,
    pub api: Api,
}

impl Fmu {
    /// Value reference of `name`.
    pub fn vr(&self, name: &str) -> Vr {
        self.vars[*self
            .by_name
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))]
        .vr
    }
}

/// The cargo target folder of this test binary (`$CARGO_TARGET_DIR`, else the one it was
/// built in).
pub fn target_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR").filter(|d| !d.is_empty()) {
        let d = PathBuf::from(d);
        return if d.is_absolute() {
            d
        } else {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(d)
        };
    }
    // <target>/<profile>/deps/<test binary>
    let exe = std::env::current_exe().expect("current exe");
    exe.ancestors()
        .nth(3)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"))
}

fn build() -> PathBuf {
    if let Some(p) = std::env::var_os("PELVIC_FMU").filter(|p| !p.is_empty()) {
        return PathBuf::from(p);
    }
    let target = target_dir();
    let so = target
        .join("release")
        .join(pelvic_fmu::package::cdylib_name());
    // `cargo build` and `cargo test` resolve features differently (dev-dependencies), so a
    // nested build would recompile the library every time: reuse a release cdylib that is
    // newer than every input of the library.
    if !is_fresh(&so) {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let st = std::process::Command::new(cargo)
            .args([
                "build",
                "--release",
                "-p",
                pelvic_fmu::package::CDYLIB_PACKAGE,
                "--lib",
            ])
            .env("CARGO_TARGET_DIR", &target)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .status()
            .expect("run cargo build");
        assert!(
            st.success(),
            "cargo build --release -p pelvic-fmu --lib failed"
        );
    }
    let exe = std::env::current_exe().unwrap();
    let stem = exe.file_stem().unwrap().to_string_lossy().into_owned();
    // `fmu_abi-<hash>` -> `fmu_abi`: one folder per test binary across rebuilds.
    let stem = stem
        .rsplit_once('-')
        .map_or(stem.clone(), |(a, _)| a.to_string());
    let out = target.join("fmu-test").join(stem).join("PelvicAssist.fmu");
    pelvic_fmu::package::build_fmu(&out, &so).expect("package the FMU");
    out
}

/// Newest modification time of the files under `p`.
fn newest(p: &Path) -> std::time::SystemTime {
    let mut t = std::time::SystemTime::UNIX_EPOCH;
    let Ok(meta) = std::fs::metadata(p) else {
        return t;
    };
    if meta.is_dir() {
        for e in std::fs::read_dir(p).into_iter().flatten().flatten() {
            t = t.max(newest(&e.path()));
        }
    } else if let Ok(m) = meta.modified() {
        t = m;
    }
    t
}

/// Whether `so` exists and is newer than the library's sources, manifest, lock file and the
/// data and documentation it embeds.
fn is_fresh(so: &Path) -> bool {
    let Ok(built) = std::fs::metadata(so).and_then(|m| m.modified()) else {
        return false;
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    [
        "crates",
        "data",
        "docs/FMU.md",
        "docs/fmu-licenses.txt",
        "LICENSE",
        "Cargo.toml",
        "Cargo.lock",
    ]
    .iter()
    .all(|p| newest(&root.join(p)) <= built)
}

/// The folder to unpack `fmu` into: `<fmu without .fmu>.unpacked.<pid>` next to it. Folders
/// of earlier runs (processes that are gone) are removed first, next to it and in the
/// temporary folder (where earlier versions of the controller tests unpacked).
pub fn unpack_dir(fmu: &Path) -> PathBuf {
    let stem = fmu
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let prefix = format!("{stem}.unpacked.");
    let dir = fmu.with_extension(format!("unpacked.{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for parent in [
        fmu.parent().map(Path::to_path_buf),
        Some(std::env::temp_dir()),
    ]
    .into_iter()
    .flatten()
    {
        for e in std::fs::read_dir(parent).into_iter().flatten().flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if let Some(pid) = name.strip_prefix(&prefix) {
                if !Path::new("/proc").join(pid).exists() {
                    let _ = std::fs::remove_dir_all(e.path());
                }
            }
        }
    }
    dir
}

fn unpack(fmu: &Path) -> PathBuf {
    let dir = unpack_dir(fmu);
    let f = std::fs::File::open(fmu).expect("open the FMU");
    let mut z = zip::ZipArchive::new(f).expect("the FMU is a zip archive");
    for i in 0..z.len() {
        let name = z.by_index(i).unwrap().name().unwrap().into_owned();
        assert!(!name.contains('\\'), "forward slashes only: {name}");
    }
    z.extract(&dir).expect("unzip the FMU");
    dir
}

/// (guid, variables, ModelStructure Outputs with dependencies, InitialUnknowns).
type Parsed = (String, Vec<XmlVar>, Vec<(usize, Vec<usize>)>, Vec<usize>);

fn parse(xml: &str) -> Parsed {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let mut guid = String::new();
    let mut vars = Vec::new();
    let mut outputs = Vec::new();
    let mut initial = Vec::new();
    let mut section = String::new();
    loop {
        let ev = r.read_event().expect("well-formed XML");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                if e.name().as_ref() == "Outputs" || e.name().as_ref() == "InitialUnknowns" {
                    section.clear();
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attrs: HashMap<String, String> = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (
                    a.key.as_ref().to_string(),
                    a.normalized_value(quick_xml::XmlVersion::Explicit1_0)
                        .unwrap()
                        .into_owned(),
                )
            })
            .collect();
        let tag = e.name().as_ref().to_string();
        match tag.as_str() {
            "fmiModelDescription" => guid = attrs["guid"].clone(),
            "ScalarVariable" => vars.push(XmlVar {
                index: vars.len() + 1,
                name: attrs["name"].clone(),
                vr: attrs["valueReference"].parse().unwrap(),
                causality: attrs.get("causality").cloned().unwrap_or("local".into()),
                variability: attrs
                    .get("variability")
                    .cloned()
                    .unwrap_or("continuous".into()),
                ..Default::default()
            }),
            "Real" | "Integer" | "Boolean" | "Enumeration" | "String" if !vars.is_empty() => {
                let v = vars.last_mut().unwrap();
                if v.ty.is_empty() {
                    v.ty = tag.clone();
                    v.start = attrs.get("start").cloned();
                }
            }
            "Outputs" | "InitialUnknowns" if !empty => section = tag.clone(),
            "Unknown" => {
                let i: usize = attrs["index"].parse().unwrap();
                let deps = attrs
                    .get("dependencies")
                    .map(|d| d.split_whitespace().map(|x| x.parse().unwrap()).collect())
                    .unwrap_or_default();
                match section.as_str() {
                    "Outputs" => outputs.push((i, deps)),
                    "InitialUnknowns" => initial.push(i),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    (guid, vars, outputs, initial)
}

/// The FMU, built and loaded once per process.
pub fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| {
        let path = build();
        let dir = unpack(&path);
        let so = dir
            .join("binaries")
            .join(pelvic_fmu::package::platform())
            .join(pelvic_fmu::package::binary_name());
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).expect("XML");
        let (guid, vars, outputs, initial_unknowns) = parse(&xml);
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let api = Api::load(&so);
        Fmu {
            path,
            dir,
            so,
            xml,
            guid,
            vars,
            by_name,
            outputs,
            initial_unknowns,
            api,
        }
    })
}

/// An instance driven through the C ABI; freed on drop.
pub struct Inst {
    pub c: Comp,
    pub log: Box<Log>,
}

/// Instantiate with explicit arguments; returns the component (maybe null) and its log.
pub fn instantiate(
    name: Option<&str>,
    ty: c_int,
    guid: Option<&str>,
    logging_on: bool,
) -> (Comp, Box<Log>) {
    let f = fmu();
    let log: Box<Log> = Box::default();
    let cb = Callbacks {
        logger: Some(logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        env: &*log as *const Log as *mut c_void,
    };
    let name = name.map(|n| CString::new(n).unwrap());
    let guid = guid.map(|g| CString::new(g).unwrap());
    let loc = CString::new(format!("file://{}/resources", f.dir.display())).unwrap();
    // SAFETY: valid C strings (or null), callbacks valid for the call (the FMU copies them),
    // and `log` outlives the instance (owned by the caller next to it).
    let c = unsafe {
        (f.api.fmi2Instantiate)(
            name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            ty,
            guid.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
            loc.as_ptr(),
            &cb,
            0,
            c_int::from(logging_on),
        )
    };
    (c, log)
}

impl Inst {
    /// A Co-Simulation instance with the right GUID.
    pub fn new(name: &str) -> Inst {
        let (c, log) = instantiate(Some(name), CO_SIMULATION, Some(&fmu().guid), false);
        assert!(
            !c.is_null(),
            "instantiate failed: {:?}",
            log.lock().unwrap()
        );
        Inst { c, log }
    }

    fn api(&self) -> &'static Api {
        &fmu().api
    }

    /// Messages logged so far.
    pub fn messages(&self) -> Vec<Msg> {
        self.log.lock().unwrap().clone()
    }

    /// Whether some message contains `text`.
    pub fn logged(&self, text: &str) -> bool {
        self.messages().iter().any(|m| m.text.contains(text))
    }

    // SAFETY (all methods below): `self.c` is a live instance of the loaded FMU; the pointers
    // passed point to buffers of the stated lengths that live for the call.

    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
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
    pub fn enter_init(&self) -> c_int {
        unsafe { (self.api().fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> c_int {
        unsafe { (self.api().fmi2ExitInitializationMode)(self.c) }
    }
    /// setup(start) + enter + exit, asserting OK.
    pub fn init(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.messages());
    }
    pub fn terminate(&self) -> c_int {
        unsafe { (self.api().fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> c_int {
        unsafe { (self.api().fmi2Reset)(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, 1) }
    }
    pub fn set_real(&self, vr: &[Vr], v: &[f64]) -> c_int {
        assert_eq!(vr.len(), v.len());
        unsafe { (self.api().fmi2SetReal)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn set_real_by(&self, name: &str, v: f64) -> c_int {
        self.set_real(&[fmu().vr(name)], &[v])
    }
    pub fn get_real(&self, vr: &[Vr]) -> (c_int, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s =
            unsafe { (self.api().fmi2GetReal)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get_real(&[fmu().vr(name)]);
        assert_eq!(s, OK, "get {name}: {:?}", self.messages());
        v[0]
    }
    pub fn set_integer(&self, vr: &[Vr], v: &[c_int]) -> c_int {
        unsafe { (self.api().fmi2SetInteger)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_integer(&self, vr: &[Vr]) -> (c_int, Vec<c_int>) {
        let mut out = vec![-1; vr.len()];
        let s =
            unsafe { (self.api().fmi2GetInteger)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn set_boolean(&self, vr: &[Vr], v: &[c_int]) -> c_int {
        unsafe { (self.api().fmi2SetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_boolean(&self, vr: &[Vr]) -> (c_int, Vec<c_int>) {
        let mut out = vec![-1; vr.len()];
        let s =
            unsafe { (self.api().fmi2GetBoolean)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get_state(&self, state: &mut State) -> c_int {
        unsafe { (self.api().fmi2GetFMUstate)(self.c, state) }
    }
    pub fn set_state(&self, state: State) -> c_int {
        unsafe { (self.api().fmi2SetFMUstate)(self.c, state) }
    }
    pub fn free_state(&self, state: &mut State) -> c_int {
        unsafe { (self.api().fmi2FreeFMUstate)(self.c, state) }
    }
    pub fn serialize(&self, state: State) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { (self.api().fmi2SerializedFMUstateSize)(self.c, state, &mut n) },
            OK
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe {
                (self.api().fmi2SerializeFMUstate)(self.c, state, buf.as_mut_ptr().cast(), n)
            },
            OK
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8], state: &mut State) -> c_int {
        unsafe {
            (self.api().fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), state)
        }
    }
    pub fn real_status(&self, kind: c_int) -> (c_int, f64) {
        let mut v = f64::NAN;
        let s = unsafe { (self.api().fmi2GetRealStatus)(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn boolean_status(&self, kind: c_int) -> (c_int, c_int) {
        let mut v = -1;
        let s = unsafe { (self.api().fmi2GetBooleanStatus)(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> c_int {
        let cs: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ps: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
        unsafe { (self.api().fmi2SetDebugLogging)(self.c, c_int::from(on), ps.len(), ps.as_ptr()) }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used afterwards.
        unsafe { (fmu().api.fmi2FreeInstance)(self.c) }
    }
}

/// Every Real output's value reference, in table order.
pub fn real_outputs() -> Vec<(String, Vr)> {
    fmu()
        .vars
        .iter()
        .filter(|v| v.causality == "output" && v.ty == "Real")
        .map(|v| (v.name.clone(), v.vr))
        .collect()
}

/// Resident set size of this process (bytes), from /proc/self/statm.
#[cfg(target_os = "linux")]
pub fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as u64;
    pages * page
}

/// Run `body` in a child process (this test binary again, only the test `test_name`, with
/// `$PELVIC_FMU_CHILD` = `test_name` and `$PELVIC_FMU` = the FMU already built) and fail if it
/// has not ended after `limit`. The watchdog only catches a hang: the child's own assertions
/// decide everything else (its exit status and output are reported when it fails). In the
/// child, `body` runs directly.
pub fn with_watchdog(test_name: &str, limit: std::time::Duration, body: impl FnOnce()) {
    if std::env::var("PELVIC_FMU_CHILD").as_deref() == Ok(test_name) {
        body();
        return;
    }
    let path = fmu().path.clone();
    let mut child = std::process::Command::new(std::env::current_exe().expect("test binary"))
        .args([test_name, "--exact", "--nocapture", "--test-threads=1"])
        .env("PELVIC_FMU_CHILD", test_name)
        .env("PELVIC_FMU", &path)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn the child test");
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for the child") {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{test_name}: the FMU call hung (the child did not end within {limit:?})");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let read = |r: Option<&mut dyn std::io::Read>| {
        let mut s = String::new();
        if let Some(r) = r {
            let _ = r.read_to_string(&mut s);
        }
        s
    };
    let out = read(child.stdout.as_mut().map(|r| r as &mut dyn std::io::Read));
    let err = read(child.stderr.as_mut().map(|r| r as &mut dyn std::io::Read));
    assert!(
        status.success() && out.contains("1 passed"),
        "{test_name}: the child failed ({status}):\n{out}\n{err}"
    );
}

/// An instance with debug logging on (`loggingOn` of `fmi2Instantiate`).
pub fn logging_instance(name: &str) -> Inst {
    let (c, log) = instantiate(Some(name), CO_SIMULATION, Some(&fmu().guid), true);
    assert!(
        !c.is_null(),
        "instantiate failed: {:?}",
        log.lock().unwrap()
    );
    Inst { c, log }
}

/// The bytes of a serialized state with its payload checksum (FNV-1a 64 of the bytes after
/// the 40-byte header, at bytes 32..40) recomputed, as a forger would.
pub fn rechecksum(mut bytes: Vec<u8>) -> Vec<u8> {
    const HEADER: usize = 40;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in &bytes[HEADER..] {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    bytes[32..40].copy_from_slice(&h.to_le_bytes());
    bytes
}

/// Replace every occurrence of the f64 `from` (little endian, as postcard writes it) in the
/// payload of a serialized state by `to`; returns the new bytes and the number replaced.
pub fn replace_f64(bytes: &[u8], from: f64, to: f64) -> (Vec<u8>, usize) {
    let (f, t) = (from.to_le_bytes(), to.to_le_bytes());
    let mut out = bytes.to_vec();
    let mut n = 0;
    let mut i = 40;
    while i + 8 <= out.len() {
        if out[i..i + 8] == f {
            out[i..i + 8].copy_from_slice(&t);
            n += 1;
            i += 8;
        } else {
            i += 1;
        }
    }
    (out, n)
}
