//! The study's section "gaits that last" (MODEL.md §9): for each paper case, the optimum of the
//! stable-design objective without and with dampers, started from the case's paper-objective
//! optimum, beside that optimum (and the periodic one when run), each with the robustness
//! check of its periodic gait.

use std::sync::atomic::AtomicBool;

use bipop_cmaes::{CmaesConfig, RestartStrategy};
use pelvic_core::analysis::fabrication;
use pelvic_core::analysis::robustness::{self, Robustness, RobustnessSpec};
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, JobProgress, OptimizeJob, OptimizeResult};
use pelvic_core::optimize::problem::{ObjectiveKind, ObjectiveSpec};
use pelvic_core::sim::Simulator;
use serde::{Deserialize, Serialize};

use super::{PaperCase, Setup};
use crate::error::Result;
use crate::files::{to_json, write_text};
use crate::report::plot;

/// Evaluations of each stable-objective job at `--budget 1` (the stable objective costs about
/// 20–30 cycles per evaluation, the paper's one).
pub const STABLE_EVALS_PER_CASE: u64 = 3_000;

/// One design of the section: its objective's variant and what its periodic gait does.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LastingRow {
    /// The paper case.
    pub case: String,
    /// `paper`, `periodic`, `stable` or `stable + dampers`.
    pub variant: String,
    /// The design.
    pub design: Design,
    /// Support f_g as a fraction of the body weight.
    pub support_fraction_bw: f64,
    /// RMS error per angle over one cycle on the periodic gait (degrees); `None` without one.
    pub rms_on_gait_deg: Option<[f64; 3]>,
    /// Total mean power the dampers dissipate over one cycle on the periodic gait (W).
    pub damper_power_w: f64,
    /// The robustness check.
    pub robustness: Robustness,
    /// Evaluations of the stable-objective job (0 for the designs it starts from).
    pub evaluations: u64,
    /// Wall time of the job (s).
    pub wall_time_s: f64,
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

fn row(
    setup: &Setup,
    pc: &PaperCase,
    variant: &str,
    design: &Design,
    job: Option<&OptimizeResult>,
) -> Result<LastingRow> {
    let spec = RobustnessSpec {
        tolerance_samples: setup.opts.monte_carlo_samples.min(100),
        seed: setup.opts.seed,
        ..RobustnessSpec::default()
    };
    let robustness = robustness::check(&setup.opts.case, design, pc.ability, &spec)?;
    let gait = robustness
        .gait
        .as_ref()
        .and_then(|g| on_gait(setup, design, pc.ability, &g.state));
    Ok(LastingRow {
        case: pc.name.clone(),
        variant: variant.into(),
        design: design.clone(),
        support_fraction_bw: design.f_g_n / setup.bw_n,
        rms_on_gait_deg: gait.map(|g| g.0),
        damper_power_w: gait.map_or(0.0, |g| g.1),
        robustness,
        evaluations: job.map_or(0, |j| j.evaluations),
        wall_time_s: job.map_or(0.0, |j| j.wall_time_s),
    })
}

/// The section for case `pc` (the `k`-th) from its paper optimum `paper` (and periodic one):
/// the stable objective without and with dampers, every design checked.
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
) -> Result<Vec<LastingRow>> {
    let opts = setup.opts;
    let dir = &opts.out_dir;
    let mut rows = vec![row(setup, pc, "paper", &paper.design, None)?];
    if let Some(p) = periodic {
        rows.push(row(setup, pc, "periodic", &p.design, None)?);
    }
    let start = dir.join(format!("{}.design.json", pc.name));
    let scale = opts.budget * opts.stable_budget;
    let evals = ((STABLE_EVALS_PER_CASE as f64 * scale).round() as u64).max(20);
    for dampers in [false, true] {
        let name = format!(
            "{}_stable{}",
            pc.name,
            if dampers { "_dampers" } else { "" }
        );
        let pins = pc.pins(setup.bw_n);
        let job = OptimizeJob {
            name: name.clone(),
            case: opts.case.clone(),
            ability: pc.ability,
            start: start.to_string_lossy().into_owned(),
            pins,
            objective: ObjectiveSpec {
                rho_max: opts.rho_max,
                ..ObjectiveSpec::of(ObjectiveKind::Stable)
            },
            dampers,
            // A warm start from the paper optimum: a tenth of each box width.
            cmaes: CmaesConfig {
                max_evals: evals,
                seed: opts.seed + k as u64,
                restart: RestartStrategy::Bipop,
                initial_sigma: 0.1,
                ..OptimizeJob::default().cmaes
            },
            stability_cycles: opts.stability_cycles,
        };
        log(&format!(
            "case {name}: stable objective, {evals} evaluations"
        ));
        let res = job::run(&job, &mut |p| progress(&name, p), stop)?;
        write_text(
            &dir.join(format!("{name}.design.json")),
            &res.design.to_json(),
        )?;
        let path = dir.join(format!("{name}.result.json"));
        write_text(&path, &to_json(&path, &res)?)?;
        let r = row(
            setup,
            pc,
            if dampers {
                "stable + dampers"
            } else {
                "stable"
            },
            &res.design,
            Some(&res),
        )?;
        let path = dir.join(format!("{name}.robustness.json"));
        write_text(&path, &to_json(&path, &r.robustness)?)?;
        log(&format!(
            "  ρ {}, basin {}/{}, {}/{} cycles; {:.1} s",
            r.robustness
                .gait
                .as_ref()
                .map_or("none".into(), |g| format!("{:.3}", g.spectral_radius)),
            r.robustness.returned,
            r.robustness.starts.len(),
            r.robustness.long_run_cycles_completed,
            r.robustness.long_run_cycles,
            res.wall_time_s
        ));
        rows.push(r);
    }
    figures(dir, pc, &rows)?;
    Ok(rows)
}

/// `<case>_multipliers` (paper, stable, stable + dampers) and `<case>_perturbed_starts` (of
/// the damped optimum).
fn figures(dir: &std::path::Path, pc: &PaperCase, rows: &[LastingRow]) -> Result<()> {
    let sets: Vec<(String, Vec<[f64; 2]>)> = rows
        .iter()
        .filter(|r| r.variant != "periodic")
        .filter_map(|r| {
            let g = r.robustness.gait.as_ref()?;
            Some((
                format!("{} (ρ {:.2})", r.variant, g.spectral_radius),
                g.multipliers.clone(),
            ))
        })
        .collect();
    if !sets.is_empty() {
        plot::plot_multipliers(
            &dir.join(format!("{}_multipliers", pc.name)),
            &format!("{}: Floquet multipliers", pc.name),
            &sets,
        )?;
    }
    if let Some(r) = rows.iter().rfind(|r| !r.robustness.starts.is_empty()) {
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
