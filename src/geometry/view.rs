//! The oblique terrain camera (`--elevation`, `--azimuth`): an orthographic view of the terrain
//! from a direction above its horizon, and the framing that keeps the whole terrain in the image.
//!
//! Conventions, the same as the sun's ([`crate::shading::sun`]): the azimuth is where the camera
//! stands seen from the terrain, clockwise from north = +y; the elevation is above the horizon.
//! The unit vector towards the camera is
//! d = (sin az·cos el, cos az·cos el, sin el), and V = d at every surface point (orthographic).
//! Up the image is the horizontal direction away from the camera tilted up: at elevation 90 and
//! the default azimuth 180 (camera in the south) north stays up, as in the top-down map; other
//! azimuths at elevation 90 turn the map so the camera's side is at the bottom.

use glam::{DVec3, Vec2, Vec3};

use crate::geometry::terrain::Terrain;

pub use crate::scene::view::View;

impl View {
    /// The camera's basis in world space: (right, up, towards the camera), orthonormal. The one
    /// definition of where a camera at (elevation, azimuth) stands and which way is up the image,
    /// for the terrain's and the solids' oblique views and the sphere's turned world alike.
    pub fn basis(&self) -> [DVec3; 3] {
        let (el, az) = (
            (self.elevation as f64).to_radians(),
            (self.azimuth as f64).to_radians(),
        );
        let horizontal = DVec3::new(az.sin(), az.cos(), 0.0);
        let toward = horizontal * el.cos() + DVec3::Z * el.sin();
        let up = -horizontal * el.sin() + DVec3::Z * el.cos();
        [up.cross(toward), up, toward]
    }

    /// d: the unit vector from the terrain towards the camera, V everywhere.
    pub fn to_camera(&self) -> Vec3 {
        self.basis()[2].as_vec3()
    }

    /// The horizontal unit direction towards the camera, (sin az, cos az).
    pub fn horizontal(&self) -> Vec2 {
        let az = (self.azimuth as f64).to_radians();
        Vec2::new(az.sin() as f32, az.cos() as f32)
    }
}

/// World → view space: x right and y up the image in the camera's framing units (the image spans
/// [−1/0.9, 1/0.9] of them, see [`crate::Camera`]), z towards the camera (larger is nearer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    basis: [DVec3; 3],
    centre: [f64; 2],
    fit: f64,
}

impl ViewTransform {
    /// The view of the box [−1, 1]² × [z_min, z_max] that holds the terrain, framed so the box's
    /// projection is centred and its larger half-extent is one unit: every surface point of the
    /// terrain then lands inside the image at every elevation and azimuth (the box's eight corners
    /// bound its projection, so they bound the terrain's).
    pub fn new(view: View, z_range: (f32, f32)) -> Self {
        let corners = (0..8).map(|corner| {
            DVec3::new(
                if corner & 1 == 0 { -1.0 } else { 1.0 },
                if corner & 2 == 0 { -1.0 } else { 1.0 },
                if corner & 4 == 0 {
                    z_range.0
                } else {
                    z_range.1
                } as f64,
            )
        });
        ViewTransform::of_points(view, corners)
    }

    /// The view framed so the projection of `points` is centred and its larger half-extent is one
    /// unit (for a solid: the points whose hull is its outline).
    pub fn of_points(view: View, points: impl IntoIterator<Item = DVec3>) -> Self {
        let basis = view.basis();
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in points {
            for k in 0..2 {
                let v = p.dot(basis[k]);
                lo[k] = lo[k].min(v);
                hi[k] = hi[k].max(v);
            }
        }
        let half = (0.5 * (hi[0] - lo[0])).max(0.5 * (hi[1] - lo[1]));
        ViewTransform {
            basis,
            centre: [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])],
            fit: 1.0 / half,
        }
    }

    /// The view of an object already framed in world space (the ellipsoid, scaled to fit by
    /// [`crate::object::fitted_in`]): centred on the origin, one world unit one view unit.
    pub fn unframed(view: View) -> Self {
        ViewTransform {
            basis: view.basis(),
            centre: [0.0, 0.0],
            fit: 1.0,
        }
    }

    /// The view of a terrain: [`ViewTransform::new`] with its height range (a 129 × 129 sample,
    /// widened by 2 % of the range and 1e-3 for what lies between samples).
    pub fn of_terrain(view: View, terrain: &Terrain) -> Self {
        ViewTransform::new(view, height_range(terrain))
    }

    /// A world point in view space.
    pub fn apply(&self, p: Vec3) -> Vec3 {
        let p = p.as_dvec3();
        DVec3::new(
            self.fit * (p.dot(self.basis[0]) - self.centre[0]),
            self.fit * (p.dot(self.basis[1]) - self.centre[1]),
            p.dot(self.basis[2]),
        )
        .as_vec3()
    }

    /// The world point at view (x, y) and depth z: the inverse of [`ViewTransform::apply`].
    pub fn unapply(&self, v: Vec3) -> Vec3 {
        let v = v.as_dvec3();
        (self.basis[0] * (v.x / self.fit + self.centre[0])
            + self.basis[1] * (v.y / self.fit + self.centre[1])
            + self.basis[2] * v.z)
            .as_vec3()
    }

    /// A world direction (a normal) in view space: rotated only, not scaled or moved.
    pub fn direction(&self, n: Vec3) -> Vec3 {
        let n = n.as_dvec3();
        DVec3::new(
            n.dot(self.basis[0]),
            n.dot(self.basis[1]),
            n.dot(self.basis[2]),
        )
        .as_vec3()
    }
}

/// The terrain's height range, from a 129 × 129 sample widened a little (see
/// [`ViewTransform::of_terrain`]).
pub fn height_range(terrain: &Terrain) -> (f32, f32) {
    let n = 129;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for j in 0..n {
        for i in 0..n {
            let p = glam::DVec2::new(i as f64, j as f64) * (2.0 / (n - 1) as f64) - 1.0;
            let h = terrain.height(p);
            lo = lo.min(h);
            hi = hi.max(h);
        }
    }
    let margin = 0.02 * (hi - lo) + 1e-3;
    ((lo - margin) as f32, (hi + margin) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_down_from_the_south_is_the_map() {
        let t = ViewTransform::new(View::default(), (-0.5, 0.5));
        let p = Vec3::new(0.3, -0.7, 0.2);
        let v = t.apply(p);
        assert!((v - p).abs().max_element() < 1e-6, "{v}");
        assert!((View::default().to_camera() - Vec3::Z).length() < 1e-6);
        assert!(View::default().is_top_down());
        assert!(
            !View {
                azimuth: 0.0,
                ..View::default()
            }
            .is_top_down()
        );
    }

    #[test]
    fn the_camera_direction_follows_the_sun_convention() {
        // From the north-east at 30°: d points up, north and east.
        let d = View {
            elevation: 30.0,
            azimuth: 45.0,
        }
        .to_camera();
        let c = 30f32.to_radians().cos() / 2f32.sqrt();
        assert!((d - Vec3::new(c, c, 0.5)).length() < 1e-6, "{d}");
    }

    #[test]
    fn the_box_fits_and_round_trips_at_every_view() {
        for el in [5.0, 30.0, 60.0, 90.0] {
            for az in [0.0, 45.0, 133.0, 270.0] {
                let t = ViewTransform::new(
                    View {
                        elevation: el,
                        azimuth: az,
                    },
                    (-0.4, 0.6),
                );
                let mut extent = 0.0f32;
                for corner in 0..8 {
                    let p = Vec3::new(
                        if corner & 1 == 0 { -1.0 } else { 1.0 },
                        if corner & 2 == 0 { -1.0 } else { 1.0 },
                        if corner & 4 == 0 { -0.4 } else { 0.6 },
                    );
                    let v = t.apply(p);
                    extent = extent.max(v.x.abs()).max(v.y.abs());
                    assert!((t.unapply(v) - p).length() < 1e-5);
                }
                assert!((extent - 1.0).abs() < 1e-5, "el {el} az {az}: {extent}");
            }
        }
    }
}
