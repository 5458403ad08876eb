//! The robust stable objective (`optimize::robust`): the stable objective scored on the worst
//! Fukuchi subject. Its cost is checked against the plain stable objective evaluated here on
//! each subject's case built independently (the subject's numbers and reference, the support
//! scaled by body weight here), its job-file spelling and refusals, and a tiny robust
//! optimization: the same at 1 and 2 threads, and no worse than its start.

mod threads;

use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;

use pelvic_core::case::Case;
use pelvic_core::model::gait::GaitCoefficients;
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, OptimizeJob};
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveKind, ObjectiveSpec, StableTier};
use pelvic_core::optimize::robust::RobustSpec;
use pelvic_core::subjects::{self, SubjectSet};

/// The study's damped 90 % optimum that holds on only 4 of the 8 subjects (docs/subjects).
const FRAGILE: &str = "ability90_free_stable_dampers_seed203";
const ABILITY: f64 = 0.9;

fn study_design(name: &str) -> (String, Design) {
    let path = format!(
        "{}/tests/data/study-b5a582c/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let d = Design::load(&path).unwrap();
    (path, d)
}

fn robust_spec() -> ObjectiveSpec {
    ObjectiveSpec {
        robust: Some(RobustSpec {
            subjects: SubjectSet::Fukuchi,
        }),
        ..ObjectiveSpec::of(ObjectiveKind::Stable)
    }
}

#[test]
fn the_robust_cost_is_the_worst_subjects_stable_cost_in_its_own_j_cap() {
    let (_, design) = study_design(FRAGILE);
    let base = Case::default();
    let base_ctx = base.context(true).unwrap();
    let none = BTreeMap::new();
    let robust = DesignProblem::for_case(
        &base,
        base_ctx.clone(),
        ABILITY,
        robust_spec(),
        &design,
        &none,
        true,
    )
    .unwrap();
    let e = robust.evaluate(&robust.free_start());

    // Each subject's case built here, the plain stable objective on it.
    let base_bw = base_ctx.model.body_weight_n();
    let mut costs = Vec::new();
    for s in subjects::fukuchi().unwrap() {
        let case = Case {
            mass_kg: s.mass_kg,
            height_m: s.height_m,
            belt_speed_m_s: s.belt_speed_m_s,
            stride_time_s: s.stride_time_s,
            reference: Some(serde_json::from_value::<GaitCoefficients>(s.reference).unwrap()),
            ..Case::default()
        };
        let ctx = case.context(true).unwrap();
        let mut d = design.clone();
        d.f_g_n = design.f_g_n / base_bw * ctx.model.body_weight_n();
        let p = DesignProblem::with_dampers(
            ctx.clone(),
            ABILITY,
            ObjectiveSpec::of(ObjectiveKind::Stable),
            &d,
            &none,
            true,
        )
        .unwrap();
        let one = p.evaluate(&p.free_start());
        costs.push((one.objective / ctx.j_cap, one.tier.unwrap()));
    }
    assert_eq!(costs.len(), 8);
    let worst = costs.iter().map(|c| c.0).fold(f64::NEG_INFINITY, f64::max);
    assert!(
        (e.objective - worst * base_ctx.j_cap).abs() <= 1e-12 * e.objective,
        "robust {:e} against the worst subject's {:e}",
        e.objective,
        worst * base_ctx.j_cap
    );
    // The worst subject's tier is the robust evaluation's, and the tiers keep their meaning:
    // some subject's gait is unstable (ρ > 0.8), so the cost is in (J_cap, 2 J_cap) ...
    let (_, worst_tier) = costs.iter().find(|c| c.0 == worst).unwrap();
    assert_eq!(e.tier.unwrap(), *worst_tier);
    assert!(matches!(e.tier, Some(StableTier::Unstable { rho }) if rho > 0.8));
    assert!(e.objective > base_ctx.j_cap && e.objective < 2.0 * base_ctx.j_cap);
    // ... while on the mean gait the same design is stable with margin (below J_cap).
    let mean = DesignProblem::with_dampers(
        base_ctx.clone(),
        ABILITY,
        ObjectiveSpec::of(ObjectiveKind::Stable),
        &design,
        &none,
        true,
    )
    .unwrap();
    let m = mean.evaluate(&mean.free_start());
    assert!(
        matches!(m.tier, Some(StableTier::Stable { .. })),
        "{:?}",
        m.tier
    );
    assert!(m.objective < e.objective);
}

#[test]
fn the_robust_objective_is_spelled_inside_objective_and_refused_where_it_cannot_run() {
    let job = OptimizeJob::from_json(
        r#"{"objective": {"kind": "stable", "robust": {"subjects": "fukuchi"}}}"#,
    )
    .unwrap();
    assert_eq!(job.objective, robust_spec());
    // Written back the same way; absent when not asked (job hashes of other objectives kept).
    let text = serde_json::to_string(&job).unwrap();
    assert!(
        text.contains(r#""robust":{"subjects":"fukuchi"}"#),
        "{text}"
    );
    assert_eq!(OptimizeJob::from_json(&text).unwrap(), job);
    let plain = serde_json::to_string(&OptimizeJob::default()).unwrap();
    assert!(!plain.contains("robust"), "{plain}");

    let e = OptimizeJob::from_json(
        r#"{"objective": {"kind": "stable", "robust": {"subjects": "nobody"}}}"#,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("nobody") && e.contains("fukuchi"), "{e}");
    let e = OptimizeJob::from_json(
        r#"{"objective": {"kind": "paper", "robust": {"subjects": "fukuchi"}}}"#,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("stable") && e.contains("paper"), "{e}");
    let e = OptimizeJob::from_json(
        r#"{"objective": {"kind": "stable", "robust": {"subjects": "fukuchi", "n": 3}}}"#,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("`n`"), "{e}");
    // A problem without its subjects' base case is refused, not scored on the mean gait.
    let ctx = Case::default().context(true).unwrap();
    let e = DesignProblem::with_dampers(
        ctx.clone(),
        0.0,
        robust_spec(),
        &Design::table2(),
        &BTreeMap::new(),
        true,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("for_case"), "{e}");
    // The robust kind needs the stable kind also when built in code.
    let mut spec = robust_spec();
    spec.kind = ObjectiveKind::Periodic;
    let e = DesignProblem::for_case(
        &Case::default(),
        ctx,
        0.0,
        spec,
        &Design::table2(),
        &BTreeMap::new(),
        true,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("stable"), "{e}");
    // The work bound counts every subject.
    let mut j = OptimizeJob {
        objective: ObjectiveSpec::of(ObjectiveKind::Stable),
        ..OptimizeJob::default()
    };
    let one = j.cycles_per_evaluation();
    j.objective = robust_spec();
    assert_eq!(j.cycles_per_evaluation(), 8 * one);
}

#[test]
fn a_tiny_robust_optimization_is_the_same_at_any_thread_count_and_no_worse_than_its_start() {
    let (path, _) = study_design(FRAGILE);
    let mut job = OptimizeJob {
        name: "robust".into(),
        ability: ABILITY,
        start: path,
        objective: robust_spec(),
        dampers: true,
        stability_cycles: 2,
        ..OptimizeJob::default()
    };
    job.cmaes.max_evals = 24;
    job.cmaes.population_size = Some(8);
    job.cmaes.initial_sigma = 0.02;
    job.cmaes.seed = 3;
    let stop = AtomicBool::new(false);
    let run = |threads: usize| {
        threads::on_threads(threads, || job::run(&job, &mut |_| {}, &stop).unwrap())
    };
    let one = run(1);
    let two = run(2);
    assert_eq!(one.design, two.design);
    assert_eq!(one.objective.to_bits(), two.objective.to_bits());
    assert_eq!(one.evaluations, 24);
    assert!(
        one.objective <= one.start_objective,
        "{:e} > {:e}",
        one.objective,
        one.start_objective
    );
    // The optimum's cost, evaluated again on a problem of its own, is the one reported.
    let ctx = job.case.context(true).unwrap();
    let p = DesignProblem::for_case(
        &job.case,
        ctx,
        ABILITY,
        robust_spec(),
        &one.design,
        &BTreeMap::new(),
        true,
    )
    .unwrap();
    let again = p.evaluate(&p.free_start()).objective;
    assert_eq!(again.to_bits(), one.objective.to_bits());
}

/// A warm start better than every sample of a small budget is kept: the optimum is never worse
/// than the start (CMA-ES does not evaluate its mean). The study's best 90 % optimum under the
/// robust cost (seed 103) is such a start at 16 evaluations.
#[test]
fn a_start_better_than_every_sample_is_the_optimum() {
    let (path, start) = study_design("ability90_free_stable_dampers_seed103");
    let mut job = OptimizeJob {
        name: "robust-warm".into(),
        ability: ABILITY,
        start: path,
        objective: robust_spec(),
        dampers: true,
        stability_cycles: 1,
        ..OptimizeJob::default()
    };
    job.cmaes.max_evals = 16;
    job.cmaes.population_size = Some(8);
    job.cmaes.seed = 5;
    let r = job::run(&job, &mut |_| {}, &AtomicBool::new(false)).unwrap();
    assert!(r.objective <= r.start_objective);
    if r.objective == r.start_objective {
        assert_eq!(r.design, start);
    }
    // The history never rises above the start.
    assert!(r.history.iter().all(|h| h[1] <= r.start_objective));
}
