//! HipController.fmu for the C-ABI tests: packaged by `fmu_build` (run once per process,
//! a no-op build when up to date) or `$PELVIC_CONTROLLER_FMU`, unpacked, its binary loaded
//! with libloading and its modelDescription.xml read with quick-xml. The callback types and
//! the logger are the pelvis FMU tests' (`fmu_support`), which this parametrises by path.
#![allow(dead_code, non_snake_case)]

use crate::fmu_support::{logger, target_dir, Callbacks, Comp, Log, State, Vr, CO_SIMULATION};
use libloading::Library;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CString};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The FMI functions these tests call, loaded from the binary.
pub struct Api {
    _lib: Library,
    pub fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    pub fmi2Instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Comp,
    pub fmi2FreeInstance: unsafe extern "C" fn(Comp),
    pub fmi2SetupExperiment: unsafe extern "C" fn(Comp, c_int, f64, f64, c_int, f64) -> c_int,
    pub fmi2EnterInitializationMode: unsafe extern "C" fn(Comp) -> c_int,
    pub fmi2ExitInitializationMode: unsafe extern "C" fn(Comp) -> c_int,
    pub fmi2Terminate: unsafe extern "C" fn(Comp) -> c_int,
    pub fmi2Reset: unsafe extern "C" fn(Comp) -> c_int,
    pub fmi2GetReal: unsafe extern "C" fn(Comp, *const Vr, usize, *mut f64) -> c_int,
    pub fmi2SetReal: unsafe extern "C" fn(Comp, *const Vr, usize, *const f64) -> c_int,
    pub fmi2GetInteger: unsafe extern "C" fn(Comp, *const Vr, usize, *mut c_int) -> c_int,
    pub fmi2DoStep: unsafe extern "C" fn(Comp, f64, f64, c_int) -> c_int,
    pub fmi2GetFMUstate: unsafe extern "C" fn(Comp, *mut State) -> c_int,
    pub fmi2SetFMUstate: unsafe extern "C" fn(Comp, State) -> c_int,
    pub fmi2FreeFMUstate: unsafe extern "C" fn(Comp, *mut State) -> c_int,
    pub fmi2SerializedFMUstateSize: unsafe extern "C" fn(Comp, State, *mut usize) -> c_int,
    pub fmi2SerializeFMUstate: unsafe extern "C" fn(Comp, State, *mut c_char, usize) -> c_int,
    pub fmi2DeSerializeFMUstate:
        unsafe extern "C" fn(Comp, *const c_char, usize, *mut State) -> c_int,
}

/// The unpacked FMU.
pub struct Fmu {
    pub dir: PathBuf,
    pub so: PathBuf,
    pub guid: String,
    /// (name, value reference, causality, start) in file order.
    pub vars: Vec<(String, Vr, String, Option<f64>)>,
    pub by_name: HashMap<String, usize>,
    pub api: Api,
    /// Every exported symbol name the pelvis tests check is present (`fmu_support::NAMES`).
    pub missing: Vec<&'static str>,
}

impl Fmu {
    /// Value reference of `name`.
    pub fn vr(&self, name: &str) -> Vr {
        self.vars[*self
            .by_name
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))]
        .1
    }
}

fn build() -> PathBuf {
    if let Some(p) = std::env::var_os("PELVIC_CONTROLLER_FMU").filter(|p| !p.is_empty()) {
        return PathBuf::from(p);
    }
    let target = target_dir();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let st = std::process::Command::new(cargo)
        .args(["run", "--release", "-p", "fmu_build"])
        .env("CARGO_TARGET_DIR", &target)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .status()
        .expect("run cargo run -p fmu_build");
    assert!(st.success(), "cargo run --release -p fmu_build failed");
    target.join("fmu").join("HipController.fmu")
}

fn unpack(fmu: &Path) -> PathBuf {
    let dir = crate::fmu_support::unpack_dir(fmu);
    let f = std::fs::File::open(fmu).expect("open the FMU");
    zip::ZipArchive::new(f)
        .expect("the FMU is a zip archive")
        .extract(&dir)
        .expect("unzip the FMU");
    dir
}

type Vars = Vec<(String, Vr, String, Option<f64>)>;

fn parse(xml: &str) -> (String, Vars) {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let (mut guid, mut vars) = (String::new(), Vars::new());
    loop {
        let e = match r.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => e,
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
        match e.name().as_ref() {
            "fmiModelDescription" => guid = attrs["guid"].clone(),
            "ScalarVariable" => vars.push((
                attrs["name"].clone(),
                attrs["valueReference"].parse().unwrap(),
                attrs.get("causality").cloned().unwrap_or("local".into()),
                None,
            )),
            "Real" if !vars.is_empty() => {
                vars.last_mut().unwrap().3 = attrs.get("start").map(|s| s.parse().unwrap());
            }
            _ => {}
        }
    }
    (guid, vars)
}

/// The FMU, built and loaded once per process.
pub fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = unpack(&build());
        let so = dir
            .join("binaries")
            .join("linux64")
            .join("HipController.so");
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).expect("XML");
        let (guid, vars) = parse(&xml);
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.0.clone(), i))
            .collect();
        // SAFETY: loading the FMU's binary runs no initialisation code of ours (Rust cdylibs
        // have no constructors); the library stays loaded for the process.
        let lib = unsafe { Library::new(&so) }.expect("dlopen the FMU binary");
        let missing = crate::fmu_support::NAMES
            .iter()
            .copied()
            // SAFETY: only looks the symbol up; it is not called.
            .filter(|n| unsafe { lib.get::<*const c_void>(n.as_bytes()) }.is_err())
            .collect();
        macro_rules! sym {
            ($name:ident) => {
                // SAFETY: the symbol is the FMI 2.0 function of that name, whose C signature
                // is the declared field type (fmi2FunctionTypes.h).
                *unsafe { lib.get(stringify!($name).as_bytes()) }
                    .unwrap_or_else(|e| panic!("{} is not exported: {e}", stringify!($name)))
            };
        }
        let api = Api {
            fmi2GetVersion: sym!(fmi2GetVersion),
            fmi2Instantiate: sym!(fmi2Instantiate),
            fmi2FreeInstance: sym!(fmi2FreeInstance),
            fmi2SetupExperiment: sym!(fmi2SetupExperiment),
            fmi2EnterInitializationMode: sym!(fmi2EnterInitializationMode),
            fmi2ExitInitializationMode: sym!(fmi2ExitInitializationMode),
            fmi2Terminate: sym!(fmi2Terminate),
            fmi2Reset: sym!(fmi2Reset),
            fmi2GetReal: sym!(fmi2GetReal),
            fmi2SetReal: sym!(fmi2SetReal),
            fmi2GetInteger: sym!(fmi2GetInteger),
            fmi2DoStep: sym!(fmi2DoStep),
            fmi2GetFMUstate: sym!(fmi2GetFMUstate),
            fmi2SetFMUstate: sym!(fmi2SetFMUstate),
            fmi2FreeFMUstate: sym!(fmi2FreeFMUstate),
            fmi2SerializedFMUstateSize: sym!(fmi2SerializedFMUstateSize),
            fmi2SerializeFMUstate: sym!(fmi2SerializeFMUstate),
            fmi2DeSerializeFMUstate: sym!(fmi2DeSerializeFMUstate),
            _lib: lib,
        };
        Fmu {
            dir,
            so,
            guid,
            vars,
            by_name,
            api,
            missing,
        }
    })
}

/// An instance driven through the C ABI; freed on drop.
pub struct Inst {
    pub c: Comp,
    pub log: Box<Log>,
}

/// Instantiate with explicit arguments; the component (maybe null) and its log.
pub fn instantiate(ty: c_int, guid: Option<&str>) -> (Comp, Box<Log>) {
    let f = fmu();
    let log: Box<Log> = Box::default();
    let cb = Callbacks {
        logger: Some(logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        env: &*log as *const Log as *mut c_void,
    };
    let guid = guid.map(|g| CString::new(g).unwrap());
    let loc = CString::new(format!("file://{}/resources", f.dir.display())).unwrap();
    // SAFETY: valid C strings (or null), callbacks valid for the call, `log` outlives the
    // instance (owned by the caller next to it).
    let c = unsafe {
        (f.api.fmi2Instantiate)(
            c"ctrl".as_ptr(),
            ty,
            guid.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
            loc.as_ptr(),
            &cb,
            0,
            0,
        )
    };
    (c, log)
}

impl Inst {
    /// A Co-Simulation instance with the right GUID.
    pub fn new() -> Inst {
        let (c, log) = instantiate(CO_SIMULATION, Some(&fmu().guid));
        assert!(
            !c.is_null(),
            "instantiate failed: {:?}",
            log.lock().unwrap()
        );
        Inst { c, log }
    }
    /// Whether some message contains `text`.
    pub fn logged(&self, text: &str) -> bool {
        self.log
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.text.contains(text))
    }

    // SAFETY (all methods below): `self.c` is a live instance of the loaded FMU; the pointers
    // passed point to buffers of the stated lengths that live for the call.

    /// setup + enter + exit; the first non-OK status.
    pub fn init(&self, stop: Option<f64>) -> c_int {
        let a = &fmu().api;
        unsafe {
            let s = (a.fmi2SetupExperiment)(
                self.c,
                0,
                0.0,
                0.0,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            );
            if s != 0 {
                return s;
            }
            let s = (a.fmi2EnterInitializationMode)(self.c);
            if s != 0 {
                return s;
            }
            (a.fmi2ExitInitializationMode)(self.c)
        }
    }
    pub fn do_step(&self, t: f64, h: f64) -> c_int {
        unsafe { (fmu().api.fmi2DoStep)(self.c, t, h, 1) }
    }
    pub fn reset(&self) -> c_int {
        unsafe { (fmu().api.fmi2Reset)(self.c) }
    }
    pub fn set(&self, names: &[&str], v: &[f64]) -> c_int {
        let vr: Vec<Vr> = names.iter().map(|n| fmu().vr(n)).collect();
        unsafe { (fmu().api.fmi2SetReal)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get(&self, names: &[&str]) -> (c_int, Vec<f64>) {
        let vr: Vec<Vr> = names.iter().map(|n| fmu().vr(n)).collect();
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { (fmu().api.fmi2GetReal)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get(&[name]);
        assert_eq!(s, 0, "get {name}");
        v[0]
    }
    pub fn get_state(&self, s: &mut State) -> c_int {
        unsafe { (fmu().api.fmi2GetFMUstate)(self.c, s) }
    }
    pub fn set_state(&self, s: State) -> c_int {
        unsafe { (fmu().api.fmi2SetFMUstate)(self.c, s) }
    }
    pub fn free_state(&self, s: &mut State) -> c_int {
        unsafe { (fmu().api.fmi2FreeFMUstate)(self.c, s) }
    }
    pub fn serialize(&self, s: State) -> Vec<u8> {
        let a = &fmu().api;
        let mut n = 0usize;
        assert_eq!(
            unsafe { (a.fmi2SerializedFMUstateSize)(self.c, s, &mut n) },
            0
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe { (a.fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr().cast(), n) },
            0
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8], s: &mut State) -> c_int {
        unsafe {
            (fmu().api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), s)
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used afterwards.
        unsafe { (fmu().api.fmi2FreeInstance)(self.c) }
    }
}
