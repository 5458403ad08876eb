//! The workspace's one Rust test host of FMI 2.0 FMUs, which sees an FMU only as an importer
//! does: [`Fmu::load`] unpacks any `.fmu` archive into a folder of its own per process, reads
//! the variables (name, value reference, type, causality, start), the GUID, the model
//! identifier and the model structure from its `modelDescription.xml`, loads
//! `binaries/<platform>/<modelIdentifier>.<ext>` for this build's platform
//! (`fmi_glue::package::platform()`: `linux64`, `win64`, `aarch64-linux`, ...) and binds the
//! FMI 2.0 functions; an [`Inst`] is one instance driven through them, whose logger callback
//! records every message.
//!
//! Which FMU to test (an environment variable or a build of it) is each suite's own choice:
//! the pelvis FMU's C-ABI tests (`crates/fmu/tests/support`) and the hip controller's
//! (`crates/controller-fmu/tests/support`) locate theirs and hand the path to [`Fmu::load`];
//! [`cargo`] has what both need to build one.
//!
//! All `unsafe` code of the host is in one module (`ffi`), each block with its `// SAFETY:`
//! comment; every other module is safe code.
#![deny(unsafe_code)]
#![deny(missing_docs)]

mod archive;
pub mod cargo;
mod description;
mod ffi;

pub use description::Variable;
pub use ffi::{
    logger, missing_exports, Api, Callbacks, Comp, Inst, LoggerFn, State, Vr, CO_SIMULATION,
    DISCARD, ERROR, FATAL, LAST_SUCCESSFUL_TIME, MODEL_EXCHANGE, NAMES, OK, TERMINATED, WARNING,
};

use std::collections::HashMap;
use std::ffi::c_int;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// One message the FMU logged.
#[derive(Clone, Debug)]
pub struct Msg {
    /// The instance name the FMU passed.
    pub instance: String,
    /// The status (`fmi2OK`, ..., `fmi2Fatal`).
    pub status: c_int,
    /// The log category.
    pub category: String,
    /// The format argument (the FMUs on fmi-glue always pass `"%s"`).
    pub format: String,
    /// The text (the one variadic argument).
    pub text: String,
}

/// Where an instance's messages go (its `componentEnvironment`).
pub type Log = Mutex<Vec<Msg>>;

/// An unpacked FMU with its binary loaded.
pub struct Fmu {
    /// The `.fmu` archive.
    pub path: PathBuf,
    /// The folder it was unpacked into (this process's own).
    pub dir: PathBuf,
    /// The binary loaded: `binaries/<platform>/<modelIdentifier>.<ext>` under [`Fmu::dir`].
    pub so: PathBuf,
    /// The text of `modelDescription.xml`.
    pub xml: String,
    /// Its `guid`.
    pub guid: String,
    /// The `modelIdentifier` of Co-Simulation (else of Model Exchange).
    pub model_identifier: String,
    /// The `ScalarVariable`s in file order.
    pub vars: Vec<Variable>,
    /// Position in [`Fmu::vars`] of each variable name.
    pub by_name: HashMap<String, usize>,
    /// `ModelStructure/Outputs`: each output's 1-based index with its dependencies.
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// `ModelStructure/InitialUnknowns`: the 1-based indices.
    pub initial_unknowns: Vec<usize>,
    /// Every FMI 2.0 function of the binary ([`NAMES`]).
    pub api: Api,
}

impl Fmu {
    /// Unpack the archive at `path`, read its model description and load its binary for this
    /// platform, binding every function of [`NAMES`]. Panics naming what is wrong (not a zip
    /// archive, a backslash in an entry name, no binary for this platform, a function not
    /// exported, ...): a test host has no use for a half-loaded FMU.
    pub fn load(path: &Path) -> Fmu {
        let dir = archive::unpack(path);
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .unwrap_or_else(|e| panic!("{}: modelDescription.xml: {e}", path.display()));
        let d = description::parse(&xml);
        let platform = fmi_glue::package::platform();
        let ext = fmi_glue::package::binary_extension(platform)
            .unwrap_or_else(|| panic!("FMI names no platform folder for this build"));
        let so = dir
            .join("binaries")
            .join(platform)
            .join(format!("{}.{ext}", d.model_identifier));
        assert!(
            so.is_file(),
            "{}: no binary for this platform ({} missing)",
            path.display(),
            so.strip_prefix(&dir).unwrap_or(&so).display()
        );
        let api = Api::load(&so)
            .unwrap_or_else(|missing| panic!("{}: not exported: {missing:?}", so.display()));
        let by_name = d
            .vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Fmu {
            path: path.to_path_buf(),
            dir,
            so,
            xml,
            guid: d.guid,
            model_identifier: d.model_identifier,
            vars: d.vars,
            by_name,
            outputs: d.outputs,
            initial_unknowns: d.initial_unknowns,
            api,
        }
    }

    /// The variable `name`; panics if there is none.
    pub fn var(&self, name: &str) -> &Variable {
        &self.vars[*self
            .by_name
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))]
    }

    /// The value reference of `name`; panics if there is no such variable.
    pub fn vr(&self, name: &str) -> Vr {
        self.var(name).vr
    }

    /// Every Real output (name, value reference), in file order.
    pub fn real_outputs(&self) -> Vec<(String, Vr)> {
        self.vars
            .iter()
            .filter(|v| v.causality == "output" && v.ty == "Real")
            .map(|v| (v.name.clone(), v.vr))
            .collect()
    }

    /// The `fmuResourceLocation` of this FMU: a `file:` URI of its unpacked `resources`.
    pub fn resource_location(&self) -> String {
        archive::file_uri(&self.dir.join("resources"))
    }

    /// A Co-Simulation instance named `name` with this FMU's GUID, logging off; panics with
    /// the FMU's messages if it refuses.
    pub fn instance(&self, name: &str) -> Inst<'_> {
        self.instantiate(Some(name), CO_SIMULATION, Some(&self.guid), false)
            .unwrap_or_else(|log| panic!("instantiate failed: {:?}", log.lock().unwrap()))
    }

    /// As [`Fmu::instance`] with debug logging on (`loggingOn` of `fmi2Instantiate`).
    pub fn logging_instance(&self, name: &str) -> Inst<'_> {
        self.instantiate(Some(name), CO_SIMULATION, Some(&self.guid), true)
            .unwrap_or_else(|log| panic!("instantiate failed: {:?}", log.lock().unwrap()))
    }
}

/// The path in the environment variable `var` when it is set and not empty: how a suite is
/// handed an FMU built elsewhere (the multi-platform one under Wine and qemu).
pub fn env_path(var: &str) -> Option<PathBuf> {
    std::env::var_os(var)
        .filter(|p| !p.is_empty())
        .map(PathBuf::from)
}

/// The resident set size of this process (bytes), from `/proc/self/statm`.
#[cfg(target_os = "linux")]
pub fn rss_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * ffi::page_size()
}
