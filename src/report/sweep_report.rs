//! A sweep's report section (`report.md`, `report.html` of the sweep folder): the grid, the
//! subjects, per ability the mean ± SD across subjects of the support, the RMS errors and the
//! Floquet radius ρ (each subject at its best seed), the support per subject, and the figures.

use super::document::Doc;
use crate::sweep::summary::{ability_stats, best_seeds, rod_stats, Done, MeanSd};
use crate::sweep::Plan;

/// `mean ± sd` with `d` decimals after scaling by `k`, or `–` without values.
fn ms(m: &MeanSd, k: f64, d: usize) -> String {
    if m.n == 0 {
        "–".into()
    } else {
        format!("{:.d$} ± {:.d$}", k * m.mean, k * m.sd)
    }
}

/// The report of `plan` with the results in `done` and the `figures` (caption, file).
pub fn sweep_report(plan: &Plan, done: &[Done], figures: &[(String, String)]) -> Doc {
    let mut d = Doc::new(&format!("pelvic-assist sweep {}", plan.name));
    d.h(1, &format!("Sweep `{}`", plan.name));
    let first = plan.jobs.first().map(|j| &j.job);
    d.p(&format!(
        "{} × {}{} × {} = {} optimizations; {} have results{}. Objective {}; {} evaluations per job; start `{}`; pins {}.",
        count(plan.subjects.len(), "subject"),
        if plan.rods.is_empty() {
            String::new()
        } else {
            format!("{} rod counts × ", plan.rods.len())
        },
        count(plan.abilities.len(), "abilit"),
        count(plan.seeds.len(), "seed"),
        plan.jobs.len(),
        done.len(),
        if done.len() < plan.jobs.len() {
            format!(" (**{} missing**: rerun the sweep to run them)", plan.jobs.len() - done.len())
        } else {
            String::new()
        },
        first.map(|j| serde_json::to_string(&j.objective).unwrap_or_default()).unwrap_or_default(),
        first.map(|j| j.cmaes.max_evals).unwrap_or(0),
        first.map(|j| j.start.as_str()).unwrap_or(""),
        first.map(|j| serde_json::to_string(&j.pins).unwrap_or_default()).unwrap_or_default(),
    ));
    if !plan.rods.is_empty() {
        rods_section(&mut d, plan, done);
    }
    d.h(2, "Subjects");
    d.table(
        &[
            "subject",
            "mass (kg)",
            "height (m)",
            "belt speed (m/s)",
            "stride time (s)",
            "notes",
        ],
        plan.subjects
            .iter()
            .map(|s| {
                vec![
                    s.label.clone(),
                    format!("{:.2}", s.case.mass_kg),
                    format!("{:.3}", s.case.height_m),
                    format!("{:.2}", s.case.belt_speed_m_s),
                    format!("{:.3}", s.case.stride_time_s),
                    s.notes.join("; "),
                ]
            })
            .collect(),
    );
    if plan.rods.len() > 1 {
        for (caption, file) in figures {
            d.img(caption, file);
        }
        d.p("Every job's result is `results/<hash>.json` (the `optimize --job` result of `jobs/<hash>.json`, whose bytes hash to its name); one row per job in `summary.csv`.");
        return d;
    }
    d.h(
        2,
        "Against ability (mean ± SD across subjects, each at its best seed)",
    );
    d.p("Support f_g in % of each subject's body weight; RMS errors over one gait cycle from the reference start (the paper's measure), degrees; ρ the Floquet radius of the optimum's periodic gait (over the subjects where one was found; < 1 stable); 'seed spread' the largest difference of the support between the seeds of one subject.");
    let paper = crate::sweep::paper_points();
    let stats = ability_stats(plan, done);
    let mut order: Vec<usize> = (0..stats.len()).collect();
    order.sort_by(|&a, &b| stats[a].ability.total_cmp(&stats[b].ability));
    d.table(
        &[
            "ability",
            "subjects",
            "support (% BW)",
            "paper (% BW)",
            "RMS ψ (°)",
            "RMS θ (°)",
            "RMS φ (°)",
            "ρ",
            "stable",
            "seed spread (% BW)",
        ],
        order
            .iter()
            .map(|&k| {
                let a = &stats[k];
                vec![
                    format!("{:.0} %", 100.0 * a.ability),
                    a.support_bw.n.to_string(),
                    ms(&a.support_bw, 100.0, 1),
                    paper
                        .iter()
                        .find(|p| (p.0 - 100.0 * a.ability).abs() < 1e-9)
                        .map(|p| format!("{:.0}", p.1))
                        .unwrap_or_default(),
                    ms(&a.rms_deg[0], 1.0, 2),
                    ms(&a.rms_deg[1], 1.0, 2),
                    ms(&a.rms_deg[2], 1.0, 2),
                    format!("{} (n = {})", ms(&a.rho, 1.0, 3), a.rho.n),
                    format!("{}/{}", a.stable, a.support_bw.n),
                    format!("{:.1}", 100.0 * a.seed_spread_bw),
                ]
            })
            .collect(),
    );
    d.h(2, "Support per subject (% BW, best seed)");
    let best = best_seeds(plan, done);
    let mut header = vec!["subject".to_string()];
    header.extend(
        order
            .iter()
            .map(|&k| format!("{:.0} %", 100.0 * plan.abilities[k])),
    );
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    d.table(
        &header,
        plan.subjects
            .iter()
            .zip(&best)
            .map(|(s, row)| {
                let mut r = vec![s.label.clone()];
                r.extend(order.iter().map(|&k| {
                    row[k]
                        .map(|b| format!("{:.1}", 100.0 * b.1.support_fraction_bw))
                        .unwrap_or_else(|| "–".into())
                }));
                r
            })
            .collect(),
    );
    for (caption, file) in figures {
        d.img(caption, file);
    }
    let checked: Vec<super::subjects_report::Row> = done
        .iter()
        .filter_map(|(j, r)| {
            let s = r.subjects.as_ref()?;
            Some((j.job.name.clone(), j.ability, r.support_fraction_bw, s))
        })
        .collect();
    if !checked.is_empty() {
        d.h(2, "One device, many patients: each optimum on each subject");
        d.p(super::subjects_report::STABLE_MEANS);
        super::subjects_report::table(&mut d, "job", &checked);
    }
    d.p("Every job's result is `results/<hash>.json` (the `optimize --job` result of `jobs/<hash>.json`, whose bytes hash to its name); one row per job in `summary.csv`.");
    d
}

/// `1 seed`, `3 seeds`; `1 ability`, `3 abilities` (the stem `abilit`).
fn count(n: usize, stem: &str) -> String {
    match (n, stem) {
        (1, "abilit") => "1 ability".into(),
        (_, "abilit") => format!("{n} abilities"),
        (1, _) => format!("1 {stem}"),
        _ => format!("{n} {stem}s"),
    }
}

/// The section of a sweep with a rods axis: per rod count and ability, across subjects (each
/// at its best seed), the tracking, ρ, the support and the dampers' power.
fn rods_section(d: &mut Doc, plan: &Plan, done: &[Done]) {
    d.h(
        2,
        "Against the number of rods (mean ± SD across subjects, each at its best seed)",
    );
    d.p("Per rod count n and ability: RMS errors over one gait cycle from the reference start (the paper's measure), degrees, and the three angles together (√((ψ² + θ² + φ²)/3)); the same over the last cycle of the stability run ('settled'); ρ the Floquet radius of the optimum's periodic gait (< 1 stable; over the subjects where one was found); 'stable' the subjects (best seed) and the seeds whose optimum is a stable periodic gait; support f_g in % of body weight; the dampers' mean dissipated power over one cycle, watts; 'objective' the stable objective the best seed reached (the lowest of the cell's seeds: what picks the best seed).");
    let stats = rod_stats(plan, done);
    let mut order: Vec<usize> = (0..stats.len()).collect();
    order.sort_by(|&a, &b| {
        stats[a]
            .rods
            .cmp(&stats[b].rods)
            .then(stats[a].ability.total_cmp(&stats[b].ability))
    });
    d.table(
        &[
            "rods",
            "ability",
            "jobs",
            "RMS ψ (°)",
            "RMS θ (°)",
            "RMS φ (°)",
            "RMS, 3 angles (°)",
            "settled (°)",
            "ρ",
            "stable (subjects; seeds)",
            "support (% BW)",
            "damper power (W)",
            "objective",
        ],
        order
            .iter()
            .map(|&k| {
                let c = &stats[k];
                vec![
                    c.rods.to_string(),
                    format!("{:.0} %", 100.0 * c.ability),
                    format!("{}/{}", c.jobs_done, c.jobs),
                    ms(&c.rms_deg[0], 1.0, 2),
                    ms(&c.rms_deg[1], 1.0, 2),
                    ms(&c.rms_deg[2], 1.0, 2),
                    ms(&c.rms_combined_deg, 1.0, 2),
                    ms(&c.rms_last_cycle_deg, 1.0, 2),
                    if c.rho.n == 0 {
                        "no periodic gait".into()
                    } else {
                        ms(&c.rho, 1.0, 3)
                    },
                    format!(
                        "{}/{}; {}/{}",
                        c.stable, c.support_bw.n, c.stable_seeds, c.jobs_done
                    ),
                    ms(&c.support_bw, 100.0, 1),
                    ms(&c.damper_power_w, 1.0, 2),
                    if c.objective.n == 0 {
                        "–".into()
                    } else {
                        format!("{:.3e}", c.objective.mean)
                    },
                ]
            })
            .collect(),
    );
}
