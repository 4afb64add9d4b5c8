//! Drawing a diagram's shapes into a pixmap with tiny-skia (the PNG path; [`crate::svg`] is the
//! other).

use glam::Vec2;
use tiny_skia::{
    FillRule, LineCap, LineJoin, Mask, Paint, Path, PathBuilder, Pixmap, StrokeDash, Transform,
};

use super::{Item, Rgba, Shape};
use crate::Error;

/// A tiny-skia path of an arc, as cubic Béziers of at most 90° each (radial error below
/// 0.03 % of the radius).
pub fn arc_path(builder: &mut PathBuilder, centre: Vec2, radius: f32, start: f32, end: f32) {
    let pieces = ((end - start).abs() / std::f32::consts::FRAC_PI_2)
        .ceil()
        .max(1.0) as usize;
    let step = (end - start) / pieces as f32;
    let k = 4.0 / 3.0 * (step / 4.0).tan();
    let at = |a: f32| centre + radius * Vec2::new(a.cos(), a.sin());
    let tangent = |a: f32| radius * Vec2::new(-a.sin(), a.cos());
    let p0 = at(start);
    builder.move_to(p0.x, p0.y);
    for i in 0..pieces {
        let (a0, a1) = (start + step * i as f32, start + step * (i + 1) as f32);
        let (c1, c2, p1) = (at(a0) + k * tangent(a0), at(a1) - k * tangent(a1), at(a1));
        builder.cubic_to(c1.x, c1.y, c2.x, c2.y, p1.x, p1.y);
    }
}

/// The tiny-skia path of a shape (`None` for text and images, drawn otherwise, or degenerate).
pub fn shape_path(shape: &Shape) -> Option<Path> {
    let mut builder = PathBuilder::new();
    match shape {
        Shape::Polyline { points, closed } => {
            let (first, rest) = points.split_first()?;
            builder.move_to(first.x, first.y);
            for p in rest {
                builder.line_to(p.x, p.y);
            }
            if *closed {
                builder.close();
            }
        }
        Shape::Arc {
            centre,
            radius,
            start,
            end,
        } => arc_path(&mut builder, *centre, *radius, *start, *end),
        Shape::Circle { centre, radius } => builder.push_circle(centre.x, centre.y, *radius),
        Shape::Text { outline, .. } | Shape::Path(outline) => return Some(outline.clone()),
        Shape::Image { .. } | Shape::Clip { .. } => return None,
    }
    builder.finish()
}

fn paint(colour: Rgba) -> Paint<'static> {
    let mut paint = Paint::default();
    let [r, g, b, a] = colour;
    paint.set_color_rgba8(r, g, b, a);
    paint.anti_alias = true;
    paint
}

/// Fills and strokes one item into `pixmap`; a clip whose mask cannot be allocated is
/// [`Error::OutOfMemory`], never a figure drawn without the clipped items.
pub fn render_item(pixmap: &mut Pixmap, item: &Item) -> Result<(), Error> {
    render_masked(pixmap, item, None)
}

/// [`render_item`] drawn only where `mask` (a clip) covers.
fn render_masked(pixmap: &mut Pixmap, item: &Item, mask: Option<&Mask>) -> Result<(), Error> {
    let identity = Transform::identity();
    if let Shape::Clip { clip, items } = &item.shape {
        let mut inner = crate::raster::try_mask(pixmap.width(), pixmap.height(), "clip mask")?;
        inner.fill_path(clip, FillRule::Winding, true, identity);
        if let Some(outer) = mask {
            // Nested clips: only where both cover (the mask's coverage times the outer's).
            let outer = outer.data();
            for (a, b) in inner.data_mut().iter_mut().zip(outer) {
                *a = ((*a as u16 * *b as u16 + 127) / 255) as u8;
            }
        }
        for item in items {
            render_masked(pixmap, item, Some(&inner))?;
        }
        return Ok(());
    }
    if let Shape::Image {
        pixmap: image,
        origin,
    } = &item.shape
    {
        let paint = tiny_skia::PixmapPaint::default();
        let (x, y) = (origin.x.round() as i32, origin.y.round() as i32);
        pixmap.draw_pixmap(x, y, image.as_ref(), &paint, identity, mask);
        return Ok(());
    }
    let Some(path) = shape_path(&item.shape) else {
        return Ok(());
    };
    if let Some(fill) = item.fill {
        pixmap.fill_path(&path, &paint(fill), FillRule::Winding, identity, mask);
    }
    if let Some(s) = item.stroke {
        let stroke = tiny_skia::Stroke {
            width: s.width,
            line_cap: if matches!(item.shape, Shape::Path(_)) {
                LineCap::Round
            } else {
                LineCap::Butt
            },
            line_join: LineJoin::Round,
            dash: s
                .dash
                .and_then(|[on, off]| StrokeDash::new(vec![on, off], 0.0)),
            ..tiny_skia::Stroke::default()
        };
        pixmap.stroke_path(&path, &paint(s.colour), &stroke, identity, mask);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_path_stays_on_the_circle() {
        let mut b = PathBuilder::new();
        arc_path(&mut b, Vec2::new(50.0, 50.0), 40.0, 0.3, 2.9);
        let path = b.finish().unwrap();
        for p in path.points() {
            // End points lie on the circle; control points lie outside it, never inside.
            assert!(p.distance(tiny_skia::Point::from_xy(50.0, 50.0)) >= 40.0 - 1e-3);
        }
        let last = path.points().last().unwrap();
        assert!((last.x - (50.0 + 40.0 * 2.9f32.cos())).abs() < 1e-3);
    }
}
