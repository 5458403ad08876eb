//! The distributed engine: the Python driver `pelvic_sweep` (in `python/`, on Dask) runs each
//! pending job on a Dask cluster (an existing scheduler's address, or a loopback
//! `LocalCluster` of its own) as a task whose input is the job's JSON text and whose output is
//! the result's JSON text; the driver writes the result files atomically. This side starts it,
//! reads its progress lines (`done <hash>`, `failed <hash> <why>`) and stops it by closing its
//! standard input (Ctrl-C here, or this process gone).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::Duration;

use super::error::SweepError;
use crate::error::Result;

/// Where and how the driver runs.
#[derive(Clone, Debug)]
pub struct DaskOptions {
    /// The Python interpreter with the driver's requirements installed.
    pub python: String,
    /// The folder holding the `pelvic_sweep` package.
    pub driver_dir: PathBuf,
    /// A scheduler address (`tcp://127.0.0.1:8786`); `None`: a loopback `LocalCluster`.
    pub address: Option<String>,
    /// Workers of the `LocalCluster` (one job each at a time).
    pub workers: usize,
    /// The `pelvic-assist` executable the workers run (they may override it with
    /// `PELVIC_ASSIST_BIN`).
    pub binary: PathBuf,
}

/// The driver folder of this build: `python/` of the repository it was built from, unless
/// `PELVIC_SWEEP_DRIVER` names another.
pub fn default_driver_dir() -> PathBuf {
    std::env::var_os("PELVIC_SWEEP_DRIVER")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("python"))
}

/// Run the jobs listed in `pending` (a file of hashes) of sweep folder `dir`; `event` is told
/// of each job that ended (its hash and error, if any) and `log` of the driver's other lines.
pub fn run(
    dir: &Path,
    pending: &Path,
    opts: &DaskOptions,
    event: &mut dyn FnMut(&str, Option<&str>),
    log: &mut dyn FnMut(&str),
    stop: &AtomicBool,
) -> Result<()> {
    let mut cmd = Command::new(&opts.python);
    let mut pythonpath = opts.driver_dir.clone().into_os_string();
    if let Some(old) = std::env::var_os("PYTHONPATH").filter(|p| !p.is_empty()) {
        pythonpath.push(":");
        pythonpath.push(old);
    }
    cmd.env("PYTHONPATH", pythonpath)
        .args(["-u", "-m", "pelvic_sweep", "--dir"])
        .arg(dir)
        .arg("--pending")
        .arg(pending)
        .arg("--binary")
        .arg(&opts.binary)
        .arg("--stop-on-stdin-eof");
    match &opts.address {
        Some(a) => cmd.args(["--address", a]),
        None => cmd.args(["--workers", &opts.workers.to_string()]),
    };
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .map_err(|source| SweepError::DriverSpawn {
            python: opts.python.clone(),
            source,
        })?;
    let stdin = Mutex::new(child.stdin.take());
    let stdout = child.stdout.take();
    let finished = AtomicBool::new(false);
    std::thread::scope(|s| {
        // Ctrl-C: close the driver's stdin, which it takes as the order to cancel and stop.
        s.spawn(|| {
            while !finished.load(Ordering::Relaxed) {
                if stop.load(Ordering::Relaxed) {
                    if let Ok(mut g) = stdin.lock() {
                        g.take();
                    }
                    break;
                }
                std::thread::sleep(Duration::from_millis(50));
            }
        });
        if let Some(out) = stdout {
            for line in BufReader::new(out).lines().map_while(|l| l.ok()) {
                let mut parts = line.splitn(3, ' ');
                match (parts.next(), parts.next(), parts.next()) {
                    (Some("done"), Some(hash), None) => event(hash, None),
                    (Some("failed"), Some(hash), why) => event(hash, Some(why.unwrap_or("failed"))),
                    _ => log(&line),
                }
            }
        }
        finished.store(true, Ordering::Relaxed);
    });
    let status = child.wait().map_err(crate::Error::io(&opts.python))?;
    if status.success() || stop.load(Ordering::Relaxed) {
        Ok(())
    } else {
        Err(SweepError::Driver {
            status: status.to_string(),
        }
        .into())
    }
}
