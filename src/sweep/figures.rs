//! A sweep's figures: the support against the ability (each subject at its best seed, the mean
//! ± SD across subjects, the paper's three points), and the RMS errors and the Floquet radius ρ
//! against the ability.

use std::path::Path;

use crate::error::Result;
use crate::report::plot::{plot_vs_ability, AbilityPanel};
use crate::results::paper_cases;

use super::summary::{ability_stats, best_seeds, rho, Done};
use super::Plan;

/// The abilities of the paper's support-vs-ability points (support free).
const PAPER_ABILITIES: [f64; 3] = [0.3, 0.6, 0.9];

/// The paper's support found at 30/60/90 % ability (percent, percent of BW).
pub fn paper_points() -> Vec<(f64, f64)> {
    paper_cases()
        .into_iter()
        .filter(|c| c.support_fixed_bw.is_none() && PAPER_ABILITIES.contains(&c.ability))
        .filter_map(|c| c.paper_support_bw.map(|p| (100.0 * c.ability, 100.0 * p)))
        .collect()
}

/// Write the figures into `dir` (none when no job has a result); their (caption, file) pairs.
pub fn write(dir: &Path, plan: &Plan, done: &[Done]) -> Result<Vec<(String, String)>> {
    if done.is_empty() {
        return Ok(Vec::new());
    }
    // Abilities in increasing order, as indices into the plan's.
    let mut order: Vec<usize> = (0..plan.abilities.len()).collect();
    order.sort_by(|&a, &b| plan.abilities[a].total_cmp(&plan.abilities[b]));
    let x: Vec<f64> = order.iter().map(|&k| 100.0 * plan.abilities[k]).collect();
    let best = best_seeds(plan, done);
    let stats = ability_stats(plan, done);
    let per_subject = |f: &dyn Fn(&Done) -> Option<f64>| -> Vec<Vec<f64>> {
        best.iter()
            .map(|row| {
                order
                    .iter()
                    .map(|&k| row[k].as_ref().and_then(f).unwrap_or(f64::NAN))
                    .collect()
            })
            .collect()
    };
    let column = |f: &dyn Fn(&super::summary::AbilityStats) -> (f64, f64, usize)| {
        let v: Vec<(f64, f64)> = order
            .iter()
            .map(|&k| match f(&stats[k]) {
                (m, s, n) if n > 0 => (m, s),
                _ => (f64::NAN, f64::NAN),
            })
            .collect();
        v.into_iter().unzip::<f64, f64, Vec<f64>, Vec<f64>>()
    };
    let subtitle = format!(
        "{}: {} subjects, best of {} seed(s) each; {} of {} jobs",
        plan.name,
        plan.subjects.len(),
        plan.seeds.len(),
        done.len(),
        plan.jobs.len()
    );
    let mut out = Vec::new();

    let support = per_subject(&|d| Some(100.0 * d.1.support_fraction_bw));
    let (m, s) = column(&|a| {
        (
            100.0 * a.support_bw.mean,
            100.0 * a.support_bw.sd,
            a.support_bw.n,
        )
    });
    let paper = paper_points();
    plot_vs_ability(
        &dir.join("support_vs_ability"),
        "Body-weight support needed against pelvic ability",
        &subtitle,
        "paper (one subject)",
        &x,
        &[AbilityPanel {
            y_desc: "Support f_g (% BW)",
            per_subject: &support,
            mean: &m,
            sd: &s,
            reference: &paper,
        }],
    )?;
    out.push((
        "Support against ability: subjects (thin), mean ± SD, the paper's points".to_string(),
        "support_vs_ability.png".to_string(),
    ));

    let names = [
        "RMS ψ rotation (°)",
        "RMS θ obliquity (°)",
        "RMS φ tilt (°)",
    ];
    let rms: Vec<Vec<Vec<f64>>> = (0..3)
        .map(|i| per_subject(&|d| Some(d.1.one_cycle.rms_deg[i])))
        .collect();
    let rms_ms: Vec<(Vec<f64>, Vec<f64>)> = (0..3)
        .map(|i| column(&|a| (a.rms_deg[i].mean, a.rms_deg[i].sd, a.rms_deg[i].n)))
        .collect();
    let rhos = per_subject(&|d| rho(d.1));
    let rho_ms = column(&|a| (a.rho.mean, a.rho.sd, a.rho.n));
    let mut panels: Vec<AbilityPanel> = (0..3)
        .map(|i| AbilityPanel {
            y_desc: names[i],
            per_subject: &rms[i],
            mean: &rms_ms[i].0,
            sd: &rms_ms[i].1,
            reference: &[],
        })
        .collect();
    let has_rho = rhos.iter().flatten().any(|v| v.is_finite());
    if has_rho {
        panels.push(AbilityPanel {
            y_desc: "Floquet radius ρ",
            per_subject: &rhos,
            mean: &rho_ms.0,
            sd: &rho_ms.1,
            reference: &[],
        });
    }
    plot_vs_ability(
        &dir.join("errors_vs_ability"),
        "Tracking errors (one cycle) and stability against pelvic ability",
        &subtitle,
        "",
        &x,
        &panels,
    )?;
    out.push((
        format!(
            "RMS errors{} against ability: subjects (thin), mean ± SD",
            if has_rho {
                " and Floquet radius ρ"
            } else {
                ""
            }
        ),
        "errors_vs_ability.png".to_string(),
    ));
    Ok(out)
}
