//! Terminal feedback of long runs: the optimizer's progress bar, and Ctrl-C as a stop request.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use indicatif::{ProgressBar, ProgressStyle};
use pelvic_core::optimize::job::JobProgress;

/// Ctrl-C sets the flag; the optimizer stops after the current generation, keeping its best.
pub(super) fn stop_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    // A second handler (a second study phase) cannot be installed: keep the first.
    let _ = ctrlc::set_handler(move || f.store(true, Ordering::Relaxed));
    flag
}

/// A bar of `total` evaluations labelled `label`; hidden when `quiet`.
pub(super) fn progress_bar(quiet: bool, total: u64, label: &str) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(total);
    pb.set_style(
        ProgressStyle::with_template(
            "{prefix:>20} [{elapsed_precise}<{eta_precise}] {bar:30} {pos}/{len} evals  {msg}",
        )
        .expect("valid template"),
    );
    pb.set_prefix(label.to_string());
    pb
}

/// Show the job's progress `p` on `pb`.
pub(super) fn show(pb: &ProgressBar, p: &JobProgress) {
    pb.set_length(p.max_evals);
    pb.set_position(p.evaluations);
    pb.set_message(format!(
        "gen {} run {} best {:.3e}  RMS {:.2}°/{:.2}°/{:.2}°",
        p.generation,
        p.restart,
        p.best_objective,
        p.best_rms_deg[0],
        p.best_rms_deg[1],
        p.best_rms_deg[2]
    ));
}
