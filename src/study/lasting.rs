//! The study's section "gaits that last" (docs/MODEL.md §9): for each paper case, the optimum of the
//! stable-design objective without and with dampers, beside the case's paper-objective optimum
//! (and the periodic one when run), each with the robustness check of its periodic gait.
//!
//! Each stable job is warm-started ([`warm_start`]): of the case's optima found so far (paper,
//! periodic) and, for the damped job, each with one damper coefficient on every rod from
//! [`START_DAMPING_N_S_PER_M`], the design the stable objective scores lowest. The damped job
//! runs once per seed of `--stable-seeds` (the spread the report shows); the first seed's
//! optimum is the case's.

use std::sync::atomic::AtomicBool;

use bipop_cmaes::{CmaesConfig, RestartStrategy};
use pelvic_core::analysis::fabrication;
use pelvic_core::analysis::robustness::{self, RobustnessSpec};
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, JobProgress, OptimizeJob, OptimizeResult};
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveKind, ObjectiveSpec};
use pelvic_core::sim::Simulator;

use super::Setup;
use crate::error::Result;
use crate::files::{result_json, write_text};
use crate::report::plot;
use crate::results::{LastingRow, PaperCase, SEED_STRIDE, START_DAMPING_N_S_PER_M};

/// Evaluations of each stable-objective job at `--budget 1` (the stable objective costs about
/// 20–30 cycles per evaluation, the paper's one).
pub const STABLE_EVALS_PER_CASE: u64 = 3_000;

/// RMS over one cycle from the reference start (degrees), or `None` when it fails.
fn one_cycle(setup: &Setup, design: &Design, ability: f64) -> Option<[f64; 3]> {
    let mut sim = Simulator::new(setup.ctx.clone(), design, ability, 0.0).ok()?;
    let s = sim.run_cycles(1, None);
    s.failure.is_none().then_some(s.total.rms_deg)
}

/// RMS on the gait and the dampers' power over one recorded cycle from x*.
fn on_gait(setup: &Setup, design: &Design, ability: f64, x: &[f64; 6]) -> Option<([f64; 3], f64)> {
    let mut sim = Simulator::new(setup.ctx.clone(), design, ability, 0.0).ok()?;
    sim.set_state([x[0], x[1], x[2]].into(), [x[3], x[4], x[5]].into());
    let mut rows = Vec::new();
    let s = sim.run_cycles(1, Some(&mut rows));
    if s.failure.is_some() {
        return None;
    }
    let power = fabrication::total_damper_power_w(&fabrication::dampers(&sim, &rows));
    Some((s.total.rms_deg, power))
}

/// Which stable job a row comes from: replicate, seed and start (see [`LastingRow`]).
#[derive(Default)]
struct JobTag {
    replicate: usize,
    seed: u64,
    started_from: String,
}

fn row(
    setup: &Setup,
    pc: &PaperCase,
    variant: &str,
    design: &Design,
    job: Option<(&OptimizeResult, JobTag)>,
) -> Result<LastingRow> {
    let spec = RobustnessSpec {
        tolerance_samples: setup.opts.monte_carlo_samples.min(100),
        seed: setup.opts.seed,
        ..RobustnessSpec::default()
    };
    // A warm-started job's optimum: its gait sought where the job's objective found it.
    let warm = job
        .as_ref()
        .and_then(|(j, _)| j.gait.as_ref())
        .filter(|_| setup.opts.warm_start);
    let robustness = robustness::check_warm(&setup.opts.case, design, pc.ability, &spec, warm)?;
    let gait = robustness
        .gait
        .as_ref()
        .and_then(|g| on_gait(setup, design, pc.ability, &g.state));
    let (job, tag) = match job {
        Some((j, t)) => (Some(j), t),
        None => (None, JobTag::default()),
    };
    Ok(LastingRow {
        case: pc.name.clone(),
        variant: variant.into(),
        replicate: tag.replicate,
        seed: tag.seed,
        started_from: tag.started_from,
        one_cycle_rms_deg: one_cycle(setup, design, pc.ability),
        design: design.clone(),
        support_fraction_bw: design.f_g_n / setup.bw_n,
        rms_on_gait_deg: gait.map(|g| g.0),
        damper_power_w: gait.map_or(0.0, |g| g.1),
        robustness,
        evaluations: job.map_or(0, |j| j.evaluations),
        wall_time_s: job.map_or(0.0, |j| j.wall_time_s),
    })
}

/// A case with one of its optima (a stable job's result).
type CaseOptimum = (PaperCase, OptimizeResult);

/// A stable job's start: the design, where it comes from, and its stable-objective cost.
struct WarmStart {
    design: Design,
    from: String,
    cost: f64,
}

/// The warm start of the stable `job` (its ability, objective, pins and whether it searches
/// dampers; see the module documentation): of the `candidates` (labelled optima) and, with
/// dampers, each with every coefficient of
/// [`START_DAMPING_N_S_PER_M`] on every rod (without, each as it is), the design the stable
/// objective scores lowest; the first on a tie. A few dozen evaluations, in a fixed order.
fn warm_start(
    setup: &Setup,
    job: &OptimizeJob,
    candidates: &[(&str, &Design)],
) -> Result<Option<WarmStart>> {
    let coefficients: Vec<Option<f64>> = if job.dampers {
        START_DAMPING_N_S_PER_M.iter().copied().map(Some).collect()
    } else {
        vec![None]
    };
    let mut best: Option<WarmStart> = None;
    for (label, design) in candidates {
        for &c in &coefficients {
            let mut d = (*design).clone();
            if let Some(c) = c {
                d.rods.iter_mut().for_each(|r| r.c_n_s_per_m = c);
            }
            let problem = DesignProblem::with_dampers(
                setup.ctx.clone(),
                job.ability,
                job.objective,
                &d,
                &job.pins,
                job.dampers,
            )?;
            let cost = problem.evaluate(&problem.free_start()).objective;
            if best.as_ref().is_none_or(|b| cost < b.cost) {
                let from = match c {
                    Some(c) => format!("{label} optimum, c = {c} N·s/m"),
                    None => format!("{label} optimum"),
                };
                best = Some(WarmStart {
                    design: d,
                    from,
                    cost,
                });
            }
        }
    }
    Ok(best)
}

/// The section for case `pc` (the `k`-th) from its paper optimum `paper` (and periodic one):
/// the stable objective without and with dampers (the latter once per seed), every design
/// checked; its rows, and each stable job's result (whose whole file set,
/// [`super::case_run::write_outputs`], is written as for the paper's optima).
#[allow(clippy::too_many_arguments)]
pub(super) fn run_case(
    setup: &Setup,
    k: usize,
    pc: &PaperCase,
    paper: &OptimizeResult,
    periodic: Option<&OptimizeResult>,
    log: &mut dyn FnMut(&str),
    progress: &mut dyn FnMut(&str, &JobProgress),
    stop: &AtomicBool,
) -> Result<(Vec<LastingRow>, Vec<CaseOptimum>)> {
    let opts = setup.opts;
    let dir = &opts.out_dir;
    let mut optima = Vec::new();
    let mut rows = vec![row(setup, pc, "paper", &paper.design, None)?];
    let mut candidates = vec![("paper", &paper.design)];
    if let Some(p) = periodic {
        rows.push(row(setup, pc, "periodic", &p.design, None)?);
        candidates.push(("periodic", &p.design));
    }
    let scale = opts.budget * opts.stable_budget;
    let evals = ((STABLE_EVALS_PER_CASE as f64 * scale).round() as u64).max(20);
    for dampers in [false, true] {
        let base = format!(
            "{}_stable{}",
            pc.name,
            if dampers { "_dampers" } else { "" }
        );
        let variant = if dampers {
            "stable + dampers"
        } else {
            "stable"
        };
        // The job of every seed but its name, start and seed.
        let template = OptimizeJob {
            name: base.clone(),
            case: opts.case.clone(),
            ability: pc.ability,
            start: String::new(),
            pins: pc.pins(setup.bw_n),
            objective: ObjectiveSpec {
                rho_max: opts.rho_max,
                warm_start: opts.warm_start,
                ..ObjectiveSpec::of(ObjectiveKind::Stable)
            },
            dampers,
            // A warm start: a tenth of each box width.
            cmaes: CmaesConfig {
                max_evals: evals,
                restart: RestartStrategy::Bipop,
                initial_sigma: 0.1,
                ..OptimizeJob::default().cmaes
            },
            stability_cycles: opts.stability_cycles,
            rods: None,
            check_subjects: None,
            search_step_s: opts.search_step_s,
        };
        let Some(start) = warm_start(setup, &template, &candidates)? else {
            continue;
        };
        let start_path = dir.join(format!("{base}.start.design.json"));
        write_text(&start_path, &start.design.to_json())?;
        log(&format!(
            "case {base}: stable objective from the {} ({:.3e}), {evals} evaluations",
            start.from, start.cost
        ));
        let replicates = if dampers { opts.stable_seeds } else { 1 };
        for replicate in 0..replicates {
            if replicate > 0 && stop.load(std::sync::atomic::Ordering::Relaxed) {
                break;
            }
            let seed = opts.seed + k as u64 + SEED_STRIDE * replicate as u64;
            let name = if replicate == 0 {
                base.clone()
            } else {
                format!("{base}_seed{seed}")
            };
            let mut job = template.clone();
            job.name = name.clone();
            job.start = start_path.to_string_lossy().into_owned();
            job.cmaes.seed = seed;
            let res = job::run(&job, &mut |p| progress(&name, p), stop)?;
            // Short enough for the figure's header with "10 cycles, diverged at …" after it
            // (the file name carries the seed).
            let title = format!(
                "ability {:.0} %, {:.0} % BW, {variant}",
                100.0 * pc.ability,
                100.0 * res.support_fraction_bw,
            );
            super::case_run::write_outputs(setup, &name, pc.ability, &res, &title, log, stop)?;
            let tag = JobTag {
                replicate,
                seed,
                started_from: start.from.clone(),
            };
            let r = row(setup, pc, variant, &res.design, Some((&res, tag)))?;
            let path = dir.join(format!("{name}.robustness.json"));
            write_text(&path, &result_json(&path, &r.robustness)?)?;
            log(&format!(
                "  seed {seed}: ρ {}, basin {}/{}, {}/{} cycles; {:.1} s",
                r.robustness
                    .gait
                    .as_ref()
                    .map_or("no periodic gait".into(), |g| format!(
                        "{:.3}",
                        g.spectral_radius
                    )),
                r.robustness.returned,
                r.robustness.starts.len(),
                r.robustness.long_run_cycles_completed,
                r.robustness.long_run_cycles,
                res.wall_time_s
            ));
            rows.push(r);
            optima.push((pc.clone(), res));
        }
    }
    figures(dir, pc, &rows)?;
    Ok((rows, optima))
}

/// The variants of the multiplier figure, in their colour order (grey, vermilion, blue): a
/// variant keeps its colour in every case's figure, present or not.
const MULTIPLIER_VARIANTS: [&str; 3] = ["paper", "stable", "stable + dampers"];

/// `<case>_multipliers` (paper, stable, stable + dampers, each always in its own colour; a
/// design without a periodic gait is named so in the legend) and `<case>_perturbed_starts` (of
/// the damped optimum).
fn figures(dir: &std::path::Path, pc: &PaperCase, rows: &[LastingRow]) -> Result<()> {
    let sets: Vec<(String, Vec<[f64; 2]>)> = MULTIPLIER_VARIANTS
        .iter()
        .map(
            |v| match rows.iter().find(|r| r.variant == *v && r.replicate == 0) {
                None => (format!("{v}: not run"), Vec::new()),
                Some(r) => match r.robustness.gait.as_ref() {
                    Some(g) => (
                        format!("{v} (ρ {:.2})", g.spectral_radius),
                        g.multipliers.clone(),
                    ),
                    None => (format!("{v}: no periodic gait"), Vec::new()),
                },
            },
        )
        .collect();
    if sets.iter().any(|s| !s.1.is_empty()) {
        plot::plot_multipliers(
            &dir.join(format!("{}_multipliers", pc.name)),
            &format!("{}: Floquet multipliers", pc.name),
            &sets,
        )?;
    }
    if let Some(r) = rows
        .iter()
        .rfind(|r| r.replicate == 0 && !r.robustness.starts.is_empty())
    {
        let starts: Vec<(bool, Vec<[f64; 3]>)> = r
            .robustness
            .starts
            .iter()
            .map(|s| (s.returned, s.error_deg_per_cycle.clone()))
            .collect();
        plot::plot_perturbed_starts(
            &dir.join(format!("{}_perturbed_starts", pc.name)),
            &format!("{} ({}): perturbed starts", pc.name, r.variant),
            &starts,
            r.robustness.spec.return_tol_rad.to_degrees(),
        )?;
    }
    Ok(())
}
