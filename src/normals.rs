//! The three kinds of normal the lecture compares: per face, averaged per vertex, and exact.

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::sphere;
    use crate::triangulate::sphere_mesh;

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
    fn face_normal_is_perpendicular_to_the_face() {
        let mesh = sphere_mesh(25).unwrap();
        for (t, n) in face_normals(&mesh).iter().enumerate() {
            let [a, b, c] = mesh.corners(t);
            assert!(n.dot(b - a).abs() < 1e-5 && n.dot(c - a).abs() < 1e-5);
        }
    }
}
