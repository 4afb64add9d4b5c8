//! The model matrix and the lecture's normal matrix, `mat3(transpose(inverse(model)))`.
//!
//! Under a non-uniform scale the model matrix itself skews normals: a sphere scaled by (2, 1, ½)
//! into an ellipsoid keeps tangent vectors tangent, but its normals, transformed like tangents,
//! tilt away from the surface. The normal matrix, the inverse transpose of the model matrix's
//! linear part, keeps them perpendicular (for a tangent t and normal n with n·t = 0,
//! (M⁻ᵀn)·(Mt) = n·t = 0). Both are here, so a figure can show the wrong one next to the right one.
//!
//! A [`ModelTransform`] is built only from a scale that is safe to invert: every component finite
//! and positive, the smallest at least [`crate::scene::MIN_SCALE_RATIO`] of the largest. Anything flatter is
//! refused with an error naming `--scale`, instead of producing inf or meaningless normals
//! (`tests::an_ellipsoids_normals_through_the_normal_matrix_stay_unit`, which was this module's
//! example when the module was public).

use glam::{Mat3, Mat4, Quat, Vec3};

use crate::Error;
use crate::triangulate::Mesh;

pub use crate::scene::{NormalTransform, validate_scale};

/// A validated model matrix together with its normal matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelTransform {
    model: Mat4,
    normal_matrix: Mat3,
}

impl ModelTransform {
    /// A pure scale, the lecture's non-uniform scale: `Mat4::from_scale(scale)`.
    pub fn from_scale(scale: Vec3) -> Result<Self, Error> {
        Self::from_scale_rotation_translation(scale, Quat::IDENTITY, Vec3::ZERO)
    }

    /// model = translation · rotation · scale (the scale applied first), as
    /// `Mat4::from_scale_rotation_translation`. The scale is checked by [`validate_scale`]; the
    /// rotation is normalised.
    pub fn from_scale_rotation_translation(
        scale: Vec3,
        rotation: Quat,
        translation: Vec3,
    ) -> Result<Self, Error> {
        validate_scale(scale)?;
        if !rotation.is_finite() || rotation.length_squared() < 1e-12 || !translation.is_finite() {
            return Err(Error::invalid(
                "rotation",
                format!("{rotation} {translation}"),
                "the rotation must be a finite, non-zero quaternion and the translation finite",
            ));
        }
        let model = Mat4::from_scale_rotation_translation(scale, rotation.normalize(), translation);
        // The lecture's formula, literally.
        let normal_matrix = Mat3::from_mat4(model.inverse().transpose());
        Ok(ModelTransform {
            model,
            normal_matrix,
        })
    }

    /// The normal matrix, `mat3(transpose(inverse(model)))`.
    #[cfg(test)]
    pub fn normal_matrix(&self) -> Mat3 {
        self.normal_matrix
    }

    /// A point in model space to world space.
    pub fn point(&self, p: Vec3) -> Vec3 {
        self.model.transform_point3(p)
    }

    /// A unit normal in model space to a unit normal in world space, by `method`.
    pub fn normal(&self, n: Vec3, method: NormalTransform) -> Vec3 {
        let m = match method {
            NormalTransform::NormalMatrix => self.normal_matrix,
            NormalTransform::Naive => Mat3::from_mat4(self.model),
        };
        (m * n).normalize_or(n)
    }

    /// The mesh with every position transformed, and `normals` (one per vertex, or one per
    /// triangle: any list) transformed by `method`. Connectivity and silhouette edges are kept;
    /// a pure positive scale also keeps every triangle counter-clockwise seen from +z and the
    /// silhouette on z = 0.
    pub fn apply(
        &self,
        mesh: &Mesh,
        normals: &[Vec3],
        method: NormalTransform,
    ) -> (Mesh, Vec<Vec3>) {
        let transformed = Mesh {
            positions: mesh.positions.iter().map(|&p| self.point(p)).collect(),
            triangles: mesh.triangles.clone(),
            silhouette: mesh.silhouette.clone(),
        };
        let normals = normals.iter().map(|&n| self.normal(n, method)).collect();
        (transformed, normals)
    }
}

/// The exact outward unit normal of the ellipsoid x²/a² + y²/b² + z²/c² = 1 at its point `p`:
/// the gradient (x/a², y/b², z/c²), normalised. `semi_axes` is (a, b, c).
pub fn ellipsoid_normal(p: Vec3, semi_axes: Vec3) -> Vec3 {
    (p / (semi_axes * semi_axes)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::sphere_mesh;
    use crate::normals::{face_normals, vertex_normals};
    use crate::scene::MIN_SCALE_RATIO;
    use glam::{DMat3, DQuat, DVec3};

    #[test]
    fn an_ellipsoids_normals_through_the_normal_matrix_stay_unit() {
        let ellipsoid = ModelTransform::from_scale(Vec3::new(2.0, 1.0, 0.5)).unwrap();
        let mesh = sphere_mesh(100).unwrap();
        let normals: Vec<Vec3> = mesh.positions.clone(); // the unit sphere's exact normals
        let (scaled, scaled_normals) =
            ellipsoid.apply(&mesh, &normals, NormalTransform::NormalMatrix);
        assert_eq!(scaled.num_triangles(), mesh.num_triangles());
        assert!(
            scaled_normals
                .iter()
                .all(|n| (n.length() - 1.0).abs() < 1e-5)
        );
        assert!(ModelTransform::from_scale(Vec3::new(1.0, 1.0, 1e-9)).is_err());
    }

    const LECTURE_SCALE: Vec3 = Vec3::new(2.0, 1.0, 0.5);

    /// The worst angle between `method`'s normals of the scaled unit sphere and the exact
    /// ellipsoid normal, over the vertices of a sphere mesh.
    fn worst_angle(transform: &ModelTransform, method: NormalTransform) -> f32 {
        let mesh = sphere_mesh(400).unwrap();
        let exact_on_sphere = mesh.positions.clone();
        let (scaled, normals) = transform.apply(&mesh, &exact_on_sphere, method);
        scaled
            .positions
            .iter()
            .zip(&normals)
            .map(|(&p, n)| n.angle_between(ellipsoid_normal(p, LECTURE_SCALE)))
            .fold(0.0, f32::max)
    }

    #[test]
    fn normal_matrix_gives_the_exact_ellipsoid_normal() {
        let t = ModelTransform::from_scale(LECTURE_SCALE).unwrap();
        assert_eq!(t.normal_matrix(), Mat3::from_diagonal(1.0 / LECTURE_SCALE));
        assert!(worst_angle(&t, NormalTransform::NormalMatrix) < 1e-5);
        // The model matrix itself skews them: measured worst 1.08 rad (62°).
        let naive = worst_angle(&t, NormalTransform::Naive);
        assert!(naive > 0.5, "naive normals off by only {naive} rad");
    }

    #[test]
    fn scaled_mesh_stays_sane_and_its_averaged_normals_follow_the_ellipsoid() {
        let t = ModelTransform::from_scale(LECTURE_SCALE).unwrap();
        let mesh = sphere_mesh(1600).unwrap();
        let (scaled, _) = t.apply(&mesh, &[], NormalTransform::NormalMatrix);
        scaled.sanity_check().unwrap();
        let averaged = vertex_normals(&scaled, &face_normals(&scaled));
        let worst = scaled
            .positions
            .iter()
            .zip(&averaged)
            .filter(|(p, _)| p.z > 0.2) // away from the silhouette's half fans
            .map(|(&p, n)| n.angle_between(ellipsoid_normal(p, LECTURE_SCALE)))
            .fold(0.0f32, f32::max);
        // Measured worst 0.0027 rad at 1600 vertices.
        assert!(worst < 0.01, "averaged normals off by {worst} rad");
    }

    /// The f32 normal matrix of a rotated ellipsoid with scale (1, 0.7, `ratio`).
    fn rotated(ratio: f32, axis: Vec3) -> Mat3 {
        let model = Mat4::from_scale_rotation_translation(
            Vec3::new(1.0, 0.7, ratio),
            Quat::from_axis_angle(axis, 0.9),
            Vec3::new(0.3, -0.1, 2.0),
        );
        Mat3::from_mat4(model.inverse().transpose())
    }

    #[test]
    fn normal_matrix_is_accurate_in_f32_far_below_the_flattest_scale_allowed() {
        // The claim in MIN_SCALE_RATIO's doc: the refusal is not about rounding. f32 normals of
        // a rotated, flattened ellipsoid stay within 10⁻⁶ rad of the exact (f64) normal at the
        // limit and at 10⁻⁹ (measured worst: 1.2·10⁻⁷ rad at both).
        let axis = Vec3::new(1.0, 2.0, 3.0).normalize();
        let t = ModelTransform::from_scale_rotation_translation(
            Vec3::new(1.0, 0.7, MIN_SCALE_RATIO),
            Quat::from_axis_angle(axis, 0.9),
            Vec3::new(0.3, -0.1, 2.0),
        )
        .unwrap();
        assert_eq!(t.normal_matrix(), rotated(MIN_SCALE_RATIO, axis));
        for ratio in [MIN_SCALE_RATIO, 1e-9] {
            check_rotated_normals(rotated(ratio, axis), ratio, axis);
        }
    }

    fn check_rotated_normals(normal_matrix: Mat3, ratio: f32, axis: Vec3) {
        let scale = Vec3::new(1.0, 0.7, ratio);
        let rotation = DMat3::from_quat(DQuat::from_axis_angle(axis.as_dvec3(), 0.9));
        let mesh = sphere_mesh(400).unwrap();
        let mut worst = 0.0f64;
        for &p in &mesh.positions {
            let n = (normal_matrix * p).normalize().as_dvec3();
            // Exact: the rotated gradient of the ellipsoid at the scaled point.
            let s = scale.as_dvec3();
            let on_ellipsoid = p.as_dvec3() * s;
            let exact: DVec3 = (rotation * (on_ellipsoid / (s * s))).normalize();
            worst = worst.max(n.angle_between(exact));
        }
        assert!(worst < 1e-6, "scale ratio {ratio:e}: worst {worst} rad");
    }

    #[test]
    fn rotations_and_uniform_scales_need_no_normal_matrix() {
        let t = ModelTransform::from_scale_rotation_translation(
            Vec3::splat(3.0),
            Quat::from_rotation_y(0.4),
            Vec3::X,
        )
        .unwrap();
        for n in [Vec3::X, Vec3::new(0.3, 0.4, 0.866).normalize()] {
            let (right, naive) = (
                t.normal(n, NormalTransform::NormalMatrix),
                t.normal(n, NormalTransform::Naive),
            );
            assert!(right.angle_between(naive) < 1e-5);
        }
    }

    #[test]
    fn singular_and_nearly_singular_scales_are_refused_by_name() {
        for bad in [
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::ZERO,
            Vec3::new(1.0, 1.0, 1e-9),
            Vec3::new(2.0, 1.0, 1.9e-4),
            Vec3::new(1.0, -1.0, 1.0),
            Vec3::new(1.0, f32::NAN, 1.0),
            Vec3::new(1.0, f32::INFINITY, 1.0),
        ] {
            match ModelTransform::from_scale(bad) {
                Err(Error::InvalidParameter { name, allowed, .. }) => {
                    assert_eq!(name, "scale");
                    assert!(!allowed.is_empty());
                }
                other => panic!("{bad} was accepted: {other:?}"),
            }
        }
        let message = ModelTransform::from_scale(Vec3::new(1.0, 1.0, 1e-9))
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("--scale") && message.contains("singular"),
            "{message}"
        );
        for good in [
            Vec3::ONE,
            LECTURE_SCALE,
            Vec3::new(1.0, 1.0, MIN_SCALE_RATIO),
        ] {
            let t = ModelTransform::from_scale(good).unwrap();
            assert!(t.normal_matrix().is_finite());
        }
    }
}
