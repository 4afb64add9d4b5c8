//! `--light-arrow`: every light that shades the panel, drawn where the shading says it is.
//!
//! The lights come from the panel's own scene ([`effective_lights`]), the same list the shader
//! sums, so an arrow cannot contradict the highlight. A directional light has no position: it is
//! an arrow from outside along the direction it travels, ending where the surface faces it
//! (N = L). A point, spot or area light is a marker at its projected position (pulled in along
//! the ray from the image centre when it projects outside the frame) with an arrow along the way
//! its light goes: towards the surface point facing it (point), along the cone's axis (spot) or
//! along the emitting side's normal (area). Every rule is symmetric in x, so a scene lit from the
//! left is the mirror image of the one lit from the right (except for the letters of the label).

use glam::{Vec2, Vec3};
use tiny_skia::{Color, FillRule, LineJoin, Paint, PathBuilder, Stroke, Transform};

use crate::figure::overlay::{arrow, outline, stroke_twice};
use crate::scene::{Camera, Scene};
use crate::shading::lights::LightKind;
use crate::shading::scene_lights::effective_lights;
use crate::text::{self, Anchor};

/// The light overlay's colour: a warm yellow, like the lecture's sun.
fn light_ink() -> Color {
    Color::from_rgba8(255, 214, 10, 255)
}

/// How far from the centre (in world units, 1 = the sphere's radius) a tail or marker may sit:
/// inside the frame's 1.11 half-width, with room for the stroke.
const FRAME: f32 = 0.98;

/// Draws every light of `scene`; `width` is the arrow's stroke width in pixels. One light is
/// labelled "L", several "L1", "L2", … in the scene's order.
pub fn draw(pixmap: &mut impl super::overlay::Canvas, camera: Camera, scene: &Scene, width: f32) {
    // The lights as the frame was lit (a sphere's turned into its camera's frame).
    let scene = &crate::viewpoint::seen(scene);
    let mut lights = effective_lights(scene);
    // A solid's frame (and the ellipsoid's seen from the side) is drawn in view space: its
    // lights are turned into the view's basis there (a tip is then the N = L point of the unit
    // sphere about the solid's centre).
    if let Some(view) = crate::solid::view_transform_of(scene) {
        for light in &mut lights {
            match &mut light.kind {
                LightKind::Directional { direction } => *direction = view.direction(*direction),
                LightKind::Point { position, .. } => *position = view.apply(*position),
                LightKind::Spot {
                    position,
                    direction,
                    ..
                } => {
                    *position = view.apply(*position);
                    *direction = view.direction(*direction);
                }
                LightKind::Area {
                    position, normal, ..
                } => {
                    *position = view.apply(*position);
                    *normal = view.direction(*normal);
                }
            }
        }
    }
    for (k, light) in lights.iter().enumerate() {
        let name = if lights.len() == 1 {
            "L".to_string()
        } else {
            format!("L{}", k + 1)
        };
        match light.kind {
            LightKind::Directional { direction } => {
                directional(pixmap, camera, -direction.normalize(), width, &name)
            }
            LightKind::Point { position, .. } => {
                // Towards the surface point that faces the bulb, as for the sun.
                let to_light = position.normalize_or(Vec3::Z);
                let tip = facing_point(to_light);
                positioned(pixmap, camera, position, tip, width, &name);
            }
            LightKind::Spot {
                position,
                direction,
                ..
            } => {
                let tip = along(position, direction.normalize_or(-Vec3::Z));
                positioned(pixmap, camera, position, tip, width, &name);
            }
            LightKind::Area {
                position, normal, ..
            } => {
                let tip = along(position, normal.normalize_or(-Vec3::Z));
                positioned(pixmap, camera, position, tip, width, &name);
            }
        }
    }
}

/// The visible surface point whose normal is `to_light` (N = L), or the rim point nearest it.
fn facing_point(to_light: Vec3) -> Vec3 {
    if to_light.z >= 0.0 {
        to_light
    } else {
        to_light.truncate().normalize_or(Vec2::Y).extend(0.0)
    }
}

/// Where the ray from `position` along the unit vector `dir` first meets the unit sphere, or a
/// point 0.6 along it if it misses.
fn along(position: Vec3, dir: Vec3) -> Vec3 {
    // |p + t·d|² = 1: t² + 2(p·d)t + |p|² − 1 = 0.
    let b = position.dot(dir);
    let c = position.length_squared() - 1.0;
    let disc = b * b - c;
    let t = if disc >= 0.0 && -b - disc.sqrt() > 0.0 {
        -b - disc.sqrt()
    } else {
        0.6
    };
    position + t * dir
}

/// A directional light: an arrow along the direction the light travels, ending on the surface
/// point whose normal faces the light (the brightest diffuse point).
fn directional(
    pixmap: &mut impl super::overlay::Canvas,
    camera: Camera,
    to_light: Vec3,
    width: f32,
    name: &str,
) {
    let tip = facing_point(to_light);
    // Long enough to read even when the light comes nearly from the viewer; if the tail would
    // leave the frame, the whole arrow slides back along the light's path, so it stays
    // parallel to the light but ends short of the N = L point.
    let across = to_light.truncate().length();
    let reach = (0.45 / across.max(1e-3)).clamp(0.6, 3.0);
    let mut tail = tip + reach * to_light;
    let mut slide = 0.0f32;
    for (l, t) in [(to_light.x, tail.x), (to_light.y, tail.y)] {
        if l.abs() > 1e-6 && t.abs() > FRAME {
            slide = slide.max((t.abs() - FRAME) / l.abs());
        }
    }
    let tip = tip - slide * to_light;
    tail -= slide * to_light;
    let (from, to) = (camera.project(tail), camera.project(tip));
    arrow(pixmap, from, to, width, light_ink());
    label(pixmap, camera, from, to, name);
}

/// A light with a position: a marker there (pulled into the frame along the ray from the
/// centre) and an arrow from it towards `tip`.
fn positioned(
    pixmap: &mut impl super::overlay::Canvas,
    camera: Camera,
    position: Vec3,
    tip: Vec3,
    width: f32,
    name: &str,
) {
    let at = position.truncate();
    let outside = at.x.abs().max(at.y.abs());
    let at = if outside > FRAME {
        at * (FRAME / outside)
    } else {
        at
    };
    let (from, to) = (camera.project(at.extend(0.0)), camera.project(tip));
    arrow(pixmap, from, to, width, light_ink());
    marker(pixmap, from, width);
    let towards = if (to - from).length() > 1.0 {
        to
    } else {
        // An arrow seen end on: label it away from the centre.
        from + (from - Vec2::splat(0.5 * camera.size as f32)).normalize_or(Vec2::Y)
    };
    label(pixmap, camera, from, towards, name);
}

/// The bulb: a filled disc in the light's ink, outlined.
fn marker(pixmap: &mut impl super::overlay::Canvas, at: Vec2, width: f32) {
    let mut builder = PathBuilder::new();
    builder.push_circle(at.x, at.y, (2.2 * width).max(3.0));
    if let Some(path) = builder.finish() {
        stroke_twice(pixmap, &path, 0.6 * width, light_ink());
        let mut paint = Paint {
            anti_alias: true,
            ..Paint::default()
        };
        paint.set_color(light_ink());
        pixmap.fill_path(
            &path,
            &paint,
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}

/// `name` beside the tail `from` of the arrow towards `to`, on the side away from the centre.
fn label(
    pixmap: &mut impl super::overlay::Canvas,
    camera: Camera,
    from: Vec2,
    to: Vec2,
    name: &str,
) {
    let label_px = (camera.size as f32 * 0.07).max(9.0);
    let dir = (to - from).normalize_or(Vec2::X);
    let centre = Vec2::splat(0.5 * camera.size as f32);
    // Away from the centre; an arrow aimed at the centre has no such side, so its label goes
    // above it (or to the right of a vertical one): rules that mirror with the scene.
    let away = dir.perp().dot(from - centre);
    let up = if dir.perp().y.abs() > 1e-3 {
        -dir.perp().y
    } else {
        dir.perp().x
    };
    let side = if away > 0.5 || (away.abs() <= 0.5 && up > 0.0) {
        dir.perp()
    } else {
        -dir.perp()
    };
    let at = from + side * label_px * 0.9 + dir * label_px * 0.4;
    let at = at.clamp(
        Vec2::splat(0.6 * label_px),
        Vec2::splat(camera.size as f32 - 0.6 * label_px),
    );
    let Some(path) = text::text_path(name, label_px, at.x, at.y, Anchor::Centre) else {
        return;
    };
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    let stroke = Stroke {
        width: 2.5,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    paint.set_color(outline());
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    paint.set_color(light_ink());
    pixmap.fill_path(
        &path,
        &paint,
        FillRule::Winding,
        Transform::identity(),
        None,
    );
}
