//! The command line on the OpenSim trial of `data/raw/opensim/`: `gait` prints its summary and
//! writes the reference with its FMU start values; `simulate --gait … --out-mot` writes an
//! OpenSim motion that reads back; bad trials get one-line errors, exit 1 and no file.

mod common;

use common::run;
use std::path::{Path, PathBuf};
use std::process::Output;

use pelvic_core::case::Case;
use pelvic_core::trial::Storage;

fn trial(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/raw/opensim")
        .join(name)
        .display()
        .to_string()
}

fn temp(name: &str) -> PathBuf {
    common::temp_path("trial", name)
}

fn refused(o: &Output, want: &str) {
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(!e.contains("panicked"), "{e}");
    assert_eq!(e.trim().lines().count(), 1, "one line: {e}");
    assert!(e.contains(want), "expected `{want}`: {e}");
}

#[test]
fn gait_prints_the_summary_and_writes_the_reference_and_its_start_values() {
    let out = temp("gait.json");
    let o = run(&[
        "gait",
        &trial("subject01_walk1_ik.mot"),
        "--grf",
        &trial("subject01_walk1_grf.mot"),
        "--mass",
        "72",
        "--out",
        out.to_str().unwrap(),
    ]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for want in [
        "strides used: 1",
        "stride time 1.234",
        "psi_d_rad",
        "com_z_m",
        "subject01_walk1_ik.mot",
    ] {
        assert!(s.contains(want), "{want}: {s}");
    }
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let sv = &v["fmu_start_values"];
    assert_eq!(sv["subject.mass"], 72.0);
    assert!((sv["gait.stride_time"].as_f64().unwrap() - 1.234).abs() < 0.001);
    // The reference is the `reference` of a job file's case.
    let case: Case = serde_json::from_value(serde_json::json!({
        "mass_kg": 72.0,
        "stride_time_s": v["stride_time_s"],
        "belt_speed_m_s": v["belt_speed_m_s"],
        "reference": v["reference"],
    }))
    .unwrap();
    let g = case.model().unwrap().gait;
    let psi1 = v["reference"]["signals"]["psi_d_rad"]["series"]["a"][0]
        .as_f64()
        .unwrap();
    assert_eq!(g.angles[0].a[0], psi1);
    assert_eq!(sv["gait.series.psi_d.a[1]"].as_f64().unwrap(), psi1);
    std::fs::remove_file(&out).unwrap();
}

#[test]
fn simulate_exports_an_opensim_motion_that_reads_back() {
    let mot = temp("run.mot");
    let o = run(&[
        "simulate",
        "--gait",
        &trial("subject01_walk1_ik.mot"),
        "--heel-strikes",
        "0.618,1.853",
        "--design",
        "none",
        "--ability",
        "1",
        "--out-mot",
        mot.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = Storage::parse(&std::fs::read_to_string(&mot).unwrap()).unwrap();
    assert_eq!(s.in_degrees, Some(true));
    for c in [
        "pelvis_tilt",
        "pelvis_list",
        "pelvis_rotation",
        "pelvis_ty",
        "hip_flexion_l",
        "knee_angle_r",
    ] {
        assert!(s.has(c), "{c}");
    }
    // The trial's own posture: its tilt is about 5°, its pelvis about 1 m high; the knee
    // angle is negative in flexion as in gait2392.
    let tilt = s.column("pelvis_tilt").unwrap();
    let m = tilt.iter().sum::<f64>() / tilt.len() as f64;
    assert!((m - 5.2).abs() < 1.0, "{m}");
    let ty = s.column("pelvis_ty").unwrap();
    assert!(ty.iter().all(|y| (0.95..1.1).contains(y)), "{ty:?}");
    assert!(s.column("knee_angle_r").unwrap().iter().all(|k| *k <= 1.0));
    // And it is a trial again: the stride of the exported motion.
    let t = s.column("time").unwrap();
    let hs = format!("0,{}", t[t.len() - 1]);
    let o = run(&["gait", mot.to_str().unwrap(), "--heel-strikes", &hs]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("strides used: 1"));
    std::fs::remove_file(&mot).unwrap();
}

#[test]
fn bad_trials_get_one_line_errors_and_write_nothing() {
    let out = temp("bad.json");
    let ik = trial("subject01_walk1_ik.mot");
    let grf = trial("subject01_walk1_grf.mot");
    let o = run(&[
        "gait",
        &ik,
        "--heel-strikes",
        "0.618",
        "--out",
        out.to_str().unwrap(),
    ]);
    refused(&o, "less than one full stride");
    let o = run(&[
        "gait",
        &ik,
        "--heel-strikes",
        "0.618,9",
        "--out",
        out.to_str().unwrap(),
    ]);
    refused(&o, "heel strike at 9 s is outside the kinematics");
    // A missing column, named.
    let text = std::fs::read_to_string(&ik).unwrap();
    let bad = temp("bad_ik.mot");
    std::fs::write(&bad, text.replace("hip_adduction_r", "hip_add_r")).unwrap();
    let o = run(&[
        "gait",
        bad.to_str().unwrap(),
        "--grf",
        &grf,
        "--out",
        out.to_str().unwrap(),
    ]);
    refused(&o, "no column `hip_adduction_r`");
    // A malformed row, with its line and column.
    std::fs::write(&bad, text.replacen("0.58952689", "0.58x", 1)).unwrap();
    let o = run(&[
        "gait",
        bad.to_str().unwrap(),
        "--grf",
        &grf,
        "--out",
        out.to_str().unwrap(),
    ]);
    refused(&o, "line 12, column 5 (`pelvis_tx`)");
    refused(
        &run(&[
            "gait",
            &ik,
            "--heel-strikes",
            "0.618,1.853",
            "--threshold",
            "5",
        ]),
        "--threshold",
    );
    refused(
        &run(&["gait", &ik, "--grf", &grf, "--threshold=-3"]),
        "positive force",
    );
    // Events without a trial; a trial without events.
    refused(&run(&["simulate", "--grf", &grf]), "--gait");
    refused(
        &run(&["simulate", "--gait", &ik]),
        "--grf GRF.mot or --heel-strikes",
    );
    // `gait IK.mot` has no --gait option: the message names the missing one.
    let o = run(&["gait", &ik]);
    refused(&o, "--grf GRF.mot or --heel-strikes");
    assert!(!String::from_utf8_lossy(&o.stderr).contains("--gait"));
    assert!(!out.exists());
    std::fs::remove_file(&bad).unwrap();
}

#[test]
fn the_whole_study_runs_on_the_trial() {
    let dir = temp("study");
    let o = run(&[
        "study",
        "--gait",
        &trial("subject01_walk1_ik.mot"),
        "--grf",
        &trial("subject01_walk1_grf.mot"),
        "--budget",
        "0.05",
        "--monte-carlo",
        "20",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        report.contains("Gait reference: the measured trial"),
        "{report}"
    );
    assert!(
        report.contains("symmetrised (docs/MODEL.md §3)"),
        "study default: symmetric"
    );
    assert!(report.contains("stride 1.234"), "the trial's stride time");
    let svg = std::fs::read_to_string(dir.join("ability60_free_tracking.svg")).unwrap();
    assert!(svg.contains("Trial (mean ± 1 SD over 1 stride)"));
    // Each case's job is self-contained: its case carries the trial's reference; its FMU
    // start values carry it too.
    let res: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("ability60_free.result.json")).unwrap(),
    )
    .unwrap();
    let case: Case = serde_json::from_value(res["job"]["case"].clone()).unwrap();
    let src = case.reference.as_ref().unwrap().source.as_ref().unwrap();
    assert!(src.symmetric && src.file.ends_with("subject01_walk1_ik.mot"));
    let start: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("ability60_free.fmu_start_values.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        start["gait.stride_time"].as_f64().unwrap(),
        case.stride_time_s
    );
    assert_eq!(start["subject.ability"], 0.6);
    assert!(start["gait.series.theta_d.b[1]"].is_f64());
    // The validation against the force plates: over each single-support phase the model's
    // vertical ground reaction has the measured shape (two peaks, a dip: correlation ≥ 0.9)
    // and mean (the weight, within 5 %); measured here: 0.94 and 0.98.
    assert!(report.contains("Validation: the stance-leg ground reaction"));
    assert!(report.contains("ground_reaction.png") && dir.join("ground_reaction.svg").is_file());
    let study: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("study.json")).unwrap()).unwrap();
    let v = &study["grf_validation"];
    let w = v["windows"].as_array().unwrap();
    let vertical: Vec<_> = w.iter().filter(|w| w["axis"] == "vertical").collect();
    assert_eq!(vertical.len(), 2, "right and left single support");
    for w in vertical {
        let (meas, model) = (
            w["measured_n"][0].as_f64().unwrap(),
            w["model_n"][0].as_f64().unwrap(),
        );
        assert!(w["correlation"].as_f64().unwrap() >= 0.9, "{w}");
        assert!((model - meas).abs() < 0.05 * meas, "{w}");
    }
    // The force plates weigh the subject: about 714 N (72.8 kg).
    assert!((v["measured_weight_n"].as_f64().unwrap() - 714.6).abs() < 1.0);
    std::fs::remove_dir_all(&dir).unwrap();
}
