//! PDF output: a [`Drawing`] (a diagram, or a figure's shapes from [`crate::figure::vector`]) as
//! one page of the figure's physical size, written with `krilla`.
//!
//! The page is `width ÷ dpi` by `height ÷ dpi` inches (in points, 72 to the inch), so
//! `\includegraphics{figure.pdf}` lands at the size `--dpi`/`--width-cm` asked for; the drawing's
//! pixel coordinates are scaled by 72 ÷ dpi. Shapes stay shapes: a flat panel's triangles are
//! one filled (and seam-stroked) path each, overlays are strokes and fills. Captions and labels are
//! real text, selectable and searchable: the bundled DejaVu Sans embedded (subset by krilla, with
//! a ToUnicode map), each glyph at the pen position the PNG's outline has it
//! (`crate::text::Line::glyphs`: same advances and kerning, no reshaping).
//! Per-pixel panels are images of their pixels, deflate-compressed (lossless).
//!
//! The same drawing always writes the same bytes: krilla writes no date or random id unless
//! given metadata, and none is given.

use krilla::Document;
use krilla::color::rgb;
use krilla::geom::{PathBuilder, Size, Transform};
use krilla::image::Image;
use krilla::num::NormalizedF32;
use krilla::page::PageSettings;
use krilla::paint::{Fill, FillRule, LineCap, LineJoin, Stroke, StrokeDash};
use krilla::surface::Surface;
use krilla::text::{Font, GlyphId, KrillaGlyph};
use tiny_skia::PathSegment;

use crate::Error;
use crate::diagram::render::shape_path;
use crate::diagram::{Drawing, Item, Rgba, Shape};

/// Points per inch.
const POINTS: f32 = 72.0;

/// The page size in points of a drawing `width`×`height` pixels at `dpi`.
pub fn page_size(width: u32, height: u32, dpi: f32) -> (f32, f32) {
    (width as f32 * POINTS / dpi, height as f32 * POINTS / dpi)
}

/// A drawing as a one-page PDF.
pub fn drawing(drawing: &Drawing) -> Result<Vec<u8>, Error> {
    let fail = |what: &str| Error::Encode(format!("PDF: {what}"));
    let (w, h) = page_size(drawing.width, drawing.height, drawing.dpi);
    let settings = PageSettings::from_wh(w, h).ok_or_else(|| fail("empty page"))?;
    let mut document = Document::new();
    {
        let mut page = document.start_page_with(settings);
        let mut surface = page.surface();
        let scale = POINTS / drawing.dpi;
        surface.push_transform(&Transform::from_scale(scale, scale));
        if let Some([r, g, b]) = drawing.background.rgb8() {
            let mut builder = PathBuilder::new();
            let rect = krilla::geom::Rect::from_xywh(
                0.0,
                0.0,
                drawing.width as f32,
                drawing.height as f32,
            )
            .ok_or_else(|| fail("empty page"))?;
            builder.push_rect(rect);
            if let Some(path) = builder.finish() {
                surface.set_fill(Some(fill([r, g, b, 255])));
                surface.set_stroke(None);
                surface.draw_path(&path);
            }
        }
        let font = Font::new(crate::text::font_data().into(), 0)
            .ok_or_else(|| fail("the bundled font does not load"))?;
        for item in &drawing.items {
            draw(&mut surface, item, &font);
        }
        surface.pop();
        surface.finish();
        page.finish();
    }
    document
        .finish()
        .map_err(|e| Error::Encode(format!("PDF: {e:?}")))
}

fn fill([r, g, b, a]: Rgba) -> Fill {
    Fill {
        paint: rgb::Color::new(r, g, b).into(),
        opacity: NormalizedF32::new(a as f32 / 255.0).unwrap_or(NormalizedF32::ONE),
        rule: FillRule::NonZero,
    }
}

/// A tiny-skia path as a krilla path.
fn path(path: &tiny_skia::Path) -> Option<krilla::geom::Path> {
    let mut b = PathBuilder::new();
    for segment in path.segments() {
        match segment {
            PathSegment::MoveTo(p) => b.move_to(p.x, p.y),
            PathSegment::LineTo(p) => b.line_to(p.x, p.y),
            PathSegment::QuadTo(c, p) => b.quad_to(c.x, c.y, p.x, p.y),
            PathSegment::CubicTo(c1, c2, p) => b.cubic_to(c1.x, c1.y, c2.x, c2.y, p.x, p.y),
            PathSegment::Close => b.close(),
        }
    }
    b.finish()
}

/// Draws one item: fill and stroke in one path operation, a clip around its items, an image.
fn draw(surface: &mut Surface, item: &Item, font: &Font) {
    match &item.shape {
        Shape::Clip { clip, items } => {
            let Some(clip) = path(clip) else { return };
            surface.push_clip_path(&clip, &FillRule::NonZero);
            for item in items {
                draw(surface, item, font);
            }
            surface.pop();
        }
        Shape::Image { pixmap, origin } => {
            let mut rgba = Vec::with_capacity(pixmap.data().len());
            for p in pixmap.pixels() {
                let c = p.demultiply();
                rgba.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
            }
            let image = Image::from_rgba8(rgba, pixmap.width(), pixmap.height());
            let Some(size) = Size::from_wh(pixmap.width() as f32, pixmap.height() as f32) else {
                return;
            };
            surface.push_transform(&Transform::from_translate(origin.x, origin.y));
            surface.draw_image(image, size);
            surface.pop();
        }
        Shape::Text { line, .. } => {
            let glyphs: Vec<KrillaGlyph> = line
                .glyphs()
                .into_iter()
                .map(|g| {
                    KrillaGlyph::new(
                        GlyphId::new(u32::from(g.id)),
                        g.advance,
                        0.0,
                        0.0,
                        0.0,
                        g.range,
                        None,
                    )
                })
                .collect();
            surface.set_fill(item.fill.map(fill));
            surface.set_stroke(None);
            let (x, y) = line.pen;
            let (sin, cos) = line.rotation.to_radians().sin_cos();
            // Turned about the pen: translate(pen) · rotate · translate(−pen).
            surface.push_transform(&Transform::from_row(
                cos,
                sin,
                -sin,
                cos,
                x - cos * x + sin * y,
                y - sin * x - cos * y,
            ));
            surface.draw_glyphs(
                krilla::geom::Point::from_xy(x, y),
                &glyphs,
                font.clone(),
                &line.text,
                line.size,
                false,
            );
            surface.pop();
        }
        shape => {
            let Some(p) = shape_path(shape).as_ref().and_then(path) else {
                return;
            };
            surface.set_fill(item.fill.map(fill));
            surface.set_stroke(item.stroke.map(|s| {
                let [r, g, b, a] = s.colour;
                let round = matches!(shape, Shape::Path(_));
                Stroke {
                    paint: rgb::Color::new(r, g, b).into(),
                    width: s.width,
                    miter_limit: 4.0,
                    line_cap: if round { LineCap::Round } else { LineCap::Butt },
                    line_join: LineJoin::Round,
                    opacity: NormalizedF32::new(a as f32 / 255.0).unwrap_or(NormalizedF32::ONE),
                    dash: s.dash.map(|[on, off]| StrokeDash {
                        array: vec![on, off],
                        offset: 0.0,
                    }),
                }
            }));
            if item.fill.is_some() || item.stroke.is_some() {
                surface.draw_path(&p);
            }
        }
    }
}
