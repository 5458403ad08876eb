//! Model Exchange of the pelvis FMU, driven as a host's integrator would through the glue's
//! instance (the same calls the C functions of both versions make): a fixed-step RK4 on the
//! simulator's own grid (each half cycle cut into equal steps ≤ `solver.max_step`, landing
//! on every time event) must reproduce the simulator's run — what `simulate` computes — to
//! round-off over 10 cycles; the time events are the stance switches; a divergence crosses
//! an event indicator and the event update ends the run with the reason logged.

use fmi_glue::{EventUpdate, Family, Instance, Interface, LogSink, Status};
use pelvic_core::case::Case;
use pelvic_core::model::Design;
use pelvic_core::sim::{SimContext, Simulator, ME_STATES};
use pelvic_fmu::model_exchange::n_indicators;
use pelvic_fmu::rods;
use pelvic_fmu::variables::{by_name, design_start_values};
use pelvic_fmu::PelvisFmu;
use std::cell::RefCell;
use std::rc::Rc;

mod support;

type Log = Rc<RefCell<Vec<String>>>;

/// A Model Exchange instance of `design` at `ability`, initialized (in Event Mode).
fn me_instance(design: &Design, ability: f64) -> (Instance<PelvisFmu>, Log) {
    let log: Log = Rc::default();
    let l = log.clone();
    let sink: LogSink = Box::new(move |_, _, t| l.borrow_mut().push(t.to_string()));
    let mut i = Instance::with_interface("me", sink, false, Interface::ModelExchange);
    let (vrs, xs): (Vec<u32>, Vec<f64>) = design_start_values(design, ability)
        .into_iter()
        .map(|(n, x)| (by_name(&n).unwrap().value_reference, x))
        .unzip();
    i.set_values(Family::Real, &vrs, &xs).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    (i, log)
}

/// The event iteration of a host: update until converged.
fn event_iteration(i: &mut Instance<PelvisFmu>) -> EventUpdate {
    loop {
        let u = i.update_discrete_states().unwrap();
        if !u.discrete_states_need_update {
            return u;
        }
    }
}

/// dx/dt at (t, x) through the FMU.
fn f(i: &mut Instance<PelvisFmu>, t: f64, x: &[f64; ME_STATES]) -> [f64; ME_STATES] {
    i.set_time(t).unwrap();
    i.set_continuous_states(x).unwrap();
    let mut dx = [0.0; ME_STATES];
    assert_eq!(i.get_derivatives(&mut dx).unwrap(), Status::Ok);
    dx
}

/// One classical RK4 step from `ta` to `tb`, written as the simulator writes its own (the
/// stage states y + (h/2)·k, the stage time ta + (tb − ta)/2, the weights h/6·(k1 + 2(k2 +
/// k3) + k4)), so that the same right-hand side gives the same numbers.
fn rk4(i: &mut Instance<PelvisFmu>, ta: f64, tb: f64, x: &[f64; ME_STATES]) -> [f64; ME_STATES] {
    let h = tb - ta;
    let tm = ta + 0.5 * (tb - ta);
    let add = |k: &[f64; ME_STATES], c: f64| {
        let mut o = *x;
        for j in 0..ME_STATES {
            o[j] += c * k[j];
        }
        o
    };
    let k1 = f(i, ta, x);
    let k2 = f(i, tm, &add(&k1, 0.5 * h));
    let k3 = f(i, tm, &add(&k2, 0.5 * h));
    let k4 = f(i, tb, &add(&k3, h));
    let mut o = *x;
    for j in 0..ME_STATES {
        o[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
    }
    o
}

/// What a host run gives: (t, angles) at every step end, the time events met, and whether
/// (and when) an event update ended the run.
struct HostRun {
    steps: Vec<(f64, [f64; 3])>,
    events_s: Vec<f64>,
    ended_s: Option<f64>,
}

/// Integrate `cycles` gait cycles with RK4 on the simulator's grid, stopping at each time
/// event, checking the event indicators after every step (a sign change: Event Mode).
fn host_run(i: &mut Instance<PelvisFmu>, max_step_s: f64, stop_s: f64) -> HostRun {
    let mut u = event_iteration(i);
    i.enter_continuous_time_mode().unwrap();
    let mut x = [0.0; ME_STATES];
    i.get_continuous_states(&mut x).unwrap();
    let mut z = vec![0.0; n_indicators()];
    i.get_event_indicators(&mut z).unwrap();
    assert!(z.iter().all(|v| *v > 0.0), "{z:?}");
    let mut run = HostRun {
        steps: Vec::new(),
        events_s: Vec::new(),
        ended_s: None,
    };
    let mut t = 0.0;
    while t < stop_s - 1e-9 {
        let seg_end = u
            .next_event_time_s
            .expect("a next stance switch")
            .min(stop_s);
        let n = SimContext::steps_for(seg_end - t, max_step_s);
        let h = (seg_end - t) / n as f64;
        let ta0 = t;
        let mut state_event = false;
        for k in 0..n {
            let ta = ta0 + k as f64 * h;
            let tb = if k + 1 == n {
                seg_end
            } else {
                ta0 + (k + 1) as f64 * h
            };
            x = rk4(i, ta, tb, &x);
            i.set_time(tb).unwrap();
            i.set_continuous_states(&x).unwrap();
            assert_eq!(i.completed_integrator_step().unwrap(), (false, false));
            run.steps.push((tb, [x[0], x[1], x[2]]));
            t = tb;
            i.get_event_indicators(&mut z).unwrap();
            if z.iter().any(|v| *v <= 0.0) {
                state_event = true;
                break;
            }
        }
        if !state_event && (t - seg_end).abs() < 1e-12 && seg_end < stop_s {
            run.events_s.push(t);
        }
        i.enter_event_mode().unwrap();
        u = event_iteration(i);
        if u.terminate_simulation {
            run.ended_s = Some(t);
            return run;
        }
        i.enter_continuous_time_mode().unwrap();
    }
    run
}

/// The simulator's own run (the command line's `simulate`: the tabulated context): (t,
/// angles) at every accepted step, and when it ended, if it did.
fn simulator_run(
    design: &Design,
    ability: f64,
    stop_s: f64,
) -> (Vec<(f64, [f64; 3])>, Option<f64>) {
    let ctx = Case::default().context(true).unwrap();
    let mut sim = Simulator::new(ctx, design, ability, 0.0).unwrap();
    let mut steps = Vec::new();
    let r = sim.advance_with(stop_s, &mut |s| {
        let q = s.q();
        steps.push((s.time(), [q.x, q.y, q.z]));
    });
    (steps, r.err().map(|_| sim.time()))
}

fn stable_damped_design() -> Design {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../core/tests/data/study-b5a582c/ability30_free_stable_dampers.design.json"
    );
    Design::load(path).unwrap()
}

/// ≤ 1e-12 rad against the simulator over 10 cycles, at every step, for the Table 2 design
/// and a damped stable optimum of the b5a582c study snapshot (core/tests/data/study-b5a582c); the time events are the 20 stance switches.
#[test]
fn rk4_on_the_simulator_grid_reproduces_the_simulator() {
    let period = Case::default().stride_time_s;
    let max_step = Case::default().max_step_s;
    let stop = 10.0 * period;
    for (name, design, ability) in [
        ("table2", Design::table2(), 0.0),
        ("stable damped 30 %", stable_damped_design(), 0.3),
    ] {
        let (mut i, _) = me_instance(&design, ability);
        let host = host_run(&mut i, max_step, stop);
        let (reference, ended) = simulator_run(&design, ability, stop);
        assert_eq!(ended, None, "{name}: the reference run lasts 10 cycles");
        assert_eq!(host.ended_s, None, "{name}");
        assert_eq!(host.steps.len(), reference.len(), "{name}: the same grid");
        let mut worst = 0.0f64;
        for ((th, qh), (ts, qs)) in host.steps.iter().zip(&reference) {
            assert_eq!(th, ts, "{name}: the same step times");
            for j in 0..3 {
                worst = worst.max((qh[j] - qs[j]).abs());
            }
        }
        println!("{name}: largest angle difference over 10 cycles {worst:.3e} rad");
        assert!(worst <= 1e-12, "{name}: {worst:e} rad");
        let expected: Vec<f64> = (1..20).map(|k| k as f64 * 0.5 * period).collect();
        assert_eq!(
            host.events_s.len(),
            expected.len(),
            "{name}: {:?}",
            host.events_s
        );
        for (a, b) in host.events_s.iter().zip(&expected) {
            assert!(
                (a - b).abs() < 1e-12,
                "{name}: event at {a} s, switch at {b} s"
            );
        }
    }
}

/// The same host on the Model Exchange interface of 1 and 8 rods (the tables of n rods, as
/// an archive of `fmu_build --rods n` selects at instantiation; here [`rods::describing`] on
/// this thread): one cycle of an n-rod design whose every rod acts, at 30 % ability (the
/// 1-rod design diverges in its second cycle), against the simulator of that design, ≤ 1e-12
/// rad at every step, with 3 + n event indicators and the one stance switch; without its
/// last rod's spring the simulator's run differs (the comparison sees every rod).
#[test]
fn model_exchange_of_one_and_eight_rods_reproduces_the_simulator() {
    let period = Case::default().stride_time_s;
    let max_step = Case::default().max_step_s;
    for n in [1, 8] {
        rods::describing(n, || {
            assert_eq!(n_indicators(), 3 + n);
            assert!(by_name(&format!("device.rod[{n}].k")).is_some());
            assert!(by_name(&format!("device.rod[{}].k", n + 1)).is_none());
            let design = support::rods_design(n);
            let ability = 0.3;
            let (mut i, _) = me_instance(&design, ability);
            let host = host_run(&mut i, max_step, period);
            let (reference, ended) = simulator_run(&design, ability, period);
            assert_eq!((ended, host.ended_s), (None, None), "{n} rods");
            assert_eq!(host.steps.len(), reference.len(), "{n} rods: the same grid");
            let mut worst = 0.0f64;
            for ((th, qh), (ts, qs)) in host.steps.iter().zip(&reference) {
                assert_eq!(th, ts, "{n} rods: the same step times");
                for j in 0..3 {
                    worst = worst.max((qh[j] - qs[j]).abs());
                }
            }
            println!("{n} rods: largest angle difference over a cycle {worst:.3e} rad");
            assert!(worst <= 1e-12, "{n} rods: {worst:e} rad");
            assert_eq!(host.events_s.len(), 1, "{n} rods: {:?}", host.events_s);
            assert!((host.events_s[0] - 0.5 * period).abs() < 1e-12);
            let mut without = design.clone();
            without.rods[n - 1].k_n_per_m = 0.0;
            let (other, _) = simulator_run(&without, ability, period);
            let apart = other
                .iter()
                .zip(&reference)
                .flat_map(|((_, a), (_, b))| (0..3).map(move |j| (a[j] - b[j]).abs()))
                .fold(0.0f64, f64::max);
            println!("{n} rods: without rod {n} {apart:e} rad");
            assert!(
                apart > 1e-6,
                "{n} rods: rod {n} changes nothing ({apart:e} rad)"
            );
        });
    }
}

/// Without a device the pelvis falls over: an event indicator crosses zero, the event update
/// ends the run with `terminateSimulation` and logs the reason, within a step of where the
/// simulator's continuous-run check locates the divergence.
#[test]
fn a_divergence_ends_the_run_at_an_event() {
    let period = Case::default().stride_time_s;
    let max_step = Case::default().max_step_s;
    let (mut i, log) = me_instance(&Design::none(), 0.0);
    let host = host_run(&mut i, max_step, 10.0 * period);
    let (_, ended) = simulator_run(&Design::none(), 0.0, 10.0 * period);
    let t_sim = ended.expect("the simulator's run ends too");
    let t_host = host.ended_s.expect("the run ends at an event");
    assert!(
        (t_host - t_sim).abs() <= max_step + 1e-9,
        "host {t_host} s, simulator {t_sim} s"
    );
    assert!(i.terminated());
    let text = log.borrow().join("\n");
    assert!(
        text.contains("terminateSimulation") && text.contains("limit"),
        "{text}"
    );
    // The derivatives are still defined and finite where the run stopped.
    let mut dx = [0.0; ME_STATES];
    i.get_derivatives(&mut dx).unwrap();
    assert!(dx.iter().all(|v| v.is_finite()));
}

/// The glue refuses what the standard forbids: the wrong number of states, a NaN state, a
/// tunable parameter in Continuous-Time Mode, a Co-Simulation step on a Model Exchange
/// instance.
#[test]
fn illegal_model_exchange_calls_are_refused() {
    let (mut i, _) = me_instance(&Design::table2(), 0.0);
    event_iteration(&mut i);
    i.enter_continuous_time_mode().unwrap();
    assert!(i.set_continuous_states(&[0.0; 6]).is_err());
    let mut x = [0.0; ME_STATES];
    i.get_continuous_states(&mut x).unwrap();
    x[2] = f64::NAN;
    assert!(i
        .set_continuous_states(&x)
        .unwrap_err()
        .to_string()
        .contains("x[2]"));
    let fg = by_name("device.f_g").unwrap().value_reference;
    assert!(i
        .set_values(Family::Real, &[fg], &[100.0])
        .unwrap_err()
        .to_string()
        .contains("Event Mode"));
    assert!(i.set_time(f64::INFINITY).is_err());
}

/// A tunable parameter changed in Event Mode acts on the running model: the time and the
/// continuous states are kept (the simulator is not rebuilt from the start), and the
/// derivatives change with the new support force.
#[test]
fn a_tunable_parameter_set_at_an_event_keeps_the_state() {
    let period = Case::default().stride_time_s;
    let (mut i, _) = me_instance(&Design::table2(), 0.0);
    let _ = host_run(&mut i, Case::default().max_step_s, 0.5 * period);
    i.enter_event_mode().unwrap();
    let mut before = [0.0; ME_STATES];
    i.get_continuous_states(&mut before).unwrap();
    let mut dx_before = [0.0; ME_STATES];
    i.get_derivatives(&mut dx_before).unwrap();
    let fg = by_name("device.f_g").unwrap().value_reference;
    i.set_values(Family::Real, &[fg], &[300.0]).unwrap();
    let mut after = [0.0; ME_STATES];
    i.get_continuous_states(&mut after).unwrap();
    assert_eq!(after, before, "the state survives the parameter change");
    assert_eq!(i.model().time(), 0.5 * period);
    let mut dx_after = [0.0; ME_STATES];
    i.get_derivatives(&mut dx_after).unwrap();
    assert_ne!(
        dx_after[3..6],
        dx_before[3..6],
        "the new support force acts"
    );
}
