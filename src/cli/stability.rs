//! `pelvic-assist stability`: the robustness check of one design (docs/MODEL.md §9.3): its periodic
//! gait and multipliers, the 62 perturbed starts, 100 cycles, ρ at ±5 % stride time and under
//! the Table 3 tolerances; a summary on stdout and the whole report as JSON.

use std::path::Path;

use pelvic_core::analysis::robustness::{self, RobustnessSpec};
use pelvic_core::case::Case;
use pelvic_core::model::Design;
use pelvic_core::quantity::{self, Named};

use crate::error::Result;
use crate::files::{check_output_folder, result_json, write_text};

/// Check `design` (preset or file) at pelvic `ability`, with the damper `damper_n_s_per_m`
/// (N·s/m) on every rod when given; write the report to `out` if given.
pub(super) fn stability(
    design: &str,
    ability: f64,
    damper_n_s_per_m: Option<f64>,
    subjects: Option<super::subjects_check::SubjectSet>,
    out: Option<&Path>,
    case: &Case,
) -> Result<()> {
    case.validate()?;
    quantity::check_admissible(Named::Ability, ability)?;
    if let Some(path) = out {
        check_output_folder(path)?;
    }
    let mut design = Design::load(design)?;
    if let Some(c) = damper_n_s_per_m {
        // Checked before any work, named as rod 1's (the same range for every rod).
        let rod1 = quantity::DesignValue::Rod(0, quantity::RodValue::C);
        quantity::check(Named::Design(rod1), rod1.admissible(0.0), c)?;
        design.rods.iter_mut().for_each(|r| r.c_n_s_per_m = c);
        say!("damper c = {c} N·s/m on every rod");
    }
    if let Some(set) = subjects {
        let spec = RobustnessSpec::default();
        super::subjects_check::check_subjects(set, &design, ability, case, &spec, out)?;
        return Ok(());
    }
    let r = robustness::check(case, &design, ability, &RobustnessSpec::default())?;
    match &r.gait {
        Some(g) => {
            let x = g.state;
            say!(
                "periodic gait x* = ψ {:.3}°, θ {:.3}°, φ {:.3}°, rates {:.2} / {:.2} / {:.2} °/s (|P(x*) − x*| = {:.1e}, {} cycle maps{})",
                x[0].to_degrees(), x[1].to_degrees(), x[2].to_degrees(),
                x[3].to_degrees(), x[4].to_degrees(), x[5].to_degrees(), g.residual, g.cycle_maps,
                if g.shooting_nodes > 1 {
                    format!(", multiple shooting with {} nodes", g.shooting_nodes)
                } else {
                    String::new()
                }
            );
            let mult: Vec<String> = g
                .multipliers
                .iter()
                .map(|m| format!("{:.4}{:+.4}i (|λ| {:.4})", m[0], m[1], m[0].hypot(m[1])))
                .collect();
            say!("Floquet multipliers: {}", mult.join(", "));
            say!(
                "ρ = {:.4} ({}), det DP = {}",
                g.spectral_radius,
                if g.spectral_radius < 1.0 {
                    "stable"
                } else {
                    "unstable"
                },
                g.det_dp_text()
            );
            say!(
                "perturbed starts (±{:.0}°, ±{:.0}°/s): {}/{} return within {:.1}° in {} cycles",
                r.spec.angle_rad.to_degrees(),
                r.spec.rate_rad_s.to_degrees(),
                r.returned,
                r.starts.len(),
                r.spec.return_tol_rad.to_degrees(),
                r.spec.return_cycles
            );
        }
        // The error says "no periodic gait found: …" and the evidence itself.
        None => say!(
            "{}",
            r.orbit_error.as_deref().unwrap_or("no periodic gait found")
        ),
    }
    let last = r
        .long_run_last_rms_deg
        .map(|v| format!("{:.2} / {:.2} / {:.2}°", v[0], v[1], v[2]))
        .unwrap_or_else(|| "none".into());
    say!(
        "from the reference start: {}/{} cycles, RMS of the last cycle ψ/θ/φ {last}",
        r.long_run_cycles_completed,
        r.long_run_cycles
    );
    for s in &r.stride {
        say!(
            "stride time {:.3} s: ρ = {}",
            s.stride_time_s,
            s.spectral_radius
                .map_or("no periodic gait".into(), |v| format!("{v:.4}"))
        );
    }
    if let Some(share) = r.tolerance_stable_share {
        say!(
            "Table 3 tolerances: {:.0} % of {} samples have ρ < 1",
            100.0 * share,
            r.tolerance_samples
        );
    }
    if let Some(path) = out {
        write_text(path, &result_json(path, &r)?)?;
        say!("wrote {}", path.display());
    }
    Ok(())
}
