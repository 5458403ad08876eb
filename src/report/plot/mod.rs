//! Figures in the style of the paper's Figs. 4-9, rendered in Rust.
//!
//! Every figure is written twice, as `<stem>.svg` and `<stem>.png`, from the same drawing
//! code. Text is laid out with DejaVu Sans compiled into the binary (the `dejavu` crate,
//! rasterised by plotters' `ab_glyph` text backend), so a PNG is pixel-identical on a machine
//! with no fonts installed. The SVG names the generic `sans-serif` family and lets the viewer
//! pick the glyphs.
//!
//! Input is checked, never trusted: empty input and inconsistent lengths are a [`FigureError`]
//! whose message says which argument is wrong; non-finite samples are skipped (a line is broken
//! at the gap). No function here panics; as a last guard, a panic inside the plotting library
//! is caught and returned as an `Err`.

//!
//! Files, one concern each (none of them imports anything outside `report::plot`):
//!
//! * `band`: the healthy band ([`Band`]) and its CSV;
//! * `text`: the embedded font, text styles and the PNG's own kerned text drawing;
//! * `style`: sizes and colours;
//! * `render`: the `Figure` trait and the writing of `<stem>.svg` and `<stem>.png`;
//! * `axes`: data runs and extents, axis ranges, tick labels, the title/legend header;
//! * `tracking`, `convergence`, `histogram`, `ground_reaction`: the study's figures of the
//!   paper's objective and of a measured trial;
//! * `floquet`: a periodic gait's multipliers and its perturbed starts;
//! * `ability`: a sweep's curves against the pelvic ability.

use std::path::PathBuf;

mod ability;
mod axes;
mod band;
mod convergence;
mod floquet;
mod ground_reaction;
mod histogram;
mod render;
mod style;
mod text;
mod tracking;

pub use ability::{plot_vs, plot_vs_ability, AbilityPanel, Abscissa};
pub use band::Band;
pub use convergence::plot_convergence;
pub use floquet::{plot_multipliers, plot_perturbed_starts};
pub use ground_reaction::plot_ground_reaction;
pub use histogram::plot_histogram;
pub use tracking::plot_tracking;

/// Why a figure could not be drawn or written, or the band could not be read.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The input cannot be plotted (empty, ragged, nothing finite, too wide, too many cycles);
    /// the message names the argument.
    #[error("{0}")]
    Input(String),
    /// The band CSV is malformed; the message names the line or column.
    #[error("{0}")]
    Band(String),
    /// An embedded DejaVu Sans face (`regular` or `bold`) could not be registered.
    #[error("embedded DejaVu Sans ({0}) is not a valid font")]
    Font(&'static str),
    /// plotters reported an error while drawing.
    #[error("plotting failed: {0}")]
    Plotting(String),
    /// The plotting library panicked while drawing the named figure.
    #[error("{figure}: the plotting library panicked")]
    Panicked {
        /// The figure's path stem.
        figure: String,
    },
    /// The figure's path stem has no file name.
    #[error("figure path stem '{0}' has no file name")]
    NoFileName(String),
    /// A file or folder could not be created.
    #[error("cannot create {}: {source}", path.display())]
    Create {
        /// The file or folder.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The SVG or the PNG could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The PNG could not be encoded.
    #[error("cannot write {}: {source}", path.display())]
    Png {
        /// The file.
        path: PathBuf,
        /// The encoder's error.
        source: png::EncodingError,
    },
}

/// A time history of the three pelvis angles to plot, borrowed from the caller.
///
/// `pct` is the abscissa in percent of the gait cycle: 0..=100 for one cycle, or continuing
/// past 100 (100 per cycle) for several cycles. `deg` holds psi (rotation), theta (obliquity)
/// and phi (tilt) in degrees, each as long as `pct`.
#[derive(Debug, Clone, Copy)]
pub struct Trace<'a> {
    /// Percent of the (first) gait cycle of each sample.
    pub pct: &'a [f64],
    /// psi, theta, phi in degrees, one value per sample of `pct`.
    pub deg: [&'a [f64]; 3],
}
