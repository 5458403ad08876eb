//! The OpenSim trial of `data/raw/opensim/` (a copy of the shared trial, with provenance):
//! events, the fitted reference against the trial's own curves, and the sign of every mapped
//! angle against independent facts (the Fukuchi mean, the trial's own 101-point resampling,
//! the left leg half a cycle after the right).

use pelvic_core::model::gait::{GaitCoefficients, GaitReference, EMBEDDED_COEFFICIENTS};
use pelvic_core::trial::{fit_trial, FootEvents, Storage, TrialError, TrialOptions};
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/raw")
        .join(name)
}

fn read(name: &str) -> Storage {
    Storage::parse(&std::fs::read_to_string(data(name)).unwrap()).unwrap()
}

fn ik() -> Storage {
    read("opensim/subject01_walk1_ik.mot")
}

fn events() -> FootEvents {
    FootEvents::from_grf(&read("opensim/subject01_walk1_grf.mot"), 20.0).unwrap()
}

fn opts(symmetric: bool) -> TrialOptions {
    TrialOptions {
        file: "subject01_walk1_ik.mot".into(),
        events: "test".into(),
        symmetric,
        height_m: 1.74,
        harmonics: 8,
    }
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

/// Series `name` of `c` at phases i/100 with `h` harmonics.
fn curve(c: &GaitCoefficients, name: &str, h: usize) -> Vec<f64> {
    let s = c.signals[name].series.truncated(h);
    (0..100).map(|i| s.value(i as f64 / 100.0)).collect()
}

#[test]
fn the_heel_strikes_are_where_the_trials_readme_says() {
    let e = events();
    assert_eq!(e.right_column, "ground_force_vy");
    assert_eq!(e.left_column, "1_ground_force_vy");
    assert_eq!(e.right_s.len(), 2, "{:?}", e.right_s);
    assert!((e.right_s[0] - 0.618).abs() < 0.003, "{:?}", e.right_s);
    assert!((e.right_s[1] - 1.853).abs() < 0.003, "{:?}", e.right_s);
    assert_eq!(e.left_s.len(), 1);
    assert!((e.left_s[0] - 1.247).abs() < 0.003, "{:?}", e.left_s);
}

#[test]
fn the_fit_reproduces_the_trials_own_curves_and_the_signs_agree_with_the_fukuchi_mean() {
    let hs = events().right_s;
    let c = fit_trial(&ik(), &hs, &opts(false)).unwrap();
    let src = c.source.as_ref().unwrap();
    assert_eq!(src.strides_s.len(), 1);
    assert!(
        (src.stride_time_s - 1.235).abs() < 0.005,
        "{}",
        src.stride_time_s
    );
    // The trial's README: walking at about 1.12 m/s.
    eprintln!(
        "stride {} s, speed {} m/s",
        src.stride_time_s, src.speed_m_s
    );
    assert!(
        (src.speed_m_s - 1.12).abs() < 0.15,
        "speed {}",
        src.speed_m_s
    );
    for (name, rms) in &src.residual_rms {
        let limit = if name.starts_with("com") {
            1e-3
        } else {
            0.5f64.to_radians()
        };
        eprintln!("residual {name}: {rms:.3e}");
        assert!(*rms < limit, "{name}: {rms}");
    }
    // Independent fact: the healthy mean (Fukuchi 2018 at 0.6 m/s, a different lab, model and
    // sign pipeline) has the same shapes. Measured on this trial (1.12 m/s, one stride):
    // tilt 0.665, rotation 0.479 (its peak leads the slow-walking mean's by ~15 % of the
    // cycle), obliquity -0.158 (this stride's obliquity is not the mean's shape under either
    // sign: +0.158 flipped), hip flexion 0.975, knee 0.966, adduction 0.654.
    let fukuchi: GaitCoefficients = serde_json::from_str(EMBEDDED_COEFFICIENTS).unwrap();
    for (name, min) in [
        ("phi_d_rad", 0.6),
        ("psi_d_rad", 0.4),
        ("hip_flexion_rad", 0.9),
        ("knee_flexion_rad", 0.8),
        ("hip_adduction_rad", 0.6),
    ] {
        let r = correlation(&curve(&c, name, 8), &curve(&fukuchi, name, 8));
        eprintln!("correlation {name}: {r:.3}");
        assert!(r >= min, "{name}: correlation {r} with the Fukuchi mean");
    }
    // The left leg, mapped through its mirrored axes, is the right leg half a cycle later.
    for (l, r) in [
        ("left_hip_flexion_rad", "hip_flexion_rad"),
        ("left_hip_adduction_rad", "hip_adduction_rad"),
        ("left_knee_flexion_rad", "knee_flexion_rad"),
    ] {
        let right = curve(&c, r, 8);
        let shifted: Vec<f64> = (0..100).map(|i| right[(i + 50) % 100]).collect();
        let k = correlation(&curve(&c, l, 8), &shifted);
        eprintln!("left/right {l}: {k:.3}");
        assert!(k >= 0.8, "{l}: {k}");
    }
    // Rotation, a fact of the force plates: at right heel strike the right foot lands ahead
    // of the left (centres of pressure 0.79 m and 0.30 m forward), and the pelvis turns its
    // right side forward with the leading leg: ψ > 0 around right heel strike, < 0 around left.
    let psi = curve(&c, "psi_d_rad", 8);
    assert!(psi[..10].iter().sum::<f64>() > 0.0 && psi[50..60].iter().sum::<f64>() < 0.0);
    // On average over right stance the COM lies to the right (docs/MODEL.md §3) and it is lowest
    // near double support.
    let x = curve(&c, "com_x_m", 8);
    assert!(x[..50].iter().sum::<f64>() > 0.0);
    // The reference builds and runs with the model.
    let g = GaitReference::from_coefficients(&c, 8, src.stride_time_s, src.speed_m_s).unwrap();
    assert!(g.leg_left.is_some());
}

#[test]
fn the_stride_average_matches_the_trials_own_101_point_resampling() {
    // data/raw/gait-data/opensim_gait2354/…_cycle101.csv resamples the same stride
    // independently: the mapped tilt (φ) must follow the OpenSim tilt with the same sign.
    let text = std::fs::read_to_string(data(
        "gait-data/opensim_gait2354/gait2354_subject01_walk1_cycle101.csv",
    ))
    .unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .filter(|l| !l.is_empty())
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let col = |n: &str| -> Vec<f64> {
        let j = header.iter().position(|h| *h == n).unwrap();
        rows[..100].iter().map(|r| r[j]).collect()
    };
    let c = fit_trial(&ik(), &events().right_s, &opts(false)).unwrap();
    let src = c.source.unwrap();
    let deg = std::f64::consts::PI / 180.0;
    for (k, name) in [
        (0, "pelvis_rotation"),
        (1, "pelvis_list"),
        (2, "pelvis_tilt"),
    ] {
        let os = col(name);
        let r = correlation(&src.angles_mean_rad[k], &os);
        eprintln!("{name}: correlation {r:.4}");
        assert!(r > 0.95, "{name}: {r}");
        // Small angles: the model's angle is the OpenSim angle minus its mean, up to the
        // second-order coupling of the two conventions' orders (RMS < 0.5°).
        let m = os.iter().sum::<f64>() / 100.0;
        let rms = ((0..100)
            .map(|i| (src.angles_mean_rad[k][i] - (os[i] - m) * deg).powi(2))
            .sum::<f64>()
            / 100.0)
            .sqrt();
        eprintln!("{name}: RMS difference {:.3}°", rms / deg);
        assert!(rms < 0.5 * deg, "{name}: RMS {}°", rms / deg);
    }
}

#[test]
fn bad_trials_and_events_get_clear_errors() {
    let ik = ik();
    let empty = Storage::parse("inDegrees=yes\nendheader\ntime pelvis_tilt\n").unwrap();
    let e = fit_trial(&empty, &[0.618, 1.853], &opts(true)).unwrap_err();
    assert!(e.to_string().contains("no column `pelvis_list`"), "{e}");
    let text = std::fs::read_to_string(data("opensim/subject01_walk1_ik.mot")).unwrap();
    let header_only = text[..text.find("\n      0.5").unwrap()].replace("nRows=211", "nRows=0");
    let e = fit_trial(
        &Storage::parse(&header_only).unwrap(),
        &[0.618, 1.853],
        &opts(true),
    )
    .unwrap_err();
    assert!(
        matches!(e, TrialError::NoFullStride { found: 0, .. }),
        "{e}"
    );
    let e = fit_trial(&ik, &[0.618], &opts(true)).unwrap_err();
    assert!(
        matches!(e, TrialError::NoFullStride { found: 1, .. }),
        "{e}"
    );
    let e = fit_trial(&ik, &[0.618, 4.5], &opts(true)).unwrap_err();
    assert!(
        e.to_string().contains("4.5 s is outside the kinematics"),
        "{e}"
    );
    let e = fit_trial(&ik, &[1.853, 0.618], &opts(true)).unwrap_err();
    assert!(matches!(e, TrialError::EventsNotIncreasing { .. }), "{e}");
    let text = std::fs::read_to_string(data("opensim/subject01_walk1_ik.mot")).unwrap();
    let missing = text.replace("knee_angle_l", "knee_angle_x");
    let e = fit_trial(
        &Storage::parse(&missing).unwrap(),
        &[0.618, 1.853],
        &opts(true),
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "the kinematics file has no column `knee_angle_l`"
    );
    let no_unit = text.replace("inDegrees=yes", "");
    let e = fit_trial(
        &Storage::parse(&no_unit).unwrap(),
        &[0.618, 1.853],
        &opts(true),
    )
    .unwrap_err();
    assert_eq!(e, TrialError::NoAngleUnit);
    // A NaN in a used column names its line; in an unused column it does not matter.
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut cells: Vec<String> = lines[20].split('\t').map(str::to_string).collect();
    cells[1] = "NaN".into();
    lines[20] = cells.join("\t");
    let e = fit_trial(
        &Storage::parse(&lines.join("\n")).unwrap(),
        &[0.618, 1.853],
        &opts(true),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("line 21: `pelvis_tilt` is NaN"),
        "{e}"
    );
    let mut cells: Vec<String> = lines[20].split('\t').map(str::to_string).collect();
    cells[1] = "4.0".into();
    cells[0] = "0.5".into();
    lines[20] = cells.join("\t");
    let e = fit_trial(
        &Storage::parse(&lines.join("\n")).unwrap(),
        &[0.618, 1.853],
        &opts(true),
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("line 21: time 0.5 s does not increase"),
        "{e}"
    );
}

#[test]
fn the_measured_ground_reaction_has_its_phases_and_the_subjects_weight() {
    let grf = read("opensim/subject01_walk1_grf.mot");
    let e = FootEvents::from_grf(&grf, 20.0).unwrap();
    let strides = [[e.right_s[0], e.right_s[1]]];
    let m = pelvic_core::trial::grf::measured_grf(&grf, &e, &strides, 20.0).unwrap();
    // At right heel strike the right (stance) foot carries the threshold force and the left
    // still carries weight (double support); the left toe-off (~14 %) starts right single
    // support, the left heel strike (1.247 s = 51 %) ends it.
    assert!(
        (m.stance_n[2][0] - 20.0).abs() < 5.0,
        "{}",
        m.stance_n[2][0]
    );
    assert!(!m.single_support[0] && m.single_support[30] && !m.single_support[52]);
    assert!(m.single_support[80]);
    let first = m.single_support.iter().position(|&s| s).unwrap();
    assert!((10..=18).contains(&first), "left toe-off at {first} %");
    // Steady walking: the mean total vertical force is the weight (72.8 kg).
    assert!(
        (m.mean_total_vertical_n / 9.81 - 72.8).abs() < 0.5,
        "{}",
        m.mean_total_vertical_n
    );
    // The ground pushes the stance foot medially: the right foot to the left (−X) in right
    // stance, the left foot to the right (+X) in left stance.
    assert!(m.stance_n[0][30] < 0.0 && m.stance_n[0][80] > 0.0);
    let e = pelvic_core::trial::grf::measured_grf(&grf, &e, &[[0.618, 3.0]], 20.0).unwrap_err();
    assert!(e.to_string().contains("3 s is outside"), "{e}");
}
