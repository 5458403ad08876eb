//! PelvicAssist.fmu through its C ABI only: unzipped, dlopened, its modelDescription.xml
//! parsed. Full simulations against the library's own Simulator, every illegal call
//! sequence, null pointers, FMU states, interleaved instances, threads, and memory.

mod support;

use pelvic_core::model::Design;
use pelvic_core::sim::{SimContext, Simulator};
use pelvic_fmu::variables::{self as table, Access};
use std::ffi::{c_int, CStr};
use std::ptr::null_mut;
use support::*;

const STRIDE: f64 = 1.44;

fn vr(name: &str) -> Vr {
    fmu().vr(name)
}

/// The library's simulator for the FMU's default parameters (Table 2, ability 0).
fn library_sim(design: &Design, ability: f64, t0: f64) -> Simulator {
    let ctx = SimContext::new(
        pelvic_core::model::Model::default_model(),
        pelvic_core::sim::SimConfig::default(),
        false,
    )
    .unwrap();
    Simulator::new(ctx, design, ability, t0).unwrap()
}

/// Every Real output of `inst` in table order.
fn outputs_of(inst: &Inst) -> Vec<f64> {
    let vrs: Vec<Vr> = fmu().real_outputs().iter().map(|(_, v)| *v).collect();
    let (s, v) = inst.get_real(&vrs);
    assert_eq!(s, OK, "{:?}", inst.messages());
    v
}

/// The same outputs from the library's simulator, through the library's variable table.
fn outputs_of_sim(sim: &Simulator) -> Vec<f64> {
    let o = sim.outputs();
    fmu()
        .real_outputs()
        .iter()
        .map(|(name, _)| match table::by_name(name).unwrap().access {
            Access::Output(id) => id.value(&o),
            _ => unreachable!(),
        })
        .collect()
}

#[test]
fn exports_and_model_description() {
    let f = fmu();
    assert_eq!(NAMES.len(), 34);
    // SAFETY: both return static C strings.
    unsafe {
        assert_eq!(
            CStr::from_ptr((f.api.fmi2GetVersion)()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            CStr::from_ptr((f.api.fmi2GetTypesPlatform)())
                .to_str()
                .unwrap(),
            "default"
        );
    }
    assert_eq!(f.guid, pelvic_fmu::guid());
    assert_eq!(f.xml, pelvic_fmu::model_description_xml());
    // Variables: the table, in order, value reference = position.
    let vars = table::variables();
    assert_eq!(f.vars.len(), vars.len());
    for (x, v) in f.vars.iter().zip(vars) {
        assert_eq!(
            (x.name.as_str(), x.vr),
            (v.name.as_str(), v.value_reference)
        );
    }
    assert_eq!(
        vars.iter()
            .filter(|v| matches!(v.access, Access::Param(table::ParamId::Design(_))))
            .count(),
        61,
        "the paper's 55 design values and the six dampers"
    );
    // The dampers and then the gait coefficients are appended after the first version's
    // variables, so the paper's value references are kept.
    let first_c = vr("device.rod[1].c") as usize;
    for r in 0..6 {
        assert_eq!(
            vr(&format!("device.rod[{}].c", r + 1)) as usize,
            first_c + r
        );
    }
    assert!(vars[..first_c]
        .iter()
        .all(|v| !v.name.ends_with("].c") && !v.name.starts_with("gait.series.")));
    // Then the gait coefficients, then the locals of Model Exchange.
    let tail = &vars[first_c + 6..];
    let series = tail
        .iter()
        .take_while(|v| v.name.starts_with("gait.series."))
        .count();
    assert!(series > 0);
    assert!(tail[series..]
        .iter()
        .all(|v| v.causality == fmi_glue::Causality::Local));
    // ModelStructure: 1-based indices of the outputs; their dependencies are inputs or, with
    // Model Exchange, continuous states (an output that is a state depends on nothing else).
    let outputs: Vec<usize> = f
        .vars
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.index)
        .collect();
    assert_eq!(f.outputs.iter().map(|o| o.0).collect::<Vec<_>>(), outputs);
    let states: Vec<usize> = pelvic_fmu::model_exchange::continuous_states()
        .iter()
        .map(|s| s.state_vr as usize + 1)
        .collect();
    // The initial unknowns: the outputs and the one state derivative that is no output.
    let mut initial = outputs.clone();
    initial.push(vr("objective.rate") as usize + 1);
    initial.sort_unstable();
    assert_eq!(f.initial_unknowns, initial);
    for (index, deps) in &f.outputs {
        if states.contains(index) {
            assert!(deps.is_empty(), "a state output depends on nothing else");
        }
        for d in deps {
            assert!(
                f.vars[d - 1].causality == "input" || states.contains(d),
                "{}",
                f.vars[d - 1].name
            );
        }
    }
    let out_vr = vr("hip.torque_patient_y");
    let (_, deps) = f
        .outputs
        .iter()
        .find(|o| f.vars[o.0 - 1].vr == out_vr)
        .unwrap();
    let inputs: Vec<usize> = deps
        .iter()
        .copied()
        .filter(|d| f.vars[d - 1].causality == "input")
        .collect();
    assert_eq!(
        inputs,
        vec![f.vars[vr("input.hip_torque_y") as usize].index]
    );
    // Only the FMI functions are exported: every one of FMI 2.0 and of FMI 3.0 (one library
    // serves both archives; the test host loads the 34 it calls by name through NAMES).
    if let Ok(out) = std::process::Command::new("nm")
        .args(["-D", "--defined-only", "--format=posix"])
        .arg(&f.so)
        .output()
    {
        let text = String::from_utf8_lossy(&out.stdout);
        let mut syms: Vec<&str> = text
            .lines()
            .filter(|l| {
                let t = l.split_whitespace().nth(1).unwrap_or("");
                matches!(t, "T" | "t" | "D" | "B" | "R" | "W" | "V" | "i")
            })
            .map(|l| l.split_whitespace().next().unwrap())
            .collect();
        syms.sort();
        use fmi_glue::mode::Function;
        let mut want: Vec<&str> = (fmi_glue::fmi2::Func::ALL.iter().map(|f| f.name()))
            .chain(fmi_glue::fmi3::Func::ALL.iter().map(|f| f.name()))
            .collect();
        want.sort();
        assert!(NAMES.iter().all(|n| want.contains(n)));
        assert_eq!(syms, want, "exported symbols");
    }
}

/// A full run of two gait cycles (the FMU's defaults: Table 2, ability 0) through the C ABI
/// matches the library's Simulator on the same communication grid, every step.
#[test]
fn full_simulation_matches_the_library() {
    let h = 0.0072;
    let steps = (2.0 * STRIDE / h).round() as usize;
    let inst = fmu().instance("full");
    inst.init(0.0, Some(2.0 * STRIDE));
    let mut sim = library_sim(&Design::table2(), 0.0, 0.0);
    let mut worst = 0.0f64;
    let mut status = OK;
    let mut warned = false;
    for k in 0..steps {
        let t = k as f64 * h;
        status = inst.do_step(t, h);
        let lib = sim.advance_to(t + h);
        if status == DISCARD {
            assert!(
                lib.is_err(),
                "FMU diverged but the library did not at t = {t}"
            );
            break;
        }
        assert_eq!(status, OK, "step {k}: {:?}", inst.messages());
        lib.unwrap();
        // The once-per-run message comes with the first step whose stance leg cannot reach;
        // the step itself is exact (the stance leg is kinematic only), so it returns OK.
        let out_of_reach = sim.outputs().reach_ratio > 1.0;
        let messages = inst
            .messages()
            .iter()
            .filter(|m| m.text.contains("the stance leg cannot reach"))
            .map(|m| (m.status, m.category.clone()))
            .collect::<Vec<_>>();
        if out_of_reach {
            warned = true;
        }
        assert_eq!(
            messages,
            if warned {
                vec![(OK, "logStatusWarning".to_string())]
            } else {
                vec![]
            },
            "t = {}",
            t + h
        );
        let a = outputs_of(&inst);
        let b = outputs_of_sim(&sim);
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(x.is_finite(), "{} is not finite", fmu().real_outputs()[i].0);
            let d = (x - y).abs() / y.abs().max(1.0);
            worst = worst.max(d);
            assert!(
                d <= 1e-12,
                "t = {}: {} = {x} vs {y}",
                t + h,
                fmu().real_outputs()[i].0
            );
        }
        assert_eq!(inst.real("time"), t + h);
    }
    assert_ne!(status, ERROR);
    assert!(
        warned,
        "Table 2 takes the stance leg out of reach (docs/MODEL.md §3)"
    );
    eprintln!("largest relative difference FMU vs library over {steps} steps: {worst:e}");
    assert_eq!(inst.terminate(), OK);
}

#[test]
fn variable_communication_steps_land_on_the_same_trajectory() {
    // One instance steps 1 ms, the other irregular steps; both reach t = 0.72 s (a stance
    // switch) and agree to integrator accuracy (both take RK4 steps ≤ 7.2 ms).
    let a = fmu().instance("fine");
    let b = fmu().instance("irregular");
    a.init(0.0, None);
    b.init(0.0, None);
    for k in 0..720 {
        assert_ne!(a.do_step(k as f64 * 0.001, 0.001), ERROR);
    }
    let mut t = 0.0;
    for h in [0.0005, 0.013, 0.1, 0.0066, 0.2, 0.3999] {
        assert_ne!(b.do_step(t, h), ERROR, "{:?}", b.messages());
        t += h;
    }
    assert!((t - 0.72).abs() < 1e-12);
    for name in ["pelvis.psi", "pelvis.theta", "pelvis.phi"] {
        assert!((a.real(name) - b.real(name)).abs() < 1e-6, "{name}");
    }
    assert_eq!(
        a.get_integer(&[vr("stance.side")]).1,
        vec![2],
        "left stance from T/2"
    );
}

#[test]
fn start_values_and_parameters() {
    let inst = fmu().instance("params");
    // Start values in Initialization Mode reproduce Table 2.
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.real("device.f_g"), 675.6);
    assert_eq!(inst.real("device.rod[6].k"), 150.0);
    assert_eq!(inst.real("subject.ability"), 0.0);
    assert_eq!(inst.get_integer(&[vr("device.preset")]).1, vec![0]);
    assert_eq!(
        inst.get_boolean(&[vr("subject.upper_body_inertia")]).1,
        vec![0]
    );
    // Outputs are available in Initialization Mode.
    let q_d = inst.real("reference.theta");
    assert_eq!(inst.real("pelvis.theta"), q_d);
    assert_eq!(inst.exit_init(), OK);

    // Preset `none` rewrites only the design values not set explicitly.
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_real_by("device.rod[2].k", 10.0), OK);
    assert_eq!(inst.set_integer(&[vr("device.preset")], &[1]), OK);
    assert_eq!(inst.enter_init(), OK);
    assert_eq!(inst.real("device.rod[2].k"), 10.0);
    assert_eq!(inst.real("device.rod[1].k"), 0.0);
    assert_eq!(inst.real("device.f_g"), 0.0);
    // Bounds are checked when set.
    // (Table 1's 150 N/m bounds the optimizer's search; a run admits up to 10 kN/m.)
    assert_eq!(inst.set_real_by("device.rod[1].k", 200.0), OK);
    assert_eq!(inst.set_real_by("device.rod[1].k", 1e5), ERROR);
    assert!(inst.logged("above its maximum 10000"));
}

#[test]
fn dampers_set_in_the_fmu_run_as_in_the_library() {
    // Default 0 (the paper's device); 30 N·s/m on every rod gives the library's damped run.
    let inst = fmu().instance("dampers");
    assert_eq!(inst.setup(0.0, None), OK);
    assert_eq!(inst.enter_init(), OK);
    for i in 1..=6 {
        assert_eq!(inst.real(&format!("device.rod[{i}].c")), 0.0);
        assert_eq!(inst.set_real_by(&format!("device.rod[{i}].c"), 30.0), OK);
    }
    assert_eq!(inst.exit_init(), OK);
    let mut design = Design::table2();
    for r in &mut design.rods {
        r.c_n_s_per_m = 30.0;
    }
    let mut sim = library_sim(&design, 0.0, 0.0);
    let mut plain = library_sim(&Design::table2(), 0.0, 0.0);
    let h = 0.0072;
    for k in 0..50 {
        let t = k as f64 * h;
        assert_ne!(inst.do_step(t, h), ERROR, "{:?}", inst.messages());
        sim.advance_to(t + h).unwrap();
        plain.advance_to(t + h).unwrap();
    }
    for (x, y) in outputs_of(&inst).iter().zip(outputs_of_sim(&sim)) {
        assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{x} vs {y}");
    }
    assert!(
        (inst.real("pelvis.theta") - plain.q().y).abs() > 1e-6,
        "the dampers act"
    );
    assert_eq!(inst.terminate(), OK);
}

#[test]
fn tunable_parameters_and_inputs_change_the_run() {
    let base = fmu().instance("base");
    let tuned = fmu().instance("tuned");
    base.init(0.0, None);
    tuned.init(0.0, None);
    let h = 0.001;
    for k in 0..100 {
        let t = k as f64 * h;
        if k == 50 {
            assert_eq!(
                tuned.set_real_by("device.f_g", 600.0),
                OK,
                "{:?}",
                tuned.messages()
            );
            assert_eq!(tuned.set_real_by("subject.ability", 0.5), OK);
            assert_eq!(tuned.set_real_by("input.hip_torque_y", 5.0), OK);
            // Direct feedthrough: the patient torque shows the input at once.
            let needed = tuned.real("hip.torque_needed_y");
            assert!((tuned.real("hip.torque_patient_y") - (0.5 * needed + 5.0)).abs() < 1e-12);
        }
        assert_ne!(base.do_step(t, h), ERROR);
        assert_ne!(tuned.do_step(t, h), ERROR);
    }
    assert_ne!(base.real("pelvis.phi"), tuned.real("pelvis.phi"));
    // The library agrees: same changes at the same time.
    let mut sim = library_sim(&Design::table2(), 0.0, 0.0);
    for k in 0..100 {
        let t = k as f64 * h;
        if k == 50 {
            let mut d = Design::table2();
            d.f_g_n = 600.0;
            sim.set_design(&d).unwrap();
            sim.set_ability(0.5).unwrap();
            sim.set_inputs(nalgebra::Vector3::new(0.0, 5.0, 0.0), 0.0)
                .unwrap();
        }
        sim.advance_to(t + h).unwrap();
    }
    assert_eq!(tuned.real("pelvis.phi"), sim.q()[2]);
}

#[test]
fn illegal_call_sequences_are_errors() {
    let f = fmu();
    // Wrong GUID, null or empty name, another fmi2Type: no instance, a clear message.
    for (name, ty, guid, why) in [
        (Some("x"), CO_SIMULATION, Some("{wrong}"), "wrong GUID"),
        (Some("x"), CO_SIMULATION, None, "GUID is NULL"),
        (None, CO_SIMULATION, Some(f.guid.as_str()), "NULL or empty"),
        (
            Some(""),
            CO_SIMULATION,
            Some(f.guid.as_str()),
            "NULL or empty",
        ),
        (Some("x"), 7, Some(f.guid.as_str()), "not an fmi2Type"),
    ] {
        let Err(log) = f.instantiate(name, ty, guid, false) else {
            panic!("{why}: an instance");
        };
        let log = log.lock().unwrap();
        assert!(
            log.iter()
                .any(|m| m.text.contains(why) && m.status == ERROR),
            "{why}: {log:?}"
        );
    }

    // Model Exchange is offered beside Co-Simulation: an instance.
    // (freed when the `Inst` is dropped, at once)
    assert!(
        f.instantiate(Some("x"), MODEL_EXCHANGE, Some(f.guid.as_str()), false)
            .is_ok(),
        "a Model Exchange instance"
    );

    let illegal = |inst: &Inst, status: c_int| {
        assert_eq!(status, ERROR);
        assert!(
            inst.logged("illegal call sequence"),
            "{:?}",
            inst.messages()
        );
    };
    // Instantiated: no stepping, no getting, no exit, no terminate.
    let i = fmu().instance("seq");
    illegal(&i, i.do_step(0.0, 0.1));
    let i = fmu().instance("seq");
    illegal(&i, i.get_real(&[vr("pelvis.psi")]).0);
    let i = fmu().instance("seq");
    illegal(&i, i.exit_init());
    let i = fmu().instance("seq");
    illegal(&i, i.terminate());
    // Initialization Mode: no stepping, no second setup.
    let i = fmu().instance("seq");
    assert_eq!(i.enter_init(), OK);
    illegal(&i, i.setup(0.0, None));
    // After an error the instance stays in the Error state until reset.
    assert_eq!(i.do_step(0.0, 0.1), ERROR);
    assert_eq!(i.reset(), OK);
    i.init(0.0, None);
    assert_eq!(i.do_step(0.0, 0.1), OK);
    // Terminated: no stepping, no second terminate.
    assert_eq!(i.terminate(), OK);
    illegal(&i, i.terminate());
    // CancelStep is never legal (no asynchronous steps).
    let i = fmu().instance("seq");
    i.init(0.0, None);
    // SAFETY: a live instance.
    illegal(&i, unsafe { (f.api.fmi2CancelStep)(i.c()) });

    // A fixed parameter after initialization.
    let i = fmu().instance("fixed");
    i.init(0.0, None);
    assert_eq!(i.set_real_by("subject.mass", 80.0), ERROR);
    assert!(i.logged("`subject.mass` is a fixed parameter"));
    let i = fmu().instance("fixed");
    i.init(0.0, None);
    assert_eq!(i.set_integer(&[vr("gait.harmonics")], &[6]), ERROR);
    // Outputs cannot be set; types must match.
    let i = fmu().instance("out");
    assert_eq!(i.set_real_by("pelvis.psi", 0.1), ERROR);
    assert!(i.logged("is an output"));
    let i = fmu().instance("type");
    assert_eq!(i.set_real(&[vr("device.preset")], &[1.0]), ERROR);
    let i = fmu().instance("vr");
    assert_eq!(i.set_real(&[100_000], &[1.0]), ERROR);
    assert!(i.logged("unknown value reference 100000"));

    // Communication points.
    let i = fmu().instance("points");
    i.init(0.0, Some(1.0));
    assert_eq!(i.do_step(0.0, 0.1), OK);
    assert_eq!(
        i.do_step(0.1 + 1e-17, 0.1),
        OK,
        "importer round-off is tolerated"
    );
    assert_eq!(i.do_step(0.25, 0.1), ERROR);
    assert!(i.logged("does not match the FMU's time"));
    for (h, why) in [
        (0.0, "must be > 0"),
        (-0.1, "must be > 0"),
        (f64::NAN, "finite"),
    ] {
        let i = fmu().instance("h");
        i.init(0.0, None);
        assert_eq!(i.do_step(0.0, h), ERROR);
        assert!(i.logged(why), "{why}: {:?}", i.messages());
    }
    let i = fmu().instance("stop");
    i.init(0.0, Some(0.5));
    assert_eq!(i.do_step(0.0, 0.4), OK);
    assert_eq!(
        i.do_step(0.4, 0.1 + 1e-12),
        OK,
        "the stop time is compared with a tolerance"
    );
    let i = fmu().instance("stop");
    i.init(0.0, Some(0.5));
    assert_eq!(i.do_step(0.0, 0.6), ERROR);
    assert!(i.logged("past the stop time 0.5"));

    // Unsupported functions: fmi2Error with a message, no crash.
    let i = fmu().instance("unsupported");
    i.init(0.0, None);
    let (v, o) = ([vr("pelvis.psi")], [1 as c_int]);
    let mut x = [0.0f64];
    // SAFETY: a live instance and one-element arrays.
    unsafe {
        assert_eq!(
            (f.api.fmi2GetRealOutputDerivatives)(i.c(), v.as_ptr(), 1, o.as_ptr(), x.as_mut_ptr()),
            ERROR
        );
        assert!(i.logged("maxOutputDerivativeOrder"));
        assert_eq!(i.reset(), OK);
        assert_eq!(
            (f.api.fmi2SetRealInputDerivatives)(i.c(), v.as_ptr(), 1, o.as_ptr(), x.as_ptr()),
            ERROR
        );
        assert!(i.logged("canInterpolateInputs"));
        assert_eq!(i.reset(), OK);
        i.init(0.0, None);
        assert_eq!(
            (f.api.fmi2GetDirectionalDerivative)(
                i.c(),
                v.as_ptr(),
                1,
                v.as_ptr(),
                1,
                x.as_ptr(),
                x.as_mut_ptr()
            ),
            ERROR
        );
        assert!(i.logged("providesDirectionalDerivative"));
        let mut p = std::ptr::null::<std::ffi::c_char>();
        assert_eq!((f.api.fmi2GetString)(i.c(), v.as_ptr(), 1, &mut p), ERROR);
    }
    // Status functions: what can be delivered is, the rest is fmi2Discard.
    let i = fmu().instance("status");
    i.init(0.0, None);
    assert_eq!(i.do_step(0.0, 0.1), OK);
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, 0.1));
    assert_eq!(i.boolean_status(TERMINATED), (OK, 0));
    let mut st = -1;
    // SAFETY: a live instance.
    assert_eq!(unsafe { (f.api.fmi2GetStatus)(i.c(), 0, &mut st) }, DISCARD);
    assert_eq!(i.real_status(99).0, DISCARD);
}

#[test]
fn keep_out_and_unbuildable_designs() {
    // Before initialization the keep-out is checked at fmi2ExitInitializationMode.
    let i = fmu().instance("keepout");
    assert_eq!(
        i.set_real(
            &[vr("device.rod[2].x_o"), vr("device.rod[2].y_o")],
            &[0.1, 0.1]
        ),
        OK
    );
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), ERROR);
    assert!(i.logged("keep-out"), "{:?}", i.messages());
    assert!(i.logged("device.rod[2].x_o"));
    // After initialization a tunable change is checked when set, and nothing changes.
    let i = fmu().instance("keepout");
    i.init(0.0, None);
    assert_eq!(
        i.set_real(
            &[vr("device.rod[2].x_o"), vr("device.rod[2].y_o")],
            &[0.1, 0.1]
        ),
        ERROR
    );
    assert!(i.logged("keep-out"));
    assert_eq!(i.real("device.rod[2].x_o"), 0.51);
    // f_g above the subject's body weight.
    let i = fmu().instance("fg");
    assert_eq!(i.set_real_by("subject.mass", 50.0), OK);
    assert_eq!(i.set_real_by("device.f_g", 600.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), ERROR);
    assert!(i.logged("device.f_g"), "{:?}", i.messages());
}

#[test]
fn divergence_is_a_discard_with_the_last_good_time() {
    // No device, no ability: the open-loop pelvis falls over within a few cycles.
    let i = fmu().instance("diverge");
    assert_eq!(i.set_integer(&[vr("device.preset")], &[1]), OK);
    i.init(0.0, None);
    let mut sim = library_sim(&Design::none(), 0.0, 0.0);
    let h = 0.01;
    let mut k = 0;
    let status = loop {
        let t = k as f64 * h;
        let s = i.do_step(t, h);
        let lib = sim.advance_to(t + h);
        if s != OK && s != WARNING {
            assert!(lib.is_err());
            break s;
        }
        k += 1;
        assert!(k < 10_000, "never diverged");
    };
    assert_eq!(status, DISCARD);
    assert!(i.logged("diverged"), "{:?}", i.messages());
    let (s, last) = i.real_status(LAST_SUCCESSFUL_TIME);
    assert_eq!(s, OK);
    assert_eq!(last, sim.time());
    assert!(last > k as f64 * h - 1e-12 && last < (k + 1) as f64 * h);
    assert_eq!(i.boolean_status(TERMINATED), (OK, 1));
    for v in outputs_of(&i) {
        assert!(v.is_finite());
    }
    assert_eq!(i.real("time"), last);
    assert_eq!(i.do_step(last, h), ERROR, "no stepping after a discard");
    assert_eq!(i.reset(), OK);
}

#[test]
fn null_pointers_are_errors_not_crashes() {
    let f = fmu();
    let n: Comp = null_mut();
    // SAFETY: every call passes a null instance or null arrays, which the FMU must refuse.
    unsafe {
        assert!((f.api.fmi2Instantiate)(
            c"x".as_ptr(),
            CO_SIMULATION,
            c"g".as_ptr(),
            n.cast(),
            std::ptr::null(),
            0,
            0
        )
        .is_null());
        (f.api.fmi2FreeInstance)(n);
        assert_eq!((f.api.fmi2SetupExperiment)(n, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!((f.api.fmi2EnterInitializationMode)(n), ERROR);
        assert_eq!((f.api.fmi2ExitInitializationMode)(n), ERROR);
        assert_eq!((f.api.fmi2Terminate)(n), ERROR);
        assert_eq!((f.api.fmi2Reset)(n), ERROR);
        assert_eq!((f.api.fmi2DoStep)(n, 0.0, 0.1, 0), ERROR);
        assert_eq!((f.api.fmi2CancelStep)(n), ERROR);
        assert_eq!(
            (f.api.fmi2SetDebugLogging)(n, 1, 0, std::ptr::null()),
            ERROR
        );
        assert_eq!((f.api.fmi2GetReal)(n, std::ptr::null(), 0, n.cast()), ERROR);
        assert_eq!((f.api.fmi2GetFMUstate)(n, n.cast()), ERROR);
        let mut x = 0.0;
        assert_eq!(
            (f.api.fmi2GetRealStatus)(n, LAST_SUCCESSFUL_TIME, &mut x),
            ERROR
        );
    }
    let i = fmu().instance("nulls");
    i.init(0.0, None);
    // SAFETY: a live instance; the null arrays are refused.
    unsafe {
        assert_eq!(
            (f.api.fmi2GetReal)(i.c(), std::ptr::null(), 0, null_mut()),
            OK,
            "nvr = 0"
        );
        assert_eq!(
            (f.api.fmi2GetReal)(i.c(), std::ptr::null(), 1, null_mut()),
            ERROR
        );
        assert!(i.logged("vr[] is NULL"));
    }
    let i = fmu().instance("nulls");
    i.init(0.0, None);
    let v = [vr("pelvis.psi")];
    // SAFETY: as above.
    unsafe {
        assert_eq!((f.api.fmi2GetReal)(i.c(), v.as_ptr(), 1, null_mut()), ERROR);
        assert!(i.logged("value[] is NULL"));
        assert_eq!(i.reset(), OK);
        i.init(0.0, None);
        assert_eq!(
            (f.api.fmi2SetReal)(i.c(), v.as_ptr(), 1, std::ptr::null()),
            ERROR
        );
        assert_eq!(i.reset(), OK);
        i.init(0.0, None);
        assert_eq!((f.api.fmi2GetFMUstate)(i.c(), null_mut()), ERROR);
        assert_eq!(i.reset(), OK);
        i.init(0.0, None);
        assert_eq!(
            (f.api.fmi2GetRealStatus)(i.c(), LAST_SUCCESSFUL_TIME, null_mut()),
            ERROR
        );
        assert_eq!(i.reset(), OK);
        let mut none: State = null_mut();
        assert_eq!(
            (f.api.fmi2FreeFMUstate)(i.c(), &mut none),
            OK,
            "freeing NULL is a no-op"
        );
        assert_eq!((f.api.fmi2FreeFMUstate)(i.c(), null_mut()), OK);
        assert_eq!((f.api.fmi2SetFMUstate)(i.c(), null_mut()), ERROR);
        assert_eq!(i.reset(), OK);
        let mut sz = 0usize;
        assert_eq!(
            (f.api.fmi2SerializedFMUstateSize)(i.c(), null_mut(), &mut sz),
            ERROR
        );
        assert_eq!(i.reset(), OK);
        assert_eq!(
            (f.api.fmi2DeSerializeFMUstate)(i.c(), std::ptr::null(), 0, &mut none),
            ERROR
        );
    }
}

fn run_outputs(inst: &Inst, from_step: usize, to_step: usize, h: f64) -> Vec<u64> {
    let mut bits = Vec::new();
    for k in from_step..to_step {
        assert_eq!(inst.do_step(k as f64 * h, h) & !WARNING, OK);
        bits.extend(outputs_of(inst).iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn fmu_state_get_set_serialize() {
    let h = 0.005;
    let a = fmu().instance("a");
    a.init(0.0, None);
    run_outputs(&a, 0, 40, h);
    let mut s: State = null_mut();
    assert_eq!(a.get_state(&mut s), OK);
    assert!(!s.is_null());
    let reference = run_outputs(&a, 40, 100, h);
    // Back in time and again: bit-identical.
    assert_eq!(a.set_state(s), OK);
    assert_eq!(a.real("time"), 40.0 * h);
    assert_eq!(run_outputs(&a, 40, 100, h), reference);
    // Overwrite the state in place (same pointer), then restore it.
    let before = s;
    assert_eq!(a.get_state(&mut s), OK);
    assert_eq!(s, before);
    assert_eq!(a.real("time"), 100.0 * h);
    // Serialize at t = 0.2 s, restore into another instance: bit-identical continuation.
    assert_eq!(a.set_state(s), OK);
    let mut s40: State = null_mut();
    assert_eq!(a.reset(), OK);
    a.init(0.0, None);
    run_outputs(&a, 0, 40, h);
    assert_eq!(a.get_state(&mut s40), OK);
    let bytes = a.serialize(s40);
    let b = fmu().instance("b");
    let mut sb: State = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut sb), OK);
    assert_eq!(b.set_state(sb), OK, "{:?}", b.messages());
    assert_eq!(run_outputs(&b, 40, 100, h), reference);
    // A state of another instance is refused; so are corrupt bytes.
    assert_eq!(b.set_state(s40), ERROR);
    assert!(b.logged("is not an FMU state of this instance"));
    let c = fmu().instance("c");
    let mut bad = bytes.clone();
    bad[40] ^= 0xff;
    let mut sc: State = null_mut();
    assert_eq!(c.deserialize(&bad, &mut sc), ERROR);
    assert!(c.logged("corrupt"));
    let c = fmu().instance("c");
    assert_eq!(c.deserialize(&bytes[..bytes.len() - 1], &mut sc), ERROR);
    let c = fmu().instance("c");
    let mut wrong = bytes.clone();
    wrong[16] ^= 1; // the token hash (after magic, format and state version)
    assert_eq!(c.deserialize(&wrong, &mut sc), ERROR);
    assert!(c.logged("different FMU"));
    // A state taken in Instantiated restores parameters and mode.
    let d = fmu().instance("d");
    assert_eq!(d.set_real_by("device.f_g", 500.0), OK);
    let mut sd: State = null_mut();
    assert_eq!(d.get_state(&mut sd), OK);
    d.init(0.0, None);
    assert_eq!(d.set_state(sd), OK);
    assert_eq!(d.enter_init(), OK, "back in Instantiated");
    assert_eq!(d.real("device.f_g"), 500.0);
    // A saved state brings an instance back from the Error state.
    let e = fmu().instance("e");
    e.init(0.0, None);
    run_outputs(&e, 0, 40, h);
    let mut se: State = null_mut();
    assert_eq!(e.get_state(&mut se), OK);
    assert_eq!(e.do_step(0.0, h), ERROR, "wrong communication point");
    assert_eq!(e.do_step(40.0 * h, h), ERROR, "Error state");
    assert_eq!(e.set_state(se), OK);
    assert_eq!(run_outputs(&e, 40, 100, h), reference);
    // Free: the pointer is cleared; states left alive are freed with their instance.
    assert_eq!(a.free_state(&mut s), OK);
    assert!(s.is_null());
    assert_eq!(b.free_state(&mut sb), OK);
}

#[test]
fn interleaved_instances_stay_independent() {
    let h = 0.004;
    let a = fmu().instance("a");
    let b = fmu().instance("b");
    assert_eq!(b.set_real_by("subject.ability", 1.0), OK);
    assert_eq!(b.set_real_by("device.f_g", 300.0), OK);
    a.init(0.0, None);
    b.init(0.5, None);
    let mut sa = library_sim(&Design::table2(), 0.0, 0.0);
    let mut d = Design::table2();
    d.f_g_n = 300.0;
    let mut sb = library_sim(&d, 1.0, 0.5);
    for k in 0..250 {
        let t = k as f64 * h;
        assert_eq!(a.do_step(t, h) & !WARNING, OK);
        assert_eq!(b.do_step(0.5 + t, h) & !WARNING, OK);
        sa.advance_to(t + h).unwrap();
        sb.advance_to(0.5 + t + h).unwrap();
        assert_eq!(outputs_of(&a), outputs_of_sim(&sa));
        assert_eq!(outputs_of(&b), outputs_of_sim(&sb));
    }
}

#[test]
fn instances_in_threads() {
    let runs: Vec<(f64, f64)> = vec![(0.0, 675.6), (0.3, 600.0), (0.6, 650.0), (0.9, 400.0)];
    fmu();
    let results: Vec<(Vec<f64>, Vec<f64>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = runs
            .iter()
            .map(|&(ability, f_g)| {
                scope.spawn(move || {
                    let i = fmu().instance("thread");
                    assert_eq!(i.set_real_by("subject.ability", ability), OK);
                    assert_eq!(i.set_real_by("device.f_g", f_g), OK);
                    i.init(0.0, None);
                    let mut d = Design::table2();
                    d.f_g_n = f_g;
                    let mut sim = library_sim(&d, ability, 0.0);
                    for k in 0..200 {
                        let t = k as f64 * 0.0072;
                        assert_eq!(i.do_step(t, 0.0072) & !WARNING, OK);
                        sim.advance_to(t + 0.0072).unwrap();
                    }
                    (outputs_of(&i), outputs_of_sim(&sim))
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (a, b) in &results {
        assert_eq!(a, b);
    }
    assert_ne!(results[0].0, results[1].0);
}

#[test]
fn logging_uses_a_fixed_format_and_honours_categories() {
    // A name full of conversion specifiers: passed as text, never as a format.
    let Err(log) = fmu().instantiate(Some("inst%s%n%x"), CO_SIMULATION, Some("{%n%n%s}"), false)
    else {
        panic!("an instance with a wrong GUID");
    };
    let m = log.lock().unwrap()[0].clone();
    assert_eq!(m.format, "%s");
    assert!(m.text.contains("{%n%n%s}"));
    assert_eq!(m.instance, "inst%s%n%x");
    assert_eq!(m.category, "logStatusError");

    let i = fmu().instance("log");
    i.init(0.0, None);
    for k in 0..60 {
        i.do_step(k as f64 * 0.0125, 0.0125);
    }
    assert!(!i.logged("stance switch"), "debug logging is off");
    assert_eq!(i.set_debug_logging(true, &["logEvents"]), OK);
    for k in 60..120 {
        i.do_step(k as f64 * 0.0125, 0.0125);
    }
    assert!(
        i.logged("stance switch at t = 1.44 s: the right leg is in stance"),
        "{:?}",
        i.messages()
    );
    assert!(!i.messages().iter().any(|m| m.category == "logFmiCall"));
    assert_eq!(i.set_debug_logging(true, &[]), OK);
    i.do_step(1.5, 0.01);
    assert!(i.messages().iter().any(|m| m.category == "logFmiCall"
        && m.text.contains("fmi2DoStep(currentCommunicationPoint=1.5")));
    assert_eq!(i.set_debug_logging(true, &["logNothing"]), WARNING);
    assert!(i.logged("unknown log categories"));
    // fmi2Reset returns to the logging of fmi2Instantiate (off).
    assert_eq!(i.set_debug_logging(true, &[]), OK);
    assert_eq!(i.reset(), OK);
    let n = i.messages().len();
    i.init(0.0, None);
    assert_eq!(i.messages().len(), n);
    assert!(i
        .messages()
        .iter()
        .all(|m| m.format == "%s" && m.instance == "log"));
}

#[test]
fn a_gait_coefficient_changes_the_reference_and_survives_a_serialized_state() {
    let h = 0.005;
    let name = "gait.series.psi_d.a[1]";
    let a = fmu().instance("gait");
    let start = pelvic_core::model::gait::embedded_coefficients()
        .unwrap()
        .signals["psi_d_rad"]
        .series
        .a[0];
    assert_eq!(a.set_real_by(name, start + 0.02), OK);
    a.init(0.0, None);
    let b = fmu().instance("default");
    b.init(0.0, None);
    assert_eq!(
        b.real(name),
        start,
        "the default is the embedded reference's coefficient"
    );
    // ψ_d(0) = a0 + Σ a_k: one more 0.02 rad at t = 0.
    assert!((a.real("reference.psi") - b.real("reference.psi") - 0.02).abs() < 1e-12);
    run_outputs(&a, 0, 20, h);
    let mut s: State = null_mut();
    assert_eq!(a.get_state(&mut s), OK);
    let bytes = a.serialize(s);
    let reference = run_outputs(&a, 20, 40, h);
    let c = fmu().instance("restored");
    let mut sc: State = null_mut();
    assert_eq!(c.deserialize(&bytes, &mut sc), OK);
    assert_eq!(c.set_state(sc), OK, "{:?}", c.messages());
    assert_eq!(c.real(name), start + 0.02);
    assert_eq!(run_outputs(&c, 20, 40, h), reference);
}
