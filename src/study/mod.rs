//! The paper's Section V study, reproduced and extended: optimal devices for ability 30/60/90 %
//! (support free), 60 % with support fixed at 30 % BW, 0 % (the paper's Table 2 case), the
//! paper's own Table 2 design through our model, sensitivity to manufacturing errors, and the
//! stability of every optimum over many cycles (optionally with a periodic objective too).
//!
//! This file holds the orchestration; each step is its own file: `case_run` (one case:
//! optimize, record, files, figures), `lasting` (the section "gaits that last"), `table2` (the
//! paper's design through this model), `sensitivity` (one at a time), `monte_carlo`,
//! `validation` (the ground reaction against a trial's) and `recording` (the recorded runs the
//! trajectory files and tracking figures are made from), `subjects` (the damped optima on each
//! subject, `subjects.json`). The options, the paper's cases and
//! every result type it writes to `study.json` are [`crate::results`]'s; the report document is
//! built from them by [`crate::report::study_report`].
//!
//! What it may import: `pelvic_core`, [`crate::results`], [`crate::report`],
//! [`crate::error`] and [`crate::files`]; never [`crate::cli`].

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use pelvic_core::optimize::job::{JobProgress, OptimizeResult};
use pelvic_core::optimize::problem::{ObjectiveKind, ObjectiveSpec};
use pelvic_core::sim::SimContext;

use crate::error::{Error, Result};
use crate::files::{result_json, write_text};
use crate::report::plot::Band;
use crate::report::study_report::study_report_with;
use crate::results::{
    paper_cases, MonteCarlo, OptimizeResultLite, PaperCase, SensitivityRow, StudyOptions,
    StudyResult, DEFAULT_EVALS_PER_CASE,
};

mod case_run;
mod lasting;
mod monte_carlo;
mod recording;
mod sensitivity;
pub mod subjects;
mod table2;
mod validation;

/// The analyses after the cases: the paper's Table 2 design in this model, and the
/// sensitivity (one at a time, Monte Carlo) of the ability-0 optimum.
fn analyses(
    setup: &Setup,
    cases: &[(PaperCase, OptimizeResult)],
    log: &mut dyn FnMut(&str),
) -> Result<(OptimizeResultLite, Vec<SensitivityRow>, MonteCarlo)> {
    let opts = setup.opts;
    let dir = &opts.out_dir;
    log("the paper's Table 2 design at ability 0");
    let table2 = table2::check(
        &setup.ctx,
        opts.stability_cycles,
        setup.period_s,
        &setup.band,
        dir,
    )?;
    // Sensitivity of the 0 % optimum (the paper's Table 3 analysis).
    log("sensitivity of the ability-0 optimum");
    let (pc0, r0) = cases
        .iter()
        .find(|(c, _)| c.ability == 0.0)
        .ok_or(Error::NoAbilityZeroCase)?;
    let d0 = r0.design.clone();
    let sensitivity = sensitivity::one_at_a_time(&setup.ctx, &d0, pc0.ability, setup.bw_n);
    let monte_carlo = monte_carlo::run(
        &setup.ctx,
        &d0,
        pc0.ability,
        setup.bw_n,
        opts.monte_carlo_samples,
        opts.seed,
        dir,
    )?;
    Ok((table2, sensitivity, monte_carlo))
}

/// What every step of one study shares.
struct Setup<'a> {
    /// The study's options (the output folder is `opts.out_dir`).
    opts: &'a StudyOptions,
    /// The tabulated simulation context of `opts.case`.
    ctx: Arc<SimContext>,
    /// Gait period (s).
    period_s: f64,
    /// Body weight (N).
    bw_n: f64,
    /// The healthy band drawn behind every tracking figure.
    band: Band,
    /// Evaluation budget of each case.
    evals: u64,
}

/// Write `dir/report.md` and `dir/report.html` again from `dir/study.json` (after the report's
/// code changed: the numbers are the study's, the figures stay as they are), drawing the
/// trajectories and figures an interrupted study skipped.
pub fn rewrite_report(dir: &std::path::Path) -> Result<()> {
    let path = dir.join("study.json");
    // Strict like every other input: an object, no key twice, no unknown key.
    let result: StudyResult = pelvic_core::json::from_str_strict(&crate::files::read_text(&path)?)
        .map_err(Error::strict_json(&path))?;
    let bw_n = result.options.case.context(false)?.model.body_weight_n();
    // What an interrupted study skipped: the trajectories and figures of its finished cases.
    let missing: Vec<(bool, &crate::results::PaperCase, &OptimizeResult)> = result
        .cases
        .iter()
        .map(|(pc, r)| (false, pc, r))
        .chain(result.periodic_cases.iter().map(|(pc, r)| (true, pc, r)))
        .filter(|(_, _, r)| !dir.join(format!("{}_tracking.svg", r.job.name)).exists())
        .collect();
    if !missing.is_empty() {
        let ctx = result.options.case.context(true)?;
        let band = Band::of_case(&result.options.case);
        for (periodic, pc, r) in missing {
            case_run::draw_case(
                dir,
                &ctx,
                &band,
                result.options.stability_cycles,
                &r.job.name,
                pc.ability,
                r,
                &case_run::paper_title(pc.ability, r, periodic),
            )?;
        }
    }
    let checked = subjects::read(dir)?;
    let doc = study_report_with(&result, bw_n, checked.as_ref());
    write_text(&dir.join("report.md"), &doc.markdown())?;
    write_text(&dir.join("report.html"), &doc.html())
}

/// The study in `dir` (its study.json) as a README's generated blocks
/// ([`crate::report::readme_blocks`]).
pub fn readme_blocks(dir: &std::path::Path) -> Result<Vec<(&'static str, String)>> {
    let path = dir.join("study.json");
    let result: StudyResult = pelvic_core::json::from_str_strict(&crate::files::read_text(&path)?)
        .map_err(Error::strict_json(&path))?;
    let bw_n = result.options.case.context(false)?.model.body_weight_n();
    Ok(crate::report::readme_blocks::blocks(&result, bw_n))
}

/// Rewrite the generated blocks of the README at `readme` from the study in `dir`; every other
/// line stays as written, and nothing is written unless every block's markers are there.
pub fn rewrite_readme(dir: &std::path::Path, readme: &std::path::Path) -> Result<()> {
    let blocks = readme_blocks(dir)?;
    let text = crate::files::read_text(readme)?;
    let new = crate::report::readme_blocks::replace_blocks(&text, &blocks).map_err(|source| {
        Error::ReadmeBlocks {
            path: readme.to_path_buf(),
            source,
        }
    })?;
    write_text(readme, &new)
}

/// Run the study, writing every file into `opts.out_dir`; `log` receives progress lines.
pub fn run(
    opts: &StudyOptions,
    log: &mut dyn FnMut(&str),
    progress: &mut dyn FnMut(&str, &JobProgress),
    stop: &AtomicBool,
) -> Result<StudyResult> {
    let t0 = Instant::now();
    opts.validate()?;
    let ctx = opts.case.context(true)?;
    let dir = &opts.out_dir;
    crate::files::create_out_folder(dir)?;
    let setup = Setup {
        opts,
        period_s: ctx.model.period(),
        bw_n: ctx.model.body_weight_n(),
        ctx,
        band: Band::of_case(&opts.case),
        evals: ((DEFAULT_EVALS_PER_CASE as f64 * opts.budget).round() as u64).max(20),
    };
    let mut cases = Vec::new();
    let mut periodic_cases = Vec::new();
    let variants: Vec<(bool, ObjectiveSpec)> = std::iter::once((false, ObjectiveSpec::default()))
        .chain(opts.periodic.then_some((
            true,
            ObjectiveSpec {
                kind: ObjectiveKind::Periodic,
                cycles: opts.periodic_cycles,
                ..ObjectiveSpec::default()
            },
        )))
        .collect();
    // Ctrl-C stops at once: the case being optimized keeps its best design (the job stops
    // after its generation), no later part starts, and the report says what was not run.
    let mut not_run = Vec::new();
    for variant in variants {
        for (k, pc) in paper_cases().into_iter().enumerate() {
            if stop.load(Ordering::Relaxed) {
                not_run.push(if variant.0 {
                    format!("{}_periodic", pc.name)
                } else {
                    pc.name.clone()
                });
                continue;
            }
            let res = case_run::run_case(&setup, k, &pc, variant, log, progress, stop)?;
            if variant.0 {
                periodic_cases.push((pc, res));
            } else {
                cases.push((pc, res));
            }
        }
    }
    let mut lasting_rows = Vec::new();
    let mut stable_cases = Vec::new();
    if opts.stable {
        for (k, (pc, res)) in cases.iter().enumerate() {
            if stop.load(Ordering::Relaxed) {
                not_run.push(format!("{}_stable", pc.name));
                continue;
            }
            let periodic = periodic_cases
                .iter()
                .find(|(c, _)| c.name == pc.name)
                .map(|(_, r)| r);
            let (rows, optima) =
                lasting::run_case(&setup, k, pc, res, periodic, log, progress, stop)?;
            lasting_rows.extend(rows);
            stable_cases.extend(optima);
        }
    }
    let stopped = stop.load(Ordering::Relaxed);
    // One device, many patients: the damped optima on each subject (`--subjects`).
    let checked = match opts.check_subjects {
        Some(set) if !stopped && !subjects::damped_optima(&stable_cases).is_empty() => {
            log(&format!("the damped stable optima on each {set} subject"));
            let s = subjects::check(set, &opts.case, &stable_cases, log)?;
            subjects::write(dir, &s)?;
            Some(s)
        }
        _ => None,
    };
    let (table2, sensitivity, monte_carlo) = if stopped {
        not_run.extend(
            [
                "the paper's Table 2 design",
                "the sensitivity analysis",
                "the Monte Carlo",
            ]
            .map(String::from),
        );
        (None, None, None)
    } else {
        let (t, s, m) = analyses(&setup, &cases, log)?;
        (Some(t), Some(s), Some(m))
    };

    let grf_validation = match opts
        .case
        .reference
        .as_ref()
        .and_then(|r| r.source.as_ref())
        .and_then(|s| s.measured_grf.as_ref())
    {
        Some(grf) if !stopped => {
            log("the model's ground reaction against the trial's");
            let v = validation::validate(&setup.ctx, grf, setup.bw_n)?;
            let n = grf.single_support.len();
            let pct: Vec<f64> = (0..n).map(|i| 100.0 * i as f64 / n as f64).collect();
            crate::report::plot::plot_ground_reaction(
                &dir.join("ground_reaction"),
                "Stance-foot vertical ground reaction: model against the trial",
                &pct,
                &v.model_n[2],
                &grf.stance_n[2],
                &grf.single_support,
            )?;
            Some(v)
        }
        _ => None,
    };
    let result = StudyResult {
        grf_validation,
        options: opts.clone(),
        cases,
        periodic_cases,
        lasting: lasting_rows,
        stable_cases,
        table2,
        sensitivity,
        monte_carlo,
        interrupted: stopped.then_some(not_run),
        wall_time_s: t0.elapsed().as_secs_f64(),
    };
    let path = dir.join("study.json");
    write_text(&path, &result_json(&path, &result)?)?;
    let doc = study_report_with(&result, setup.bw_n, checked.as_ref());
    write_text(&dir.join("report.md"), &doc.markdown())?;
    write_text(&dir.join("report.html"), &doc.html())?;
    log(&format!(
        "wrote {} ({:.1} s)",
        dir.join("report.md").display(),
        result.wall_time_s
    ));
    Ok(result)
}
