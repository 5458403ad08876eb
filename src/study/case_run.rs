//! One case of the study: optimize, record, and write its files and figures.

use std::sync::atomic::AtomicBool;

use bipop_cmaes::{CmaesConfig, RestartStrategy};
use pelvic_core::optimize::job::{self, JobProgress, OptimizeJob, OptimizeResult};
use pelvic_core::optimize::problem::ObjectiveSpec;
use pelvic_core::quantity::ABILITY;
use pelvic_core::sim::csv::trajectory_csv;

use super::recording::{first_cycle, record_cycles, tracking_figure};
use super::Setup;
use crate::error::Result;
use crate::files::{result_json, write_text};
use crate::report::plot;
use crate::results::PaperCase;

/// Optimize paper case `pc` (the `k`-th, seeded `seed + k`) with objective `spec` (`periodic`:
/// the periodic variant, `_periodic` added to its name), then write into the output folder
/// `<name>.design.json`, `.fmu_start_values.json`, `.result.json`, `.trajectory.csv`,
/// `.trajectory_<n>cycles.csv` and the figures `<name>_tracking`, `<name>_tracking_<n>cycles`
/// and `<name>_convergence`.
pub(super) fn run_case(
    setup: &Setup,
    k: usize,
    pc: &PaperCase,
    (periodic, spec): (bool, ObjectiveSpec),
    log: &mut dyn FnMut(&str),
    progress: &mut dyn FnMut(&str, &JobProgress),
    stop: &AtomicBool,
) -> Result<OptimizeResult> {
    let opts = setup.opts;
    let evals = setup.evals;
    let name = if periodic {
        format!("{}_periodic", pc.name)
    } else {
        pc.name.clone()
    };
    let pins = pc.pins(setup.bw_n);
    let job = OptimizeJob {
        name: name.clone(),
        case: opts.case.clone(),
        ability: pc.ability,
        start: "table2".into(),
        pins,
        objective: spec,
        dampers: false,
        cmaes: CmaesConfig {
            max_evals: evals,
            seed: opts.seed + k as u64,
            restart: RestartStrategy::Bipop,
            ..OptimizeJob::default().cmaes
        },
        stability_cycles: opts.stability_cycles,
        rods: None,
        check_subjects: None,
        search_step_s: opts.search_step_s,
    };
    log(&format!(
        "case {name}: ability {:.0} %, {} evaluations",
        100.0 * pc.ability,
        evals
    ));
    let res = job::run(&job, &mut |p| progress(&name, p), stop)?;
    log(&format!(
        "  objective {:.4e} (start {:.3e}); RMS {:.2}°, {:.2}°, {:.2}°; support {:.0} % BW; {:.1} s",
        res.objective, res.start_objective, res.one_cycle.rms_deg[0], res.one_cycle.rms_deg[1], res.one_cycle.rms_deg[2],
        100.0 * res.support_fraction_bw, res.wall_time_s
    ));
    let title = paper_title(pc.ability, &res, periodic);
    write_outputs(setup, &name, pc.ability, &res, &title, log, stop)?;
    Ok(res)
}

/// The figure title of a paper (or, `periodic`, periodic-objective) optimum `res` at pelvic
/// `ability`.
pub(super) fn paper_title(ability: f64, res: &OptimizeResult, periodic: bool) -> String {
    format!(
        "ability {:.0} %, support {:.0} % BW{}",
        100.0 * ability,
        100.0 * res.support_fraction_bw,
        if periodic {
            " (periodic objective)"
        } else {
            ""
        }
    )
}

/// Every optimum's file set, written into the output folder for the result `res` of the job
/// `name` at pelvic `ability`: `<name>.design.json`, `.fmu_start_values.json`, `.result.json`,
/// `.trajectory.csv` (one cycle from the reference start), `.trajectory_<n>cycles.csv` and the
/// figures `<name>_tracking`, `<name>_tracking_<n>cycles` (titled `title`) and
/// `<name>_convergence`. The paper's, the periodic and the stable optima all get it. After
/// Ctrl-C (`stop`) only the JSON files are written, at once (drawing takes seconds), and `log`
/// says so: `report --study` draws what is missing later ([`draw_case`]).
pub(super) fn write_outputs(
    setup: &Setup,
    name: &str,
    ability: f64,
    res: &OptimizeResult,
    title: &str,
    log: &mut dyn FnMut(&str),
    stop: &AtomicBool,
) -> Result<()> {
    let opts = setup.opts;
    let dir = &opts.out_dir;
    write_text(
        &dir.join(format!("{name}.design.json")),
        &res.design.to_json(),
    )?;
    // The case's own settings (a trial's reference, its stride time, the subject), then the
    // design's values and the ability.
    let mut start_values = setup.opts.case.structured_values();
    start_values.extend(res.design.structured_values());
    start_values.insert(ABILITY.structured_name(), ability);
    let path = dir.join(format!("{name}.fmu_start_values.json"));
    write_text(&path, &result_json(&path, &start_values)?)?;
    let path = dir.join(format!("{name}.result.json"));
    write_text(&path, &result_json(&path, res)?)?;
    if stop.load(std::sync::atomic::Ordering::Relaxed) {
        log(&format!(
            "  {name}: trajectories and figures skipped (interrupted; `report --study` draws them)"
        ));
        return Ok(());
    }
    draw_case(
        dir,
        &setup.ctx,
        &setup.band,
        opts.stability_cycles,
        name,
        ability,
        res,
        title,
    )
}

/// The trajectories (`<name>.trajectory.csv`, `.trajectory_<n>cycles.csv`) and figures
/// (`<name>_tracking`, `_tracking_<n>cycles`, titled `title`, and `_convergence`) of the
/// optimum `res` at pelvic `ability`, into `dir`.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw_case(
    dir: &std::path::Path,
    ctx: &std::sync::Arc<pelvic_core::sim::SimContext>,
    band: &crate::report::plot::Band,
    stability_cycles: usize,
    name: &str,
    ability: f64,
    res: &OptimizeResult,
    title: &str,
) -> Result<()> {
    let period_s = ctx.model.period();
    // One recording serves both files: the first cycle is its prefix.
    let (_, rows10, summary) = record_cycles(ctx, &res.design, ability, stability_cycles)?;
    // A run that diverges says so in its figure's title, where the traces end.
    let diverged = match summary.failure {
        Some(_) => format!(
            ", diverged at {:.0} %",
            100.0 * summary.duration_s / period_s
        ),
        None => String::new(),
    };
    let rows = first_cycle(&rows10, period_s);
    write_text(
        &dir.join(format!("{name}.trajectory.csv")),
        &trajectory_csv(rows),
    )?;
    write_text(
        &dir.join(format!("{name}.trajectory_{}cycles.csv", stability_cycles)),
        &trajectory_csv(&rows10),
    )?;
    let first_diverged = if summary.duration_s < period_s {
        diverged.as_str()
    } else {
        ""
    };
    tracking_figure(
        dir,
        &format!("{name}_tracking"),
        &format!("{title}{first_diverged}"),
        rows,
        period_s,
        band,
    )?;
    tracking_figure(
        dir,
        &format!("{name}_tracking_{}cycles", stability_cycles),
        &format!("{title}, {} cycles{diverged}", stability_cycles),
        &rows10,
        period_s,
        band,
    )?;
    let (ev, bf): (Vec<f64>, Vec<f64>) = res.history.iter().map(|h| (h[0], h[1])).unzip();
    plot::plot_convergence(
        &dir.join(format!("{name}_convergence")),
        &format!("{name}: best objective"),
        &ev,
        &bf,
    )?;
    Ok(())
}
