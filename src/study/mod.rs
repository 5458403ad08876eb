//! The paper's Section V study, reproduced and extended: optimal devices for ability 30/60/90 %
//! (support free), 60 % with support fixed at 30 % BW, 0 % (the paper's Table 2 case), the
//! paper's own Table 2 design through our model, sensitivity to manufacturing errors, and the
//! stability of every optimum over many cycles (optionally with a periodic objective too).

//!
//! This file holds the options, the paper's cases and the orchestration; each step is its own
//! file: `case_run` (one case: optimize, record, files, figures), `table2` (the paper's design
//! through this model), `sensitivity` (one at a time), `monte_carlo`, and `recording` (the
//! recorded runs the trajectory files and tracking figures are made from). The report document
//! is built by [`crate::report::study_report`].
//!
//! What it may import: `pelvic_core`, [`crate::report`],
//! [`crate::error`] and [`crate::files`]; never [`crate::cli`].

use pelvic_core::quantity::{self, Named, RunValue};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use pelvic_core::case::Case;
use pelvic_core::optimize::job::{JobProgress, OptimizeResult};
use pelvic_core::optimize::problem::{ObjectiveKind, ObjectiveSpec};
use pelvic_core::sim::SimContext;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::files::{to_json, write_text};
use crate::report::plot::Band;
use crate::report::study_report::study_report;

mod case_run;
mod lasting;
mod monte_carlo;
mod recording;
mod sensitivity;
mod table2;
mod validation;

pub use validation::{GrfValidation, GrfWindow};

pub use lasting::{LastingRow, SEED_STRIDE, START_DAMPING_N_S_PER_M};
pub use monte_carlo::{MonteCarlo, SUPPORT_TOLERANCE};
pub use sensitivity::{SensitivityRow, TABLE3_TOLERANCE};
pub use table2::OptimizeResultLite;

fn one() -> f64 {
    1.0
}

fn one_seed() -> usize {
    1
}

/// Evaluations per case at `--budget 1`.
pub const DEFAULT_EVALS_PER_CASE: u64 = 100_000;

/// Settings of the study.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyOptions {
    /// Output directory (created if missing).
    pub out_dir: PathBuf,
    /// Scales the evaluation budget of every case (1 = [`DEFAULT_EVALS_PER_CASE`]); > 0.
    pub budget: f64,
    /// Seed of the first case (each case adds its index).
    pub seed: u64,
    /// Also run every case with the periodic objective over `periodic_cycles` cycles.
    pub periodic: bool,
    /// Gait cycles of the periodic objective.
    pub periodic_cycles: usize,
    /// Run the section "gaits that last": every case with the stable objective, without and
    /// with dampers, and the robustness check of every optimum.
    pub stable: bool,
    /// The stable objective's margin on the Floquet radius.
    pub rho_max: f64,
    /// Scales the stable section's budget on top of `budget` (1 = 3 000 evaluations per job at
    /// `budget` 1, the default study's; the stable objective costs 20–30 cycles per evaluation).
    #[serde(default = "one")]
    pub stable_budget: f64,
    /// Seeds of the damped stable job per case (1 = the study's seed alone; more: the
    /// spread over seeds the report shows, the first seed's optimum being the case's).
    #[serde(default = "one_seed")]
    pub stable_seeds: usize,
    /// Gait cycles of the stability check (and of the `_<n>cycles` files and figures).
    pub stability_cycles: usize,
    /// Monte Carlo samples of the sensitivity analysis.
    pub monte_carlo_samples: usize,
    /// Subject, gait and integrator (SI units, see [`Case`]).
    pub case: Case,
}

impl StudyOptions {
    /// Check every setting against its admissible range, before any work or file: the case,
    /// the budget scale, the periodic and stability cycles, the Monte Carlo samples.
    pub fn validate(&self) -> Result<()> {
        self.case.validate()?;
        quantity::check_admissible(Named::Run(RunValue::Budget), self.budget)?;
        quantity::check_count(Named::Run(RunValue::Cycles), self.periodic_cycles as u64)?;
        quantity::check_admissible(Named::Run(RunValue::RhoMax), self.rho_max)?;
        quantity::check_admissible(Named::Run(RunValue::Budget), self.stable_budget)?;
        quantity::check_count(Named::Run(RunValue::StableSeeds), self.stable_seeds as u64)?;
        quantity::check_count(
            Named::Run(RunValue::StabilityCycles),
            self.stability_cycles as u64,
        )?;
        quantity::check_count(
            Named::Run(RunValue::MonteCarloSamples),
            self.monte_carlo_samples as u64,
        )?;
        Ok(())
    }
}

impl Default for StudyOptions {
    fn default() -> Self {
        StudyOptions {
            out_dir: PathBuf::from("results"),
            budget: 1.0,
            seed: 1,
            periodic: false,
            periodic_cycles: 5,
            stable: true,
            rho_max: pelvic_core::optimize::objective::DEFAULT_RHO_MAX,
            stable_budget: 1.0,
            stable_seeds: 1,
            stability_cycles: 10,
            monte_carlo_samples: 300,
            case: Case::default(),
        }
    }
}

/// One paper case: a pelvic ability, with the support force free or pinned.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PaperCase {
    /// File-name label (`ability60_support30`, …).
    pub name: String,
    /// Pelvic ability a ∈ [0, 1] (fraction of the desired hip torque the patient provides).
    pub ability: f64,
    /// Body-weight support f_g pinned as a fraction of the body weight (None: optimized).
    pub support_fixed_bw: Option<f64>,
    /// The paper's support found for this case, as a fraction of the body weight (None: not
    /// reported).
    pub paper_support_bw: Option<f64>,
}

impl PaperCase {
    /// The case's pinned design values: the support force f_g (N) when it is fixed, as a
    /// fraction `support_fixed_bw` of the body weight `body_weight_n` (N).
    pub fn pins(&self, body_weight_n: f64) -> std::collections::BTreeMap<String, f64> {
        self.support_fixed_bw
            .map(|f| ("f_g".to_string(), f * body_weight_n))
            .into_iter()
            .collect()
    }
}

/// The paper's cases, in its order.
pub fn paper_cases() -> Vec<PaperCase> {
    let c = |name: &str, a: f64, fixed: Option<f64>, paper: Option<f64>| PaperCase {
        name: name.into(),
        ability: a,
        support_fixed_bw: fixed,
        paper_support_bw: paper,
    };
    vec![
        c("ability30_free", 0.3, None, Some(0.76)),
        c("ability60_free", 0.6, None, Some(0.52)),
        c("ability90_free", 0.9, None, Some(0.14)),
        c("ability60_support30", 0.6, Some(0.30), Some(0.30)),
        c("ability0_free", 0.0, None, Some(0.98)),
    ]
}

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

/// Everything the study found.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyResult {
    /// Options used.
    pub options: StudyOptions,
    /// Per case (paper objective), and with the periodic objective when asked.
    pub cases: Vec<(PaperCase, OptimizeResult)>,
    /// The periodic-objective optima (same order), when asked.
    pub periodic_cases: Vec<(PaperCase, OptimizeResult)>,
    /// The section "gaits that last": per case, its paper (and periodic) optimum and the
    /// stable-objective optima without and with dampers, each with its robustness check.
    #[serde(default)]
    pub lasting: Vec<LastingRow>,
    /// The paper's Table 2 design in our model at ability 0: one cycle's statistics, stability
    /// and springs (`None` when the study was interrupted before it).
    pub table2: Option<OptimizeResultLite>,
    /// Sensitivity of the 0 % optimum to rod 1's tolerances (`None` when interrupted before).
    pub sensitivity: Option<Vec<SensitivityRow>>,
    /// Monte Carlo over every design value (`None` when interrupted before).
    pub monte_carlo: Option<MonteCarlo>,
    /// What Ctrl-C left undone: the parts not run, in order (`None`: the study ran whole).
    pub interrupted: Option<Vec<String>>,
    /// The model's stance ground reaction against the trial's measured one (a trial with
    /// force data only).
    #[serde(default)]
    pub grf_validation: Option<GrfValidation>,
    /// Total wall time (s).
    pub wall_time_s: f64,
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
/// code changed: the numbers are the study's, the figures stay as they are).
pub fn rewrite_report(dir: &std::path::Path) -> Result<()> {
    let path = dir.join("study.json");
    let result: StudyResult =
        serde_json::from_str(&crate::files::read_text(&path)?).map_err(Error::json(&path))?;
    let bw_n = result.options.case.context(false)?.model.body_weight_n();
    let doc = study_report(&result, bw_n);
    write_text(&dir.join("report.md"), &doc.markdown())?;
    write_text(&dir.join("report.html"), &doc.html())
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
    std::fs::create_dir_all(dir).map_err(Error::io(dir))?;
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
            lasting_rows.extend(lasting::run_case(
                &setup, k, pc, res, periodic, log, progress, stop,
            )?);
        }
    }
    let stopped = stop.load(Ordering::Relaxed);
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
        table2,
        sensitivity,
        monte_carlo,
        interrupted: stopped.then_some(not_run),
        wall_time_s: t0.elapsed().as_secs_f64(),
    };
    let path = dir.join("study.json");
    write_text(&path, &to_json(&path, &result)?)?;
    let doc = study_report(&result, setup.bw_n);
    write_text(&dir.join("report.md"), &doc.markdown())?;
    write_text(&dir.join("report.html"), &doc.html())?;
    log(&format!(
        "wrote {} ({:.1} s)",
        dir.join("report.md").display(),
        result.wall_time_s
    ));
    Ok(result)
}
