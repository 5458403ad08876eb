//! Cost of one 1 ms communication step of PelvicAssist.fmu through its C ABI (the built
//! binary, dlopened) beside the same step with the library's `Simulator` directly: the
//! difference is the FMU's overhead (guard, state machine, time checks, lazy outputs).
//!
//! `cargo bench -p pelvic-fmu --bench fmu` (builds the release cdylib and packages the FMU first).
//! A second group times one Model Exchange right-hand side.
//! Every 1440 steps (one gait cycle at 1 ms) both go back to the state at t = 0.2 s, so that
//! the run never diverges however many iterations criterion asks for.

#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{criterion_group, criterion_main, Criterion};
use pelvic_core::model::{Design, Model};
use pelvic_core::sim::{SimConfig, SimContext, Simulator};
use std::hint::black_box;
use std::ptr::null_mut;
use std::time::{Duration, Instant};
use support::*;

const H: f64 = 0.001;
const CYCLE_STEPS: u64 = 1440;
const WARM_STEPS: usize = 200;

fn library() -> Simulator {
    let ctx = SimContext::new(Model::default_model(), SimConfig::default(), false).unwrap();
    let mut sim = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
    for k in 0..WARM_STEPS {
        sim.advance_to((k + 1) as f64 * H).unwrap();
    }
    sim
}

fn fmu_instance() -> (Inst, State) {
    let inst = fmu().instance("bench");
    inst.init(0.0, None);
    for k in 0..WARM_STEPS {
        assert_eq!(inst.do_step(k as f64 * H, H) & !WARNING, OK);
    }
    let mut s: State = null_mut();
    assert_eq!(inst.get_state(&mut s), OK);
    (inst, s)
}

/// Time `iters` steps, restoring the start state (untimed) every cycle.
fn timed<S>(
    iters: u64,
    s: &mut S,
    mut restore: impl FnMut(&mut S),
    mut step: impl FnMut(&mut S, u64),
) -> Duration {
    let mut total = Duration::ZERO;
    let mut done = 0;
    while done < iters {
        restore(s);
        let n = CYCLE_STEPS.min(iters - done);
        let t = Instant::now();
        for k in 0..n {
            step(s, k);
        }
        total += t.elapsed();
        done += n;
    }
    total
}

fn do_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("1 ms communication step");
    let t0 = WARM_STEPS as f64 * H;

    let start = library();
    g.bench_function("library Simulator::advance_to", |b| {
        let mut sim = start.clone();
        b.iter_custom(|iters| {
            timed(
                iters,
                &mut sim,
                |sim| *sim = start.clone(),
                |sim, k| sim.advance_to(t0 + (k + 1) as f64 * H).unwrap(),
            )
        })
    });
    g.bench_function("library advance_to + outputs()", |b| {
        let mut sim = start.clone();
        b.iter_custom(|iters| {
            timed(
                iters,
                &mut sim,
                |sim| *sim = start.clone(),
                |sim, k| {
                    sim.advance_to(t0 + (k + 1) as f64 * H).unwrap();
                    black_box(sim.outputs());
                },
            )
        })
    });

    let (inst, state) = fmu_instance();
    g.bench_function("FMU fmi2DoStep (C ABI)", |b| {
        b.iter_custom(|iters| {
            timed(
                iters,
                &mut (),
                |_| assert_eq!(inst.set_state(state), OK),
                |_, k| {
                    let s = inst.do_step(t0 + k as f64 * H, H);
                    debug_assert!(s == OK || s == WARNING);
                    black_box(s);
                },
            )
        })
    });
    let vrs = [
        fmu().vr("pelvis.psi"),
        fmu().vr("pelvis.theta"),
        fmu().vr("pelvis.phi"),
    ];
    g.bench_function("FMU fmi2DoStep + fmi2GetReal(ψ, θ, φ)", |b| {
        b.iter_custom(|iters| {
            timed(
                iters,
                &mut (),
                |_| assert_eq!(inst.set_state(state), OK),
                |_, k| {
                    black_box(inst.do_step(t0 + k as f64 * H, H));
                    black_box(inst.get_real(&vrs));
                },
            )
        })
    });
    g.finish();
}

/// Model Exchange: one right-hand side as a host's solver asks for it (`SetTime`,
/// `SetContinuousStates`, `GetDerivatives`) through the glue's instance, which both C layers
/// call; an RK4 step of the library costs four of them plus the step's checks.
fn model_exchange(c: &mut Criterion) {
    use fmi_glue::{Instance, Interface, LogSink};
    use pelvic_core::sim::ME_STATES;
    let sink: LogSink = Box::new(|_, _, _| {});
    let mut inst: Instance<pelvic_fmu::PelvisFmu> =
        Instance::with_interface("bench", sink, false, Interface::ModelExchange);
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.update_discrete_states().unwrap();
    inst.enter_continuous_time_mode().unwrap();
    let mut x = [0.0; ME_STATES];
    inst.get_continuous_states(&mut x).unwrap();
    let mut dx = [0.0; ME_STATES];
    let mut g = c.benchmark_group("Model Exchange");
    g.bench_function("SetTime + SetContinuousStates + GetDerivatives", |b| {
        let mut k = 0u64;
        b.iter(|| {
            k += 1;
            inst.set_time(0.2 + (k % 1000) as f64 * 1e-5).unwrap();
            inst.set_continuous_states(&x).unwrap();
            inst.get_derivatives(&mut dx).unwrap();
            black_box(dx[3]);
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(4)).sample_size(30);
    targets = do_step, model_exchange
}
criterion_main!(benches);
