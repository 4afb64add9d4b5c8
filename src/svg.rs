//! SVG output: any [`Drawing`] (a diagram, or a figure laid out by [`crate::figure::vector`]) as
//! vector shapes, per-pixel panels as embedded PNGs, encoded at the figure's PNG setting
//! (`--png`) and on every core, one image a task.
//!
//! Text is written as glyph outline paths (from `crate::text`, the same outlines the
//! PNG fills), not as `<text>` elements: an SVG with `<text font-family="DejaVu Sans">` looks
//! right only where that font is installed (resvg, browsers and PDF converters otherwise
//! substitute another font with other widths, and labels placed clear of the arrows would move
//! onto them). Outlines are self-contained; each carries the string in an `aria-label`.
//!
//! The SVG's coordinates are the PNG's pixels (`viewBox`), and its `width` and `height` are the
//! PNG's physical size in millimetres (pixels ÷ dpi × 25.4), so both print at the same size.

use std::fmt::Write;

use base64::Engine;
use glam::Vec2;
use tiny_skia::{Path, PathSegment};

use crate::diagram::{Drawing, Item, Rgba, Shape};
use crate::figure::{Figure, Overlays, vector};
use crate::output::PngCompression;
use crate::scene::{Background, Scene};
use crate::{Error, output};

/// A number as SVG text: at most three decimals, without trailing zeros.
fn num(v: f32) -> String {
    let text = format!("{:.3}", v);
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}

fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A length in millimetres for `width`/`height`: five decimals, so the size a renderer derives
/// from it scales the view by 1 ± 10⁻⁶.
pub fn millimetres(px: u32, dpi: f32) -> String {
    let text = format!("{:.5}", px as f64 / dpi as f64 * 25.4);
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The opening `<svg>` tag and, for an opaque background, a rectangle filling the view.
fn header(width: u32, height: u32, dpi: f32, background: Background) -> String {
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" \
         xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"{}mm\" height=\"{}mm\" \
         viewBox=\"0 0 {width} {height}\">\n",
        millimetres(width, dpi),
        millimetres(height, dpi)
    );
    if let Some(rgb) = background.rgb8() {
        let fill = hex(rgb);
        let _ = writeln!(
            out,
            "<rect width=\"{width}\" height=\"{height}\" fill=\"{fill}\"/>"
        );
    }
    out
}

/// SVG path data of a tiny-skia path.
fn path_data(path: &Path) -> String {
    let mut d = String::new();
    let p = |pt: tiny_skia::Point| format!("{} {}", num(pt.x), num(pt.y));
    for segment in path.segments() {
        let _ = match segment {
            PathSegment::MoveTo(a) => write!(d, "M{}", p(a)),
            PathSegment::LineTo(a) => write!(d, "L{}", p(a)),
            PathSegment::QuadTo(a, b) => write!(d, "Q{} {}", p(a), p(b)),
            PathSegment::CubicTo(a, b, c) => write!(d, "C{} {} {}", p(a), p(b), p(c)),
            PathSegment::Close => write!(d, "Z"),
        };
    }
    d
}

/// `fill`/`stroke` attributes of an item.
fn style(item: &Item) -> String {
    let colour = |[r, g, b, a]: Rgba, what: &str| {
        let mut s = format!(" {what}=\"{}\"", hex([r, g, b]));
        if a < 255 {
            let _ = write!(s, " {what}-opacity=\"{}\"", num(a as f32 / 255.0));
        }
        s
    };
    let mut out = item
        .fill
        .map_or(" fill=\"none\"".into(), |f| colour(f, "fill"));
    if let Some(s) = item.stroke {
        out += &colour(s.colour, "stroke");
        let _ = write!(
            out,
            " stroke-width=\"{}\" stroke-linejoin=\"round\"",
            num(s.width)
        );
        if matches!(item.shape, Shape::Path(_)) {
            out += " stroke-linecap=\"round\"";
        }
        if let Some([on, off]) = s.dash {
            let _ = write!(out, " stroke-dasharray=\"{} {}\"", num(on), num(off));
        }
    }
    out
}

/// One item as SVG elements, appended to `out`; `clips` counts the clip paths written so far
/// (their ids), `images` holds the `<image>` elements of the drawing's images, in the order
/// they are met.
fn element(
    out: &mut String,
    item: &Item,
    clips: &mut usize,
    images: &mut impl Iterator<Item = String>,
) -> Result<(), Error> {
    if let Shape::Clip { clip, items } = &item.shape {
        *clips += 1;
        let id = format!("clip{clips}");
        let _ = writeln!(
            out,
            "<clipPath id=\"{id}\"><path d=\"{}\"/></clipPath><g clip-path=\"url(#{id})\">",
            path_data(clip)
        );
        for item in items {
            element(out, item, clips, images)?;
        }
        out.push_str("</g>\n");
        return Ok(());
    }
    let style = style(item);
    let point = |v: Vec2| format!("{} {}", num(v.x), num(v.y));
    let text = match &item.shape {
        Shape::Polyline { points, closed } => {
            let tag = if *closed { "polygon" } else { "polyline" };
            let list: Vec<String> = points.iter().map(|&v| point(v)).collect();
            format!("<{tag} points=\"{}\"{style}/>", list.join(" "))
        }
        Shape::Arc {
            centre,
            radius,
            start,
            end,
        } => {
            let at = |a: f32| *centre + *radius * Vec2::new(a.cos(), a.sin());
            let large = u8::from((end - start).abs() > std::f32::consts::PI);
            let sweep = u8::from(end > start);
            let r = num(*radius);
            let (from, to) = (point(at(*start)), point(at(*end)));
            format!("<path d=\"M{from} A{r} {r} 0 {large} {sweep} {to}\"{style}/>")
        }
        Shape::Circle { centre, radius } => format!(
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{style}/>",
            num(centre.x),
            num(centre.y),
            num(*radius)
        ),
        Shape::Text { line, outline } => format!(
            "<path aria-label=\"{}\" d=\"{}\"{style}/>",
            escape(&line.text),
            path_data(outline)
        ),
        Shape::Path(path) => format!("<path d=\"{}\"{style}/>", path_data(path)),
        Shape::Image { .. } => images
            .next()
            .ok_or_else(|| Error::Encode("SVG: an image was not encoded".into()))?,
        Shape::Clip { .. } => unreachable!("handled above"),
    };
    out.push_str(&text);
    out.push('\n');
    Ok(())
}

/// Every image of `items` (inside clips too), in the order [`element`] meets them.
fn images_of<'a>(items: &'a [Item], out: &mut Vec<(&'a tiny_skia::Pixmap, Vec2)>) {
    for item in items {
        match &item.shape {
            Shape::Clip { items, .. } => images_of(items, out),
            Shape::Image { pixmap, origin } => out.push((pixmap, *origin)),
            _ => {}
        }
    }
}

/// An `<image>` holding `pixmap` as a base64 PNG at `png`'s setting, one image pixel per SVG
/// unit.
fn image(pixmap: &tiny_skia::Pixmap, origin: Vec2, png: PngCompression) -> Result<String, Error> {
    let png = output::encode_png(pixmap, 96.0, png)?;
    let data = base64::engine::general_purpose::STANDARD.encode(png);
    Ok(format!(
        "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" xlink:href=\"data:image/png;base64,{data}\"/>",
        num(origin.x),
        num(origin.y),
        pixmap.width(),
        pixmap.height()
    ))
}

/// A drawing (a diagram, or a figure's shapes) as an SVG document, its images embedded as PNGs
/// at `png`'s setting. The images are encoded first, in parallel (a sweep's sheet holds one a
/// panel); the document is the same on any number of threads.
pub fn drawing(drawing: &Drawing, png: PngCompression) -> Result<String, Error> {
    use rayon::prelude::*;

    let mut images = Vec::new();
    images_of(&drawing.items, &mut images);
    let images: Vec<String> = images
        .par_iter()
        .map(|&(pixmap, origin)| image(pixmap, origin, png))
        .collect::<Result<_, _>>()?;
    let mut images = images.into_iter();
    let mut out = header(
        drawing.width,
        drawing.height,
        drawing.dpi,
        drawing.background,
    );
    let mut clips = 0;
    for item in &drawing.items {
        element(&mut out, item, &mut clips, &mut images)?;
    }
    out += "</svg>\n";
    Ok(out)
}

/// A figure as an SVG document, laid out as its PNG, its per-pixel panels at `png`'s setting.
pub fn figure(figure: &Figure, png: PngCompression) -> Result<String, Error> {
    drawing(&vector::figure(figure)?, png)
}

/// One scene with its overlays as an SVG document of the scene's size: flat shading as one
/// polygon per triangle clipped to the silhouette, the per-pixel modes as their PNG raster at
/// `png`'s setting.
pub fn render_with(
    scene: &Scene,
    overlays: Overlays,
    png: PngCompression,
) -> Result<String, Error> {
    drawing(&vector::render(scene, overlays)?, png)
}

/// [`render_with`] without overlays, at the default PNG setting.
pub fn render(scene: &Scene) -> Result<String, Error> {
    render_with(scene, Overlays::default(), PngCompression::default())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_escapes() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-0.0001), "0");
        assert_eq!(num(2.12345), "2.123");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
