//! HipController.fmu through its C ABI only (unzipped, dlopened, its modelDescription.xml
//! parsed, by the workspace's FMU test host): the exports, the control law against its closed
//! form, illegal call sequences, bounds, null pointers and FMU states — what
//! `crates/fmu/tests/fmu_abi.rs` checks for the pelvis FMU, for a second model on the same
//! glue.

mod support;

use std::ffi::CStr;
use std::ptr::null_mut;
use support::{fmu, instance, missing_exports, State, CO_SIMULATION, ERROR, MODEL_EXCHANGE, OK};

const ANGLES: [&str; 3] = ["psi", "theta", "phi"];
/// ψ is fed back on z, θ on y, φ on x.
const AXIS: [&str; 3] = ["z", "y", "x"];

fn names(prefix: &str, suffix: &str) -> Vec<String> {
    ANGLES
        .iter()
        .map(|a| format!("{prefix}{a}{suffix}"))
        .collect()
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn exports_and_model_description() {
    let f = fmu();
    let missing = missing_exports(&f.so);
    assert!(missing.is_empty(), "not exported: {missing:?}");
    // SAFETY: returns a static C string.
    let v = unsafe { CStr::from_ptr((f.api.fmi2GetVersion)()) };
    assert_eq!(v.to_str().unwrap(), "2.0");
    for (i, v) in f.vars.iter().enumerate() {
        assert_eq!(v.vr as usize, i, "{}: value reference = position", v.name);
    }
    let causality = |n: &str| f.vars[f.by_name[n]].causality.clone();
    for n in names("pelvis.", "")
        .iter()
        .chain(&names("reference.", "_dot"))
    {
        assert_eq!(causality(n), "input", "{n}");
    }
    for x in ["x", "y", "z"] {
        assert_eq!(causality(&format!("hip.torque_needed_{x}")), "input");
        assert_eq!(causality(&format!("hip.torque_{x}")), "output");
    }
    assert_eq!(causality("subject.ability"), "parameter");
}

#[test]
fn outputs_are_the_control_law() {
    let i = instance();
    i.init(0.0, None);
    let (a, kp, kd) = (0.4, [1200.0, 2300.0, 3400.0], [45.0, 56.0, 67.0]);
    let mut p = vec![("subject.ability".to_string(), a)];
    for j in 0..3 {
        p.push((format!("gain.kp_{}", ANGLES[j]), kp[j]));
        p.push((format!("gain.kd_{}", ANGLES[j]), kd[j]));
    }
    let pn: Vec<&str> = p.iter().map(|x| x.0.as_str()).collect();
    let pv: Vec<f64> = p.iter().map(|x| x.1).collect();
    assert_eq!(
        i.set_reals_by(&pn, &pv),
        OK,
        "gains are tunable after initialization"
    );
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (q, qd, r, rd) = (
        names("pelvis.", ""),
        names("pelvis.", "_dot"),
        names("reference.", ""),
        names("reference.", "_dot"),
    );
    let tau_d: Vec<String> = AXIS
        .iter()
        .map(|x| format!("hip.torque_needed_{x}"))
        .collect();
    let out: Vec<String> = AXIS.iter().map(|x| format!("hip.torque_{x}")).collect();
    for k in 0..20 {
        let x: Vec<[f64; 3]> = (0..5).map(|_| [next(), next(), next()]).collect();
        for (set, vals) in [&q, &qd, &r, &rd, &tau_d].iter().zip(&x) {
            assert_eq!(i.set_reals_by(&strs(set), vals), OK);
        }
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), OK);
        let (s, tau) = i.get_reals_by(&strs(&out));
        assert_eq!(s, OK);
        for j in 0..3 {
            let want = a * x[4][j] + (kp[j] * (x[2][j] - x[0][j]) + kd[j] * (x[3][j] - x[1][j]));
            assert!(
                (tau[j] - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{}: {} vs {want}",
                out[j],
                tau[j]
            );
        }
    }
    assert_eq!(i.real("time"), 0.2);
}

#[test]
fn illegal_calls_and_values_are_errors() {
    let f = fmu();
    for (ty, guid) in [
        (CO_SIMULATION, Some("{wrong}")),
        (CO_SIMULATION, None),
        (MODEL_EXCHANGE, Some(f.guid.as_str())),
    ] {
        let Err(log) = f.instantiate(Some("ctrl"), ty, guid, false) else {
            panic!("an instance of fmuType {ty} with GUID {guid:?}");
        };
        assert!(!log.lock().unwrap().is_empty(), "a message says why");
    }
    let i = instance();
    assert_eq!(i.do_step(0.0, 0.1), ERROR);
    assert!(i.logged("illegal call sequence"));
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    assert_eq!(i.set_reals_by(&["hip.torque_x"], &[1.0]), ERROR);
    assert!(i.logged("is an output"));
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    // Bounds: the whole call is refused, nothing changes.
    let before = i.real("gain.kp_phi");
    assert_eq!(
        i.set_reals_by(&["gain.kp_phi", "subject.ability"], &[1.0, 1.5]),
        ERROR
    );
    assert!(i.logged("above its maximum 1"));
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    assert_eq!(i.real("gain.kp_phi"), before);
    assert_eq!(i.set_reals_by(&["gain.kd_psi"], &[-1.0]), ERROR);
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    assert_eq!(i.set_reals_by(&["pelvis.psi"], &[f64::NAN]), ERROR);
    // Communication points and the stop time.
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    assert_eq!(i.do_step(0.0, 0.5), OK);
    assert_eq!(i.do_step(0.4, 0.1), ERROR);
    assert!(i.logged("does not match the FMU's time"));
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    assert_eq!(i.do_step(0.0, 0.0), ERROR);
    assert_eq!(i.reset(), OK);
    i.init(0.0, Some(1.0));
    assert_eq!(i.do_step(0.0, 1.5), ERROR);
    assert!(i.logged("past the stop time"));
}

#[test]
fn null_pointers_are_errors_not_crashes() {
    let a = &fmu().api;
    let n = null_mut();
    // SAFETY: a null instance or null arrays, which the FMU must refuse.
    unsafe {
        assert_eq!((a.fmi2DoStep)(n, 0.0, 0.1, 0), ERROR);
        assert_eq!((a.fmi2GetReal)(n, std::ptr::null(), 0, null_mut()), ERROR);
        (a.fmi2FreeInstance)(n);
    }
    let i = instance();
    i.init(0.0, None);
    let vr = [fmu().vr("hip.torque_x")];
    // SAFETY: a live instance; the null arrays are refused.
    unsafe {
        assert_eq!((a.fmi2GetReal)(i.c(), vr.as_ptr(), 1, null_mut()), ERROR);
        assert!(i.logged("value[] is NULL"));
        assert_eq!(i.reset(), OK);
        assert_eq!(
            (a.fmi2SetReal)(i.c(), std::ptr::null(), 1, [1.0].as_ptr()),
            ERROR
        );
        assert_eq!(i.reset(), OK);
        assert_eq!((a.fmi2SetFMUstate)(i.c(), null_mut()), ERROR);
        // A Real of the table asked for as an Integer.
        let mut x = 0;
        assert_eq!((a.fmi2GetInteger)(i.c(), vr.as_ptr(), 1, &mut x), ERROR);
    }
}

#[test]
fn fmu_state_get_set_serialize() {
    let a = instance();
    a.init(0.0, None);
    assert_eq!(
        a.set_reals_by(&["pelvis.theta", "gain.kp_theta"], &[0.02, 500.0]),
        OK
    );
    assert_eq!(a.do_step(0.0, 0.3), OK);
    let mut s: State = null_mut();
    assert_eq!(a.get_state(&mut s), OK);
    let want = a.real("hip.torque_y");
    assert_eq!(want, 0.6 * 0.0 + 500.0 * -0.02 + 800.0 * 0.0);
    // Change everything, then go back.
    assert_eq!(
        a.set_reals_by(&["pelvis.theta", "gain.kp_theta"], &[0.5, 1.0]),
        OK
    );
    assert_eq!(a.do_step(0.3, 0.3), OK);
    assert_eq!(a.set_state(s), OK);
    assert_eq!(a.real("hip.torque_y"), want);
    assert_eq!(a.real("time"), 0.3);
    // Serialized into another instance: the same values.
    let bytes = a.serialize(s);
    let b = instance();
    let mut sb: State = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut sb), OK);
    assert_eq!(b.set_state(sb), OK);
    assert_eq!(b.real("hip.torque_y"), want);
    assert_eq!(b.do_step(0.3, 0.1), OK, "continues from t = 0.3 s");
    // Corrupt or foreign bytes are refused.
    let c = instance();
    let mut bad = bytes.clone();
    let last = bad.len() - 1;
    bad[last] ^= 0xff;
    let mut sc: State = null_mut();
    assert_eq!(c.deserialize(&bad, &mut sc), ERROR);
    let c = instance();
    assert_eq!(c.deserialize(&bytes[..bytes.len() - 1], &mut sc), ERROR);
    assert_eq!(a.free_state(&mut s), OK);
    assert!(s.is_null());
    assert_eq!(b.free_state(&mut sb), OK);
}

/// Issue 21: `pelvis.psi = 1e308` gave `hip.torque_z = -inf` with fmi2OK. Every input and
/// gain is bounded now (refused naming it), and at the extremes of every bound the torque is
/// finite.
#[test]
fn inputs_and_gains_are_bounded_and_the_torque_is_never_infinite() {
    for (name, value) in [
        ("pelvis.psi", 1e308),
        ("reference.psi", 1e306),
        ("pelvis.theta_dot", -1e300),
        ("hip.torque_needed_x", 1e300),
        ("gain.kp_psi", 1e300),
        ("gain.kd_phi", 1e300),
    ] {
        let i = instance();
        i.init(0.0, None);
        assert_eq!(i.set_reals_by(&[name], &[value]), ERROR, "{name} = {value}");
        let e = i.last_error();
        assert!(
            e.contains(name) && (e.contains("maximum") || e.contains("minimum")),
            "{e}"
        );
    }
    // Every gain at its maximum, every input at the bound that adds to the torque.
    let i = instance();
    i.init(0.0, None);
    let mut names = Vec::new();
    let mut vals = Vec::new();
    for n in ["gain.kp_", "gain.kd_"] {
        for a in ANGLES {
            names.push(format!("{n}{a}"));
            vals.push(if n == "gain.kp_" { 1e6 } else { 1e5 });
        }
    }
    for (prefix, suffix, bound) in [
        ("reference.", "", 4.0 * std::f64::consts::PI),
        ("pelvis.", "", -4.0 * std::f64::consts::PI),
        ("reference.", "_dot", 1000.0),
        ("pelvis.", "_dot", -1000.0),
    ] {
        for n in self::names(prefix, suffix) {
            names.push(n);
            vals.push(bound);
        }
    }
    for x in ["x", "y", "z"] {
        names.push(format!("hip.torque_needed_{x}"));
        vals.push(1e4);
    }
    assert_eq!(
        i.set_reals_by(&strs(&names), &vals),
        OK,
        "{:?}",
        i.messages()
    );
    let (s, tau) = i.get_reals_by(&["hip.torque_x", "hip.torque_y", "hip.torque_z"]);
    assert_eq!(s, OK);
    assert!(tau.iter().all(|t| t.is_finite()), "{tau:?}");
}
