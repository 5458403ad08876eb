//! The design optimizer on the pelvic problem, and a small end-to-end study.

use bipop_cmaes::CmaesConfig;
use pelvic_assist::results::{self, StudyOptions};
use pelvic_assist::study;
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, OptimizeJob};
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveKind, ObjectiveSpec};
use pelvic_core::sim::SimContext;
use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;

fn small_job(seed: u64) -> OptimizeJob {
    let mut pins = BTreeMap::new();
    pins.insert("f_g".to_string(), 206.0);
    pins.insert("rod2.k".to_string(), 80.0);
    OptimizeJob {
        name: "t".into(),
        ability: 0.6,
        pins,
        cmaes: CmaesConfig {
            max_evals: 600,
            seed,
            ..OptimizeJob::default().cmaes
        },
        stability_cycles: 3,
        ..OptimizeJob::default()
    }
}

#[test]
fn pinned_values_stay_pinned_the_budget_is_exact_and_the_optimum_beats_the_start() {
    let stop = AtomicBool::new(false);
    let r = job::run(&small_job(3), &mut |_| {}, &stop).unwrap();
    assert_eq!(r.design.f_g_n, 206.0);
    assert_eq!(r.design.rods[1].k_n_per_m, 80.0);
    assert!(
        r.evaluations <= 600 && r.evaluations > 500,
        "{}",
        r.evaluations
    );
    assert!(
        r.objective < r.start_objective,
        "{} !< {}",
        r.objective,
        r.start_objective
    );
    r.design.validate(686.7).unwrap();
    // The reported objective is that of the reported design.
    let ctx = SimContext::default_context();
    let mut pins = BTreeMap::new();
    pins.insert("f_g".to_string(), 206.0);
    let p = DesignProblem::new(ctx, 0.6, ObjectiveSpec::default(), &r.design, &pins).unwrap();
    let e = p.evaluate(&p.free_start());
    assert!((e.objective - r.objective).abs() <= 1e-9 * r.objective);
}

#[test]
fn same_seed_same_result_whatever_the_thread_count() {
    let stop = AtomicBool::new(false);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| job::run(&small_job(11), &mut |_| {}, &stop).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.design, b.design);
    assert_eq!(a.objective.to_bits(), b.objective.to_bits());
    let c = job::run(&small_job(12), &mut |_| {}, &stop).unwrap();
    assert_ne!(
        a.design, c.design,
        "a different seed should explore differently"
    );
}

#[test]
fn constraint_handling_ranks_infeasible_below_diverged_below_finished() {
    let ctx = SimContext::default_context();
    let p = DesignProblem::new(
        ctx.clone(),
        0.0,
        ObjectiveSpec::default(),
        &Design::table2(),
        &BTreeMap::new(),
    )
    .unwrap();
    let finished = p.evaluate(&p.free_start());
    assert!(finished.summary.as_ref().unwrap().failure.is_none());
    let mut inside = p.free_start();
    inside[1] = 0.05; // rod 1 anchor x
    inside[2] = 0.05; // rod 1 anchor y: inside the keep-out
    assert!(!p.feasible(&inside));
    let infeasible = p.evaluate(&inside);
    let none = DesignProblem::new(
        ctx.clone(),
        1.0,
        ObjectiveSpec {
            cycles: 3,
            ..ObjectiveSpec::default()
        },
        &Design::none(),
        &BTreeMap::new(),
    )
    .unwrap();
    let diverged = none.evaluate(&none.free_start());
    assert!(diverged.summary.as_ref().unwrap().failure.is_some());
    assert!(
        finished.objective < ctx.j_cap
            && ctx.j_cap < diverged.objective
            && diverged.objective < infeasible.objective
    );
    // Bad pins are named.
    let mut bad = BTreeMap::new();
    bad.insert("rod9.k".to_string(), 1.0);
    assert!(DesignProblem::new(
        ctx.clone(),
        0.0,
        ObjectiveSpec::default(),
        &Design::table2(),
        &bad
    )
    .unwrap_err()
    .to_string()
    .contains("rod9.k"));
    bad.clear();
    bad.insert("rod1.k".to_string(), 1000.0);
    assert!(
        DesignProblem::new(ctx, 0.0, ObjectiveSpec::default(), &Design::table2(), &bad)
            .unwrap_err()
            .to_string()
            .contains("rod1.k")
    );
}

#[test]
fn anchors_pinned_inside_the_keep_out_are_refused_and_a_start_inside_is_repaired() {
    let ctx = SimContext::default_context();
    let mut pins = BTreeMap::new();
    pins.insert("rod1.x_o".to_string(), 0.05);
    pins.insert("rod1.y_o".to_string(), -0.05);
    let e = DesignProblem::new(ctx, 0.0, ObjectiveSpec::default(), &Design::table2(), &pins)
        .unwrap_err();
    assert!(
        e.to_string().contains("rod 1") && e.to_string().contains("keep-out"),
        "{e}"
    );
    // A start design with an anchor on the axis still optimizes to a valid design.
    let mut start = Design::table2();
    start.rods[2].x_o_m = 0.0;
    start.rods[2].y_o_m = 0.0;
    let path = std::env::temp_dir().join(format!("pelvic-start-{}.json", std::process::id()));
    std::fs::write(&path, start.to_json()).unwrap();
    let job = OptimizeJob {
        start: path.to_str().unwrap().into(),
        cmaes: CmaesConfig {
            max_evals: 100,
            ..OptimizeJob::default().cmaes
        },
        stability_cycles: 1,
        ..OptimizeJob::default()
    };
    let r = job::run(&job, &mut |_| {}, &AtomicBool::new(false)).unwrap();
    r.design.validate(686.7).unwrap();
    let _ = std::fs::remove_file(path);
}

#[test]
fn periodic_objective_penalises_cycle_to_cycle_mismatch() {
    let ctx = SimContext::default_context();
    let plain = DesignProblem::new(
        ctx.clone(),
        0.0,
        ObjectiveSpec {
            cycles: 2,
            ..ObjectiveSpec::default()
        },
        &Design::table2(),
        &BTreeMap::new(),
    )
    .unwrap();
    let periodic = DesignProblem::new(
        ctx,
        0.0,
        ObjectiveSpec {
            cycles: 2,
            ..ObjectiveSpec::of(ObjectiveKind::Periodic)
        },
        &Design::table2(),
        &BTreeMap::new(),
    )
    .unwrap();
    let (a, b) = (
        plain.evaluate(&plain.free_start()),
        periodic.evaluate(&periodic.free_start()),
    );
    assert!(b.periodic_penalty > 0.0);
    assert!((b.objective - a.objective - b.periodic_penalty).abs() <= 1e-9 * b.objective);
}

#[test]
fn a_small_study_writes_every_file_and_improves_on_the_start() {
    let dir = std::env::temp_dir().join(format!("pelvic-study-{}", std::process::id()));
    let opts = StudyOptions {
        out_dir: dir.clone(),
        budget: 0.004,
        periodic: true,
        periodic_cycles: 2,
        monte_carlo_samples: 20,
        stability_cycles: 3,
        stable_seeds: 2,
        ..StudyOptions::default()
    };
    let stop = AtomicBool::new(false);
    let res = study::run(&opts, &mut |_| {}, &mut |_, _| {}, &stop).unwrap();
    let ctx = opts.case.context(true).unwrap();
    assert_eq!(res.cases.len(), 5);
    assert_eq!(res.periodic_cases.len(), 5);
    for (c, r) in &res.periodic_cases {
        assert!(
            r.job.objective.kind == ObjectiveKind::Periodic && r.job.objective.cycles == 2,
            "{}",
            c.name
        );
        assert!(dir
            .join(format!("{}_periodic.design.json", c.name))
            .exists());
    }
    // The section "gaits that last": per case paper, periodic, stable, and stable + dampers
    // once per seed.
    assert_eq!(res.lasting.len(), 25);
    for row in &res.lasting {
        let stable = row.variant.starts_with("stable");
        if stable {
            let mut suffix = if row.variant == "stable + dampers" {
                "_stable_dampers".to_string()
            } else {
                "_stable".to_string()
            };
            if row.replicate > 0 {
                suffix += &format!("_seed{}", row.seed);
            }
            for ext in [".design.json", ".result.json", ".robustness.json"] {
                assert!(dir.join(format!("{}{suffix}{ext}", row.case)).exists());
            }
        }
        // Only the damped search may add dampers; without them no power is dissipated.
        assert_eq!(
            row.design.has_dampers(),
            row.variant == "stable + dampers" && row.design.has_dampers()
        );
        if !row.design.has_dampers() {
            assert_eq!(row.damper_power_w, 0.0);
        }
        assert!(row.robustness.returned <= 62);
    }
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("Gaits that last"));
    every_optimum_has_its_file_set(&res, &dir, &report, opts.stability_cycles);
    report_renders_as_gfm(&report);
    // Each objective's throughput: a row per objective run, with evaluations per second.
    assert!(report
        .contains("| objective | jobs | evaluations | wall time (s) | evaluations per second |"));
    let paper_row = format!("| paper | {} |", res.cases.len());
    assert!(report.contains(&paper_row), "{paper_row}");
    assert!(report.contains("| stable + dampers | "));
    // No periodic gait is said in words, never as a radius of -1 or the reference's radius.
    assert!(!report.contains("-1.000") && !report.contains("no orbit"));
    // The targets need the full budget, and the report says so when they are missed.
    if !report.contains("5 of 5 cases meet every target") {
        assert!(
            report.contains("the tracking targets need the full budget"),
            "{report}"
        );
    }
    let stable_spec = ObjectiveSpec {
        rho_max: opts.rho_max,
        ..ObjectiveSpec::of(ObjectiveKind::Stable)
    };
    let mut cases_meeting = 0;
    for (k, ((c, paper), (_, periodic))) in res.cases.iter().zip(&res.periodic_cases).enumerate() {
        let pins = c.pins(ctx.model.body_weight_n());
        // The damped job ran once per seed, seeds apart by the stride, from one start.
        let damped: Vec<_> = res
            .lasting
            .iter()
            .filter(|r| r.case == c.name && r.variant == "stable + dampers")
            .collect();
        let seeds: Vec<u64> = damped.iter().map(|r| r.seed).collect();
        let k = k as u64;
        assert_eq!(
            seeds,
            [opts.seed + k, opts.seed + k + results::SEED_STRIDE],
            "{}",
            c.name
        );
        assert!(damped
            .iter()
            .all(|r| r.started_from == damped[0].started_from));
        // Its warm start scores no worse than any candidate: the paper and the periodic
        // optimum, each with every trial damper on every rod.
        let cost = |d: &Design| {
            let p =
                DesignProblem::with_dampers(ctx.clone(), c.ability, stable_spec, d, &pins, true)
                    .unwrap();
            p.evaluate(&p.free_start()).objective
        };
        let start_file = dir.join(format!("{}_stable_dampers.start.design.json", c.name));
        let start = Design::load(start_file.to_str().unwrap()).unwrap();
        let start_cost = cost(&start);
        for candidate in [&paper.design, &periodic.design] {
            for damping in results::START_DAMPING_N_S_PER_M {
                let mut d = candidate.clone();
                d.rods.iter_mut().for_each(|r| r.c_n_s_per_m = damping);
                assert!(
                    start_cost <= cost(&d),
                    "{}: start {start_cost} > {}",
                    c.name,
                    cost(&d)
                );
            }
        }
        assert!(start
            .rods
            .iter()
            .all(|r| r.c_n_s_per_m == start.rods[0].c_n_s_per_m));
        // The report's count of cases meeting every target, recomputed from the rows.
        let one = res
            .lasting
            .iter()
            .find(|r| r.case == c.name && r.variant == "paper")
            .and_then(|r| r.one_cycle_rms_deg);
        let meets = damped.iter().all(|r| {
            let rob = &r.robustness;
            rob.gait
                .as_ref()
                .is_some_and(|g| g.spectral_radius <= opts.rho_max)
                && rob.returned == rob.starts.len()
                && rob.long_run_cycles_completed == rob.long_run_cycles
                && match (r.rms_on_gait_deg, one) {
                    (Some(rms), Some(one)) => (0..3).all(|i| rms[i] <= 2.0 * one[i]),
                    _ => false,
                }
        });
        cases_meeting += meets as usize;
    }
    assert!(
        report.contains(&format!("{cases_meeting} of 5 cases meet every target")),
        "the report's count differs from {cases_meeting}"
    );
    // study.json holds everything the report says: written again from it, it is the same.
    std::fs::remove_file(dir.join("report.md")).unwrap();
    study::rewrite_report(&dir).unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.join("report.md")).unwrap(),
        report
    );
    for (c, r) in &res.cases {
        assert!(
            r.objective < r.start_objective,
            "{}: {} !< start {}",
            c.name,
            r.objective,
            r.start_objective
        );
        for suffix in [
            ".design.json",
            ".result.json",
            ".trajectory.csv",
            ".trajectory_3cycles.csv",
            "_tracking.svg",
            "_tracking.png",
            "_convergence.png",
            "_tracking_3cycles.png",
        ] {
            let f = dir.join(format!("{}{suffix}", c.name));
            assert!(
                f.metadata().map(|m| m.len() > 0).unwrap_or(false),
                "missing {}",
                f.display()
            );
        }
        // The FMU start values name real FMU parameters and carry the design's values.
        let sv: BTreeMap<String, f64> = serde_json::from_str(
            &std::fs::read_to_string(dir.join(format!("{}.fmu_start_values.json", c.name)))
                .unwrap(),
        )
        .unwrap();
        assert_eq!(sv.len(), 56); // 55 design values + ability
        for name in sv.keys() {
            let v = pelvic_fmu::variables::by_name(name)
                .unwrap_or_else(|| panic!("{name} is not an FMU variable"));
            assert!(v.start.is_some(), "{name} is not a parameter");
        }
        assert_eq!(sv["device.f_g"], r.design.f_g_n);
        assert_eq!(sv["device.rod[3].y_o"], r.design.rods[2].y_o_m);
        assert_eq!(sv["device.rod[6].d_s"], r.design.rods[5].d_s_m);
        assert_eq!(sv["subject.ability"], c.ability);
        // The written design loads back, as `simulate --design` and the FMU read it.
        let d = Design::load(
            dir.join(format!("{}.design.json", c.name))
                .to_str()
                .unwrap(),
        )
        .unwrap();
        assert_eq!(d, r.design);
    }
    let fixed = res
        .cases
        .iter()
        .find(|(c, _)| c.support_fixed_bw.is_some())
        .unwrap();
    assert!((fixed.1.support_fraction_bw - 0.30).abs() < 1e-12);
    for f in [
        "report.md",
        "report.html",
        "study.json",
        "table2_paper_tracking.png",
        "sensitivity_monte_carlo.png",
    ] {
        assert!(dir.join(f).exists(), "missing {f}");
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("ability60_support30") && md.contains("Floquet"));
    assert_eq!(res.sensitivity.as_ref().map(Vec::len), Some(9));
    assert!(res.interrupted.is_none());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_study_with_no_budget_is_refused_naming_the_setting_before_any_file() {
    let dir = std::env::temp_dir().join(format!("pelvic-study-nobudget-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for (opts, name) in [
        (
            StudyOptions {
                out_dir: dir.clone(),
                budget: 0.0,
                ..StudyOptions::default()
            },
            "`budget` = 0",
        ),
        (
            StudyOptions {
                out_dir: dir.clone(),
                periodic: true,
                periodic_cycles: 0,
                ..StudyOptions::default()
            },
            "`cycles` = 0",
        ),
        (
            StudyOptions {
                out_dir: dir.clone(),
                stable_seeds: 0,
                ..StudyOptions::default()
            },
            "`stable_seeds` = 0",
        ),
    ] {
        let stop = AtomicBool::new(false);
        let e = study::run(&opts, &mut |_| {}, &mut |_, _| {}, &stop).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
        assert!(e.to_string().contains("outside its bounds"), "{e}");
        assert!(!dir.exists(), "validation comes before any file");
    }
}

#[test]
fn the_dampers_are_searched_only_when_asked() {
    let ctx = SimContext::default_context();
    let start = Design::table2();
    let none = BTreeMap::new();
    let paper =
        DesignProblem::new(ctx.clone(), 0.3, ObjectiveSpec::default(), &start, &none).unwrap();
    // The paper's 9n + 1 values, in their order: the damper-free search is the one of before.
    assert_eq!(paper.free.len(), 55);
    assert_eq!(paper.design(&paper.free_start()), start);
    let damped = DesignProblem::with_dampers(
        ctx.clone(),
        0.3,
        ObjectiveSpec::default(),
        &start,
        &none,
        true,
    )
    .unwrap();
    assert_eq!(damped.free.len(), 61);
    // A damper changes the objective: the search over c is not empty.
    let mut x = damped.free_start();
    let c1 = damped
        .free
        .iter()
        .position(|&i| {
            i == pelvic_core::quantity::DesignValue::parse("rod1.c", 6)
                .unwrap()
                .index(6)
        })
        .unwrap();
    x[c1] = 30.0;
    assert_eq!(damped.design(&x).rods[0].c_n_s_per_m, 30.0);
    assert_ne!(
        damped.evaluate(&x).objective,
        damped.evaluate(&damped.free_start()).objective
    );
    // A pinned damper outside its box is refused by name.
    let mut bad = BTreeMap::new();
    bad.insert("rod2.c".to_string(), 300.0);
    let e = DesignProblem::with_dampers(ctx, 0.3, ObjectiveSpec::default(), &start, &bad, true)
        .unwrap_err()
        .to_string();
    assert!(e.contains("rod2.c"), "{e}");
}

/// Every optimum the study writes (paper, periodic, stable, stable + dampers at every seed)
/// has the same files and the same report tables: design, FMU start values, result,
/// trajectories over one and `cycles` cycles, tracking and convergence figures, a Table 2
/// style table, a fabrication table and, for a damped design, a damper table.
fn every_optimum_has_its_file_set(
    res: &results::StudyResult,
    dir: &std::path::Path,
    report: &str,
    cycles: usize,
) {
    // 5 cases × (stable + the damped job at 2 seeds).
    assert_eq!(res.stable_cases.len(), 15);
    let damped = res
        .stable_cases
        .iter()
        .filter(|(_, r)| r.job.dampers)
        .count();
    assert_eq!(damped, 10);
    for (pc, r) in res
        .cases
        .iter()
        .chain(&res.periodic_cases)
        .chain(&res.stable_cases)
    {
        let name = &r.job.name;
        for suffix in [
            ".design.json".to_string(),
            ".fmu_start_values.json".into(),
            ".result.json".into(),
            ".trajectory.csv".into(),
            format!(".trajectory_{cycles}cycles.csv"),
            "_tracking.png".into(),
            "_tracking.svg".into(),
            format!("_tracking_{cycles}cycles.png"),
            "_convergence.png".into(),
        ] {
            let f = dir.join(format!("{name}{suffix}"));
            assert!(f.is_file(), "{} missing", f.display());
        }
        let start: BTreeMap<String, f64> = serde_json::from_str(
            &std::fs::read_to_string(dir.join(format!("{name}.fmu_start_values.json"))).unwrap(),
        )
        .unwrap();
        assert_eq!(start["subject.ability"], pc.ability, "{name}");
        assert_eq!(start["device.f_g"], r.design.f_g_n, "{name}");
        if r.design.has_dampers() {
            // (A zero coefficient is left out: the FMU's default.)
            let c = |i: usize| {
                start
                    .get(&format!("device.rod[{i}].c"))
                    .copied()
                    .unwrap_or(0.0)
            };
            for (i, rod) in r.design.rods.iter().enumerate() {
                assert_eq!(
                    c(i + 1),
                    rod.c_n_s_per_m,
                    "{name}: the damper reaches the FMU"
                );
            }
        }
        let csv = std::fs::read_to_string(dir.join(format!("{name}.trajectory.csv"))).unwrap();
        assert!(
            csv.starts_with("time,") && csv.lines().count() > 100,
            "{name}"
        );
        assert!(
            report.contains(&format!("### {name} (f_g = ")),
            "{name}: Table 2 style table"
        );
        assert!(
            report.contains(&format!("Fabrication view, {name} (")),
            "{name}: fabrication table"
        );
        assert_eq!(
            report.contains(&format!("Dampers, {name} (")),
            !r.dampers.is_empty(),
            "{name}: damper table"
        );
        assert!(
            report.contains(&format!("]({name}_convergence.png)")),
            "{name}"
        );
    }
}

/// `report` parsed as CommonMark with GitHub's tables: every table the Markdown writes (one
/// delimiter row `|---|…` each) is a table to the parser, and a cell holding `|det DP|^(1/6)`
/// stays one cell.
fn report_renders_as_gfm(report: &str) {
    use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};
    let written = report.lines().filter(|l| l.starts_with("|---|")).count();
    let mut tables = 0;
    let mut cells: Vec<String> = Vec::new();
    let mut in_cell = false;
    for e in Parser::new_ext(report, Options::ENABLE_TABLES) {
        match e {
            Event::Start(Tag::Table(_)) => tables += 1,
            Event::Start(Tag::TableCell) => {
                in_cell = true;
                cells.push(String::new());
            }
            Event::End(TagEnd::TableCell) => in_cell = false,
            Event::Text(t) | Event::Code(t) if in_cell => cells.last_mut().unwrap().push_str(&t),
            _ => {}
        }
    }
    assert!(written > 10, "{written} tables written");
    assert_eq!(tables, written, "tables the parser sees / tables written");
    assert!(
        cells.iter().any(|c| c == "|det DP|^(1/6)"),
        "the bound's header is one cell"
    );
}
