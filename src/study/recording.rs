//! Recording a design's run from the reference start and drawing it: the rows every trajectory
//! file and tracking figure of the study is made from.

use std::path::Path;
use std::sync::Arc;

use pelvic_core::model::device::Design;
use pelvic_core::sim::{Outputs, RunSummary, SimContext, Simulator};

use crate::error::Result;
use crate::report::plot::{self, Band, Trace};

/// Run `cycles` cycles of `design` at pelvic `ability` from the reference start, recording the
/// outputs at every step.
pub(super) fn record_cycles(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    cycles: usize,
) -> Result<(Simulator, Vec<Outputs>, RunSummary)> {
    let mut sim = Simulator::new(ctx.clone(), design, ability, 0.0)?;
    let mut rows = Vec::new();
    let summary = sim.run_cycles(cycles, Some(&mut rows));
    Ok((sim, rows, summary))
}

/// The rows of the first cycle (t ≤ `period_s`) of a recording that starts at t = 0.
pub(super) fn first_cycle(rows: &[Outputs], period_s: f64) -> &[Outputs] {
    let n = rows.iter().take_while(|o| o.t <= period_s + 1e-9).count();
    &rows[..n]
}

/// Percent of the gait cycle, actual angles and desired angles (degrees, for the figure).
fn traces(rows: &[Outputs], period_s: f64) -> (Vec<f64>, [Vec<f64>; 3], [Vec<f64>; 3]) {
    let pct: Vec<f64> = rows.iter().map(|o| 100.0 * o.t / period_s).collect();
    let a = [0, 1, 2].map(|j| rows.iter().map(|o| o.q[j].to_degrees()).collect::<Vec<_>>());
    let d = [0, 1, 2].map(|j| {
        rows.iter()
            .map(|o| o.q_d[j].to_degrees())
            .collect::<Vec<_>>()
    });
    (pct, a, d)
}

/// The tracking figure `<dir>/<stem>.{svg,png}` of `rows` over the healthy `band`.
pub(super) fn tracking_figure(
    dir: &Path,
    stem: &str,
    title: &str,
    rows: &[Outputs],
    period_s: f64,
    band: &Band,
) -> Result<()> {
    let (pct, a, d) = traces(rows, period_s);
    let actual = Trace {
        pct: &pct,
        deg: [&a[0], &a[1], &a[2]],
    };
    let desired = Trace {
        pct: &pct,
        deg: [&d[0], &d[1], &d[2]],
    };
    plot::plot_tracking(&dir.join(stem), title, &actual, &desired, band)?;
    Ok(())
}
