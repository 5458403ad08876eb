//! The convergence figure: the optimizer's best objective so far against the evaluations.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{
    axis_step, draw_header, finite_extent, finite_range, padded, tick_label, HouseStyle,
};
use super::render::{de, write_figure, Figure};
use super::style::{ACTUAL, SMALL_SIZE};
use super::FigureError;

struct Convergence<'a> {
    title: &'a str,
    subtitle: String,
    /// Best-so-far staircase in (evaluations, log10 best objective).
    steps: Vec<(f64, f64)>,
    x: Range<f64>,
    y: Range<f64>,
}

impl Figure for Convergence<'_> {
    fn size(&self) -> (u32, u32) {
        SMALL_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let (header, body) = root.split_vertically(76);
        draw_header(&header, self.title, Some(&self.subtitle), &[])?;
        let x_step = axis_step(&self.x, 9);
        let y_step = axis_step(&self.y, 7);
        let x_fmt = move |v: &f64| tick_label(*v, x_step);
        let y_fmt = move |v: &f64| tick_label(*v, y_step);
        let mut chart = ChartBuilder::on(&body)
            .margin_left(12)
            .margin_right(28)
            .margin_bottom(8)
            .x_label_area_size(52)
            .y_label_area_size(78)
            .build_cartesian_2d(self.x.clone(), self.y.clone())
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_labels(9)
            .y_labels(7)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .house_style()
            .x_desc("Objective evaluations")
            .y_desc("log₁₀(best objective)")
            .draw()
            .map_err(de)?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                self.steps.clone(),
                ACTUAL.stroke_width(3),
            )))
            .map_err(de)?;
        Ok(())
    }
}

/// Write the optimizer's convergence to `<path_stem>.svg` and `<path_stem>.png` (800 × 500 px):
/// log10 of the best objective so far against the number of evaluations, as a staircase.
///
/// `evals[i]` is the evaluation count at which `best_f[i]` was the best objective. Pairs with a
/// non-finite value or a non-positive objective (no logarithm) are skipped. Errors: empty input,
/// arrays of different lengths, no pair left to plot, or a file that cannot be written.
pub fn plot_convergence(
    path_stem: &Path,
    title: &str,
    evals: &[f64],
    best_f: &[f64],
) -> Result<(), FigureError> {
    if evals.is_empty() {
        return Err(FigureError::Input(
            "convergence: no evaluations to plot (empty input)".to_string(),
        ));
    }
    if evals.len() != best_f.len() {
        return Err(FigureError::Input(format!(
            "convergence: {} evaluation counts but {} objective values",
            evals.len(),
            best_f.len()
        )));
    }
    let pts: Vec<(f64, f64)> = evals
        .iter()
        .zip(best_f)
        .filter(|(e, f)| e.is_finite() && f.is_finite() && **f > 0.0)
        .map(|(&e, &f)| (e, f.log10()))
        .collect();
    let Some(&(last_e, last_y)) = pts.last() else {
        return Err(FigureError::Input(
            "convergence: no finite, positive objective value to plot".to_string(),
        ));
    };
    let mut steps = Vec::with_capacity(2 * pts.len());
    for (i, &(e, y)) in pts.iter().enumerate() {
        if i > 0 {
            steps.push((e, pts[i - 1].1));
        }
        steps.push((e, y));
    }
    let (x0, x1) = finite_extent(pts.iter().map(|p| p.0)).unwrap_or((last_e, last_e));
    let (y0, y1) = finite_extent(pts.iter().map(|p| p.1)).unwrap_or((last_y, last_y));
    let best = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let skipped = evals.len() - pts.len();
    let mut subtitle = format!(
        "best objective {:.4e} after {} evaluations",
        10f64.powf(best),
        tick_label(last_e, 1.0)
    );
    if skipped > 0 {
        subtitle.push_str(&format!("  ({skipped} non-finite or non-positive skipped)"));
    }
    let x = if x1 > x0 { x0..x1 } else { padded(x0, x1, 0.0) };
    let x = finite_range("convergence: evaluations", x)?;
    let fig = Convergence {
        title,
        subtitle,
        steps,
        x,
        y: finite_range("convergence: objective", padded(y0, y1, 0.06))?,
    };
    write_figure(path_stem, &fig)
}
