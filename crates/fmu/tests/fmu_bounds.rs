//! Every number the pelvis FMU takes is bounded (issue 21): the gait reference's Fourier
//! coefficients (`gait.series.*`) carry the quantity table's min/max, the inputs have physical
//! bounds named in the refusal, and an FMI 2.0 Boolean other than 0/1 is refused with
//! fmi2Error. Through the C ABI of the packaged FMU.

mod support;

use support::*;

#[test]
fn every_gait_coefficient_is_bounded_as_the_quantity_table_says() {
    let f = fmu();
    let series: Vec<String> = f
        .vars
        .iter()
        .filter(|v| v.name.starts_with("gait.series."))
        .map(|v| v.name.clone())
        .collect();
    assert_eq!(series.len(), 588);
    let i = f.instance("edges");
    assert_eq!(i.setup(0.0, None), OK);
    for name in &series {
        // COM excursions (m) within ±1 m, angles (rad) within ±π; a harmonic's coefficient
        // within twice the signal's bound, the mean within it.
        let bound = if name.starts_with("gait.series.com_") {
            1.0
        } else {
            std::f64::consts::PI
        };
        let b = if name.ends_with(".a0") {
            bound
        } else {
            2.0 * bound
        };
        for edge in [-b, b] {
            assert_eq!(
                i.set_real_by(name, edge),
                OK,
                "{name} = {edge}: {}",
                i.last_error()
            );
            // Refused: the instance goes to the Error state; fmi2Reset brings it back.
            assert_eq!(
                i.set_real_by(name, edge * (1.0 + 1e-9)),
                ERROR,
                "{name} beyond {edge}"
            );
            assert_eq!(i.reset(), OK);
            assert_eq!(i.setup(0.0, None), OK);
        }
    }
}

#[test]
fn an_absurd_gait_coefficient_is_refused_naming_it() {
    for (name, value) in [
        ("gait.series.knee_flexion.a0", 1e5),
        ("gait.series.psi_d.a0", 1e308),
        ("gait.series.com_z.b[3]", -3.0),
    ] {
        let i = fmu().instance("coef");
        assert_eq!(i.setup(0.0, None), OK);
        assert_eq!(i.set_real_by(name, value), ERROR, "{name} = {value}");
        let e = i.last_error();
        assert!(
            e.contains(name) && (e.contains("maximum") || e.contains("minimum")),
            "{e}"
        );
    }
}

#[test]
fn absurd_inputs_are_refused_naming_the_input() {
    let i = fmu().instance("inputs");
    i.init(0.0, None);
    for (name, value) in [
        ("input.hip_torque_x", 1e308),
        ("input.hip_torque_z", -1e308),
        ("input.support_force", 1e308),
        ("input.hip_torque_y", 1e5),
    ] {
        assert_eq!(i.set_real_by(name, value), ERROR, "{name} = {value}");
        let e = i.last_error();
        assert!(e.contains(name), "{e}");
        assert_eq!(i.reset(), OK);
        i.init(0.0, None);
    }
    // Within the bounds: accepted, and the step runs.
    assert_eq!(i.set_real_by("input.hip_torque_x", 5.0), OK);
    assert_eq!(i.set_real_by("input.support_force", -50.0), OK);
    assert_eq!(i.do_step(0.0, 0.01), OK, "{:?}", i.messages());
}

#[test]
fn a_boolean_other_than_0_or_1_is_refused() {
    let f = fmu();
    let vr = f.vr("subject.upper_body_inertia");
    for bad in [2, -1, i32::MAX] {
        let i = f.instance("bool");
        assert_eq!(i.setup(0.0, None), OK);
        assert_eq!(i.set_boolean(&[vr], &[bad]), ERROR, "{bad}");
        assert!(
            i.last_error().contains("fmi2True (1)"),
            "{}",
            i.last_error()
        );
        // Nothing was set: still false.
        assert_eq!(i.get_boolean(&[vr]), (OK, vec![0]));
    }
    let i = f.instance("bool-ok");
    assert_eq!(i.setup(0.0, None), OK);
    assert_eq!(i.set_boolean(&[vr], &[1]), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.get_boolean(&[vr]), (OK, vec![1]));
}
