//! Export, import, fit: the reference fitted from the OpenSim trial, written as an OpenSim
//! motion in gait2392 coordinates (the reference pelvis motion and prescribed legs over two
//! strides) and read back as a trial, gives the same reference within the fit residual.

use pelvic_core::case::Case;
use pelvic_core::model::gait_params::all_signal_names;
use pelvic_core::trial::export::{labels, motion_row};
use pelvic_core::trial::{fit_trial, FootEvents, Storage, TrialOptions};
use std::path::Path;

fn read(name: &str) -> Storage {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/raw/opensim")
        .join(name);
    Storage::parse(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn opts(symmetric: bool) -> TrialOptions {
    TrialOptions {
        file: "x.mot".into(),
        events: "test".into(),
        symmetric,
        height_m: 1.74,
        harmonics: 8,
    }
}

#[test]
fn an_exported_reference_reads_back_as_the_same_reference() {
    for symmetric in [false, true] {
        let hs = FootEvents::from_grf(&read("subject01_walk1_grf.mot"), 20.0)
            .unwrap()
            .right_s;
        let coeffs = fit_trial(&read("subject01_walk1_ik.mot"), &hs, &opts(symmetric)).unwrap();
        let src = coeffs.source.clone().unwrap();
        let case = Case {
            stride_time_s: src.stride_time_s,
            belt_speed_m_s: src.speed_m_s,
            reference: Some(coeffs.clone()),
            ..Case::default()
        };
        let model = case.model().unwrap();
        let t = case.stride_time_s;
        let rows: Vec<Vec<f64>> = (0..=240)
            .map(|i| {
                let ti = 2.0 * t * i as f64 / 240.0;
                motion_row(&model, &case, ti, &model.gait.sample(ti).q_d)
            })
            .collect();
        let text = Storage::to_text("round trip", true, &labels(), &rows);
        let back = fit_trial(
            &Storage::parse(&text).unwrap(),
            &[0.0, t, 2.0 * t],
            &opts(symmetric),
        )
        .unwrap();
        let bsrc = back.source.as_ref().unwrap();
        assert_eq!(bsrc.strides_s.len(), 2);
        assert!((bsrc.stride_time_s - t).abs() < 1e-9);
        for name in all_signal_names() {
            let (Some(a), Some(b)) = (coeffs.signals.get(name), back.signals.get(name)) else {
                assert_eq!(symmetric, name.starts_with("left"), "{name}");
                continue;
            };
            let (a, b) = (a.series.truncated(8), b.series.truncated(8));
            let worst = (0..100)
                .map(|i| (a.value(i as f64 / 100.0) - b.value(i as f64 / 100.0)).abs())
                .fold(0.0, f64::max);
            // The residual against the trial itself, and never more than 1 mrad (or 1 mm):
            // a symmetrised fit is far from the asymmetric trial, not from its own export.
            let residual = src.residual_rms[name].min(1e-3);
            eprintln!("{name} (symmetric {symmetric}): round trip {worst:.2e}, fit residual {residual:.2e}");
            assert!(
                worst <= residual,
                "{name}: {worst} > the fit residual {residual}"
            );
        }
    }
}
