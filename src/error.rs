//! The application's one error type: what the command line and the study can fail with.
//!
//! Every message names what went wrong and, for files, which file; the command line prints it
//! after `error: `. Errors of the layers below (`pelvic_core`) are carried whole.

use std::num::ParseFloatError;
use std::path::PathBuf;

use pelvic_core::json::JsonError;
use pelvic_core::model::device::DesignFileError;
use pelvic_core::model::error::ModelError;
use pelvic_core::optimize::job::JobError;
use pelvic_core::trial::{StorageError, TrialError};

use crate::report::plot::FigureError;

/// An error of the application layer.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file or folder could not be read, written or created.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A JSON file could not be parsed, or a value could not be written as JSON to it.
    #[error("{}: {source}", path.display())]
    Json {
        /// The file read or to be written.
        path: PathBuf,
        /// The JSON error.
        source: serde_json::Error,
    },
    /// A result would not read back as written: a number in it is not finite (JSON has no NaN or
    /// infinity, so serde_json would write `null`). Nothing is written.
    #[error("{}: not written: a value is not a finite number, it would read back as null ({source})", path.display())]
    NotFinite {
        /// The file that was to be written.
        path: PathBuf,
        /// Where reading back failed.
        source: serde_json::Error,
    },
    /// A JSON input refused by the strict reader (not an object, a key twice, unknown keys).
    #[error("{}: {source}", path.display())]
    StrictJson {
        /// The file read.
        path: PathBuf,
        /// What is wrong, with the path of the offending key.
        source: JsonError,
    },
    /// An OpenSim Storage file could not be read.
    #[error("{}: {source}", path.display())]
    Storage {
        /// The file.
        path: PathBuf,
        /// What is wrong with it, with the line and column.
        source: StorageError,
    },
    /// A trial gives no gait reference (a missing column, no full stride, events outside).
    #[error(transparent)]
    Trial(#[from] TrialError),
    /// The model rejected the case, the design or the ability.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A design preset or file could not be loaded.
    #[error(transparent)]
    Design(#[from] DesignFileError),
    /// The optimization job failed.
    #[error(transparent)]
    Job(#[from] JobError),
    /// A sweep's spec, subjects or engine failed.
    #[error(transparent)]
    Sweep(#[from] crate::sweep::SweepError),
    /// The OpenSim export failed (`osim`).
    #[error(transparent)]
    Osim(#[from] crate::osim::OsimError),
    /// A user's OpenSim model cannot take the device (`osim --into`).
    #[error("{}: {source}", path.display())]
    OsimModel {
        /// The model file.
        path: PathBuf,
        /// Why.
        source: crate::osim::OsimError,
    },
    /// A README's generated blocks could not be rewritten (`report --readme`): nothing written.
    #[error("{}: {source}", path.display())]
    ReadmeBlocks {
        /// The README.
        path: PathBuf,
        /// Which block's markers are missing.
        source: crate::report::readme_blocks::BlockError,
    },
    /// A thread pool could not be built.
    #[error("cannot start the worker threads: {0}")]
    ThreadPool(String),
    /// A figure could not be drawn or written.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// A `--pin` without `=`.
    #[error("--pin `{0}`: expected NAME=VALUE")]
    PinSyntax(String),
    /// A `--pin` whose value is not a number.
    #[error("--pin `{pin}`: {source}")]
    PinValue {
        /// The argument as given.
        pin: String,
        /// Why the value is not a number.
        source: ParseFloatError,
    },
    /// An unknown `--restart` strategy.
    #[error("--restart `{0}`: expected none, ipop or bipop")]
    Restart(String),
    /// An unknown `--objective`.
    #[error("--objective: {0}")]
    Objective(String),
    /// Ctrl-C: the run stopped early; what it wrote is complete (the command line exits 130).
    #[error("interrupted: {what}")]
    Interrupted {
        /// What was kept and what was not run.
        what: String,
    },
    /// Options that cannot go together (what clap cannot say).
    #[error("{0}")]
    Usage(String),
    /// A study folder holds no damped stable optimum to check on the subjects.
    #[error("{}: the study has no damped stable optimum to check on the subjects (its section \"gaits that last\" did not run)", .0.display())]
    NoDampedOptima(PathBuf),
    /// The study found no ability-0 case to analyse the sensitivity of.
    #[error("no ability-0 case")]
    NoAbilityZeroCase,
    /// This executable's path could not be found (to locate the FMU's cdylib beside it).
    #[error("cannot locate this executable: {0}")]
    CurrentExe(std::io::Error),
    /// This executable's path has no parent directory.
    #[error("the executable has no directory")]
    ExeDir,
    /// The FMU's cdylib is not beside this executable.
    #[error("{} not found: build it with `cargo build --release` (or run `cargo run --release -p fmu_build`)", .0.display())]
    NoCdylib(PathBuf),
    /// An existing FMU holds platforms a host-only package would drop.
    #[error("{} holds binaries for {}; this build has {} only, so it is not replaced (remove it first, or write elsewhere with --out); the portable FMU is `bash scripts/cross-build.sh`", .path.display(), .existing.join(", "), .new)]
    WouldDropPlatforms {
        /// The archive.
        path: PathBuf,
        /// Its platform folders (FMI 2.0 names).
        existing: Vec<&'static str>,
        /// This build's platform folder.
        new: &'static str,
    },
}

/// The application's result.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Error {
        let path = path.into();
        move |source| Error::Io { path, source }
    }

    /// A `map_err` for a strict-JSON error on `path`.
    pub fn strict_json(path: impl Into<PathBuf>) -> impl FnOnce(JsonError) -> Error {
        let path = path.into();
        move |source| Error::StrictJson { path, source }
    }

    /// A `map_err` for a JSON error on `path`.
    pub fn json(path: impl Into<PathBuf>) -> impl FnOnce(serde_json::Error) -> Error {
        let path = path.into();
        move |source| Error::Json { path, source }
    }
}
