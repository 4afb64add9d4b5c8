//! What a scene draws — the unit sphere, an ellipsoid (the sphere under a model matrix) or a
//! terrain — and, per object, its mesh, its normals and its exact surface for the analytic mode.
//!
//! Framing: the camera's contract (a unit of world space is 0.45·size pixels, see
//! [`Camera`](crate::Camera)) is kept for every object by a uniform *fit* scale applied after the
//! model matrix: the ellipsoid with semi-axes (sx, sy, sz) is shown divided by max(sx, sy), so its
//! longest on-screen semi-axis has the sphere's radius and the whole outline fits the panel. A
//! uniform scale changes no normal, so shading is the same as without it (lights are given in
//! this fitted space). The terrain's square [−1, 1]² already fits (corners at 5 % from the edges).

use glam::{DMat3, DVec3, Vec2, Vec3};

use crate::geometry::adaptive::{self, SphereMap};
use crate::geometry::solid::Solid;
use crate::geometry::terrain::{self, Terrain};
use crate::shading::Shader;
use crate::transform::{ModelTransform, NormalTransform, ellipsoid_normal};
use crate::triangulate::{self, Mesh};
use crate::{Error, Scene, normals};

use crate::scene::View;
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

    /// The ellipsoid's model matrix followed by the fit scale for `view` ([`fitted_in`]), the
    /// solids' model matrix (the oblique camera frames them), identity for the other objects.
    fn model(&self, view: View) -> Option<ModelTransform> {
        match self {
            Object::Ellipsoid { scale, .. } => {
                ModelTransform::from_scale(fitted_in(*scale, view)).ok()
            }
            Object::Cube { scale } | Object::Cylinder { scale } => {
                ModelTransform::from_scale(*scale).ok()
            }
            _ => None,
        }
    }
}

pub use crate::scene::object::{fitted, fitted_in};

/// Whether the ellipsoid of `scene` is seen from anywhere but straight above (then the solids'
/// camera draws it, [`crate::solid`]).
pub fn is_ellipsoid_seen_obliquely(scene: &Scene) -> bool {
    matches!(scene.object, Object::Ellipsoid { .. }) && !scene.view().is_top_down()
}

/// The ellipsoid's semi-axes as the scene draws them ([`fitted_in`] its view).
pub fn ellipsoid_axes(scene: &Scene) -> Option<Vec3> {
    match scene.object {
        Object::Ellipsoid { scale, .. } => Some(fitted_in(scale, scene.view())),
        _ => None,
    }
}

/// The unit-sphere points an ellipsoid with semi-axes `axes` shows a camera at `view`: the
/// surface x = S·u (S = diag(axes), |u| = 1) has the normal S⁻¹u, which faces the camera
/// (direction d) where S⁻¹u·d = u·S⁻¹d > 0. So the visible half is the unit hemisphere around
/// w = S⁻¹d, and its rim (u ⟂ w) is the outline. Returns the rotation taking +z (the pole of
/// [`crate::geometry::sphere_mesh`]'s hemisphere) to ŵ: the shortest turn from d to ŵ after the
/// camera's own frame (so a sphere's mesh is seen exactly as from straight above, turned with
/// its camera).
pub fn visible_hemisphere(axes: Vec3, view: View) -> DMat3 {
    let [right, up, toward] = view.basis();
    let w = (toward / axes.as_dvec3()).normalize();
    let turn = glam::DQuat::from_rotation_arc(toward, w);
    DMat3::from_quat(turn) * DMat3::from_cols(right, up, toward)
}

/// Where the ray `origin + t·direction` (world space) first enters the ellipsoid with semi-axes
/// `axes` about the origin, with the exact outward unit normal there (the normal matrix's:
/// S⁻¹u normalised, u the unit-sphere point), in f64; `None` if it misses.
pub fn hit_ellipsoid(axes: Vec3, origin: DVec3, direction: DVec3) -> Option<(DVec3, DVec3)> {
    let s = axes.as_dvec3();
    let (o, d) = (origin / s, direction / s);
    // |o + t·d|² = 1: a·t² + 2b·t + c = 0, the smaller root (where the ray enters), without
    // cancellation.
    let (a, b, c) = (d.dot(d), o.dot(d), o.dot(o) - 1.0);
    let disc = b * b - a * c;
    if disc.is_nan() || disc < 0.0 || a == 0.0 {
        return None;
    }
    let t = if b >= 0.0 {
        -(b + disc.sqrt()) / a
    } else {
        c / (disc.sqrt() - b)
    };
    let u = o + t * d;
    Some((u * s, (u / s).normalize()))
}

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
        // (Scene::validate refuses an adaptive ellipsoid.) Seen from the side, the hemisphere
        // that faces the camera.
        Object::Ellipsoid { scale, .. } if is_ellipsoid_seen_obliquely(scene) => {
            let mut mesh = crate::geometry::sphere_mesh(scene.vertices)?;
            let turn = visible_hemisphere(fitted_in(scale, scene.view()), scene.view());
            for p in &mut mesh.positions {
                *p = (turn * p.as_dvec3()).as_vec3();
            }
            Ok(mesh)
        }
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
    match (method, scene.object.model(scene.view())) {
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
/// [`crate::solid`]); for the ellipsoid seen from the side, its visible hemisphere in view space.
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
        // The ellipsoid from the side: its mesh is the visible hemisphere already.
        None if is_ellipsoid_seen_obliquely(scene) => {
            let transform = crate::geometry::view::ViewTransform::unframed(scene.view());
            crate::geometry::solid::in_view(&transform, world)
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
