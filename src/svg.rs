//! SVG output: diagrams and flat-shaded renders as vector shapes, per-pixel renders as an
//! embedded PNG.
//!
//! Text is written as glyph outline paths (from [`crate::figure::text`], the same outlines the
//! PNG fills), not as `<text>` elements: an SVG with `<text font-family="DejaVu Sans">` looks
//! right only where that font is installed (resvg, browsers and PDF converters otherwise
//! substitute another font with other widths, and labels placed clear of the arrows would move
//! onto them). Outlines are self-contained; each carries the string in an `aria-label`.
//!
//! The SVG's coordinates are the PNG's pixels (`viewBox`), and its `width` and `height` are the
//! PNG's physical size (pixels ÷ dpi, in inches), so both print at the same size.
//!
//! Flat-shaded triangles are filled polygons clipped to the silhouette. Each is also stroked
//! 0.5 px wide in its own colour: anti-aliasing renderers otherwise let the background show
//! through every shared edge (each of two half-covered edge pixels blends with what is behind).

use std::fmt::Write;

use base64::Engine;
use glam::Vec2;
use tiny_skia::{Path, PathSegment};

use crate::diagram::{Drawing, Item, Rgba, Shape};
use crate::scene::{Background, Scene, ShadingMode};
use crate::{Error, Shader, output};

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

/// The opening `<svg>` tag and, for an opaque background, a rectangle filling the view.
fn header(width: u32, height: u32, dpi: f32, background: Background) -> String {
    // Six decimals, so the size a renderer derives from it scales the view by 1 ± 10⁻⁶.
    let inches = |px: u32| {
        let text = format!("{:.6}", px as f64 / dpi as f64);
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" \
         xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"{}in\" height=\"{}in\" \
         viewBox=\"0 0 {width} {height}\">\n",
        inches(width),
        inches(height)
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
        if let Some([on, off]) = s.dash {
            let _ = write!(out, " stroke-dasharray=\"{} {}\"", num(on), num(off));
        }
    }
    out
}

/// One item as an SVG element.
fn element(item: &Item) -> Result<String, Error> {
    let style = style(item);
    let point = |v: Vec2| format!("{} {}", num(v.x), num(v.y));
    Ok(match &item.shape {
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
        Shape::Text { text, outline } => format!(
            "<path aria-label=\"{}\" d=\"{}\"{style}/>",
            escape(text),
            path_data(outline)
        ),
        Shape::Image { pixmap, origin } => image(pixmap, *origin)?,
    })
}

/// An `<image>` holding `pixmap` as a base64 PNG, one image pixel per SVG unit.
fn image(pixmap: &tiny_skia::Pixmap, origin: Vec2) -> Result<String, Error> {
    let png = output::encode_png(pixmap, 96.0, output::PngCompression::Best)?;
    let data = base64::engine::general_purpose::STANDARD.encode(png);
    Ok(format!(
        "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" xlink:href=\"data:image/png;base64,{data}\"/>",
        num(origin.x),
        num(origin.y),
        pixmap.width(),
        pixmap.height()
    ))
}

/// A diagram as an SVG document.
pub fn drawing(drawing: &Drawing) -> Result<String, Error> {
    let mut out = header(
        drawing.width,
        drawing.height,
        drawing.dpi,
        drawing.background,
    );
    for item in &drawing.items {
        out += &element(item)?;
        out.push('\n');
    }
    out += "</svg>\n";
    Ok(out)
}

/// A rendered scene as an SVG document: flat shading as one polygon per triangle clipped to the
/// silhouette, the per-pixel modes as their PNG raster embedded in an `<image>`.
pub fn render(scene: &Scene) -> Result<String, Error> {
    scene.validate()?;
    // Polygons only where the top-down camera's projection is the picture: flat shading, seen
    // from above (an oblique view's hidden surfaces are the renderer's; it is embedded).
    if scene.shading != ShadingMode::Flat || crate::oblique::is_oblique(scene) {
        let pixmap = crate::render(scene)?;
        let mut out = header(scene.size, scene.size, scene.dpi, Background::Transparent);
        out += &image(&pixmap, Vec2::ZERO)?;
        out += "\n</svg>\n";
        return Ok(out);
    }
    let camera = scene.camera();
    let shaded = crate::object::shaded_mesh(scene, true)?;
    let mesh = &shaded.mesh;
    let shader = Shader::new(scene);
    let colours = crate::raster::flat_colours(mesh, &shaded.face_normals, &shader);
    let mut out = header(scene.size, scene.size, scene.dpi, scene.background);
    let outline: Vec<String> = mesh
        .silhouette_loop()
        .into_iter()
        .map(|v| {
            let p = camera.project(mesh.positions[v as usize]);
            format!("{} {}", num(p.x), num(p.y))
        })
        .collect();
    let _ = writeln!(
        out,
        "<defs><clipPath id=\"silhouette\"><polygon points=\"{}\"/></clipPath></defs>",
        outline.join(" ")
    );
    out += "<g clip-path=\"url(#silhouette)\" stroke-width=\"1\" stroke-linejoin=\"round\">\n";
    for (t, colour) in colours.iter().enumerate() {
        let corners = mesh.corners(t);
        let colour = hex(shader.encode(*colour));
        let points: Vec<String> = corners
            .iter()
            .map(|&c| {
                let p = camera.project(c);
                format!("{} {}", num(p.x), num(p.y))
            })
            .collect();
        let points = points.join(" ");
        let _ = writeln!(
            out,
            "<polygon points=\"{points}\" fill=\"{colour}\" stroke=\"{colour}\"/>"
        );
    }
    out += "</g>\n</svg>\n";
    Ok(out)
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
