//! One device, many patients in a study folder: `stability --subjects fukuchi --study DIR`
//! checks every damped stable optimum of the folder's study.json on each Fukuchi subject,
//! writes subjects.json and the report again, and the report (also `report --study`) has one
//! more GitHub table: one row per optimum, its counts consistent with the per-subject rows.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use pelvic_assist::results::{paper_cases, StudyOptions, StudyResult, StudySubjects};
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, OptimizeJob};
use pelvic_core::optimize::problem::{ObjectiveKind, ObjectiveSpec};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn run(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_pelvic-assist"))
        .current_dir(ROOT)
        .args(args)
        .output()
        .unwrap()
}

fn ok(o: &std::process::Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The GitHub tables of a Markdown text as the parser sees them: rows of cells (header first).
fn tables(md: &str) -> Vec<Vec<Vec<String>>> {
    use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};
    let mut out: Vec<Vec<Vec<String>>> = Vec::new();
    let mut in_cell = false;
    for e in Parser::new_ext(md, Options::ENABLE_TABLES) {
        match e {
            Event::Start(Tag::Table(_)) => out.push(Vec::new()),
            Event::Start(Tag::TableHead) | Event::Start(Tag::TableRow) => {
                out.last_mut().unwrap().push(Vec::new())
            }
            Event::Start(Tag::TableCell) => {
                in_cell = true;
                out.last_mut()
                    .unwrap()
                    .last_mut()
                    .unwrap()
                    .push(String::new());
            }
            Event::End(TagEnd::TableCell) => in_cell = false,
            Event::Text(t) | Event::Code(t) if in_cell => out
                .last_mut()
                .unwrap()
                .last_mut()
                .unwrap()
                .last_mut()
                .unwrap()
                .push_str(&t),
            _ => {}
        }
    }
    let written = md.lines().filter(|l| l.starts_with("|---|")).count();
    assert_eq!(
        out.len(),
        written,
        "tables the parser sees / tables written"
    );
    out
}

/// A study folder holding a study.json whose stable cases are two damped optima: the study's
/// 30 % one (stable on every subject in docs/subjects) and the 90 % seed-203 one (on 4 of 8).
fn study_folder() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pelvic-study-subjects-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    // A real damped stable job's result (tiny budget), its design then set to each optimum.
    let design_path =
        |n: &str| format!("{ROOT}/crates/core/tests/data/study-b5a582c/{n}.design.json");
    let mut j = OptimizeJob {
        name: "ability30_free_stable_dampers".into(),
        ability: 0.3,
        start: design_path("ability30_free_stable_dampers"),
        objective: ObjectiveSpec::of(ObjectiveKind::Stable),
        dampers: true,
        stability_cycles: 2,
        ..OptimizeJob::default()
    };
    j.cmaes.max_evals = 8;
    let r = job::run(&j, &mut |_| {}, &AtomicBool::new(false)).unwrap();
    let case = |name: &str| paper_cases().into_iter().find(|c| c.name == name).unwrap();
    let mut a = r.clone();
    a.design = Design::load(&design_path("ability30_free_stable_dampers")).unwrap();
    let mut b = r;
    b.job.name = "ability90_free_stable_dampers_seed203".into();
    b.job.ability = 0.9;
    b.design = Design::load(&design_path("ability90_free_stable_dampers_seed203")).unwrap();
    let result = StudyResult {
        options: StudyOptions {
            out_dir: dir.clone(),
            ..StudyOptions::default()
        },
        cases: Vec::new(),
        periodic_cases: Vec::new(),
        lasting: Vec::new(),
        stable_cases: vec![(case("ability30_free"), a), (case("ability90_free"), b)],
        table2: None,
        sensitivity: None,
        monte_carlo: None,
        interrupted: None,
        grf_validation: None,
        wall_time_s: 1.0,
    };
    std::fs::write(
        dir.join("study.json"),
        serde_json::to_string(&result).unwrap(),
    )
    .unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn the_subjects_table_of_a_study_counts_what_its_rows_say() {
    let dir = study_folder();
    ok(&run(&["report", "--study", s(&dir)]));
    let before = tables(&std::fs::read_to_string(dir.join("report.md")).unwrap());
    assert!(!before.iter().any(|t| t[0].iter().any(|c| c == "stable on")));

    let out = ok(&run(&[
        "stability",
        "--subjects",
        "fukuchi",
        "--study",
        s(&dir),
    ]));
    let subjects: StudySubjects = pelvic_core::json::from_str_strict(
        &std::fs::read_to_string(dir.join("subjects.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        subjects
            .designs
            .iter()
            .map(|d| d.name.as_str())
            .collect::<Vec<_>>(),
        [
            "ability30_free_stable_dampers",
            "ability90_free_stable_dampers_seed203"
        ]
    );
    // Each design's counts are those of its rows.
    for d in &subjects.designs {
        let c = &d.check;
        assert_eq!(c.rows.len(), 8, "{}", d.name);
        for r in &c.rows {
            let stable = r.spectral_radius.is_some_and(|v| v < 1.0)
                && r.returned == r.starts
                && r.starts == 62
                && r.cycles_completed == r.cycles
                && r.cycles == 100;
            assert_eq!(r.stable, stable, "{} {}", d.name, r.subject);
        }
        assert_eq!(c.stable_count, c.rows.iter().filter(|r| r.stable).count());
        let rhos: Vec<f64> = c.rows.iter().filter_map(|r| r.spectral_radius).collect();
        if rhos.len() == 8 {
            assert_eq!(c.worst_rho, rhos.iter().copied().reduce(f64::max));
        } else {
            assert_eq!(c.worst_rho, None);
        }
        let rms: Vec<f64> = c
            .rows
            .iter()
            .filter_map(|r| r.last_rms_deg.map(|v| v[0].max(v[1]).max(v[2])))
            .collect();
        assert_eq!(rms.len(), 8);
        assert_eq!(c.worst_rms_deg, rms.iter().copied().reduce(f64::max));
    }
    // The premise of the table (docs/subjects): one holds on every subject, one does not.
    assert_eq!(subjects.designs[0].check.stable_count, 8);
    assert!(subjects.designs[1].check.stable_count < 8);
    assert!(
        out.contains("1 of 2 damped optima stable on every subject"),
        "{out}"
    );

    // The report, as the command wrote it and as `report --study` writes it again.
    for pass in 0..2 {
        if pass == 1 {
            ok(&run(&["report", "--study", s(&dir)]));
        }
        let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
        let after = tables(&md);
        assert_eq!(after.len(), before.len() + 1);
        let t = after
            .iter()
            .find(|t| t[0].iter().any(|c| c == "stable on"))
            .expect("the subjects table");
        let col = |name: &str| t[0].iter().position(|c| c == name).unwrap();
        assert_eq!(t.len(), 1 + subjects.designs.len());
        for (row, d) in t[1..].iter().zip(&subjects.designs) {
            let c = &d.check;
            assert_eq!(row[col("design")], d.name);
            assert_eq!(
                row[col("stable on")],
                format!("{} of {}", c.stable_count, c.rows.len())
            );
            let fails: Vec<&str> = c
                .rows
                .iter()
                .filter(|r| !r.stable)
                .map(|r| &r.subject["fukuchi_".len()..])
                .collect();
            let cell = &row[col("not stable for")];
            if fails.is_empty() {
                assert_eq!(cell, "—");
            } else {
                assert_eq!(cell, &fails.join(", "));
            }
            if let Some(r) = c.worst_rho {
                assert_eq!(row[col("worst ρ")], format!("{r:.3}"));
            }
            assert!(!row.iter().any(|c| c.contains("NaN")));
        }
        assert!(
            md.contains("stable on every subject for 1 of 2 optima"),
            "{md}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
