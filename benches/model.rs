//! Hot paths of the physics: one right-hand side, one time-only sample, one gait cycle, and
//! one periodic gait with its multipliers against one cycle of the same design.
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use pelvic_core::analysis::periodic;
use pelvic_core::model::kinematics::Side;
use pelvic_core::model::{Design, Model};
use pelvic_core::sim::{SimContext, Simulator};
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let model = Model::default_model();
    let dev = model.build_device(&Design::table2(), 0.0).unwrap();
    let ts = model.time_sample(0.3, Side::Right);
    let (q, qd) = (ts.q_d + Vector3::new(0.01, -0.02, 0.03), ts.qd_d);
    c.bench_function("rhs: forward dynamics, tabulated time sample", |b| {
        b.iter(|| {
            model
                .forward(
                    black_box(&dev),
                    black_box(&ts),
                    black_box(&q),
                    black_box(&qd),
                    &Vector3::zeros(),
                    0.0,
                )
                .unwrap()
        })
    });
    c.bench_function("time sample on the fly (gait, swing leg, tau_d)", |b| {
        b.iter(|| model.time_sample(black_box(0.3), Side::Right))
    });
    let ctx = SimContext::default_context();
    c.bench_function("one gait cycle, table2, default step (tabulated)", |b| {
        b.iter(|| {
            let mut sim =
                Simulator::new(ctx.clone(), black_box(&Design::table2()), 0.0, 0.0).unwrap();
            sim.run_cycles(1, None).objective
        })
    });
    // The periodic gait of a typical design (the study's 30 % one-cycle optimum, with and
    // without 30 N·s/m dampers) against one cycle of the same design: the budget is 20 cycles.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/designs/ability30_free.design.json"
    );
    let opt = Design::load(path).unwrap();
    let mut damped = opt.clone();
    for r in &mut damped.rods {
        r.c_n_s_per_m = 30.0;
    }
    c.bench_function("one gait cycle, 30 % optimum (tabulated)", |b| {
        b.iter(|| {
            let mut sim = Simulator::new(ctx.clone(), black_box(&opt), 0.3, 0.0).unwrap();
            sim.run_cycles(1, None).objective
        })
    });
    c.bench_function(
        "one gait cycle, 30 % optimum + 30 N·s/m dampers (tabulated)",
        |b| {
            b.iter(|| {
                let mut sim = Simulator::new(ctx.clone(), black_box(&damped), 0.3, 0.0).unwrap();
                sim.run_cycles(1, None).objective
            })
        },
    );
    // The search step (docs/MODEL.md, "Search step"): a cycle at twice the default step, and
    // the bound on a design's fastest rate that decides whether a candidate runs there.
    let coarse = pelvic_core::case::Case {
        max_step_s: 0.0144,
        ..pelvic_core::case::Case::default()
    }
    .context(true)
    .unwrap();
    c.bench_function("one gait cycle, 30 % optimum, search step 14.4 ms", |b| {
        b.iter(|| {
            let mut sim = Simulator::new(coarse.clone(), black_box(&opt), 0.3, 0.0).unwrap();
            sim.run_cycles(1, None).objective
        })
    });
    let at_coarse = Simulator::new(coarse.clone(), &damped, 0.3, 0.0).unwrap();
    c.bench_function(
        "fastest-rate bound, 30 % optimum + 30 N·s/m dampers",
        |b| b.iter(|| black_box(&at_coarse).fastest_rate_bound_per_s().unwrap()),
    );
    c.bench_function("orbit + multipliers, 30 % optimum", |b| {
        b.iter(|| {
            periodic::find(&ctx, black_box(&opt), 0.3)
                .unwrap()
                .spectral_radius
        })
    });
    c.bench_function(
        "orbit + multipliers, 30 % optimum + 30 N·s/m dampers",
        |b| {
            b.iter(|| {
                periodic::find(&ctx, black_box(&damped), 0.3)
                    .unwrap()
                    .spectral_radius
            })
        },
    );
    // The exact derivative of the cycle map (docs/MODEL.md §9.2) on the study's stable optima,
    // undamped and damped: one plain cycle, one cycle with its tangent, and the orbit with its
    // multipliers cold (from the reference start) and warm (from the gait of a neighbouring
    // design, with and without its monodromy matrix as the first Jacobian).
    let study = |name: &str| {
        Design::load(&format!(
            "{}/crates/core/tests/data/study-b5a582c/{name}.design.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
    };
    // (The 60 % damped optimum's ρ, 0.31, lies clear of the margin, where the objective's warm
    // search takes its tangent on the first step; the 30 % ones' lie within 0.05 of it.)
    for (label, name, ability) in [
        ("stable 30 % optimum", "ability30_free_stable", 0.3),
        (
            "stable + dampers 30 % optimum",
            "ability30_free_stable_dampers",
            0.3,
        ),
        (
            "stable + dampers 60 % optimum",
            "ability60_free_stable_dampers",
            0.6,
        ),
    ] {
        let d = study(name);
        // Neighbouring designs: every spring stiffer by 1 % (or 1e-4), the support by half that.
        let neighbour_gait = |eps: f64| {
            let mut n = d.clone();
            for r in &mut n.rods {
                r.k_n_per_m *= 1.0 + eps;
            }
            n.f_g_n *= 1.0 + eps / 2.0;
            periodic::find_single(&ctx, &n, ability).unwrap()
        };
        let (near, nearer) = (neighbour_gait(1e-2), neighbour_gait(1e-4));
        let warm = |g: &periodic::PeriodicGait, with_dp: bool| periodic::SearchStart {
            warm: Some(periodic::WarmStart {
                state: g.state,
                monodromy: with_dp.then_some(g.monodromy),
                monodromy_radius: with_dp.then_some(g.spectral_radius),
            }),
            ..Default::default()
        };
        let warm_start = warm(&near, false);
        let objective_start = periodic::SearchStart {
            shortcut: Some(periodic::TierShortcut::objective(0.8)),
            ..warm(&near, true)
        };
        // The stable objective's own search: from the reference start, with its shortcuts.
        let objective_cold = periodic::SearchStart {
            warm: None,
            ..objective_start.clone()
        };
        let objective_nearer = periodic::SearchStart {
            shortcut: Some(periodic::TierShortcut::objective(0.8)),
            ..warm(&nearer, true)
        };
        c.bench_function(&format!("one plain cycle, {label}"), |b| {
            let map = periodic::CycleMap::new(&ctx, &d, ability).unwrap();
            let x = map.reference();
            b.iter(|| map.apply(black_box(&x)).unwrap())
        });
        c.bench_function(&format!("one tangent cycle (P and DP), {label}"), |b| {
            let map = periodic::CycleMap::new(&ctx, &d, ability).unwrap();
            let x = map.reference();
            b.iter(|| map.apply_with_tangent(black_box(&x)).unwrap())
        });
        // The searches, each timed by criterion and its cycle counts printed for the README:
        // the whole search cold (find_single's) and warm, the objective's cold and warm.
        let searches = [
            ("find_single cold", periodic::SearchStart::default()),
            ("find_single warm (neighbour's gait)", warm_start),
            (
                "find_single warm (neighbour's gait and DP)",
                warm(&near, true),
            ),
            (
                "find_single warm (gait and DP of a neighbour 1e-4 away)",
                warm(&nearer, true),
            ),
            (
                "the stable objective's search cold (shortcuts)",
                objective_cold,
            ),
            (
                "find_single warm (neighbour's gait and DP), the objective's shortcuts",
                objective_start,
            ),
            (
                "the objective's warm search (gait and DP of a neighbour 1e-4 away)",
                objective_nearer,
            ),
        ];
        let mut counts = Vec::new();
        for (row, start) in &searches {
            c.bench_function(&format!("{row}, {label}"), |b| {
                b.iter(|| {
                    let map = periodic::CycleMap::new(&ctx, black_box(&d), ability).unwrap();
                    periodic::find_from(&map, start).unwrap().spectral_radius
                })
            });
            let map = periodic::CycleMap::new(&ctx, &d, ability).unwrap();
            periodic::find_from(&map, start).unwrap();
            counts.push(format!("{row} {} ({})", map.count(), map.tangent_count()));
        }
        eprintln!(
            "{label}: cycles (of which with tangent): {}",
            counts.join(", ")
        );
    }
    let fly = SimContext::new(Model::default_model(), Default::default(), false).unwrap();
    c.bench_function("one gait cycle, table2, default step (on the fly)", |b| {
        b.iter(|| {
            let mut sim =
                Simulator::new(fly.clone(), black_box(&Design::table2()), 0.0, 0.0).unwrap();
            sim.run_cycles(1, None).objective
        })
    });
}

criterion_group! {
    name = model;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = benches
}
criterion_main!(model);
