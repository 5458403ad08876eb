//! The local engine: `workers` jobs at once, one per thread, each job's own per-generation
//! parallelism off (its evaluations run in a one-thread rayon pool of its own); the results are
//! those of any thread count (a test compares).

use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;

use pelvic_core::optimize::job::{self, OptimizeResult};

use super::spec::PlannedJob;
use super::store;
use crate::error::{Error, Result};

/// Run `job` with its generations evaluated on `threads` threads.
pub fn run_job(job: &PlannedJob, threads: usize, stop: &AtomicBool) -> Result<OptimizeResult> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::ThreadPool(e.to_string()))?;
    Ok(pool.install(|| job::run(&job.job, &mut |_| {}, stop))?)
}

/// Run every job of `todo` on `workers` threads, writing each result into `dir`'s results as it
/// comes; `done` is told of each job that ended (its error, if any). After `stop` is set no job
/// starts, a running one stops after its generation and its (interrupted) result is not kept.
/// Returns the failures (job name, message).
///
/// The workers are plain threads taking the next job from a shared counter, each job in a
/// one-thread rayon pool: a rayon pool over jobs would let a thread waiting in a job's nested
/// pool start another job meanwhile (more jobs at once than workers, and their wall times
/// counting each other's).
pub fn run(
    dir: &Path,
    todo: &[&PlannedJob],
    workers: usize,
    done: &(dyn Fn(&PlannedJob, Option<&str>) + Sync),
    stop: &AtomicBool,
) -> Result<Vec<(String, String)>> {
    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    let work = || -> Result<()> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .map_err(|e| Error::ThreadPool(e.to_string()))?;
        loop {
            let k = next.fetch_add(1, Ordering::Relaxed);
            let Some(j) = todo.get(k) else {
                return Ok(());
            };
            if stop.load(Ordering::Relaxed) {
                return Ok(());
            }
            let outcome = pool.install(|| job::run(&j.job, &mut |_| {}, stop));
            let outcome = outcome.map_err(Error::from).and_then(|r| {
                if r.interrupted {
                    Ok(false)
                } else {
                    store::write_result(dir, j, &r).map(|()| true)
                }
            });
            match outcome {
                Ok(true) => done(j, None),
                Ok(false) => {}
                Err(e) => {
                    let msg = e.to_string();
                    done(j, Some(&msg));
                    if let Ok(mut f) = failures.lock() {
                        f.push((j.job.name.clone(), msg));
                    }
                }
            }
        }
    };
    let results: Vec<Result<()>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..workers.clamp(1, todo.len().max(1)))
            .map(|_| s.spawn(work))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(Error::ThreadPool("a worker panicked".into())))
            })
            .collect()
    });
    results.into_iter().collect::<Result<Vec<()>>>()?;
    Ok(failures.into_inner().unwrap_or_default())
}
