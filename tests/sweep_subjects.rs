//! The sweep option `"check_subjects": "fukuchi"`: each job's optimum checked on each Fukuchi
//! subject. The summary's columns and the report's table are checked against each job's result
//! file (its per-subject rows), and an unknown set is refused before any file.

use std::path::PathBuf;
use std::process::Command;

use pelvic_core::optimize::job::OptimizeResult;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pelvic-sweep-subj-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn spec(check: &str) -> String {
    let start = format!(
        "{}/crates/core/tests/data/study-b5a582c/ability30_free_stable_dampers.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    format!(
        r#"{{"name": "subjects", "abilities": [0.3], "subjects": [{{"label": "p1"}}],
            "budget": 8, "objective": {{"kind": "stable"}}, "dampers": true,
            "start": "{start}", "stability_cycles": 2, "check_subjects": "{check}"}}"#
    )
}

fn sweep(dir: &std::path::Path, text: &str) -> std::process::Output {
    let spec_path = dir.join("spec.json");
    std::fs::write(&spec_path, text).unwrap();
    Command::new(env!("CARGO_BIN_EXE_pelvic-assist"))
        .args(["sweep", spec_path.to_str().unwrap(), "--out"])
        .arg(dir.join("out"))
        .output()
        .unwrap()
}

#[test]
fn each_jobs_optimum_is_checked_on_each_subject_and_summarised() {
    let dir = tmp("run");
    let o = sweep(&dir, &spec("fukuchi"));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = dir.join("out");
    let results: Vec<OptimizeResult> = std::fs::read_dir(out.join("results"))
        .unwrap()
        .map(|e| {
            serde_json::from_str(&std::fs::read_to_string(e.unwrap().path()).unwrap()).unwrap()
        })
        .collect();
    assert_eq!(results.len(), 1);
    let r = &results[0];
    let c = r.subjects.as_ref().expect("the job's per-subject check");
    assert_eq!(c.rows.len(), 8);
    assert_eq!(c.stable_count, c.rows.iter().filter(|x| x.stable).count());
    for x in &c.rows {
        assert_eq!(
            x.stable,
            x.spectral_radius.is_some_and(|v| v < 1.0)
                && x.returned == x.starts
                && x.cycles_completed == x.cycles
        );
    }

    // summary.csv: the four columns, read by name, equal the result's.
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), row.len());
    let get = |name: &str| row[header.iter().position(|h| *h == name).unwrap()];
    assert_eq!(get("subjects_stable"), c.stable_count.to_string());
    assert_eq!(get("subjects_checked"), "8");
    let worst_rho = c
        .rows
        .iter()
        .filter_map(|x| x.spectral_radius)
        .fold(0.0, f64::max);
    assert_eq!(get("subjects_worst_rho").parse::<f64>().unwrap(), worst_rho);
    let worst_rms = c
        .rows
        .iter()
        .filter_map(|x| x.last_rms_deg)
        .map(|v| v[0].max(v[1]).max(v[2]))
        .fold(0.0, f64::max);
    assert_eq!(
        get("subjects_worst_rms_deg").parse::<f64>().unwrap(),
        worst_rms
    );

    // report.md: the table, one row for the job.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let line = md
        .lines()
        .find(|l| l.starts_with(&format!("| {} |", r.job.name)))
        .unwrap_or_else(|| panic!("no row of the job in\n{md}"));
    assert!(
        line.contains(&format!("| {} of 8 |", c.stable_count)),
        "{line}"
    );
    assert!(
        md.contains("| job | ability | support (% BW) | stable on |"),
        "{md}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unknown_subject_set_is_refused_before_any_file() {
    let dir = tmp("bad");
    let o = sweep(&dir, &spec("nobody"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.starts_with("error: ") && err.contains("nobody") && err.contains("fukuchi"),
        "{err}"
    );
    assert!(!dir.join("out").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
