//! Sample points → `spade` Delaunay triangulation → a [`Mesh`] lifted onto the surface.
//!
//! Points are triangulated in a 2D map of the surface (for the sphere, its azimuthal-equidistant
//! map; for a heightfield, its (x, y) plane) and each vertex is then lifted into 3D. The
//! triangles keep their connectivity; the camera sees them as straight-edged triangles between
//! the lifted vertices.

use std::collections::HashMap;

use rustc_hash::{FxHashMap, FxHashSet};

use glam::{DVec2, I64Vec2, Vec3};
use spade::{DelaunayTriangulation, Point2, Triangulation};

use crate::Error;

/// A triangle mesh of the visible part of a surface.
///
/// Invariants (checked by [`Mesh::sanity_check`]): every triangle is counter-clockwise seen from
/// the viewer (+z) and has positive projected area; the silhouette edges form one closed loop.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// Vertex positions on the surface.
    pub positions: Vec<Vec3>,
    /// Triangles as indices into `positions`, counter-clockwise seen from +z.
    pub triangles: Vec<[u32; 3]>,
    /// The boundary of the mesh's projection: edges that belong to one triangle only.
    pub silhouette: Vec<SilhouetteEdge>,
}

/// An edge on the outline of the mesh, with the one triangle it belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SilhouetteEdge {
    /// The edge's two vertices, in the triangle's counter-clockwise order.
    pub vertices: [u32; 2],
    /// The triangle the edge belongs to.
    pub triangle: u32,
}

impl Mesh {
    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.triangles.len()
    }

    /// The three corners of triangle `t`.
    pub fn corners(&self, t: usize) -> [Vec3; 3] {
        self.triangles[t].map(|i| self.positions[i as usize])
    }

    /// Mean edge length in 3D (each triangle's three edges; interior edges counted twice): the h
    /// in "error ∝ hᵖ".
    pub fn mean_edge_length(&self) -> f32 {
        let total: f32 = (0..self.num_triangles())
            .map(|t| {
                let [a, b, c] = self.corners(t);
                (b - a).length() + (c - b).length() + (a - c).length()
            })
            .sum();
        total / (3 * self.num_triangles()).max(1) as f32
    }

    /// The silhouette's vertices in order around the outline, from the first edge's start; it
    /// stops where the loop closes (or, on a broken mesh, where it breaks off or has taken as
    /// many steps as there are edges).
    pub fn silhouette_loop(&self) -> Vec<u32> {
        let next: HashMap<u32, u32> = self
            .silhouette
            .iter()
            .map(|e| (e.vertices[0], e.vertices[1]))
            .collect();
        let Some(first) = self.silhouette.first().map(|e| e.vertices[0]) else {
            return Vec::new();
        };
        let mut outline = vec![first];
        let mut at = next.get(&first).copied();
        while let Some(v) = at.filter(|&v| v != first && outline.len() <= self.silhouette.len()) {
            outline.push(v);
            at = next.get(&v).copied();
        }
        outline
    }

    /// Checks the mesh invariants; returns what is broken.
    pub fn sanity_check(&self) -> Result<(), String> {
        let n = self.positions.len() as u32;
        for (t, tri) in self.triangles.iter().enumerate() {
            if tri.iter().any(|&i| i >= n) {
                return Err(format!("triangle {t} has an index out of range: {tri:?}"));
            }
            let [a, b, c] = self.corners(t);
            let area2 = (b - a).truncate().perp_dot((c - a).truncate());
            if area2 <= 0.0 {
                return Err(format!(
                    "triangle {t} is degenerate or clockwise (2·area {area2})"
                ));
            }
        }
        if self.silhouette.len() < 3 {
            return Err(format!("silhouette has {} edges", self.silhouette.len()));
        }
        // Each silhouette vertex starts exactly one edge and ends exactly one: a closed loop.
        let mut starts = HashMap::new();
        for edge in &self.silhouette {
            if starts.insert(edge.vertices[0], edge.vertices[1]).is_some() {
                return Err(format!(
                    "silhouette vertex {} starts two edges",
                    edge.vertices[0]
                ));
            }
        }
        let first = self.silhouette[0].vertices[0];
        let (mut at, mut steps) = (first, 0);
        loop {
            at = *starts.get(&at).ok_or("silhouette is not closed")?;
            steps += 1;
            if at == first {
                break;
            }
        }
        if steps != self.silhouette.len() {
            return Err("silhouette is more than one loop".into());
        }
        Ok(())
    }
}

/// Sample points closer than this (in map units, where the sphere's radius is about 1) are one
/// point: far below a pixel even at the largest image size.
pub const MERGE_DISTANCE: f64 = 1e-6;

/// Delaunay-triangulates sample points of a surface's 2D map with `spade` and lifts each vertex
/// onto the surface with `lift`. The lifted triangles must stay counter-clockwise seen from +z
/// (checked by [`Mesh::sanity_check`] in the tests).
///
/// Points closer than [`MERGE_DISTANCE`] are merged first (keeping the first), so near-duplicates
/// cannot produce slivers that round to zero area; the mesh may have fewer vertices than
/// `points`, and its vertices are read back from the triangulation, never assumed to match the
/// input. A triangle that still rounds to zero projected area in f32 after lifting is dropped:
/// it covers no pixel centre at any image size allowed.
pub fn triangulate(points: &[DVec2], lift: impl Fn(DVec2) -> Vec3) -> Result<Mesh, Error> {
    triangulate_points(merge_near_duplicates(points), points.len(), lift)
}

/// [`triangulate`] for sample points known to be finite and further than [`MERGE_DISTANCE`]
/// apart (the sphere's rings and the terrain's grid are spaced by at least 10⁻³ at the largest
/// `--vertices`), which skips the merge (its grid of cells was 8 % of the sphere's mesh stage).
/// The mesh is the one [`triangulate`] makes: the merge would keep every point, in order.
pub fn triangulate_distinct(points: &[DVec2], lift: impl Fn(DVec2) -> Vec3) -> Result<Mesh, Error> {
    let input: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p.x, p.y)).collect();
    debug_assert_eq!(input, merge_near_duplicates(points));
    triangulate_points(input, points.len(), lift)
}

fn triangulate_points(
    input: Vec<Point2<f64>>,
    asked: usize,
    lift: impl Fn(DVec2) -> Vec3,
) -> Result<Mesh, Error> {
    let delaunay = DelaunayTriangulation::<Point2<f64>>::bulk_load_stable(input).map_err(|e| {
        Error::invalid(
            "vertices",
            asked,
            format!("the sample points cannot be triangulated: {e:?}"),
        )
    })?;
    let positions: Vec<Vec3> = delaunay
        .vertices()
        .map(|v| {
            let p = v.position();
            lift(DVec2::new(p.x, p.y))
        })
        .collect();
    mesh_of(&delaunay, positions, asked)
}

/// The mesh of a triangulation whose vertices lift to `positions` (indexed as its vertices);
/// `asked` is the vertex count named in the error if it has no triangle.
pub(crate) fn mesh_of(
    delaunay: &DelaunayTriangulation<Point2<f64>>,
    positions: Vec<Vec3>,
    asked: usize,
) -> Result<Mesh, Error> {
    if delaunay.num_inner_faces() == 0 {
        return Err(Error::invalid(
            "vertices",
            asked,
            "the sample points are collinear: no triangle can be formed",
        ));
    }
    // spade's faces are counter-clockwise in (x, y), which is counter-clockwise seen from +z.
    // Each face's triangle index, NONE for the outer face and the faces dropped.
    const NONE: u32 = u32::MAX;
    let mut triangle_of = vec![NONE; delaunay.num_all_faces()];
    let mut triangles: Vec<[u32; 3]> = Vec::with_capacity(delaunay.num_inner_faces());
    for face in delaunay.inner_faces() {
        let tri = face.vertices().map(|v| v.fix().index() as u32);
        let [a, b, c] = tri.map(|i| positions[i as usize].truncate());
        if (b - a).perp_dot(c - a) > 0.0 {
            triangle_of[face.fix().index()] = triangles.len() as u32;
            triangles.push(tri);
        }
    }
    // The silhouette read from the triangulation's adjacency, in the order of
    // [`silhouette_edges`] (by triangle, then by the edge's place in it): edge k of a face runs
    // from its vertex k to vertex k + 1, and is on the outline if the face across it is the outer
    // face or was dropped. (No hashing: this was a tenth of the mesh stage.)
    let mut silhouette = Vec::new();
    for face in delaunay.inner_faces() {
        let t = triangle_of[face.fix().index()];
        if t == NONE {
            continue;
        }
        let tri = triangles[t as usize];
        for (k, edge) in face.adjacent_edges().into_iter().enumerate() {
            if triangle_of[edge.rev().face().fix().index()] == NONE {
                silhouette.push(SilhouetteEdge {
                    vertices: [tri[k], tri[(k + 1) % 3]],
                    triangle: t,
                });
            }
        }
    }
    debug_assert_eq!(silhouette, silhouette_edges(&triangles));
    Ok(Mesh {
        positions,
        triangles,
        silhouette,
    })
}

/// The finite points, keeping the first of any that lie within [`MERGE_DISTANCE`] of each other.
/// Kept points are binned in cells of that size, so a near-duplicate is found in its own cell or
/// one of the eight around it (a point just across a cell boundary included). The cells are keyed
/// by FxHash (SipHash's resistance to chosen keys buys nothing here, and cost a third of the mesh
/// stage), each holding the first kept point's index, later ones chained through `next`.
fn merge_near_duplicates(points: &[DVec2]) -> Vec<Point2<f64>> {
    const NONE: u32 = u32::MAX;
    let cell = |p: DVec2| (p / MERGE_DISTANCE).floor().as_i64vec2();
    let mut first_in: FxHashMap<I64Vec2, u32> =
        FxHashMap::with_capacity_and_hasher(points.len(), Default::default());
    let mut kept: Vec<DVec2> = Vec::with_capacity(points.len());
    let mut next: Vec<u32> = Vec::with_capacity(points.len());
    for &p in points.iter().filter(|p| p.is_finite()) {
        let c = cell(p);
        let near = (-1..=1).any(|dx| {
            (-1..=1).any(|dy| {
                let mut at = first_in
                    .get(&(c + I64Vec2::new(dx, dy)))
                    .copied()
                    .unwrap_or(NONE);
                while at != NONE {
                    if kept[at as usize].distance(p) < MERGE_DISTANCE {
                        return true;
                    }
                    at = next[at as usize];
                }
                false
            })
        });
        if !near {
            let index = kept.len() as u32;
            kept.push(p);
            // Chain the new point in front of the cell's earlier ones.
            next.push(first_in.insert(c, index).unwrap_or(NONE));
        }
    }
    kept.into_iter().map(|p| Point2::new(p.x, p.y)).collect()
}

/// The edges that belong to exactly one triangle, in a deterministic order (by triangle, then
/// by the edge's place in it).
pub(crate) fn silhouette_edges(triangles: &[[u32; 3]]) -> Vec<SilhouetteEdge> {
    let key = |a: u32, b: u32| (u64::from(a) << 32) | u64::from(b);
    let mut directed: FxHashSet<u64> =
        FxHashSet::with_capacity_and_hasher(triangles.len() * 3, Default::default());
    for tri in triangles {
        for k in 0..3 {
            directed.insert(key(tri[k], tri[(k + 1) % 3]));
        }
    }
    let mut edges = Vec::new();
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if !directed.contains(&key(b, a)) {
                edges.push(SilhouetteEdge {
                    vertices: [a, b],
                    triangle: t as u32,
                });
            }
        }
    }
    edges
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{sphere, sphere_mesh};

    #[test]
    fn sphere_meshes_are_sane_at_every_size() {
        for n in [5u32, 6, 10, 25, 100, 400, 6400] {
            let mesh = sphere_mesh(n).unwrap();
            mesh.sanity_check()
                .unwrap_or_else(|e| panic!("--vertices {n}: {e}"));
        }
    }

    #[test]
    fn coarsest_mesh_is_four_triangles() {
        let mesh = sphere_mesh(5).unwrap();
        assert_eq!(mesh.num_vertices(), 5);
        assert_eq!(mesh.num_triangles(), 4);
        assert_eq!(mesh.silhouette.len(), 4);
    }

    #[test]
    fn silhouette_vertices_are_exactly_on_the_circle() {
        let mesh = sphere_mesh(400).unwrap();
        for edge in &mesh.silhouette {
            for &v in &edge.vertices {
                let p = mesh.positions[v as usize];
                assert_eq!(p.z, 0.0);
                assert!((p.truncate().length() - 1.0).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn mesh_covers_the_silhouette_polygon() {
        // Euler's formula for a triangulated disc: T = 2V − B − 2, with B boundary vertices.
        // Any hole or overlap breaks it.
        for n in [25u32, 400, 1600] {
            let mesh = sphere_mesh(n).unwrap();
            let (v, b) = (mesh.num_vertices(), mesh.silhouette.len());
            assert_eq!(mesh.num_triangles(), 2 * v - b - 2, "--vertices {n}");
            // And the projected areas add up to the inscribed polygon's area.
            let area: f32 = (0..mesh.num_triangles())
                .map(|t| {
                    let [a, b, c] = mesh.corners(t);
                    0.5 * (b - a).truncate().perp_dot((c - a).truncate())
                })
                .sum();
            let polygon = 0.5 * b as f32 * (std::f32::consts::TAU / b as f32).sin();
            assert!(
                (area - polygon).abs() < 1e-4,
                "--vertices {n}: {area} vs {polygon}"
            );
        }
    }

    #[test]
    fn duplicate_points_are_merged_not_fatal() {
        let mut points = sphere::hemisphere_samples(25);
        points.extend_from_slice(&points.clone());
        points.push(DVec2::new(1e-17, 0.0));
        let mesh = triangulate(&points, sphere::lift_from_map).unwrap();
        mesh.sanity_check().unwrap();
        assert!(mesh.num_vertices() < points.len());
    }

    #[test]
    fn collinear_points_are_an_error() {
        let points = [DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)];
        assert!(triangulate(&points, sphere::lift_from_map).is_err());
    }
}
