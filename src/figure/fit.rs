//! Panels that fit their content: a wide shape (the ellipsoid, the oblique terrain) gets a panel
//! as tall as its projection plus the sphere's margins, instead of a square that is 40 % empty.
//!
//! The camera stays the square one of the framing contract (the sphere's silhouette has radius
//! 0.45·size in a size × size image); a panel is rendered square and then cut to the rows the
//! shapes of the figure cover, plus 0.05·size above and below, the sphere's own margin. Every
//! panel of a figure is cut to the same rows (the union of their shapes), so a row of panels
//! stays level. A panel with the light arrow keeps its square: the arrow's tail may sit anywhere
//! up to the frame's edge.

use glam::DVec2;

use crate::Scene;
use crate::figure::Panel;
use crate::geometry::view::ViewTransform;
use crate::object::{self, Object};

/// The sphere's margin above and below its silhouette, as a fraction of the panel side.
const MARGIN: f32 = 0.05;

/// The vertical extent of the scene's shape in the camera's world units (y up; the unit sphere
/// spans −1 to 1): exact for the sphere and the ellipsoid, sampled on a 65 × 65 grid for an
/// oblique terrain (whose samples between grid points lie within the margin).
pub fn shape_rows(scene: &Scene) -> (f32, f32) {
    match &scene.object {
        Object::Ellipsoid { scale, .. } if scene.view().is_top_down() => {
            let b = object::fitted(*scale).y;
            (-b, b)
        }
        // From the side: the outline's half-height, |S·up| (S the semi-axes as drawn).
        Object::Ellipsoid { scale, .. } => {
            let axes = object::fitted_in(*scale, scene.view()).as_dvec3();
            let up = scene.view().basis()[1];
            let b = (up * axes).length() as f32;
            (-b, b)
        }
        Object::Terrain { .. } if crate::oblique::is_oblique(scene) => {
            let Some(terrain) = object::terrain_of(&scene.object) else {
                return (-1.0, 1.0);
            };
            let view = ViewTransform::of_terrain(scene.view(), &terrain);
            let n = 65;
            let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
            for j in 0..n {
                for i in 0..n {
                    let p = DVec2::new(i as f64, j as f64) * (2.0 / (n - 1) as f64) - 1.0;
                    let y = view.apply(terrain.point(p)).y;
                    lo = lo.min(y);
                    hi = hi.max(y);
                }
            }
            (lo.max(-1.0), hi.min(1.0))
        }
        _ => (-1.0, 1.0),
    }
}

/// The rows (first, count) of a `side`-pixel square panel that every panel of the figure is cut
/// to; the whole square when any panel draws the light arrow.
pub fn panel_rows(panels: &[Panel], light_arrow: bool, side: u32) -> (u32, u32) {
    if panels.is_empty() {
        return (0, side);
    }
    rows_of(extent(panels), light_arrow, side)
}

/// The vertical extent (world units, y up) that covers the shapes of all `panels`.
pub fn extent(panels: &[Panel]) -> (f32, f32) {
    panels
        .iter()
        .map(|p| shape_rows(&p.scene))
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), (lo, hi)| {
            (a.min(lo), b.max(hi))
        })
}

/// The rows (first, count) of a `side`-pixel square panel that show the world rows `lo..hi`
/// plus the sphere's margins; the whole square when a panel draws the light arrow.
pub fn rows_of((lo, hi): (f32, f32), light_arrow: bool, side: u32) -> (u32, u32) {
    if light_arrow || !(lo.is_finite() && hi.is_finite()) || lo > hi {
        return (0, side);
    }
    // camera.project: row = side/2 − y·0.45·side.
    let s = side as f32;
    let top = (0.5 * s - hi * 0.45 * s - MARGIN * s).floor().max(0.0) as u32;
    let bottom = (0.5 * s - lo * 0.45 * s + MARGIN * s).ceil().min(s) as u32;
    (top, bottom.saturating_sub(top).max(1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn the_sphere_keeps_its_square_and_the_ellipsoid_loses_its_empty_rows() {
        let sphere = Panel::new(Scene::default(), "");
        assert_eq!(
            panel_rows(std::slice::from_ref(&sphere), false, 200),
            (0, 200)
        );
        let ellipsoid = Panel::new(
            Scene {
                object: Object::Ellipsoid {
                    scale: Vec3::new(2.0, 1.0, 0.5),
                    normals: Default::default(),
                },
                ..Scene::default()
            },
            "",
        );
        // Semi-axis 0.5 as drawn: 0.45·200·0.5 = 45 px each side of the centre, plus 10.
        assert_eq!(
            panel_rows(std::slice::from_ref(&ellipsoid), false, 200),
            (45, 110)
        );
        // The arrow keeps the square; a sphere beside the ellipsoid keeps the sphere's rows.
        assert_eq!(
            panel_rows(std::slice::from_ref(&ellipsoid), true, 200),
            (0, 200)
        );
        assert_eq!(panel_rows(&[ellipsoid, sphere], false, 200), (0, 200));
    }
}
