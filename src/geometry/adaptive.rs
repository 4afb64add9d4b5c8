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
//! drop, in two rounds, every vertex off the outline whose triangles all have no deviation
//!     (the unlit side: ambient only, any mesh draws it exactly)
//! score each triangle at its centroid and its three edge midpoints m:
//!   score = deviation(m)² · projected area          (its share of the image's squared error)
//!   an outline edge further than the tolerance from the true outline goes first
//! repeat until the budget is spent:
//!   insert the best candidate of the highest-scoring triangle (a priority queue)
//!   score again only the triangles around the new vertex and their neighbours
//! keep the uniform mesh instead unless the adaptive one is predicted clearly closer (with the
//! averaged normals, by at least a fifth of the squared error)
//! ```
//!
//! Each insertion is located from a corner of the triangle it refines and changes only the
//! triangles around the new vertex, so a vertex costs O(log n) (the queue) and the whole
//! sampler O(n log n); an earlier version rescanned every triangle per batch of n/8 insertions,
//! which grew as n² (docs/speed-accuracy.md, "Issue 12, third pass").
//!
//! "Exact colour at that pixel" is the curved surface under the pixel where the flat triangle's
//! point projects, as the analytic reference sees it, so the score is the error the renderer will
//! make there. The last step is needed because the lecture's averaged vertex normals are less
//! accurate on an irregular mesh than on the regular ring mesh: on the sphere in Phong mode every
//! placement tried lost more to the normals than it gained, and the check keeps the ring mesh
//! (measured in docs/objects-and-lights.md). Everything is deterministic: the same scene gives
//! the same points in the same order.

use std::collections::BinaryHeap;

use glam::{DVec2, Vec3};
use spade::handles::{FixedFaceHandle, InnerTag};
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
    /// About `vertices` uniform samples of the map, covering its outline, further apart than
    /// [`MERGE_DISTANCE`] (they are triangulated without the merge).
    fn uniform_samples(&self, vertices: u32) -> Vec<DVec2>;
    /// The point of the exact outline halfway between outline points `a` and `b`.
    fn outline_midpoint(&self, a: DVec2, b: DVec2) -> DVec2;
    /// The map point of the exact surface the camera sees at image point `xy` (top-down view).
    fn map_at_image(&self, xy: DVec2) -> DVec2;
    /// The share of the budget the uniform start takes (see `refine`).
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

/// Rounds of [`Sampler::decimate`]: the first drops every quiet vertex, the second what the
/// first made quiet.
const DECIMATION_ROUNDS: usize = 2;

/// What the renderer interpolates across a triangle, and so what the sampler refines for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Vertex colours (Gouraud; also used for flat shading).
    #[default]
    Colour,
    /// Vertex normals, the colour computed per pixel (Phong).
    Normal,
    /// One colour per triangle, lit at its centroid with its face normal (flat shading).
    Face,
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
/// no triangle has any error left. (The tests' view of the sampler: [`adaptive_mesh`] builds its
/// mesh from `refine`'s triangulation directly.)
#[cfg(test)]
pub fn adaptive_samples(
    surface: &impl MapSurface,
    budget: u32,
    outline_tolerance: f64,
    interpolation: Interpolation,
    colour: impl Fn(Vec3, Vec3) -> Vec3,
) -> Vec<DVec2> {
    let (delaunay, _) = refine(surface, budget, outline_tolerance, interpolation, &colour);
    delaunay.vertices().map(map_point).collect()
}

/// The triangulation `adaptive_samples` ends with, and the exact surface at its vertices
/// (indexed as the triangulation's vertices).
///
/// The refinement is greedy and local: every triangle's best candidate waits in a priority queue
/// keyed by its score; the best is inserted (located from a corner of its triangle, so in constant
/// time), and only the triangles around the new vertex, whose corners changed, and their
/// neighbours, whose outline edges may have become interior, are scored again. Entries of
/// triangles changed since they were queued are recognised by a stamp and skipped. So a vertex
/// costs O(log n), not a rescan of the mesh.
fn refine<S: MapSurface, C: Fn(Vec3, Vec3) -> Vec3>(
    surface: &S,
    budget: u32,
    outline_tolerance: f64,
    interpolation: Interpolation,
    colour: &C,
) -> (Delaunay, Vec<Vertex>) {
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
        colour,
        interpolation,
        outline_tolerance,
    };
    let asked = ((budget as f64 * surface.start_fraction()) as u32).clamp(5, budget.max(5));
    let mut delaunay = bulk_load(surface.uniform_samples(asked));
    let mut vertices: Vec<Vertex> = Vec::with_capacity(budget as usize);
    vertices.extend(delaunay.vertices().map(|v| exact(map_point(v))));
    sampler.decimate(&mut delaunay, &mut vertices);

    // A face's entries are valid while their stamp is the face's current one.
    let mut stamps: Vec<u32> = vec![0; delaunay.num_all_faces()];
    let mut queue: BinaryHeap<Candidate> = BinaryHeap::with_capacity(2 * budget as usize);
    for face in delaunay.inner_faces() {
        if let Some((score, point)) = sampler.best_candidate(&vertices, face) {
            queue.push(Candidate {
                score,
                face: face.fix(),
                stamp: 0,
                point,
            });
        }
    }
    let mut touched: Vec<FixedFaceHandle<InnerTag>> = Vec::new();
    while delaunay.num_vertices() < budget as usize {
        let Some(best) = queue.pop() else { break };
        let face = best.face.index();
        if stamps[face] != best.stamp {
            continue;
        }
        // The face is about to change (or, if the point is refused, not to be tried again).
        stamps[face] = stamps[face].wrapping_add(1);
        let corners = delaunay.face(best.face).vertices();
        let corner = corners[0].fix();
        let near = corners
            .iter()
            .any(|v| map_point(*v).distance(best.point) < MERGE_DISTANCE);
        if near {
            continue;
        }
        let before = delaunay.num_vertices();
        let Ok(new) = delaunay.insert_with_hint(Point2::new(best.point.x, best.point.y), corner)
        else {
            continue;
        };
        if delaunay.num_vertices() == before {
            continue;
        }
        vertices.push(exact(best.point));
        stamps.resize(delaunay.num_all_faces(), 0);
        // The faces around the new vertex and the faces next to them.
        touched.clear();
        // (Their neighbours only when the new vertex is on the outline: only then can an edge of
        // theirs have stopped being an outline edge, which changes their candidates.)
        let on_outline = delaunay
            .vertex(new)
            .out_edges()
            .any(|e| e.is_part_of_convex_hull());
        for edge in delaunay.vertex(new).out_edges() {
            if let Some(f) = edge.face().as_inner() {
                touched.push(f.fix());
            }
            if !on_outline {
                continue;
            }
            if let Some(f) = edge.next().rev().face().as_inner() {
                touched.push(f.fix());
            }
        }
        touched.sort_unstable_by_key(|f| f.index());
        touched.dedup();
        for &f in &touched {
            let index = f.index();
            stamps[index] = stamps[index].wrapping_add(1);
            if let Some((score, point)) = sampler.best_candidate(&vertices, delaunay.face(f)) {
                queue.push(Candidate {
                    score,
                    face: f,
                    stamp: stamps[index],
                    point,
                });
            }
        }
    }
    (delaunay, vertices)
}

/// A triangle's best candidate point, queued by its score; ties go to the lower face index, so
/// the order is deterministic.
struct Candidate {
    score: f64,
    face: FixedFaceHandle<InnerTag>,
    stamp: u32,
    point: DVec2,
}

impl PartialEq for Candidate {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == std::cmp::Ordering::Equal
    }
}

impl Eq for Candidate {}

impl PartialOrd for Candidate {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Candidate {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.score
            .total_cmp(&other.score)
            .then_with(|| other.face.index().cmp(&self.face.index()))
            .then_with(|| other.stamp.cmp(&self.stamp))
    }
}

type Delaunay = DelaunayTriangulation<Point2<f64>>;

/// The triangulation of `points` in their order (spade's stable bulk load; exact duplicates
/// dropped).
fn bulk_load(points: Vec<DVec2>) -> Delaunay {
    let points = points.into_iter().map(|p| Point2::new(p.x, p.y)).collect();
    Delaunay::bulk_load_stable(points).unwrap_or_default()
}

fn map_point(v: spade::handles::VertexHandle<'_, Point2<f64>>) -> DVec2 {
    DVec2::new(v.position().x, v.position().y)
}

/// The adaptive samples (`refine`), triangulated and lifted: the adaptive counterpart of a uniform mesh —
/// unless it is not predicted clearly closer to the exact surface than the uniform mesh of the
/// same budget ([`KEEP_ADAPTIVE_BELOW`]), in which case that is returned.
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
    let (delaunay, vertices) = refine(surface, budget, outline_tolerance, interpolation, &colour);
    let positions = vertices.iter().map(|v| v.position).collect();
    let adaptive = triangulate::mesh_of(&delaunay, positions, budget as usize)?;
    let uniform =
        triangulate::triangulate_distinct(&surface.uniform_samples(budget), |p| surface.lift(p))?;
    let error = |mesh: &Mesh| predicted_error(surface, mesh, interpolation, &colour);
    Ok(
        if error(&adaptive) < KEEP_ADAPTIVE_BELOW * error(&uniform) {
            adaptive
        } else {
            uniform
        },
    )
}

/// The adaptive mesh is kept only if its [`predicted_error`] is below this fraction of the
/// uniform mesh's. The prediction (three probes per triangle) is not the image's error: where it
/// put the adaptive mesh 0.5 % and 3 % ahead (terrain hills and the sphere, Gouraud, 25,600 and
/// 6,400 vertices, 512 px), the rendered float RMSE was 40 % and 4 % worse than the uniform
/// mesh's; wherever it predicted at least 45 % less squared error, the render was closer too
/// (docs/speed-accuracy.md, "Issue 12, third pass").
const KEEP_ADAPTIVE_BELOW: f64 = 0.8;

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
    // Not the sampler's candidate points (centroid, edge midpoints), where it has driven the
    // error down on purpose: probing there favoured the adaptive mesh (hills, Gouraud, 25,600
    // vertices: predicted closer, measured 0.21 against the uniform mesh's 0.15 levels).
    const PROBES: [[f32; 3]; 3] = [
        [2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0],
        [1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
        [1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0],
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
            Interpolation::Face => {
                let [a, b, c] = v.map(|v| v.position);
                let n = (b - a).cross(c - a).normalize_or(Vec3::Z);
                (self.colour)((a + b + c) / 3.0, n)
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

    /// Drops, in at most [`DECIMATION_ROUNDS`] rounds, vertices off the outline all of whose
    /// triangles interpolate without error, neighbours together.
    ///
    /// Each round scores every triangle and rebuilds the triangulation, so the rounds are
    /// bounded. An earlier version dropped no two neighbours in one round and ran until nothing
    /// was left to drop: the rounds numbered about the width of the unlit region in vertices, √n,
    /// and made the sampler n^1.5; bounded to two rounds, that version kept most of the unlit
    /// side. The triangles that replace a quiet region are quiet themselves wherever the colour
    /// there is constant (the ambient-only side), and any that are not are refined again.
    fn decimate(&self, delaunay: &mut Delaunay, vertices: &mut Vec<Vertex>) {
        let mut rounds = 0;
        loop {
            // Each triangle scored once per round: quiet if it has nothing to refine.
            let mut quiet_face = vec![false; delaunay.num_all_faces()];
            for f in delaunay.inner_faces() {
                quiet_face[f.fix().index()] = self.best_candidate(vertices, f).is_none();
            }
            let mut on_outline = vec![false; delaunay.num_vertices()];
            for e in delaunay.convex_hull() {
                on_outline[e.from().fix().index()] = true;
            }
            let mut dropped = vec![false; delaunay.num_vertices()];
            for v in delaunay.vertices() {
                let i = v.fix().index();
                // The outer face is never quiet, so outline vertices stay.
                if on_outline[i] || !v.out_edges().all(|e| quiet_face[e.face().fix().index()]) {
                    continue;
                }
                dropped[i] = true;
            }
            if !dropped.contains(&true) {
                return;
            }
            let (points, kept): (Vec<DVec2>, Vec<Vertex>) = delaunay
                .vertices()
                .filter(|v| !dropped[v.fix().index()])
                .map(|v| (map_point(v), vertices[v.fix().index()]))
                .unzip();
            // The stable bulk load keeps the order (the points are distinct: they were vertices).
            *delaunay = bulk_load(points);
            *vertices = kept;
            rounds += 1;
            if rounds == DECIMATION_ROUNDS {
                return;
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
        for (k, edge) in face.adjacent_edges().into_iter().enumerate() {
            let [p, q] = [edge.from(), edge.to()].map(map);
            let ends = [edge.from(), edge.to()].map(|v| &vertices[v.fix().index()]);
            // Edge k runs from corner k to corner k + 1.
            let mut midpoint = [0.0; 3];
            midpoint[k] = 0.5;
            midpoint[(k + 1) % 3] = 0.5;
            let on_outline = edge.rev().is_outer_edge();
            let m = if on_outline {
                surface.outline_midpoint(p, q)
            } else {
                0.5 * (p + q)
            };
            let mut score = self.deviation(corners, midpoint) * area;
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
