//! FMI 2.0 Co-Simulation FMU of the model (`PelvicAssist.fmu`); see `docs/FMU.md`. The
//! generic FMI machinery (state machine, guard, logging, XML writing, FMU-state framing,
//! the C ABI, packaging) is `fmi_glue`; this crate is the model's side of it, and its
//! cdylib is the FMU's shared library.
//!
//! * [`variables`]: the one ordered variable table (rows built in [`table`]); everything
//!   below is derived from it. [`params`] and [`outputs`] say where each value lives.
//! * [`description`]: the rest of `modelDescription.xml` (units, enumerations, log
//!   categories, capabilities) and the GUID.
//! * [`instance`]: [`PelvisFmu`], the model behind an instance (get/set, [`fmi_glue::FmuModel`]);
//!   [`step`]: the Co-Simulation step; [`model_exchange`]: the continuous states, derivatives,
//!   time and state events; [`snapshot`]: the FMU state's data and checks (no import of
//!   [`instance`]); [`state_io`]: its capture, restore and byte form (imports both).
//! * [`package`]: the `.fmu` archive and its HTML documentation.
//! * [`error`]: [`PelvisError`], the model's failures (the core's `ModelError` carried whole).
//! * [`rods`]: the rod count an FMU describes: one library serves 1 to 12 rods, the archive's
//!   token selecting the count at instantiation (`fmu_build --rods n`).
//! * [`exports`]: the 44 `fmi2*` and 75 `fmi3*` C functions of the cdylib
//!   (`fmi_glue::export_fmi2!`, `fmi_glue::export_fmi3!`), the
//!   only module allowed `unsafe_code`.
#![deny(unsafe_code)]
#![deny(missing_docs)]

pub mod description;
pub mod error;
#[allow(unsafe_code)]
pub mod exports;
pub mod instance;
pub mod model_exchange;
pub mod outputs;
pub mod package;
pub mod params;
pub mod rods;
pub mod snapshot;
pub mod state_io;
pub mod step;
pub mod table;
pub mod variables;

pub use description::{fmi3_model_description_xml, fmi3_token, guid, model_description_xml};
pub use error::{PelvisError, Stage};
pub use instance::PelvisFmu;

/// The FMU's model identifier (binary name, `modelIdentifier` attribute).
pub const MODEL_IDENTIFIER: &str = "PelvicAssist";
