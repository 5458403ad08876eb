//! The stable objective's warm start over a job (`ObjectiveSpec::warm_start`, docs/MODEL.md
//! §9.2): each generation's orbit searches start at the last generation's best stable gait.
//! Checked against the reference start's scoring and across thread counts.

mod threads;

use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, OptimizeJob, OptimizeResult};
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveKind, ObjectiveSpec};
use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;

const ABILITY: f64 = 0.3;

/// A short stable job with dampers from the study's damped 30 % optimum with springs 2 %
/// stiffer (written to `start`; stable, so its own gait seeds the warm start), small steps so
/// that the candidates lie near it and improve on it.
fn job(warm_start: bool, start: &std::path::Path) -> OptimizeJob {
    let mut job = OptimizeJob {
        name: "warm".into(),
        ability: ABILITY,
        start: start.to_string_lossy().into_owned(),
        objective: ObjectiveSpec {
            warm_start,
            ..ObjectiveSpec::of(ObjectiveKind::Stable)
        },
        dampers: true,
        stability_cycles: 1,
        ..OptimizeJob::default()
    };
    job.cmaes.max_evals = 48;
    job.cmaes.population_size = Some(8);
    job.cmaes.initial_sigma = 0.001;
    job.cmaes.seed = 7;
    job
}

fn run(job: &OptimizeJob, threads: usize) -> OptimizeResult {
    threads::on_threads(threads, || {
        job::run(job, &mut |_| {}, &AtomicBool::new(false)).unwrap()
    })
}

/// The start design's file (removed on drop).
struct StartFile(std::path::PathBuf);

impl Drop for StartFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn start_file() -> StartFile {
    let mut d = Design::load(&format!(
        "{}/tests/data/study-b5a582c/ability30_free_stable_dampers.design.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    for r in &mut d.rods {
        r.k_n_per_m *= 1.02;
    }
    let path = std::env::temp_dir().join(format!(
        "pelvic-warm-start-{}.design.json",
        std::process::id()
    ));
    std::fs::write(&path, serde_json::to_string(&d).unwrap()).unwrap();
    StartFile(path)
}

#[test]
fn a_warm_started_job_scores_its_optimum_as_the_reference_start_does_on_any_thread_count() {
    let start = start_file();
    let warm = job(true, &start.0);
    let (one, two) = (run(&warm, 1), run(&warm, 2));
    // The warm start is chosen once a generation is scored: the thread count changes nothing.
    assert_eq!(one.design, two.design);
    assert_eq!(one.objective.to_bits(), two.objective.to_bits());
    assert_eq!(one.history, two.history);
    // The optimum found with warm starts, scored again from the reference start: the same
    // gait, so the same tier and tracking (both searches stop at |P(x) − x| ≤ 1e-9).
    let ctx = warm.case.context(true).unwrap();
    let p = DesignProblem::with_dampers(
        ctx,
        ABILITY,
        ObjectiveSpec::of(ObjectiveKind::Stable),
        &one.design,
        &BTreeMap::new(),
        true,
    )
    .unwrap();
    let again = p.evaluate(&p.free_start());
    assert!(
        (again.objective - one.objective).abs() <= 1e-6 * one.objective,
        "{:e} against {:e}",
        again.objective,
        one.objective
    );
    assert!(one.objective <= ctx_cap(&warm), "not in the stable tier");
    // The result's stability check reports the gait the objective scored.
    assert!(one.gait.is_some());
    assert!(one.stability.stable && one.stability.spectral_radius <= warm.objective.rho_max);
    // And the option is in use: the cold job's searches end on other last bits.
    assert!(
        one.objective < one.start_objective,
        "no candidate improved on the start: {:e}, {:?}",
        one.start_objective,
        one.history
    );
    let cold = run(&job(false, &start.0), 2);
    assert_ne!(cold.history, one.history);
}

/// J_cap of the job's case: the stable tier's costs lie in [0, J_cap].
fn ctx_cap(job: &OptimizeJob) -> f64 {
    job.case.context(true).unwrap().j_cap
}
