//! Files a hostile or careless user hands the command line (issue 21): a symlink planted at a
//! temporary name is never followed, an input that is not a small regular file is refused
//! naming the file and the cap, a sweep checks every job before it writes a file and refuses
//! a symlinked `jobs/` or `results/`, and every command refuses an output whose folder is
//! missing.

mod common;

use common::{cli, run, stderr};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh, empty folder for one test.
fn temp(name: &str) -> PathBuf {
    common::fresh_dir("files", name)
}

/// A refusal: exit status 1, no panic, a message holding every one of `what`.
fn refused(o: &Output, what: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(!e.contains("panicked"), "{e}");
    for w in what {
        assert!(e.contains(w), "expected `{w}` in: {e}");
    }
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The issue's exploit: the old writer's `.<name>.tmp-<pid>` planted (by a shell that then
/// becomes the command, so its pid is known) as a symlink to a file outside, and the target
/// itself a symlink. The file outside stays as it was; the target is a regular file.
#[test]
fn a_symlink_planted_at_the_temporary_name_or_the_target_is_never_followed() {
    let d = temp("planted");
    let out = d.join("out");
    std::fs::create_dir(&out).unwrap();
    let victim = d.join("victim.txt");
    let victim2 = d.join("victim2.txt");
    std::fs::write(&victim, "ORIGINAL\n").unwrap();
    std::fs::write(&victim2, "ORIGINAL2\n").unwrap();
    std::os::unix::fs::symlink(&victim2, out.join("sim.csv")).unwrap();
    let st = Command::new("bash")
        .arg("-c")
        .arg(r#"ln -s "$1" "$2/.sim.csv.tmp-$$" && exec "$3" simulate --design table2 --cycles 1 --out "$2/sim.csv""#)
        .arg("bash")
        .arg(&victim)
        .arg(&out)
        .arg(env!("CARGO_BIN_EXE_pelvic-assist"))
        .output()
        .unwrap();
    assert!(st.status.success(), "{}", stderr(&st));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "ORIGINAL\n");
    assert_eq!(std::fs::read_to_string(&victim2).unwrap(), "ORIGINAL2\n");
    let meta = std::fs::symlink_metadata(out.join("sim.csv")).unwrap();
    assert!(meta.is_file(), "sim.csv is a regular file, not a link");
    assert!(std::fs::read_to_string(out.join("sim.csv"))
        .unwrap()
        .starts_with("time,"));
    let _ = std::fs::remove_dir_all(&d);
}

/// Devices, and regular files above the cap (sparse, so cheap), are refused before they are
/// read, naming the file and the cap.
#[test]
fn inputs_that_are_not_small_regular_files_are_refused_naming_the_file_and_the_cap() {
    let d = temp("reads");
    for dev in ["/dev/urandom", "/dev/zero"] {
        refused(&run(&["gait", dev]), &[dev, "not a regular file"]);
    }
    refused(
        &run(&["stability", "--design", "/dev/zero"]),
        &["/dev/zero", "not a regular file"],
    );
    // report --study on a study.json linked to /dev/zero.
    let study = d.join("study");
    std::fs::create_dir(&study).unwrap();
    std::os::unix::fs::symlink("/dev/zero", study.join("study.json")).unwrap();
    refused(
        &run(&["report", "--study", s(&study)]),
        &["study.json", "not a regular file"],
    );
    // A sweep whose start design is /dev/zero: refused, and nothing written.
    let spec = d.join("spec.json");
    std::fs::write(
        &spec,
        r#"{"abilities": [0.5], "subjects": [{"label": "p1"}], "budget": 20, "start": "/dev/zero"}"#,
    )
    .unwrap();
    let sweep = d.join("sweep");
    refused(
        &run(&["sweep", s(&spec), "--out", s(&sweep)]),
        &["/dev/zero", "not a regular file"],
    );
    assert!(!sweep.exists(), "nothing written");
    // Above the caps: a 65 MiB design, a 513 MiB trial (sparse files).
    let big = d.join("big.json");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(65 << 20)
        .unwrap();
    refused(
        &run(&["stability", "--design", s(&big)]),
        &["big.json", "64 MiB"],
    );
    refused(
        &run(&["optimize", "--job", s(&big), "--out", s(&d.join("o.json"))]),
        &["big.json", "64 MiB"],
    );
    let trial = d.join("big.mot");
    std::fs::File::create(&trial)
        .unwrap()
        .set_len(513 << 20)
        .unwrap();
    refused(&run(&["gait", s(&trial)]), &["big.mot", "512 MiB"]);
    let _ = std::fs::remove_dir_all(&d);
}

/// A sweep refuses, before it writes any file, what `optimize --job` refuses: an unknown pin,
/// a start that is no design; and `--workers 0`.
#[test]
fn a_sweep_checks_every_job_before_it_writes_a_file() {
    let d = temp("sweep-check");
    let sweep = d.join("sweep");
    for (extra, what) in [
        (r#""pins": {"bogus": 1}"#, "bogus"),
        (r#""start": "../../../../etc/passwd""#, "passwd"),
    ] {
        let spec = d.join("spec.json");
        std::fs::write(
            &spec,
            format!(
                r#"{{"abilities": [0.2, 0.5], "subjects": ["fukuchi"], "budget": 20, {extra}}}"#
            ),
        )
        .unwrap();
        refused(&run(&["sweep", s(&spec), "--out", s(&sweep)]), &[what]);
        assert!(!sweep.exists(), "{extra}: nothing written before the check");
    }
    let spec = d.join("ok.json");
    std::fs::write(
        &spec,
        r#"{"abilities": [0.5], "subjects": [{"label": "p1"}], "budget": 20}"#,
    )
    .unwrap();
    let o = run(&["sweep", s(&spec), "--out", s(&sweep), "--workers", "0"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--workers"), "{}", stderr(&o));
    assert!(!sweep.exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// A sweep folder whose `results/` or `jobs/` is a symlink to another folder is refused, and
/// the other folder stays empty.
#[test]
fn a_sweep_refuses_a_symlinked_jobs_or_results_folder() {
    let d = temp("sweep-link");
    let spec = d.join("spec.json");
    std::fs::write(
        &spec,
        r#"{"abilities": [0.5], "subjects": [{"label": "p1"}], "budget": 20}"#,
    )
    .unwrap();
    for sub in ["jobs", "results"] {
        let sweep = d.join(format!("sweep-{sub}"));
        let elsewhere = d.join(format!("elsewhere-{sub}"));
        std::fs::create_dir(&sweep).unwrap();
        std::fs::create_dir(&elsewhere).unwrap();
        std::os::unix::fs::symlink(&elsewhere, sweep.join(sub)).unwrap();
        refused(
            &run(&["sweep", s(&spec), "--out", s(&sweep)]),
            &[sub, "a symlink", "refused"],
        );
        assert_eq!(std::fs::read_dir(&elsewhere).unwrap().count(), 0);
        assert_eq!(std::fs::read_dir(&sweep).unwrap().count(), 1, "{sub}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// One rule for every command: the folder that holds an output must exist (a command whose
/// --out is a folder creates that one folder, never missing parents).
#[test]
fn every_command_refuses_an_output_whose_folder_is_missing() {
    let d = temp("missing");
    let gone = d.join("no/such");
    let spec = d.join("spec.json");
    std::fs::write(
        &spec,
        r#"{"abilities": [0.5], "subjects": [{"label": "p1"}], "budget": 20}"#,
    )
    .unwrap();
    let file = gone.join("x.out");
    let cases: Vec<Vec<&str>> = vec![
        vec!["simulate", "--cycles", "1", "--out", s(&file)],
        vec!["fmu", "--out", s(&file)],
        vec!["sweep", s(&spec), "--out", s(&gone)],
        vec!["study", "--quiet", "--out", s(&gone)],
    ];
    for args in cases {
        refused(&run(&args), &["does not exist"]);
        assert!(!d.join("no").exists(), "{args:?} created a folder");
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// The smallest admissible step no longer allocates gigabytes: a job whose recorded cycle
/// would exceed the memory budget is refused before any work, naming the budget.
#[test]
fn a_step_sized_buffer_beyond_the_memory_budget_is_refused_before_any_work() {
    let d = temp("budget");
    let o = run(&[
        "optimize",
        "--evals",
        "16",
        "--step",
        "1e-6",
        "--quiet",
        "--out",
        s(&d.join("o.json")),
    ]);
    refused(&o, &["bytes of memory", "5e8 allowed"]);
    assert!(!d.join("o.json").exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// A job's gait reference with a coefficient of 1e300 is refused naming it (it printed
/// "RMS 0.00°" and wrote `null` before), and so is a sweep subject's, before any file.
#[test]
fn an_absurd_gait_reference_coefficient_is_refused_naming_it() {
    let d = temp("reference");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut reference: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root.join("data/gait_reference.json")).unwrap(),
    )
    .unwrap();
    reference["signals"]["psi_d_rad"]["series"]["a0"] = serde_json::json!(1e300);
    let job = serde_json::json!({"case": {"reference": reference}, "cmaes": {"max_evals": 16}});
    let job_path = d.join("job.json");
    std::fs::write(&job_path, job.to_string()).unwrap();
    let out = d.join("o.json");
    refused(
        &run(&[
            "optimize",
            "--job",
            s(&job_path),
            "--quiet",
            "--out",
            s(&out),
        ]),
        &["psi_d_rad.a0"],
    );
    assert!(!out.exists());
    let ref_path = d.join("ref.json");
    std::fs::write(&ref_path, reference.to_string()).unwrap();
    let spec = d.join("spec.json");
    std::fs::write(
        &spec,
        r#"{"abilities": [0.5], "subjects": [{"label": "p1", "reference": "ref.json"}], "budget": 20}"#,
    )
    .unwrap();
    let sweep = d.join("sweep");
    refused(
        &run(&["sweep", s(&spec), "--out", s(&sweep)]),
        &["psi_d_rad.a0"],
    );
    assert!(!sweep.exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// A trial in degrees under `inDegrees=no` (OpenSim's RRA/Kinematics quirk) is refused with
/// the likely cause and the way out; `--in-degrees yes` overrides the header and fits it.
#[test]
fn a_trial_in_degrees_that_says_radians_is_refused_and_in_degrees_overrides_the_header() {
    let d = temp("degrees");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/raw/opensim");
    let text = std::fs::read_to_string(root.join("subject01_walk1_ik.mot")).unwrap();
    let ik = d.join("ik.mot");
    std::fs::write(&ik, text.replacen("inDegrees=yes", "inDegrees=no", 1)).unwrap();
    let grf = root.join("subject01_walk1_grf.mot");
    refused(
        &run(&["gait", s(&ik), "--grf", s(&grf)]),
        &["beyond ±2π rad", "inDegrees=no", "--in-degrees yes"],
    );
    let o = run(&["gait", s(&ik), "--grf", s(&grf), "--in-degrees", "yes"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // One absurd sample in an honest file is refused too, naming its line and column.
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let row = lines.iter().position(|l| l.starts_with("time")).unwrap() + 5;
    let mut cols: Vec<String> = lines[row].split_whitespace().map(String::from).collect();
    cols[1] = "1e308".into();
    lines[row] = cols.join("\t");
    let bad = d.join("bad.mot");
    std::fs::write(&bad, lines.join("\n")).unwrap();
    refused(
        &run(&["gait", s(&bad), "--grf", s(&grf)]),
        &["pelvis_tilt", &format!("line {}", row + 1)],
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// Negative numbers are values, not flags: they reach the checks that name them.
#[test]
fn negative_numbers_are_accepted_as_values() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/raw/opensim");
    let (ik, grf) = (
        root.join("subject01_walk1_ik.mot"),
        root.join("subject01_walk1_grf.mot"),
    );
    refused(
        &run(&["gait", s(&ik), "--grf", s(&grf), "--threshold", "-1"]),
        &["--threshold: -1 N"],
    );
    refused(
        &run(&["gait", s(&ik), "--heel-strikes", "-1,0.6"]),
        &["heel strike at -1 s"],
    );
}

/// `report` reads study.json as strictly as every other input: an unknown key is refused.
#[test]
fn report_refuses_an_unknown_key_in_study_json() {
    let d = temp("strict-study");
    std::fs::write(d.join("study.json"), r#"{"bogus": 1}"#).unwrap();
    refused(
        &run(&["report", "--study", s(&d)]),
        &["study.json", "unknown field `bogus`"],
    );
    assert!(!d.join("report.md").exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// The result's `termination` is a stable word, not a Rust debug string (`Some(MaxEvals)`).
#[test]
fn the_results_termination_is_a_stable_word() {
    let d = temp("termination");
    let out = d.join("o.json");
    let o = run(&[
        "optimize",
        "--evals",
        "16",
        "--cycles",
        "1",
        "--quiet",
        "--out",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(r["termination"], "max_evals");
    let _ = std::fs::remove_dir_all(&d);
}

/// A `case` setting that the Fukuchi subjects set for themselves is refused naming it, not
/// silently overridden (`stride_time_s: 1e6` was accepted and ignored).
#[test]
fn a_case_setting_a_subject_list_overrides_is_refused() {
    let d = temp("override");
    let spec = d.join("spec.json");
    std::fs::write(
        &spec,
        r#"{"abilities": [0.5], "subjects": ["fukuchi"], "budget": 20, "case": {"stride_time_s": 1e6}}"#,
    )
    .unwrap();
    let sweep = d.join("sweep");
    refused(
        &run(&["sweep", s(&spec), "--out", s(&sweep)]),
        &["`case.stride_time_s`", "set their own"],
    );
    assert!(!sweep.exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// Ctrl-C during a study stops without drawing the finished case's figures (that took 8–14 s);
/// `report --study` draws what is missing later.
#[test]
fn an_interrupted_study_skips_its_figures_and_report_draws_them_later() {
    use std::io::Read;
    use std::process::Stdio;
    let dir = temp("study-figures");
    let out = dir.join("study");
    let mut child = cli()
        .args(["study", "--quiet", "--monte-carlo", "5", "--out", s(&out)])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut seen = Vec::new();
    let mut buf = [0u8; 256];
    while !String::from_utf8_lossy(&seen).contains("case ") {
        let n = stdout.read(&mut buf).unwrap();
        assert!(n > 0, "the study ended before its first case");
        seen.extend_from_slice(&buf[..n]);
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    let st = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let mut rest = Vec::new();
    let _ = stdout.read_to_end(&mut rest);
    assert_eq!(child.wait().unwrap().code(), Some(130));
    assert!(out.join("ability30_free.result.json").exists());
    assert!(
        !out.join("ability30_free_tracking.svg").exists(),
        "no figure drawn after Ctrl-C"
    );
    let o = run(&["report", "--study", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "ability30_free_tracking.svg",
        "ability30_free_tracking.png",
        "ability30_free_convergence.svg",
        "ability30_free.trajectory.csv",
    ] {
        assert!(out.join(f).exists(), "{f} drawn by report --study");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
