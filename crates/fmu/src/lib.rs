//! FMI 2.0 Co-Simulation FMU of the model (`PelvicAssist.fmu`); see `docs/FMU.md`.
//!
//! * [`variables`]: the one ordered variable table; everything below is derived from it.
//! * [`xml`]: `modelDescription.xml` and the instantiation token (GUID).
//! * [`state`]: the FMI 2.0 state machine (modes, functions, allowed-state masks).
//! * [`instance`]: one instance in safe Rust (the guard, get/set, stepping, FMU states).
//! * [`logging`]: log categories and debug-logging switches.
//! * [`abi`]: the 34 exported `fmi2*` C functions: the only `unsafe` code of the crate.
//! * [`package`]: the `.fmu` archive and its HTML documentation.
#![warn(missing_docs)]

pub mod abi;
pub mod instance;
pub mod logging;
pub mod package;
pub mod state;
pub mod variables;
pub mod xml;

pub use xml::{guid, model_description_xml};

/// The FMU's model identifier (binary name, `modelIdentifier` attribute).
pub const MODEL_IDENTIFIER: &str = "PelvicAssist";
