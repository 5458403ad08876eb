//! Curves against the pelvic ability (a sweep's figures): stacked panels, each with one thin
//! line per subject, the mean across subjects as a thick line over its ±1 SD band, and
//! optional reference points (the paper's).

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{
    axis_step, draw_header, finite_extent, finite_range, finite_runs, padded, HouseStyle,
};
use super::axes::{tick_label, Key};
use super::render::{de, write_figure, Figure};
use super::style::{ACTUAL, BAND_ALPHA, BAND_FILL, DESIRED, GUIDE, Y_TICKS};
use super::FigureError;

/// Width of the figure and height of one panel (pixels).
const WIDTH: u32 = 900;
const PANEL_H: u32 = 300;
const HEADER_H: u32 = 84;
/// Most panels of one figure.
const MAX_PANELS: usize = 8;

/// One panel of [`plot_vs_ability`]; every series is over the figure's abscissa.
#[derive(Debug, Clone, Copy)]
pub struct AbilityPanel<'a> {
    /// The ordinate's description, with its unit.
    pub y_desc: &'a str,
    /// One curve per subject (non-finite values: no point).
    pub per_subject: &'a [Vec<f64>],
    /// Mean across subjects.
    pub mean: &'a [f64],
    /// Its standard deviation (the band is mean ± sd).
    pub sd: &'a [f64],
    /// Reference points (abscissa, ordinate), drawn as markers.
    pub reference: &'a [(f64, f64)],
}

/// The abscissa of [`plot_vs`]: its description, what the thin lines are, and an optional
/// vertical mark (abscissa, legend label).
#[derive(Debug, Clone, Copy)]
pub struct Abscissa<'a> {
    /// The abscissa's description, with its unit.
    pub desc: &'a str,
    /// The legend's name of the thin lines.
    pub lines: &'a str,
    /// The range always shown (the data may widen it).
    pub span: (f64, f64),
    /// A vertical line at this abscissa, with its legend label.
    pub mark: Option<(f64, &'a str)>,
}

/// The abilities' abscissa (percent, 0 to 100 shown; one line per subject).
const ABILITY_AXIS: Abscissa<'static> = Abscissa {
    desc: "Pelvic ability (%)",
    lines: "subjects",
    span: (0.0, 100.0),
    mark: None,
};

struct VsAbility<'a> {
    title: &'a str,
    subtitle: &'a str,
    reference_label: &'a str,
    axis: Abscissa<'a>,
    x: Range<f64>,
    xs: &'a [f64],
    panels: Vec<(AbilityPanel<'a>, Range<f64>)>,
}

impl Figure for VsAbility<'_> {
    fn size(&self) -> (u32, u32) {
        (WIDTH, HEADER_H + PANEL_H * self.panels.len() as u32)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let (header, body) = root.split_vertically(HEADER_H);
        let mut legend = vec![
            (Key::Solid(GUIDE), self.axis.lines.to_string()),
            (Key::Solid(ACTUAL), "mean".to_string()),
            (Key::Fill(BAND_FILL, BAND_ALPHA), "± 1 SD".to_string()),
        ];
        if self.panels.iter().any(|(p, _)| !p.reference.is_empty()) {
            legend.push((Key::Marker(DESIRED), self.reference_label.to_string()));
        }
        if let Some((_, label)) = self.axis.mark {
            legend.push((Key::Solid(DESIRED), label.to_string()));
        }
        draw_header(&header, self.title, Some(self.subtitle), &legend)?;
        let areas = body.split_evenly((self.panels.len(), 1));
        let x_step = axis_step(&self.x, 11);
        let x_fmt = move |v: &f64| tick_label(*v, x_step);
        for (k, ((p, y), area)) in self.panels.iter().zip(&areas).enumerate() {
            let last = k + 1 == self.panels.len();
            let y_step = axis_step(y, Y_TICKS);
            let y_fmt = move |v: &f64| tick_label(*v, y_step);
            let mut chart = ChartBuilder::on(area)
                .margin_left(12)
                .margin_right(28)
                .margin_top(10)
                .x_label_area_size(if last { 62 } else { 30 })
                .margin_bottom(if last { 10 } else { 4 })
                .y_label_area_size(78)
                .build_cartesian_2d(self.x.clone(), y.clone())
                .map_err(de)?;
            let mut mesh = chart.configure_mesh();
            mesh.x_labels(11)
                .y_labels(Y_TICKS)
                .x_label_formatter(&x_fmt)
                .y_label_formatter(&y_fmt)
                .house_style()
                .y_desc(p.y_desc);
            if last {
                mesh.x_desc(self.axis.desc);
            }
            mesh.draw().map_err(de)?;
            if let Some((xm, _)) = self.axis.mark {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![(xm, y.start), (xm, y.end)],
                        DESIRED.stroke_width(2),
                    )))
                    .map_err(de)?;
            }
            let lo: Vec<f64> = p.mean.iter().zip(p.sd).map(|(m, s)| m - s).collect();
            let hi: Vec<f64> = p.mean.iter().zip(p.sd).map(|(m, s)| m + s).collect();
            for (run_hi, run_lo) in finite_runs(self.xs, &hi)
                .into_iter()
                .zip(finite_runs(self.xs, &lo))
            {
                let poly: Vec<(f64, f64)> =
                    run_hi.into_iter().chain(run_lo.into_iter().rev()).collect();
                chart
                    .draw_series(std::iter::once(Polygon::new(
                        poly,
                        BAND_FILL.mix(BAND_ALPHA).filled(),
                    )))
                    .map_err(de)?;
            }
            for curve in p.per_subject {
                chart
                    .draw_series(
                        finite_runs(self.xs, curve)
                            .into_iter()
                            .map(|run| PathElement::new(run, GUIDE.stroke_width(1))),
                    )
                    .map_err(de)?;
            }
            chart
                .draw_series(
                    finite_runs(self.xs, p.mean)
                        .into_iter()
                        .map(|run| PathElement::new(run, ACTUAL.stroke_width(3))),
                )
                .map_err(de)?;
            chart
                .draw_series(
                    p.mean
                        .iter()
                        .zip(self.xs)
                        .filter(|(m, x)| m.is_finite() && x.is_finite())
                        .map(|(&m, &x)| Circle::new((x, m), 4, ACTUAL.filled())),
                )
                .map_err(de)?;
            chart
                .draw_series(
                    p.reference
                        .iter()
                        .filter(|(x, y)| x.is_finite() && y.is_finite())
                        .map(|&(x, y)| {
                            TriangleMarker::new((x, y), 9, DESIRED.filled().stroke_width(2))
                        }),
                )
                .map_err(de)?;
        }
        Ok(())
    }
}

/// Write `<path_stem>.svg` and `<path_stem>.png`: the `panels` stacked against `x_pct` (the
/// abilities in percent, increasing), 900 px wide and 300 px per panel. `reference_label`
/// names the reference points in the legend.
///
/// Errors: no abscissa, a series not as long as it, no panel or more than 8, no finite value
/// in a panel, or a file that cannot be written. Non-finite values are skipped.
pub fn plot_vs_ability(
    path_stem: &Path,
    title: &str,
    subtitle: &str,
    reference_label: &str,
    x_pct: &[f64],
    panels: &[AbilityPanel],
) -> Result<(), FigureError> {
    plot_vs(
        path_stem,
        title,
        subtitle,
        reference_label,
        ABILITY_AXIS,
        x_pct,
        panels,
    )
}

/// [`plot_vs_ability`] against any abscissa `axis` (values `x_pct`, increasing; for the rod
/// count, the counts with one line per ability and the paper's six marked).
pub fn plot_vs(
    path_stem: &Path,
    title: &str,
    subtitle: &str,
    reference_label: &str,
    axis: Abscissa,
    x_pct: &[f64],
    panels: &[AbilityPanel],
) -> Result<(), FigureError> {
    if x_pct.is_empty() {
        return Err(FigureError::Input("vs ability: no ability to plot".into()));
    }
    if panels.is_empty() || panels.len() > MAX_PANELS {
        return Err(FigureError::Input(format!(
            "vs ability: {} panels (1 to {MAX_PANELS})",
            panels.len()
        )));
    }
    let mut ranged = Vec::new();
    for p in panels {
        let lens = p.per_subject.iter().map(Vec::len);
        if let Some(n) = lens
            .chain([p.mean.len(), p.sd.len()])
            .find(|&n| n != x_pct.len())
        {
            return Err(FigureError::Input(format!(
                "vs ability, {}: a series of {n} values for {} abilities",
                p.y_desc,
                x_pct.len()
            )));
        }
        let band = p.mean.iter().zip(p.sd).flat_map(|(m, s)| [m - s, m + s]);
        let values = p
            .per_subject
            .iter()
            .flatten()
            .copied()
            .chain(band)
            .chain(p.reference.iter().map(|r| r.1));
        let (lo, hi) = finite_extent(values).ok_or_else(|| {
            FigureError::Input(format!("vs ability, {}: no finite value", p.y_desc))
        })?;
        ranged.push((*p, finite_range(p.y_desc, padded(lo, hi, 0.08))?));
    }
    let (x0, x1) = finite_extent(x_pct.iter().copied())
        .ok_or_else(|| FigureError::Input("vs ability: no finite ability".into()))?;
    let x = finite_range(
        axis.desc,
        padded(x0.min(axis.span.0), x1.max(axis.span.1), 0.03),
    )?;
    let fig = VsAbility {
        title,
        subtitle,
        reference_label,
        axis,
        x,
        xs: x_pct,
        panels: ranged,
    };
    write_figure(path_stem, &fig)
}
