//! `pelvic-assist simulate`: one design over some cycles, its errors and its trajectory CSV.

use std::path::Path;
use std::time::Instant;

use pelvic_core::case::Case;
use pelvic_core::model::{Design, ModelError};
use pelvic_core::quantity::{self, Named, RunValue};
use pelvic_core::sim::csv::trajectory_csv;
use pelvic_core::sim::{Simulator, Status};

use crate::error::Result;
use crate::files::{check_output_folder, write_text};

/// The files `simulate` writes.
pub(super) struct Outputs<'a> {
    /// The trajectory CSV.
    pub csv: Option<&'a str>,
    /// The OpenSim motion.
    pub mot: Option<&'a str>,
}

/// The case and ability a result file (`optimize`'s or the study's `<case>.result.json`,
/// holding `job.case` and `job.ability`) was made with; `None` for a preset or a plain
/// design file.
fn stored_job(design: &str) -> Result<Option<(Case, f64)>> {
    if Design::preset(design).is_some() {
        return Ok(None);
    }
    // Bounded like every input (a regular file of at most 64 MiB); Design::load then names an
    // unreadable one, with the cap.
    let Ok(text) =
        atomic_file::read_text_bounded(std::path::Path::new(design), crate::files::JSON_CAP_BYTES)
    else {
        return Ok(None);
    };
    let Ok(value) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Ok(None);
    };
    let Some(job) = value.get("job") else {
        return Ok(None);
    };
    let (Some(case), Some(ability)) =
        (job.get("case"), job.get("ability").and_then(|a| a.as_f64()))
    else {
        return Ok(None);
    };
    let case: Case =
        serde_json::from_value(case.clone()).map_err(crate::error::Error::json(design))?;
    Ok(Some((case, ability)))
}

/// The case and ability of a `simulate` run: a result file's own (`job.case`, `job.ability`)
/// unless `--ability`, `--gait` or a case option overrides them (each override on its own),
/// else the command line's (`cli_case`, the ability or 0). Says in one line what it used.
pub(super) fn stored_or_given(
    design: &str,
    ability: Option<f64>,
    cli_case: Case,
    case_args: &super::case_args::CaseArgs,
    gait_given: bool,
) -> Result<(Case, f64)> {
    let Some((stored, stored_ability)) = stored_job(design)? else {
        return Ok((cli_case, ability.unwrap_or(0.0)));
    };
    let case = if gait_given {
        cli_case
    } else {
        case_args.applied_to(&stored)
    };
    let a = ability.unwrap_or(stored_ability);
    say!(
        "{design} is a result file: ability {:.0} % ({}), case {}",
        100.0 * a,
        if ability.is_some() {
            "from --ability"
        } else {
            "the file's"
        },
        if gait_given {
            "from --gait"
        } else if case_args.any_given() {
            "the file's with the command line's case options"
        } else {
            "the file's"
        }
    );
    Ok((case, a))
}

/// Simulate `design` (preset or file) at pelvic `ability` (0..=1) for `cycles` cycles, with
/// the support force `support_n` (N) if given; print the errors and write the trajectory to
/// the `files` given.
pub(super) fn simulate(
    design: &str,
    ability: f64,
    support_n: Option<f64>,
    cycles: usize,
    files: Outputs,
    case: &Case,
) -> Result<()> {
    let out = files.csv;
    quantity::check_count(Named::Run(RunValue::Cycles), cycles as u64)?;
    case.validate()?;
    case.check_work("the simulation", 1, cycles as u64, quantity::MAX_RUN_STEPS)?;
    if let Some(path) = files.mot {
        check_output_folder(Path::new(path))?;
    }
    if out.is_some() || files.mot.is_some() {
        if let Some(path) = out {
            check_output_folder(Path::new(path))?;
        }
        let rows = cycles as f64 * case.steps_per_cycle() + 1.0;
        if rows > quantity::MAX_RECORDED_ROWS {
            return Err(ModelError::TooMuchWork {
                what: "the trajectory CSV",
                amount: rows,
                unit: "rows",
                limit: quantity::MAX_RECORDED_ROWS,
            }
            .into());
        }
    }
    let mut design = Design::load(design)?;
    if let Some(f) = support_n {
        design.f_g_n = f;
    }
    let ctx = case.context(true)?;
    if case.reference.is_some() {
        for line in super::gait::summary(case) {
            say!("{line}");
        }
    }
    // Timed run: the simulation alone, as the optimizer runs it.
    let mut sim = Simulator::new(ctx.clone(), &design, ability, 0.0)?;
    let t = Instant::now();
    let summary = sim.run_cycles(cycles, None);
    let wall = t.elapsed();
    say!(
        "design: {} rods, f_g = {:.1} N ({:.1} % BW), ability {:.0} %",
        design.rods.len(),
        design.f_g_n,
        100.0 * design.f_g_n / ctx.model.body_weight_n(),
        100.0 * ability
    );
    say!(
        "objective (per cycle, docs/MODEL.md §6): {:.6e}",
        summary.objective
    );
    let t3 = |v: [f64; 3]| format!("psi {:.3}°, theta {:.3}°, phi {:.3}°", v[0], v[1], v[2]);
    say!("RMS error: {}", t3(summary.total.rms_deg));
    say!("max error: {}", t3(summary.total.max_deg));
    if summary.per_cycle.len() > 1 {
        for (i, c) in summary.per_cycle.iter().enumerate() {
            say!("  cycle {:>2}: RMS {}", i + 1, t3(c.rms_deg));
        }
    }
    match &summary.failure {
        None => say!(
            "finished {} cycle(s) ({:.3} s simulated)",
            cycles,
            summary.duration_s
        ),
        Some(Status::Diverged { time_s, message } | Status::Collapsed { time_s, message }) => {
            say!("STOPPED at t = {time_s:.4} s: {message}")
        }
        Some(Status::Running) => {}
    }
    say!(
        "simulation wall time: {:.3} ms ({} RK4 steps)",
        wall.as_secs_f64() * 1e3,
        sim.steps()
    );
    if out.is_some() || files.mot.is_some() {
        let mut sim = Simulator::new(ctx.clone(), &design, ability, 0.0)?;
        let mut rows = Vec::new();
        sim.run_cycles(cycles, Some(&mut rows));
        let unreachable = rows.iter().filter(|o| o.reach_ratio > 1.0).count();
        if unreachable > 0 {
            say!(
                "warning: the stance leg cannot reach the ankle in {:.1} % of the samples (knee reported straight; see reach_ratio)",
                100.0 * unreachable as f64 / rows.len() as f64
            );
        }
        if let Some(path) = out {
            write_text(Path::new(path), &trajectory_csv(&rows))?;
            say!("wrote {path} ({} rows)", rows.len());
        }
        if let Some(path) = files.mot {
            let text = pelvic_core::trial::export::motion_text(&ctx.model, case, &rows);
            write_text(Path::new(path), &text)?;
            say!(
                "wrote {path} ({} rows, gait2392 coordinates, degrees)",
                rows.len()
            );
        }
    }
    Ok(())
}
