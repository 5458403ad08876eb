//! docs/MODEL.md §9.2: the cycle map's exact derivative (one cycle in dual numbers) against an
//! independent Jacobian, central differences of the plain cycle map, on the Table 2 design and
//! on an undamped and a damped stable optimum of the study snapshot (docs/study).

use nalgebra::Vector6;
use pelvic_core::analysis::periodic::{self, CycleMap};
use pelvic_core::model::Design;
use pelvic_core::sim::SimContext;

fn study(name: &str) -> Design {
    let path = format!(
        "{}/../../docs/study/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Design::load(&path).unwrap()
}

/// max |A − B| / max |B|.
fn relative(a: &nalgebra::Matrix6<f64>, b: &nalgebra::Matrix6<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

#[test]
fn the_tangent_monodromy_agrees_with_central_differences() {
    let ctx = SimContext::default_context();
    let cases = [
        ("table2", Design::table2(), 0.0),
        ("ability30_free_stable", study("ability30_free_stable"), 0.3),
        (
            "ability60_free_stable_dampers",
            study("ability60_free_stable_dampers"),
            0.6,
        ),
    ];
    for (name, d, ability) in cases {
        let map = CycleMap::new(&ctx, &d, ability).unwrap();
        // At the reference start and, where there is one, on the periodic gait.
        let mut points = vec![("reference", map.reference())];
        if let Ok(g) = periodic::find_single(&ctx, &d, ability) {
            points.push(("x*", Vector6::from_row_slice(&g.state)));
        }
        for (at, x) in points {
            let (px, dp) = map.apply_with_tangent(&x).unwrap();
            // The tangent run's values are the plain run's, bit for bit.
            assert_eq!(px, map.apply(&x).unwrap(), "{name} at {at}");
            let central = periodic::monodromy_central(&ctx, &d, ability, &x.into()).unwrap();
            let rel = relative(&dp, &central);
            eprintln!("{name} at {at}: max |DP_tangent − DP_central| / max |DP| = {rel:.2e}");
            assert!(rel <= 1e-6, "{name} at {at}: {rel:e}");
            assert_eq!(
                dp,
                periodic::monodromy_tangent(&ctx, &d, ability, &x.into()).unwrap()
            );
        }
    }
}

#[test]
fn the_exact_newton_finds_the_gait_the_differences_confirm() {
    // The gait single shooting finds (exact Jacobians) is a fixed point of the plain map, and
    // its monodromy matrix is the central-difference one there.
    let ctx = SimContext::default_context();
    let d = study("ability30_free_stable_dampers");
    let g = periodic::find_single(&ctx, &d, 0.3).unwrap();
    let x = Vector6::from_row_slice(&g.state);
    let map = CycleMap::new(&ctx, &d, 0.3).unwrap();
    assert!((map.apply(&x).unwrap() - x).norm() <= periodic::RESIDUAL_TOL);
    let central = map.jacobian_central(&x).unwrap();
    let dp = nalgebra::Matrix6::from_fn(|i, j| g.monodromy[i][j]);
    assert!(
        relative(&dp, &central) <= 1e-6,
        "{:e}",
        relative(&dp, &central)
    );
    // A warm start on the gait itself needs one tangent cycle beyond the reference's.
    let warm = periodic::SearchStart {
        reference_image: None,
        warm: Some(g.state),
        shortcut: None,
    };
    let again = periodic::find_from(&map, &warm).unwrap();
    assert_eq!(again.state, g.state);
}

#[test]
fn a_jacobian_taken_near_the_gait_moves_the_radius_by_less_than_the_shortcuts_margin() {
    // The stable objective's shortcut (periodic::TierShortcut::objective) takes an exact
    // Jacobian up to far_distance from x* as DP(x*) when its radius lies rho_margin from ρ_max.
    // Measured here: the radius at x* + δ, |δ| = far_distance along each axis (both signs),
    // against the radius at x*, on an undamped and two damped optima: the change stays below
    // a fifth of the margin, so a far Jacobian never puts a design in the wrong tier.
    let ctx = SimContext::default_context();
    let shortcut = periodic::TierShortcut::objective(0.8);
    let cases = [
        ("ability30_free_stable", 0.3),
        ("ability60_free_stable_dampers", 0.6),
        ("ability90_free_stable_dampers", 0.9),
    ];
    for (name, ability) in cases {
        let d = study(name);
        let g = periodic::find_single(&ctx, &d, ability).unwrap();
        let map = CycleMap::new(&ctx, &d, ability).unwrap();
        let x = Vector6::from_row_slice(&g.state);
        let mut worst: f64 = 0.0;
        for j in 0..6 {
            for sign in [-1.0, 1.0] {
                let mut xd = x;
                xd[j] += sign * shortcut.far_distance;
                let (_, dp) = map.apply_with_tangent(&xd).unwrap();
                let rho = periodic::multipliers_of(&dp).1;
                worst = worst.max((rho - g.spectral_radius).abs());
            }
        }
        eprintln!(
            "{name}: ρ* = {:.4}, largest |ρ(x* + δ) − ρ*| at |δ| = {:e}: {worst:.2e}",
            g.spectral_radius, shortcut.far_distance
        );
        assert!(worst <= 0.2 * shortcut.rho_margin, "{name}: {worst:e}");
    }
}

#[test]
fn the_objectives_shortcut_search_finds_the_same_gait_in_the_same_tier_for_less() {
    // The stable objective's search (periodic::TierShortcut::objective) against the whole
    // search the analyses run: the same fixed point, ρ on the same side of ρ_max and within
    // 0.01, at no more cycles' worth of work.
    let ctx = SimContext::default_context();
    let rho_max = 0.8;
    let cases = [
        ("ability30_free_stable", 0.3),
        ("ability60_support30_stable", 0.6),
        ("ability0_free_stable_dampers", 0.0),
        ("ability60_free_stable_dampers", 0.6),
        ("ability90_free_stable_dampers", 0.9),
    ];
    for (name, ability) in cases {
        let d = study(name);
        let full_map = CycleMap::new(&ctx, &d, ability).unwrap();
        let full = periodic::find_with(&full_map).unwrap();
        let map = CycleMap::new(&ctx, &d, ability).unwrap();
        let start = periodic::SearchStart {
            shortcut: Some(periodic::TierShortcut::objective(rho_max)),
            ..Default::default()
        };
        let short = periodic::find_from(&map, &start).unwrap();
        let dx =
            (Vector6::from_row_slice(&short.state) - Vector6::from_row_slice(&full.state)).norm();
        eprintln!(
            "{name}: |Δx*| = {dx:.1e}, ρ {:.4} / {:.4}, cycles' worth {} / {}",
            short.spectral_radius,
            full.spectral_radius,
            map.cost_cycles(),
            full_map.cost_cycles()
        );
        assert!(dx <= 1e-8, "{name}: {dx:e}");
        assert_eq!(
            short.stable_within(rho_max),
            full.stable_within(rho_max),
            "{name}"
        );
        assert!(
            (short.spectral_radius - full.spectral_radius).abs() <= 0.01,
            "{name}"
        );
        assert!(map.cost_cycles() <= full_map.cost_cycles(), "{name}");
    }
}
