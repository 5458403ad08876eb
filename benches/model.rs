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
