//! `pelvic-assist study`: the paper's study with a progress bar per case.

use std::cell::RefCell;
use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::ProgressBar;

use super::progress::{progress_bar, show, stop_flag};
use crate::error::{Error, Result};
use crate::results::StudyOptions;
use crate::study;

/// How often a job's plain progress line is printed when stderr is not a terminal.
const PLAIN_EVERY: Duration = Duration::from_secs(10);

/// Run the study of `opts`, logging its lines and, unless `quiet`, one progress bar per case.
pub(super) fn run_study(opts: &StudyOptions, quiet: bool) -> Result<()> {
    let stop = stop_flag();
    // The log line of a new case closes the previous case's bar; both callbacks share it.
    let current: RefCell<Option<(String, ProgressBar)>> = RefCell::new(None);
    // Without a terminal (a log file, CI) the bar is hidden: a plain line every 10 s instead.
    let plain = !quiet && !std::io::stderr().is_terminal();
    let last_line: RefCell<(String, Instant)> = RefCell::new((String::new(), Instant::now()));
    let res = study::run(
        opts,
        &mut |line| {
            if let Some((_, pb)) = current.borrow_mut().take() {
                pb.finish_and_clear();
            }
            say!("{line}");
        },
        &mut |name, p| {
            let mut cur = current.borrow_mut();
            if cur.as_ref().is_none_or(|(n, _)| n != name) {
                *cur = Some((name.to_string(), progress_bar(quiet, p.max_evals, name)));
            }
            if let Some((_, pb)) = cur.as_ref() {
                show(pb, p);
            }
            if plain {
                let mut last = last_line.borrow_mut();
                if last.0 != name {
                    *last = (name.to_string(), Instant::now());
                } else if last.1.elapsed() >= PLAIN_EVERY {
                    last.1 = Instant::now();
                    eprintln!(
                        "  {name}: {}/{} evaluations ({:.0} %), best {:.3e}",
                        p.evaluations,
                        p.max_evals,
                        100.0 * p.evaluations as f64 / p.max_evals.max(1) as f64,
                        p.best_objective
                    );
                }
            }
        },
        &stop,
    )
    .inspect_err(|_| {
        if opts.out_dir.is_dir() {
            eprintln!(
                "note: every file already in {} is complete (each is written whole or not at \
                 all; report.md comes last)",
                opts.out_dir.display()
            );
        }
    })?;
    if let Some(not_run) = res.interrupted {
        return Err(Error::Interrupted {
            what: format!(
                "the report of what ran is {}; not run: {}",
                opts.out_dir.join("report.md").display(),
                not_run.join(", ")
            ),
        });
    }
    say!(
        "study finished in {:.1} s: {}",
        res.wall_time_s,
        opts.out_dir.join("report.md").display()
    );
    Ok(())
}
