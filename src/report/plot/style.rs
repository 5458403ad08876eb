//! The figures' look: sizes in pixels and colours, shared by every figure.

use plotters::style::RGBColor;

/// Size of the tracking figure in pixels.
pub(super) const TRACKING_SIZE: (u32, u32) = (1000, 900);
/// Size of the convergence and histogram figures in pixels.
pub(super) const SMALL_SIZE: (u32, u32) = (800, 500);
/// Most tick labels on a tracking panel's angle axis.
pub(super) const Y_TICKS: usize = 8;
/// Most gait cycles a tracking figure may span (the band is drawn once per cycle).
pub(super) const MAX_CYCLES: usize = 100;

/// Actual trajectory: blue (colour-blind safe against the vermilion below).
pub(super) const ACTUAL: RGBColor = RGBColor(0, 90, 181);
/// Desired trajectory: vermilion, dashed.
pub(super) const DESIRED: RGBColor = RGBColor(220, 50, 32);
/// Healthy band fill colour (drawn with [`BAND_ALPHA`]).
pub(super) const BAND_FILL: RGBColor = RGBColor(120, 120, 120);
/// Opacity of the healthy band fill.
pub(super) const BAND_ALPHA: f64 = 0.28;
/// Histogram bars.
pub(super) const BARS: RGBColor = RGBColor(86, 140, 196);
/// Histogram bar outlines.
pub(super) const BAR_EDGE: RGBColor = RGBColor(40, 84, 130);
/// Grid lines.
pub(super) const GRID: RGBColor = RGBColor(228, 228, 228);
/// Zero and cycle-boundary guide lines.
pub(super) const GUIDE: RGBColor = RGBColor(150, 150, 150);
/// Text.
pub(super) const INK: RGBColor = RGBColor(25, 25, 25);
