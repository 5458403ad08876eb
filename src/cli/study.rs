//! `pelvic-assist study`: the paper's study with a progress bar per case.

use std::cell::RefCell;

use indicatif::ProgressBar;

use super::progress::{progress_bar, show, stop_flag};
use crate::error::{Error, Result};
use crate::results::StudyOptions;
use crate::study;

/// Run the study of `opts`, logging its lines and, unless `quiet`, one progress bar per case.
pub(super) fn run_study(opts: &StudyOptions, quiet: bool) -> Result<()> {
    let stop = stop_flag();
    // The log line of a new case closes the previous case's bar; both callbacks share it.
    let current: RefCell<Option<(String, ProgressBar)>> = RefCell::new(None);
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
