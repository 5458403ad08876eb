//! The optimizer's search step (`OptimizeJob::search_step_s`, docs/MODEL.md "Search step"):
//! the bound on a design's fastest linear rate against the eigenvalues of an independent
//! finite-difference Jacobian, which candidates run at the larger step, and a job that
//! searches there and reports its optimum at the case's step.

mod threads;

use nalgebra::{Matrix6, Vector3};
use pelvic_core::case::Case;
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, OptimizeJob, OptimizeResult};
use pelvic_core::optimize::problem::{
    DesignProblem, ObjectiveKind, ObjectiveSpec, SEARCH_MAX_H_RATE,
};
use pelvic_core::sim::{SimContext, Simulator, RATE_SAMPLES};
use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// Twice the default step: the study's search step.
const SEARCH_STEP_S: f64 = 0.0144;

/// Table 2's device with the same damper on every rod (N·s/m).
fn table2_with_dampers(c_n_s_per_m: f64) -> Design {
    let mut d = Design::table2();
    for r in &mut d.rods {
        r.c_n_s_per_m = c_n_s_per_m;
    }
    d
}

/// Table 2's device with the box's largest dampers (200 N·s/m) attached at its largest
/// distance (1 m).
fn far_dampers() -> Design {
    let mut d = table2_with_dampers(200.0);
    for r in &mut d.rods {
        r.d_s_m = 1.0;
    }
    d
}

/// The case's context and one at the search step `h_s`.
fn contexts(h_s: f64) -> (Arc<SimContext>, Arc<SimContext>) {
    let fine = Case::default().context(true).unwrap();
    let coarse = Case {
        max_step_s: h_s,
        ..Case::default()
    }
    .context(true)
    .unwrap();
    (fine, coarse)
}

/// The Jacobian ∂(q̇, q̈)/∂(q, q̇) at the reference state at `t_s` by central differences of
/// the `f64` forward dynamics (steps 1e-6·(1 + |x_j|)).
fn jacobian_central(sim: &Simulator, t_s: f64) -> Matrix6<f64> {
    let model = sim.model();
    let half = (t_s / (0.5 * model.period())).floor() as i64;
    let ts = model.time_sample(
        t_s,
        pelvic_core::model::kinematics::Side::of_half_cycle(half),
    );
    let tau = ts.tau_d * sim.ability();
    let x0 = [
        ts.q_d.x, ts.q_d.y, ts.q_d.z, ts.qd_d.x, ts.qd_d.y, ts.qd_d.z,
    ];
    let f = |x: &[f64; 6]| {
        let q = Vector3::new(x[0], x[1], x[2]);
        let qd = Vector3::new(x[3], x[4], x[5]);
        let qdd = model
            .forward_min(sim.device(), &ts, &q, &qd, &tau, 0.0, 0.0)
            .unwrap();
        [x[3], x[4], x[5], qdd.x, qdd.y, qdd.z]
    };
    let mut jac = Matrix6::zeros();
    for j in 0..6 {
        let h = 1e-6 * (1.0 + x0[j].abs());
        let (mut xp, mut xm) = (x0, x0);
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        for i in 0..6 {
            jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    jac
}

fn largest_modulus(m: &Matrix6<f64>) -> f64 {
    m.complex_eigenvalues()
        .iter()
        .map(|c| c.re.hypot(c.im))
        .fold(0.0, f64::max)
}

#[test]
fn the_rate_bound_lies_above_every_eigenvalue_and_not_far() {
    // Without a gait table the bound is taken at the exact instants (k + ½)·T/4.
    let ctx = Case::default().context(false).unwrap();
    let tabulated = SimContext::default_context();
    for (design, ability) in [
        (Design::table2(), 0.0),
        (Design::table2(), 0.6),
        (table2_with_dampers(60.0), 0.3),
        (table2_with_dampers(200.0), 0.3),
        (far_dampers(), 0.3),
    ] {
        let sim = Simulator::new(ctx.clone(), &design, ability, 0.0).unwrap();
        let period = sim.model().period();
        let mut largest: f64 = 0.0;
        for k in 0..RATE_SAMPLES {
            let t_s = (k as f64 + 0.5) * period / RATE_SAMPLES as f64;
            let jac = jacobian_central(&sim, t_s);
            // The exact blocks against the differences.
            let (a, b) = sim.rhs_jacobian_blocks(t_s).unwrap();
            for i in 0..3 {
                for j in 0..3 {
                    let scale = 1.0 + jac.fixed_view::<3, 6>(3, 0).abs().max();
                    assert!((a[(i, j)] - jac[(i + 3, j)]).abs() < 1e-6 * scale);
                    assert!((b[(i, j)] - jac[(i + 3, j + 3)]).abs() < 1e-6 * scale);
                }
            }
            let here = largest_modulus(&jac);
            let bound = pelvic_core::sim::rate_bound_per_s(&a, &b);
            assert!(
                bound >= here * (1.0 - 1e-6),
                "bound {bound} below |λ| {here}"
            );
            largest = largest.max(here);
        }
        let bound = sim.fastest_rate_bound_per_s().unwrap();
        assert!(bound >= largest * (1.0 - 1e-6), "{bound} < {largest}");
        // Not vacuous: within a small factor of the largest |λ|.
        assert!(bound <= 2.0 * largest, "{bound} against {largest}");
        // With the gait table: at the start of the step there, nearly the same.
        let on_table = Simulator::new(tabulated.clone(), &design, ability, 0.0)
            .unwrap()
            .fastest_rate_bound_per_s()
            .unwrap();
        assert!(
            (on_table / bound - 1.0).abs() < 0.1,
            "{on_table} against {bound}"
        );
    }
}

#[test]
fn each_candidate_runs_at_the_step_that_resolves_it() {
    // A search step of 30 ms: Table 2's device (|λ|_bound ≈ 9 /s) is resolved there, the far
    // dampers (≈ 85 /s) are not.
    let h_s = 0.03;
    let (fine, coarse) = contexts(h_s);
    let spec = ObjectiveSpec::of(ObjectiveKind::Stable);
    let pins = BTreeMap::new();
    for (design, expect_search_step) in [
        (Design::table2(), true),
        // Dampers of 200 N·s/m attached 1 m out: a fast mode.
        (far_dampers(), false),
    ] {
        let bound = Simulator::new(fine.clone(), &design, 0.3, 0.0)
            .unwrap()
            .fastest_rate_bound_per_s()
            .unwrap();
        assert_eq!(
            h_s * bound <= SEARCH_MAX_H_RATE,
            expect_search_step,
            "h·|λ|_bound = {}",
            h_s * bound
        );
        let at_case =
            DesignProblem::with_dampers(fine.clone(), 0.3, spec, &design, &pins, true).unwrap();
        let at_search =
            DesignProblem::with_dampers(coarse.clone(), 0.3, spec, &design, &pins, true).unwrap();
        let mixed = at_case.clone().with_search_step(coarse.clone());
        let x = at_case.free_start();
        let (e_case, e_search, e_mixed) = (
            at_case.evaluate(&x),
            at_search.evaluate(&x),
            mixed.evaluate(&x),
        );
        assert!(e_case.search_level.is_none() && e_search.search_level.is_none());
        assert_eq!(e_mixed.search_level.is_some(), expect_search_step);
        let same = if expect_search_step {
            &e_search
        } else {
            &e_case
        };
        assert_eq!(e_mixed.objective.to_bits(), same.objective.to_bits());
        // Without the problem's search step: the case's, bit for bit.
        assert_eq!(
            mixed.at_case_step().evaluate(&x).objective.to_bits(),
            e_case.objective.to_bits()
        );
    }
}

#[test]
fn a_ladder_runs_each_candidate_at_the_largest_step_that_resolves_it() {
    // The ladder's steps in closed form: the search step, then the multiples of the case's.
    assert_eq!(job::search_ladder_s(0.0144, 0.0072), vec![0.0144]);
    let three = job::search_ladder_s(3.0 * 0.0072, 0.0072);
    assert_eq!(three.len(), 2);
    assert_eq!(three[1], 2.0 * 0.0072);
    // 50 ms: 33.3 ms holds 4 case steps (28.8 ms), 19.2 ms holds 2 (14.4 ms), 9.6 ms 1.
    assert_eq!(
        job::search_ladder_s(0.05, 0.0072),
        vec![0.05, 4.0 * 0.0072, 2.0 * 0.0072]
    );
    assert_eq!(job::search_ladder_s(0.0072, 0.0072), vec![0.0072]);
    // The extreme admissible pair (0.1 s over 1 µs): a few dozen steps, each at least 1.5×
    // the next, down to 2 µs; never one per multiple.
    let long = job::search_ladder_s(0.1, 1e-6);
    assert!(long.len() <= 30, "{}", long.len());
    assert!(long.windows(2).all(|w| w[0] >= 1.5 * w[1] * (1.0 - 1e-9)));
    assert!(*long.last().unwrap() >= 2e-6 * (1.0 - 1e-9));
    // Steps of 30 and 20 ms: Table 2's device (|λ|_bound ≈ 9 /s) runs at 30 ms; the far
    // dampers (≈ 85 /s: h·|λ|_bound ≈ 2.6 at 30 ms, 1.7 at 20 ms) at 20 ms.
    let (fine, top) = contexts(0.03);
    let (_, middle) = contexts(0.02);
    let spec = ObjectiveSpec::of(ObjectiveKind::Stable);
    let pins = BTreeMap::new();
    for (design, level, ctx) in [
        (Design::table2(), 0, top.clone()),
        (far_dampers(), 1, middle.clone()),
    ] {
        let at_case =
            DesignProblem::with_dampers(fine.clone(), 0.3, spec, &design, &pins, true).unwrap();
        let alone = DesignProblem::with_dampers(ctx, 0.3, spec, &design, &pins, true).unwrap();
        let ladder = at_case
            .clone()
            .with_search_steps(vec![top.clone(), middle.clone()]);
        let x = at_case.free_start();
        let e = ladder.evaluate(&x);
        assert_eq!(e.search_level, Some(level));
        assert_eq!(
            e.objective.to_bits(),
            alone.evaluate(&x).objective.to_bits()
        );
    }
}

/// A short job from Table 2 (paper objective, 30 % ability) at the search step.
fn paper_job() -> OptimizeJob {
    let mut job = OptimizeJob {
        name: "search-step".into(),
        ability: 0.3,
        stability_cycles: 1,
        search_step_s: Some(SEARCH_STEP_S),
        ..OptimizeJob::default()
    };
    job.cmaes.max_evals = 160;
    job.cmaes.population_size = Some(16);
    job.cmaes.seed = 3;
    job
}

fn run(job: &OptimizeJob, threads: usize) -> OptimizeResult {
    threads::on_threads(threads, || {
        job::run(job, &mut |_| {}, &AtomicBool::new(false)).unwrap()
    })
}

#[test]
fn a_job_searches_at_the_search_step_and_reports_the_case_step() {
    let job = paper_job();
    let r = run(&job, 2);
    let search = r.search.clone().expect("a search step was set");
    assert_eq!(search.step_s, SEARCH_STEP_S);
    assert!(search.share_at_search_step > 0.5, "{search:?}");
    let shares: f64 = search.steps.iter().map(|l| l.share).sum();
    assert_eq!(search.steps.len(), 1);
    assert!((shares - search.share_at_search_step).abs() < 1e-12);
    assert!(search.rescored >= 1 && search.rescored <= job::RESCORED_IMPROVEMENTS);
    // The reported objective is the design's at the case's step, scored afresh.
    let at_case = DesignProblem::new(
        job.case.context(true).unwrap(),
        job.ability,
        job.objective,
        &r.design,
        &BTreeMap::new(),
    )
    .unwrap();
    let again = at_case.evaluate(&at_case.free_start()).objective;
    assert_eq!(r.objective.to_bits(), again.to_bits());
    assert_eq!(r.one_cycle.objective.to_bits(), again.to_bits());
    // The search saw nearly the same number (RK4's error at twice the step).
    if search.rescored_rank == 0 {
        assert!(
            (search.objective / r.objective - 1.0).abs() < 1e-2,
            "{} against {}",
            search.objective,
            r.objective
        );
    }
    // The start, scored at the case's step too.
    let start = DesignProblem::new(
        job.case.context(true).unwrap(),
        job.ability,
        job.objective,
        &Design::table2(),
        &BTreeMap::new(),
    )
    .unwrap();
    assert_eq!(
        r.start_objective.to_bits(),
        start.evaluate(&start.free_start()).objective.to_bits()
    );
    // The same on one thread, bit for bit.
    let one = run(&job, 1);
    assert_eq!(one.objective.to_bits(), r.objective.to_bits());
    assert_eq!(one.design.to_vec(), r.design.to_vec());
    assert_eq!(one.search, r.search);
    // Without the search step the job has no `search` and is written without the key.
    let plain = OptimizeJob {
        search_step_s: None,
        ..job.clone()
    };
    assert!(!serde_json::to_string(&plain)
        .unwrap()
        .contains("search_step_s"));
    let text = serde_json::to_string(&job).unwrap();
    assert!(text.contains("\"search_step_s\":0.0144"), "{text}");
    assert_eq!(OptimizeJob::from_json(&text).unwrap(), job);
}

#[test]
fn a_search_step_that_makes_no_sense_is_refused() {
    let job = paper_job();
    for (h, words) in [
        (1e-9, "search_step"),
        (0.5, "search_step"),
        (0.001, "smaller than the case's max_step"),
        (f64::NAN, "search_step"),
    ] {
        let bad = OptimizeJob {
            search_step_s: Some(h),
            ..job.clone()
        };
        let e = bad.validate().unwrap_err().to_string();
        assert!(e.contains(words), "{h}: {e}");
    }
    let robust = OptimizeJob {
        objective: ObjectiveSpec {
            robust: Some(pelvic_core::optimize::robust::RobustSpec {
                subjects: pelvic_core::subjects::SubjectSet::Fukuchi,
            }),
            ..ObjectiveSpec::of(ObjectiveKind::Stable)
        },
        ..job.clone()
    };
    let e = robust.validate().unwrap_err().to_string();
    assert!(
        e.contains("`search_step_s`") && e.contains("`robust`"),
        "{e}"
    );
    // The objective's options are checked in `validate` too, not only in job files.
    let warm_paper = OptimizeJob {
        search_step_s: None,
        objective: ObjectiveSpec {
            warm_start: true,
            ..ObjectiveSpec::default()
        },
        ..job
    };
    let e = warm_paper.validate().unwrap_err().to_string();
    assert!(e.contains("`warm_start`"), "{e}");
}
