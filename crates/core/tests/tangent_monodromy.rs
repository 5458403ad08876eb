//! docs/MODEL.md §9.2: the cycle map's exact derivative (one cycle in dual numbers) against an
//! independent Jacobian, central differences of the plain cycle map, on the Table 2 design and
//! on an undamped and a damped stable optimum of the b5a582c study snapshot (tests/data/study-b5a582c); and the
//! searches that use it: the stable objective's shortcuts and the warm start from a
//! neighbouring design's gait, each against the whole search from the reference start.

use nalgebra::Vector6;
use pelvic_core::analysis::periodic::{self, CycleMap};
use pelvic_core::model::Design;
use pelvic_core::sim::SimContext;

fn study(name: &str) -> Design {
    let path = format!(
        "{}/tests/data/study-b5a582c/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Design::load(&path).unwrap()
}

/// max |A − B| / max |B|.
fn relative(a: &nalgebra::Matrix6<f64>, b: &nalgebra::Matrix6<f64>) -> f64 {
    (a - b).amax() / b.amax()
}

/// Single shooting on `d` at `ability` from `start`: the gait and the cycle map it ran on (its
/// cycle counts).
fn search(
    ctx: &std::sync::Arc<SimContext>,
    d: &Design,
    ability: f64,
    start: &periodic::SearchStart,
) -> (periodic::PeriodicGait, CycleMap) {
    let map = CycleMap::new(ctx, d, ability).unwrap();
    (periodic::find_from(&map, start).unwrap(), map)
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
    // A warm start on the gait itself is the gait, found by one tangent cycle there.
    let warm = periodic::SearchStart {
        reference_image: None,
        warm: Some(periodic::WarmStart {
            state: g.state,
            monodromy: None,
            monodromy_radius: None,
        }),
        shortcut: None,
    };
    let map = CycleMap::new(&ctx, &d, 0.3).unwrap();
    let again = periodic::find_from(&map, &warm).unwrap();
    assert_eq!(again.state, g.state);
    assert_eq!((map.count(), map.tangent_count()), (1, 1));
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
    // search the analyses run: the same fixed point (within what its residual tolerance
    // allows: |x − x*| ≲ |(I − DP)⁻¹|·|P(x) − x|), ρ on the same side of ρ_max and within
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
        let (full, full_map) = search(&ctx, &d, ability, &Default::default());
        let start = periodic::SearchStart {
            shortcut: Some(periodic::TierShortcut::objective(rho_max)),
            ..Default::default()
        };
        let (short, map) = search(&ctx, &d, ability, &start);
        let dx =
            (Vector6::from_row_slice(&short.state) - Vector6::from_row_slice(&full.state)).norm();
        eprintln!(
            "{name}: |Δx*| = {dx:.1e}, ρ {:.4} / {:.4}, cycles' worth {} / {}",
            short.spectral_radius,
            full.spectral_radius,
            map.cost_cycles(),
            full_map.cost_cycles()
        );
        let allowed = 1.1 * within_residual(&full, short.residual);
        assert!(short.residual <= periodic::TierShortcut::objective(rho_max).residual_tol);
        assert!(dx <= allowed.max(1e-8), "{name}: {dx:e} > {allowed:e}");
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

/// How far from the gait `g` a state with residual |P(x) − x| = `residual` lies at most, to
/// first order: |(I − DP)⁻¹|₂ · residual (rad, rad/s).
fn within_residual(g: &periodic::PeriodicGait, residual: f64) -> f64 {
    let dp = nalgebra::Matrix6::from_fn(|i, j| g.monodromy[i][j]);
    let s = (nalgebra::Matrix6::identity() - dp).singular_values();
    residual / s.min()
}

#[test]
fn the_objectives_warm_search_takes_its_one_tangent_on_the_first_step_when_clear_of_the_margin() {
    // The stable objective's warm search (TierShortcut::objective, as each generation's
    // candidates run it from the last best gait and its DP) on damped optima whose radius lies
    // clear of ρ_max: its first full Newton step runs with its tangent, so that from the gait
    // of a neighbour 1e-3 away (springs) it costs the warm start's cycle, that tangent and at
    // most one plain cycle: 1–2 plain + 1 tangent, 5–6 cycles' worth (with the tangent only
    // within the reuse distance, as the analyses take it, the 90 % optimum takes 3 plain
    // cycles; from a neighbour 1e-4 away the first step is that short already). The gait is
    // the whole search's within its residual tolerance, its ρ within 1e-3 (the far Jacobian's
    // error), in the same tier; the tracking over the cycle from its x* within 1e-6 relative
    // of the one from the whole search's x*. On optima near the margin (ρ = 0.786 with dampers, 0.800 without)
    // the first tangent waits for a step within the reuse distance, as before: still one.
    let ctx = SimContext::default_context();
    let rho_max = 0.8;
    let shortcut = periodic::TierShortcut::objective(rho_max);
    let cases = [
        ("ability0_free_stable_dampers", 0.0, true),
        ("ability60_free_stable_dampers", 0.6, true),
        ("ability90_free_stable_dampers", 0.9, true),
        ("ability30_free_stable_dampers", 0.3, false),
        ("ability60_support30_stable", 0.6, false),
    ];
    let tracking = |d: &Design, ability: f64, x: &[f64; 6]| {
        let mut sim = pelvic_core::sim::Simulator::new(ctx.clone(), d, ability, 0.0).unwrap();
        sim.set_state([x[0], x[1], x[2]].into(), [x[3], x[4], x[5]].into());
        sim.run_cycles(1, None).objective
    };
    for (name, ability, clear) in cases {
        let d = study(name);
        let (full, _) = search(&ctx, &d, ability, &Default::default());
        assert_eq!(
            (full.spectral_radius - rho_max).abs() >= shortcut.rho_margin,
            clear,
            "{name}: ρ {}",
            full.spectral_radius
        );
        // (Springs only: some optima have their support at its bound.)
        let mut stiffer = d.clone();
        stiffer
            .rods
            .iter_mut()
            .for_each(|r| r.k_n_per_m *= 1.0 + 1e-3);
        let near = periodic::find_single(&ctx, &stiffer, ability).unwrap();
        let start = periodic::SearchStart {
            warm: Some(periodic::WarmStart::from(&near)),
            shortcut: Some(shortcut),
            ..Default::default()
        };
        let (warm, map) = search(&ctx, &d, ability, &start);
        let plain = map.count() - map.tangent_count();
        let dx =
            (Vector6::from_row_slice(&warm.state) - Vector6::from_row_slice(&full.state)).norm();
        let (f_warm, f_full) = (
            tracking(&d, ability, &warm.state),
            tracking(&d, ability, &full.state),
        );
        eprintln!(
            "{name}: {plain} plain + {} tangent; |Δx*| = {dx:.1e}, ρ {:.5} / {:.5}, tracking \
             {:.1e} relative",
            map.tangent_count(),
            warm.spectral_radius,
            full.spectral_radius,
            (f_warm - f_full).abs() / f_full
        );
        assert_eq!(map.tangent_count(), 1, "{name}");
        if clear {
            assert!(plain <= 2, "{name}: {plain} plain cycles");
        }
        assert!(
            dx <= (1.1 * within_residual(&full, warm.residual)).max(1e-8),
            "{name}: {dx:e}"
        );
        assert!(
            (warm.spectral_radius - full.spectral_radius).abs() <= 1e-3,
            "{name}"
        );
        assert_eq!(
            warm.stable_within(rho_max),
            full.stable_within(rho_max),
            "{name}"
        );
        assert!((f_warm - f_full).abs() <= 1e-6 * f_full, "{name}");
        // The radius the warm start carries is its matrix's, so the search that computes it
        // again takes the same steps to the same gait, bit for bit.
        let carried = periodic::WarmStart::from(&near);
        let m = nalgebra::Matrix6::from_fn(|i, j| near.monodromy[i][j]);
        assert_eq!(
            carried.monodromy_radius,
            Some(periodic::multipliers_of(&m).1),
            "{name}"
        );
        let recomputed = periodic::SearchStart {
            warm: Some(periodic::WarmStart {
                monodromy_radius: None,
                ..carried
            }),
            shortcut: Some(shortcut),
            ..Default::default()
        };
        let (again, again_map) = search(&ctx, &d, ability, &recomputed);
        assert_eq!(again.state, warm.state, "{name}");
        assert_eq!(again_map.count(), map.count(), "{name}");
    }
}

/// `d` with every spring stiffer by the factor 1 + `eps` and the support larger by 1 + eps/2.
fn neighbour(d: &Design, eps: f64) -> Design {
    let mut n = d.clone();
    for r in &mut n.rods {
        r.k_n_per_m *= 1.0 + eps;
    }
    n.f_g_n *= 1.0 + eps / 2.0;
    n
}

#[test]
fn a_warm_start_from_a_neighbours_gait_and_monodromy_finds_the_gait_with_one_tangent_cycle() {
    // The whole search (the analyses' rules: DP(x*) an exact Jacobian within 2e-6 of x*) started
    // at a neighbouring design's gait with its DP as the first Jacobian, against the search from
    // the reference start: the same gait, the same monodromy (both exact, within 1e-6
    // relative), one tangent cycle, and less work. A neighbour 1e-4 away in its springs (its
    // gait lies 2e-4–3e-3 from this one's) costs at most 3 plain cycles besides: the warm
    // start's, one step with the neighbour's DP, and the one after the tangent's Newton step.
    let ctx = SimContext::default_context();
    let cases = [
        ("ability30_free_stable", 0.3),
        ("ability30_free_stable_dampers", 0.3),
        ("ability60_free_stable_dampers", 0.6),
        ("ability90_free_stable", 0.9),
    ];
    for (name, ability) in cases {
        let d = study(name);
        let (cold, cold_map) = search(&ctx, &d, ability, &Default::default());
        let cold_dp = nalgebra::Matrix6::from_fn(|i, j| cold.monodromy[i][j]);
        for eps in [1e-4, 1e-2] {
            let near = periodic::find_single(&ctx, &neighbour(&d, eps), ability).unwrap();
            let start = periodic::SearchStart {
                warm: Some(periodic::WarmStart::from(&near)),
                ..Default::default()
            };
            let (warm, map) = search(&ctx, &d, ability, &start);
            let dx = (Vector6::from_row_slice(&warm.state) - Vector6::from_row_slice(&cold.state))
                .norm();
            let dp = nalgebra::Matrix6::from_fn(|i, j| warm.monodromy[i][j]);
            let plain = map.count() - map.tangent_count();
            eprintln!(
                "{name}, neighbour {eps:e}: gaits {:.1e} apart; |Δx*| = {dx:.1e}, DP {:.1e}, \
                 cycles {plain} plain + {} tangent against {} + {}",
                (Vector6::from_row_slice(&near.state) - Vector6::from_row_slice(&cold.state))
                    .norm(),
                relative(&dp, &cold_dp),
                map.tangent_count(),
                cold_map.count() - cold_map.tangent_count(),
                cold_map.tangent_count()
            );
            assert!(dx <= 1e-8, "{name}, {eps:e}: {dx:e}");
            assert!(relative(&dp, &cold_dp) <= 1e-6, "{name}, {eps:e}");
            assert_eq!(map.tangent_count(), 1, "{name}, {eps:e}");
            assert!(
                map.cost_cycles() < cold_map.cost_cycles(),
                "{name}, {eps:e}"
            );
            if eps == 1e-4 {
                assert!(plain <= 3, "{name}: {plain} plain cycles");
            }
        }
    }
}

#[test]
fn a_warm_start_that_fails_hands_over_to_the_reference_start() {
    // A warm start whose cycle diverges, that is not a state at all, or whose DP leaves Newton
    // no step (DP = I: DP − I singular; a non-finite entry) costs at most its one cycle: the
    // search then runs from the reference start and finds its gait bit for bit.
    let ctx = SimContext::default_context();
    let d = study("ability30_free_stable_dampers");
    let (cold, cold_map) = search(&ctx, &d, 0.3, &Default::default());
    let identity: [[f64; 6]; 6] =
        std::array::from_fn(|i| std::array::from_fn(|j| f64::from(i == j)));
    let mut not_finite = cold.monodromy;
    not_finite[2][4] = f64::INFINITY;
    let far = [1.0, -1.0, 1.0, 40.0, -40.0, 40.0];
    let near = neighbour_gait_state(&ctx, &d);
    let starts = [
        // the first cycle from here fails (it leaves the divergence limit)
        (far, Some(identity), 1),
        (far, None, 1),
        ([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0], Some(identity), 0),
        (near, Some(identity), 1),
        (near, Some(not_finite), 0),
    ];
    for (state, monodromy, spent) in starts {
        let start = periodic::SearchStart {
            warm: Some(periodic::WarmStart {
                state,
                monodromy,
                monodromy_radius: None,
            }),
            ..Default::default()
        };
        let (g, map) = search(&ctx, &d, 0.3, &start);
        assert_eq!(g.state, cold.state);
        assert_eq!(g.monodromy, cold.monodromy);
        assert_eq!(map.count(), cold_map.count() + spent, "{state:?}");
    }
}

/// The gait of `d`'s neighbour with springs 1 % stiffer (rad, rad/s).
fn neighbour_gait_state(ctx: &std::sync::Arc<SimContext>, d: &Design) -> [f64; 6] {
    periodic::find_single(ctx, &neighbour(d, 1e-2), 0.3)
        .unwrap()
        .state
}

/// The stable gait of `tests/data/two_gaits.design.json` (rad, rad/s; its README).
const TWO_GAITS_STABLE_STATE: [f64; 6] = [
    0.1533907355099489,
    -0.5951170192024704,
    -0.07490202640369711,
    0.688218370543965,
    0.3160166241828226,
    -0.5187135549781128,
];

#[test]
fn find_warm_reports_the_gait_it_is_started_at() {
    // A design with two periodic gaits: Newton from the reference start finds an unstable
    // one; started near the stable one (the gait a warm-started optimizer scored),
    // `find_warm` and the stability check report that one.
    let ctx = SimContext::default_context();
    let d = Design::load(&format!(
        "{}/tests/data/two_gaits.design.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let from_reference = periodic::find(&ctx, &d, 0.0).unwrap();
    let near: [f64; 6] = std::array::from_fn(|i| TWO_GAITS_STABLE_STATE[i] * (1.0 + 1e-3));
    let warm = periodic::WarmStart {
        state: near,
        monodromy: None,
        monodromy_radius: None,
    };
    let stable = periodic::find_warm(&ctx, &d, 0.0, Some(&warm)).unwrap();
    // Both are fixed points of the same cycle map, far apart.
    let map = CycleMap::new(&ctx, &d, 0.0).unwrap();
    for g in [&from_reference, &stable] {
        let x = Vector6::from_row_slice(&g.state);
        assert!((map.apply(&x).unwrap() - x).amax() < 1e-8);
    }
    let apart = (Vector6::from_row_slice(&stable.state)
        - Vector6::from_row_slice(&from_reference.state))
    .amax();
    assert!(apart > 0.1, "{apart}");
    assert!(stable.spectral_radius < 0.8 && from_reference.spectral_radius > 1.0);
    // Without a warm start, `find`'s gait; the stability check follows its warm start.
    let none = periodic::find_warm(&ctx, &d, 0.0, None).unwrap();
    assert_eq!(none.state, from_reference.state);
    let checked = pelvic_core::analysis::stability::analyze_warm(&ctx, &d, 0.0, 1, Some(&warm));
    assert_eq!(checked.spectral_radius, stable.spectral_radius);
    assert!(checked.stable);
    let plain = pelvic_core::analysis::stability::analyze(&ctx, &d, 0.0, 1);
    assert_eq!(plain.spectral_radius, from_reference.spectral_radius);
}
