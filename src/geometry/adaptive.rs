//! Adaptive sampling: spend the `--vertices` budget where the shading changes fastest.
//!
//! A uniform mesh puts as many triangles in the flat ambient-only dark as on the highlight. Here
//! the mesh starts from a coarse uniform sample (a quarter of the budget) and grows by
//! error-driven insertion into a `spade` Delaunay triangulation of the surface's 2D map:
//!
//! ```text
//! repeat until the budget is spent:
//!   for each triangle, at its centroid and its three edge midpoints m:
//!     deviation(m) = |colour(exact surface at m) − linear interpolation of the corner colours|
//!     score = deviation² · projected area              (its share of the image's squared error)
//!   an outline edge further than the tolerance from the true outline goes first
//!   insert the best candidate of the highest-scoring eighth of the triangles
//! ```
//!
//! The candidates are where Gouraud shading would be most wrong: across the highlight and the
//! terminator, on steep terrain, and along a curved silhouette. Squared deviation times area is
//! each triangle's contribution to the image's squared error, so refining by it lowers the RMSE
//! against the analytic reference fastest. Everything is deterministic: the same scene gives the
//! same points in the same order.

use glam::{DVec2, Vec3};
use spade::{DelaunayTriangulation, Point2, Triangulation};

use super::sphere;
use super::terrain::{self, Terrain};
use crate::Error;
use crate::triangulate::{self, MERGE_DISTANCE, Mesh};

/// A surface meshed through a 2D map of it: how to lift map points, its exact normal, its uniform
/// samples, and the exact outline between two outline points.
pub trait MapSurface {
    /// The surface point above map point `map`.
    fn lift(&self, map: DVec2) -> Vec3;
    /// The exact unit normal at map point `map`.
    fn normal(&self, map: DVec2) -> Vec3;
    /// About `vertices` uniform samples of the map, covering its outline.
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2>;
    /// The point of the exact outline halfway between outline points `a` and `b`.
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2;
}

/// The visible hemisphere in its azimuthal-equidistant map (see [`sphere::lift_from_map`]): the
/// outline is the circle of radius π/2 there, the silhouette.
#[derive(Clone, Copy, Debug, Default)]
pub struct SphereMap;

impl MapSurface for SphereMap {
    fn lift(&self, map: DVec2) -> Vec3 {
        sphere::lift_from_map(map)
    }
    fn normal(&self, map: DVec2) -> Vec3 {
        sphere::normal(sphere::lift_from_map(map))
    }
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2> {
        sphere::hemisphere_samples(vertices)
    }
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2 {
        (a + b).normalize_or(a) * std::f64::consts::FRAC_PI_2
    }
}

impl MapSurface for Terrain {
    fn lift(&self, map: DVec2) -> Vec3 {
        self.point(map)
    }
    fn normal(&self, map: DVec2) -> Vec3 {
        Terrain::normal(self, map)
    }
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2> {
        terrain::grid_samples(vertices)
    }
    /// The square's sides are straight: the midpoint of the chord is on the outline.
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2 {
        0.5 * (a + b)
    }
}

/// The fraction of the budget spent on the uniform start.
const START_FRACTION: u32 = 4;

/// Colour deviations below this (far below one 8-bit level, 1/255 ≈ 0.004) count as none, so
/// rounding noise never attracts vertices.
const NEGLIGIBLE_DEVIATION: f32 = 1e-4;

/// Map points for at most `budget` vertices, placed where `colour(position, normal)` — the
/// shading of the exact surface, e.g. [`Shader::shade`](crate::Shader::shade) — is worst
/// approximated by linear interpolation. First, each outline edge whose chord strays more than
/// `outline_tolerance` (in world units, as the camera projects them; e.g. 0.25 px /
/// [`Camera::scale`](crate::Camera::scale)) from the true outline is split. Stops early only if
/// no triangle has any error left.
pub fn adaptive_samples(
    surface: &impl MapSurface,
    budget: u32,
    outline_tolerance: f64,
    colour: impl Fn(Vec3, Vec3) -> Vec3,
) -> Vec<DVec2> {
    let start = surface.uniform_samples((budget / START_FRACTION).max(5));
    if start.len() >= budget as usize {
        return surface.uniform_samples(budget);
    }
    let exact = |map: DVec2| colour(surface.lift(map), surface.normal(map));
    let mut delaunay = DelaunayTriangulation::<Point2<f64>>::new();
    let mut colours: Vec<Vec3> = Vec::with_capacity(budget as usize);
    for p in start {
        insert(&mut delaunay, &mut colours, p, exact(p));
    }
    while delaunay.num_vertices() < budget as usize {
        let mut candidates: Vec<(f64, DVec2)> = delaunay
            .inner_faces()
            .filter_map(|face| best_candidate(surface, &exact, &colours, face, outline_tolerance))
            .collect();
        // Highest score first; ties in the triangulation's own (deterministic) order.
        candidates.sort_by(|a, b| b.0.total_cmp(&a.0));
        let room = budget as usize - delaunay.num_vertices();
        let batch = (delaunay.num_vertices() / 8).clamp(1, room);
        let before = delaunay.num_vertices();
        for &(_, p) in candidates.iter().take(batch) {
            insert(&mut delaunay, &mut colours, p, exact(p));
        }
        if delaunay.num_vertices() == before {
            break;
        }
    }
    delaunay
        .vertices()
        .map(|v| DVec2::new(v.position().x, v.position().y))
        .collect()
}

/// [`adaptive_samples`], triangulated and lifted: the adaptive counterpart of a uniform mesh.
pub fn adaptive_mesh(
    surface: &impl MapSurface,
    budget: u32,
    outline_tolerance: f64,
    colour: impl Fn(Vec3, Vec3) -> Vec3,
) -> Result<Mesh, Error> {
    let points = adaptive_samples(surface, budget, outline_tolerance, colour);
    triangulate::triangulate(&points, |p| surface.lift(p))
}

/// Inserts `p` unless a vertex already lies within [`MERGE_DISTANCE`], keeping `colours` indexed
/// like the triangulation's vertices.
fn insert(
    delaunay: &mut DelaunayTriangulation<Point2<f64>>,
    colours: &mut Vec<Vec3>,
    p: DVec2,
    colour: Vec3,
) {
    let point = Point2::new(p.x, p.y);
    if let Some(near) = delaunay.nearest_neighbor(point) {
        let q = near.position();
        if DVec2::new(q.x, q.y).distance(p) < MERGE_DISTANCE {
            return;
        }
    }
    if delaunay.insert(point).is_ok() && delaunay.num_vertices() > colours.len() {
        colours.push(colour);
    }
}

type Face<'a> = spade::handles::FaceHandle<'a, spade::handles::InnerTag, Point2<f64>, (), (), ()>;

/// The face's highest-scoring candidate point and its score, or `None` if it has no error.
fn best_candidate(
    surface: &impl MapSurface,
    exact: &impl Fn(DVec2) -> Vec3,
    colours: &[Vec3],
    face: Face<'_>,
    outline_tolerance: f64,
) -> Option<(f64, DVec2)> {
    let [a, b, c] = face
        .vertices()
        .map(|v| DVec2::new(v.position().x, v.position().y));
    let [ca, cb, cc] = face.vertices().map(|v| colours[v.fix().index()]);
    let lifted = [a, b, c].map(|p| surface.lift(p).truncate().as_dvec2());
    let area = 0.5
        * (lifted[1] - lifted[0])
            .perp_dot(lifted[2] - lifted[0])
            .abs();
    let deviation = |p: DVec2, interpolated: Vec3| {
        let d = (exact(p) - interpolated).abs().max_element();
        if d < NEGLIGIBLE_DEVIATION {
            0.0
        } else {
            (d as f64).powi(2)
        }
    };
    let centroid = (a + b + c) / 3.0;
    let mut best = (deviation(centroid, (ca + cb + cc) / 3.0) * area, centroid);
    for edge in face.adjacent_edges() {
        let [p, q] = [edge.from(), edge.to()].map(|v| DVec2::new(v.position().x, v.position().y));
        let [cp, cq] = [edge.from(), edge.to()].map(|v| colours[v.fix().index()]);
        let on_outline = edge.rev().is_outer_edge();
        let m = if on_outline {
            surface.outline_midpoint(p, q)
        } else {
            0.5 * (p + q)
        };
        let mut score = deviation(m, 0.5 * (cp + cq)) * area;
        if on_outline {
            // How far the chord strays from the true outline, as the camera sees it.
            let [lp, lq] = [p, q].map(|x| surface.lift(x).truncate().as_dvec2());
            let sagitta = (surface.lift(m).truncate().as_dvec2() - 0.5 * (lp + lq)).length();
            if sagitta > outline_tolerance {
                // Ahead of every shading score (those are at most 1² · 4), widest sliver first.
                score = 1e3 * (1.0 + sagitta);
            }
        }
        if score > best.0 {
            best = (score, m);
        }
    }
    (best.0 > 0.0).then_some(best)
}

#[cfg(test)]
#[path = "adaptive_tests.rs"]
mod tests;
