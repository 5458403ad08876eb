//! pelvic-assist, the application: the command line, the paper's study, and its report and
//! figures. The physics is `pelvic_core`, the FMU `pelvic_fmu`, the optimizer `bipop_cmaes`.
//!
//! Modules, and what each may import:
//!
//! * [`cli`]: the command line (`src/main.rs` only calls [`cli::main`]); may import everything.
//! * [`study`]: the paper's study (the computations); imports [`results`], [`report`],
//!   [`error`], [`files`], `pelvic_core` (never the FMU: the start values it writes are the
//!   design's structured names).
//! * [`results`]: what the study finds, as data (its options, the paper's cases, every type of
//!   `study.json`); imports `pelvic_core` and [`error`] only, so [`study`] and [`report`] both
//!   import it and [`report`] needs nothing of [`study`].
//! * [`sweep`]: grids of optimizations on rayon or Dask, resumable; imports [`report`],
//!   [`results`] (the paper's cases), [`error`], [`files`], `pelvic_core`.
//! * [`report`]: figures and report documents; imports `pelvic_core`, [`files`] and
//!   [`results`] (for the study's report), never [`study`] or [`cli`].
//! * [`osim`]: the device as an OpenSim model (stand-alone, or added to a user's model);
//!   imports `pelvic_core` only (and quick-xml).
//! * [`files`]: reading and writing files with errors that name them; imports [`error`].
//! * [`error`]: the application's [`Error`]; imports the error types of [`report::plot`] and
//!   `pelvic_core`.
//!
//! Units: values are SI inside (s, m, N, kg, rad) and named or documented with their unit;
//! degrees and percent appear only in what people read (figures, reports, terminal output,
//! and the `_deg` fields of results).
#![deny(unsafe_code)]
#![deny(missing_docs)]

pub mod cli;
pub mod error;
pub mod files;
pub mod osim;
pub mod report;
pub mod results;
pub mod study;
pub mod sweep;

pub use error::{Error, Result};
