//! The three kinds of normal the lecture compares: per face, averaged per vertex, and exact.

use std::collections::HashMap;

use glam::Vec3;

use crate::triangulate::Mesh;

/// One unit normal per triangle, perpendicular to its plane and facing the viewer (the
/// triangles are counter-clockwise seen from +z): the normals of flat shading.
pub fn face_normals(mesh: &Mesh) -> Vec<Vec3> {
    (0..mesh.num_triangles())
        .map(|t| {
            let [a, b, c] = mesh.corners(t);
            (b - a).cross(c - a).normalize_or(Vec3::Z)
        })
        .collect()
}

/// One unit normal per vertex: the average of the normals of the faces around it, each weighted
/// by the face's angle at that vertex (Thürmer and Wüthrich, 1998).
///
/// The lecture's "average of the normals of all the surfaces it is part of" leaves the weights
/// open. Angle weights are used because they depend only on the surface around the vertex, not on
/// how the triangulation happened to split it: cutting one face into two adds no weight, whereas an
/// unweighted average would count that direction twice, and area weights let one long sliver
/// dominate. A vertex whose weighted normals cancel (possible only on a folded mesh) falls back
/// to the unweighted sum, then to +z.
pub fn vertex_normals(mesh: &Mesh, face_normals: &[Vec3]) -> Vec<Vec3> {
    let mut weighted = vec![Vec3::ZERO; mesh.num_vertices()];
    let mut plain = vec![Vec3::ZERO; mesh.num_vertices()];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let corners = mesh.corners(t);
        for k in 0..3 {
            let at = corners[k];
            let angle = (corners[(k + 1) % 3] - at).angle_between(corners[(k + 2) % 3] - at);
            weighted[tri[k] as usize] += angle * face_normals[t];
            plain[tri[k] as usize] += face_normals[t];
        }
    }
    weighted
        .iter()
        .zip(&plain)
        .map(|(w, p)| {
            w.try_normalize()
                .or_else(|| p.try_normalize())
                .unwrap_or(Vec3::Z)
        })
        .collect()
}

/// The vertex normals with the mesh split at creases (`--crease`): where two triangles meet along
/// an edge at more than `crease_deg` degrees (the angle between their face normals), each side
/// keeps its own normal, so the vertex is duplicated there; across gentler edges normals are
/// averaged as in [`vertex_normals`]. This is the "clever modelling technique" the lecture hints
/// at for sharp edges: a cube split at 30° has one vertex per face at each corner, as flat shading
/// does, while a finely meshed sphere (a few degrees between neighbours) is left whole.
///
/// Around each vertex the triangles are grouped by joining neighbours across smooth edges; each
/// group becomes one vertex with the angle-weighted average of its faces. The first group of a
/// vertex keeps its index (so silhouette edges stay valid), the others are appended. If nothing is
/// split the mesh and normals are exactly those of [`vertex_normals`].
pub fn split_at_creases(mesh: &Mesh, face_normals: &[Vec3], crease_deg: f32) -> (Mesh, Vec<Vec3>) {
    // A small tolerance so coplanar triangles (angle 0 up to rounding) are never split.
    let limit = crease_deg.to_radians().cos() - 1e-6;
    let corners = 3 * mesh.num_triangles();
    let mut parent: Vec<usize> = (0..corners).collect();
    fn root(parent: &mut [usize], mut c: usize) -> usize {
        while parent[c] != c {
            parent[c] = parent[parent[c]];
            c = parent[c];
        }
        c
    }
    // Corner c = 3·t + k. Join the corners of two triangles at each end of a smooth shared edge.
    let mut edges: HashMap<(u32, u32), (usize, usize)> = HashMap::with_capacity(corners);
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let key = (a.min(b), a.max(b));
            let Some((s, ks)) = edges.remove(&key) else {
                edges.insert(key, (t, k));
                continue;
            };
            if face_normals[s].dot(face_normals[t]) < limit {
                continue;
            }
            let other = mesh.triangles[s];
            for (v, here) in [(a, 3 * t + k), (b, 3 * t + (k + 1) % 3)] {
                let there = 3 * s + if other[ks] == v { ks } else { (ks + 1) % 3 };
                let (x, y) = (root(&mut parent, here), root(&mut parent, there));
                parent[x.max(y)] = x.min(y);
            }
        }
    }
    // One vertex per group: the group of a vertex's first corner keeps its index.
    let mut id = vec![u32::MAX; corners];
    let mut first = vec![u32::MAX; mesh.num_vertices()];
    let mut positions = mesh.positions.clone();
    for c in 0..corners {
        let r = root(&mut parent, c);
        if id[r] == u32::MAX {
            let v = mesh.triangles[c / 3][c % 3];
            id[r] = if first[v as usize] == u32::MAX {
                first[v as usize] = v;
                v
            } else {
                positions.push(mesh.positions[v as usize]);
                positions.len() as u32 - 1
            };
        }
        id[c] = id[r];
    }
    if positions.len() == mesh.num_vertices() {
        return (mesh.clone(), vertex_normals(mesh, face_normals));
    }
    let triangles: Vec<[u32; 3]> = (0..mesh.num_triangles())
        .map(|t| [id[3 * t], id[3 * t + 1], id[3 * t + 2]])
        .collect();
    let split = Mesh {
        positions,
        triangles,
        silhouette: mesh.silhouette.clone(),
    };
    let normals = vertex_normals(&split, face_normals);
    (split, normals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::sphere;
    use crate::geometry::sphere_mesh;

    #[test]
    fn normals_are_unit_and_face_the_viewer() {
        let mesh = sphere_mesh(400).unwrap();
        let faces = face_normals(&mesh);
        let vertices = vertex_normals(&mesh, &faces);
        for n in faces.iter().chain(&vertices) {
            assert!((n.length() - 1.0).abs() < 1e-5);
            assert!(n.z > 0.0);
        }
    }

    #[test]
    fn averaged_normals_approach_the_exact_normal() {
        // Away from the silhouette (where only half a fan exists) the averaged normal converges
        // to the sphere's own normal as the mesh is refined.
        let worst_angle = |n: u32| {
            let mesh = sphere_mesh(n).unwrap();
            let normals = vertex_normals(&mesh, &face_normals(&mesh));
            mesh.positions
                .iter()
                .zip(&normals)
                .filter(|(p, _)| p.truncate().length() < 0.9)
                .map(|(p, n)| n.angle_between(sphere::normal(*p)))
                .fold(0.0f32, f32::max)
        };
        let (coarse, fine) = (worst_angle(100), worst_angle(1600));
        assert!(fine < coarse / 2.0, "coarse {coarse} fine {fine}");
        assert!(fine < 0.02, "fine mesh normals off by {fine} rad");
    }

    #[test]
    fn creases_split_the_cube_but_not_the_sphere() {
        let cube = crate::geometry::solid::Solid::Cube.mesh(8).unwrap();
        let faces = face_normals(&cube);
        for (crease, count) in [(0.0, 24), (30.0, 24), (89.0, 24), (90.0, 8), (180.0, 8)] {
            let (split, normals) = split_at_creases(&cube, &faces, crease);
            assert_eq!(split.num_vertices(), count, "crease {crease}");
            if count == 24 {
                // Split: each vertex has its own face's normal, exactly.
                for (t, tri) in split.triangles.iter().enumerate() {
                    for &v in tri {
                        assert!((normals[v as usize] - faces[t]).length() < 1e-6);
                    }
                }
            }
        }
        let sphere = sphere_mesh(400).unwrap();
        let faces = face_normals(&sphere);
        let (split, normals) = split_at_creases(&sphere, &faces, 30.0);
        assert_eq!(split.num_vertices(), sphere.num_vertices());
        assert_eq!(normals, vertex_normals(&sphere, &faces));
        assert!(split_at_creases(&sphere, &faces, 1.0).0.num_vertices() > sphere.num_vertices());
    }

    #[test]
    fn face_normal_is_perpendicular_to_the_face() {
        let mesh = sphere_mesh(25).unwrap();
        for (t, n) in face_normals(&mesh).iter().enumerate() {
            let [a, b, c] = mesh.corners(t);
            assert!(n.dot(b - a).abs() < 1e-5 && n.dot(c - a).abs() < 1e-5);
        }
    }
}
