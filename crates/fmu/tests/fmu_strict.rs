//! A strict master's view of PelvicAssist.fmu (fmusim stops on any status but fmi2OK): the
//! default experiment (Table 2, ability 0) and every committed study optimum
//! (docs/study/*.design.json) through the C ABI in 1 ms steps over 10 gait cycles. Every step
//! returns fmi2OK, except that a design which diverges within the 10 cycles (by the library's
//! own simulator) ends with one fmi2Discard; the stance leg's out-of-reach message is logged
//! once, never returned as a status; the ground reaction stays below 3 body weights.

#[path = "../../core/tests/common/mod.rs"]
mod common;
mod support;

use pelvic_core::model::{Design, Model};
use pelvic_core::sim::{SimConfig, SimContext, Simulator};
use support::*;

const H_S: f64 = 1e-3;

fn cases() -> Vec<(String, Design, f64)> {
    let mut out = vec![("table2 (the default)".to_string(), Design::table2(), 0.0)];
    let study = common::study_designs();
    // Paper and periodic objectives, and the stable one without and with dampers.
    assert_eq!(study.len(), 20, "the study's twenty optima");
    out.extend(study);
    out
}

/// Whether the library's simulator runs `design` through 10 cycles without diverging.
fn lasts_ten_cycles(design: &Design, ability: f64) -> bool {
    let ctx = SimContext::new(Model::default_model(), SimConfig::default(), false).unwrap();
    let ten = 10.0 * ctx.model.period();
    let mut sim = Simulator::new(ctx, design, ability, 0.0).unwrap();
    sim.advance_to(ten).is_ok()
}

#[test]
fn every_step_of_ten_cycles_returns_ok_or_ends_in_one_discard() {
    let model = Model::default_model();
    let bw = model.body_weight_n();
    let steps = (10.0 * model.period() / H_S).round() as usize;
    let grf: Vec<Vr> = ["x", "y", "z"]
        .iter()
        .map(|a| fmu().vr(&format!("stance.ground_reaction_{a}")))
        .collect();
    let mut lasting = 0;
    for (name, design, ability) in cases() {
        let inst = fmu().instance(&name);
        for (key, value) in design.structured_values() {
            assert_eq!(inst.set_real_by(&key, value), OK, "{name}: {key}");
        }
        assert_eq!(inst.set_real_by("subject.ability", ability), OK);
        inst.init(0.0, Some(steps as f64 * H_S));
        let lasts = lasts_ten_cycles(&design, ability);
        lasting += usize::from(lasts);
        let mut done = steps;
        let mut max_grf = 0.0f64;
        for k in 0..steps {
            let status = inst.do_step(k as f64 * H_S, H_S);
            if status == DISCARD && !lasts {
                done = k;
                break;
            }
            assert_eq!(status, OK, "{name}: step {k}: {:?}", inst.messages());
            let (s, f) = inst.get_real(&grf);
            assert_eq!(s, OK);
            max_grf = max_grf.max(f.iter().map(|x| x * x).sum::<f64>().sqrt());
        }
        assert_eq!(
            done == steps,
            lasts,
            "{name}: the FMU and the library disagree"
        );
        let reach: Vec<Msg> = inst
            .messages()
            .into_iter()
            .filter(|m| m.text.contains("the stance leg cannot reach"))
            .collect();
        assert!(reach.len() <= 1, "{name}: {reach:?}");
        assert!(reach
            .iter()
            .all(|m| m.status == OK && m.category == "logStatusWarning"));
        assert!(max_grf < 3.0 * bw, "{name}: |GRF| up to {max_grf} N");
        eprintln!(
            "{name:30} {} steps of 1 ms, all fmi2OK{}; max |GRF| {max_grf:.0} N; {}",
            done,
            if lasts { "" } else { ", then fmi2Discard" },
            if reach.is_empty() {
                "always within reach"
            } else {
                "reach message logged once"
            }
        );
        if lasts {
            assert_eq!(inst.terminate(), OK);
        }
    }
    assert!(
        lasting >= 5,
        "Table 2 and the four periodic optima last 10 cycles"
    );
}
