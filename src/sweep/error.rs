//! What a sweep can fail with, beyond the files and jobs of the application's other errors.

use std::path::PathBuf;

use pelvic_core::json::JsonError;

/// An error of a sweep: its spec, its subjects, its engine.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The spec names something impossible (an empty grid, a value twice, a bad subject).
    #[error("sweep spec: {0}")]
    Spec(String),
    /// A subject entry whose case overrides are refused.
    #[error("sweep spec: subject `{label}`: {source}")]
    Subject {
        /// The subject's label.
        label: String,
        /// What the strict reader refused, with the path of the key.
        source: JsonError,
    },
    /// A subject's gait reference file could not be read or is not a JSON object.
    #[error("sweep spec: subject `{label}`: gait reference {}: {message}", path.display())]
    ReferenceFile {
        /// The subject's label.
        label: String,
        /// The reference file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A job of the grid is refused (its objective, pins or optimizer settings).
    #[error("sweep spec: job `{name}`: {source}")]
    Job {
        /// The job's name.
        name: String,
        /// What the strict job reader refused, with the path of the key.
        source: JsonError,
    },
    /// A job of the grid that `optimize --job` would refuse (its pins, start design, reference
    /// or case), found before any file is written.
    #[error("sweep spec: job `{name}`: {source}")]
    Checked {
        /// The job's name.
        name: String,
        /// Why the job cannot run.
        source: Box<pelvic_core::optimize::job::JobError>,
    },
    /// A sweep folder's `jobs/` or `results/` that is a symlink (or not a folder): refused, a
    /// sweep writes only into its own folder.
    #[error("{}: {what}; refused: a sweep writes only into its own folder", path.display())]
    UnsafeFolder {
        /// The folder.
        path: PathBuf,
        /// What it is.
        what: String,
    },
    /// A scheduler address for the local engine.
    #[error("--address names a Dask scheduler: add --engine dask")]
    AddressWithoutDask,
    /// The distributed engine's driver could not be started.
    #[error("cannot start the sweep driver `{python} -m pelvic_sweep`: {source} (set up the driver's venv as the README says, and pass --python)")]
    DriverSpawn {
        /// The Python interpreter.
        python: String,
        /// Why it could not start.
        source: std::io::Error,
    },
    /// The distributed engine's driver ended with an error.
    #[error("the sweep driver failed ({status}); its messages are above")]
    Driver {
        /// Its exit status.
        status: String,
    },
    /// Jobs that ran and failed, or that the engine did not bring back.
    #[error("{failed} of {total} jobs have no result (rerun the same command to retry only those): {first}")]
    Incomplete {
        /// Jobs without a result.
        failed: usize,
        /// Jobs of the sweep.
        total: usize,
        /// The first failure's message.
        first: String,
    },
}
