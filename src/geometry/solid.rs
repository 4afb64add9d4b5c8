//! The two solids with sharp edges: the cube [−1, 1]³ and the cylinder x² + y² ≤ 1, |z| ≤ 1
//! (axis z, which is up in the oblique view, so its side normal is (x, y, 0)).
//!
//! They are what a sphere cannot show: where two faces meet at an edge, the lecture's averaged
//! vertex normal points between them and Phong shading smears the edge away. Each face is sampled
//! in its own plane (a square for the cube, the side unrolled into a 2π × 2 rectangle, the caps as
//! discs), triangulated with spade ([`crate::triangulate::triangulate`]) and lifted into 3D. The
//! faces' samples coincide along their shared edges, and there the vertices are welded into one,
//! so a corner of the cube is one vertex with one averaged normal, as in an indexed draw; split
//! normals come from [`crate::normals::split_at_creases`].
//!
//! Every face is meshed, not only those the camera sees: the averaged normal at an edge needs the
//! hidden neighbour too (half of it comes from the face round the corner). The oblique view
//! ([`crate::solid`]) then draws only the triangles facing the camera.

use std::collections::HashMap;
use std::f64::consts::TAU;

use glam::{DVec2, DVec3, Vec3};

use crate::Error;
use crate::geometry::view::{View, ViewTransform};
use crate::triangulate::{self, Mesh};

/// A mesh with its face normals and (possibly empty) vertex normals, as the normals stage gives it.
pub type NormalMesh = (Mesh, Vec<Vec3>, Vec<Vec3>);

/// Which solid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Solid {
    /// The cube [−1, 1]³: six square faces.
    Cube,
    /// Radius 1, height 2 (z in [−1, 1]), with both caps.
    Cylinder,
}

/// One planar or unrolled face: its samples in its own 2D plane and the lift into 3D. The lift
/// keeps the plane's counter-clockwise order counter-clockwise seen from outside.
struct Face {
    samples: Vec<DVec2>,
    lift: Box<dyn Fn(DVec2) -> DVec3>,
}

/// Welded vertices closer than this are one (far below any sample spacing the vertex limit allows).
const WELD: f64 = 1e-4;

impl Solid {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Solid::Cube => "cube",
            Solid::Cylinder => "cylinder",
        }
    }

    /// The whole closed surface with about `vertices` welded vertices, every triangle
    /// counter-clockwise seen from outside. The cube's coarsest mesh (`vertices` ≤ 8) is the
    /// lecture's: 8 corners, 12 triangles.
    pub fn mesh(self, vertices: u32) -> Result<Mesh, Error> {
        let faces = match self {
            Solid::Cube => cube_faces(vertices),
            Solid::Cylinder => cylinder_faces(vertices),
        };
        let mut positions: Vec<Vec3> = Vec::new();
        let mut triangles = Vec::new();
        let mut index: HashMap<[i64; 3], u32> = HashMap::new();
        for face in &faces {
            // Triangulated in the face's own plane (z = 0 there), then lifted.
            let flat = triangulate::triangulate(&face.samples, |p| p.as_vec2().extend(0.0))?;
            // spade's stable bulk load keeps the samples' order, so (none being merged) vertex i
            // is sample i: lifted from its f64 value, faces sharing an edge compute the same
            // floats there and weld exactly.
            let exact = flat.num_vertices() == face.samples.len();
            let ids: Vec<u32> = (0..flat.num_vertices())
                .map(|i| {
                    let p = if exact {
                        face.samples[i]
                    } else {
                        flat.positions[i].truncate().as_dvec2()
                    };
                    let q = (face.lift)(p);
                    let key = (q / WELD).round().as_i64vec3().to_array();
                    *index.entry(key).or_insert_with(|| {
                        positions.push(q.as_vec3());
                        positions.len() as u32 - 1
                    })
                })
                .collect();
            triangles.extend(flat.triangles.iter().map(|t| t.map(|v| ids[v as usize])));
        }
        Ok(Mesh {
            positions,
            triangles,
            silhouette: Vec::new(),
        })
    }

    /// Where the ray `origin + t·direction` first enters the solid (model space), with the exact
    /// outward unit normal there: constant on each face of the cube, (x, y, 0) on the cylinder's
    /// side, ±z on its caps. `None` if it misses.
    pub fn hit(self, origin: DVec3, direction: DVec3) -> Option<(DVec3, DVec3)> {
        match self {
            Solid::Cube => hit_cube(origin, direction),
            Solid::Cylinder => hit_cylinder(origin, direction),
        }
    }

    /// Points whose convex hull, projected, is the solid's outline seen from any direction: the
    /// cube's 8 corners, or 720 points round each of the cylinder's rims (a polygon within
    /// 1e-5 of the circle).
    pub fn outline_points(self) -> Vec<Vec3> {
        match self {
            Solid::Cube => (0..8)
                .map(|c| {
                    let s = |bit| if c & bit == 0 { -1.0 } else { 1.0 };
                    Vec3::new(s(1), s(2), s(4))
                })
                .collect(),
            Solid::Cylinder => (0..1440)
                .map(|k| {
                    let theta = TAU * (k % 720) as f64 / 720.0;
                    let z = if k < 720 { -1.0 } else { 1.0 };
                    Vec3::new(theta.cos() as f32, theta.sin() as f32, z)
                })
                .collect(),
        }
    }
}

/// The oblique camera framing the solid scaled by `scale`: its outline centred, filling the image
/// as the terrain does.
pub fn view_transform(solid: Solid, scale: Vec3, view: View) -> ViewTransform {
    let points = solid.outline_points().into_iter();
    ViewTransform::of_points(view, points.map(|p| (p * scale).as_dvec3()))
}

/// The triangles facing the camera (`to_camera` · face normal > 0), with only the vertices they
/// use: for a convex solid they tile its outline without overlapping. `vertex` may be empty.
/// The silhouette becomes the edges of one kept triangle only.
pub fn facing((mesh, face, vertex): NormalMesh, to_camera: Vec3) -> NormalMesh {
    let kept: Vec<usize> = (0..mesh.num_triangles())
        .filter(|&t| face[t].dot(to_camera) > 1e-6)
        .collect();
    let mut id = vec![u32::MAX; mesh.num_vertices()];
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let triangles: Vec<[u32; 3]> = kept
        .iter()
        .map(|&t| {
            mesh.triangles[t].map(|v| {
                if id[v as usize] == u32::MAX {
                    id[v as usize] = positions.len() as u32;
                    positions.push(mesh.positions[v as usize]);
                    if !vertex.is_empty() {
                        normals.push(vertex[v as usize]);
                    }
                }
                id[v as usize]
            })
        })
        .collect();
    let silhouette = triangulate::silhouette_edges(&triangles);
    let face = kept.iter().map(|&t| face[t]).collect();
    let mesh = Mesh {
        positions,
        triangles,
        silhouette,
    };
    (mesh, face, normals)
}

/// A world mesh and its normals in view space ([`ViewTransform::apply`], normals rotated): what
/// the overlays draw with the top-down camera's projection.
pub fn in_view(transform: &ViewTransform, (mesh, face, vertex): NormalMesh) -> NormalMesh {
    let rotate = |ns: Vec<Vec3>| ns.into_iter().map(|n| transform.direction(n)).collect();
    let mesh = Mesh {
        positions: mesh.positions.iter().map(|&p| transform.apply(p)).collect(),
        ..mesh
    };
    (mesh, rotate(face), rotate(vertex))
}

/// Points i/(n − 1) of the way across [−1, 1], the same floats on every face that shares them.
fn steps(n: usize) -> impl Iterator<Item = f64> + Clone {
    (0..n).map(move |i| -1.0 + 2.0 * i as f64 / (n - 1) as f64)
}

/// The six faces, each a k × k grid with 6k² ≈ `vertices` (k ≥ 2).
fn cube_faces(vertices: u32) -> Vec<Face> {
    let k = ((vertices as f64 / 6.0).sqrt().round() as usize).max(2);
    let grid: Vec<DVec2> = steps(k)
        .flat_map(|v| steps(k).map(move |u| DVec2::new(u, v)))
        .collect();
    let mut faces = Vec::new();
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            // (t1, t2, n) right-handed: counter-clockwise in (u, v) is counter-clockwise from outside.
            let (mut t1, mut t2) = (DVec3::ZERO, DVec3::ZERO);
            t1[(axis + 1) % 3] = 1.0;
            t2[(axis + 2) % 3] = 1.0;
            if sign < 0.0 {
                std::mem::swap(&mut t1, &mut t2);
            }
            let mut n = DVec3::ZERO;
            n[axis] = sign;
            faces.push(Face {
                samples: grid.clone(),
                lift: Box::new(move |p| n + p.x * t1 + p.y * t2),
            });
        }
    }
    faces
}

/// The side unrolled (arc length s = θ across, z up) as a grid of `columns` × `rows`, and the two
/// caps as discs of concentric rings whose outer ring has the side's columns, so they weld.
fn cylinder_faces(vertices: u32) -> Vec<Face> {
    // Spacing h over the area 2π·2 + 2·π ≈ 18.85.
    let h = (6.0 * std::f64::consts::PI / vertices.max(16) as f64).sqrt();
    let columns = ((TAU / h).round() as usize).max(6);
    let rows = (((2.0 / h).round() as usize) + 1).max(2);
    let side: Vec<DVec2> = steps(rows)
        .flat_map(|z| (0..=columns).map(move |j| DVec2::new(TAU * j as f64 / columns as f64, z)))
        .collect();
    let rings = ((1.0 / h).round() as usize).max(1);
    let mut disc = vec![DVec2::ZERO];
    for ring in 1..=rings {
        let r = ring as f64 / rings as f64;
        let count = if ring == rings {
            columns
        } else {
            ((columns as f64 * r).round() as usize).max(6)
        };
        let turn = if ring % 2 == 1 { 0.5 } else { 0.0 };
        disc.extend((0..count).map(|j| {
            let theta = if ring == rings {
                TAU * j as f64 / count as f64
            } else {
                TAU * (j as f64 + turn) / count as f64
            };
            r * DVec2::new(theta.cos(), theta.sin())
        }));
    }
    // The bottom cap's plane is mirrored (x, −y) so its counter-clockwise faces −z.
    let bottom: Vec<DVec2> = disc.iter().map(|p| DVec2::new(p.x, -p.y)).collect();
    vec![
        Face {
            samples: side,
            lift: Box::new(|p| DVec3::new(p.x.cos(), p.x.sin(), p.y)),
        },
        Face {
            samples: disc,
            lift: Box::new(|p| p.extend(1.0)),
        },
        Face {
            samples: bottom,
            lift: Box::new(|p| DVec3::new(p.x, -p.y, -1.0)),
        },
    ]
}

/// Slabs: the ray enters the cube at the largest of the three entry parameters.
fn hit_cube(o: DVec3, d: DVec3) -> Option<(DVec3, DVec3)> {
    let (mut enter, mut leave, mut axis) = (f64::NEG_INFINITY, f64::INFINITY, 0);
    for a in 0..3 {
        if d[a] == 0.0 {
            if o[a].abs() > 1.0 {
                return None;
            }
            continue;
        }
        let (t1, t2) = ((-1.0 - o[a]) / d[a], (1.0 - o[a]) / d[a]);
        let (near, far) = (t1.min(t2), t1.max(t2));
        if near > enter {
            enter = near;
            axis = a;
        }
        leave = leave.min(far);
    }
    if enter > leave || !enter.is_finite() {
        return None;
    }
    let mut n = DVec3::ZERO;
    n[axis] = -d[axis].signum();
    Some((o + enter * d, n))
}

/// The nearest of the side's entry (x² + y² = 1 with |z| ≤ 1) and a cap's (z = ±1 facing the ray,
/// inside the unit disc).
fn hit_cylinder(o: DVec3, d: DVec3) -> Option<(DVec3, DVec3)> {
    let mut best: Option<(f64, DVec3)> = None;
    let mut consider = |t: f64, n: DVec3| {
        if best.is_none_or(|(b, _)| t < b) {
            best = Some((t, n));
        }
    };
    let a = d.x * d.x + d.y * d.y;
    if a > 0.0 {
        let b = o.x * d.x + o.y * d.y;
        let c = o.x * o.x + o.y * o.y - 1.0;
        let disc = b * b - a * c;
        if disc >= 0.0 {
            let t = (-b - disc.sqrt()) / a;
            let p = o + t * d;
            if p.z.abs() <= 1.0 {
                consider(t, DVec3::new(p.x, p.y, 0.0).normalize());
            }
        }
    }
    if d.z != 0.0 {
        let z = -d.z.signum(); // the cap that faces the ray
        let t = (z - o.z) / d.z;
        let p = o + t * d;
        if p.x * p.x + p.y * p.y <= 1.0 {
            consider(t, DVec3::new(0.0, 0.0, z));
        }
    }
    best.map(|(t, n)| (o + t * d, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_closed(mesh: &Mesh) {
        // Every edge is shared by exactly two triangles, once in each direction: closed, welded,
        // consistently wound.
        let mut directed = HashMap::new();
        for tri in &mesh.triangles {
            for k in 0..3 {
                let e = (tri[k], tri[(k + 1) % 3]);
                assert!(directed.insert(e, ()).is_none(), "edge {e:?} twice");
            }
        }
        for &(a, b) in directed.keys() {
            assert!(directed.contains_key(&(b, a)), "edge {a}-{b} has one side");
        }
    }

    #[test]
    fn the_coarsest_cube_is_the_lectures_and_meshes_are_closed() {
        let cube = Solid::Cube.mesh(8).unwrap();
        assert_eq!(cube.num_vertices(), 8);
        assert_eq!(cube.num_triangles(), 12);
        check_closed(&cube);
        for n in [8, 100, 400, 3000] {
            check_closed(&Solid::Cube.mesh(n).unwrap());
            let cyl = Solid::Cylinder.mesh(n).unwrap();
            check_closed(&cyl);
            let ratio = cyl.num_vertices() as f64 / n.max(16) as f64;
            assert!(
                (0.5..2.0).contains(&ratio),
                "cylinder {n}: {}",
                cyl.num_vertices()
            );
        }
    }

    #[test]
    fn triangles_face_outwards() {
        for solid in [Solid::Cube, Solid::Cylinder] {
            let mesh = solid.mesh(400).unwrap();
            for t in 0..mesh.num_triangles() {
                let [a, b, c] = mesh.corners(t);
                let n = (b - a).cross(c - a);
                assert!(
                    n.dot(a + b + c) > 0.0,
                    "{solid:?} triangle {t} faces inwards"
                );
            }
        }
    }

    #[test]
    fn rays_hit_the_near_face() {
        let down = DVec3::new(0.0, 0.0, -1.0);
        for solid in [Solid::Cube, Solid::Cylinder] {
            let (p, n) = solid.hit(DVec3::new(0.3, 0.2, 5.0), down).unwrap();
            assert!((p - DVec3::new(0.3, 0.2, 1.0)).length() < 1e-12);
            assert_eq!(n, DVec3::Z);
            assert!(solid.hit(DVec3::new(1.5, 0.0, 5.0), down).is_none());
        }
        // Sideways onto the cylinder's side at 45°: the normal is the radius.
        let (p, n) = Solid::Cylinder
            .hit(DVec3::new(5.0, 0.5f64.sqrt(), 0.0), DVec3::NEG_X)
            .unwrap();
        assert!((p - DVec3::new(0.5f64.sqrt(), 0.5f64.sqrt(), 0.0)).length() < 1e-12);
        assert!((n - p).length() < 1e-12);
    }
}
