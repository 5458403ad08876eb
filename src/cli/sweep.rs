//! `pelvic-assist sweep SPEC.json --out DIR`: a grid of optimizations on this machine (rayon)
//! or on a Dask cluster, with a progress bar over jobs; a rerun resumes.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};

use super::progress::stop_flag;
use crate::error::{Error, Result};
use crate::sweep::{self, DaskOptions, Engine, SweepError, SweepProgress};

/// Which engine runs the jobs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub(super) enum EngineArg {
    /// rayon on this machine, one job per core.
    Local,
    /// A Dask cluster: --address, or a loopback LocalCluster of --workers workers.
    Dask,
}

/// Options of `sweep`.
#[derive(Args, Clone, Debug)]
pub(super) struct SweepArgs {
    /// The sweep spec (JSON): abilities, subjects, seeds, objective, budget, pins.
    spec: PathBuf,
    /// The sweep folder (jobs/, results/, summary.csv, report.md); rerun to resume.
    #[arg(long, value_parser = super::file_arg::<std::path::PathBuf>)]
    out: PathBuf,
    /// Where the jobs run.
    #[arg(long, value_enum, default_value_t = EngineArg::Local)]
    engine: EngineArg,
    /// The Dask scheduler (tcp://127.0.0.1:8786); without it `--engine dask` starts a loopback
    /// LocalCluster.
    #[arg(long)]
    address: Option<String>,
    /// Jobs at once: local threads, or the LocalCluster's workers (default: the cores; at
    /// least 1).
    #[arg(long, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
    workers: Option<usize>,
    /// The Python interpreter of the Dask driver (with python/pelvic_sweep/requirements.txt);
    /// default $PELVIC_SWEEP_PYTHON, else python3.
    #[arg(long)]
    python: Option<String>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// The progress bar over jobs; its lines go to stdout when the bar is hidden (`--quiet`, or
/// stdout not a terminal).
struct Bar(ProgressBar);

impl Bar {
    fn line(&self, text: &str) {
        if self.0.is_hidden() {
            say!("{text}");
        } else {
            self.0.println(text);
        }
    }
}

impl SweepProgress for Bar {
    fn start(&self, total: usize, done: usize) {
        self.0.set_length(total as u64);
        self.0.set_position(done as u64);
        self.line(&format!(
            "{total} jobs: {done} already done, {} to run",
            total - done
        ));
    }
    fn job(&self, name: &str, error: Option<&str>) {
        match error {
            None => {
                self.0.inc(1);
                self.0.set_message(format!("last: {name}"));
            }
            Some(e) => self.line(&format!("job {name} failed: {e}")),
        }
    }
    fn log(&self, line: &str) {
        self.line(line);
    }
}

/// Run the sweep of `a`.
pub(super) fn sweep(a: SweepArgs) -> Result<()> {
    let workers = a
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let engine = match a.engine {
        EngineArg::Local if a.address.is_some() => {
            return Err(SweepError::AddressWithoutDask.into())
        }
        EngineArg::Local => Engine::Local { workers },
        EngineArg::Dask => Engine::Dask(DaskOptions {
            python: a.python.clone().unwrap_or_else(|| {
                std::env::var("PELVIC_SWEEP_PYTHON").unwrap_or_else(|_| "python3".into())
            }),
            driver_dir: sweep::dask::default_driver_dir(),
            address: a.address.clone(),
            workers,
            binary: std::env::current_exe().map_err(Error::CurrentExe)?,
        }),
    };
    // Checked before any work: the spec (and its every job) and the output folder.
    sweep::plan(&a.spec)?;
    let pb = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(0)
    };
    pb.set_style(
        ProgressStyle::with_template(
            "{prefix:>8} [{elapsed_precise}<{eta_precise}] {bar:30} {pos}/{len} jobs  {msg}",
        )
        .expect("valid template"),
    );
    pb.set_prefix("sweep");
    let bar = Bar(pb);
    let stop = stop_flag();
    let res = sweep::run(&a.spec, &a.out, &engine, &bar, &stop);
    bar.0.finish_and_clear();
    let out = res?;
    say!(
        "{} jobs ({} already done, {} run) in {:.1} s: {}",
        out.total,
        out.already_done,
        out.ran,
        out.wall_time_s,
        out.report.display()
    );
    Ok(())
}
