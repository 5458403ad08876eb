//! Lockstep evaluation (crates/core/src/model/lanes.rs): one gait cycle of one design from four
//! start states in `F64x4` lanes against the same four cycles one by one in `f64`, on the
//! study's stable 30 % optima (undamped and damped) and Table 2, from the periodic gait and
//! three forward-difference neighbours of it (the points a difference Jacobian evaluates).
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector6;
use pelvic_core::analysis::periodic;
use pelvic_core::model::Design;
use pelvic_core::sim::{SimContext, Simulator};
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let ctx = SimContext::default_context();
    let study = |name: &str| {
        Design::load(&format!(
            "{}/crates/core/tests/data/study-b5a582c/{name}.design.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
    };
    for (label, d, ability) in [
        ("stable 30 % optimum", study("ability30_free_stable"), 0.3),
        (
            "stable + dampers 30 % optimum",
            study("ability30_free_stable_dampers"),
            0.3,
        ),
        ("table2", Design::table2(), 0.0),
    ] {
        let map = periodic::CycleMap::new(&ctx, &d, ability).unwrap();
        let x0: [f64; 6] = periodic::find_single(&ctx, &d, ability)
            .map(|g| g.state)
            .unwrap_or_else(|_| map.reference().into());
        let mut starts = [x0; 4];
        for (j, s) in starts.iter_mut().enumerate().skip(1) {
            s[j] += 1e-7 * (1.0 + s[j].abs());
        }
        let sim = Simulator::new(ctx.clone(), &d, ability, 0.0).unwrap();
        c.bench_function(&format!("4 plain cycles (CycleMap::apply), {label}"), |b| {
            b.iter(|| black_box(&starts).map(|x| map.apply(&Vector6::from(x)).unwrap()))
        });
        c.bench_function(&format!("1 lockstep cycle of 4 lanes, {label}"), |b| {
            b.iter(|| sim.run_cycle_lanes(*black_box(&starts)).map(|r| r.unwrap()))
        });
        // A forward-difference Jacobian at x0 (CycleMap::jacobian_forward: P(x0) and six
        // columns, 7 maps) against the same 7 maps as two lockstep calls (one lane spare),
        // and against the exact tangent cycle (Dual6) the Newton iteration uses.
        let x = Vector6::from(x0);
        c.bench_function(
            &format!("P + forward-difference DP, 7 plain maps, {label}"),
            |b| {
                b.iter(|| {
                    let px = map.apply(black_box(&x)).unwrap();
                    map.jacobian_forward(&x, &px).unwrap()
                })
            },
        );
        c.bench_function(
            &format!("P + forward-difference DP, 2 lockstep calls, {label}"),
            |b| {
                b.iter(|| {
                    let x0 = *black_box(&x0);
                    let mut pts = [x0; 8];
                    for j in 0..6 {
                        pts[j + 1][j] += 1e-7 * (1.0 + x0[j].abs());
                    }
                    let a = sim.run_cycle_lanes([pts[0], pts[1], pts[2], pts[3]]);
                    let b = sim.run_cycle_lanes([pts[4], pts[5], pts[6], pts[7]]);
                    let p: Vec<[f64; 6]> = a.into_iter().chain(b).map(|r| r.unwrap()).collect();
                    nalgebra::Matrix6::from_fn(|i, j| {
                        (p[j + 1][i] - p[0][i]) / (pts[j + 1][j] - x0[j])
                    })
                })
            },
        );
        c.bench_function(&format!("P + exact DP, 1 tangent cycle, {label}"), |b| {
            b.iter(|| map.apply_with_tangent(black_box(&x)).unwrap())
        });
    }
}

criterion_group!(benches_group, benches);
criterion_main!(benches_group);
