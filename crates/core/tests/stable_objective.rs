//! docs/MODEL.md §9.3: the stable-design objective ranks by tier (stable with margin < unstable <
//! no periodic gait < diverged < refused), and its job-file spelling.

use pelvic_core::analysis::periodic;
use pelvic_core::model::Design;
use pelvic_core::optimize::job::OptimizeJob;
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveKind, ObjectiveSpec, StableTier};
use pelvic_core::sim::{SimContext, Simulator};
use std::collections::BTreeMap;

fn design(name: &str) -> Design {
    let path = format!(
        "{}/../../data/designs/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Design::load(&path).unwrap()
}

/// The paper's f over one cycle started on the periodic gait of `d`.
fn tracking_on_the_gait(ctx: &std::sync::Arc<SimContext>, d: &Design, ability: f64) -> f64 {
    let g = periodic::find(ctx, d, ability).unwrap();
    let mut sim = Simulator::new(ctx.clone(), d, ability, 0.0).unwrap();
    let x = g.state;
    sim.set_state([x[0], x[1], x[2]].into(), [x[3], x[4], x[5]].into());
    sim.run_cycles(1, None).objective
}

#[test]
fn a_stable_design_ranks_above_an_unstable_one_with_better_tracking() {
    let ctx = SimContext::default_context();
    let ability = 0.6;
    // The study's 60 % periodic-objective optimum: ρ ≈ 1.27 as it is, ≈ 0.60 with 10 N·s/m on
    // every rod, which costs it tracking on its gait (f ≈ 1.2e2 against ≈ 1.2e5).
    let unstable = design("ability60_free_periodic");
    let mut stable = unstable.clone();
    for r in &mut stable.rods {
        r.c_n_s_per_m = 10.0;
    }
    // The premise: the unstable design tracks better on its periodic gait.
    let (f_u, f_s) = (
        tracking_on_the_gait(&ctx, &unstable, ability),
        tracking_on_the_gait(&ctx, &stable, ability),
    );
    assert!(
        f_u < f_s,
        "premise: tracking {f_u:e} (unstable) vs {f_s:e} (stable)"
    );
    let p = DesignProblem::with_dampers(
        ctx.clone(),
        ability,
        ObjectiveSpec::of(ObjectiveKind::Stable),
        &stable,
        &BTreeMap::new(),
        true,
    )
    .unwrap();
    let free = |d: &Design| -> Vec<f64> {
        let v = d.to_vec();
        p.free.iter().map(|&i| v[i]).collect()
    };
    let es = p.evaluate(&free(&stable));
    let eu = p.evaluate(&free(&unstable));
    assert!(
        matches!(es.tier, Some(StableTier::Stable { .. })),
        "{:?}",
        es.tier
    );
    assert!(
        matches!(eu.tier, Some(StableTier::Unstable { .. })),
        "{:?}",
        eu.tier
    );
    assert!(es.objective < eu.objective);
    // The stable tier's cost is its tracking on the gait; the unstable one's, ρ's.
    assert!((es.objective - f_s).abs() <= 1e-9 * f_s);
    let j_cap = ctx.j_cap;
    let rho = eu.gait.as_ref().unwrap().spectral_radius;
    assert!((eu.objective - j_cap * (2.0 - 0.8 / rho)).abs() <= 1e-9 * j_cap);
    // With a looser margin the same two designs are both stable and rank by tracking.
    let loose = DesignProblem::with_dampers(
        ctx.clone(),
        ability,
        ObjectiveSpec {
            rho_max: 1.0,
            ..ObjectiveSpec::of(ObjectiveKind::Stable)
        },
        &stable,
        &BTreeMap::new(),
        true,
    )
    .unwrap();
    assert!(loose.evaluate(&free(&stable)).objective < j_cap);
    // A diverged run (no device, no ability) ranks below both, a refused one below that.
    let none = DesignProblem::new(
        ctx.clone(),
        0.0,
        ObjectiveSpec::of(ObjectiveKind::Stable),
        &Design::none(),
        &BTreeMap::new(),
    )
    .unwrap();
    let ed = none.evaluate(&none.free_start());
    assert!(
        matches!(ed.tier, Some(StableTier::Diverged { .. })),
        "{:?}",
        ed.tier
    );
    assert!(ed.objective >= 3.0 * j_cap && ed.objective <= 4.0 * j_cap);
    let mut inside = none.free_start();
    inside[1] = 0.05;
    inside[2] = 0.05;
    assert!(none.evaluate(&inside).objective >= 5.0 * j_cap);
}

#[test]
fn the_tiers_keep_their_order_and_a_slope_inside_each() {
    let (j, m, t) = (1.0, 0.8, 1.44);
    let stable = StableTier::Stable { tracking: 0.5 }.cost(j, m, t);
    let u1 = StableTier::Unstable { rho: 0.9 }.cost(j, m, t);
    let u2 = StableTier::Unstable { rho: 3.0 }.cost(j, m, t);
    let n1 = StableTier::NoOrbit {
        smallest_residual: 1e-3,
    }
    .cost(j, m, t);
    let n2 = StableTier::NoOrbit {
        smallest_residual: f64::INFINITY,
    }
    .cost(j, m, t);
    let d1 = StableTier::Diverged { t_fail_s: 1.0 }.cost(j, m, t);
    let d2 = StableTier::Diverged { t_fail_s: 0.1 }.cost(j, m, t);
    assert!(stable < u1 && u1 < u2 && u2 < n1 && n1 < n2 && n2 <= d1 && d1 < d2);
}

#[test]
fn the_job_file_spells_the_objective_kind() {
    let job =
        OptimizeJob::from_json(r#"{"objective": {"kind": "stable", "rho_max": 0.7}}"#).unwrap();
    assert_eq!(job.objective.kind, ObjectiveKind::Stable);
    assert_eq!(job.objective.rho_max, 0.7);
    // The old flag reads as the periodic kind.
    let job = OptimizeJob::from_json(r#"{"objective": {"cycles": 5, "periodic": true}}"#).unwrap();
    assert_eq!(job.objective.kind, ObjectiveKind::Periodic);
    assert_eq!(job.objective.cycles, 5);
    let e = OptimizeJob::from_json(r#"{"objective": {"kind": "stable", "periodic": true}}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("old spelling"), "{e}");
    let e = OptimizeJob::from_json(r#"{"objective": {"kind": "steady"}}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("steady"), "{e}");
    // A margin outside (0, 1] is refused by name.
    let job =
        OptimizeJob::from_json(r#"{"objective": {"kind": "stable", "rho_max": 1.5}}"#).unwrap();
    let e = job.validate().unwrap_err().to_string();
    assert!(e.contains("rho_max"), "{e}");
    // Written and read back, the same.
    let text = serde_json::to_string(&job).unwrap();
    assert_eq!(OptimizeJob::from_json(&text).unwrap(), job);
    // The warm start is the stable objective's, on the job's own case; absent from the file
    // unless asked for (the other jobs' files and hashes stay as they were).
    assert!(!text.contains("warm_start"), "{text}");
    let job =
        OptimizeJob::from_json(r#"{"objective": {"kind": "stable", "warm_start": true}}"#).unwrap();
    assert!(job.objective.warm_start);
    let text = serde_json::to_string(&job).unwrap();
    assert!(text.contains(r#""warm_start":true"#), "{text}");
    assert_eq!(OptimizeJob::from_json(&text).unwrap(), job);
    for (objective, words) in [
        (
            r#"{"kind": "paper", "warm_start": true}"#,
            "needs `kind: \"stable\"`",
        ),
        (
            r#"{"kind": "stable", "warm_start": true, "robust": {"subjects": "fukuchi"}}"#,
            "do not go together",
        ),
    ] {
        let e = OptimizeJob::from_json(&format!(r#"{{"objective": {objective}}}"#))
            .unwrap_err()
            .to_string();
        assert!(e.contains("warm_start") && e.contains(words), "{e}");
    }
}
