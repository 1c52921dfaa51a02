//! A bitmap backend whose text is drawn from rasterised glyphs kept for the process.
//!
//! plotters draws every label glyph by glyph: for each character it outlines the glyph of
//! the embedded font, rasterises the outline and blends the covered pixels, and to place a
//! label it sums the glyphs' advances and kerning, looking each up in the font's tables. The
//! five plots of a report draw the same few dozen characters at the same few sizes hundreds
//! of times, so outlining and looking up took about half of a report's instructions
//! (docs/performance.md, "Plots without the zeroed buffers and with glyphs drawn once").
//! [`CachedText`] wraps a backend and draws the embedded font's text from a per-thread cache
//! of each (character, size)'s glyph id, advance and coverage, and each pair's kerning. The
//! arithmetic is plotters 0.3.7's own (`FontDataInternal::estimate_layout` and `draw` of its
//! ab_glyph font, `DrawingBackend::draw_text`), step for step in the same f32 and i32 order,
//! so the pixels are the same as plotters draws them (`tests/run_plots.rs` compares them);
//! any other family or style, and every other drawing call, goes to the wrapped backend.

use super::font::{DEJAVU_SANS, FAMILY};
use ab_glyph::{Font, FontRef, GlyphId, PxScaleFont, ScaleFont};
use plotters::style::FontStyle;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};
use std::cell::RefCell;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::rc::Rc;
use std::sync::OnceLock;

/// One character's glyph at one size: what placing and drawing it reads.
struct Glyph {
    id: GlyphId,
    advance: f32,
    /// The rows' shift of the glyph's coverage, plotters' `size / 2 + px_bounds.min.y`.
    y_shift: i32,
    /// The covered pixels (x, y from the glyph's pixel bounds) and their coverage.
    coverage: Vec<(i32, i32, f32)>,
}

/// The glyphs and kerning pairs drawn so far on this thread, by size (its bits).
#[derive(Default)]
struct Cache {
    glyphs: HashMap<(char, u64), Rc<Glyph>, BuildHasherDefault<MixHasher>>,
    kerning: HashMap<(GlyphId, GlyphId, u64), f32, BuildHasherDefault<MixHasher>>,
}

/// A hasher for the cache's small keys: each word folded in as rotate, xor, multiply by an
/// odd constant (the Fx hash of rustc; not collision-resistant, which a cache of a font's
/// glyphs does not need). The standard SipHash cost about as much per lookup as the glyph's
/// advance it saved.
#[derive(Default)]
struct MixHasher(u64);

impl Hasher for MixHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u16(&mut self, n: u16) {
        self.write_u64(u64::from(n));
    }
    fn write_u32(&mut self, n: u32) {
        self.write_u64(u64::from(n));
    }
    fn write_u64(&mut self, n: u64) {
        const K: u64 = 0x51_7c_c1_b7_27_22_0a_95;
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(K);
    }
}

thread_local! {
    static CACHE: RefCell<Cache> = RefCell::default();
}

/// The embedded font as ab_glyph reads it, `None` if the bytes are not a font.
fn font() -> Option<&'static FontRef<'static>> {
    static FONT: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(DEJAVU_SANS).ok())
        .as_ref()
}

impl Cache {
    fn glyph(&mut self, font: &PxScaleFont<&FontRef<'_>>, c: char, size: f64) -> Rc<Glyph> {
        let key = (c, size.to_bits());
        if let Some(g) = self.glyphs.get(&key) {
            return Rc::clone(g);
        }
        let id = font.glyph_id(c);
        let mut coverage = Vec::new();
        let mut y_shift = 0;
        if let Some(q) = font.outline_glyph(font.scaled_glyph(c)) {
            y_shift = ((size as f32) / 2.0 + q.px_bounds().min.y) as i32;
            q.draw(|x, y, v| coverage.push((x as i32, y as i32, v)));
        }
        let glyph = Rc::new(Glyph {
            id,
            advance: font.h_advance(id),
            y_shift,
            coverage,
        });
        self.glyphs.insert(key, Rc::clone(&glyph));
        glyph
    }

    fn kern(
        &mut self,
        font: &PxScaleFont<&FontRef<'_>>,
        pair: (GlyphId, GlyphId),
        size: f64,
    ) -> f32 {
        *(self.kerning)
            .entry((pair.0, pair.1, size.to_bits()))
            .or_insert_with(|| font.kern(pair.0, pair.1))
    }

    /// plotters' layout box of `text` at `size`: ((0, 0), (advances and kerning, size / 1.24)).
    fn layout(&mut self, font: &FontRef<'_>, text: &str, size: f64) -> ((i32, i32), (i32, i32)) {
        let pixel_per_em = size / 1.24;
        let scaled = font.as_scaled(size as f32);
        let mut x_pixels = 0f32;
        let mut prev: Option<GlyphId> = None;
        for c in text.chars() {
            let glyph = self.glyph(&scaled, c, size);
            x_pixels += glyph.advance;
            if let Some(p) = prev {
                x_pixels += self.kern(&scaled, (p, glyph.id), size);
            }
            prev = Some(glyph.id);
        }
        ((0, 0), (x_pixels as i32, pixel_per_em as i32))
    }
}

/// A backend whose text in the embedded font is measured, and on a bitmap drawn, from the
/// glyph cache.
pub struct CachedText<B> {
    inner: B,
    /// Whether text is drawn as pixels from the cache (a bitmap); else the wrapped backend
    /// draws it (an SVG's text elements) and only the sizes come from the cache.
    rasterise: bool,
}

impl<B> CachedText<B> {
    /// A bitmap backend: text measured and drawn from the cache.
    pub fn bitmap(inner: B) -> Self {
        CachedText {
            inner,
            rasterise: true,
        }
    }

    /// A backend that draws text its own way (SVG): only measured from the cache.
    pub fn measuring(inner: B) -> Self {
        CachedText {
            inner,
            rasterise: false,
        }
    }
}

/// Whether `style` is the embedded font, which the cache draws.
fn is_embedded<S: BackendTextStyle>(style: &S) -> bool {
    style.family().as_str() == FAMILY && matches!(style.style(), FontStyle::Normal)
}

type Drawn<B> = Result<(), DrawingErrorKind<<B as DrawingBackend>::ErrorType>>;

impl<B: DrawingBackend> DrawingBackend for CachedText<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Drawn<B> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Drawn<B> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Drawn<B> {
        self.inner.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Drawn<B> {
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Drawn<B> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Drawn<B> {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Drawn<B> {
        self.inner.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Drawn<B> {
        self.inner.fill_polygon(vert, style)
    }
    fn blit_bitmap(&mut self, pos: BackendCoord, size: (u32, u32), src: &[u8]) -> Drawn<B> {
        self.inner.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let Some(font) = font().filter(|_| is_embedded(style)) else {
            return self.inner.estimate_text_size(text, style);
        };
        let ((x0, y0), (x1, y1)) = CACHE.with_borrow_mut(|c| c.layout(font, text, style.size()));
        Ok(((x1 - x0) as u32, (y1 - y0) as u32))
    }

    /// plotters' `DrawingBackend::draw_text` with its ab_glyph font's `draw`, reading each
    /// glyph's coverage from the cache: anchored by the layout box, each glyph at its
    /// advances and kerning (truncated to a pixel), every covered pixel transformed by the
    /// style's rotation, blended at the text's colour times its coverage, and clipped to the
    /// backend.
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Drawn<B> {
        let Some(font) = font().filter(|_| self.rasterise && is_embedded(style)) else {
            return self.inner.draw_text(text, style, pos);
        };
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let size = style.size();
        let anchor = style.anchor();
        let trans = style.transform();
        let (w, h) = self.get_size();
        let scaled = font.as_scaled(size as f32);
        CACHE.with_borrow_mut(|cache| {
            let ((min_x, min_y), (max_x, max_y)) = cache.layout(font, text, size);
            let (width, height) = (max_x - min_x, max_y - min_y);
            let dx = match anchor.h_pos {
                HPos::Left => 0,
                HPos::Right => -width,
                HPos::Center => -width / 2,
            };
            let dy = match anchor.v_pos {
                VPos::Top => 0,
                VPos::Center => -height / 2,
                VPos::Bottom => -height,
            };
            let mut x_shift = 0f32;
            let mut prev: Option<GlyphId> = None;
            for c in text.chars() {
                let glyph = cache.glyph(&scaled, c, size);
                if let Some(p) = prev {
                    x_shift += cache.kern(&scaled, (p, glyph.id), size);
                }
                prev = Some(glyph.id);
                let column = x_shift as i32;
                for &(x, y, v) in &glyph.coverage {
                    let (x, y) =
                        trans.transform(x + column + dx - min_x, y + glyph.y_shift + dy - min_y);
                    let (x, y) = (pos.0 + x, pos.1 + y);
                    if x >= 0 && x < w as i32 && y >= 0 && y < h as i32 {
                        self.inner.draw_pixel((x, y), color.mix(f64::from(v)))?;
                    }
                }
                x_shift += glyph.advance;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::*;
    use plotters::style::FontTransform;

    const SIZE: (u32, u32) = (320, 200);

    /// A label's text, size, position, anchor and rotation.
    type Label = (&'static str, f64, (i32, i32), Pos, FontTransform);

    /// Labels as the figures draw them: sizes, anchors, a rotation, kerned pairs ("AV",
    /// "To"), a space, and characters outside ASCII (the degree sign, a minus).
    fn draw_labels<DB: DrawingBackend>(area: &DrawingArea<DB, plotters::coord::Shift>) {
        area.fill(&WHITE).expect("fill");
        let label = |text, size, at, (h, v), rotated| -> Label {
            let transform = if rotated {
                FontTransform::Rotate270
            } else {
                FontTransform::None
            };
            (text, size, at, Pos::new(h, v), transform)
        };
        let (top_left, centre) = ((HPos::Left, VPos::Top), (HPos::Center, VPos::Center));
        let (bottom_left, bottom_right) = ((HPos::Left, VPos::Bottom), (HPos::Right, VPos::Bottom));
        let labels = [
            label("AV To 12.5 deg", 13.0, (10, 20), top_left, false),
            label("Mach \u{2212}0.25 \u{b0}", 17.5, (160, 80), centre, false),
            label("altitude (km)", 15.0, (30, 190), bottom_left, true),
            label("right", 11.0, (310, 150), bottom_right, false),
            label("clipped at the edge", 20.0, (250, 185), top_left, false),
        ];
        for (text, size, at, pos, transform) in labels {
            let style = TextStyle::from((FAMILY, size).into_font().transform(transform))
                .pos(pos)
                .color(&RGBColor(31, 119, 180));
            area.draw_text(text, &style, at).expect("text");
        }
    }

    use plotters::style::text_anchor::{HPos, Pos, VPos};

    fn pixels(cached: bool) -> Vec<u8> {
        assert!(super::super::font::register());
        let mut buffer = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
        {
            let bitmap = BitMapBackend::with_buffer(&mut buffer, SIZE);
            if cached {
                draw_labels(&CachedText::bitmap(bitmap).into_drawing_area());
            } else {
                draw_labels(&bitmap.into_drawing_area());
            }
        }
        buffer
    }

    /// The cache draws the pixels plotters draws, and twice over (from a filled cache) the
    /// same again.
    #[test]
    fn cached_text_draws_the_pixels_plotters_draws() {
        let plain = pixels(false);
        assert!(plain.iter().any(|&b| b != 255), "the labels drew nothing");
        assert_eq!(pixels(true), plain);
        assert_eq!(pixels(true), plain);
    }

    /// The widths the layout reads are plotters' own.
    #[test]
    fn cached_text_sizes_are_plotters_sizes() {
        assert!(super::super::font::register());
        let mut buffer = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
        let bitmap = BitMapBackend::with_buffer(&mut buffer, SIZE);
        let mut one = [0u8; 3];
        let cached = CachedText::bitmap(BitMapBackend::with_buffer(&mut one, (1, 1)));
        for (text, size) in [
            ("AV To 12.5 deg", 13.0),
            ("Mach \u{2212}0.25 \u{b0}", 17.5),
            ("", 9.0),
        ] {
            let style = TextStyle::from((FAMILY, size).into_font());
            assert_eq!(
                cached.estimate_text_size(text, &style).expect("cached"),
                bitmap.estimate_text_size(text, &style).expect("plotters"),
                "{text:?} at {size}"
            );
        }
    }
}
