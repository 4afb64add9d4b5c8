//! Anti-aliased caption text for figures.
//!
//! Text is set in DejaVu Sans (bundled under `assets/fonts/`, Bitstream Vera /
//! Arev licence in `LICENSE-DejaVu.txt`), which covers the symbols the lecture
//! uses (`θ = 45°, N·L = 0.71`, `²`, `−`, `≈`). Glyph outlines are read with
//! `ttf-parser` and turned into one [`tiny_skia::Path`] per string, so captions
//! are ordinary anti-aliased fills and the same path could be written to SVG.
//!
//! Layout is a single line, left to right, using horizontal advances and the
//! font's `kern` table; there is no shaping, hinting or line breaking. Sizes are
//! the em size in pixels; use [`points_to_pixels`] to size text in points so a
//! caption reads the same at any dpi. Coordinates are pixels with y pointing
//! down, like the pixmap.

use std::sync::LazyLock;

use tiny_skia::{Color, FillRule, Paint, Path, PathBuilder, Pixmap, Rect, Transform};
use ttf_parser::{Face, GlyphId, OutlineBuilder};

/// The bundled font file.
static FONT_DATA: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// The bundled font, parsed once on first use.
static FACE: LazyLock<Face<'static>> =
    LazyLock::new(|| Face::parse(FONT_DATA, 0).expect("bundled DejaVuSans.ttf must parse"));

/// Converts a size in typographic points (1/72 inch) to pixels at `dpi`.
pub fn points_to_pixels(points: f32, dpi: f32) -> f32 {
    points * dpi / 72.0
}

/// Which point of a string's layout box is placed at the given `(x, y)`.
///
/// The layout box spans the advance width horizontally and the font's ascent
/// above / descent below the baseline vertically, so it is the same height for
/// every string of one size and captions never jitter with their content.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// Top-left corner of the box.
    TopLeft,
    /// Middle of the top edge (a label below a point).
    TopCentre,
    /// Centre of the box (centred captions).
    Centre,
    /// Middle of the left edge (a label to the right of a point).
    CentreLeft,
    /// Middle of the right edge (a label to the left of a point).
    CentreRight,
    /// Start of the baseline.
    BaselineLeft,
    /// Middle of the baseline.
    BaselineCentre,
    /// Middle of the bottom edge (a label above a point).
    BottomCentre,
}

/// Size of a laid-out string, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextMetrics {
    /// Sum of advances and kerning: the layout box's width.
    pub width: f32,
    /// Font ascent above the baseline (positive).
    pub ascent: f32,
    /// Font descent below the baseline (positive).
    pub descent: f32,
    /// `ascent + descent`: the layout box's height.
    pub height: f32,
    /// Tight bounds of the glyph outlines relative to the pen origin (start of
    /// the baseline, y down), or `None` if nothing would be drawn.
    pub ink: Option<Rect>,
}

/// Glyphs of `text` with their pen x positions, and the total advance, in font units.
fn layout(face: &Face, text: &str) -> (Vec<(GlyphId, f32)>, f32) {
    let mut glyphs = Vec::with_capacity(text.len());
    let mut pen = 0.0;
    let mut prev: Option<GlyphId> = None;
    for ch in text.chars().filter(|c| !c.is_control()) {
        let gid = face.glyph_index(ch).unwrap_or(GlyphId(0));
        if let Some(left) = prev {
            pen += kerning(face, left, gid);
        }
        glyphs.push((gid, pen));
        pen += f32::from(face.glyph_hor_advance(gid).unwrap_or(0));
        prev = Some(gid);
    }
    (glyphs, pen)
}

/// Horizontal kerning between two glyphs from the `kern` table, in font units.
fn kerning(face: &Face, left: GlyphId, right: GlyphId) -> f32 {
    let tables = face.tables().kern.into_iter().flat_map(|k| k.subtables);
    tables
        .filter(|s| s.horizontal && !s.variable && !s.has_cross_stream)
        .filter_map(|s| s.glyphs_kerning(left, right))
        .map(f32::from)
        .sum()
}

/// Measures `text` set at `size_px` pixels per em.
pub fn measure(text: &str, size_px: f32) -> TextMetrics {
    let face = &*FACE;
    let scale = size_px / f32::from(face.units_per_em());
    let (glyphs, advance) = layout(face, text);
    let glyph_ink = |&(gid, pen): &(GlyphId, f32)| {
        let b = face.glyph_bounding_box(gid)?;
        let (x0, x1) = (pen + f32::from(b.x_min), pen + f32::from(b.x_max));
        Rect::from_ltrb(x0, -f32::from(b.y_max), x1, -f32::from(b.y_min))
    };
    let ink = glyphs
        .iter()
        .filter_map(glyph_ink)
        .reduce(|a, b| a.join(&b).unwrap_or(a));
    let ink = ink.and_then(|r| r.transform(Transform::from_scale(scale, scale)));
    TextMetrics {
        ink,
        ..box_metrics(face, advance, scale)
    }
}

/// The layout box of a line `advance` font units long at `scale` pixels per font unit (no ink).
fn box_metrics(face: &Face, advance: f32, scale: f32) -> TextMetrics {
    let ascent = f32::from(face.ascender()) * scale;
    let descent = -f32::from(face.descender()) * scale;
    TextMetrics {
        width: advance * scale,
        ascent,
        descent,
        height: ascent + descent,
        ink: None,
    }
}

/// Pen origin (start of the baseline) for a box of size `m` anchored at `(x, y)`.
///
/// The baseline is rounded to a whole pixel so that horizontal edges on the
/// baseline are crisp and a caption renders identically wherever it is placed.
fn origin(m: &TextMetrics, x: f32, y: f32, anchor: Anchor) -> (f32, f32) {
    use Anchor::*;
    let fx = match anchor {
        TopLeft | CentreLeft | BaselineLeft => 0.0,
        TopCentre | Centre | BaselineCentre | BottomCentre => 0.5,
        CentreRight => 1.0,
    };
    let baseline = match anchor {
        TopLeft | TopCentre => y + m.ascent,
        Centre | CentreLeft | CentreRight => y + 0.5 * (m.ascent - m.descent),
        BaselineLeft | BaselineCentre => y,
        BottomCentre => y - m.descent,
    };
    (x - fx * m.width, baseline.round())
}

/// Collects glyph outlines, in font units (y up) shifted by the pen position `x`.
struct Outline(PathBuilder, f32);

impl OutlineBuilder for Outline {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.move_to(self.1 + x, y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.0.line_to(self.1 + x, y);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.0.quad_to(self.1 + x1, y1, self.1 + x, y);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let d = self.1;
        self.0.cubic_to(d + x1, y1, d + x2, y2, d + x, y);
    }
    fn close(&mut self) {
        self.0.close();
    }
}

/// A line of text set in the bundled font: the string, its em size and where its pen starts (the
/// start of the baseline), in pixels. The PNG fills its [`Line::outline`]; the PDF writes its
/// [`Line::glyphs`] as text in the embedded font at the same places, so both set the same line.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// What the line says.
    pub text: String,
    /// The em size in pixels.
    pub size: f32,
    /// The start of the baseline, pixels (y down).
    pub pen: (f32, f32),
    /// The baseline's angle, degrees clockwise on screen about the pen (0: left to right; −90:
    /// a vertical axis's label, read from bottom to top).
    pub rotation: f32,
}

/// One glyph of a [`Line`]: its id in the bundled font, how far the next glyph's pen is (in
/// ems: advance plus kerning) and the bytes of the line's text it stands for.
#[derive(Clone, Debug, PartialEq)]
pub struct Glyph {
    /// The glyph id in [`font_data`].
    pub id: u16,
    /// The pen's advance to the next glyph, in ems.
    pub advance: f32,
    /// Which bytes of the text the glyph shows.
    pub range: std::ops::Range<usize>,
}

/// The bundled font file's bytes (what the PDF embeds).
pub fn font_data() -> &'static [u8] {
    FONT_DATA
}

/// `text` at `size_px` pixels per em, with the layout box's `anchor` point at `(x, y)`.
pub fn line(text: &str, size_px: f32, x: f32, y: f32, anchor: Anchor) -> Line {
    let face = &*FACE;
    let scale = size_px / f32::from(face.units_per_em());
    let (_, advance) = layout(face, text);
    Line {
        text: text.to_string(),
        size: size_px,
        pen: origin(&box_metrics(face, advance, scale), x, y, anchor),
        rotation: 0.0,
    }
}

impl Line {
    /// The glyph outlines, in pixels; `None` if nothing would be drawn (empty or all-space
    /// text).
    pub fn outline(&self) -> Option<Path> {
        let face = &*FACE;
        let scale = self.size / f32::from(face.units_per_em());
        let (glyphs, _) = layout(face, &self.text);
        let mut out = Outline(PathBuilder::new(), 0.0);
        for (gid, pen) in glyphs {
            out.1 = pen;
            face.outline_glyph(gid, &mut out);
        }
        // Font units (y up) to pixels (y down), origin on the baseline.
        let (ox, oy) = self.pen;
        let turn = Transform::from_rotate_at(self.rotation, ox, oy);
        out.0
            .finish()?
            .transform(Transform::from_row(scale, 0.0, 0.0, -scale, ox, oy).post_concat(turn))
    }

    /// The glyphs, placed as [`Line::outline`] places them (advances and `kern` pairs).
    pub fn glyphs(&self) -> Vec<Glyph> {
        let face = &*FACE;
        let em = f32::from(face.units_per_em());
        let (glyphs, advance) = layout(face, &self.text);
        let ranges = self
            .text
            .char_indices()
            .filter(|(_, c)| !c.is_control())
            .map(|(i, c)| i..i + c.len_utf8());
        let next_pens = glyphs.iter().skip(1).map(|g| g.1).chain([advance]);
        glyphs
            .iter()
            .zip(next_pens)
            .zip(ranges)
            .map(|((&(gid, pen), next), range)| Glyph {
                id: gid.0,
                advance: (next - pen) / em,
                range,
            })
            .collect()
    }
}

/// Outlines of `text` at `size_px` pixels per em, with the layout box's
/// `anchor` point at `(x, y)`. Returns `None` if nothing would be drawn
/// (empty or all-space text).
pub fn text_path(text: &str, size_px: f32, x: f32, y: f32, anchor: Anchor) -> Option<Path> {
    line(text, size_px, x, y, anchor).outline()
}

/// Fills `text` in `colour` (anti-aliased, non-zero winding) into `pixmap`;
/// arguments as for [`text_path`].
pub fn draw_text(
    pixmap: &mut Pixmap,
    text: &str,
    size_px: f32,
    x: f32,
    y: f32,
    anchor: Anchor,
    colour: Color,
) {
    if let Some(path) = text_path(text, size_px, x, y, anchor) {
        let mut paint = Paint::default();
        paint.set_color(colour);
        paint.anti_alias = true;
        let ts = Transform::identity();
        pixmap.fill_path(&path, &paint, FillRule::Winding, ts, None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Draws black `text` into a 320×80 pixmap filled with `bg`.
    fn render(text: &str, size: f32, (x, y): (f32, f32), a: Anchor, bg: Color) -> Pixmap {
        let mut p = Pixmap::new(320, 80).unwrap();
        p.fill(bg);
        draw_text(&mut p, text, size, x, y, a, Color::BLACK);
        p
    }

    /// Bounds of the pixels darker than white (whole pixels, so right/bottom exclusive).
    fn dark_box(p: &Pixmap) -> Rect {
        let (mut b, w) = ([f32::MAX, f32::MAX, 0.0, 0.0], p.width() as usize);
        for (i, _) in p.pixels().iter().enumerate().filter(|(_, c)| c.red() < 250) {
            let (x, y) = ((i % w) as f32, (i / w) as f32);
            (b[0], b[1]) = (b[0].min(x), b[1].min(y));
            (b[2], b[3]) = (b[2].max(x + 1.0), b[3].max(y + 1.0));
        }
        Rect::from_ltrb(b[0], b[1], b[2], b[3]).expect("something was drawn")
    }

    #[test]
    fn width_grows_with_length_and_scales_linearly() {
        let (short, long) = (measure("Phong", 20.0), measure("Phong shading", 20.0));
        assert!(short.width > 0.0 && long.width > short.width + 50.0);
        let (a, b) = (measure("N·L = 0.71", 12.0), measure("N·L = 0.71", 36.0));
        assert!((b.width - 3.0 * a.width).abs() < 1e-3, "{a:?} {b:?}");
        assert!((b.height - 3.0 * a.height).abs() < 1e-3 && a.ascent > a.descent);
        assert!(a.descent > 0.0 && measure("", 12.0).width == 0.0);
        assert!(measure(" ", 12.0).ink.is_none());
        assert!(text_path("  ", 12.0, 0.0, 0.0, Anchor::TopLeft).is_none());
    }

    #[test]
    fn kerning_tightens_av() {
        let g = |c| FACE.glyph_index(c).unwrap();
        let adv = |c| f32::from(FACE.glyph_hor_advance(g(c)).unwrap());
        let kern = kerning(&FACE, g('A'), g('V'));
        assert!(kern < -50.0, "{kern}");
        // DejaVu Sans has 2048 units per em, so at 2048 px one unit is one pixel.
        assert_eq!(measure("AV", 2048.0).width, adv('A') + adv('V') + kern);
    }

    #[test]
    fn ink_stays_inside_measured_box() {
        let (size, x, y, text) = (32.0, 20.3, 15.6, "Phong shading");
        let dark = dark_box(&render(text, size, (x, y), Anchor::TopLeft, Color::WHITE));
        let m = measure(text, size);
        let (ox, oy) = origin(&m, x, y, Anchor::TopLeft);
        assert!(
            (oy - m.ascent - y).abs() <= 0.5,
            "baseline off by more than rounding"
        );
        let layout = [ox, oy - m.ascent, ox + m.width, oy + m.descent];
        let (ink, pen) = (m.ink.unwrap(), [ox, oy, ox, oy]);
        let ink = [ink.left(), ink.top(), ink.right(), ink.bottom()];
        let drawn = [dark.left(), dark.top(), dark.right(), dark.bottom()];
        for (i, d) in drawn.into_iter().enumerate() {
            let outside = if i < 2 { layout[i] - d } else { d - layout[i] };
            assert!(outside <= 1.0, "edge {i}: {drawn:?} vs {layout:?}");
            let err = d - pen[i] - ink[i];
            assert!(err.abs() <= 1.5, "edge {i}: {drawn:?} vs {ink:?}");
        }
        // "g" descends below the baseline; "P" and "h" rise to about cap height;
        // ink spans the advance box but for small side bearings.
        assert!(dark.bottom() > oy + 0.15 * size && dark.top() < oy - 0.7 * size);
        assert!(dark.left() - ox < 0.15 * size && layout[2] - dark.right() < 0.15 * size);
    }

    #[test]
    fn lecture_symbols_have_outlines() {
        for ch in ['θ', '°', '·', '²', '−', '≈'] {
            assert!(FACE.glyph_index(ch).is_some_and(|g| g.0 != 0), "{ch}");
            let path = text_path(&ch.to_string(), 40.0, 0.0, 0.0, Anchor::TopLeft);
            let b = path.expect("outline").bounds();
            assert!(b.width() > 2.0 && b.height() > 2.0, "{ch}: {b:?}");
        }
    }

    #[test]
    fn anchors_place_the_box() {
        let (size, x, y) = (40.0, 100.0, 60.0);
        let bounds = |a| text_path("H", size, x, y, a).unwrap().bounds();
        let b = bounds(Anchor::BaselineCentre);
        assert!((b.bottom() - y).abs() < 0.01 && (b.left() + b.right() - 2.0 * x).abs() < 1.0);
        let m = measure("H", size);
        let c = bounds(Anchor::Centre).bottom() - (y + 0.5 * (m.ascent - m.descent));
        assert!(c.abs() <= 0.5, "{c}");
        let r = bounds(Anchor::CentreRight).right();
        assert!(r < x && r > x - 0.2 * size, "{r}");
    }

    #[test]
    fn edges_are_anti_aliased() {
        let bg = Color::TRANSPARENT;
        let p = render("θ = 45°", 24.0, (100.0, 30.0), Anchor::Centre, bg);
        let alphas: Vec<u8> = p.pixels().iter().map(|c| c.alpha()).collect();
        let partial = alphas.iter().filter(|&&a| a > 0 && a < 255).count();
        assert!(partial > 50 && alphas.contains(&255), "partial {partial}");
        assert_eq!(points_to_pixels(12.0, 300.0), 50.0);
        assert_eq!(points_to_pixels(72.0, 96.0), 96.0);
    }
}
