//! What a scene draws — the unit sphere, an ellipsoid (the sphere under a model matrix) or a
//! terrain — and, per object, its mesh, its normals and its exact surface for the analytic mode.
//!
//! Framing: the camera's contract (a unit of world space is 0.45·size pixels, see
//! [`Camera`](crate::Camera)) is kept for every object by a uniform *fit* scale applied after the
//! model matrix: the ellipsoid with semi-axes (sx, sy, sz) is shown divided by max(sx, sy), so its
//! longest on-screen semi-axis has the sphere's radius and the whole outline fits the panel. A
//! uniform scale changes no normal, so shading is the same as without it (lights are given in
//! this fitted space). The terrain's square [−1, 1]² already fits (corners at 5 % from the edges).

use glam::{Vec2, Vec3};

use crate::geometry::adaptive::{self, SphereMap};
use crate::geometry::solid::Solid;
use crate::geometry::terrain::{self, Terrain};
use crate::transform::{ModelTransform, NormalTransform, ellipsoid_normal};
use crate::triangulate::{self, Mesh};
use crate::{Error, Scene, Shader, normals};

pub use crate::scene::{MeshKind, Object};

impl Object {
    /// The solid and its scale, for the cube and the cylinder.
    pub fn solid(&self) -> Option<(Solid, Vec3)> {
        match *self {
            Object::Cube { scale } => Some((Solid::Cube, scale)),
            Object::Cylinder { scale } => Some((Solid::Cylinder, scale)),
            _ => None,
        }
    }

    /// The ellipsoid's model matrix followed by the fit scale, the solids' model matrix (the
    /// oblique camera frames them), identity for the other objects.
    fn model(&self) -> Option<ModelTransform> {
        match self {
            Object::Ellipsoid { scale, .. } => ModelTransform::from_scale(fitted(*scale)).ok(),
            Object::Cube { scale } | Object::Cylinder { scale } => {
                ModelTransform::from_scale(*scale).ok()
            }
            _ => None,
        }
    }
}

pub use crate::scene::object::fitted;

/// The mesh in model space (for the ellipsoid: the unit sphere's), with about `scene.vertices`
/// vertices, uniform or adaptive.
pub fn model_mesh(scene: &Scene, shader: &Shader) -> Result<Mesh, Error> {
    let adaptive = scene.mesh == MeshKind::Adaptive;
    let tolerance = 0.25 / scene.camera().scale() as f64;
    let colour = |p: Vec3, n: Vec3| shader.shade(p, n);
    let interpolation = if scene.shading == crate::ShadingMode::Phong {
        adaptive::Interpolation::Normal
    } else {
        adaptive::Interpolation::Colour
    };
    match scene.object {
        Object::Sphere if adaptive => {
            adaptive::adaptive_mesh(&SphereMap, scene.vertices, tolerance, interpolation, colour)
        }
        Object::Sphere => crate::geometry::sphere_mesh(scene.vertices),
        // (Scene::validate refuses an adaptive ellipsoid.)
        Object::Ellipsoid { .. } => crate::geometry::sphere_mesh(scene.vertices),
        Object::Cube { .. } => Solid::Cube.mesh(scene.vertices),
        Object::Cylinder { .. } => Solid::Cylinder.mesh(scene.vertices),
        Object::Terrain { preset, seed } => {
            let t = Terrain::new(preset, seed);
            if adaptive {
                adaptive::adaptive_mesh(&t, scene.vertices, tolerance, interpolation, colour)
            } else {
                triangulate::triangulate(&terrain::grid_samples(scene.vertices), |p| t.point(p))
            }
        }
    }
}

/// The mesh in world space with its face normals and (unless `flat`) averaged vertex normals,
/// split where faces meet at more than `scene.crease` degrees (which duplicates those vertices).
///
/// Normals are computed on the model-space mesh, as the lecture's vertex shader receives them, and
/// then transformed: by the normal matrix or, for `--normal-transform naive`, by the model matrix.
/// (Through the normal matrix a face normal is exactly the transformed triangle's own normal.)
pub fn world_mesh(scene: &Scene, model: Mesh, flat: bool) -> (Mesh, Vec<Vec3>, Vec<Vec3>) {
    let face = normals::face_normals(&model);
    let (model, vertex) = match scene.crease {
        _ if flat => (model, Vec::new()),
        Some(crease) => normals::split_at_creases(&model, &face, crease),
        None => {
            let vertex = normals::vertex_normals(&model, &face);
            (model, vertex)
        }
    };
    let method = match scene.object {
        Object::Ellipsoid { normals, .. } => Some(normals),
        Object::Cube { .. } | Object::Cylinder { .. } => Some(NormalTransform::NormalMatrix),
        _ => None,
    };
    match (method, scene.object.model()) {
        (Some(method), Some(transform)) => {
            let (world, face) = transform.apply(&model, &face, method);
            let vertex = vertex
                .iter()
                .map(|&n| transform.normal(n, method))
                .collect();
            (world, face, vertex)
        }
        _ => (model, face, vertex),
    }
}

/// The scene's mesh in world space with its face and (unless flat) vertex normals:
/// [`model_mesh`] timed as `times.triangulate`, then [`world_mesh`] as
/// `times.normals` (the stages of
/// [`crate::render_frame`] and the oblique view).
pub fn timed_world_mesh(
    scene: &Scene,
    shader: &Shader,
    times: &mut crate::frame::StageTimes,
) -> Result<(Mesh, Vec<Vec3>, Vec<Vec3>), Error> {
    let start = std::time::Instant::now();
    let mesh = model_mesh(scene, shader)?;
    times.triangulate = start.elapsed();
    let start = std::time::Instant::now();
    let world = world_mesh(scene, mesh, scene.shading == crate::ShadingMode::Flat);
    times.normals = start.elapsed();
    Ok(world)
}

/// The scene's mesh in world space with its face normals and (unless `flat`) averaged vertex
/// normals: what the mesh-based modes draw, for the outputs that need the mesh without a frame
/// (SVG polygons, overlays on an analytic panel).
///
/// For the cube and the cylinder it is the triangles their camera sees, in view space (see
/// [`crate::solid`]).
pub fn shaded_mesh(scene: &Scene, flat: bool) -> Result<crate::frame::ShadedMesh, Error> {
    let model = model_mesh(scene, &Shader::new(scene))?;
    // A solid's vertex normals are the closed mesh's, so they are computed before culling.
    let world = world_mesh(scene, model, flat && scene.object.solid().is_none());
    let (mesh, face_normals, vertex_normals) = match scene.object.solid() {
        Some((solid, scale)) => {
            let view = scene.view();
            let seen = crate::geometry::solid::facing(world, view.to_camera());
            let transform = crate::geometry::solid::view_transform(solid, scale, view);
            crate::geometry::solid::in_view(&transform, seen)
        }
        None => world,
    };
    Ok(crate::frame::ShadedMesh {
        mesh,
        face_normals,
        vertex_normals,
    })
}

/// The exact surface point and unit normal seen at world (x, y), for the analytic mode. Points
/// beyond the outline (only ever anti-aliasing coverage) take the nearest outline point's.
pub fn exact_surface(object: &Object, terrain: Option<&Terrain>, xy: Vec2) -> (Vec3, Vec3) {
    match (object, terrain) {
        (Object::Ellipsoid { scale, .. }, _) => exact_ellipsoid(fitted(*scale), xy),
        (Object::Terrain { .. }, Some(t)) => {
            let p = xy.clamp(Vec2::NEG_ONE, Vec2::ONE).as_dvec2();
            t.surface(p)
        }
        _ => {
            let n = crate::shading::analytic_sphere_normal(xy);
            (n, n)
        }
    }
}

/// The ellipsoid with semi-axes `axes` seen at (x, y): z = c·√(1 − x²/a² − y²/b²), normal the
/// normalised gradient (x/a², y/b², z/c²).
pub fn exact_ellipsoid(axes: Vec3, xy: Vec2) -> (Vec3, Vec3) {
    let u = (xy / axes.truncate()).length_squared();
    if u < 1.0 {
        let p = xy.extend(axes.z * (1.0 - u).sqrt());
        (p, ellipsoid_normal(p, axes))
    } else {
        let rim = (xy / u.sqrt()).extend(0.0);
        let n = (rim / (axes * axes)).normalize_or(Vec3::X);
        (rim, n)
    }
}

/// The terrain an object describes, if it is one.
pub fn terrain_of(object: &Object) -> Option<Terrain> {
    match *object {
        Object::Terrain { preset, seed } => Some(Terrain::new(preset, seed)),
        _ => None,
    }
}
