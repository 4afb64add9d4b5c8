//! The unit sphere at the origin, and samples of the hemisphere the camera sees.
//!
//! The camera looks down −z, so only the hemisphere z ≥ 0 is visible and only it is meshed: a
//! figure never pays for triangles nobody can see.

use glam::{DVec2, Vec3};

use crate::Error;
use crate::triangulate::{Mesh, triangulate};

/// Meshes the visible hemisphere of the unit sphere with about `vertices` vertices: the
/// [`hemisphere_samples`] triangulated in the map and [lifted](lift_from_map) onto the sphere.
pub fn sphere_mesh(vertices: u32) -> Result<Mesh, Error> {
    triangulate(&hemisphere_samples(vertices), lift_from_map)
}

/// Lifts a point of the unit disc (the sphere's projection) onto the visible hemisphere:
/// z = √(1 − x² − y²), with z = 0 on and outside the silhouette circle (the tests' exact
/// sphere).
#[cfg(test)]
pub fn point(xy: glam::Vec2) -> Vec3 {
    let z2 = 1.0 - xy.length_squared();
    xy.extend(z2.max(0.0).sqrt())
}

/// The exact outward normal at a point of the unit sphere: the point itself.
pub fn normal(p: Vec3) -> Vec3 {
    p.normalize()
}

/// Lifts a point of the hemisphere's azimuthal-equidistant map onto the sphere.
///
/// In that map a point at distance φ from the origin, in direction θ, is the point of the sphere
/// at polar angle φ from the view axis (+z) and azimuth θ: distances along meridians are kept. The
/// mesh is triangulated in this map rather than in the camera's image because near the silhouette
/// the image squashes the sphere radially (by cos φ) and a Delaunay triangulation of squashed
/// points joins far-apart points into long slivers that twist away from the light; in the map,
/// Delaunay sees the triangles as they are on the sphere. φ = 90° is the silhouette, where the
/// lifted point lies exactly on the unit circle (z = 0).
pub fn lift_from_map(map: DVec2) -> Vec3 {
    use std::f64::consts::FRAC_PI_2;
    let polar = map.length();
    if polar == 0.0 {
        return Vec3::Z;
    }
    let direction = map / polar;
    // Within rounding of 90° (the ring was placed there) is on the silhouette exactly.
    let (sin, cos) = if polar >= FRAC_PI_2 * (1.0 - 1e-12) {
        (1.0, 0.0)
    } else {
        polar.sin_cos()
    };
    let p = direction * sin;
    Vec3::new(p.x as f32, p.y as f32, cos as f32)
}

/// Sample points of the hemisphere's azimuthal-equidistant map (see [`lift_from_map`]) whose
/// lifts cover the visible hemisphere with near-equilateral triangles, about `vertices` of them:
/// the centre plus concentric rings.
///
/// Ring k of K sits at polar angle φ = k/K · 90° from the view axis, so rings are evenly spaced on
/// the sphere (and crowd together near the silhouette in the image, as the sphere turns away).
/// Each ring holds points spaced as far apart as the rings are, scaled so the total is close to
/// `vertices`; odd rings are turned by half a step so triangles between rings are not right-angled.
/// The last ring is the silhouette.
pub fn hemisphere_samples(vertices: u32) -> Vec<DVec2> {
    use std::f64::consts::{FRAC_PI_2, TAU};
    let vertices = vertices.max(5) as f64;
    // N − 1 ≈ Σ 4K·sin φ_k ≈ 8K²/π, so K ≈ √(π(N − 1)/8).
    let rings = ((std::f64::consts::PI * (vertices - 1.0) / 8.0)
        .sqrt()
        .round() as u32)
        .max(1);
    let k_total = rings as f64;
    let ideal: Vec<f64> = (1..=rings)
        .map(|k| 4.0 * k_total * (k as f64 / k_total * FRAC_PI_2).sin())
        .collect();
    let scale = (vertices - 1.0) / ideal.iter().sum::<f64>();

    let mut points = vec![DVec2::ZERO];
    for (index, ideal_count) in ideal.iter().enumerate() {
        let k = index as u32 + 1;
        let on_silhouette = k == rings;
        let minimum = if on_silhouette { 4 } else { 3 };
        let count = ((ideal_count * scale).round() as u32).max(minimum);
        let radius = if on_silhouette {
            FRAC_PI_2
        } else {
            k as f64 / k_total * FRAC_PI_2
        };
        let offset = if k % 2 == 1 { 0.5 } else { 0.0 };
        for j in 0..count {
            let angle = TAU * (j as f64 + offset) / count as f64;
            points.push(radius * DVec2::new(angle.cos(), angle.sin()));
        }
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    #[test]
    fn sample_counts_track_the_request() {
        assert_eq!(hemisphere_samples(5).len(), 5);
        for n in [25u32, 100, 400, 1600, 6400, 25600] {
            let got = hemisphere_samples(n).len() as f64;
            let relative = (got - n as f64).abs() / n as f64;
            assert!(relative < 0.12, "asked for {n}, got {got}");
        }
    }

    #[test]
    fn samples_lift_onto_the_hemisphere_and_the_last_ring_onto_the_silhouette() {
        let points = hemisphere_samples(400);
        let lifted: Vec<Vec3> = points.iter().map(|&p| lift_from_map(p)).collect();
        assert!(
            lifted
                .iter()
                .all(|p| (p.length() - 1.0).abs() < 1e-6 && p.z >= 0.0)
        );
        let on_circle = lifted
            .iter()
            .filter(|p| p.z == 0.0 && (p.truncate().length() - 1.0).abs() < 1e-6)
            .count();
        assert!(on_circle >= 40, "only {on_circle} silhouette points");
    }

    #[test]
    fn map_keeps_polar_angles() {
        let p = lift_from_map(DVec2::new(0.0, std::f64::consts::FRAC_PI_4));
        assert!((p - Vec3::new(0.0, 1.0, 1.0).normalize()).length() < 1e-6);
        assert_eq!(lift_from_map(DVec2::ZERO), Vec3::Z);
    }

    #[test]
    fn lift_is_on_the_sphere() {
        for xy in [
            Vec2::ZERO,
            Vec2::new(0.6, 0.8),
            Vec2::new(0.3, -0.2),
            Vec2::new(2.0, 0.0),
        ] {
            let p = point(xy);
            assert!(p.z >= 0.0);
            if xy.length() <= 1.0 {
                assert!((p.length() - 1.0).abs() < 1e-6);
            }
        }
        assert_eq!(point(Vec2::new(0.6, 0.8)).z, 0.0);
    }
}
