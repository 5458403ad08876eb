//! The committed Fourier coefficients reproduce the shared gait data within their stated
//! residuals, and the analytic derivatives agree with finite differences.

use pelvic_core::model::fourier::FourierSeries;
use pelvic_core::model::gait::{
    GaitCoefficients, GaitReference, EMBEDDED_COEFFICIENTS, SIGNAL_NAMES,
};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The workspace root (this package lives in `<root>/tools/fit_gait`).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The raw gait curves committed in the repository (`data/raw/gait-data`, with provenance).
fn gait_data_dir() -> PathBuf {
    root().join("data/raw/gait-data")
}

fn read_csv(path: &std::path::Path) -> HashMap<String, Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let mut cols: HashMap<String, Vec<f64>> = header.iter().map(|h| (h.clone(), vec![])).collect();
    for l in lines.filter(|l| !l.is_empty()) {
        for (h, v) in header.iter().zip(l.split(',')) {
            cols.get_mut(h).unwrap().push(v.parse().unwrap());
        }
    }
    cols
}

fn coefficients() -> GaitCoefficients {
    serde_json::from_str(EMBEDDED_COEFFICIENTS).unwrap()
}

#[test]
fn committed_coefficients_reproduce_the_data_within_the_stated_residual() {
    let data = read_csv(&gait_data_dir().join("chosen_trajectories_101.csv"));
    let coeffs = coefficients();
    let deg = std::f64::consts::PI / 180.0;
    let mean = |v: &[f64]| v[..100].iter().sum::<f64>() / 100.0;
    let tilt_mean = mean(&data["pelvis_tilt_deg_sym"]);
    let tilt_data_mean = mean(&data["pelvis_tilt_deg"]);
    // Angles are taken from the data directly (independently of the fitting tool's code path).
    let expected: Vec<(&str, Vec<f64>)> = vec![
        (
            "psi_d_rad",
            data["pelvis_rotation_deg_sym"]
                .iter()
                .map(|v| v * deg)
                .collect(),
        ),
        (
            "theta_d_rad",
            data["pelvis_obliquity_deg_sym"]
                .iter()
                .map(|v| -v * deg)
                .collect(),
        ),
        (
            "phi_d_rad",
            data["pelvis_tilt_deg_sym"]
                .iter()
                .map(|v| -(v - tilt_mean) * deg)
                .collect(),
        ),
        (
            "hip_flexion_rad",
            data["hip_flexion_deg"]
                .iter()
                .map(|v| (v - tilt_data_mean) * deg)
                .collect(),
        ),
        (
            "hip_adduction_rad",
            data["hip_adduction_deg"].iter().map(|v| v * deg).collect(),
        ),
        (
            "knee_flexion_rad",
            data["knee_flexion_deg"].iter().map(|v| v * deg).collect(),
        ),
    ];
    for (name, samples) in expected {
        let sig = &coeffs.signals[name];
        for res in &sig.residuals {
            let s = sig.series.truncated(res.harmonics);
            let errs: Vec<f64> = (0..=100)
                .map(|i| s.value(i as f64 / 100.0) - samples[i])
                .collect();
            let max = errs.iter().fold(0.0f64, |m, e| m.max(e.abs()));
            let rms = (errs.iter().map(|e| e * e).sum::<f64>() / 101.0).sqrt();
            assert!(
                max <= res.max * (1.0 + 1e-9) + 1e-12,
                "{name} with {} harmonics: max {max} > stated {}",
                res.harmonics,
                res.max
            );
            assert!(
                rms <= res.rms * (1.0 + 1e-9) + 1e-12,
                "{name}: rms {rms} > stated {}",
                res.rms
            );
        }
        // The default 8 harmonics follow the curve closely (the data are smooth means).
        let r8 = sig.residuals.iter().find(|r| r.harmonics == 8).unwrap();
        assert!(
            r8.max < 0.3 * deg * 6.0,
            "{name}: 8-harmonic residual {} rad",
            r8.max
        );
    }
    // The contralateral columns are the right-leg curves half a cycle later: the left leg.
    let knee = &coeffs.signals["knee_flexion_rad"].series;
    for (i, contra) in data["contra_knee_flexion_deg"].iter().take(100).enumerate() {
        let left = knee.value(i as f64 / 100.0 + 0.5);
        assert!((left - contra * deg).abs() < 0.02, "row {i}");
    }
}

#[test]
fn com_shapes_are_symmetrised_scaled_and_right_during_right_stance() {
    let coeffs = coefficients();
    let p2p = |name: &str| {
        let s = &coeffs.signals[name].series;
        let v: Vec<f64> = (0..100).map(|i| s.value(i as f64 / 100.0)).collect();
        (
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min),
            v,
        )
    };
    for (name, want) in [("com_x_m", 0.070), ("com_y_m", 0.018), ("com_z_m", 0.025)] {
        let (got, _) = p2p(name);
        // Peak-to-peak of the samples is exact; the fitted series differs by the residual.
        assert!(
            (got - want).abs() < 0.0025,
            "{name}: peak-to-peak {got} m, want {want} m"
        );
    }
    let (_, x) = p2p("com_x_m");
    assert!(
        x[..50].iter().sum::<f64>() > 0.0,
        "COM must lie to the right during right stance"
    );
    let sx = &coeffs.signals["com_x_m"].series;
    let sz = &coeffs.signals["com_z_m"].series;
    for i in 0..20 {
        let s = i as f64 / 20.0;
        assert!(
            (sx.value(s + 0.5) + sx.value(s)).abs() < 1e-12,
            "ML not odd over a half cycle"
        );
        assert!(
            (sz.value(s + 0.5) - sz.value(s)).abs() < 1e-12,
            "vertical not T/2-periodic"
        );
    }
}

#[test]
fn analytic_derivatives_match_finite_differences() {
    let g = GaitReference::embedded(8, 1.44, 0.6).unwrap();
    let h = 1e-5;
    for k in 0..25 {
        let t = 0.0577 * k as f64;
        let (a, b, c) = (g.sample(t - h), g.sample(t), g.sample(t + h));
        let check = |name: &str, p: [f64; 3], v: [f64; 3], acc: [f64; 3]| {
            let fd_v = (p[2] - p[0]) / (2.0 * h);
            let fd_a = (v[2] - v[0]) / (2.0 * h);
            assert!(
                (fd_v - v[1]).abs() <= 1e-6 * v[1].abs().max(1e-3),
                "{name} velocity at t={t}: {fd_v} vs {}",
                v[1]
            );
            assert!(
                (fd_a - acc[1]).abs() <= 1e-6 * acc[1].abs().max(1e-2),
                "{name} acceleration at t={t}"
            );
        };
        for j in 0..3 {
            check(
                "com",
                [a.r_g[j], b.r_g[j], c.r_g[j]],
                [a.v_g[j], b.v_g[j], c.v_g[j]],
                [a.a_g[j], b.a_g[j], c.a_g[j]],
            );
            check(
                "angle",
                [a.q_d[j], b.q_d[j], c.q_d[j]],
                [a.qd_d[j], b.qd_d[j], c.qd_d[j]],
                [a.qdd_d[j], b.qdd_d[j], c.qdd_d[j]],
            );
        }
        let legs = |s: &pelvic_core::model::gait::GaitSample| {
            [s.left.flexion, s.left.adduction, s.left.knee, s.right.knee]
        };
        for j in 0..4 {
            let (pa, pb, pc) = (legs(&a)[j], legs(&b)[j], legs(&c)[j]);
            check(
                "leg",
                [pa.p, pb.p, pc.p],
                [pa.v, pb.v, pc.v],
                [pa.a, pb.a, pc.a],
            );
        }
    }
}

#[test]
fn truncation_equals_a_refit_with_fewer_harmonics() {
    // Equispaced samples over one period: the least-squares fit with n harmonics is the
    // first n harmonics of a longer fit (orthogonality), so the harmonic count is a
    // run-time choice on committed coefficients.
    let s: Vec<f64> = (0..100).map(|i| i as f64 / 100.0).collect();
    let y: Vec<f64> = s
        .iter()
        .map(|&x| (x * 9.0).sin() + 0.3 * (x * 40.0).cos() + x * x)
        .collect();
    let long = FourierSeries::fit(&s, &y, 24).unwrap();
    let short = FourierSeries::fit(&s, &y, 8).unwrap();
    let tr = long.truncated(8);
    assert!((tr.a0 - short.a0).abs() < 1e-12);
    for k in 0..8 {
        assert!((tr.a[k] - short.a[k]).abs() < 1e-12 && (tr.b[k] - short.b[k]).abs() < 1e-12);
    }
    assert!(
        FourierSeries::fit(&s[..10], &y[..10], 8).is_none(),
        "underdetermined fit must be refused"
    );
}

#[test]
fn every_signal_is_present_and_the_harmonic_count_is_validated() {
    let c = coefficients();
    for n in SIGNAL_NAMES {
        assert!(c.signals.contains_key(n), "missing {n}");
    }
    assert!(GaitReference::embedded(0, 1.44, 0.6).is_err());
    assert!(GaitReference::embedded(25, 1.44, 0.6).is_err());
    assert!(GaitReference::embedded(8, -1.0, 0.6).is_err());
    assert!(GaitReference::embedded(6, 1.44, 0.6).unwrap().harmonics() == 6);
}

#[test]
fn the_fitting_tool_reproduces_the_committed_file() {
    let out = std::env::temp_dir().join(format!("pelvic-fit-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_fit_gait"))
        .arg(gait_data_dir())
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let fresh: GaitCoefficients =
        serde_json::from_str(&std::fs::read_to_string(out.join("gait_reference.json")).unwrap())
            .unwrap();
    assert_eq!(
        fresh,
        coefficients(),
        "data/gait_reference.json is stale: run `cargo run -p fit_gait`"
    );
    let band = std::fs::read_to_string(out.join("normal_band.csv")).unwrap();
    let committed = std::fs::read_to_string(root().join("data/normal_band.csv")).unwrap();
    assert_eq!(band, committed, "data/normal_band.csv is stale");
    let _ = std::fs::remove_dir_all(out);
}

/// The per-subject references of `data/subjects/` (written by the tool from the subjects' own
/// curves in `data/raw/gait-data/fukuchi2018_subset/`).
fn subject_references() -> Vec<(String, GaitCoefficients)> {
    let dir = root().join("data/subjects");
    let mut v: Vec<(String, GaitCoefficients)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (
                p.file_stem().unwrap().to_string_lossy().into_owned(),
                serde_json::from_str(&text).unwrap(),
            )
        })
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

#[test]
fn the_mean_of_the_subjects_references_is_the_embedded_reference() {
    // The fit is linear and the embedded reference is fitted to the mean of these 8 subjects'
    // curves (rounded to 0.001° in the release), so the mean of their coefficients must be the
    // embedded coefficients to that rounding.
    let subjects = subject_references();
    assert_eq!(subjects.len(), 8);
    let embedded = coefficients();
    let tol_rad = 0.0011_f64.to_radians();
    for name in SIGNAL_NAMES {
        let e = &embedded.signals[name].series;
        let mean = |f: &dyn Fn(&FourierSeries) -> f64| {
            subjects
                .iter()
                .map(|(_, s)| f(&s.signals[name].series))
                .sum::<f64>()
                / subjects.len() as f64
        };
        let tol = if name.ends_with("_m") { 1e-12 } else { tol_rad };
        assert!((mean(&|s| s.a0) - e.a0).abs() <= tol, "{name} a0");
        for k in 0..e.a.len() {
            assert!((mean(&|s| s.a[k]) - e.a[k]).abs() <= tol, "{name} a[{k}]");
            assert!((mean(&|s| s.b[k]) - e.b[k]).abs() <= tol, "{name} b[{k}]");
        }
    }
    // And the subjects differ from one another (each is its own curve, not the mean).
    let spread = subjects
        .iter()
        .map(|(_, s)| {
            let first = &s.signals["theta_d_rad"].series;
            first.a[0].hypot(first.b[0]) // amplitude of the first harmonic (rad)
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    assert!(spread.1 - spread.0 > 0.2_f64.to_radians(), "{spread:?}");
}

#[test]
fn each_subjects_reference_reproduces_its_own_curves() {
    let deg = std::f64::consts::PI / 180.0;
    for (stem, coeffs) in subject_references() {
        let id = &stem["fukuchi2018_S".len()..];
        let file = std::fs::read_dir(gait_data_dir().join("fukuchi2018_subset"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .find(|p| {
                p.file_name()
                    .unwrap()
                    .to_string_lossy()
                    .starts_with(&format!("WBDS{id}"))
            })
            .unwrap();
        let text = std::fs::read_to_string(&file).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split('\t').collect();
        let rows: Vec<Vec<f64>> = lines
            .filter(|l| !l.is_empty())
            .map(|l| l.split('\t').map(|v| v.parse().unwrap()).collect())
            .collect();
        let col = |name: &str| -> Vec<f64> {
            let j = header.iter().position(|h| *h == name).unwrap();
            rows.iter().map(|r| r[j]).collect()
        };
        // Independently of the tool: the knee and the adduction are used as measured.
        for (signal, column) in [
            ("knee_flexion_rad", "RKneeAngleZ"),
            ("hip_adduction_rad", "RHipAngleX"),
        ] {
            let series = coeffs.signals[signal].series.truncated(24);
            let data = col(column);
            let rms = (data
                .iter()
                .enumerate()
                .map(|(i, v)| (series.value(i as f64 / 100.0) - v * deg).powi(2))
                .sum::<f64>()
                / data.len() as f64)
                .sqrt();
            assert!(rms < 0.05 * deg, "{stem} {signal}: {rms} rad");
        }
        // Obliquity: the odd half of the subject's curve, model sign (right side drops = +).
        let obl = col("RPelvisAngleX");
        let series = coeffs.signals["theta_d_rad"].series.truncated(24);
        for i in 0..100 {
            let odd = 0.5 * (obl[i] - obl[(i + 50) % 100]);
            let e = (series.value(i as f64 / 100.0) + odd * deg).abs();
            assert!(e < 0.1 * deg, "{stem} obliquity row {i}: {e} rad");
        }
    }
}
