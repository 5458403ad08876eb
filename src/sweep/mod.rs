//! Sweeps: a grid of optimizations (abilities × subjects × seeds) from one spec file, run on
//! this machine (rayon) or on a Dask cluster, resumable, then summarized.
//!
//! The folder `--out` holds `spec.json` (the spec as given), `jobs/<hash>.json`,
//! `results/<hash>.json`, `summary.csv`, `report.md`/`report.html` and the figures
//! `support_vs_ability` and `errors_vs_ability` (`.png`, `.svg`). A rerun of the same command
//! runs only the jobs without a complete result.
//!
//! Files: `spec` (the spec and its grid), `fukuchi` (the data's subjects), `hash` (canonical
//! JSON, SHA-256), `store` (the folder), `local` and `dask` (the engines), `summary` (the CSV
//! and the statistics), `figures`, `error`.
//!
//! What it may import: `pelvic_core`, [`crate::report`], [`crate::results`] (the paper's cases),
//! [`crate::error`] and [`crate::files`]; never [`crate::cli`].

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use pelvic_core::optimize::job::OptimizeResult;

use crate::error::{Error, Result};
use crate::files::{read_text, write_text};
use crate::report::sweep_report::sweep_report;

pub mod dask;
pub mod error;
mod figures;
pub mod fukuchi;
pub mod hash;
pub mod local;
pub mod spec;
pub mod store;
pub mod summary;

pub use dask::DaskOptions;
pub use error::SweepError;
pub use figures::paper_points;
pub use spec::{expand, Plan, PlannedJob, SweepSpec};

/// Which engine runs the jobs.
#[derive(Clone, Debug)]
pub enum Engine {
    /// rayon on this machine, `workers` jobs at once.
    Local {
        /// Jobs at once (one thread each).
        workers: usize,
    },
    /// The Dask driver.
    Dask(DaskOptions),
}

/// What the caller is told while a sweep runs.
pub trait SweepProgress: Sync {
    /// The grid has `total` jobs, `done` of which already have results.
    fn start(&self, total: usize, done: usize);
    /// Job `name` ended (`error`: why it failed).
    fn job(&self, name: &str, error: Option<&str>);
    /// A line for the person watching.
    fn log(&self, line: &str);
}

/// What a finished (or stopped) sweep holds.
#[derive(Debug)]
pub struct SweepOutcome {
    /// Jobs of the grid.
    pub total: usize,
    /// Jobs that already had results when the sweep started.
    pub already_done: usize,
    /// Jobs run by this invocation that produced a result.
    pub ran: usize,
    /// Wall time of this invocation (s).
    pub wall_time_s: f64,
    /// The report.
    pub report: PathBuf,
}

/// Read and expand the spec file at `path` (its folder resolves reference files).
pub fn plan(path: &Path) -> Result<Plan> {
    let text = read_text(path)?;
    let spec = SweepSpec::from_json(&text).map_err(Error::strict_json(path))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    expand(&spec, dir)
}

/// The stored results of `plan`'s jobs in `dir`, in plan order; `unusable` is told of files
/// that are there but not complete results of their job.
fn collect(
    dir: &Path,
    plan: &Plan,
    unusable: &mut dyn FnMut(&PlannedJob, &str),
) -> Vec<Option<OptimizeResult>> {
    plan.jobs
        .iter()
        .map(|j| match store::stored(dir, j) {
            store::Stored::Done(r) => Some(*r),
            store::Stored::Missing => None,
            store::Stored::Unusable(why) => {
                unusable(j, &why);
                None
            }
        })
        .collect()
}

/// Run the sweep of `spec_path` into `out_dir` on `engine`, then write the summary, figures and
/// report (also of a stopped or incomplete sweep: the report says what is missing).
pub fn run(
    spec_path: &Path,
    out_dir: &Path,
    engine: &Engine,
    progress: &dyn SweepProgress,
    stop: &AtomicBool,
) -> Result<SweepOutcome> {
    let t0 = Instant::now();
    let plan = plan(spec_path)?;
    // Every job is checked (`plan`) before anything is written. The one rule for output
    // folders: the folder that holds an output must exist; a command whose --out is itself a
    // folder creates that one folder, never a chain of missing parents.
    crate::files::create_out_folder(out_dir)?;
    store::check_folders(out_dir)?;
    write_text(&out_dir.join("spec.json"), &read_text(spec_path)?)?;
    store::write_jobs(out_dir, &plan.jobs)?;
    let before = collect(out_dir, &plan, &mut |j, why| {
        progress.log(&format!(
            "{}: {why}; running job {} again",
            store::result_path(out_dir, &j.hash).display(),
            j.job.name
        ))
    });
    let todo: Vec<&PlannedJob> = plan
        .jobs
        .iter()
        .zip(&before)
        .filter(|(_, r)| r.is_none())
        .map(|(j, _)| j)
        .collect();
    let already_done = plan.jobs.len() - todo.len();
    progress.start(plan.jobs.len(), already_done);
    let mut failures: Vec<(String, String)> = Vec::new();
    if !todo.is_empty() {
        match engine {
            Engine::Local { workers } => {
                failures = local::run(
                    out_dir,
                    &todo,
                    *workers,
                    &|j, e| progress.job(&j.job.name, e),
                    stop,
                )?;
            }
            Engine::Dask(opts) => {
                let names: HashMap<&str, &str> = todo
                    .iter()
                    .map(|j| (j.hash.as_str(), j.job.name.as_str()))
                    .collect();
                let pending = store::write_pending(out_dir, &todo)?;
                dask::run(
                    out_dir,
                    &pending,
                    opts,
                    &mut |hash, e| {
                        let name = names.get(hash).copied().unwrap_or(hash);
                        progress.job(name, e);
                        if let Some(e) = e {
                            failures.push((name.to_string(), e.to_string()));
                        }
                    },
                    &mut |line| progress.log(line),
                    stop,
                )?;
            }
        }
    }
    let after = collect(out_dir, &plan, &mut |_, _| {});
    let done: Vec<summary::Done> = plan
        .jobs
        .iter()
        .zip(&after)
        .filter_map(|(j, r)| r.as_ref().map(|r| (j, r)))
        .collect();
    write_text(
        &out_dir.join("summary.csv"),
        &summary::summary_csv(&plan, &done),
    )?;
    let figures = figures::write(out_dir, &plan, &done)?;
    let doc = sweep_report(&plan, &done, &figures);
    let report = out_dir.join("report.md");
    write_text(&report, &doc.markdown())?;
    write_text(&out_dir.join("report.html"), &doc.html())?;
    let missing = plan.jobs.len() - done.len();
    let ran = done.len().saturating_sub(already_done);
    if stop.load(Ordering::Relaxed) && missing > 0 {
        return Err(Error::Interrupted {
            what: format!(
                "{} of {} jobs have results ({ran} from this run); rerun the same command to run the other {missing}",
                done.len(),
                plan.jobs.len()
            ),
        });
    }
    if missing > 0 {
        let first = failures
            .first()
            .map(|(n, e)| format!("{n}: {e}"))
            .unwrap_or_else(|| "the engine brought no result back".into());
        return Err(SweepError::Incomplete {
            failed: missing,
            total: plan.jobs.len(),
            first,
        }
        .into());
    }
    Ok(SweepOutcome {
        total: plan.jobs.len(),
        already_done,
        ran,
        wall_time_s: t0.elapsed().as_secs_f64(),
        report,
    })
}
