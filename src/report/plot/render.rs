//! Writing a figure: the [`Figure`] trait every figure implements, and the rendering of one
//! figure to `<stem>.svg` (plotters' SVG backend) and `<stem>.png` (the bitmap backend with
//! [`CleanText`], encoded by `png`).

use crate::files::write_atomic;
use std::fs;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::text::{ensure_fonts, CleanText};
use super::FigureError;

/// A figure that can draw itself on any plotters backend.
pub(super) trait Figure {
    /// Size in pixels (the SVG's user units are the same pixels).
    fn size(&self) -> (u32, u32);
    /// Draw on `root`, which is already filled white.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>;
}

/// `<stem>.<ext>`, keeping any dots already in the stem's file name.
fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut s = stem.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// Turn a plotters error into our message.
pub(super) fn de<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> FigureError {
    FigureError::Plotting(e.to_string())
}

/// Run `f`, turning a panic inside the plotting library into an `Err`.
fn guarded<T>(what: &str, f: impl FnOnce() -> Result<T, FigureError>) -> Result<T, FigureError> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        Err(FigureError::Panicked {
            figure: what.to_string(),
        })
    })
}

fn render_svg<F: Figure>(fig: &F) -> Result<String, FigureError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(de)?;
        fig.draw(&root)?;
        root.present().map_err(de)?;
    }
    Ok(svg)
}

fn render_rgb<F: Figure>(fig: &F) -> Result<Vec<u8>, FigureError> {
    let (w, h) = fig.size();
    let mut rgb = vec![255u8; w as usize * h as usize * 3];
    {
        let root = CleanText {
            inner: BitMapBackend::with_buffer(&mut rgb, (w, h)),
        }
        .into_drawing_area();
        root.fill(&WHITE).map_err(de)?;
        fig.draw(&root)?;
        root.present().map_err(de)?;
    }
    Ok(rgb)
}

/// Encode `rgb` as a PNG in memory and write it whole or not at all.
fn write_png(path: &Path, (w, h): (u32, u32), rgb: &[u8]) -> Result<(), FigureError> {
    let err = |source: png::EncodingError| FigureError::Png {
        path: path.to_path_buf(),
        source,
    };
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(err)?;
        writer.write_image_data(rgb).map_err(err)?;
        writer.finish().map_err(err)?;
    }
    write_atomic(path, &bytes).map_err(|source| FigureError::Write {
        path: path.to_path_buf(),
        source,
    })
}

/// Render `fig` and write `<stem>.svg` and `<stem>.png` (creating the parent folder).
pub(super) fn write_figure<F: Figure>(stem: &Path, fig: &F) -> Result<(), FigureError> {
    ensure_fonts()?;
    let name = stem.display().to_string();
    if stem.file_name().is_none() {
        return Err(FigureError::NoFileName(name));
    }
    let svg = guarded(&name, || render_svg(fig))?;
    let rgb = guarded(&name, || render_rgb(fig))?;
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        fs::create_dir_all(dir).map_err(|source| FigureError::Create {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    let svg_path = with_suffix(stem, "svg");
    write_atomic(&svg_path, svg.as_bytes()).map_err(|source| FigureError::Write {
        path: svg_path.clone(),
        source,
    })?;
    write_png(&with_suffix(stem, "png"), fig.size(), &rgb)
}
