//! MODEL.md §9.2, multiple shooting: it finds the strongly unstable gait single shooting misses,
//! checked by an independent cycle of the simulator and the central-difference monodromy; where
//! both methods converge their multipliers agree; where neither does, the error gives the
//! smallest defect of each start.

use nalgebra::{Complex, Vector3};
use pelvic_core::analysis::multiple_shooting::{self, MultipleShootingError};
use pelvic_core::analysis::periodic::{self, OrbitError, PeriodicGait};
use pelvic_core::model::device::Design;
use pelvic_core::sim::{SimContext, Simulator};
use std::sync::Arc;

fn study(name: &str) -> Design {
    let path = format!(
        "{}/tests/data/study-b5a582c/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Design::load(&path).unwrap()
}

/// |P(x*) − x*| by one uninterrupted cycle of a fresh simulator (rad, rad/s).
fn cycle_residual(ctx: &Arc<SimContext>, d: &Design, ability: f64, x: &[f64; 6]) -> f64 {
    let mut sim = Simulator::new(ctx.clone(), d, ability, 0.0).unwrap();
    sim.set_state(
        Vector3::new(x[0], x[1], x[2]),
        Vector3::new(x[3], x[4], x[5]),
    );
    sim.advance_to(ctx.model.period()).unwrap();
    sim.state6()
        .iter()
        .zip(x)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The largest distance from a multiplier of `a` to the nearest of `b`.
fn multiplier_distance(a: &PeriodicGait, b: &PeriodicGait) -> f64 {
    a.multipliers
        .iter()
        .map(|l| {
            b.multipliers
                .iter()
                .map(|m| (Complex::new(l[0], l[1]) - Complex::new(m[0], m[1])).norm())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

#[test]
fn multiple_shooting_finds_the_unstable_gait_of_a_paper_optimum_single_shooting_misses() {
    let ctx = SimContext::default_context();
    let (d, ability) = (study("ability60_free"), 0.6);
    let single = periodic::find_single(&ctx, &d, ability).unwrap_err();
    assert!(matches!(single, OrbitError::NotFound { .. }), "{single}");
    let g = periodic::find(&ctx, &d, ability).unwrap();
    assert_eq!(g.shooting_nodes, multiple_shooting::DEFAULT_NODES);
    // A fixed point of the cycle map, by an independent cycle.
    let again = cycle_residual(&ctx, &d, ability, &g.state);
    assert!(again <= periodic::RESIDUAL_TOL, "|P(x*) − x*| = {again:e}");
    assert!(g.residual <= periodic::RESIDUAL_TOL);
    let limit = ctx.config.divergence_limit_rad;
    assert!(g.state[..3].iter().all(|q| q.abs() < limit));
    // Strongly unstable, and the product of segment Jacobians is the cycle's monodromy.
    assert!(g.spectral_radius > 2.0, "ρ = {}", g.spectral_radius);
    let central = periodic::monodromy_central(&ctx, &d, ability, &g.state).unwrap();
    let scale = central.amax();
    let worst = (0..36)
        .map(|n| (g.monodromy[n / 6][n % 6] - central[(n / 6, n % 6)]).abs())
        .fold(0.0, f64::max);
    let (_, rho_c, det_c) = periodic::multipliers_of(&central);
    eprintln!(
        "ability60_free: ρ = {:.6} (central {rho_c:.6}), det DP = {:.6} (central {det_c:.6}), \
         max |DP − DP_central| = {worst:.2e} of {scale:.2e}, {} cycle maps, |x* − x_d| = {:.3}",
        g.spectral_radius, g.det_dp, g.cycle_maps, g.offset_from_reference
    );
    assert!(worst <= 1e-5 * scale, "{worst:e} of {scale:e}");
    assert!((g.spectral_radius - rho_c).abs() <= 1e-5 * rho_c);
}

#[test]
fn multipliers_agree_with_single_shooting_where_both_converge() {
    let ctx = SimContext::default_context();
    // Relative tolerance on the multipliers: 1e-6 for the mild designs; at ρ ≈ 92 the forward
    // differences themselves (step 1e-7 against a curvature amplified by ρ) leave about 1e-5.
    for (name, d, ability, rel) in [
        ("table 2", Design::table2(), 0.0, 1e-6),
        (
            "ability30_free_stable_dampers",
            study("ability30_free_stable_dampers"),
            0.3,
            1e-6,
        ),
        ("ability90_free", study("ability90_free"), 0.9, 3e-5),
    ] {
        let single = periodic::find_single(&ctx, &d, ability).unwrap();
        let multiple = multiple_shooting::find(&ctx, &d, ability, 4, &[]).unwrap();
        let dx = single
            .state
            .iter()
            .zip(&multiple.state)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let dl = multiplier_distance(&single, &multiple);
        eprintln!(
            "{name}: ρ {:.8} / {:.8}, max |Δλ| = {dl:.2e}, max |Δx*| = {dx:.2e}, cycle maps {} / {}",
            single.spectral_radius, multiple.spectral_radius, single.cycle_maps, multiple.cycle_maps
        );
        assert!(dx <= 1e-8, "{name}: the two x* differ by {dx:e}");
        assert!(
            dl <= rel * single.spectral_radius.max(1.0),
            "{name}: the multipliers differ by {dl:e}"
        );
        assert!(multiple.residual <= periodic::RESIDUAL_TOL);
    }
}

#[test]
fn no_gait_gives_the_smallest_defect_of_each_start_in_words() {
    let ctx = SimContext::default_context();
    let (d, ability) = (study("ability30_free"), 0.3);
    let e = periodic::find(&ctx, &d, ability).unwrap_err();
    let text = e.to_string();
    eprintln!("{text}");
    assert!(text.starts_with("no periodic gait found: "), "{text}");
    let OrbitError::NotFound { evidence, .. } = &e else {
        panic!("{e:?}");
    };
    // The reference nodes, the trajectories through the reference start and through single
    // shooting's best state: three starts, each with its defect.
    assert_eq!(evidence.len(), 3, "{evidence:?}");
    for ev in evidence {
        assert!(
            ev.smallest_defect.is_finite() && ev.smallest_defect > periodic::RESIDUAL_TOL,
            "{ev:?}"
        );
        assert!(
            text.contains(&format!("{:.3e}", ev.smallest_defect)),
            "{text}"
        );
    }
    assert!(text.contains("from the reference at 4 nodes"), "{text}");
    // Multiple shooting alone says the same, with no number standing for a radius.
    let m = multiple_shooting::find(&ctx, &d, ability, 4, &[]).unwrap_err();
    assert!(matches!(m, MultipleShootingError::NotFound { .. }), "{m}");
    assert!(m.to_string().starts_with("no periodic gait found"), "{m}");
}

#[test]
fn segments_compose_to_the_cycle_map() {
    // The nodes lie on the step grid: the segments' composition is the uninterrupted cycle.
    let ctx = SimContext::default_context();
    let d = Design::table2();
    let segs = multiple_shooting::Segments::new(&ctx, &d, 0.0, 4).unwrap();
    let map = periodic::CycleMap::new(&ctx, &d, 0.0).unwrap();
    let times = segs.node_times_s();
    let period = ctx.model.period();
    assert_eq!(times.len(), 4);
    assert!(
        (times[2] - 0.5 * period).abs() < 1e-12,
        "a node at the stance switch"
    );
    let x0 = map.reference();
    let mut x = x0;
    for k in 0..4 {
        x = segs.apply(k, &x).unwrap();
    }
    let px = map.apply(&x0).unwrap();
    assert!((x - px).norm() <= 1e-12, "{:e}", (x - px).norm());
}

#[test]
fn a_failing_first_cycle_still_tries_multiple_shooting_and_says_what_it_reached() {
    // No device, no ability: the cycle from the reference diverges; the short segments of
    // multiple shooting are tried from the reference nodes and from the trajectory.
    let ctx = SimContext::default_context();
    let e = periodic::find(&ctx, &Design::none(), 0.0).unwrap_err();
    let OrbitError::StartFails { evidence, .. } = &e else {
        panic!("{e:?}");
    };
    assert_eq!(evidence.len(), 2, "{evidence:?}");
    let text = e.to_string();
    assert!(text.starts_with("no periodic gait found: "), "{text}");
    assert!(
        text.contains("multiple shooting: from the reference at 4 nodes"),
        "{text}"
    );
    assert!(!text.contains("NaN"), "{text}");
    eprintln!("{text}");
}
