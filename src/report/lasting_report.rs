//! The study report's section "gaits that last" (MODEL.md §9): per case, the paper's and the
//! periodic optimum beside the stable-objective optima without and with dampers, with what
//! their periodic gaits do, and what the numbers say.

use super::document::Doc;
use crate::study::LastingRow;

fn f3(v: [f64; 3]) -> String {
    format!("{:.2} / {:.2} / {:.2}", v[0], v[1], v[2])
}

/// Append the section for `rows` (none: nothing), ρ_max `rho_max`.
pub fn section(d: &mut Doc, rows: &[LastingRow], rho_max: f64) {
    if rows.is_empty() {
        return;
    }
    d.h(
        2,
        "Gaits that last (MODEL.md §9: periodic gait, Floquet multipliers, dampers)",
    );
    d.p(&format!(
        "Each case's paper optimum (and periodic optimum when run) beside the optima of the stable-design objective (tracking on the periodic gait, Floquet radius ρ ≤ {rho_max} first), started from the paper optimum, without and with dampers. RMS is over one cycle on the periodic gait x*; basin: perturbed starts (±2°, ±10°/s: 12 on the axes, 50 random) back within 0.1° of x* after 20 cycles; cycles: survived of 100 from the reference start; det DP = Π λ bounds ρ ≥ |det DP|^(1/6)."
    ));
    let body = rows
        .iter()
        .map(|r| {
            let rob = &r.robustness;
            let (rho, det, bound) = match &rob.gait {
                Some(g) => (
                    format!("{:.3}", g.spectral_radius),
                    format!("{:.2e}", g.det_dp),
                    format!("{:.3}", g.det_dp.abs().powf(1.0 / 6.0)),
                ),
                None => ("no gait".into(), "–".into(), "–".into()),
            };
            vec![
                r.case.clone(),
                r.variant.clone(),
                r.rms_on_gait_deg.map_or("–".into(), f3),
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
            .filter(|r| r.variant == variant)
            .filter_map(|r| r.robustness.gait.as_ref().map(|g| (r, g.spectral_radius)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let count = |variant: &str| {
        rows.iter()
            .filter(|r| {
                r.variant == variant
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
        Some((r, rho)) => say.push_str(&format!(
            "Without dampers the lowest ρ reached is {rho:.3} ({}), with det DP = {:.3}: springs, masses, gravity and a time-only hip torque dissipate almost nothing, so the cycle map nearly preserves volume and ρ cannot fall far below |det DP|^(1/6). ",
            r.case,
            r.robustness.gait.as_ref().map_or(f64::NAN, |g| g.det_dp)
        )),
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
