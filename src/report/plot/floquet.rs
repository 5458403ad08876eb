//! The two figures of a periodic gait (docs/MODEL.md §9): its Floquet multipliers in the complex
//! plane with the unit circle, and the perturbed starts' distance from the gait cycle by cycle.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::{axis_step, draw_header, tick_label, HouseStyle, Key};
use super::render::{de, write_figure, Figure};
use super::style::{ACTUAL, DESIRED, GUIDE, SMALL_SIZE};
use super::text::font;
use super::FigureError;

/// Colours of up to three multiplier sets.
const SET_COLOURS: [RGBColor; 3] = [GUIDE, DESIRED, ACTUAL];

struct Multipliers<'a> {
    title: &'a str,
    sets: Vec<(String, Vec<(f64, f64)>)>,
    extent: f64,
    /// The largest modulus drawn in place; larger ones sit hollow on the edge at their angle.
    clip: f64,
    /// The largest modulus of all, when it is beyond `clip`.
    largest_clipped: Option<f64>,
}

/// The largest multiplier modulus drawn at its place: beyond it a multiplier is drawn hollow
/// on the view's edge at its angle, so a ρ of 90 does not shrink the unit circle to a dot.
const CLIP_MODULUS: f64 = 2.0;

impl Figure for Multipliers<'_> {
    /// 100 px of header above a body whose plot area is square (556 × 556 px inside the 12 px
    /// margins, 60 px of y labels and 46 px of x labels), so the unit circle is round.
    fn size(&self) -> (u32, u32) {
        (640, 100 + 12 + 556 + 12 + 46)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let (header, body) = root.split_vertically(100);
        let legend: Vec<(Key, String)> = self
            .sets
            .iter()
            .enumerate()
            .map(|(i, (l, _))| (Key::Solid(SET_COLOURS[i % 3]), l.clone()))
            .collect();
        let subtitle = match self.largest_clipped {
            Some(m) => format!(
                "Floquet multipliers; unit circle dashed; |λ| > {} hollow on the edge (largest |λ| = {m:.3})",
                self.clip
            ),
            None => "Floquet multipliers; unit circle dashed".to_string(),
        };
        draw_header(&header, self.title, Some(&subtitle), &legend)?;
        let r = self.extent;
        let step = axis_step(&(-r..r), 7);
        let fmt = move |v: &f64| tick_label(*v, step);
        let mut chart = ChartBuilder::on(&body)
            .margin(12)
            .x_label_area_size(46)
            .y_label_area_size(60)
            .build_cartesian_2d(-r..r, -r..r)
            .map_err(de)?;
        chart
            .configure_mesh()
            .x_labels(7)
            .y_labels(7)
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .house_style()
            .axis_desc_style(font(17.0))
            .x_desc("Re λ")
            .y_desc("Im λ")
            .draw()
            .map_err(de)?;
        let circle: Vec<(f64, f64)> = (0..=200)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 200.0;
                (a.cos(), a.sin())
            })
            .collect();
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                circle,
                8,
                5,
                GUIDE.stroke_width(2),
            )))
            .map_err(de)?;
        for (i, (_, pts)) in self.sets.iter().enumerate() {
            let c = SET_COLOURS[i % 3];
            let inside = |p: &&(f64, f64)| p.0.hypot(p.1) <= self.clip;
            chart
                .draw_series(
                    pts.iter()
                        .filter(inside)
                        .map(|&p| Circle::new(p, 6, c.filled())),
                )
                .map_err(de)?;
            chart
                .draw_series(pts.iter().filter(|p| !inside(p)).map(|&(x, y)| {
                    let s = self.clip / x.hypot(y);
                    Circle::new((x * s, y * s), 7, c.stroke_width(3))
                }))
                .map_err(de)?;
        }
        Ok(())
    }
}

/// Write the multipliers of up to three designs (`sets`: label, (re, im) pairs, each set its
/// own colour by position, so a caller keeps a set's place, empty, to keep the colours) with
/// the unit circle to `<path_stem>.svg` and `.png`. Non-finite multipliers are skipped; the
/// view spans the unit circle and every multiplier up to modulus 2, larger ones are drawn
/// hollow on the edge at their angle and the largest modulus is written in the header.
pub fn plot_multipliers(
    path_stem: &Path,
    title: &str,
    sets: &[(String, Vec<[f64; 2]>)],
) -> Result<(), FigureError> {
    if sets.is_empty() || sets.len() > 3 {
        return Err(FigureError::Input(format!(
            "multipliers: 1 to 3 sets, not {}",
            sets.len()
        )));
    }
    let sets: Vec<(String, Vec<(f64, f64)>)> = sets
        .iter()
        .map(|(l, m)| {
            let pts = m
                .iter()
                .filter(|z| z[0].is_finite() && z[1].is_finite())
                .map(|z| (z[0], z[1]))
                .collect();
            (l.clone(), pts)
        })
        .collect();
    let largest = sets
        .iter()
        .flat_map(|(_, p)| p.iter().map(|z| z.0.hypot(z.1)))
        .fold(1.0, f64::max);
    write_figure(
        path_stem,
        &Multipliers {
            title,
            sets,
            extent: 1.1 * largest.min(CLIP_MODULUS),
            clip: CLIP_MODULUS,
            largest_clipped: (largest > CLIP_MODULUS).then_some(largest),
        },
    )
}

struct Starts<'a> {
    title: &'a str,
    subtitle: String,
    lines: Vec<(bool, Vec<(f64, f64)>)>,
    x: Range<f64>,
    y: Range<f64>,
    tol_log: f64,
}

impl Figure for Starts<'_> {
    fn size(&self) -> (u32, u32) {
        SMALL_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError> {
        let (header, body) = root.split_vertically(100);
        let legend = [
            (Key::Solid(ACTUAL), "returned".to_string()),
            (Key::Solid(DESIRED), "did not".to_string()),
            (Key::Dashed(GUIDE), "0.1° tolerance".to_string()),
        ];
        draw_header(&header, self.title, Some(&self.subtitle), &legend)?;
        let y_step = axis_step(&self.y, 7);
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
            .x_labels(11)
            .y_labels(7)
            .y_label_formatter(&y_fmt)
            .house_style()
            .x_desc("Gait cycle")
            .y_desc("log₁₀ max |q − q*| (deg)")
            .draw()
            .map_err(de)?;
        for (ok, pts) in &self.lines {
            let c = if *ok { ACTUAL } else { DESIRED };
            chart
                .draw_series(std::iter::once(PathElement::new(
                    pts.clone(),
                    c.stroke_width(1),
                )))
                .map_err(de)?;
        }
        chart
            .draw_series(std::iter::once(DashedPathElement::new(
                vec![(self.x.start, self.tol_log), (self.x.end, self.tol_log)],
                8,
                5,
                GUIDE.stroke_width(2),
            )))
            .map_err(de)?;
        Ok(())
    }
}

/// Write the perturbed starts' largest angle error from x* (degrees, log scale) against the
/// cycle, each start one line (`starts`: returned?, error per cycle per angle), with the
/// return tolerance `tol_deg`, to `<path_stem>.svg` and `.png`.
pub fn plot_perturbed_starts(
    path_stem: &Path,
    title: &str,
    starts: &[(bool, Vec<[f64; 3]>)],
    tol_deg: f64,
) -> Result<(), FigureError> {
    if starts.is_empty() {
        return Err(FigureError::Input("perturbed starts: none to plot".into()));
    }
    let floor = -8.0;
    let lines: Vec<(bool, Vec<(f64, f64)>)> = starts
        .iter()
        .map(|(ok, e)| {
            let pts = e
                .iter()
                .enumerate()
                .map(|(c, v)| {
                    let m = v[0].max(v[1]).max(v[2]);
                    let y = if m > 0.0 && m.is_finite() {
                        m.log10().max(floor)
                    } else {
                        floor
                    };
                    ((c + 1) as f64, y)
                })
                .collect();
            (*ok, pts)
        })
        .collect();
    let cycles = starts.iter().map(|s| s.1.len()).max().unwrap_or(1).max(2) as f64;
    let top = lines
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .fold(tol_deg.log10() + 1.0, f64::max)
        .min(3.0);
    let bottom = lines
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .fold(tol_deg.log10(), f64::min);
    let returned = starts.iter().filter(|s| s.0).count();
    write_figure(
        path_stem,
        &Starts {
            title,
            subtitle: format!("{returned} of {} starts returned", starts.len()),
            lines,
            x: 1.0..cycles,
            y: (bottom - 0.3).max(floor)..top + 0.3,
            tol_log: tol_deg.log10(),
        },
    )
}
