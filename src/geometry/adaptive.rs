//! Adaptive sampling: spend the `--vertices` budget where the shading changes fastest.
//!
//! A uniform mesh puts as many triangles in the flat ambient-only dark as on the highlight. Here
//! the mesh starts from a uniform sample (the whole budget on the sphere, a quarter on a terrain:
//! [`MapSurface::start_fraction`]), gives back the vertices nothing needs, and regrows by
//! error-driven insertion into a `spade` Delaunay triangulation of the surface's 2D map:
//!
//! ```text
//! deviation(triangle, point) = |colour the renderer draws there − exact colour at that pixel|
//!     (Gouraud: interpolated corner colours; Phong: the colour of the interpolated normal)
//! drop, in rounds, every vertex off the outline whose triangles all have no deviation
//!     (the unlit side: ambient only, any mesh draws it exactly), never two neighbours at once
//! repeat until the budget is spent:
//!   for each triangle, at its centroid and its three edge midpoints m:
//!     score = deviation(m)² · projected area          (its share of the image's squared error)
//!   an outline edge further than the tolerance from the true outline goes first
//!   insert the best candidate of the highest-scoring eighth of the triangles
//! keep the uniform mesh instead if it is predicted closer (with the averaged normals)
//! ```
//!
//! "Exact colour at that pixel" is the curved surface under the pixel where the flat triangle's
//! point projects, as the analytic reference sees it, so the score is the error the renderer will
//! make there. The last step is needed because the lecture's averaged vertex normals are less
//! accurate on an irregular mesh than on the regular ring mesh: on the sphere in Phong mode every
//! placement tried lost more to the normals than it gained, and the check keeps the ring mesh
//! (measured in docs/objects-and-lights.md). Everything is deterministic: the same scene gives
//! the same points in the same order.

use glam::{DVec2, Vec3};
use spade::{DelaunayTriangulation, Point2, Triangulation};

use super::sphere;
use super::terrain::{self, Terrain};
use crate::triangulate::{self, MERGE_DISTANCE, Mesh};
use crate::{Error, normals};

/// A surface meshed through a 2D map of it: how to lift map points, its exact normal, its uniform
/// samples, and the exact outline between two outline points.
pub trait MapSurface {
    /// The surface point above map point `map`.
    fn lift(&self, map: DVec2) -> Vec3;
    /// The exact unit normal at map point `map`.
    fn normal(&self, map: DVec2) -> Vec3;
    /// ([`lift`](MapSurface::lift)(map), [`normal`](MapSurface::normal)(map)); a surface may
    /// compute the pair faster, with the same bits.
    fn surface(&self, map: DVec2) -> (Vec3, Vec3) {
        (self.lift(map), self.normal(map))
    }
    /// About `vertices` uniform samples of the map, covering its outline.
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2>;
    /// The point of the exact outline halfway between outline points `a` and `b`.
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2;
    /// The map point of the exact surface the camera sees at image point `xy` (top-down view).
    fn map_at_image(&self, xy: DVec2) -> DVec2;
    /// The share of the budget the uniform start takes (see [`adaptive_samples`]).
    fn start_fraction(&self) -> f64;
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
    /// The lift once for both.
    fn surface(&self, map: DVec2) -> (Vec3, Vec3) {
        let point = sphere::lift_from_map(map);
        (point, sphere::normal(point))
    }
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2> {
        sphere::hemisphere_samples(vertices)
    }
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2 {
        (a + b).normalize_or(a) * std::f64::consts::FRAC_PI_2
    }
    /// The inverse of the lift's projection: polar angle asin r, in the direction of `xy`.
    fn map_at_image(&self, xy: DVec2) -> DVec2 {
        let r = xy.length();
        if r == 0.0 {
            return DVec2::ZERO;
        }
        xy / r * r.min(1.0).asin()
    }
    /// All of it: the ring mesh already matches the sphere's constant curvature, so the sampler
    /// only moves vertices out of where nothing shows.
    fn start_fraction(&self) -> f64 {
        1.0
    }
}

impl MapSurface for Terrain {
    fn lift(&self, map: DVec2) -> Vec3 {
        self.point(map)
    }
    fn normal(&self, map: DVec2) -> Vec3 {
        Terrain::normal(self, map)
    }
    /// Each Gaussian (or sine) once for both ([`Terrain::surface`]).
    fn surface(&self, map: DVec2) -> (Vec3, Vec3) {
        Terrain::surface(self, map)
    }
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2> {
        terrain::grid_samples(vertices)
    }
    /// The square's sides are straight: the midpoint of the chord is on the outline.
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2 {
        0.5 * (a + b)
    }
    fn map_at_image(&self, xy: DVec2) -> DVec2 {
        xy
    }
    /// A quarter: a terrain's curvature varies, so most vertices are placed by the error.
    fn start_fraction(&self) -> f64 {
        0.25
    }
}

/// Colour deviations below this (far below one 8-bit level, 1/255 ≈ 0.004) count as none, so
/// rounding noise never attracts vertices.
const NEGLIGIBLE_DEVIATION: f32 = 1e-4;

/// What the renderer interpolates across a triangle, and so what the sampler refines for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Vertex colours (Gouraud; also used for flat shading).
    #[default]
    Colour,
    /// Vertex normals, the colour computed per pixel (Phong).
    Normal,
}

/// What the sampler keeps per vertex: the exact surface point, normal and colour there.
#[derive(Clone, Copy)]
struct Vertex {
    position: Vec3,
    normal: Vec3,
    colour: Vec3,
}

/// Map points for at most `budget` vertices, placed where `colour(position, normal)` — the
/// shading of the exact surface, e.g. [`Shader::shade`](crate::shading::Shader::shade) — is worst
/// approximated by `interpolation`. First, each outline edge whose chord strays more than
/// `outline_tolerance` (in world units, as the camera projects them; e.g. 0.25 px /
/// [`Camera::scale`](crate::Camera::scale)) from the true outline is split. Stops early only if
/// no triangle has any error left.
pub fn adaptive_samples(
    surface: &impl MapSurface,
    budget: u32,
    outline_tolerance: f64,
    interpolation: Interpolation,
    colour: impl Fn(Vec3, Vec3) -> Vec3,
) -> Vec<DVec2> {
    let exact = |map: DVec2| {
        let (position, normal) = surface.surface(map);
        Vertex {
            position,
            normal,
            colour: colour(position, normal),
        }
    };
    let sampler = Sampler {
        surface,
        colour: &colour,
        interpolation,
        outline_tolerance,
    };
    let asked = ((budget as f64 * surface.start_fraction()) as u32).clamp(5, budget.max(5));
    let mut delaunay = DelaunayTriangulation::<Point2<f64>>::new();
    let mut vertices: Vec<Vertex> = Vec::with_capacity(budget as usize);
    for p in surface.uniform_samples(asked) {
        insert(&mut delaunay, &mut vertices, p, exact(p));
    }
    sampler.decimate(&mut delaunay, &mut vertices);
    while delaunay.num_vertices() < budget as usize {
        let mut candidates: Vec<(f64, DVec2)> = delaunay
            .inner_faces()
            .filter_map(|face| sampler.best_candidate(&vertices, face))
            .collect();
        // Highest score first; ties in the triangulation's own (deterministic) order.
        candidates.sort_by(|a, b| b.0.total_cmp(&a.0));
        let room = budget as usize - delaunay.num_vertices();
        let batch = (delaunay.num_vertices() / 8).clamp(1, room);
        let before = delaunay.num_vertices();
        for &(_, p) in candidates.iter().take(batch) {
            insert(&mut delaunay, &mut vertices, p, exact(p));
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

/// [`adaptive_samples`], triangulated and lifted: the adaptive counterpart of a uniform mesh —
/// unless the uniform mesh of the same budget is predicted to be closer to the exact surface, in
/// which case that is returned.
///
/// The prediction ([`predicted_error`]) shades both meshes as the renderer will, with the
/// lecture's averaged vertex normals, which are less accurate on an irregular mesh than on a
/// regular one: placing vertices better can lose more to the normals than it gains. On the sphere
/// in Phong mode that is what happens (docs/objects-and-lights.md), and the ring mesh is kept.
pub fn adaptive_mesh(
    surface: &impl MapSurface,
    budget: u32,
    outline_tolerance: f64,
    interpolation: Interpolation,
    colour: impl Fn(Vec3, Vec3) -> Vec3,
) -> Result<Mesh, Error> {
    let points = adaptive_samples(surface, budget, outline_tolerance, interpolation, &colour);
    let adaptive = triangulate::triangulate(&points, |p| surface.lift(p))?;
    let uniform = triangulate::triangulate(&surface.uniform_samples(budget), |p| surface.lift(p))?;
    let error = |mesh: &Mesh| predicted_error(surface, mesh, interpolation, &colour);
    Ok(if error(&uniform) < error(&adaptive) {
        uniform
    } else {
        adaptive
    })
}

/// The mesh's predicted squared colour error, summed over its triangles as the camera sees them:
/// at each triangle's centroid and edge midpoints, the colour the renderer would draw there
/// (interpolating `interpolation` from the lecture's averaged vertex normals) against the exact
/// surface's colour at that pixel, squared, times the triangle's projected area.
pub fn predicted_error(
    surface: &impl MapSurface,
    mesh: &Mesh,
    interpolation: Interpolation,
    colour: impl Fn(Vec3, Vec3) -> Vec3,
) -> f64 {
    let normals = normals::vertex_normals(mesh, &normals::face_normals(mesh));
    let vertices: Vec<Vertex> = mesh
        .positions
        .iter()
        .zip(&normals)
        .map(|(&position, &normal)| Vertex {
            position,
            normal,
            colour: colour(position, normal),
        })
        .collect();
    let sampler = Sampler {
        surface,
        colour: &colour,
        interpolation,
        outline_tolerance: 0.0,
    };
    const PROBES: [[f32; 3]; 4] = [
        [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0],
        [0.5, 0.5, 0.0],
        [0.0, 0.5, 0.5],
        [0.5, 0.0, 0.5],
    ];
    mesh.triangles
        .iter()
        .map(|tri| {
            let corners = tri.map(|i| &vertices[i as usize]);
            let [a, b, c] = corners.map(|v| v.position.truncate().as_dvec2());
            let area = 0.5 * (b - a).perp_dot(c - a).abs();
            let squared: f64 = PROBES.iter().map(|&w| sampler.deviation(corners, w)).sum();
            area * squared / PROBES.len() as f64
        })
        .sum()
}

/// Inserts `p` unless a vertex already lies within [`MERGE_DISTANCE`], keeping `vertices` indexed
/// like the triangulation's vertices.
fn insert(
    delaunay: &mut DelaunayTriangulation<Point2<f64>>,
    vertices: &mut Vec<Vertex>,
    p: DVec2,
    vertex: Vertex,
) {
    let point = Point2::new(p.x, p.y);
    if let Some(near) = delaunay.nearest_neighbor(point) {
        let q = near.position();
        if DVec2::new(q.x, q.y).distance(p) < MERGE_DISTANCE {
            return;
        }
    }
    if delaunay.insert(point).is_ok() && delaunay.num_vertices() > vertices.len() {
        vertices.push(vertex);
    }
}

type Face<'a> = spade::handles::FaceHandle<'a, spade::handles::InnerTag, Point2<f64>, (), (), ()>;

/// How candidates are scored.
struct Sampler<'a, S, C> {
    surface: &'a S,
    colour: &'a C,
    interpolation: Interpolation,
    outline_tolerance: f64,
}

impl<S: MapSurface, C: Fn(Vec3, Vec3) -> Vec3> Sampler<'_, S, C> {
    /// How far the colour the renderer would draw at barycentric point `w` of the triangle with
    /// corners `v` is from the exact surface's colour at that pixel: the image point of the flat
    /// triangle's point, where the analytic reference looks at the curved surface.
    fn deviation(&self, v: [&Vertex; 3], w: [f32; 3]) -> f64 {
        let flat = w[0] * v[0].position + w[1] * v[1].position + w[2] * v[2].position;
        let drawn = match self.interpolation {
            Interpolation::Colour => w[0] * v[0].colour + w[1] * v[1].colour + w[2] * v[2].colour,
            Interpolation::Normal => {
                let n = w[0] * v[0].normal + w[1] * v[1].normal + w[2] * v[2].normal;
                (self.colour)(flat, n.normalize_or(Vec3::Z))
            }
        };
        let map = self.surface.map_at_image(flat.truncate().as_dvec2());
        let (position, normal) = self.surface.surface(map);
        let d = ((self.colour)(position, normal) - drawn)
            .abs()
            .max_element();
        if d < NEGLIGIBLE_DEVIATION {
            0.0
        } else {
            (d as f64).powi(2)
        }
    }

    /// Drops, in rounds, vertices off the outline all of whose triangles interpolate without
    /// error (no two neighbours in one round), until none is left.
    fn decimate(
        &self,
        delaunay: &mut DelaunayTriangulation<Point2<f64>>,
        vertices: &mut Vec<Vertex>,
    ) {
        loop {
            // Each triangle scored once per round: quiet if it has nothing to refine.
            let mut quiet_face = vec![false; delaunay.num_all_faces()];
            for f in delaunay.inner_faces() {
                quiet_face[f.fix().index()] = self.best_candidate(vertices, f).is_none();
            }
            let mut blocked = vec![false; delaunay.num_vertices()];
            for e in delaunay.convex_hull() {
                blocked[e.from().fix().index()] = true;
            }
            let mut dropped = vec![false; delaunay.num_vertices()];
            for v in delaunay.vertices() {
                let i = v.fix().index();
                // The outer face is never quiet, so outline vertices stay.
                if blocked[i] || !v.out_edges().all(|e| quiet_face[e.face().fix().index()]) {
                    continue;
                }
                dropped[i] = true;
                for e in v.out_edges() {
                    blocked[e.to().fix().index()] = true;
                }
            }
            if !dropped.contains(&true) {
                return;
            }
            let old: Vec<(DVec2, Vertex)> = delaunay
                .vertices()
                .filter(|v| !dropped[v.fix().index()])
                .map(|v| {
                    (
                        DVec2::new(v.position().x, v.position().y),
                        vertices[v.fix().index()],
                    )
                })
                .collect();
            *delaunay = DelaunayTriangulation::new();
            vertices.clear();
            for (p, v) in old {
                insert(delaunay, vertices, p, v);
            }
        }
    }

    /// The face's highest-scoring candidate point and its score, or `None` if it has no error.
    fn best_candidate(&self, vertices: &[Vertex], face: Face<'_>) -> Option<(f64, DVec2)> {
        let surface = self.surface;
        let map = |v: spade::handles::VertexHandle<'_, Point2<f64>>| {
            DVec2::new(v.position().x, v.position().y)
        };
        let [a, b, c] = face.vertices().map(map);
        let corners = face.vertices().map(|v| &vertices[v.fix().index()]);
        let lifted = corners.map(|v| v.position.truncate().as_dvec2());
        let area = 0.5
            * (lifted[1] - lifted[0])
                .perp_dot(lifted[2] - lifted[0])
                .abs();
        let third = 1.0 / 3.0;
        let centroid = (a + b + c) / 3.0;
        let mut best = (self.deviation(corners, [third; 3]) * area, centroid);
        for edge in face.adjacent_edges() {
            let [p, q] = [edge.from(), edge.to()].map(map);
            let ends = [edge.from(), edge.to()].map(|v| &vertices[v.fix().index()]);
            let on_outline = edge.rev().is_outer_edge();
            let m = if on_outline {
                surface.outline_midpoint(p, q)
            } else {
                0.5 * (p + q)
            };
            let mut score = self.deviation([ends[0], ends[1], ends[0]], [0.5, 0.5, 0.0]) * area;
            if on_outline {
                // How far the chord strays from the true outline, as the camera sees it.
                let [lp, lq] = ends.map(|v| v.position.truncate().as_dvec2());
                let sagitta = (surface.lift(m).truncate().as_dvec2() - 0.5 * (lp + lq)).length();
                if sagitta > self.outline_tolerance {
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
}

#[cfg(test)]
#[path = "adaptive_tests.rs"]
mod tests;
