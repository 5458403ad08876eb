//! The glue with a second, minimal model (a first-order lag y' = (u − y)/τ): its XML, the
//! value-reference dispatch, the guard and FMU states work without any pelvis code.

mod lag;

use fmi_glue::fmi2::Func;
use fmi_glue::fmu_state::{deserialize_state, serialize_state};
use fmi_glue::{Category, Family, FmuModel, Instance, Mode, Status};
use lag::Lag;

fn instance() -> Instance<Lag> {
    Instance::new("toy", Box::new(|_, _, _| {}), false)
}

#[test]
fn xml_is_escaped_and_structured() {
    let xml = Lag::description().xml();
    assert!(xml.starts_with(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription\n  fmiVersion=\"2.0\"\n"
    ));
    assert!(xml.contains(&format!("  guid=\"{}\"", Lag::description().guid())));
    assert!(xml.contains(r#"description="the &lt;tau&gt; &amp; more""#));
    assert!(xml.contains(r#"<Real unit="s" min="0.1" start="1.0"/>"#));
    assert!(xml.contains(r#"<Unknown index="4" dependencies=""/>"#));
    assert!(xml.ends_with("</fmiModelDescription>\n"));
    // FMI 2.0's schema wants at least one SimpleType in a TypeDefinitions element: a model
    // without enumerations writes none.
    assert!(!xml.contains("TypeDefinitions"));
}

#[test]
fn dispatch_guard_and_states() {
    let mut i = instance();
    assert!(i
        .set_values(Family::Real, &[1], &[0.05])
        .unwrap_err()
        .to_string()
        .contains("below its minimum"));
    assert!(i
        .set_values(Family::Real, &[3], &[1.0])
        .unwrap_err()
        .to_string()
        .contains("is an output"));
    assert!(matches!(
        i.set_values(Family::Real, &[1], &[0.05]).unwrap_err(),
        fmi_glue::Error::BelowMinimum { vr: 1, value, min, unit: Some("s"), .. }
            if value == 0.05 && min == 0.1
    ));
    assert!(matches!(
        i.get_values(Family::Boolean, &[1], |_, _| {}).unwrap_err(),
        fmi_glue::Error::WrongType {
            vr: 1,
            given: "Float64",
            expected: Family::Boolean,
            ..
        }
    ));
    i.set_values(Family::Real, &[1, 2], &[0.5, 2.0]).unwrap();
    assert_eq!(
        i.call(Func::DoStep, String::new, |i| i.do_step(0.0, 0.1)),
        Status::Error,
        "DoStep before initialization is an illegal call"
    );
    i.reset().unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    assert_eq!(i.mode(), Mode::StepComplete);
    assert!(i
        .set_values(Family::Real, &[1], &[2.0])
        .unwrap_err()
        .to_string()
        .contains("fixed parameter"));
    i.do_step(0.0, 0.1).unwrap();
    let bytes = serialize_state::<Lag>(&i.capture_state());
    let back = deserialize_state::<Lag>(&bytes).unwrap();
    let mut y = 0.0;
    i.get_values(Family::Real, &[3], |_, v| y = v).unwrap();
    let mut j = instance();
    j.restore_state(&back).unwrap();
    assert_eq!(j.mode(), Mode::StepComplete);
    let mut y2 = f64::NAN;
    j.get_values(Family::Real, &[3], |_, v| y2 = v).unwrap();
    assert_eq!(y.to_bits(), y2.to_bits());
    let mut bad = bytes.clone();
    bad[0] ^= 1;
    assert!(deserialize_state::<Lag>(&bad)
        .unwrap_err()
        .to_string()
        .contains("bad magic"));
}

/// Any model gets the glue's cap: a call that logs 10 000 messages passes on
/// `MAX_MESSAGES_PER_CALL`, then one "N more messages suppressed", then the error's own
/// message; the next call logs again. Withheld messages are never formatted.
#[test]
fn messages_per_call_are_capped() {
    use fmi_glue::instance::MAX_MESSAGES_PER_CALL;
    use std::cell::{Cell, RefCell};
    use std::rc::Rc;
    let log: Rc<RefCell<Vec<(Status, String)>>> = Rc::default();
    let l = log.clone();
    let mut i: Instance<Lag> = Instance::new(
        "chatty",
        Box::new(move |s, _, t| l.borrow_mut().push((s, t.to_string()))),
        true,
    );
    let formatted = Rc::new(Cell::new(0u32));
    let f = formatted.clone();
    let status = i.call(Func::SetupExperiment, String::new, |i| {
        for k in 0..10_000 {
            i.debug(Category::Events, || {
                f.set(f.get() + 1);
                format!("event {k}")
            });
        }
        i.report(Status::Warning, Category::StatusWarning, "a warning");
        Err(fmi_glue::Error::NoStepToCancel)
    });
    assert_eq!(status, Status::Error);
    let cap = MAX_MESSAGES_PER_CALL as usize;
    {
        let log = log.borrow();
        // The call line, cap − 1 events, the summary, the error.
        assert_eq!(log.len(), cap + 2, "{:?}", &log[log.len() - 3..]);
        assert_eq!(formatted.get() as usize, cap - 1);
        assert_eq!(
            log[cap].1,
            format!(
                "fmi2SetupExperiment: {} more messages suppressed (at most {cap} messages per \
                 call)",
                10_000 - (cap - 1) + 1
            )
        );
        assert_eq!(log[cap + 1].0, Status::Error);
        assert!(
            log[cap + 1].1.contains("no step to cancel"),
            "{:?}",
            log[cap + 1]
        );
    }
    log.borrow_mut().clear();
    assert_eq!(
        i.call(Func::Reset, String::new, |i| {
            i.debug(Category::Events, || "after".into());
            i.reset()
        }),
        Status::Ok
    );
    assert_eq!(log.borrow().len(), 2, "{:?}", log.borrow());
    assert_eq!(i.context().suppressed_this_call(), 0);
}
