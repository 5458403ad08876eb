//! A sweep's figures: the support against the ability (each subject at its best seed, the mean
//! ± SD across subjects, the paper's three points), and the RMS errors and the Floquet radius ρ
//! against the ability.

use std::path::Path;

use crate::error::Result;
use crate::report::plot::{plot_vs, plot_vs_ability, AbilityPanel, Abscissa};
use crate::results::paper_cases;
use pelvic_core::model::device::DEFAULT_RODS;

use super::summary::{ability_stats, best_seeds, rho, rod_stats, Done, MeanSd, RodStats};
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
/// A sweep with a rods axis of several counts gets the figure against the rod count instead of
/// those against the ability.
pub fn write(dir: &Path, plan: &Plan, done: &[Done]) -> Result<Vec<(String, String)>> {
    if done.is_empty() {
        return Ok(Vec::new());
    }
    if plan.rods.len() > 1 {
        return write_rods(dir, plan, done);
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

/// The file stem of the figure against the rod count.
pub const RODS_FIGURE: &str = "rms_rho_vs_rods";

/// The figure of a sweep with a rods axis: the combined one-cycle RMS error, the Floquet
/// radius ρ, the support and the dampers' power against the rod count, one thin line per
/// ability (each subject's best seed, mean across subjects), their mean ± SD across abilities
/// as the thick line and band, and the paper's six rods marked.
fn write_rods(dir: &Path, plan: &Plan, done: &[Done]) -> Result<Vec<(String, String)>> {
    let stats = rod_stats(plan, done);
    let mut counts = plan.rods.clone();
    counts.sort_unstable();
    let x: Vec<f64> = counts.iter().map(|&n| n as f64).collect();
    let cell = |n: usize, a: f64| stats.iter().find(|c| c.rods == n && c.ability == a);
    let mut abilities = plan.abilities.clone();
    abilities.sort_by(f64::total_cmp);
    // Per ability a curve over the counts; the mean ± SD across abilities.
    let series = |f: &dyn Fn(&RodStats) -> &MeanSd| -> (Vec<Vec<f64>>, Vec<f64>, Vec<f64>) {
        let lines: Vec<Vec<f64>> = abilities
            .iter()
            .map(|&a| {
                counts
                    .iter()
                    .map(|&n| {
                        cell(n, a)
                            .map(f)
                            .filter(|m| m.n > 0)
                            .map_or(f64::NAN, |m| m.mean)
                    })
                    .collect()
            })
            .collect();
        let (mean, sd) = (0..counts.len())
            .map(|k| {
                let m = MeanSd::of(lines.iter().map(|l| l[k]));
                if m.n > 0 {
                    (m.mean, m.sd)
                } else {
                    (f64::NAN, f64::NAN)
                }
            })
            .unzip();
        (lines, mean, sd)
    };
    let rms = series(&|c| &c.rms_combined_deg);
    let rho = series(&|c| &c.rho);
    let support = {
        let (l, m, s) = series(&|c| &c.support_bw);
        let pct = |v: Vec<f64>| v.into_iter().map(|x| 100.0 * x).collect::<Vec<f64>>();
        (l.into_iter().map(pct).collect::<Vec<_>>(), pct(m), pct(s))
    };
    let power = series(&|c| &c.damper_power_w);
    let mut panels = vec![AbilityPanel {
        y_desc: "RMS error, 3 angles (°)",
        per_subject: &rms.0,
        mean: &rms.1,
        sd: &rms.2,
        reference: &[],
    }];
    if rho.0.iter().flatten().any(|v| v.is_finite()) {
        panels.push(AbilityPanel {
            y_desc: "Floquet radius ρ",
            per_subject: &rho.0,
            mean: &rho.1,
            sd: &rho.2,
            reference: &[],
        });
    }
    panels.push(AbilityPanel {
        y_desc: "Support f_g (% BW)",
        per_subject: &support.0,
        mean: &support.1,
        sd: &support.2,
        reference: &[],
    });
    if power.0.iter().flatten().any(|v| v.is_finite() && *v != 0.0) {
        panels.push(AbilityPanel {
            y_desc: "Damper power (W)",
            per_subject: &power.0,
            mean: &power.1,
            sd: &power.2,
            reference: &[],
        });
    }
    let pct: Vec<String> = abilities
        .iter()
        .map(|a| format!("{:.0}", 100.0 * a))
        .collect();
    let subtitle = format!(
        "{}: abilities {} %, best of {} seed(s) each; {} of {} jobs",
        plan.name,
        pct.join(", "),
        plan.seeds.len(),
        done.len(),
        plan.jobs.len()
    );
    let mark = format!("the paper's {DEFAULT_RODS} rods");
    plot_vs(
        &dir.join(RODS_FIGURE),
        "Tracking, stability, support and damping against the number of rods",
        &subtitle,
        "",
        Abscissa {
            desc: "Rods n",
            lines: "one ability each",
            span: (x[0], x[x.len() - 1]),
            mark: Some((DEFAULT_RODS as f64, &mark)),
        },
        &x,
        &panels,
    )?;
    Ok(vec![(
        "RMS error (the three angles together, one cycle), Floquet radius ρ, support and damper power against the rod count: one line per ability (best seed), mean ± SD across abilities; the paper's six rods marked".to_string(),
        format!("{RODS_FIGURE}.png"),
    )])
}
