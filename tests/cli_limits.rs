//! The command line refuses absurd input before any work, names the value, its unit and its
//! range, ends quietly on a closed stdout, and stops at once on Ctrl-C with status 130.

mod common;

use common::{cli, run, stderr};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn temp(name: &str) -> PathBuf {
    common::temp_path("limits", name)
}

/// A refusal: exit status 1, no panic, one line naming `what` and `range`.
fn refused(o: &Output, what: &str, range: &str) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(!e.contains("panicked"), "{e}");
    assert!(
        e.contains(what) && e.contains(range),
        "expected {what} and {range}: {e}"
    );
}

#[test]
fn absurd_case_settings_are_refused_before_any_work() {
    let t = Instant::now();
    refused(
        &run(&["simulate", "--step", "1e-9"]),
        "`max_step` = 0.000000001 s",
        "[0.000001, 0.1] s",
    );
    refused(
        &run(&["simulate", "--step", "1"]),
        "`max_step` = 1 s",
        "[0.000001, 0.1] s",
    );
    refused(
        &run(&["simulate", "--stride-time", "1e6"]),
        "`stride_time` = 1000000 s",
        "[0.4, 4] s",
    );
    refused(
        &run(&["simulate", "--speed", "100"]),
        "`belt_speed` = 100 m/s",
        "[0, 3] m/s",
    );
    refused(
        &run(&["simulate", "--cycles", "0"]),
        "`cycles` = 0",
        "[1, 1000]",
    );
    refused(
        &run(&["simulate", "--mass=-3"]),
        "`mass` = -3 kg",
        "[10, 300] kg",
    );
    // Work bounds: 1000 cycles at 1 µs steps is 1.44e9 RK4 steps; recorded, 1.44e8 rows.
    refused(
        &run(&["simulate", "--max-step", "1e-6", "--cycles", "1000"]),
        "1.440e9 integrator steps",
        "1e9 allowed",
    );
    let csv = temp("huge.csv");
    refused(
        &run(&[
            "simulate",
            "--max-step",
            "1e-5",
            "--cycles",
            "1000",
            "--out",
            csv.to_str().unwrap(),
        ]),
        "1.440e8 rows",
        "2e6 allowed",
    );
    assert!(!csv.exists());
    // Refused before any work: all of these together take far less than one real run would.
    eprintln!("six refusals in {:?}", t.elapsed());
}

#[test]
fn absurd_job_files_are_refused_naming_the_key() {
    let job = temp("job.json");
    let cases: [(&str, &str, &str); 9] = [
        (
            r#"{"cmaes": {"population_size": 1000000000}}"#,
            "`population` = 1000000000",
            "[2, 10000]",
        ),
        (
            r#"{"cmaes": {"population_size": 4611686018427387904}}"#,
            "`population`",
            "[2, 10000]",
        ),
        (
            r#"{"stability_cycles": 1000000000}"#,
            "`stability_cycles` = 1000000000",
            "[1, 1000]",
        ),
        (
            r#"{"stability_cycles": 0}"#,
            "`stability_cycles` = 0",
            "[1, 1000]",
        ),
        (
            r#"{"cmaes": {"initial_sigma": 1e308}}"#,
            "`initial_sigma`",
            "[0.000000000001, 1]",
        ),
        (
            r#"{"case": {"max_step_s": 10}}"#,
            "`max_step` = 10 s",
            "[0.000001, 0.1] s",
        ),
        (
            r#"{"cmaes": {"max_evals": 100000000}, "objective": {"cycles": 1000}}"#,
            "integrator steps",
            "1e11 allowed",
        ),
        ("[]", "expected a JSON object", "an array"),
        (
            r#"{"ability": 0.3, "ability": 0.6}"#,
            "`ability` given twice",
            "job.json",
        ),
    ];
    for (text, what, range) in cases {
        std::fs::write(&job, text).unwrap();
        let out = temp("never.json");
        let o = run(&[
            "optimize",
            "--quiet",
            "--job",
            job.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        refused(&o, what, range);
        assert!(!out.exists(), "nothing written for {text}");
    }
    // Both spellings of a restart strategy are one.
    std::fs::write(
        &job,
        r#"{"cmaes": {"restart": "Ipop", "max_evals": 40}, "stability_cycles": 1}"#,
    )
    .unwrap();
    let out = temp("ipop.json");
    let o = run(&[
        "optimize",
        "--quiet",
        "--job",
        job.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--restart",
        "IPOP",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(r["job"]["cmaes"]["restart"], "ipop");
    let _ = std::fs::remove_file(job);
    let _ = std::fs::remove_file(out);
}

#[test]
fn a_study_with_bad_settings_writes_nothing() {
    let dir = temp("study");
    let out = dir.to_str().unwrap();
    for (args, what, range) in [
        (
            &["--periodic", "--periodic-cycles", "0"][..],
            "`cycles` = 0",
            "[1, 1000]",
        ),
        (
            &["--budget", "1e9"][..],
            "`budget` = 1000000000",
            "[0.0001, 100]",
        ),
        (
            &["--stable-seeds", "1000"][..],
            "`stable_seeds` = 1000",
            "[1, 100]",
        ),
    ] {
        let mut all = vec!["study", "--quiet", "--out", out];
        all.extend_from_slice(args);
        refused(&run(&all), what, range);
        assert!(!dir.exists(), "validation comes before any file");
    }
}

#[test]
fn a_report_without_or_with_a_broken_study_json_is_refused_and_writes_nothing() {
    let dir = temp("report");
    let _ = std::fs::remove_dir_all(&dir);
    let o = run(&["report", "--study", dir.to_str().unwrap()]);
    refused(&o, "study.json", "No such file");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("study.json"), "{\"options\": 3}").unwrap();
    let o = run(&["report", "--study", dir.to_str().unwrap()]);
    refused(&o, "study.json", "line 1 column");
    assert!(!dir.join("report.md").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_closed_stdout_ends_the_program_quietly() {
    let mut child = cli()
        .args(["simulate", "--cycles", "3"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader is gone before the first line
    let status = child.wait().unwrap();
    let mut e = String::new();
    child.stderr.take().unwrap().read_to_string(&mut e).unwrap();
    assert!(!e.contains("panicked"), "{e}");
    assert_eq!(status.code(), Some(141), "{e}");
}

/// Send SIGINT to `pid` (as Ctrl-C does) with the system's `kill`.
fn interrupt(pid: u32) {
    let st = Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status()
        .unwrap();
    assert!(st.success());
}

/// Wait for `child` at most `limit`; its exit code.
fn wait_at_most(child: &mut std::process::Child, limit: Duration) -> Option<i32> {
    let t = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s.code();
        }
        if t.elapsed() > limit {
            let _ = child.kill();
            panic!("still running {limit:?} after Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn ctrl_c_stops_optimize_with_status_130_keeping_the_best_design() {
    let out = temp("interrupted.json");
    let mut child = cli()
        .args([
            "optimize",
            "--quiet",
            "--evals",
            "100000000",
            "--ability",
            "0.6",
        ])
        .args(["--out", out.to_str().unwrap()])
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1500));
    interrupt(child.id());
    assert_eq!(wait_at_most(&mut child, Duration::from_secs(60)), Some(130));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(r["interrupted"], true);
    assert!(r["evaluations"].as_u64().unwrap() < 100_000_000);
    let _ = std::fs::remove_file(out);
}

#[test]
fn ctrl_c_stops_the_study_at_once_and_its_report_says_so() {
    let dir = temp("study-interrupted");
    let mut child = cli()
        .args([
            "study",
            "--quiet",
            "--monte-carlo",
            "5",
            "--out",
            dir.to_str().unwrap(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the first case to start, then press Ctrl-C.
    let mut stdout = child.stdout.take().unwrap();
    let mut seen = Vec::new();
    let mut buf = [0u8; 256];
    while !String::from_utf8_lossy(&seen).contains("case ") {
        let n = stdout.read(&mut buf).unwrap();
        assert!(n > 0, "the study ended before its first case");
        seen.extend_from_slice(&buf[..n]);
    }
    std::thread::sleep(Duration::from_millis(500));
    interrupt(child.id());
    let reader = std::thread::spawn(move || {
        let mut rest = Vec::new();
        let _ = stdout.read_to_end(&mut rest);
    });
    assert_eq!(
        wait_at_most(&mut child, Duration::from_secs(120)),
        Some(130)
    );
    reader.join().unwrap();
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("Interrupted (Ctrl-C)"), "{report}");
    assert!(report.contains("the Monte Carlo"), "names what was not run");
    // The first case ran (stopped early), the last did not.
    assert!(Path::new(&dir.join("ability30_free.design.json")).exists());
    assert!(!Path::new(&dir.join("ability0_free.design.json")).exists());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_stability_check_and_the_objective_kinds_refuse_bad_input() {
    refused(
        &run(&["stability", "--design", "table2", "--ability", "2"]),
        "`ability` = 2",
        "[0, 1]",
    );
    refused(
        &run(&["stability", "--design", "table2", "--stride-time", "9"]),
        "`stride_time` = 9 s",
        "[0.4, 4] s",
    );
    refused(
        &run(&["optimize", "--objective", "steady", "--evals", "10"]),
        "unknown objective `steady`",
        "paper, periodic, stable",
    );
    refused(
        &run(&[
            "optimize",
            "--objective",
            "stable",
            "--rho-max",
            "3",
            "--evals",
            "10",
        ]),
        "`rho_max` = 3",
        "[0.001, 1]",
    );
    // The warm start belongs to the stable objective, on the job's own case.
    for args in [
        &["optimize", "--warm-start", "--evals", "10"][..],
        &[
            "optimize",
            "--objective",
            "stable",
            "--robust",
            "fukuchi",
            "--warm-start",
            "--evals",
            "10",
        ],
    ] {
        let o = run(args);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains("`warm_start`") && e.lines().count() == 1, "{e}");
    }
    // The search step: inside its bounds, not below the case's step, not with `robust`.
    refused(
        &run(&["optimize", "--search-step", "1e-9", "--evals", "10"]),
        "`search_step` = 0.000000001 s",
        "[0.000001, 0.1] s",
    );
    refused(
        &run(&["optimize", "--search-step", "0.001", "--evals", "10"]),
        "`search_step`",
        "smaller than the case's max_step",
    );
    refused(
        &run(&[
            "study",
            "--search-step",
            "1e-9",
            "--out",
            temp("study-step").to_str().unwrap(),
        ]),
        "`search_step` = 0.000000001 s",
        "[0.000001, 0.1] s",
    );
    // The study's search step is on by default: turning it off and setting it do not go
    // together (clap's usage error, exit code 2), and nothing is written.
    let out = temp("study-no-step");
    let o = run(&[
        "study",
        "--no-search-step",
        "--search-step",
        "0.0216",
        "--out",
        out.to_str().unwrap(),
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("cannot be used with") && !e.contains("panicked"),
        "{e}"
    );
    assert!(!out.exists());
    refused(
        &run(&[
            "study",
            "--objective",
            "steady",
            "--out",
            temp("study").to_str().unwrap(),
        ]),
        "unknown objective `steady`",
        "paper, periodic, stable",
    );
    // No device, no gait: the check still runs, says so and writes its report.
    let out = temp("stability.json");
    let o = run(&[
        "stability",
        "--design",
        "none",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("no periodic gait"), "{text}");
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("\"returned\": 0"));
    let _ = std::fs::remove_file(out);
}

#[test]
fn out_dash_is_refused_not_written_as_a_file_named_dash() {
    let dir = temp("dash");
    std::fs::create_dir_all(&dir).unwrap();
    for args in [
        &["simulate", "--out", "-"][..],
        &["simulate", "--out-mot", "-"][..],
        &["stability", "--design", "table2", "--out", "-"][..],
        &["optimize", "--evals", "20", "--out", "-"][..],
        &["study", "--out", "-"][..],
        &["fmu", "--out", "-"][..],
    ] {
        let o = cli().args(args).current_dir(&dir).output().unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(
            e.contains("`-` (stdout) is not an output here"),
            "{args:?}: {e}"
        );
        assert!(!dir.join("-").exists(), "{args:?} wrote a file named -");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
