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
    let interpolation = match scene.shading {
        crate::ShadingMode::Phong => adaptive::Interpolation::Normal,
        crate::ShadingMode::Flat => adaptive::Interpolation::Face,
        _ => adaptive::Interpolation::Colour,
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
                // The grid's points are at least 10⁻³ apart: distinct.
                triangulate::triangulate_distinct(&terrain::grid_samples(scene.vertices), |p| {
                    t.point(p)
                })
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
///
/// A uniform mesh depends only on [`MeshKey`]'s fields, so the last few are kept
/// (`MESH_CACHE`, per thread): the frames of a sweep over the lighting, the material or the camera mesh
/// once, and the later ones copy the mesh (their `times.triangulate` is that copy, their
/// `times.normals` zero). An adaptive mesh depends on the whole shading and is always made.
pub fn timed_world_mesh(
    scene: &Scene,
    shader: &Shader,
    times: &mut crate::frame::StageTimes,
) -> Result<(Mesh, Vec<Vec3>, Vec<Vec3>), Error> {
    let start = std::time::Instant::now();
    let flat = scene.shading == crate::ShadingMode::Flat;
    let key = MeshKey::of(scene, flat);
    if let Some(world) = key.as_ref().and_then(MeshKey::cached) {
        times.triangulate = start.elapsed();
        return Ok(world);
    }
    let mesh = model_mesh(scene, shader)?;
    times.triangulate = start.elapsed();
    let start = std::time::Instant::now();
    let world = world_mesh(scene, mesh, flat);
    times.normals = start.elapsed();
    if let Some(key) = key {
        key.keep(&world);
    }
    Ok(world)
}

/// A mesh in world space with its face and vertex normals.
type WorldMesh = (Mesh, Vec<Vec3>, Vec<Vec3>);

/// Everything a uniform world mesh depends on: the object (its kind, terrain, solid, model
/// matrix and normal transform), the vertex count, the crease angle, whether vertex normals
/// are needed, and for the ellipsoid the view (its visible hemisphere and its fit turn with the
/// camera; the other objects' meshes do not, so a camera sweep of them meshes once).
#[derive(Clone, Copy, Debug, PartialEq)]
struct MeshKey {
    object: Object,
    vertices: u32,
    crease: Option<f32>,
    flat: bool,
    view: Option<View>,
}

const MESH_CACHE_ENTRIES: usize = 4;
const MESH_CACHE_VERTICES: u32 = 1 << 17;

thread_local! {
    /// The uniform meshes this thread made last, newest last: at most [`MESH_CACHE_ENTRIES`],
    /// each of at most [`MESH_CACHE_VERTICES`] vertices (so the copies kept cost a few MB). Per
    /// thread, so no lock: a sweep's panels on rayon's pool mesh once per worker thread.
    static MESH_CACHE: std::cell::RefCell<Vec<(MeshKey, WorldMesh)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// How many [`without_mesh_cache`] calls are running, on any thread: the mesh stage runs on
/// rayon's pool, not on the thread that asked, so the bypass is process-wide (it only costs
/// other renders the copy they would have saved; their bytes are the same either way).
static CACHE_OFF: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Runs `f` with the mesh cache bypassed (neither read nor filled): for a process that draws
/// one frame and exits (the command line's `render`: keeping a copy of a mesh no later frame
/// will use cost it 146 of its 2,691 page faults at 1024 px and 6,400 vertices, and the copy),
/// and for measurements of what meshing costs (`tradeoff`, the stage table), whose warm renders
/// would otherwise time the cache's copy.
pub fn without_mesh_cache<R>(f: impl FnOnce() -> R) -> R {
    use std::sync::atomic::Ordering;
    /// Turns the cache back on when `f` returns or unwinds (a caught panic would otherwise leave
    /// it off for the rest of the process).
    struct On;
    impl Drop for On {
        fn drop(&mut self) {
            CACHE_OFF.fetch_sub(1, Ordering::SeqCst);
        }
    }
    CACHE_OFF.fetch_add(1, Ordering::SeqCst);
    let _on = On;
    f()
}

impl MeshKey {
    /// The key of a scene's uniform map mesh, `None` for what is not cached (adaptive meshes,
    /// large ones, and everything inside [`without_mesh_cache`]).
    fn of(scene: &Scene, flat: bool) -> Option<MeshKey> {
        let off = CACHE_OFF.load(std::sync::atomic::Ordering::SeqCst) > 0;
        (!off && scene.mesh == MeshKind::Uniform && scene.vertices <= MESH_CACHE_VERTICES)
            .then_some(MeshKey {
                object: scene.object,
                vertices: scene.vertices,
                crease: scene.crease,
                flat,
                view: matches!(scene.object, Object::Ellipsoid { .. }).then(|| scene.view()),
            })
    }

    /// A copy of the kept mesh of this key.
    fn cached(&self) -> Option<WorldMesh> {
        MESH_CACHE.with_borrow(|cache| {
            cache
                .iter()
                .find(|(key, _)| key == self)
                .map(|(_, mesh)| mesh.clone())
        })
    }

    fn keep(self, world: &WorldMesh) {
        MESH_CACHE.with_borrow_mut(|cache| {
            if cache.iter().any(|(key, _)| *key == self) {
                return;
            }
            if cache.len() == MESH_CACHE_ENTRIES {
                cache.remove(0);
            }
            cache.push((self, world.clone()));
        })
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ShadingMode, render};

    /// A sweep's frames share the mesh and differ in what is lit: the cached mesh must give the
    /// bytes the mesh made afresh gives, and a scene with another mesh must not get it.
    #[test]
    fn the_mesh_cache_changes_no_byte_and_keys_everything_the_mesh_depends_on() {
        let base = Scene {
            size: 48,
            vertices: 611,
            ..Scene::default()
        };
        let mut shinier = base.clone();
        shinier.material.shininess = 80.0;
        let scenes = [
            base.clone(),
            shinier,
            Scene {
                vertices: 612,
                ..base.clone()
            },
            Scene {
                shading: ShadingMode::Flat,
                ..base.clone()
            },
            Scene {
                crease: Some(20.0),
                ..base.clone()
            },
            Scene {
                object: Object::Terrain {
                    preset: crate::scene::TerrainPreset::Hills,
                    seed: 1,
                },
                ..base.clone()
            },
            Scene {
                object: Object::Ellipsoid {
                    scale: Vec3::new(1.0, 0.6, 0.8),
                    normals: NormalTransform::NormalMatrix,
                },
                ..base.clone()
            },
            // The same ellipsoid from the side: another visible hemisphere.
            Scene {
                object: Object::Ellipsoid {
                    scale: Vec3::new(1.0, 0.6, 0.8),
                    normals: NormalTransform::NormalMatrix,
                },
                view: Some(crate::scene::View {
                    elevation: 30.0,
                    azimuth: 40.0,
                }),
                ..base.clone()
            },
            Scene {
                object: Object::Cube { scale: Vec3::ONE },
                ..base.clone()
            },
        ];
        for scene in &scenes {
            let fresh = without_mesh_cache(|| render(scene)).unwrap();
            // Twice through the cache (on whichever of rayon's threads meshes it).
            for _ in 0..2 {
                assert_eq!(render(scene).unwrap().data(), fresh.data(), "{scene:?}");
            }
        }
        // A sweep over the light on a pool of one thread (the cache is per thread): the second
        // frame gets the first one's mesh. (Whether it was a copy is not asserted: a test
        // elsewhere inside `without_mesh_cache` turns the cache off for the whole process.)
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        pool.install(|| {
            let first = crate::render_frame(&scenes[0]).unwrap();
            let second = crate::render_frame(&scenes[1]).unwrap();
            assert_eq!(
                first.mesh.unwrap().mesh.positions,
                second.mesh.unwrap().mesh.positions
            );
        });
        // Adaptive meshes (which depend on the lighting) are never kept.
        let adaptive = Scene {
            mesh: MeshKind::Adaptive,
            ..base
        };
        assert!(MeshKey::of(&adaptive, false).is_none());
        assert!(without_mesh_cache(|| MeshKey::of(&scenes[0], false)).is_none());
    }
}
