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
            "{}/docs/study/{name}.design.json",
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
    }
}

criterion_group!(benches_group, benches);
criterion_main!(benches_group);
