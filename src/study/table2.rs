//! The paper's own Table 2 design through this model at ability 0: one cycle, stability, springs,
//! its trajectory file and tracking figure.

use std::path::Path;
use std::sync::Arc;

use pelvic_core::analysis::fabrication;
use pelvic_core::analysis::stability;
use pelvic_core::model::device::Design;
use pelvic_core::sim::csv::trajectory_csv;
use pelvic_core::sim::{CycleStats, SimContext};

use super::recording::{record_cycles, tracking_figure};
use crate::error::Result;
use crate::files::write_text;
use crate::report::plot::Band;
use crate::results::OptimizeResultLite;

/// Evaluate Table 2's design at ability 0 (stability over `stability_cycles` cycles, period
/// `period_s`) and write `table2_paper.trajectory.csv` and `table2_paper_tracking.{svg,png}`
/// into `dir`.
pub(super) fn check(
    ctx: &Arc<SimContext>,
    stability_cycles: usize,
    period_s: f64,
    band: &Band,
    dir: &Path,
) -> Result<OptimizeResultLite> {
    let t2 = Design::table2();
    let (sim2, rows2, one) = record_cycles(ctx, &t2, 0.0, 1)?;
    let table2 = OptimizeResultLite {
        one_cycle: CycleStats {
            objective: one.objective,
            ..one.total
        },
        stability: stability::analyze(ctx, &t2, 0.0, stability_cycles),
        springs: fabrication::springs(&sim2, &rows2),
        unreachable_fraction: rows2.iter().filter(|o| o.reach_ratio > 1.0).count() as f64
            / rows2.len().max(1) as f64,
    };
    write_text(
        &dir.join("table2_paper.trajectory.csv"),
        &trajectory_csv(&rows2),
    )?;
    tracking_figure(
        dir,
        "table2_paper_tracking",
        "the paper's Table 2 design in this model (ability 0 %)",
        &rows2,
        period_s,
        band,
    )?;
    Ok(table2)
}
