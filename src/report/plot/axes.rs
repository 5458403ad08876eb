//! What the figures share: finite runs and extents of the data, axis ranges and tick labels,
//! and the header strip (title, subtitle, legend) drawn above the plotting areas.

use std::ops::Range;

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::render::de;
use super::style::GUIDE;
use super::text::{bold, font};
use super::FigureError;

/// Runs of finite (x, y) points, a line broken at each non-finite sample.
pub(super) type Runs = Vec<Vec<(f64, f64)>>;

/// Split `(x, y)` pairs into runs of finite points (a non-finite sample breaks the line).
pub(super) fn finite_runs(xs: &[f64], ys: &[f64]) -> Runs {
    let mut runs = Vec::new();
    let mut cur = Vec::new();
    for (&x, &y) in xs.iter().zip(ys) {
        if x.is_finite() && y.is_finite() {
            cur.push((x, y));
        } else if !cur.is_empty() {
            runs.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        runs.push(cur);
    }
    runs
}

/// Min and max of the finite values, or `None` if there is none.
pub(super) fn finite_extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// A padded axis range around `[lo, hi]`; a degenerate extent gets a unit-scale width.
pub(super) fn padded(lo: f64, hi: f64, frac: f64) -> Range<f64> {
    let span = hi - lo;
    if span > 1e-12 * lo.abs().max(hi.abs()).max(1.0) {
        (lo - frac * span)..(hi + frac * span)
    } else {
        let half = (lo.abs() * 0.1).max(1.0);
        (lo - half)..(hi + half)
    }
}

/// `r` if it is a usable axis range: finite ends and a finite, positive width. Values near
/// `f64::MAX` would otherwise give an infinite width, which plotters cannot tick.
pub(super) fn finite_range(what: &str, r: Range<f64>) -> Result<Range<f64>, FigureError> {
    let width = r.end - r.start;
    if r.start.is_finite() && r.end.is_finite() && width.is_finite() && width > 0.0 {
        Ok(r)
    } else {
        Err(FigureError::Input(format!(
            "{what}: values span {} to {}, too wide to plot",
            r.start, r.end
        )))
    }
}

/// Format a tick value with the decimals its axis `step` needs, and a true minus sign.
pub(super) fn tick_label(v: f64, step: f64) -> String {
    let decimals = if step.is_finite() && step > 0.0 {
        (-step.log10() - 1e-9).ceil().clamp(0.0, 10.0) as usize
    } else {
        0
    };
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        // "-0.0" is zero.
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        Some(rest) => format!("\u{2212}{rest}"),
        None => s,
    }
}

/// A value in at most 3 decimals, trailing zeros dropped, with a true minus sign.
pub(super) fn short(v: f64) -> String {
    let s = tick_label(v, 0.001);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The spacing of the `n` tick marks plotters puts on `r` (its own key-point rule), so the
/// labels get just the decimals they need.
pub(super) fn axis_step(r: &Range<f64>, n: usize) -> f64 {
    let pts = RangedCoordf64::from(r.clone()).key_points(n);
    match pts.as_slice() {
        [a, b, ..] if b > a => b - a,
        _ => 1.0,
    }
}

/// A legend entry drawn in the header strip, outside every plotting area.
pub(super) enum Key {
    Solid(RGBColor),
    Dashed(RGBColor),
    Fill(RGBColor, f64),
    Marker(RGBColor),
}

/// Draw a centred row of legend entries with their centre line at `y`.
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    y: i32,
    entries: &[(Key, String)],
) -> Result<(), FigureError> {
    let style = font(17.0).pos(Pos::new(HPos::Left, VPos::Center));
    let (sample, gap, spacing) = (34i32, 8i32, 32i32);
    let widths: Vec<i32> = entries
        .iter()
        .map(|(_, t)| {
            area.estimate_text_size(t, &style)
                .map(|(w, _)| w as i32)
                .map_err(de)
        })
        .collect::<Result<_, _>>()?;
    let total: i32 = widths.iter().map(|w| sample + gap + w).sum::<i32>()
        + spacing * (entries.len() as i32 - 1).max(0);
    let mut x = (area.dim_in_pixel().0 as i32 - total) / 2;
    for ((key, text), w) in entries.iter().zip(widths) {
        match key {
            Key::Solid(c) => area
                .draw(&PathElement::new(
                    vec![(x, y), (x + sample, y)],
                    c.stroke_width(3),
                ))
                .map_err(de)?,
            Key::Dashed(c) => area
                .draw(&DashedPathElement::new(
                    vec![(x, y), (x + sample, y)],
                    9,
                    5,
                    c.stroke_width(2),
                ))
                .map_err(de)?,
            Key::Fill(c, a) => area
                .draw(&Rectangle::new(
                    [(x, y - 8), (x + sample, y + 8)],
                    c.mix(*a).filled(),
                ))
                .map_err(de)?,
            Key::Marker(c) => area
                .draw(&TriangleMarker::new((x + sample / 2, y), 9, c.filled()))
                .map_err(de)?,
        }
        area.draw_text(text, &style, (x + sample + gap, y))
            .map_err(de)?;
        x += sample + gap + w + spacing;
    }
    Ok(())
}

/// Title (bold, centred) at the top of `header`, an optional subtitle, then the legend row.
pub(super) fn draw_header<DB: DrawingBackend>(
    header: &DrawingArea<DB, Shift>,
    title: &str,
    subtitle: Option<&str>,
    legend: &[(Key, String)],
) -> Result<(), FigureError> {
    let cx = header.dim_in_pixel().0 as i32 / 2;
    let centre = Pos::new(HPos::Center, VPos::Top);
    header
        .draw_text(title, &bold(26.0).pos(centre), (cx, 12))
        .map_err(de)?;
    let mut y = 48;
    if let Some(sub) = subtitle {
        header
            .draw_text(sub, &font(15.0).color(&GUIDE).pos(centre), (cx, y - 4))
            .map_err(de)?;
        y += 22;
    }
    if !legend.is_empty() {
        draw_legend(header, y + 6, legend)?;
    }
    Ok(())
}

/// The house style of every chart's mesh, as a step of plotters' mesh builder chain.
pub(super) trait HouseStyle {
    /// No light lines, the grid and axis colours, 15 px tick labels and 18 px axis titles (a
    /// figure may override any of them after this call).
    fn house_style(&mut self) -> &mut Self;
}

impl<X: Ranged, Y: Ranged, DB: DrawingBackend> HouseStyle
    for plotters::chart::MeshStyle<'_, '_, X, Y, DB>
{
    fn house_style(&mut self) -> &mut Self {
        self.max_light_lines(0)
            .bold_line_style(super::style::GRID)
            .axis_style(GUIDE)
            .label_style(font(15.0))
            .axis_desc_style(font(18.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_split_at_gaps() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [1.0, f64::NAN, 2.0, 3.0, f64::INFINITY];
        assert_eq!(
            finite_runs(&x, &y),
            vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]
        );
    }

    #[test]
    fn tick_labels_suit_the_step() {
        assert_eq!(tick_label(20.0, 10.0), "20");
        assert_eq!(tick_label(-0.0001, 0.5), "0.0");
        assert_eq!(tick_label(1.25, 0.05), "1.25");
        assert_eq!(tick_label(-2.0, 2.0), "\u{2212}2");
        assert_eq!(short(100.0), "100");
        assert_eq!(short(2.5), "2.5");
        assert_eq!(short(-0.0001), "0");
    }
}
