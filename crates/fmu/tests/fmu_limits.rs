//! "Nothing absurd gets in, nothing hangs": one test per defect of the FMU's limits, through
//! the C ABI of the packaged FMU. The calls that used to hang run in a child process under a
//! watchdog (`with_watchdog`), which only catches a hang; each child asserts on the statuses
//! and messages, never on wall time.

mod support;

use fmi_glue::fmi2::Func;
use fmi_glue::mode::Function;
use fmi_glue::Mode;
use std::time::Duration;
use support::*;

/// Far longer than any of these children needs (< 1 s), far shorter than the old hangs.
const WATCHDOG: Duration = Duration::from_secs(120);

#[test]
fn start_time_5e16_is_refused_and_nothing_hangs() {
    with_watchdog(
        "start_time_5e16_is_refused_and_nothing_hangs",
        WATCHDOG,
        || {
            let i = fmu().instance("far");
            let s = i.setup(5e16, None);
            if s == OK {
                // The old FMU accepted it; this step never returned.
                i.enter_init();
                i.exit_init();
                i.do_step(5e16, 10.0);
            }
            assert_eq!(s, ERROR, "{:?}", i.messages());
            let e = i.last_error();
            assert!(
                e.contains("startTime = 50000000000000000 s")
                    && e.contains("[-1000000, 1000000] s"),
                "{e}"
            );
        },
    );
}

#[test]
fn start_time_minus_1e17_is_refused_and_nothing_hangs() {
    with_watchdog(
        "start_time_minus_1e17_is_refused_and_nothing_hangs",
        WATCHDOG,
        || {
            let i = fmu().instance("past");
            let s = i.setup(-1e17, None);
            if s == OK {
                i.enter_init();
                i.exit_init();
                i.do_step(-1e17, 0.01);
            }
            assert_eq!(s, ERROR, "{:?}", i.messages());
            assert!(i.last_error().contains("startTime = -100000000000000000 s"));
            // The edge of the range is fine, and a step may not leave it.
            let j = fmu().instance("edge");
            j.init(1e6 - 0.5, None);
            assert_eq!(j.do_step(1e6 - 0.5, 0.25), OK, "{:?}", j.messages());
            assert_eq!(j.do_step(1e6 - 0.25, 0.5), ERROR);
            assert!(j.last_error().contains("outside the admissible range"));
            let k = fmu().instance("stop");
            assert_eq!(k.setup(0.0, Some(1e7)), ERROR);
            assert!(k.last_error().contains("stopTime = 10000000 s"));
        },
    );
}

#[test]
fn a_step_needing_1e9_rk4_steps_is_refused_before_any_work() {
    with_watchdog(
        "a_step_needing_1e9_rk4_steps_is_refused_before_any_work",
        WATCHDOG,
        || {
            let i = fmu().instance("long");
            assert_eq!(i.set_real_by("solver.max_step", 1e-6), OK);
            i.init(0.0, None);
            let theta = i.real("pelvis.theta");
            assert_eq!(i.do_step(0.0, 1000.0), ERROR, "{:?}", i.messages());
            let e = i.last_error();
            assert!(
                e.contains("communicationStepSize = 1000 s")
                    && e.contains("solver.max_step = 0.000001 s")
                    && e.contains("allowed step sizes are (0, "),
                "{e}"
            );
            // Nothing was done: the time and the state are those before the call.
            assert_eq!(i.real("time"), 0.0);
            assert_eq!(i.real("pelvis.theta"), theta);
            // A step within the budget (≈ 0.2 s at this max_step) is taken.
            let j = fmu().instance("short");
            assert_eq!(j.set_real_by("solver.max_step", 1e-6), OK);
            j.init(0.0, None);
            assert_eq!(j.do_step(0.0, 0.05), OK, "{:?}", j.messages());
        },
    );
}

#[test]
fn logging_is_capped_per_call() {
    let i = fmu().logging_instance("chatty");
    // The default run diverges (60°) after ≈ 66 s; with 1 s strides and the widest limit it
    // walks ≈ 136 s.
    assert_eq!(i.set_real_by("gait.stride_time", 1.0), OK);
    assert_eq!(
        i.set_real_by("solver.divergence_limit", 85f64.to_radians()),
        OK
    );
    i.init(0.0, None);
    let before = i.messages().len();
    // 120 s: 240 stance switches, each one logEvents message.
    assert_eq!(
        i.do_step(0.0, 120.0),
        OK,
        "{:?}",
        &i.messages()[i.messages().len() - 3..]
    );
    let msgs = &i.messages()[before..];
    assert!(msgs.len() <= 101, "{} messages in one call", msgs.len());
    let last = msgs.last().unwrap();
    assert!(
        last.text
            .contains("more messages suppressed (at most 100 messages per call)"),
        "{last:?}"
    );
    let n: usize = last
        .text
        .trim_start_matches("fmi2DoStep: ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let switches = msgs
        .iter()
        .filter(|m| m.text.contains("stance switch"))
        .count();
    // Every switch of the 100 s was counted: shown or suppressed.
    let half = 0.5 * i.real("gait.stride_time");
    let expected = (120.0 / half).round() as usize;
    assert_eq!(expected, 240);
    assert_eq!(switches + n, expected, "{switches} shown, {n} suppressed");
    // The cap is per call: the next call logs again.
    let before = i.messages().len();
    assert_eq!(i.do_step(120.0, 0.8), OK);
    assert!(i.messages()[before..]
        .iter()
        .any(|m| m.text.contains("stance switch")));
}

/// A state of an initialized instance after a few steps, serialized, with the instance.
/// (Steps of 0.0123 s: the time, ≈ 0.3075 s, is no other value of the state.)
fn stepped_state(name: &str) -> (Inst, Vec<u8>) {
    let i = fmu().instance(name);
    i.init(0.0, None);
    for _ in 0..25 {
        assert_eq!(i.do_step(i.real("time"), 0.0123), OK);
    }
    let mut s: State = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    let bytes = i.serialize(s);
    assert_eq!(i.free_state(&mut s), OK);
    (i, bytes)
}

#[test]
fn a_state_with_nan_in_a_pelvis_angle_is_refused() {
    let (i, bytes) = stepped_state("nan");
    let theta = i.real("pelvis.theta");
    let (forged, n) = replace_f64(&bytes, theta, f64::NAN);
    assert_eq!(n, 1, "pelvis.theta occurs once in the state");
    let forged = rechecksum(forged);
    let j = fmu().instance("victim");
    let mut s: State = std::ptr::null_mut();
    let status = j.deserialize(&forged, &mut s);
    let e = j.last_error();
    assert_eq!(status, ERROR, "{:?}", j.messages());
    assert!(
        e.contains("pelvis.theta") && e.contains("non-finite"),
        "{e}"
    );
    // The untouched state is accepted, with a recomputed checksum too.
    let k = fmu().instance("fine");
    assert_eq!(k.deserialize(&rechecksum(bytes), &mut s), OK);
    assert_eq!(k.set_state(s), OK);
    assert_eq!(k.real("pelvis.theta"), theta);
}

#[test]
fn a_state_at_minus_1e17_s_is_refused_and_nothing_hangs() {
    with_watchdog(
        "a_state_at_minus_1e17_s_is_refused_and_nothing_hangs",
        WATCHDOG,
        || {
            let (i, bytes) = stepped_state("time");
            let (forged, n) = replace_f64(&bytes, i.real("time"), -1e17);
            assert!(n >= 2, "the time occurs in the state and the simulator");
            let j = fmu().instance("victim");
            let mut s: State = std::ptr::null_mut();
            let status = j.deserialize(&rechecksum(forged), &mut s);
            if status == OK {
                // The old FMU accepted it; this step never returned.
                j.set_state(s);
                j.do_step(-1e17, 0.01);
            }
            assert_eq!(status, ERROR);
            let e = j.last_error();
            assert!(
                e.contains("-100000000000000000 s") && e.contains("admissible range"),
                "{e}"
            );
        },
    );
}

#[test]
fn a_state_of_another_version_is_refused_naming_both() {
    let (_i, bytes) = stepped_state("versions");
    let j = fmu().instance("reader");
    let mut s: State = std::ptr::null_mut();
    // Snapshot version (bytes 12..16) newer, then older, than this FMU's.
    let ours = pelvic_fmu::snapshot::STATE_VERSION;
    for (v, word) in [(ours + 1, "newer"), (ours - 1, "older")] {
        let mut b = bytes.clone();
        b[12..16].copy_from_slice(&v.to_le_bytes());
        assert_eq!(j.deserialize(&b, &mut s), ERROR);
        let e = j.last_error();
        assert!(
            e.contains(&format!(
                "serialized state version {v} is {word} than this FMU's state version {ours}"
            )),
            "{e}"
        );
        assert_eq!(j.reset(), OK);
    }
    // Framing format 1 (before the version field existed).
    let mut b = bytes.clone();
    b[8..12].copy_from_slice(&1u32.to_le_bytes());
    assert_eq!(j.deserialize(&b, &mut s), ERROR);
    assert!(j
        .last_error()
        .contains("format 1 is older than this FMU's format 2"));
}

/// docs/FMU.md lists exactly the functions the FMU accepts after an `fmi2Error`.
#[test]
fn docs_list_the_calls_allowed_after_an_error() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/FMU.md"))
        .expect("docs/FMU.md");
    let doc = doc.split_whitespace().collect::<Vec<_>>().join(" ");
    let start = doc
        .find("after it only these are accepted:")
        .expect("the sentence on the error state");
    let end = start + doc[start..].find('.').expect("its end");
    let listed: std::collections::BTreeSet<&str> = doc[start..end]
        .split('`')
        .filter(|w| w.starts_with("fmi2"))
        .collect();
    let allowed: std::collections::BTreeSet<&str> = Func::ALL
        .iter()
        .filter(|f| f.allowed_in(Mode::Error, fmi_glue::Interface::CoSimulation))
        .map(|f| f.name())
        .collect();
    assert_eq!(listed, allowed);
    // And the FMU does accept them: a few through the C ABI.
    let i = fmu().instance("err");
    assert_eq!(i.do_step(0.0, 0.1), ERROR);
    assert_eq!(i.get_real(&[fmu().vr("time")]).0, OK);
    let mut s: State = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut s), OK);
    assert_eq!(i.free_state(&mut s), OK);
    assert_eq!(i.reset(), OK);
}
