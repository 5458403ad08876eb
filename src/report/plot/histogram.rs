//! The histogram figure: the Monte-Carlo distribution of an error, with a reference line.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::{
    axis_step, draw_header, finite_extent, finite_range, padded, short, tick_label, HouseStyle, Key,
};
use super::render::{de, write_figure, Figure};
use super::style::{BARS, BAR_EDGE, DESIRED, SMALL_SIZE};
use super::FigureError;

struct Histogram<'a> {
    title: &'a str,
    x_label: &'a str,
    subtitle: String,
    /// (left edge, right edge, count) per bin.
    bins: Vec<(f64, f64, usize)>,
    reference: Option<f64>,
    x: Range<f64>,
    y_max: f64,
}

impl Figure for Histogram<'_> {
    fn size(&self) -> (u32, u32) {
        SMALL_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let (header, body) = root.split_vertically(100);
        let legend: Vec<(Key, String)> = match self.reference {
            Some(r) => vec![
                (Key::Fill(BARS, 1.0), "Samples".to_string()),
                (Key::Dashed(DESIRED), format!("Reference = {}", short(r))),
            ],
            None => Vec::new(),
        };
        draw_header(&header, self.title, Some(&self.subtitle), &legend)?;
        let y = 0.0..self.y_max;
        let x_step = axis_step(&self.x, 9);
        let x_fmt = move |v: &f64| tick_label(*v, x_step);
        let y_fmt = |v: &f64| tick_label(*v, 1.0);
        let mut chart = ChartBuilder::on(&body)
            .margin_left(12)
            .margin_right(28)
            .margin_bottom(8)
            .x_label_area_size(52)
            .y_label_area_size(70)
            .build_cartesian_2d(self.x.clone(), y.clone())
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_labels(9)
            .y_labels(6)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .house_style()
            .x_desc(self.x_label)
            .y_desc("Count")
            .draw()
            .map_err(de)?;
        chart
            .draw_series(
                self.bins
                    .iter()
                    .filter(|b| b.2 > 0)
                    .map(|&(l, r, c)| Rectangle::new([(l, 0.0), (r, c as f64)], BARS.filled())),
            )
            .map_err(de)?;
        // A darker edge separates wide bars and keeps a very narrow one visible.
        chart
            .draw_series(
                self.bins
                    .iter()
                    .filter(|b| b.2 > 0)
                    .map(|&(l, r, c)| Rectangle::new([(l, 0.0), (r, c as f64)], BAR_EDGE)),
            )
            .map_err(de)?;
        if let Some(r) = self.reference {
            chart
                .draw_series(std::iter::once(DashedPathElement::new(
                    vec![(r, 0.0), (r, self.y_max)],
                    9,
                    5,
                    DESIRED.stroke_width(3),
                )))
                .map_err(de)?;
        }
        Ok(())
    }
}

/// Bins for `v` (sorted, finite, not empty): Freedman-Diaconis width, 5 to 60 bins.
fn bin(v: &[f64]) -> Vec<(f64, f64, usize)> {
    let n = v.len();
    let (lo, hi) = (v[0], v[n - 1]);
    if hi - lo <= 1e-12 * lo.abs().max(1.0) {
        let r = padded(lo, hi, 0.0);
        let w = (r.end - r.start) / 10.0;
        return vec![(lo - w / 2.0, lo + w / 2.0, n)];
    }
    let q = |p: f64| v[((n - 1) as f64 * p).round() as usize];
    let iqr = q(0.75) - q(0.25);
    let k = if iqr > 0.0 {
        ((hi - lo) / (2.0 * iqr * (n as f64).powf(-1.0 / 3.0))).ceil()
    } else {
        (n as f64).sqrt().ceil()
    };
    let k = (k as usize).clamp(5, 60);
    let w = (hi - lo) / k as f64;
    let mut counts = vec![0usize; k];
    for &x in v {
        let i = (((x - lo) / w) as usize).min(k - 1);
        counts[i] += 1;
    }
    counts
        .into_iter()
        .enumerate()
        .map(|(i, c)| (lo + i as f64 * w, lo + (i + 1) as f64 * w, c))
        .collect()
}

/// Write a histogram of Monte-Carlo `values` (degrees) to `<path_stem>.svg` and
/// `<path_stem>.png` (800 × 500 px), with a dashed vertical line at `reference` if given.
///
/// The subtitle gives n, mean and SD. Non-finite values (and a non-finite reference) are
/// skipped. Errors: empty input, no finite value, or a file that cannot be written.
pub fn plot_histogram(
    path_stem: &Path,
    title: &str,
    x_label: &str,
    values: &[f64],
    reference: Option<f64>,
) -> Result<(), FigureError> {
    if values.is_empty() {
        return Err(FigureError::Input(
            "histogram: no values to plot (empty input)".to_string(),
        ));
    }
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return Err(FigureError::Input(format!(
            "histogram: none of the {} values is finite",
            values.len()
        )));
    }
    v.sort_by(f64::total_cmp);
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let sd = if v.len() > 1 {
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    let reference = reference.filter(|r| r.is_finite());
    finite_range("histogram", padded(v[0], v[v.len() - 1], 0.04))?;
    let bins = bin(&v);
    // At least 0..5 so that the count axis ticks are whole numbers.
    let y_max = (bins.iter().map(|b| b.2).max().unwrap_or(1) as f64 * 1.08).max(5.0);
    let edges = bins.iter().flat_map(|b| [b.0, b.1]).chain(reference);
    let (x0, x1) = finite_extent(edges).unwrap_or((v[0], v[v.len() - 1]));
    let mut subtitle = format!(
        "n = {}   mean = {}   SD = {}",
        v.len(),
        tick_label(mean, 0.001),
        tick_label(sd, 0.001)
    );
    let skipped = values.len() - v.len();
    if skipped > 0 {
        subtitle.push_str(&format!("   ({skipped} non-finite skipped)"));
    }
    let fig = Histogram {
        title,
        x_label,
        subtitle,
        bins,
        reference,
        x: finite_range("histogram", padded(x0, x1, 0.04))?,
        y_max,
    };
    write_figure(path_stem, &fig)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_cover_all_values() {
        let v: Vec<f64> = (0..1000).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut s = v.clone();
        s.sort_by(f64::total_cmp);
        let b = bin(&s);
        assert_eq!(b.iter().map(|b| b.2).sum::<usize>(), 1000);
        assert!(b.len() >= 5 && b.len() <= 60);
        assert_eq!(bin(&[2.0, 2.0]).iter().map(|b| b.2).sum::<usize>(), 2);
    }
}
