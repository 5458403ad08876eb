//! The ground-reaction figure: the model's stance-foot vertical ground reaction against a
//! trial's measured one over the gait cycle, the single-support phases marked.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::{
    axis_step, draw_header, finite_extent, finite_range, padded, tick_label, HouseStyle, Key,
};
use super::render::{de, write_figure, Figure};
use super::style::{ACTUAL, BAND_ALPHA, BAND_FILL, DESIRED, SMALL_SIZE};
use super::FigureError;

struct GroundReaction<'a> {
    title: &'a str,
    model: Vec<(f64, f64)>,
    measured: Vec<(f64, f64)>,
    /// Single-support phases (% of the cycle), shaded.
    windows: Vec<(f64, f64)>,
    y: Range<f64>,
}

impl Figure for GroundReaction<'_> {
    fn size(&self) -> (u32, u32) {
        SMALL_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let (header, body) = root.split_vertically(84);
        let legend = [
            (Key::Solid(ACTUAL), "Model (stance foot)".to_string()),
            (Key::Dashed(DESIRED), "Measured (force plates)".to_string()),
            (
                Key::Fill(BAND_FILL, BAND_ALPHA),
                "Single support".to_string(),
            ),
        ];
        draw_header(&header, self.title, None, &legend)?;
        let y_step = axis_step(&self.y, 7);
        let y_fmt = move |v: &f64| tick_label(*v, y_step);
        let x_fmt = |v: &f64| format!("{v:.0}");
        let mut chart = ChartBuilder::on(&body)
            .margin_left(12)
            .margin_right(28)
            .margin_bottom(8)
            .x_label_area_size(52)
            .y_label_area_size(78)
            .build_cartesian_2d(0.0..100.0, self.y.clone())
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_labels(11)
            .y_labels(7)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .house_style()
            .x_desc("Gait cycle (%)")
            .y_desc("Vertical ground reaction (N)")
            .draw()
            .map_err(de)?;
        for &(a, b) in &self.windows {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a, self.y.start), (b, self.y.end)],
                    BAND_FILL.mix(BAND_ALPHA * 0.6).filled(),
                )))
                .map_err(de)?;
        }
        chart
            .draw_series(std::iter::once(PathElement::new(
                self.model.clone(),
                ACTUAL.stroke_width(3),
            )))
            .map_err(de)?;
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                self.measured.clone(),
                9,
                5,
                DESIRED.stroke_width(2),
            )))
            .map_err(de)?;
        Ok(())
    }
}

/// Write `<path_stem>.svg` and `.png`: the model's and the measured vertical ground reaction
/// (N) at the phases `pct` (% of the cycle), with the single-support phases `single` shaded.
/// Errors: empty or ragged input, nothing finite, or a file that cannot be written.
pub fn plot_ground_reaction(
    path_stem: &Path,
    title: &str,
    pct: &[f64],
    model_n: &[f64],
    measured_n: &[f64],
    single: &[bool],
) -> Result<(), FigureError> {
    let n = pct.len();
    if n == 0 || model_n.len() != n || measured_n.len() != n || single.len() != n {
        return Err(FigureError::Input(format!(
            "ground reaction: {n} phases, {} model and {} measured values, {} support flags",
            model_n.len(),
            measured_n.len(),
            single.len()
        )));
    }
    let pts = |v: &[f64]| -> Vec<(f64, f64)> {
        pct.iter()
            .zip(v)
            .filter(|(p, y)| p.is_finite() && y.is_finite())
            .map(|(&p, &y)| (p, y))
            .collect()
    };
    let (model, measured) = (pts(model_n), pts(measured_n));
    let (lo, hi) = finite_extent(model.iter().chain(&measured).map(|p| p.1))
        .ok_or_else(|| FigureError::Input("ground reaction: no finite value".to_string()))?;
    let mut windows = Vec::new();
    let mut start = None;
    for i in 0..=n {
        match (start, single.get(i).copied().unwrap_or(false)) {
            (None, true) => start = Some(pct[i]),
            (Some(a), false) => {
                windows.push((a, pct[i - 1]));
                start = None;
            }
            _ => {}
        }
    }
    let fig = GroundReaction {
        title,
        model,
        measured,
        windows,
        y: finite_range("ground reaction", padded(lo.min(0.0), hi, 0.06))?,
    };
    write_figure(path_stem, &fig)
}
