//! Bad input gets a clear error naming the value; failing runs stop cleanly without NaN.

use nalgebra::Vector3;
use pelvic_core::model::device::{Design, Rod};
use pelvic_core::model::kinematics::{stance_leg_ik, PelvisKinematics, Side};
use pelvic_core::model::{Model, ModelError};
use pelvic_core::quantity::{DesignValue, RodValue};
use pelvic_core::sim::{SimConfig, SimContext, Simulator, Status};

fn bw() -> f64 {
    Model::default_model().body_weight_n()
}

#[test]
fn out_of_bound_values_are_named() {
    // Table 1's 150 N/m bounds the optimizer's search, not what may be simulated.
    let mut d = Design::table2();
    d.rods[2].k_n_per_m = 200.0;
    d.validate(bw()).unwrap();
    let k3 = DesignValue::Rod(2, RodValue::K).index(6);
    assert_eq!(Design::bounds(6, bw()).1[k3], 150.0);
    let c3 = DesignValue::Rod(2, RodValue::C).index(6);
    assert_eq!(Design::bounds(6, bw()).1[c3], 200.0);
    let mut d = Design::table2();
    d.rods[2].k_n_per_m = 1e5;
    let e = d.validate(bw()).unwrap_err();
    assert!(
        matches!(&e, ModelError::OutOfBounds { quantity, .. } if quantity.name() == "rod3.k"),
        "{e}"
    );
    assert!(
        e.to_string().contains("rod3.k") && e.to_string().contains("N/m"),
        "{e}"
    );

    let mut d = Design::table2();
    d.f_g_n = 700.0;
    assert!(
        matches!(d.validate(bw()).unwrap_err(), ModelError::OutOfBounds { quantity, .. } if quantity.name() == "f_g")
    );

    let mut d = Design::table2();
    d.rods[5].d_s_m = -0.1;
    assert!(
        matches!(d.validate(bw()).unwrap_err(), ModelError::OutOfBounds { quantity, .. } if quantity.name() == "rod6.d_s")
    );
}

#[test]
fn nan_and_keep_out_are_refused() {
    let mut d = Design::table2();
    d.rods[0].delta_m = f64::NAN;
    assert!(
        matches!(d.validate(bw()).unwrap_err(), ModelError::NotFinite { name, .. } if name == "rod1.delta")
    );
    let mut d = Design::table2();
    d.rods[3].x_o_m = 0.1;
    d.rods[3].y_o_m = -0.1;
    let e = d.validate(bw()).unwrap_err();
    assert!(matches!(e, ModelError::KeepOut { rod: 4, .. }), "{e}");
    // Negative anchors outside the keep-out are fine (Table 2 has them).
    Design::table2().validate(bw()).unwrap();
    assert!(matches!(
        Design::from_slice(&[0.0; 54]),
        Err(ModelError::WrongLength { got: 54, .. })
    ));
    assert_eq!(
        Design::from_slice(&Design::table2().to_vec()).unwrap(),
        Design::table2()
    );
}

#[test]
fn simulator_refuses_bad_settings() {
    let ctx = SimContext::default_context();
    assert!(Simulator::new(ctx.clone(), &Design::table2(), 1.5, 0.0).is_err());
    assert!(Simulator::new(ctx.clone(), &Design::table2(), f64::NAN, 0.0).is_err());
    let bad = SimConfig {
        max_step_s: 0.0,
        ..SimConfig::default()
    };
    assert!(SimContext::new(Model::default_model(), bad, false).is_err());
    let bad = SimConfig {
        divergence_limit_rad: 2.0,
        ..SimConfig::default()
    };
    assert!(SimContext::new(Model::default_model(), bad, false).is_err());
    let mut sim = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
    sim.advance_to(0.1).unwrap();
    assert!(matches!(
        sim.advance_to(0.05),
        Err(ModelError::TimeBackwards { .. })
    ));
    assert!(sim
        .set_inputs(Vector3::new(f64::NAN, 0.0, 0.0), 0.0)
        .is_err());
}

#[test]
fn a_collapsing_spring_ends_the_run_naming_rod_and_time() {
    let model = Model::default_model();
    // Anchor rod 2 exactly where its attachment is at t0 in the reference pose: L* = 0.
    let g = model.gait.sample(0.0);
    let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
    let attach = g.r_g + kin.r * Vector3::new(0.5, 0.0, 0.0);
    let mut d = Design::none();
    d.rods[1] = Rod {
        beta_rad: 0.0,
        x_o_m: attach.x,
        y_o_m: attach.y,
        z_o_m: attach.z,
        k_n_per_m: 100.0,
        delta_m: 0.0,
        m_kg: 0.5,
        d_m_m: 0.5,
        d_s_m: 0.5,
        c_n_s_per_m: 0.0,
    };
    d.f_g_n = 600.0;
    let ctx = SimContext::default_context();
    let mut sim = Simulator::new(ctx.clone(), &d, 0.5, 0.0).unwrap();
    let r = sim.run_cycles(1, None);
    match &r.failure {
        Some(Status::Collapsed { time_s, message }) => {
            assert!(*time_s >= 0.0 && *time_s < 0.01, "{time_s}");
            assert!(message.contains("rod 2"), "{message}");
        }
        other => panic!("expected a collapse, got {other:?}"),
    }
    assert!(
        r.objective >= ctx.j_cap,
        "a collapse must cost more than any finished run"
    );
    let o = sim.outputs();
    assert!(o
        .q
        .iter()
        .chain(o.springs.iter().map(|s| &s.tension_n))
        .all(|v| v.is_finite()));
    assert!(matches!(sim.advance_to(1.0), Err(ModelError::Ended { .. })));
}

#[test]
fn divergence_is_detected_reported_and_ranked() {
    // No device, full ability: the open loop is unstable and drifts off (docs/MODEL.md §5).
    let ctx = SimContext::default_context();
    let mut sim = Simulator::new(ctx.clone(), &Design::none(), 1.0, 0.0).unwrap();
    let r = sim.run_cycles(5, None);
    let t_fail = match &r.failure {
        Some(Status::Diverged { time_s, message }) => {
            assert!(message.contains("beyond the limit"), "{message}");
            *time_s
        }
        other => panic!("expected divergence, got {other:?}"),
    };
    assert!(t_fail > 0.5 && t_fail < 5.0 * 1.44);
    let expected = ctx.j_cap * (2.0 - t_fail / (5.0 * 1.44));
    assert!((r.objective - expected).abs() <= 1e-9 * expected);
    // Later failures cost less; every failure costs more than a finished run can.
    let mut early = Simulator::new(ctx.clone(), &Design::none(), 1.0, 0.0).unwrap();
    early.set_state(Vector3::new(0.9, 0.0, 0.0), Vector3::new(3.0, 0.0, 0.0));
    let re = early.run_cycles(5, None);
    assert!(re.objective > r.objective && r.objective > ctx.j_cap);
    // The last good state is kept: inside the limit, finite; outputs never NaN.
    assert!(sim.q().amax() <= ctx.config.divergence_limit_rad);
    let o = sim.outputs();
    let all = [
        o.q,
        o.qd,
        o.qdd,
        o.error,
        o.hip_force_n,
        o.ground_reaction_n,
        o.tau_patient_n,
        o.device_moment_n,
    ];
    assert!(all.iter().all(|v| v.iter().all(|x| x.is_finite())));
}

#[test]
fn stance_leg_ik_closes_the_chain_and_reports_unreachable_poses() {
    let model = Model::default_model();
    let (lt, ls) = (model.subject.thigh_length_m, model.subject.shank_length_m);
    for k in 0..20 {
        let t = 0.036 * k as f64;
        let g = model.gait.sample(t);
        let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
        let hip = g.r_g + kin.r * model.hip(Side::Right);
        let ankle = model.stance_ankle(t, Side::Right);
        let p = stance_leg_ik(&hip, &ankle, &kin.r, lt, ls, 1.0);
        assert!(((p.knee - ankle).norm() - ls).abs() < 1e-9, "shank length");
        assert!(((p.knee - hip).norm() - lt).abs() < 1e-9, "thigh length");
        assert!(p.knee_flexion > 0.0 && p.reach_ratio <= 0.99 + 1e-9);
        // Knee ahead of the hip-ankle line.
        let mid = (hip + ankle) / 2.0;
        assert!(p.knee.y > mid.y - 1e-9);
        // Hip angles reproduce the thigh direction: R_P·Rx(f)·Ry(γ)·(0,0,−1)·l_t = knee − hip.
        let [f, a, _] = p.hip;
        let dir = kin.r
            * pelvic_core::model::kinematics::rot_x(f)
            * pelvic_core::model::kinematics::rot_y(a)
            * Vector3::new(0.0, 0.0, -lt);
        assert!(
            (dir - (p.knee - hip)).norm() < 1e-9,
            "hip angles do not rebuild the thigh"
        );
    }
    // The checked pose refuses an unreachable stance; the reference pose is reachable.
    let g = model.gait.sample(0.2);
    let kin = PelvisKinematics::new(&g.q_d, &g.qd_d);
    model
        .stance_pose_checked(0.2, Side::Right, &g.r_g, &kin.r)
        .unwrap();
    let far = g.r_g + Vector3::new(0.0, 0.0, 0.2);
    let e = model
        .stance_pose_checked(0.2, Side::Right, &far, &kin.r)
        .unwrap_err();
    assert!(
        matches!(e, ModelError::LegOutOfReach { reach_ratio, .. } if reach_ratio > 1.0),
        "{e}"
    );
    // Beyond reach: straight knee, ratio > 1, no NaN.
    let hip = Vector3::new(0.08, 0.0, 0.1);
    let ankle = Vector3::new(0.08, 0.5, -0.9);
    let p = stance_leg_ik(&hip, &ankle, &nalgebra::Matrix3::identity(), lt, ls, 1.0);
    assert!(p.reach_ratio > 1.0 && p.knee_flexion == 0.0);
    assert!(p.hip.iter().chain(p.ankle.iter()).all(|v| v.is_finite()));
}

#[test]
fn cli_reports_bad_arguments_with_a_message_and_nonzero_exit() {
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    for args in [
        vec!["simulate", "--ability", "2"],
        vec!["simulate", "--design", "no-such-preset"],
        vec!["simulate", "--support", "-5"],
        vec!["simulate", "--cycles", "0"],
        vec!["simulate", "--step", "0"],
    ] {
        let out = std::process::Command::new(exe)
            .args(&args)
            .output()
            .unwrap();
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("error"), "{args:?}: {err}");
    }
}

#[test]
fn cli_csv_matches_the_library() {
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    let path = std::env::temp_dir().join(format!("pelvic-cli-{}.csv", std::process::id()));
    let out = std::process::Command::new(exe)
        .args([
            "simulate",
            "--design",
            "table2",
            "--ability",
            "0.3",
            "--support",
            "600",
            "--cycles",
            "2",
            "--out",
        ])
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        &header[..4],
        &["time", "pelvis.psi", "pelvis.theta", "pelvis.phi"]
    );
    for name in [
        "reference.psi",
        "reference.theta",
        "reference.phi",
        "stance.side",
    ] {
        assert!(
            header.contains(&name),
            "the CSV names its columns as the FMU: {name}"
        );
    }
    let last: Vec<f64> = lines
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let mut d = Design::table2();
    d.f_g_n = 600.0;
    let mut sim = Simulator::new(SimContext::default_context(), &d, 0.3, 0.0).unwrap();
    sim.run_cycles(2, None);
    assert!((last[0] - 2.88).abs() < 1e-12);
    for j in 0..3 {
        assert!(
            (last[1 + j] - sim.q()[j]).abs() < 1e-12,
            "CSV and library disagree"
        );
    }
    let _ = std::fs::remove_file(path);
}

#[test]
fn cli_packages_the_fmu_from_the_cdylib_beside_it() {
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    let out = std::env::temp_dir().join(format!("pelvic-cli-{}.fmu", std::process::id()));
    let run = std::process::Command::new(exe)
        .arg("fmu")
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    for name in [
        "modelDescription.xml",
        "binaries/linux64/PelvicAssist.so",
        "documentation/index.html",
    ] {
        assert!(zip.by_name(name).is_ok(), "{name} missing");
    }
    drop(zip);
    // An archive with more platforms (here: the one just written plus win64) is not replaced.
    let portable = std::env::temp_dir().join(format!("pelvic-cli-{}-2.fmu", std::process::id()));
    {
        let mut w = zip::ZipWriter::new(std::fs::File::create(&portable).unwrap());
        let opts = zip::write::SimpleFileOptions::default();
        for name in [
            "binaries/linux64/PelvicAssist.so",
            "binaries/win64/PelvicAssist.dll",
        ] {
            w.start_file(name, opts).unwrap();
        }
        w.finish().unwrap();
    }
    let before = std::fs::read(&portable).unwrap();
    let refused = std::process::Command::new(exe)
        .arg("fmu")
        .arg("--out")
        .arg(&portable)
        .output()
        .unwrap();
    assert!(!refused.status.success());
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        err.contains("holds binaries for win64, linux64") && err.contains("not replaced"),
        "{err}"
    );
    assert_eq!(std::fs::read(&portable).unwrap(), before);
    let _ = std::fs::remove_file(out);
    let _ = std::fs::remove_file(portable);
}

#[test]
fn cli_optimize_runs_a_job_file_with_pins_and_writes_a_loadable_result() {
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    let dir = std::env::temp_dir().join(format!("pelvic-job-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let job = dir.join("job.json");
    std::fs::write(&job, r#"{"name": "cli", "ability": 0.6, "cmaes": {"max_evals": 200, "seed": 4}, "pins": {"rod1.k": 90.0}, "stability_cycles": 2}"#).unwrap();
    let out = dir.join("result.json");
    let run = std::process::Command::new(exe)
        .args(["optimize", "--quiet", "--pin", "f_g=206", "--job"])
        .arg(&job)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["design"]["f_g_N"], 206.0);
    assert_eq!(v["design"]["rods"][0]["k_n_per_m"], 90.0);
    assert!(v["evaluations"].as_u64().unwrap() <= 200);
    // `simulate` loads the result file directly.
    let sim = std::process::Command::new(exe)
        .args(["simulate", "--ability", "0.6", "--design"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    let bad = std::process::Command::new(exe)
        .args(["optimize", "--pin", "f_g"])
        .output()
        .unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("NAME=VALUE"));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn simulate_uses_the_case_and_ability_a_result_file_stores_unless_overridden() {
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    let dir = std::env::temp_dir().join(format!("pelvic-stored-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A result file as `optimize` writes it (the fields `simulate` reads: job.case,
    // job.ability, design), with a case that is not the default.
    let case = pelvic_core::case::Case {
        stride_time_s: 1.3,
        ..Default::default()
    };
    let design = Design::table2();
    let file = dir.join("r.result.json");
    let json = serde_json::json!({
        "job": {"name": "r", "ability": 0.6, "case": case},
        "design": serde_json::from_str::<serde_json::Value>(&design.to_json()).unwrap(),
    });
    std::fs::write(&file, json.to_string()).unwrap();
    let run = |extra: &[&str]| {
        let o = std::process::Command::new(exe)
            .args(["simulate", "--design", file.to_str().unwrap()])
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    // The library's objective for a case and ability, as `simulate` prints it.
    let objective = |case: &pelvic_core::case::Case, ability: f64| {
        let ctx = case.context(true).unwrap();
        let mut sim = Simulator::new(ctx, &design, ability, 0.0).unwrap();
        format!("{:.6e}", sim.run_cycles(1, None).objective)
    };
    let stored = run(&[]);
    assert!(
        stored.contains("is a result file: ability 60 % (the file's), case the file's\n"),
        "{stored}"
    );
    assert!(stored.contains(&objective(&case, 0.6)), "{stored}");
    let ability = run(&["--ability", "0"]);
    assert!(
        ability.contains("ability 0 % (from --ability)"),
        "{ability}"
    );
    assert!(ability.contains(&objective(&case, 0.0)), "{ability}");
    let options = run(&["--stride-time", "1.44"]);
    assert!(
        options.contains("case the file's with the command line's case options"),
        "{options}"
    );
    assert!(
        options.contains(&objective(&Default::default(), 0.6)),
        "{options}"
    );
    // A plain design file has no stored run: ability 0 and the default case, no such line.
    let plain = dir.join("d.design.json");
    std::fs::write(&plain, design.to_json()).unwrap();
    let o = std::process::Command::new(exe)
        .args(["simulate", "--design", plain.to_str().unwrap()])
        .output()
        .unwrap();
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(!text.contains("result file") && text.contains(&objective(&Default::default(), 0.0)));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn stability_puts_one_damper_on_every_rod_and_checks_it_first() {
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/designs/ability30_free.design.json"
    );
    let o = std::process::Command::new(exe)
        .args([
            "stability",
            "--design",
            file,
            "--ability",
            "0.3",
            "--damper",
            "30",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with("damper c = 30 N·s/m on every rod\n"),
        "{text}"
    );
    // The library on the same design with c = 30 N·s/m written into every rod.
    let mut d = Design::load(file).unwrap();
    d.rods.iter_mut().for_each(|r| r.c_n_s_per_m = 30.0);
    let ctx = pelvic_core::case::Case::default().context(true).unwrap();
    let g = pelvic_core::analysis::periodic::find(&ctx, &d, 0.3).unwrap();
    assert!(
        text.contains(&format!("ρ = {:.4} (stable)", g.spectral_radius)),
        "{text}"
    );
    let o = std::process::Command::new(exe)
        .args(["stability", "--design", "table2", "--damper", "500"])
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        e.contains("`rod1.c` = 500 N.s/m is outside its bounds [0, 200]"),
        "{e}"
    );
}
