//! The tracking figure (the paper's Figs. 4-9): tilt, obliquity and rotation against the gait
//! cycle, actual vs desired over the healthy band.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::{
    axis_step, draw_header, finite_extent, finite_range, finite_runs, padded, tick_label,
    HouseStyle, Key, Runs,
};
use super::render::{de, write_figure, Figure};
use super::style::{
    ACTUAL, BAND_ALPHA, BAND_FILL, DESIRED, GUIDE, MAX_CYCLES, TRACKING_SIZE, Y_TICKS,
};
use super::{Band, FigureError, Trace};

/// Panel order as in the paper: tilt, obliquity, rotation; indices into `Trace::deg`.
const PANELS: [(usize, &str); 3] = [
    (2, "Pelvic tilt φ (deg)"),
    (1, "Pelvic obliquity θ (deg)"),
    (0, "Pelvic rotation ψ (deg)"),
];

/// Finite band rows (pct, mean, sd) of one angle.
type BandRows = Vec<(f64, f64, f64)>;

/// Check a trace and return its finite runs per angle (psi, theta, phi).
fn trace_runs(which: &str, t: &Trace) -> Result<[Runs; 3], FigureError> {
    if t.pct.is_empty() {
        return Err(FigureError::Input(format!(
            "{which} trace is empty (no samples)"
        )));
    }
    for (a, name) in ["psi", "theta", "phi"].iter().enumerate() {
        if t.deg[a].len() != t.pct.len() {
            return Err(FigureError::Input(format!(
                "{which} trace: {name} has {} samples but pct has {}",
                t.deg[a].len(),
                t.pct.len()
            )));
        }
    }
    let runs = [0, 1, 2].map(|a| finite_runs(t.pct, t.deg[a]));
    if runs.iter().all(Vec::is_empty) {
        return Err(FigureError::Input(format!(
            "{which} trace has no finite sample"
        )));
    }
    Ok(runs)
}

/// The band rows with all values finite, as (pct, mean, sd) per angle.
fn band_rows(band: &Band) -> Result<[BandRows; 3], FigureError> {
    let n = band.pct.len();
    for a in 0..3 {
        if band.mean_deg[a].len() != n || band.sd_deg[a].len() != n {
            return Err(FigureError::Input(format!(
                "band: angle {a} has {} means and {} SDs for {n} pct values",
                band.mean_deg[a].len(),
                band.sd_deg[a].len()
            )));
        }
    }
    Ok([0, 1, 2].map(|a| {
        (0..n)
            .map(|i| (band.pct[i], band.mean_deg[a][i], band.sd_deg[a][i].abs()))
            .filter(|(p, m, s)| p.is_finite() && m.is_finite() && s.is_finite())
            .collect()
    }))
}

struct Tracking<'a> {
    title: &'a str,
    actual: [Runs; 3],
    desired: [Runs; 3],
    band: [BandRows; 3],
    band_label: &'a str,
    x: Range<f64>,
    /// First and one-past-last cycle index the band is drawn for.
    cycles: Range<i64>,
}

impl Tracking<'_> {
    /// Band polygons (upper edge forward, lower edge back) of angle `a`, one per cycle.
    fn band_polygons(&self, a: usize) -> Vec<Vec<(f64, f64)>> {
        let rows = &self.band[a];
        if rows.len() < 2 {
            return Vec::new();
        }
        self.cycles
            .clone()
            .map(|k| {
                let off = 100.0 * k as f64;
                rows.iter()
                    .map(|&(p, m, s)| (p + off, m + s))
                    .chain(rows.iter().rev().map(|&(p, m, s)| (p + off, m - s)))
                    .map(|(x, y)| (x.clamp(self.x.start, self.x.end), y))
                    .collect()
            })
            .collect()
    }

    /// The angle axis of panel `a`: all lines and the band, padded.
    fn y_range(&self, a: usize) -> Result<Range<f64>, FigureError> {
        let lines = self.actual[a]
            .iter()
            .chain(&self.desired[a])
            .flatten()
            .map(|p| p.1);
        let band = self.band[a].iter().flat_map(|&(_, m, s)| [m - s, m + s]);
        let r = match finite_extent(lines.chain(band)) {
            Some((lo, hi)) => padded(lo, hi, 0.08),
            None => -1.0..1.0,
        };
        finite_range(["psi", "theta", "phi"][a], r)
    }
}

impl Figure for Tracking<'_> {
    fn size(&self) -> (u32, u32) {
        TRACKING_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let header_h = 84;
        let (header, body) = root.split_vertically(header_h);
        let legend = [
            (Key::Solid(ACTUAL), "Actual".to_string()),
            (Key::Dashed(DESIRED), "Desired".to_string()),
            (
                Key::Fill(BAND_FILL, BAND_ALPHA),
                self.band_label.to_string(),
            ),
        ];
        let legend = if self.band.iter().all(|b| b.len() < 2) {
            &legend[..2]
        } else {
            &legend[..]
        };
        draw_header(&header, self.title, None, legend)?;

        // Three panels; the bottom one is taller by the x axis description.
        let body_h = TRACKING_SIZE.1 as i32 - header_h;
        let x_desc_h = 24;
        let panel_h = (body_h - x_desc_h) / 3;
        let panels = body.split_by_breakpoints([] as [i32; 0], [panel_h, 2 * panel_h]);
        let cycles_shown = (self.x.end - self.x.start) / 100.0;
        let x_ticks = if cycles_shown <= 1.0 {
            11
        } else {
            (4.0 * cycles_shown).round() as usize + 1
        };
        let x_step = axis_step(&self.x, x_ticks);
        let x_fmt = move |v: &f64| tick_label(*v, x_step);

        for (k, ((a, y_desc), area)) in PANELS.iter().zip(&panels).enumerate() {
            let last = k + 1 == PANELS.len();
            let y = self.y_range(*a)?;
            let y_step = axis_step(&y, Y_TICKS);
            let y_fmt = move |v: &f64| tick_label(*v, y_step);
            let mut chart = ChartBuilder::on(area)
                .margin_left(12)
                .margin_right(28)
                .margin_top(10)
                .margin_bottom(4)
                .x_label_area_size(if last { 30 + x_desc_h } else { 30 })
                .y_label_area_size(78)
                .build_cartesian_2d(self.x.clone(), y.clone())
                .map_err(de)?;
            let mut mesh = chart.configure_mesh();
            mesh.x_labels(x_ticks)
                .y_labels(Y_TICKS)
                .x_label_formatter(&x_fmt)
                .y_label_formatter(&y_fmt)
                .house_style()
                .y_desc(*y_desc);
            if last {
                mesh.x_desc("Gait cycle (%)");
            }
            mesh.draw().map_err(de)?;

            // Guides: zero line and cycle boundaries.
            if y.start < 0.0 && y.end > 0.0 {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![(self.x.start, 0.0), (self.x.end, 0.0)],
                        GUIDE.stroke_width(1),
                    )))
                    .map_err(de)?;
            }
            for c in self.cycles.clone().skip(1) {
                let xb = 100.0 * c as f64;
                if xb > self.x.start && xb < self.x.end {
                    chart
                        .draw_series(std::iter::once(DashedPathElement::new(
                            vec![(xb, y.start), (xb, y.end)],
                            4,
                            4,
                            GUIDE.stroke_width(1),
                        )))
                        .map_err(de)?;
                }
            }

            chart
                .draw_series(
                    self.band_polygons(*a)
                        .into_iter()
                        .map(|poly| Polygon::new(poly, BAND_FILL.mix(BAND_ALPHA).filled())),
                )
                .map_err(de)?;
            chart
                .draw_series(
                    self.actual[*a]
                        .iter()
                        .map(|run| PathElement::new(run.clone(), ACTUAL.stroke_width(3))),
                )
                .map_err(de)?;
            chart
                .draw_series(
                    self.desired[*a].iter().map(|run| {
                        DashedPathElement::new(run.clone(), 9, 5, DESIRED.stroke_width(2))
                    }),
                )
                .map_err(de)?;
        }
        Ok(())
    }
}

/// Write a tracking figure like the paper's Figs. 4-9 to `<path_stem>.svg` and
/// `<path_stem>.png` (1000 × 900 px).
///
/// Three panels stacked — tilt φ, obliquity θ, rotation ψ, in the paper's order — against the
/// percent of the gait cycle (0-100, or 0-100·n for n cycles). Each panel shows the healthy
/// `band` (mean ± 1 SD, light grey, repeated for every cycle shown), the `desired` trajectory
/// (dashed vermilion) and the `actual` one (solid blue). The title and a legend sit in a strip
/// above the panels, so the legend never covers data.
///
/// Errors: an empty trace, a trace whose angle arrays are not as long as its `pct`, a trace with
/// no finite sample, a band with inconsistent lengths, more than 100 cycles, or a file that
/// cannot be written. Non-finite samples are skipped. An empty band draws no band.
pub fn plot_tracking(
    path_stem: &Path,
    title: &str,
    actual: &Trace,
    desired: &Trace,
    band: &Band,
) -> Result<(), FigureError> {
    let actual_runs = trace_runs("actual", actual)?;
    let desired_runs = trace_runs("desired", desired)?;
    let band_label = band.label.as_str();
    let band = band_rows(band)?;
    let xs = actual_runs
        .iter()
        .chain(&desired_runs)
        .flatten()
        .flatten()
        .map(|p| p.0);
    let (lo, hi) = finite_extent(xs)
        .ok_or_else(|| FigureError::Input("no finite sample to plot".to_string()))?;
    // Whole cycles, with a little slack so 100.000001 does not open a second cycle.
    let c0 = (lo / 100.0 + 1e-6).floor().min(0.0);
    let c1 = (hi / 100.0 - 1e-6).ceil().max(c0 + 1.0);
    if c1 - c0 > MAX_CYCLES as f64 {
        return Err(FigureError::Input(format!(
            "pct spans {} gait cycles ({lo} to {hi} %); at most {MAX_CYCLES} can be plotted",
            c1 - c0
        )));
    }
    let fig = Tracking {
        title,
        actual: actual_runs,
        desired: desired_runs,
        band,
        band_label,
        x: (100.0 * c0)..(100.0 * c1),
        cycles: (c0 as i64)..(c1 as i64),
    };
    write_figure(path_stem, &fig)
}
