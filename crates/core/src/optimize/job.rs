//! An optimization job: what to optimize (as a JSON-able object, so many jobs can be farmed
//! out), the ask/tell loop evaluating each generation in parallel, and the result.

use crate::analysis::fabrication::{self, DamperSpec, SpringSpec};
use crate::analysis::periodic::WarmStart;
use crate::analysis::stability::{self, Stability};
use crate::analysis::subjects::{self, SubjectsSummary};
use crate::case::Case;
use crate::json;
use crate::model::device::DesignFileError;
use crate::model::{Design, ModelError};
use crate::optimize::problem::{
    DesignProblem, Evaluation, ObjectiveKind, ObjectiveSpec, StableTier,
};
use crate::quantity::{self, Named, RunValue};
use crate::sim::{CycleStats, Simulator};
use crate::subjects::SubjectSet;
use bipop_cmaes::{Cmaes, CmaesConfig, CmaesError, RestartStrategy};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// The evaluation budget of a job unless set (the study's per case).
pub const DEFAULT_MAX_EVALS: u64 = 100_000;

/// One optimization: subject/gait case, ability, pinned values, budget, seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OptimizeJob {
    /// A label for reports and file names.
    pub name: String,
    /// Subject, gait and integrator settings.
    pub case: Case,
    /// Pelvic ability a ∈ [0, 1].
    pub ability: f64,
    /// Start design: a preset (`table2`, `none`) or a design JSON file.
    pub start: String,
    /// Pinned design values by name (`f_g`, `rod1.k`, …; SI units), removed from the search.
    pub pins: BTreeMap<String, f64>,
    /// Objective: cycles and periodicity penalty.
    pub objective: ObjectiveSpec,
    /// Search the dampers' coefficients too (docs/MODEL.md §9.1, `rod{i}.c` ∈ [0, 200] N·s/m);
    /// without, every c stays at the start design's value (0 for the presets) and the search
    /// is the paper's 9n + 1 values.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub dampers: bool,
    /// The optimizer's settings: exact evaluation budget over all restarts (`max_evals`,
    /// default here 100 000), seed (default 1; same seed, same result, whatever the thread
    /// count), restart strategy, initial step size as a fraction of each box width, population
    /// size, tolerances. Its `initial_mean` is ignored: the search starts from `start`. A field
    /// missing from a job file's `cmaes` object keeps the job's default above.
    #[serde(deserialize_with = "cmaes_over_job_default")]
    pub cmaes: CmaesConfig,
    /// Cycles simulated for the stability report of the optimum.
    pub stability_cycles: usize,
    /// Rods of the device searched (1 to 12, each in Table 1's box): the start design's
    /// first n rods, padded with inactive ones ([`Design::with_rod_count`]). Absent: the start
    /// design's own count (6 for the presets); a job without it is written (and hashed)
    /// exactly as before the key existed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rods: Option<usize>,
    /// Also check the optimum on each subject of this set (`"fukuchi"`; `analysis::subjects`,
    /// without the tolerance share): the result's `subjects`. Absent when `None`, so the other
    /// jobs' files and hashes are unchanged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub check_subjects: Option<SubjectSet>,
    /// The search step h_search (s; `quantity::RunValue::SearchStep`): the largest RK4 step of
    /// every candidate it resolves, not below the case's step. A candidate it does not resolve
    /// runs at the largest step of the ladder below it that does ([`search_ladder_s`],
    /// `DesignProblem::with_search_steps`), else at the case's `max_step_s`. The optimum is
    /// scored again at the case's step: the result's numbers are the case's, its `search`
    /// says what the search saw. Absent (the default): every candidate at the case's step, and the job is written
    /// (and hashed) as before the key existed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search_step_s: Option<f64>,
}

/// The search steps of a job (s), largest first: `search_step_s`, then, while one exists, the
/// largest multiple m·h (m ≥ 2) of the case's step h = `case_step_s` that is at most 2/3 of
/// the step above it ([`LADDER_RATIO`]); e.g. 21.6 and 14.4 ms for 21.6 ms over 7.2 ms,
/// 14.4 ms alone for 14.4 ms, 50, 28.8 and 14.4 ms for 50 ms. Each step costs at most 2/3 of
/// the next one down, so the ladder's tables together cost at most about twice the case's
/// own, whatever the two steps. A candidate runs at the first step that resolves it
/// (`DesignProblem::with_search_steps`).
pub fn search_ladder_s(search_step_s: f64, case_step_s: f64) -> Vec<f64> {
    let mut steps = vec![search_step_s];
    loop {
        let above = steps[steps.len() - 1];
        // The largest m with m·h ≤ above / ratio (1e-9 relative: 2 × 7.2 ms is 21.6 ms / 1.5).
        let m = ((above / LADDER_RATIO / case_step_s) * (1.0 + 1e-9)).floor();
        // (NaN, from steps that validation refuses, ends it too.)
        if m.is_nan() || m < 2.0 {
            return steps;
        }
        steps.push(m * case_step_s);
    }
}

/// How much larger each step of a search ladder is than the next one down, at least
/// ([`search_ladder_s`]): 1.5.
pub const LADDER_RATIO: f64 = 1.5;

/// Improvements of the best design (the latest ones) that a job with a search step scores
/// again at the case's step, keeping the best there: the search presses its optimum against
/// the stable objective's margin ρ_max, where the case's step can put it just outside.
pub const RESCORED_IMPROVEMENTS: usize = 8;

impl Default for OptimizeJob {
    fn default() -> Self {
        OptimizeJob {
            name: "job".into(),
            case: Case::default(),
            ability: 0.0,
            start: "table2".into(),
            pins: BTreeMap::new(),
            objective: ObjectiveSpec::default(),
            dampers: false,
            cmaes: CmaesConfig {
                max_evals: DEFAULT_MAX_EVALS,
                seed: 1,
                restart: RestartStrategy::Bipop,
                ..CmaesConfig::default()
            },
            stability_cycles: 10,
            rods: None,
            check_subjects: None,
            search_step_s: None,
        }
    }
}

/// A job file's `cmaes` object laid over the job's default settings, so that `{"seed": 4}`
/// keeps the job's default budget rather than the optimizer crate's.
fn cmaes_over_job_default<'de, D: serde::Deserializer<'de>>(d: D) -> Result<CmaesConfig, D::Error> {
    use serde::de::Error;
    let given = serde_json::Value::deserialize(d)?;
    let serde_json::Value::Object(given) = given else {
        return Err(D::Error::custom(
            "`cmaes` must be an object of optimizer settings",
        ));
    };
    let mut base = serde_json::to_value(OptimizeJob::default().cmaes).map_err(D::Error::custom)?;
    if let Some(b) = base.as_object_mut() {
        if let Some(k) = given.keys().find(|k| !b.contains_key(*k)) {
            let keys: Vec<&str> = b.keys().map(String::as_str).collect();
            return Err(D::Error::custom(format!(
                "unknown optimizer setting `{k}` (the settings are {})",
                keys.join(", ")
            )));
        }
        b.extend(given);
    }
    serde_json::from_value(base).map_err(D::Error::custom)
}

impl OptimizeJob {
    /// A job file: a strict JSON object (unknown keys, keys given twice and other types are
    /// refused with the path of the offending key); every field optional.
    pub fn from_json(text: &str) -> Result<OptimizeJob, json::JsonError> {
        json::from_str_strict(text)
    }

    /// Check every setting of the job against its admissible range, before any work: the case,
    /// the ability, the objective's cycles, the evaluation budget, the population, the
    /// initial step size and the stability cycles (pins are checked by the design problem).
    pub fn validate(&self) -> Result<(), ModelError> {
        self.case.validate()?;
        quantity::check_admissible(Named::Ability, self.ability)?;
        quantity::check_count(Named::Run(RunValue::Cycles), self.objective.cycles as u64)?;
        quantity::check_admissible(Named::Run(RunValue::RhoMax), self.objective.rho_max)?;
        quantity::check_count(Named::Run(RunValue::Evaluations), self.cmaes.max_evals)?;
        if let Some(n) = self.cmaes.population_size {
            quantity::check_count(Named::Run(RunValue::Population), n as u64)?;
        }
        quantity::check_admissible(Named::Run(RunValue::InitialSigma), self.cmaes.initial_sigma)?;
        quantity::check_count(
            Named::Run(RunValue::StabilityCycles),
            self.stability_cycles as u64,
        )?;
        if let Some(n) = self.rods {
            quantity::check_count(Named::Run(RunValue::Rods), n as u64)?;
        }
        self.objective
            .check()
            .map_err(|reason| ModelError::Options { reason })?;
        if let Some(h) = self.search_step_s {
            let q = Named::Run(RunValue::SearchStep);
            quantity::check_admissible(q, h)?;
            if h < self.case.max_step_s {
                return Err(ModelError::InvalidParameter {
                    name: q.to_string(),
                    value: h,
                    reason: format!(
                        "the search step must not be smaller than the case's max_step ({} s)",
                        self.case.max_step_s
                    ),
                });
            }
            if self.objective.robust.is_some() {
                return Err(ModelError::Options {
                    reason: "`search_step_s` and the objective's `robust` do not go together: \
                             each subject of the robust objective runs at its own case's step"
                        .into(),
                });
            }
        }
        self.case.check_work(
            "the optimization",
            self.cmaes.max_evals,
            self.cycles_per_evaluation(),
            quantity::MAX_JOB_STEPS,
        )?;
        // The optimum's recorded cycle: one row per step, within the memory budget.
        let row_bytes = std::mem::size_of::<crate::sim::Outputs>()
            + crate::model::device::MAX_RODS
                * std::mem::size_of::<crate::model::springs::SpringState>();
        let bytes = (self.case.steps_per_cycle() + 1.0) * row_bytes as f64;
        if bytes > quantity::RECORD_BUDGET_BYTES {
            return Err(ModelError::TooMuchWork {
                what: "the optimum's recorded cycle",
                amount: bytes,
                unit: "bytes of memory",
                limit: quantity::RECORD_BUDGET_BYTES,
            });
        }
        Ok(())
    }
}

impl OptimizeJob {
    /// The start design of the search: `start` (preset or file) with `rods` rods when set.
    pub fn start_design(&self) -> Result<Design, JobError> {
        let d = Design::load(&self.start)?;
        Ok(match self.rods {
            Some(n) => d.with_rod_count(n),
            None => d,
        })
    }

    /// Check the job completely, as [`run`] does before any work: [`OptimizeJob::validate`],
    /// the case's context (its reference), the start design (preset or file) and the pins
    /// against the design problem. A sweep checks every job this way before it writes a file.
    pub fn check(&self) -> Result<(), JobError> {
        self.validate()?;
        let ctx = self.case.context(true)?;
        let start = self.start_design()?;
        let problem = DesignProblem::for_case(
            &self.case,
            ctx,
            self.ability,
            self.objective,
            &start,
            &self.pins,
            self.dampers,
        )?;
        if problem.free.is_empty() {
            return Err(JobError::AllPinned);
        }
        Ok(())
    }

    /// Gait cycles one evaluation simulates at most: the objective's cycles, or for the
    /// stable objective the cycle maps of a periodic-gait search at most (1 + 3 plain +
    /// 25 Newton iterations of 6 + 7 + a final 6) with the cycle from the reference and the one
    /// on the gait: 337, rounded up; for the robust objective, that times its subjects.
    pub fn cycles_per_evaluation(&self) -> u64 {
        let one = match self.objective.kind {
            ObjectiveKind::Stable => 340,
            _ => self.objective.cycles as u64,
        };
        // The robust objective: that on each subject of its set.
        one * self
            .objective
            .robust
            .map_or(1, |r| r.subjects.count() as u64)
    }
}

/// What the progress callback sees after each generation.
#[derive(Clone, Copy, Debug)]
pub struct JobProgress {
    /// Generation (over all restarts).
    pub generation: u64,
    /// Evaluations so far.
    pub evaluations: u64,
    /// Budget.
    pub max_evals: u64,
    /// Best objective so far.
    pub best_objective: f64,
    /// One-cycle RMS errors of the best design so far (degrees).
    pub best_rms_deg: [f64; 3],
    /// Restart index.
    pub restart: usize,
    /// Seconds since the start.
    pub elapsed_s: f64,
}

/// The result of a job (JSON): the design and everything people read about it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct OptimizeResult {
    /// The job as run.
    pub job: OptimizeJob,
    /// Best design found (loadable by `simulate --design` and as start values).
    pub design: Design,
    /// Its objective as optimized.
    pub objective: f64,
    /// The start design's objective.
    pub start_objective: f64,
    /// The paper's one-cycle statistics of the best design (objective, RMS/max in degrees).
    pub one_cycle: CycleStats,
    /// Support f_g as a fraction of body weight.
    pub support_fraction_bw: f64,
    /// Evaluations used (≤ budget).
    pub evaluations: u64,
    /// Generations.
    pub generations: u64,
    /// CMA-ES restarts.
    pub restarts: usize,
    /// Why the optimizer stopped: a stable word (`max_evals`, `user_stop`, `target_reached`,
    /// … `bipop_cmaes::Termination::as_str`; `none` when it did not say).
    pub termination: String,
    /// Stopped by the user (Ctrl-C): the best design so far.
    pub interrupted: bool,
    /// Wall time of the optimization (s).
    pub wall_time_s: f64,
    /// Worker threads.
    pub threads: usize,
    /// (evaluations, best objective) after each generation.
    pub history: Vec<[f64; 2]>,
    /// Periodicity and Floquet stability of the optimum over `stability_cycles` cycles.
    pub stability: Stability,
    /// Per spring: pulley, compression, length and force ranges.
    pub springs: Vec<SpringSpec>,
    /// Per damper (rods with c > 0): peak force and mean dissipated power over the cycle.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub dampers: Vec<DamperSpec>,
    /// The optimum on each subject of the job's `check_subjects` (`None` without).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subjects: Option<SubjectsSummary>,
    /// What the search at the job's `search_step_s` saw (`None` without one). The fields
    /// above are the case's step's: the optimum and the start scored again there.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search: Option<SearchReport>,
    /// The optimum's periodic gait as the stable objective scored it (its x* and DP; `None`
    /// for the other objectives or without a gait). Not written: with the warm start it is
    /// where the checks that follow start their orbit search
    /// ([`crate::analysis::robustness::check_warm`]).
    #[serde(skip)]
    pub gait: Option<WarmStart>,
}

/// The search step's side of a job run with `search_step_s`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SearchReport {
    /// The search step (s).
    pub step_s: f64,
    /// Share of the evaluations run at one of the search steps (the others' designs none
    /// resolves ran at the case's step).
    pub share_at_search_step: f64,
    /// Per search step of the ladder ([`search_ladder_s`], largest first): the step (s) and
    /// the share of the evaluations run at it. Absent from results written before the ladder.
    #[serde(default)]
    pub steps: Vec<StepShare>,
    /// The search's best objective, as the search scored it (of improvement 0 below).
    pub objective: f64,
    /// Improvements of the best design scored again at the case's step (the latest
    /// [`RESCORED_IMPROVEMENTS`] at most); the optimum is the best of them there.
    pub rescored: usize,
    /// Which of them is the optimum: 0 the search's own best, 1 the improvement before it, …
    pub rescored_rank: usize,
}

/// A search step and the share of a job's evaluations run at it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepShare {
    /// The RK4 step (s).
    pub step_s: f64,
    /// Share of the job's evaluations run at it (0–1).
    pub share: f64,
}

impl OptimizeResult {
    /// Evaluations per second of wall time of the optimization (`None` for no time).
    pub fn evaluations_per_second(&self) -> Option<f64> {
        (self.wall_time_s > 0.0).then(|| self.evaluations as f64 / self.wall_time_s)
    }
}

/// Why a job could not run.
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// The case, the ability or a pin is invalid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The start design could not be loaded.
    #[error(transparent)]
    StartDesign(#[from] DesignFileError),
    /// Every design value is pinned.
    #[error("every design value is pinned: nothing to optimize")]
    AllPinned,
    /// The optimizer refused its settings or its bounds.
    #[error("optimizer: {0}")]
    Optimizer(#[from] CmaesError),
    /// The budget allowed no evaluation.
    #[error("the optimizer made no evaluation (budget 0?)")]
    NoEvaluation,
}

/// Run `job`. `progress` is called after every generation; setting `stop` ends the search
/// after the current generation, keeping the best design so far.
pub fn run(
    job: &OptimizeJob,
    progress: &mut dyn FnMut(&JobProgress),
    stop: &AtomicBool,
) -> Result<OptimizeResult, JobError> {
    let t_start = Instant::now();
    job.validate()?;
    let ctx = job.case.context(true)?;
    let start = job.start_design()?;
    let problem = DesignProblem::for_case(
        &job.case,
        ctx.clone(),
        job.ability,
        job.objective,
        &start,
        &job.pins,
        job.dampers,
    )?;
    if problem.free.is_empty() {
        return Err(JobError::AllPinned);
    }
    // The search steps' contexts (the same case at the larger steps), when asked for.
    let ladder = job
        .search_step_s
        .map_or_else(Vec::new, |h| search_ladder_s(h, job.case.max_step_s));
    let problem = if ladder.is_empty() {
        problem
    } else {
        let ctxs = ladder
            .iter()
            .map(|&h| {
                Case {
                    max_step_s: h,
                    ..job.case.clone()
                }
                .context(true)
            })
            .collect::<Result<Vec<_>, _>>()?;
        problem.with_search_steps(ctxs)
    };
    let (lo, hi) = problem.free_bounds();
    let mut x0 = problem.free_start();
    // A start inside the keep-out has its free anchor coordinates moved out radially (an anchor
    // pinned inside is refused by `DesignProblem::new`): the optimizer's mean may be anywhere
    // in the box, but the start should be a design that exists.
    if !problem.feasible(&x0) {
        let full = problem.design(&x0).pushed_out_of_keep_out().to_vec();
        x0 = problem.free.iter().map(|&i| full[i]).collect();
    }
    let start_eval = problem.evaluate(&problem.free_start());
    let config = CmaesConfig {
        initial_mean: Some(x0),
        ..job.cmaes.clone()
    };
    let feasible_problem = problem.clone();
    let mut es =
        Cmaes::new(&lo, &hi, &config)?.with_constraint(move |x| feasible_problem.feasible(x));
    // The start design is a candidate too (when it exists, outside the keep-out): CMA-ES never
    // evaluates its mean, and a warm start can be better than every sample of a small budget;
    // the optimum is then the start, never a design worse than it.
    let start_x = problem.free_start();
    let mut best: Option<(Vec<f64>, f64, [f64; 3])> = problem.feasible(&start_x).then(|| {
        let rms = start_eval
            .summary
            .as_ref()
            .map_or([f64::NAN; 3], |s| s.total.rms_deg);
        (start_x, start_eval.objective, rms)
    });
    // The latest improvements of `best` (oldest first) and their gaits, for the rescoring at
    // the case's step.
    let mut improvements: Vec<(Vec<f64>, Option<WarmStart>)> = best
        .iter()
        .map(|b| (b.0.clone(), start_eval.gait.as_ref().map(WarmStart::from)))
        .collect();
    let mut evaluated = 0u64;
    // Evaluations per search step of the ladder.
    let mut at_step = vec![0u64; ladder.len()];
    // The best design's periodic gait (the stable objective's), for its stability check.
    let mut best_gait: Option<WarmStart> = start_eval.gait.as_ref().map(WarmStart::from);
    let mut history = Vec::new();
    let mut interrupted = false;
    // The stable objective's warm start (`ObjectiveSpec::warm_start`; by default every search
    // starts at the reference): the gait of the best candidate of the last generation that
    // had one stable within the margin (at first the start design's, when it has one). Chosen
    // once the whole generation is scored, so the results do not depend on the thread count.
    let mut warm: Option<WarmStart> = match (&start_eval.tier, &start_eval.gait) {
        (Some(StableTier::Stable { .. }), Some(g)) if job.objective.warm_start => {
            Some(WarmStart::from(g))
        }
        _ => None,
    };
    while !es.is_finished() {
        let xs = es.ask();
        if xs.is_empty() {
            break;
        }
        let scored: Vec<Evaluation> = xs
            .par_iter()
            .map(|x| problem.evaluate_warm(x, warm.as_ref()))
            .collect();
        evaluated += scored.len() as u64;
        for level in scored.iter().filter_map(|e| e.search_level) {
            at_step[level] += 1;
        }
        if job.objective.warm_start {
            let stable = scored
                .iter()
                .filter(|e| matches!(e.tier, Some(StableTier::Stable { .. })))
                .min_by(|a, b| a.objective.total_cmp(&b.objective));
            if let Some(g) = stable.and_then(|e| e.gait.as_ref()) {
                warm = Some(WarmStart::from(g));
            }
        }
        let mut evals: Vec<(f64, [f64; 3])> = Vec::with_capacity(scored.len());
        for (x, e) in xs.iter().zip(&scored) {
            let rms = e
                .summary
                .as_ref()
                .map_or([f64::NAN; 3], |s| s.total.rms_deg);
            let f = e.objective;
            if best.as_ref().is_none_or(|b| f < b.1) {
                best = Some((x.clone(), f, rms));
                best_gait = e.gait.as_ref().map(WarmStart::from);
                if !ladder.is_empty() {
                    if improvements.len() == RESCORED_IMPROVEMENTS {
                        improvements.remove(0);
                    }
                    improvements.push((x.clone(), e.gait.as_ref().map(WarmStart::from)));
                }
            }
            evals.push((f, rms));
        }
        let costs: Vec<f64> = evals.iter().map(|(f, _)| f.max(1e-300).log10()).collect();
        es.tell(&costs)?;
        let b = best.as_ref().expect("at least one evaluation");
        history.push([es.evaluations() as f64, b.1]);
        let p = es.progress();
        progress(&JobProgress {
            generation: p.generation,
            evaluations: p.evaluations,
            max_evals: job.cmaes.max_evals,
            best_objective: b.1,
            best_rms_deg: b.2,
            restart: p.restart,
            elapsed_s: t_start.elapsed().as_secs_f64(),
        });
        if stop.load(Ordering::Relaxed) {
            interrupted = true;
            es.stop();
        }
    }
    let wall_time_s = t_start.elapsed().as_secs_f64();
    let (mut bx, mut bf, _) = best.ok_or(JobError::NoEvaluation)?;
    let mut start_objective = start_eval.objective;
    // With a search step: the latest improvements scored again at the case's step, newest
    // first, the best there (the first of equal ones) is the optimum. With the warm start
    // each orbit search starts at the gait the search found for it (a design may have more
    // than one periodic gait, and the warm start is how the search found this one).
    let search = match job.search_step_s {
        Some(step_s) => {
            let fine = problem.at_case_step();
            let warm_start = job.objective.warm_start;
            let rescored: Vec<Evaluation> = improvements
                .par_iter()
                .rev()
                .map(|(x, gait)| {
                    let warm = gait.as_ref().filter(|_| warm_start);
                    fine.evaluate_warm(x, warm)
                })
                .collect();
            let (rank, f) = rescored
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.objective.total_cmp(&b.1.objective))
                .map(|(i, e)| (i, e.objective))
                .ok_or(JobError::NoEvaluation)?;
            best_gait = rescored[rank].gait.as_ref().map(WarmStart::from);
            let search_objective = bf;
            bx = improvements[improvements.len() - 1 - rank].0.clone();
            bf = f;
            start_objective = fine.evaluate(&problem.free_start()).objective;
            Some(SearchReport {
                step_s,
                share_at_search_step: at_step.iter().sum::<u64>() as f64 / evaluated.max(1) as f64,
                steps: ladder
                    .iter()
                    .zip(&at_step)
                    .map(|(&step_s, &n)| StepShare {
                        step_s,
                        share: n as f64 / evaluated.max(1) as f64,
                    })
                    .collect(),
                objective: search_objective,
                rescored: rescored.len(),
                rescored_rank: rank,
            })
        }
        None => None,
    };
    let design = problem.design(&bx);
    // The paper's one-cycle view of the optimum, its trajectory and its springs.
    let mut sim = Simulator::new(ctx.clone(), &design, job.ability, 0.0)?;
    let mut rows = Vec::new();
    let one = sim.run_cycles(1, Some(&mut rows));
    let springs = fabrication::springs(&sim, &rows);
    let dampers = fabrication::dampers(&sim, &rows);
    // With the warm start, the stability check's orbit search starts at the optimum's gait:
    // a design can have several periodic gaits, and the one the objective scored is the one
    // to report (from the reference start Newton may find another).
    let gait = best_gait;
    let warm = gait.as_ref().filter(|_| job.objective.warm_start);
    let stability = stability::analyze_warm(&ctx, &design, job.ability, job.stability_cycles, warm);
    let subjects = match job.check_subjects {
        Some(set) if !interrupted => {
            let spec = subjects::light_spec();
            let r = subjects::check(set, &job.case, &design, job.ability, &spec, &mut |_| {})?;
            Some(r.summary(set))
        }
        _ => None,
    };
    let result = es.result();
    Ok(OptimizeResult {
        job: job.clone(),
        support_fraction_bw: design.f_g_n / ctx.model.body_weight_n(),
        design,
        objective: bf,
        start_objective,
        one_cycle: CycleStats {
            objective: one.objective,
            ..one.total
        },
        evaluations: es.evaluations(),
        generations: es.generations(),
        restarts: es.restarts(),
        termination: result
            .termination
            .map_or("none", bipop_cmaes::Termination::as_str)
            .to_string(),
        interrupted,
        wall_time_s,
        threads: rayon::current_num_threads(),
        history,
        stability,
        springs,
        dampers,
        subjects,
        search,
        gait,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_partial_cmaes_object_keeps_the_job_defaults() {
        let job: OptimizeJob = serde_json::from_str(r#"{"cmaes": {"seed": 4}}"#).unwrap();
        assert_eq!(job.cmaes.seed, 4);
        assert_eq!(job.cmaes.max_evals, DEFAULT_MAX_EVALS);
        let job: OptimizeJob = serde_json::from_str("{}").unwrap();
        assert_eq!(job, OptimizeJob::default());
        let text = serde_json::to_string(&OptimizeJob::default()).unwrap();
        assert_eq!(
            serde_json::from_str::<OptimizeJob>(&text).unwrap(),
            OptimizeJob::default()
        );
        assert!(serde_json::from_str::<OptimizeJob>(r#"{"cmaes": 3}"#).is_err());
        let e = OptimizeJob::from_json(r#"{"cmaes": {"sede": 4}}"#).unwrap_err();
        assert!(e.to_string().contains("`sede`"), "{e}");
        let e = OptimizeJob::from_json(r#"{"ability": 0.3, "ability": 0.6}"#).unwrap_err();
        assert!(e.to_string().contains("`ability` given twice"), "{e}");
        let e = OptimizeJob::from_json("[]").unwrap_err();
        assert!(e.to_string().contains("an array"), "{e}");
        let e = OptimizeJob::from_json(r#"{"case": {"mass": 70}}"#).unwrap_err();
        assert!(e.to_string().contains("case"), "{e}");
        let job = OptimizeJob::from_json(r#"{"cmaes": {"restart": "Ipop"}}"#).unwrap();
        assert_eq!(job.cmaes.restart, RestartStrategy::Ipop);
        let job = OptimizeJob::from_json(r#"{"cmaes": {"restart": "ipop"}}"#).unwrap();
        assert_eq!(job.cmaes.restart, RestartStrategy::Ipop);
    }
}
