//! Flat shading's fill: tiny-skia paths of the triangles (and skirt halves), one fill per colour,
//! without anti-aliasing, in parallel across bands of rows.
//!
//! Each band is its own [`PixmapMut`] over the band's rows of the image, and each region that
//! reaches into a band is filled there with its corners moved up by the band's first row. The
//! bands are fixed ([`FLAT_BAND_ROWS`]), not one per thread, so the image is the same byte for
//! byte on any number of threads. Without anti-aliasing tiny-skia's scan converter takes a pixel
//! when its centre lies between an edge's left and right crossings, computed the same way for
//! both triangles that share the edge, so neighbours neither leave a crack nor fill a pixel twice
//! (tested below with a half-transparent paint, where a pixel filled twice would show).

use glam::Vec2;
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, PixmapMut, Transform};

use super::{Region, bin_by_band, for_each_band};

/// Rows per band of the flat fill. Larger than the per-pixel pass's bands: a triangle that
/// straddles two bands costs a second `fill_path`, and flat's cost is mostly per call.
pub const FLAT_BAND_ROWS: u32 = 64;

/// Whether the regions may be filled in any order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Order {
    /// The regions do not overlap: fill all regions of a colour with one call.
    Any,
    /// Later regions cover earlier ones (a back-to-front order): one fill per region, in order.
    AsGiven,
}

/// Fills every region with the opaque (`alpha` 255) or translucent 8-bit colour `colour_of`
/// gives it. Translucent paint blends over what is there, which only the tests use.
pub(super) fn fill_regions(
    pixmap: &mut Pixmap,
    regions: &[Region],
    colour_of: impl Fn(&Region) -> [u8; 3] + Sync,
    alpha: u8,
    order: Order,
) {
    let bins = bin_by_band(regions, pixmap.height(), FLAT_BAND_ROWS);
    for_each_band(pixmap, FLAT_BAND_ROWS, |band, target| {
        let rows = target.rows.end - target.rows.start;
        let Some(mut band_pixmap) = PixmapMut::from_bytes(target.data, target.width, rows) else {
            return; // unreachable: a band is at least one row of the image's width
        };
        let top = target.rows.start as f32;
        let mut paint = Paint {
            anti_alias: false,
            ..Paint::default()
        };
        let mut builder = PathBuilder::new();
        let bottom = target.rows.end as f32;
        // One fill per colour, not per region: the regions of a colour become the contours of
        // one path. They never overlap, so the non-zero rule fills each exactly as its own fill
        // would, and tiny-skia's cost is mostly per call (12,592 triangles of a 6,400-vertex
        // sphere have fewer than 500 distinct colours). Colours in first-seen order keep the
        // output deterministic.
        let mut groups: Vec<([u8; 3], Vec<u32>)> = Vec::new();
        let mut group_of = std::collections::HashMap::new();
        for &index in &bins[band] {
            let colour = colour_of(&regions[index as usize]);
            let group = match order {
                Order::Any => *group_of.entry(colour).or_insert_with(|| {
                    groups.push((colour, Vec::new()));
                    groups.len() - 1
                }),
                Order::AsGiven => {
                    groups.push((colour, Vec::new()));
                    groups.len() - 1
                }
            };
            groups[group].1.push(index);
        }
        for (colour, members) in &groups {
            for &index in members {
                let (corners, count) = clip_to_rows(regions[index as usize].corners, top, bottom);
                for (k, corner) in corners[..count].iter().enumerate() {
                    let (x, y) = (corner.x, corner.y - top);
                    if k == 0 {
                        builder.move_to(x, y);
                    } else {
                        builder.line_to(x, y);
                    }
                }
                builder.close();
            }
            let Some(path) = builder.finish() else {
                builder = PathBuilder::new();
                continue; // only degenerate (non-finite) regions: nothing to fill
            };
            let [r, g, b] = *colour;
            paint.set_color_rgba8(r, g, b, alpha);
            band_pixmap.fill_path(
                &path,
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
            builder = path.clear();
        }
    });
}

/// The triangle cut to the rows between `top` and `bottom`: at most five corners, in order.
///
/// tiny-skia would clip a path that crosses its pixmap's edge itself, but it computes where an
/// edge crosses from the edge's direction, so the two triangles sharing an edge (which run it in
/// opposite directions) could get crossing points a rounding error apart and leave a pixel
/// between them unfilled. Here the crossing is computed from the edge's end points in a fixed
/// order, so both get the same point and the path tiny-skia sees lies inside the band.
fn clip_to_rows(corners: [Vec2; 3], top: f32, bottom: f32) -> ([Vec2; 6], usize) {
    let mut out = [Vec2::ZERO; 6];
    let ys = corners.map(|c| c.y);
    if ys.iter().all(|y| (top..=bottom).contains(y)) {
        out[..3].copy_from_slice(&corners);
        return (out, 3);
    }
    let mut count = 0;
    for k in 0..3 {
        let (p, q) = (corners[k], corners[(k + 1) % 3]);
        if (top..=bottom).contains(&p.y) {
            out[count] = p;
            count += 1;
        }
        // Where p→q crosses the lines y = top and y = bottom, in the order it meets them.
        let lines = if p.y < q.y {
            [top, bottom]
        } else {
            [bottom, top]
        };
        for y in lines {
            if (p.y - y) * (q.y - y) < 0.0 {
                out[count] = crossing(p, q, y);
                count += 1;
            }
        }
    }
    (out, count)
}

/// The point of the segment pq at height y, the same whichever way round p and q are given.
fn crossing(p: Vec2, q: Vec2, y: f32) -> Vec2 {
    let (a, b) = if (p.y, p.x) < (q.y, q.x) {
        (p, q)
    } else {
        (q, p)
    };
    let (a, b) = (a.as_dvec2(), b.as_dvec2());
    let t = (y as f64 - a.y) / (b.y - a.y);
    Vec2::new((a.x + t * (b.x - a.x)) as f32, y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::sphere_mesh;
    use crate::raster::regions;
    use crate::scene::Scene;

    #[test]
    fn pixels_are_filled_once_across_triangles_skirts_and_bands() {
        // Half-transparent paint over a transparent image: a pixel filled once has alpha 128,
        // twice 192. Everything well inside the mesh's polygon must be filled, and a pixel may
        // be filled twice only where a mesh vertex sits within tiny-skia's 1/64 px snapping of
        // its centre (the one case its scan converter does not split: measured, one pixel at
        // 200 px / 400 vertices, none in the other cases here or at 1024 px / 6,400 vertices).
        // With opaque paint such a pixel takes one of the triangles meeting there, unseen.
        let mut doubled = 0;
        for (size, vertices) in [(256, 2000), (200, 400), (97, 60)] {
            let camera = Scene {
                size,
                ..Scene::default()
            }
            .camera();
            let mesh = sphere_mesh(vertices).unwrap();
            let mut pixmap = Pixmap::new(size, size).unwrap();
            let regions = regions(camera, &mesh);
            fill_regions(
                &mut pixmap,
                &regions,
                |r| [(r.triangle % 251) as u8, 0, 0],
                128,
                Order::Any,
            );
            let corners: Vec<Vec2> = mesh.positions.iter().map(|&p| camera.project(p)).collect();
            // Well inside the polygon of the n silhouette vertices on the unit circle.
            let n = mesh.silhouette.len() as f32;
            let inradius = (std::f32::consts::PI / n).cos() - 2.0 / camera.scale();
            let mut inside = 0;
            for j in 0..size {
                for i in 0..size {
                    let alpha = pixmap.pixel(i, j).unwrap().alpha();
                    let centre = Vec2::new(i as f32 + 0.5, j as f32 + 0.5);
                    if alpha != 0 && alpha != 128 {
                        let near = corners.iter().any(|&c| (c - centre).length() < 1.5 / 64.0);
                        assert!(
                            near,
                            "{size} px: ({i}, {j}) filled twice ({alpha}), no vertex"
                        );
                        doubled += 1;
                    }
                    if camera.pixel_centre(i, j).length() < inradius {
                        assert_ne!(alpha, 0, "{size} px: hole at ({i}, {j})");
                        inside += 1;
                    }
                }
            }
            assert!(
                inside > size * size / 2,
                "{size} px: only {inside} pixels inside"
            );
        }
        assert!(doubled <= 2, "{doubled} pixels filled twice");
    }

    #[test]
    fn clipping_to_rows_is_the_same_for_either_direction_of_an_edge() {
        let (p, q) = (
            Vec2::new(164.662_89, -0.122_856),
            Vec2::new(160.303_54, 5.972_404),
        );
        assert_eq!(crossing(p, q, 0.0), crossing(q, p, 0.0));
        // A triangle across both lines: five corners, all within the rows, in order.
        let tri = [
            Vec2::new(0.0, -4.0),
            Vec2::new(10.0, 30.0),
            Vec2::new(-6.0, 8.0),
        ];
        let (corners, count) = clip_to_rows(tri, 0.0, 16.0);
        assert_eq!(count, 5);
        assert!(corners[..count].iter().all(|c| (0.0..=16.0).contains(&c.y)));
        let area: f32 = (0..count)
            .map(|k| corners[k].perp_dot(corners[(k + 1) % count]))
            .sum();
        let original = (0..3)
            .map(|k| tri[k].perp_dot(tri[(k + 1) % 3]))
            .sum::<f32>();
        assert_eq!(area.signum(), original.signum(), "the winding is kept");
    }
}
