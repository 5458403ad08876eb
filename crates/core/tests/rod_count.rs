//! Designs of n rods (issue 22, item 4): n = 1 and n = 8 through the simulator, the optimizer
//! (the stable objective with dampers, a tiny budget), the fabrication table and the Table 3
//! tolerances, checked against the 6-rod device with inactive rods (an inactive rod has no
//! spring, no damper and no mass, so it cannot change the motion).

use bipop_cmaes::rng::SplitMix64;
use pelvic_core::analysis::tolerance::{random_changes, TABLE3_TOLERANCE};
use pelvic_core::model::device::{Rod, MAX_RODS};
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, OptimizeJob};
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveKind, ObjectiveSpec};
use pelvic_core::quantity::{DesignValue, RodValue};
use pelvic_core::sim::{Outputs, SimContext, Simulator};
use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;

/// Every recorded output of two cycles of `d` at ability 0 (Table 2's), up to a divergence
/// (a design of fewer rods may not last two cycles: the runs compared then diverge alike).
fn two_cycles(d: &Design) -> Vec<Outputs> {
    let ctx = SimContext::default_context();
    let mut sim = Simulator::new(ctx, d, 0.0, 0.0).unwrap();
    let mut rows = Vec::new();
    sim.run_cycles(2, Some(&mut rows));
    assert!(rows.len() > 50, "{} rows", rows.len());
    rows
}

/// The largest difference of the angles, rates and objective between two runs (rad, rad/s,
/// relative for the objective); the runs must have the same time grid.
fn largest_difference(a: &[Outputs], b: &[Outputs]) -> f64 {
    assert_eq!(a.len(), b.len(), "the same steps");
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            assert_eq!(x.t, y.t);
            let dq = (x.q - y.q).amax().max((x.qd - y.qd).amax());
            let dj = (x.objective - y.objective).abs() / x.objective.abs().max(1.0);
            dq.max(dj)
        })
        .fold(0.0, f64::max)
}

#[test]
fn eight_rods_whose_extra_two_are_inactive_move_as_the_six() {
    let six = Design::table2();
    let eight = six.with_rod_count(8);
    assert_eq!(eight.rods.len(), 8);
    assert_eq!(eight.rods[6], Rod::inactive());
    assert_eq!(eight.rods[..6], six.rods[..]);
    let (a, b) = (two_cycles(&six), two_cycles(&eight));
    assert!(
        largest_difference(&a, &b) <= 1e-12,
        "{}",
        largest_difference(&a, &b)
    );
    // The extra springs are reported, with no force.
    assert_eq!(b[10].springs.len(), 8);
    assert_eq!(b[10].springs[7].tension_n, 0.0);
    // An active eighth rod does change the motion (the comparison can fail).
    let mut active = eight.clone();
    active.rods[7] = six.rods[0];
    let c = two_cycles(&active);
    assert!(
        largest_difference(&a, &c) > 1e-4,
        "{}",
        largest_difference(&a, &c)
    );
}

#[test]
fn one_rod_moves_as_six_with_rods_2_to_6_inactive() {
    let six = Design::table2();
    let one = six.with_rod_count(1);
    assert_eq!(one.rods, vec![six.rods[0]]);
    let mut padded = six.clone();
    for r in &mut padded.rods[1..] {
        *r = Rod::inactive();
    }
    let (a, b) = (two_cycles(&one), two_cycles(&padded));
    assert!(
        largest_difference(&a, &b) <= 1e-12,
        "{}",
        largest_difference(&a, &b)
    );
    assert_eq!(a[10].springs.len(), 1);
    // … and not as the full device.
    let full = two_cycles(&six);
    assert!(largest_difference(&a, &full) > 1e-4);
}

#[test]
fn tolerances_and_the_search_box_are_per_rod_for_any_count() {
    let bw = 686.7;
    for n in [1, 8, MAX_RODS] {
        let (lo, hi) = Design::bounds(n, bw);
        assert_eq!(lo.len(), Design::len_for(n));
        // Rod n's box is rod 1's (Table 1), f_g's ends at the body weight.
        for v in RodValue::ALL {
            let first = DesignValue::Rod(0, v).index(n);
            let last = DesignValue::Rod(n - 1, v).index(n);
            assert_eq!((lo[first], hi[first]), (lo[last], hi[last]));
        }
        assert_eq!(hi[DesignValue::SupportForce.index(n)], bw);
        // One Table 3 draw per paper value of each rod, plus f_g; none for the dampers.
        let changes = random_changes(&mut SplitMix64::new(7), n);
        assert_eq!(changes.len(), 9 * n + 1);
        for &(i, f) in &changes {
            let tol = match DesignValue::at(i, n).unwrap() {
                DesignValue::Rod(_, RodValue::C) => panic!("no tolerance for a damper"),
                DesignValue::Rod(_, rv) => TABLE3_TOLERANCE[rv.index()],
                DesignValue::SupportForce => 0.01,
            };
            assert!(f.abs() <= tol, "{i}: {f} > {tol}");
        }
    }
}

/// A stable-objective job with dampers of `n` rods from Table 2, `evals` evaluations.
fn stable_job(n: usize, evals: u64) -> OptimizeJob {
    let mut job = OptimizeJob::from_json(&format!(
        r#"{{"name": "r{n}", "ability": 0.6, "objective": {{"kind": "stable"}}, "dampers": true,
             "rods": {n}, "stability_cycles": 3, "cmaes": {{"max_evals": {evals}, "seed": 5}}}}"#
    ))
    .unwrap();
    job.pins = BTreeMap::new();
    job
}

#[test]
fn the_stable_objective_with_dampers_optimizes_one_and_eight_rods() {
    let stop = AtomicBool::new(false);
    let ctx = SimContext::default_context();
    let bw = ctx.model.body_weight_n();
    for n in [1, 8] {
        let job = stable_job(n, 40);
        job.check().unwrap();
        assert_eq!(job.start_design().unwrap().rods.len(), n);
        let r = job::run(&job, &mut |_| {}, &stop).unwrap();
        assert_eq!(r.design.rods.len(), n, "the optimum has {n} rods");
        assert!(r.evaluations <= 40 && r.evaluations > 0);
        // Inside Table 1's box, every rod.
        let (lo, hi) = Design::bounds(n, bw);
        for (i, x) in r.design.to_vec().into_iter().enumerate() {
            assert!(lo[i] <= x && x <= hi[i], "{n} rods, value {i}: {x}");
        }
        r.design.validate(bw).unwrap();
        // The springs and dampers of the fabrication table: one per rod with k > 0 / c > 0.
        let springs = r.design.rods.iter().filter(|d| d.k_n_per_m > 0.0).count();
        assert_eq!(r.springs.len(), springs);
        let dampers = r.design.rods.iter().filter(|d| d.c_n_s_per_m > 0.0).count();
        assert_eq!(r.dampers.len(), dampers);
        // The reported objective is the stable objective of the reported design, evaluated
        // anew by a problem of its own.
        let p = DesignProblem::with_dampers(
            ctx.clone(),
            0.6,
            ObjectiveSpec::of(ObjectiveKind::Stable),
            &r.design,
            &BTreeMap::new(),
            true,
        )
        .unwrap();
        assert_eq!(p.rods, n);
        assert_eq!(p.free.len(), 10 * n + 1);
        let e = p.evaluate(&p.free_start());
        assert!(
            (e.objective - r.objective).abs() <= 1e-9 * r.objective.abs(),
            "{n} rods: {} vs {}",
            e.objective,
            r.objective
        );
        // The job round-trips with its rod count; a rod beyond it cannot be pinned.
        let text = serde_json::to_string(&r.job).unwrap();
        assert!(text.contains(&format!("\"rods\":{n}")), "{text}");
        let mut bad = job.clone();
        bad.pins.insert(format!("rod{}.k", n + 1), 10.0);
        let e = bad.check().unwrap_err().to_string();
        assert!(e.contains(&format!("rod{}.k", n + 1)), "{e}");
    }
}

#[test]
fn a_job_without_rods_is_written_as_before_and_bad_counts_are_refused() {
    let job = OptimizeJob::default();
    assert!(!serde_json::to_string(&job).unwrap().contains("rods"));
    assert_eq!(job.start_design().unwrap().rods.len(), 6);
    for n in [0, MAX_RODS + 1] {
        let bad = OptimizeJob {
            rods: Some(n),
            ..OptimizeJob::default()
        };
        let e = bad.validate().unwrap_err().to_string();
        assert!(e.contains("rods"), "{e}");
    }
    // A count of 6 from the 6-rod preset is the preset itself.
    let six = OptimizeJob {
        rods: Some(6),
        ..OptimizeJob::default()
    };
    assert_eq!(six.start_design().unwrap(), Design::table2());
}
