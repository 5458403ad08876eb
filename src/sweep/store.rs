//! A sweep's folder: `jobs/<hash>.json` (each job's canonical JSON: its bytes hash to its
//! name), `results/<hash>.json` (its `optimize` result, written whole or not at all),
//! `pending.txt` (the hashes an engine is asked to run).
//!
//! A job is done when its result file exists, parses, was not interrupted and holds the very
//! same job; anything else (missing, half a file from another tool, a stale job) is run again.

use std::path::{Path, PathBuf};

use pelvic_core::optimize::job::OptimizeResult;

use super::spec::PlannedJob;
use crate::error::{Error, Result};
use crate::files::{result_json, write_text};

/// The folder of job files.
pub fn jobs_dir(dir: &Path) -> PathBuf {
    dir.join("jobs")
}

/// The folder of result files.
pub fn results_dir(dir: &Path) -> PathBuf {
    dir.join("results")
}

/// The result file of job `hash`.
pub fn result_path(dir: &Path, hash: &str) -> PathBuf {
    results_dir(dir).join(format!("{hash}.json"))
}

/// Refuse a sweep folder whose `jobs/` or `results/` is a symlink or not a folder (a sweep
/// writes only into its own folder, never through a link to another).
pub fn check_folders(dir: &Path) -> Result<()> {
    for d in [jobs_dir(dir), results_dir(dir)] {
        let what = match std::fs::symlink_metadata(&d) {
            Err(_) => continue,
            Ok(m) if m.file_type().is_symlink() => match std::fs::read_link(&d) {
                Ok(to) => format!("a symlink (to {})", to.display()),
                Err(_) => "a symlink".into(),
            },
            Ok(m) if !m.is_dir() => "not a folder".into(),
            Ok(_) => continue,
        };
        return Err(super::SweepError::UnsafeFolder { path: d, what }.into());
    }
    Ok(())
}

/// Create the folders and write every job file that is missing or differs.
pub fn write_jobs(dir: &Path, jobs: &[PlannedJob]) -> Result<()> {
    check_folders(dir)?;
    for d in [jobs_dir(dir), results_dir(dir)] {
        if !d.is_dir() {
            std::fs::create_dir(&d).map_err(Error::io(&d))?;
        }
    }
    for j in jobs {
        let path = jobs_dir(dir).join(format!("{}.json", j.hash));
        let old = atomic_file::read_text_bounded(&path, crate::files::JSON_CAP_BYTES).ok();
        if old.as_deref() != Some(j.canonical.as_str()) {
            write_text(&path, &j.canonical)?;
        }
    }
    Ok(())
}

/// What the results folder holds for a job.
#[derive(Debug)]
pub enum Stored {
    /// A complete result of this very job.
    Done(Box<OptimizeResult>),
    /// No result file.
    Missing,
    /// A file that is not a complete result of this job (why).
    Unusable(String),
}

/// The stored result of `job`, if it is a complete result of it.
pub fn stored(dir: &Path, job: &PlannedJob) -> Stored {
    let path = result_path(dir, &job.hash);
    let Ok(text) = atomic_file::read_text_bounded(&path, crate::files::JSON_CAP_BYTES) else {
        return Stored::Missing;
    };
    match serde_json::from_str::<OptimizeResult>(&text) {
        Err(e) => Stored::Unusable(format!("does not parse ({e})")),
        Ok(r) if r.interrupted => Stored::Unusable("an interrupted run".into()),
        Ok(r) if r.job != job.job => Stored::Unusable("the result of another job".into()),
        Ok(r) => Stored::Done(Box::new(r)),
    }
}

/// Write the result of `job` whole or not at all.
pub fn write_result(dir: &Path, job: &PlannedJob, result: &OptimizeResult) -> Result<()> {
    let path = result_path(dir, &job.hash);
    write_text(&path, &result_json(&path, result)?)?;
    // Read back what was written: a result that would not be taken as done on a rerun (a
    // non-finite number written as null, say) is an error now, not a job run forever.
    match stored(dir, job) {
        Stored::Done(_) => Ok(()),
        Stored::Missing => Err(Error::io(&path)(std::io::Error::other(
            "vanished after writing",
        ))),
        Stored::Unusable(why) => Err(Error::io(&path)(std::io::Error::other(format!(
            "the result written {why}"
        )))),
    }
}

/// Write the hashes an engine is to run, one per line.
pub fn write_pending(dir: &Path, todo: &[&PlannedJob]) -> Result<PathBuf> {
    let path = dir.join("pending.txt");
    let text: String = todo.iter().map(|j| format!("{}\n", j.hash)).collect();
    write_text(&path, &text)?;
    Ok(path)
}
