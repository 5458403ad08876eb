//! The study report's section "gaits that last" (docs/MODEL.md §9): per case, the paper's and the
//! periodic optimum beside the stable-objective optima without and with dampers, with what
//! their periodic gaits do, and what the numbers say.

use super::document::Doc;
use crate::results::LastingRow;
use pelvic_core::analysis::periodic;

fn f3(v: [f64; 3]) -> String {
    format!("{:.2} / {:.2} / {:.2}", v[0], v[1], v[2])
}

/// Append the section for `rows` (none: nothing), ρ_max `rho_max`.
pub fn section(d: &mut Doc, rows: &[LastingRow], rho_max: f64) {
    section_at(d, rows, rho_max, None);
}

/// The evaluations per stable job of the README's full-budget snapshot (`--stable-budget 10`),
/// at which its tracking targets were met.
pub const FULL_STABLE_EVALS: u64 = 30_000;

/// [`section`], saying when the stable jobs ran `evals` evaluations, below the full budget,
/// that the targets need it.
pub fn section_at(d: &mut Doc, rows: &[LastingRow], rho_max: f64, evals: Option<u64>) {
    if rows.is_empty() {
        return;
    }
    d.h(
        2,
        "Gaits that last (docs/MODEL.md §9: periodic gait, Floquet multipliers, dampers)",
    );
    d.p(&format!(
        "Each case's paper optimum (and periodic optimum when run) beside the optima of the stable-design objective (tracking on the periodic gait, Floquet radius ρ ≤ {rho_max} first), without and with dampers, each warm-started from the best of the case's optima so far (for the damped job also with the same damper on every rod, 0–100 N·s/m). RMS is over one cycle on the periodic gait x*; basin: perturbed starts (±2°, ±10°/s: 12 on the axes, 50 random) back within 0.1° of x* after 20 cycles; cycles: survived of 100 from the reference start; det DP = Π λ bounds ρ ≥ |det DP|^(1/6)."
    ));
    let seeds = rows.iter().map(|r| r.replicate + 1).max().unwrap_or(1);
    let body = rows
        .iter()
        .map(|r| {
            let rob = &r.robustness;
            let (rho, det, bound) = match &rob.gait {
                Some(g) => (
                    format!("{:.3}", g.spectral_radius),
                    g.det_dp_text(),
                    g.det_dp_bound_text(),
                ),
                None => (
                    "no periodic gait found".into(),
                    String::new(),
                    String::new(),
                ),
            };
            let variant = if r.seed > 0 && seeds > 1 {
                format!("{} (seed {})", r.variant, r.seed)
            } else {
                r.variant.clone()
            };
            vec![
                r.case.clone(),
                variant,
                r.rms_on_gait_deg.map_or("no periodic gait".into(), f3),
                rho,
                det,
                bound,
                format!("{}/{}", rob.returned, rob.starts.len().max(62)),
                format!("{}/{}", rob.long_run_cycles_completed, rob.long_run_cycles),
                format!("{:.2}", r.damper_power_w),
                format!("{:.1} %", 100.0 * r.support_fraction_bw),
                r.evaluations.to_string(),
            ]
        })
        .collect();
    d.table(
        &[
            "case",
            "objective",
            "RMS on the gait ψ/θ/φ (°)",
            "ρ",
            "det DP",
            "|det DP|^(1/6)",
            "basin",
            "cycles",
            "damper power (W)",
            "support (BW)",
            "evaluations",
        ],
        body,
    );
    let mut cases: Vec<&str> = rows.iter().map(|r| r.case.as_str()).collect();
    cases.dedup();
    let starts: Vec<String> = rows
        .iter()
        .filter(|r| r.replicate == 0 && !r.started_from.is_empty())
        .map(|r| format!("{} {}: {}", r.case, r.variant, r.started_from))
        .collect();
    if !starts.is_empty() {
        d.p(&format!(
            "Starts of the stable jobs: {}.",
            starts.join("; ")
        ));
    }
    targets(d, rows, &cases, seeds, rho_max, evals);
    for c in &cases {
        d.img(
            &format!("{c}: Floquet multipliers with the unit circle"),
            &format!("{c}_multipliers.png"),
        );
        d.img(
            &format!("{c}: perturbed starts, distance from the gait per cycle"),
            &format!("{c}_perturbed_starts.png"),
        );
    }
    let best = |variant: &str| {
        rows.iter()
            .filter(|r| r.variant == variant && r.replicate == 0)
            .filter_map(|r| r.robustness.gait.as_ref().map(|g| (r, g.spectral_radius)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let count = |variant: &str| {
        rows.iter()
            .filter(|r| {
                r.variant == variant
                    && r.replicate == 0
                    && r.robustness
                        .gait
                        .as_ref()
                        .is_some_and(|g| g.spectral_radius <= rho_max)
            })
            .count()
    };
    let cases = rows.iter().filter(|r| r.variant == "paper").count();
    let mut say = String::new();
    match best("stable") {
        Some((r, rho)) => {
            let det = r.robustness.gait.as_ref().map_or(f64::NAN, |g| g.det_dp);
            let bound = det.abs().powf(1.0 / 6.0);
            say.push_str(&format!(
                "Without dampers the lowest ρ reached is {rho:.3} ({}), with det DP = {}, so ρ ≥ |det DP|^(1/6) = {}",
                r.case,
                periodic::det_dp_text(det),
                periodic::det_dp_bound_text(det),
            ));
            if rho - bound < 0.01 {
                say.push_str(
                    ": every multiplier sits on that circle, the smallest ρ this det DP allows",
                );
            }
            let worst = rows
                .iter()
                .filter(|r| r.variant == "stable" && r.replicate == 0)
                .filter_map(|r| r.rms_on_gait_deg)
                .map(|v| v.iter().copied().fold(0.0, f64::max))
                .fold(f64::NAN, f64::max);
            if worst.is_finite() {
                say.push_str(&format!(
                    "; these undamped gaits sit up to {worst:.1}° RMS off the healthy pattern"
                ));
            }
            say.push_str(". ");
        }
        None => say.push_str("Without dampers no optimum has a periodic gait. "),
    }
    say.push_str(&format!(
        "With dampers {} of {cases} cases reach ρ ≤ {rho_max}",
        count("stable + dampers")
    ));
    if let Some((r, rho)) = best("stable + dampers") {
        say.push_str(&format!(
            " (lowest {rho:.3}, {}, basin {}/62)",
            r.case, r.robustness.returned
        ));
    }
    say.push_str(
        ": the dampers' dissipation is what lets every multiplier move inside the unit circle.",
    );
    d.p(&say);
}

/// Per angle, whether the damped optimum `r` tracks within twice the one-cycle RMS of the
/// case's `paper` optimum on a gait with ρ ≤ `rho_max` (`None`: no such gait, or no RMS); the
/// basin and the cycles are checked beside it, in [`targets`].
fn meets(r: &LastingRow, paper: &LastingRow, rho_max: f64) -> Option<[bool; 3]> {
    let (rms, one) = (r.rms_on_gait_deg?, paper.one_cycle_rms_deg?);
    r.robustness
        .gait
        .as_ref()
        .filter(|g| g.spectral_radius <= rho_max)?;
    Some(std::array::from_fn(|i| rms[i] <= 2.0 * one[i]))
}

fn range(v: impl Iterator<Item = f64>) -> String {
    let v: Vec<f64> = v.collect();
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if v.is_empty() {
        "–".into()
    } else if hi - lo < 0.005 {
        format!("{lo:.2}")
    } else {
        format!("{lo:.2}–{hi:.2}")
    }
}

/// The header of the targets table ([`targets_table`]) for `seeds` seeds per case.
pub fn targets_header(seeds: usize) -> [&'static str; 9] {
    [
        "case",
        "seeds",
        "ρ per seed",
        "basin (fewest)",
        "cycles (fewest)",
        "RMS on the gait ψ/θ/φ (°), range",
        "2× paper one-cycle RMS (°)",
        if seeds == 1 {
            "within 2×"
        } else {
            "within 2×, every seed"
        },
        "support (BW), range",
    ]
}

/// The rows of the targets table of the damped optima of `cases` over their seeds, and how
/// many cases meet every target at every seed (ρ ≤ `rho_max`, every perturbed start back, every
/// cycle, each angle within 2× the paper optimum's one-cycle RMS). The report and the README's
/// generated block ([`super::readme_blocks`]) both print it.
pub fn targets_table(
    rows: &[LastingRow],
    cases: &[&str],
    rho_max: f64,
) -> (Vec<Vec<String>>, usize) {
    let mut body = Vec::new();
    let mut all_met = 0;
    for c in cases {
        let Some(paper) = rows.iter().find(|r| r.case == *c && r.variant == "paper") else {
            continue;
        };
        let damped: Vec<&LastingRow> = rows
            .iter()
            .filter(|r| r.case == *c && r.variant == "stable + dampers")
            .collect();
        if damped.is_empty() {
            continue;
        }
        let rho = damped
            .iter()
            .map(|r| {
                r.robustness
                    .gait
                    .as_ref()
                    .map_or("no periodic gait found".into(), |g| {
                        format!("{:.3}", g.spectral_radius)
                    })
            })
            .collect::<Vec<_>>()
            .join(" / ");
        let basin = damped
            .iter()
            .map(|r| r.robustness.returned)
            .min()
            .unwrap_or(0);
        let cycles = damped
            .iter()
            .map(|r| r.robustness.long_run_cycles_completed)
            .min()
            .unwrap_or(0);
        let rms = (0..3)
            .map(|i| {
                range(
                    damped
                        .iter()
                        .filter_map(|r| r.rms_on_gait_deg.map(|v| v[i])),
                )
            })
            .collect::<Vec<_>>()
            .join(" / ");
        let target = paper
            .one_cycle_rms_deg
            .map_or("–".into(), |v| f3(v.map(|x| 2.0 * x)));
        let met: Vec<Option<[bool; 3]>> = damped.iter().map(|r| meets(r, paper, rho_max)).collect();
        let angle_met = |i: usize| met.iter().all(|m| m.is_some_and(|m| m[i]));
        let basin_ok = damped.iter().all(|r| {
            r.robustness.returned == r.robustness.starts.len()
                && r.robustness.long_run_cycles_completed == r.robustness.long_run_cycles
        });
        if basin_ok && (0..3).all(angle_met) {
            all_met += 1;
        }
        let yes = |b: bool| if b { "yes" } else { "no" };
        body.push(vec![
            c.to_string(),
            damped.len().to_string(),
            rho,
            format!("{basin}/62"),
            format!("{cycles}/100"),
            rms,
            target,
            format!(
                "{} / {} / {}",
                yes(angle_met(0)),
                yes(angle_met(1)),
                yes(angle_met(2))
            ),
            range(damped.iter().map(|r| 100.0 * r.support_fraction_bw)) + " %",
        ]);
    }
    (body, all_met)
}

/// The targets table of the damped optima over their seeds.
fn targets(
    d: &mut Doc,
    rows: &[LastingRow],
    cases: &[&str],
    seeds: usize,
    rho_max: f64,
    evals: Option<u64>,
) {
    let (body, all_met) = targets_table(rows, cases, rho_max);
    if body.is_empty() {
        return;
    }
    let n = body.len();
    if seeds == 1 {
        d.h(3, "Targets: the damped optima");
        d.p(&format!(
            "Each case's damped stable job ran at one seed, its own (case k's is the study's seed + k): ρ, the basin and the cycles survived, the RMS on the gait, and whether each angle is within twice the one-cycle RMS of the case's paper optimum (its first cycle from the reference start) with ρ ≤ {rho_max}."
        ));
    } else {
        d.h(3, "Targets: the damped optima over their seeds");
        d.p(&format!(
            "Every seed of each case's damped stable job ({seeds} per case; seed s of case k is the study's seed + k + 100 s): ρ of each seed, the smallest basin and number of cycles survived, the range of the RMS on the gait, and whether each angle is within twice the one-cycle RMS of the case's paper optimum (its first cycle from the reference start) at every seed with ρ ≤ {rho_max}."
        ));
    }
    d.table(&targets_header(seeds), body);
    let budget = match evals {
        Some(e) if e < FULL_STABLE_EVALS && all_met < n => format!(
            " The stable jobs ran {e} evaluations each: the tracking targets need the full budget, {FULL_STABLE_EVALS} per job (`--stable-budget 10`; the README's snapshot, docs/study, meets them at most cases and seeds there)."
        ),
        _ => String::new(),
    };
    let seeds_word = if seeds == 1 { "the seed" } else { "every seed" };
    d.p(&format!(
        "{all_met} of {n} cases meet every target at {seeds_word} (ρ ≤ {rho_max}, every perturbed start back, every cycle, each angle within 2×).{budget}"
    ));
}
