//! The sweep: its spec (strict, with paths), the grid it expands to, the job hashes, resuming,
//! the local engine's results against any thread count, and the command line.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use pelvic_assist::sweep::{self, hash::sha256_hex, spec::job_hash, Engine, SweepProgress};
use pelvic_assist::sweep::{expand, SweepSpec};
use pelvic_core::optimize::job::{OptimizeJob, OptimizeResult};
use serde_json::Value;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pelvic-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn spec(text: &str) -> SweepSpec {
    SweepSpec::from_json(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// The error of expanding `text` (parsing and expansion both count).
fn refused(text: &str) -> String {
    match SweepSpec::from_json(text) {
        Err(e) => e.to_string(),
        Ok(s) => expand(&s, Path::new("."))
            .map(|_| panic!("{text} was accepted"))
            .unwrap_err()
            .to_string(),
    }
}

#[test]
fn a_spec_is_read_strictly_and_every_error_names_its_key() {
    let e = refused(r#"{"abilitys": [0.3], "subjects": ["fukuchi"]}"#);
    assert!(e.contains("abilitys"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "abilities": [0.6], "subjects": ["fukuchi"]}"#);
    assert!(e.contains("`abilities` given twice"), "{e}");
    let e = refused(r#"{"abilities": [], "subjects": ["fukuchi"]}"#);
    assert!(e.contains("`abilities` is empty"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": []}"#);
    assert!(e.contains("`subjects` is empty"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": ["fukuchi"], "seeds": [1, 1]}"#);
    assert!(e.contains("`seeds`: 1 given twice"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": ["fukuchi", "fukuchi"]}"#);
    assert!(e.contains("given twice"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": ["everyone"]}"#);
    assert!(e.contains("subjects[0]"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": [{"mass_kg": 80}]}"#);
    assert!(e.contains("needs a `label`"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": [{"label": "p 1"}]}"#);
    assert!(e.contains("label `p 1`"), "{e}");
    // A case key misspelt in a subject: the subject and the key are named.
    let e = refused(r#"{"abilities": [0.3], "subjects": [{"label": "p1", "mass": 80}]}"#);
    assert!(e.contains("subject `p1`") && e.contains("mass"), "{e}");
    // A value out of range: the job validation names it with its unit and range.
    let e = refused(r#"{"abilities": [1.5], "subjects": [{"label": "p1"}]}"#);
    assert!(e.contains("ability"), "{e}");
    let e = refused(r#"{"abilities": [0.3], "subjects": [{"label": "p1", "mass_kg": 5}]}"#);
    assert!(e.contains("mass"), "{e}");
    // The verbatim objects are read as the job reads them: their paths are the job's.
    let e = refused(
        r#"{"abilities": [0.3], "subjects": [{"label": "p1"}], "objective": {"cycels": 2}}"#,
    );
    assert!(
        e.contains("job `p1_a30_s1`") && e.contains("objective") && e.contains("cycels"),
        "{e}"
    );
    let e = refused(r#"{"abilities": [0.3], "subjects": [{"label": "p1"}], "cmaes": {"seed": 3}}"#);
    assert!(e.contains("`cmaes.seed`: give it as `seeds`"), "{e}");
    let e =
        refused(r#"{"abilities": [0.3], "subjects": [{"label": "p1"}], "cmaes": {"popsize": 3}}"#);
    assert!(e.contains("popsize"), "{e}");
    // An absurd grid is refused before any job is built.
    let seeds: Vec<u64> = (0..20_000).collect();
    let e = refused(&format!(
        r#"{{"abilities": [0.1, 0.2], "subjects": ["fukuchi"], "seeds": {seeds:?}}}"#
    ));
    assert!(
        e.contains("320000 jobs") && e.contains("at most 100000"),
        "{e}"
    );
    let e = refused(r#"{"abilities": [0.3], "subjects": [{"label": "p1"}], "budget": 0}"#);
    assert!(e.contains("max_evals") || e.contains("evaluations"), "{e}");
}

#[test]
fn a_subject_gait_reference_reaches_its_jobs_case_and_changes_the_hash() {
    use pelvic_core::model::gait::{GaitCoefficients, EMBEDDED_COEFFICIENTS};
    let dir = tmp("reference");
    // The embedded reference with one coefficient changed: a reference that is not the default.
    let mut coefficients: GaitCoefficients = serde_json::from_str(EMBEDDED_COEFFICIENTS).unwrap();
    let psi = coefficients.signals.get_mut("psi_d_rad").unwrap();
    psi.series.a0 += 0.01;
    let bare = serde_json::to_string(&coefficients).unwrap();
    std::fs::write(dir.join("bare.json"), &bare).unwrap();
    // The shape `pelvic-assist gait --out` writes: the reference with the trial's timing.
    let gait_file = format!(
        r#"{{"reference": {bare}, "stride_time_s": 1.234, "belt_speed_m_s": 0.98,
            "fmu_start_values": {{}}}}"#
    );
    std::fs::write(dir.join("gait.json"), gait_file).unwrap();
    let plain = expand(
        &spec(r#"{"abilities": [0.3], "subjects": [{"label": "p1"}]}"#),
        &dir,
    )
    .unwrap();
    let bare_plan = expand(
        &spec(r#"{"abilities": [0.3], "subjects": [{"label": "p1", "reference": "bare.json"}]}"#),
        &dir,
    )
    .unwrap();
    let gait_plan = expand(
        &spec(
            r#"{"abilities": [0.3], "subjects": [
                {"label": "p1", "reference": "gait.json"},
                {"label": "p2", "reference": "gait.json", "stride_time_s": 1.5}]}"#,
        ),
        &dir,
    )
    .unwrap();
    assert_eq!(plain.jobs[0].job.case.reference, None);
    assert_eq!(
        bare_plan.jobs[0].job.case.reference.as_ref(),
        Some(&coefficients)
    );
    assert_eq!(
        gait_plan.jobs[0].job.case.reference.as_ref(),
        Some(&coefficients)
    );
    assert_eq!(gait_plan.jobs[0].job.case.stride_time_s, 1.234);
    assert_eq!(gait_plan.jobs[0].job.case.belt_speed_m_s, 0.98);
    assert_eq!(
        gait_plan.jobs[1].job.case.stride_time_s, 1.5,
        "the subject's own setting wins"
    );
    assert_ne!(plain.jobs[0].hash, bare_plan.jobs[0].hash);
    assert_ne!(bare_plan.jobs[0].hash, gait_plan.jobs[0].hash);
    let s =
        spec(r#"{"abilities": [0.3], "subjects": [{"label": "p1", "reference": "missing.json"}]}"#);
    let e = expand(&s, &dir).unwrap_err().to_string();
    assert!(e.contains("missing.json"), "{e}");
    std::fs::write(dir.join("list.json"), "[1]").unwrap();
    let s =
        spec(r#"{"abilities": [0.3], "subjects": [{"label": "p1", "reference": "list.json"}]}"#);
    let e = expand(&s, &dir).unwrap_err().to_string();
    assert!(e.contains("not a JSON object"), "{e}");
    std::fs::write(dir.join("bad.json"), r#"{"signals": 3}"#).unwrap();
    let s = spec(r#"{"abilities": [0.3], "subjects": [{"label": "p1", "reference": "bad.json"}]}"#);
    let e = expand(&s, &dir).unwrap_err().to_string();
    assert!(e.contains("p1") && e.contains("signals"), "{e}");
}

#[test]
fn the_grid_has_a_job_per_subject_ability_and_seed_with_the_spec_copied_in() {
    let abilities: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
    let text = format!(
        r#"{{"name": "cohort", "abilities": {abilities:?}, "seeds": [1, 2, 3],
            "subjects": ["fukuchi", {{"label": "tall", "height_m": 1.95, "mass_kg": 90}}],
            "budget": 1234, "objective": {{"cycles": 3}}, "pins": {{"f_g": 206.5}},
            "cmaes": {{"restart": "ipop"}}, "case": {{"harmonics": 6}}, "stability_cycles": 4,
            "dampers": true}}"#
    );
    let plan = expand(&spec(&text), Path::new(".")).unwrap();
    assert_eq!(plan.subjects.len(), 9);
    assert_eq!(plan.jobs.len(), 9 * 11 * 3);
    let mut hashes: Vec<&str> = plan.jobs.iter().map(|j| j.hash.as_str()).collect();
    hashes.sort();
    hashes.dedup();
    assert_eq!(hashes.len(), plan.jobs.len(), "every job its own hash");
    for j in &plan.jobs {
        assert_eq!(j.job.cmaes.max_evals, 1234);
        assert!(j.job.dampers, "the spec's dampers reach every job");
        assert_eq!(j.job.cmaes.seed, j.seed);
        assert_eq!(j.job.objective.cycles, 3);
        assert_eq!(j.job.pins.get("f_g"), Some(&206.5));
        assert_eq!(j.job.cmaes.restart, bipop_cmaes::RestartStrategy::Ipop);
        assert_eq!(
            j.job.case.harmonics, 6,
            "the spec's case reaches every subject"
        );
        assert_eq!(j.job.stability_cycles, 4);
        assert_eq!(j.job.ability, j.ability);
    }
    let tall = plan.jobs.iter().find(|j| j.subject == "tall").unwrap();
    assert_eq!(
        (tall.job.case.height_m, tall.job.case.mass_kg),
        (1.95, 90.0)
    );
    let s07 = plan
        .jobs
        .iter()
        .find(|j| j.subject == "fukuchi_S07")
        .unwrap();
    assert_eq!(
        (s07.job.case.mass_kg, s07.job.case.belt_speed_m_s),
        (71.75, 0.61)
    );
    assert_eq!(s07.job.name, "fukuchi_S07_a0_s1");
}

#[test]
fn a_job_hash_is_that_of_its_file_is_independent_of_spelling_and_changes_with_any_field() {
    let a = spec(r#"{"abilities": [0.3], "subjects": [{"label": "p1"}], "budget": 500}"#);
    // The same job spelt otherwise: keys reordered, defaults written out, whitespace.
    let b = spec(
        r#"{ "budget":500, "seeds":[1], "subjects":[{"mass_kg":70.0,"label":"p1"}],
             "abilities":[0.3], "objective": {"cycles": 1}, "start": "table2" }"#,
    );
    let pa = expand(&a, Path::new(".")).unwrap();
    let pb = expand(&b, Path::new(".")).unwrap();
    assert_eq!(pa.jobs[0].hash, pb.jobs[0].hash);
    let j = &pa.jobs[0];
    // The job file's bytes hash to its name, and read back as the same job.
    assert_eq!(sha256_hex(j.canonical.as_bytes()), j.hash);
    assert_eq!(OptimizeJob::from_json(&j.canonical).unwrap(), j.job);
    // Every field, nested ones too, changes the hash.
    let base: Value = serde_json::from_str(&j.canonical).unwrap();
    let edits: [(&str, Value); 10] = [
        ("/name", "other".into()),
        ("/ability", 0.31.into()),
        ("/start", "none".into()),
        ("/stability_cycles", 11.into()),
        ("/case/mass_kg", 70.5.into()),
        ("/case/tunnel_width_rad/1", 0.006.into()),
        ("/cmaes/seed", 2.into()),
        ("/cmaes/max_evals", 501.into()),
        ("/objective/cycles", 2.into()),
        ("/pins", serde_json::json!({"f_g": 100.0})),
    ];
    for (path, v) in edits {
        let mut x = base.clone();
        *x.pointer_mut(path).unwrap_or_else(|| panic!("{path}")) = v;
        let job = OptimizeJob::from_json(&x.to_string()).unwrap();
        let (_, h) = job_hash(&job).unwrap();
        assert_ne!(h, j.hash, "{path}");
    }
}

/// Counts what the sweep reports.
#[derive(Default)]
struct Count {
    total: AtomicUsize,
    already: AtomicUsize,
    ran: AtomicUsize,
    failed: AtomicUsize,
}

impl SweepProgress for Count {
    fn start(&self, total: usize, done: usize) {
        self.total.store(total, Ordering::Relaxed);
        self.already.store(done, Ordering::Relaxed);
    }
    fn job(&self, _: &str, error: Option<&str>) {
        match error {
            None => self.ran.fetch_add(1, Ordering::Relaxed),
            Some(_) => self.failed.fetch_add(1, Ordering::Relaxed),
        };
    }
    fn log(&self, _: &str) {}
}

/// A result as JSON without what differs between runs of the same job (wall time, threads).
fn comparable(r: &OptimizeResult) -> Value {
    let mut v = serde_json::to_value(r).unwrap();
    let o = v.as_object_mut().unwrap();
    o.remove("wall_time_s");
    o.remove("threads");
    v
}

const TINY: &str = r#"{"name": "tiny", "abilities": [0.2, 0.7], "seeds": [1, 2],
    "subjects": [{"label": "p1"}], "budget": 300, "stability_cycles": 3}"#;

#[test]
fn a_rerun_runs_only_the_jobs_without_a_complete_result() {
    let dir = tmp("resume");
    let spec_path = dir.join("spec.json");
    std::fs::write(&spec_path, TINY).unwrap();
    let out = dir.join("out");
    let stop = AtomicBool::new(false);
    let engine = Engine::Local { workers: 2 };
    let first = Count::default();
    let o = sweep::run(&spec_path, &out, &engine, &first, &stop).unwrap();
    assert_eq!((o.total, o.already_done, o.ran), (4, 0, 4));
    assert_eq!(first.ran.load(Ordering::Relaxed), 4);
    let plan = sweep::plan(&spec_path).unwrap();
    let path = |k: usize| sweep::store::result_path(&out, &plan.jobs[k].hash);
    let text: Vec<String> = (0..4)
        .map(|k| std::fs::read_to_string(path(k)).unwrap())
        .collect();
    let before: Vec<OptimizeResult> = text
        .iter()
        .map(|t| serde_json::from_str(t).unwrap())
        .collect();
    // Job 0 untouched; job 1 lost; job 2 half written; job 3 holds another job's result.
    std::fs::remove_file(path(1)).unwrap();
    std::fs::write(path(2), &text[2][..text[2].len() / 2]).unwrap();
    std::fs::write(path(3), &text[0]).unwrap();
    let second = Count::default();
    let o = sweep::run(&spec_path, &out, &engine, &second, &stop).unwrap();
    assert_eq!((o.total, o.already_done, o.ran), (4, 1, 3));
    assert_eq!(second.ran.load(Ordering::Relaxed), 3);
    assert_eq!(
        std::fs::read_to_string(path(0)).unwrap(),
        text[0],
        "a done job is not rerun"
    );
    for (k, b) in before.iter().enumerate().skip(1) {
        let again: OptimizeResult =
            serde_json::from_str(&std::fs::read_to_string(path(k)).unwrap()).unwrap();
        assert_eq!(
            comparable(&again),
            comparable(b),
            "job {k} redone identically"
        );
    }
    // Nothing left to do: a third run runs nothing.
    let third = Count::default();
    let o = sweep::run(&spec_path, &out, &engine, &third, &stop).unwrap();
    assert_eq!((o.already_done, o.ran), (4, 0));
    // The summary has a row per job, the report its sections and figures.
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5);
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .starts_with("job,hash,subject,ability,seed,best_seed,f_g_N"));
    assert_eq!(
        csv.lines().skip(1).filter(|l| l.contains(",true,")).count(),
        2,
        "one best seed per ability"
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("Against ability") && report.contains("support_vs_ability.png"),
        "{report}"
    );
    for f in ["support_vs_ability", "errors_vs_ability"] {
        for ext in ["png", "svg"] {
            assert!(out.join(format!("{f}.{ext}")).is_file(), "{f}.{ext}");
        }
    }
    // No temporary file is left in the results.
    let names: Vec<String> = std::fs::read_dir(out.join("results"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names
            .iter()
            .all(|n| n.ends_with(".json") && !n.starts_with('.')),
        "{names:?}"
    );
}

#[test]
fn a_job_gives_the_same_result_on_one_thread_and_on_two() {
    let plan = expand(&spec(TINY), Path::new(".")).unwrap();
    let stop = AtomicBool::new(false);
    let one = sweep::local::run_job(&plan.jobs[0], 1, &stop).unwrap();
    let two = sweep::local::run_job(&plan.jobs[0], 2, &stop).unwrap();
    assert_eq!((one.threads, two.threads), (1, 2));
    assert_eq!(comparable(&one), comparable(&two));
    assert!(one.evaluations > 0 && one.objective.is_finite());
}

#[test]
fn the_command_line_refuses_a_bad_spec_before_any_file() {
    let dir = tmp("cli");
    let spec_path = dir.join("bad.json");
    std::fs::write(
        &spec_path,
        r#"{"abilities": [0.3], "subjects": ["fukuchi"], "sedes": [1]}"#,
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pelvic-assist"))
        .args(["sweep", spec_path.to_str().unwrap(), "--out"])
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.starts_with("error: ") && err.contains("sedes"), "{err}");
    assert!(!dir.join("out").exists(), "no folder for a refused spec");
    std::fs::write(&spec_path, TINY).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pelvic-assist"))
        .args([
            "sweep",
            spec_path.to_str().unwrap(),
            "--address",
            "tcp://127.0.0.1:1",
            "--out",
        ])
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("--engine dask"), "{err}");
    assert!(!dir.join("out").exists());
}

#[test]
fn the_committed_sweeps_expand_to_their_grids() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps");
    let quick = sweep::plan(&root.join("quick.json")).unwrap();
    assert_eq!(quick.jobs.len(), 3 * 8);
    let cohort = sweep::plan(&root.join("cohort.json")).unwrap();
    assert_eq!(cohort.jobs.len(), 11 * 8 * 3);
    assert!(cohort.jobs.iter().all(|j| j.job.cmaes.max_evals == 100_000));
    // The rod-count study: n = 1..8 × 30/60/90 % × 3 seeds, the stable objective with dampers.
    let rods = sweep::plan(&root.join("rods.json")).unwrap();
    assert_eq!(rods.jobs.len(), 8 * 3 * 3);
    assert_eq!(rods.rods, (1..=8).collect::<Vec<_>>());
    assert!(rods.jobs.iter().all(|j| j.job.dampers
        && j.job.objective.kind == pelvic_core::optimize::problem::ObjectiveKind::Stable));
}

#[test]
fn a_rods_axis_gives_a_job_per_count_with_hashes_of_their_own() {
    let base = r#"{"abilities": [0.3, 0.6], "subjects": [{"label": "p"}], "seeds": [1, 2],
        "objective": {"kind": "stable"}, "dampers": true"#;
    let without = expand(&spec(&format!("{base}}}")), Path::new(".")).unwrap();
    let with = expand(
        &spec(&format!(r#"{base}, "rods": [1, 6, 8]}}"#)),
        Path::new("."),
    )
    .unwrap();
    assert_eq!(without.jobs.len(), 4);
    assert!(without.rods.is_empty());
    assert!(without
        .jobs
        .iter()
        .all(|j| j.rods == 6 && j.job.rods.is_none()));
    // A spec without the axis writes its jobs as before: no `rods` key in the hashed JSON.
    assert!(without
        .jobs
        .iter()
        .all(|j| !j.canonical.contains("\"rods\"")));
    assert_eq!(with.jobs.len(), 3 * 4);
    assert_eq!(with.rods, vec![1, 6, 8]);
    // Subject-major, then rod count, then ability, then seed.
    let names: Vec<&str> = with.jobs.iter().map(|j| j.job.name.as_str()).collect();
    assert_eq!(
        &names[..5],
        [
            "p_r1_a30_s1",
            "p_r1_a30_s2",
            "p_r1_a60_s1",
            "p_r1_a60_s2",
            "p_r6_a30_s1"
        ]
    );
    for j in &with.jobs {
        assert_eq!(j.job.rods, Some(j.rods));
        assert_eq!(j.job.start_design().unwrap().rods.len(), j.rods);
        assert_eq!(job_hash(&j.job).unwrap().1, j.hash);
    }
    // Every job its own hash: no two counts share a result file, and the 6-rod job of the
    // axis (written with its `rods`) is not the job without it.
    let mut hashes: Vec<&str> = with
        .jobs
        .iter()
        .chain(&without.jobs)
        .map(|j| j.hash.as_str())
        .collect();
    hashes.sort_unstable();
    hashes.dedup();
    assert_eq!(hashes.len(), 12 + 4);
    for bad in ["[]", "[0]", "[13]", "[2, 2]"] {
        let e = refused(&format!(r#"{base}, "rods": {bad}}}"#));
        assert!(e.contains("rods"), "{bad}: {e}");
    }
}

#[test]
fn a_sweep_over_one_and_eight_rods_reports_each_count() {
    let dir = tmp("rods");
    let spec_path = dir.join("spec.json");
    std::fs::write(
        &spec_path,
        r#"{"name": "rods-tiny", "abilities": [0.6], "subjects": [{"label": "p"}],
            "seeds": [1], "budget": 40, "objective": {"kind": "stable"}, "dampers": true,
            "stability_cycles": 3, "rods": [1, 8]}"#,
    )
    .unwrap();
    let out = dir.join("out");
    let o = sweep::run(
        &spec_path,
        &out,
        &Engine::Local { workers: 2 },
        &Count::default(),
        &AtomicBool::new(false),
    )
    .unwrap();
    assert_eq!((o.total, o.ran), (2, 2));
    let plan = sweep::plan(&spec_path).unwrap();
    let results: Vec<OptimizeResult> = plan
        .jobs
        .iter()
        .map(|j| {
            let text = std::fs::read_to_string(sweep::store::result_path(&out, &j.hash)).unwrap();
            serde_json::from_str(&text).unwrap()
        })
        .collect();
    assert_eq!(results[0].design.rods.len(), 1);
    assert_eq!(results[1].design.rods.len(), 8);
    // summary.csv: the rod count and the dampers' power of each job, from its result.
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for (line, r) in csv.lines().skip(1).zip(&results) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[col("rods")], r.design.rods.len().to_string());
        // Each count's one seed is its cell's best (seeds are compared within a count).
        assert_eq!(cells[col("best_seed")], "true", "{line}");
        let power: f64 = cells[col("damper_power_W")].parse().unwrap();
        let expected: f64 = r.dampers.iter().map(|d| d.mean_power_w).sum();
        assert!((power - expected).abs() <= 1e-12 * expected.abs().max(1.0));
        assert_eq!(
            cells[col("support_fraction_bw")].parse::<f64>().unwrap(),
            r.support_fraction_bw
        );
    }
    // The report: a row per count with its RMS (the three angles together) and ρ; the figure.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("Against the number of rods"), "{md}");
    for r in &results {
        let rms = r.one_cycle.rms_deg;
        let combined = ((rms[0] * rms[0] + rms[1] * rms[1] + rms[2] * rms[2]) / 3.0).sqrt();
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {} | 60 % |", r.design.rods.len())))
            .unwrap_or_else(|| panic!("no row of {} rods:\n{md}", r.design.rods.len()));
        assert!(
            row.contains(&format!("{combined:.2} ± 0.00")),
            "{row} ({combined})"
        );
        match r.stability.floquet_radius() {
            Some(rho) => assert!(row.contains(&format!("{rho:.3} ± 0.000")), "{row}"),
            None => assert!(row.contains("no periodic gait"), "{row}"),
        }
    }
    assert!(!md.contains("Against ability"), "one figure, against n");
    for ext in ["png", "svg"] {
        let f = out.join(format!("rms_rho_vs_rods.{ext}"));
        assert!(
            std::fs::metadata(&f).unwrap().len() > 1000,
            "{}",
            f.display()
        );
    }
}
