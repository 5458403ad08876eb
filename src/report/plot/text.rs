//! Text: the embedded DejaVu Sans registered with plotters (both backends), text styles, and the
//! PNG's own text drawing ([`CleanText`]: plotters' bitmap backend with kerned, sub-pixel glyphs
//! drawn by `ab_glyph`).

use std::sync::OnceLock;

use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use super::style::INK;
use super::FigureError;

pub(super) use bitmap_text::CleanText;

/// Font family name under which the embedded DejaVu Sans is registered. Using the generic name
/// makes the SVG's `font-family` fall back sensibly in any viewer.
const FAMILY: &str = "sans-serif";

/// Register the embedded fonts with plotters, once per process.
pub(super) fn ensure_fonts() -> Result<(), FigureError> {
    static FONTS: OnceLock<Result<(), &'static str>> = OnceLock::new();
    let registered = *FONTS.get_or_init(|| {
        register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular()).map_err(|_| "regular")?;
        register_font(FAMILY, FontStyle::Bold, dejavu::sans::bold()).map_err(|_| "bold")?;
        Ok(())
    });
    registered.map_err(FigureError::Font)
}

/// The regular text style at `size` pixels, in the ink colour.
pub(super) fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FAMILY, size).into_font()).color(&INK)
}

/// The bold text style at `size` pixels, in the ink colour.
pub(super) fn bold(size: f64) -> TextStyle<'static> {
    TextStyle::from((FAMILY, size, FontStyle::Bold).into_font()).color(&INK)
}

/// Text drawing for the PNG (kept apart: its backend traits clash with plotters' prelude).
mod bitmap_text {
    use std::sync::OnceLock;

    use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
    use plotters::prelude::*;
    use plotters::style::text_anchor::{HPos, VPos};
    use plotters::style::FontStyle;
    use plotters_backend::{
        BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
    };

    /// The embedded faces, parsed once, for [`CleanText`].
    fn faces() -> Option<&'static (FontRef<'static>, FontRef<'static>)> {
        static FACES: OnceLock<Option<(FontRef<'static>, FontRef<'static>)>> = OnceLock::new();
        FACES
            .get_or_init(|| {
                let regular = FontRef::try_from_slice(dejavu::sans::regular()).ok()?;
                let bold = FontRef::try_from_slice(dejavu::sans::bold()).ok()?;
                Some((regular, bold))
            })
            .as_ref()
    }

    /// plotters' bitmap backend with its text drawing replaced.
    ///
    /// plotters' `ab_glyph` text path places each glyph at a truncated integer pen position and
    /// drops its left side bearing, so letters are spaced unevenly ("Pelvi c"). This wrapper
    /// delegates every shape to the bitmap backend unchanged and draws text itself: kerned,
    /// sub-pixel positioned, anti-aliased, with the same layout box (so the same anchoring) that
    /// plotters used to size the label areas, and with plotters' rotations.
    pub(in crate::report::plot) struct CleanText<'a> {
        pub(in crate::report::plot) inner: BitMapBackend<'a>,
    }

    type BitmapError<'a> = DrawingErrorKind<<BitMapBackend<'a> as DrawingBackend>::ErrorType>;

    impl<'a> DrawingBackend for CleanText<'a> {
        type ErrorType = <BitMapBackend<'a> as DrawingBackend>::ErrorType;

        fn get_size(&self) -> (u32, u32) {
            self.inner.get_size()
        }
        fn ensure_prepared(&mut self) -> Result<(), BitmapError<'a>> {
            self.inner.ensure_prepared()
        }
        fn present(&mut self) -> Result<(), BitmapError<'a>> {
            self.inner.present()
        }
        fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> Result<(), BitmapError<'a>> {
            self.inner.draw_pixel(p, c)
        }
        fn draw_line<S: BackendStyle>(
            &mut self,
            from: BackendCoord,
            to: BackendCoord,
            style: &S,
        ) -> Result<(), BitmapError<'a>> {
            self.inner.draw_line(from, to, style)
        }
        fn draw_rect<S: BackendStyle>(
            &mut self,
            upper_left: BackendCoord,
            bottom_right: BackendCoord,
            style: &S,
            fill: bool,
        ) -> Result<(), BitmapError<'a>> {
            self.inner.draw_rect(upper_left, bottom_right, style, fill)
        }
        fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
            &mut self,
            path: I,
            style: &S,
        ) -> Result<(), BitmapError<'a>> {
            self.inner.draw_path(path, style)
        }
        fn draw_circle<S: BackendStyle>(
            &mut self,
            center: BackendCoord,
            radius: u32,
            style: &S,
            fill: bool,
        ) -> Result<(), BitmapError<'a>> {
            self.inner.draw_circle(center, radius, style, fill)
        }
        fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
            &mut self,
            vert: I,
            style: &S,
        ) -> Result<(), BitmapError<'a>> {
            self.inner.fill_polygon(vert, style)
        }
        fn blit_bitmap(
            &mut self,
            pos: BackendCoord,
            size: (u32, u32),
            src: &[u8],
        ) -> Result<(), BitmapError<'a>> {
            self.inner.blit_bitmap(pos, size, src)
        }

        fn draw_text<TStyle: BackendTextStyle>(
            &mut self,
            text: &str,
            style: &TStyle,
            pos: BackendCoord,
        ) -> Result<(), BitmapError<'a>> {
            let color = style.color();
            let Some((regular, bold)) = faces() else {
                return self.inner.draw_text(text, style, pos);
            };
            if color.alpha == 0.0 || text.is_empty() {
                return Ok(());
            }
            let face = match style.style() {
                FontStyle::Bold => bold,
                _ => regular,
            };
            // The box plotters laid out with (advance widths, height = size / 1.24).
            let ((x0, y0), (x1, y1)) = style
                .layout_box(text)
                .map_err(|e| DrawingErrorKind::FontError(Box::new(e)))?;
            let (w, h) = ((x1 - x0) as f32, (y1 - y0) as f32);
            let left = match style.anchor().h_pos {
                HPos::Left => 0.0,
                HPos::Center => -w / 2.0,
                HPos::Right => -w,
            };
            let top = match style.anchor().v_pos {
                VPos::Top => 0.0,
                VPos::Center => -h / 2.0,
                VPos::Bottom => -h,
            };
            let scale = PxScale::from(style.size() as f32);
            let scaled = face.as_scaled(scale);
            // Centre the capital height in the box: digits and capitals sit centred on the anchor.
            let cap = face
                .outline_glyph(scaled.scaled_glyph('H'))
                .map_or(0.7 * h, |g| -g.px_bounds().min.y);
            let baseline = top + h / 2.0 + cap / 2.0;
            let transform = style.transform();
            let (bw, bh) = self.inner.get_size();
            let mut caret = left;
            let mut prev = None;
            for ch in text.chars() {
                let id = scaled.glyph_id(ch);
                if let Some(p) = prev {
                    caret += scaled.kern(p, id);
                }
                prev = Some(id);
                let glyph = id.with_scale_and_position(scale, point(caret, baseline));
                caret += scaled.h_advance(id);
                let Some(outline) = face.outline_glyph(glyph) else {
                    continue;
                };
                let b = outline.px_bounds();
                let mut result = Ok(());
                outline.draw(|gx, gy, coverage| {
                    if result.is_err() || coverage <= 0.0 {
                        return;
                    }
                    let lx = b.min.x as i32 + gx as i32;
                    let ly = b.min.y as i32 + gy as i32;
                    let (tx, ty) = transform.transform(lx, ly);
                    let (x, y) = (pos.0 + tx, pos.1 + ty);
                    if x >= 0 && y >= 0 && (x as u32) < bw && (y as u32) < bh {
                        let c = BackendColor {
                            alpha: color.alpha * f64::from(coverage.min(1.0)),
                            rgb: color.rgb,
                        };
                        result = self.inner.draw_pixel((x, y), c);
                    }
                });
                result?;
            }
            Ok(())
        }
    }
}
