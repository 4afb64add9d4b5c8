//! Where the camera stands (`--elevation`, `--azimuth`), resolved into the scene each stage draws.
//!
//! The library decides the defaults ([`crate::scene::default_view`]: straight down for the map
//! objects, three faces in sight for the solids); a view that is given is always honoured. The
//! lights stay fixed in the world, so as the viewer moves the highlight moves with it (the
//! lecture: "moving around will affect the apparent position of the specular reflection"):
//!
//! - the terrain and the solids are drawn by their oblique cameras, V the camera direction, and
//!   so is the ellipsoid seen from the side (its visible hemisphere, [`crate::solid`]);
//! - the sphere is round, so seeing it from (elevation, azimuth) is the same picture as turning
//!   the world (its lights and a positioned viewer) into that camera's frame and drawing it from
//!   straight above ([`seen`]). The top-down view itself turns nothing, so its bytes are the
//!   map's.

use glam::{Mat3, Vec3};

use crate::scene::{LightKind, Object, Scene, View};

/// The scene as its stages draw it: the view filled in ([`Scene::view`]), and for the sphere
/// seen from anywhere but straight down, the world turned into the camera's frame and the view
/// made the top-down one.
pub fn seen(scene: &Scene) -> Scene {
    let view = scene.view();
    let mut seen = Scene {
        view: Some(view),
        ..scene.clone()
    };
    if matches!(scene.object, Object::Sphere) && !view.is_top_down() {
        let frame = camera_frame(view);
        turn_world(&mut seen, |v| frame * v);
        seen.view = Some(View::default());
    }
    seen
}

/// The rotation from world to camera coordinates for a camera at `view` looking at the origin:
/// rows are the screen's right, the screen's up and the direction towards the camera. The
/// default view, straight down from the south (elevation 90, azimuth 180), is the identity
/// (to rounding): right = +x, up = north = +y.
pub fn camera_frame(view: View) -> Mat3 {
    // The oblique camera's own basis (`View::basis`), so the sphere is seen from where the
    // terrain and the cube are: azimuth 180 stands in the south.
    let [right, up, back] = view.basis().map(|axis| axis.as_vec3());
    Mat3::from_cols(right, up, back).transpose()
}

/// Applies `turn` to every light's direction and position, and to a positioned viewer.
fn turn_world(scene: &mut Scene, turn: impl Fn(Vec3) -> Vec3) {
    scene.light.direction = turn(scene.light.direction);
    for light in &mut scene.lights {
        match &mut light.kind {
            LightKind::Directional { direction } => *direction = turn(*direction),
            LightKind::Point { position, .. } => *position = turn(*position),
            LightKind::Spot {
                position,
                direction,
                ..
            } => {
                *position = turn(*position);
                *direction = turn(*direction);
            }
            LightKind::Area {
                position, normal, ..
            } => {
                *position = turn(*position);
                *normal = turn(*normal);
            }
        }
    }
    if let Some(viewer) = &mut scene.viewer {
        *viewer = turn(*viewer);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sphere_seen_from_an_orbit_has_its_light_turned_into_the_camera_frame() {
        let base = Scene::default();
        let w = base.light.direction;
        let at = |elevation, azimuth| {
            seen(&Scene {
                view: Some(View { elevation, azimuth }),
                ..base.clone()
            })
        };
        assert_eq!(
            at(90.0, 180.0),
            Scene {
                view: Some(View::default()),
                ..base.clone()
            }
        );
        // A quarter turn (azimuth 270, straight down): the screen's right is the world's −y
        // direction; each turn keeps the light's length and the viewer's axis component.
        let quarter = at(90.0, 270.0);
        let c = quarter.light.direction;
        assert!((c.length() - w.length()).abs() < 1e-5 && (c.z - w.z).abs() < 1e-5);
        assert!(
            (c.x + w.y).abs() < 1e-5 && (c.y - w.x).abs() < 1e-5,
            "{w} → {c}"
        );
        assert_eq!(quarter.view, Some(View::default()), "drawn from above");
        let tilted = at(30.0, 180.0);
        assert!((tilted.light.direction.length() - w.length()).abs() < 1e-5);
        assert!(!tilted.light.direction.abs_diff_eq(w, 1e-3));
        // Other objects keep their lights and their view.
        let terrain = Scene {
            object: Object::Terrain {
                preset: crate::geometry::terrain::TerrainPreset::Hills,
                seed: 1,
            },
            view: Some(View {
                elevation: 30.0,
                azimuth: 0.0,
            }),
            ..base.clone()
        };
        assert_eq!(seen(&terrain), terrain);
    }
}
