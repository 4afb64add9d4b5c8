//! The cube and the cylinder seen by the oblique camera (`--elevation`, `--azimuth`; by default
//! [`DEFAULT_VIEW`]): the objects whose sharp edges averaged normals get wrong.
//!
//! As in the oblique terrain view, lighting stays in world space (V is the camera direction) and
//! only rasterising happens in view space. The closed mesh
//! ([`Solid::mesh`](crate::geometry::solid::Solid::mesh)) gets its normals first, averaged over
//! every face a vertex is part of (or split at `--crease`), then only the triangles facing the
//! camera are drawn ([`solid::facing`]). A convex solid's front faces never overlap on screen, so
//! hidden surfaces need no sorting; Gouraud and Phong still go through the depth buffer
//! ([`depth::draw_depth`]) and flat fills run far to near, so a mesh that is not quite convex
//! would still be drawn right.
//!
//! The analytic mode needs no mesh: each pixel's ray is intersected with the exact solid
//! ([`Solid::hit`](crate::geometry::solid::Solid::hit)), and the outline is the convex hull of the
//! projected rims ([`surface::convex_mask`]).

use std::time::Instant;

use glam::{DVec3, Vec2, Vec3};

pub use crate::geometry::solid::DEFAULT_VIEW;
use crate::geometry::solid::{self, NormalMesh, Solid};
use crate::geometry::view::ViewTransform;
use crate::oblique::ObliquePhong;
use crate::raster::{self, GouraudProgram, Region, depth, surface};
use crate::triangulate::Mesh;
use crate::{Error, Frame, Scene, ShadedMesh, Shader, ShadingMode, StageTimes, object};

/// The solids' default sun, (azimuth, altitude) in degrees ([`crate::scene::SOLID_SUN_DEG`],
/// [`Object::default_sun`](crate::scene::Object::default_sun); [`Scene::of`] lights a solid so).
pub const DEFAULT_SUN_DEG: (f32, f32) = crate::scene::SOLID_SUN_DEG;

/// The white directional light from [`DEFAULT_SUN_DEG`].
pub fn default_light() -> crate::DirectionalLight {
    crate::shading::sun::sun_directional(DEFAULT_SUN_DEG.0, DEFAULT_SUN_DEG.1)
}

/// The scene with the solid's view filled in ([`solid::view_of`]), so V is that camera's.
pub fn seen_scene(scene: &Scene) -> Scene {
    Scene {
        view: solid::view_of(scene.view),
        ..scene.clone()
    }
}

fn solid_of(scene: &Scene) -> Result<(Solid, Vec3), Error> {
    scene.object.solid().ok_or_else(|| {
        Error::invalid(
            "object",
            scene.object.name(),
            "this view is for --object cube or cylinder",
        )
    })
}

/// The triangles a camera sees, in world space with their normals, and the view transform.
pub fn seen_mesh(
    scene: &Scene,
    shader: &Shader,
    times: &mut StageTimes,
) -> Result<(NormalMesh, ViewTransform), Error> {
    let (solid, scale) = solid_of(scene)?;
    // Vertex normals even for flat shading (cheap here): they are the closed mesh's, which the
    // `--normals vertex` overlay shows, not an average over the faces left after culling.
    let smooth = Scene {
        shading: ShadingMode::Phong,
        ..scene.clone()
    };
    let world = object::timed_world_mesh(&smooth, shader, times)?;
    let seen = solid::facing(world, scene.view.to_camera());
    Ok((seen, solid::view_transform(solid, scale, scene.view)))
}

/// Each triangle's screen region and each vertex's view depth (larger is nearer).
fn regions(scene: &Scene, mesh: &Mesh, transform: &ViewTransform) -> (Vec<Region>, Vec<f32>) {
    let camera = scene.camera();
    let view: Vec<Vec3> = mesh.positions.iter().map(|&p| transform.apply(p)).collect();
    let regions = (0..mesh.num_triangles())
        .map(|t| Region {
            corners: mesh.triangles[t].map(|v| camera.project(view[v as usize])),
            triangle: t,
            carriers: mesh.triangles[t],
        })
        .collect();
    (regions, view.iter().map(|v| v.z).collect())
}

/// The exact surface point and world normal the pixel centre at view (x, y) sees, if any.
pub fn exact_seen(
    solid: Solid,
    scale: Vec3,
    transform: &ViewTransform,
    to_camera: Vec3,
    xy: Vec2,
) -> Option<(Vec3, Vec3)> {
    let scale = scale.as_dvec3();
    let origin = transform.unapply(xy.extend(0.0)).as_dvec3() / scale;
    let direction = -to_camera.as_dvec3() / scale;
    let (p, n) = solid.hit(origin, direction)?;
    // The normal matrix of scale(s) is scale(1/s).
    let n: DVec3 = (n / scale).normalize();
    Some(((p * scale).as_vec3(), n.as_vec3()))
}

/// Renders the cube or the cylinder ([`crate::render_frame`] calls this for them). The frame's
/// mesh is in view space, so the overlays draw it with the ordinary projection.
pub fn render_frame(scene: &Scene) -> Result<Frame, Error> {
    scene.validate()?;
    let scene = &seen_scene(scene);
    let (solid, scale) = solid_of(scene)?;
    let camera = scene.camera();
    let shader = Shader::new(scene);
    let mut times = StageTimes::default();
    let mut pixmap = raster::new_pixmap(camera)?;

    if scene.shading == ShadingMode::Analytic {
        let start = Instant::now();
        let transform = solid::view_transform(solid, scale, scene.view);
        let outline: Vec<Vec2> = solid
            .outline_points()
            .iter()
            .map(|&p| camera.project(transform.apply(p * scale)))
            .collect();
        let mask = surface::convex_mask(camera, &outline)?;
        let d = scene.view.to_camera();
        surface::draw_seen(&mut pixmap, camera, &mask, &shader, |xy| {
            exact_seen(solid, scale, &transform, d, xy)
        });
        depth::fill_fringe(&mut pixmap, &mask);
        raster::composite(&mut pixmap, &mask, scene.background);
        times.shade = start.elapsed();
        return Ok(Frame {
            pixmap,
            mesh: None,
            times,
        });
    }

    let ((mesh, face_normals, vertex_normals), transform) = seen_mesh(scene, &shader, &mut times)?;
    let start = Instant::now();
    let (regions, depths) = regions(scene, &mesh, &transform);
    match scene.shading {
        ShadingMode::Flat => {
            let colours = raster::flat_colours(&mesh, &face_normals, &shader);
            // Far to near by the centroid's depth (index on ties): deterministic.
            let key = |t: usize| {
                let [a, b, c] = mesh.triangles[t].map(|v| depths[v as usize]);
                a + b + c
            };
            let mut order: Vec<usize> = (0..regions.len()).collect();
            order.sort_by(|&s, &t| key(s).total_cmp(&key(t)).then(s.cmp(&t)));
            let ordered: Vec<Region> = order.iter().map(|&t| regions[t]).collect();
            raster::draw_flat_regions(&mut pixmap, &ordered, &colours, &shader);
        }
        ShadingMode::Gouraud => {
            let vertex_colours = raster::gouraud_colours(&mesh, &vertex_normals, &shader);
            let program = GouraudProgram {
                vertex_colours: &vertex_colours,
                shader: &shader,
            };
            depth::draw_depth(&mut pixmap, &regions, &depths, &program);
        }
        _ => {
            let program = ObliquePhong {
                mesh: &mesh,
                vertex_normals: &vertex_normals,
                shader: &shader,
            };
            depth::draw_depth(&mut pixmap, &regions, &depths, &program);
        }
    }
    let mask = depth::union_mask(camera, &regions)?;
    depth::fill_fringe(&mut pixmap, &mask);
    raster::composite(&mut pixmap, &mask, scene.background);
    times.shade = start.elapsed();
    let (mesh, face_normals, vertex_normals) =
        solid::in_view(&transform, (mesh, face_normals, vertex_normals));
    Ok(Frame {
        pixmap,
        mesh: Some(ShadedMesh {
            mesh,
            face_normals,
            vertex_normals,
        }),
        times,
    })
}

/// The vertex counts the lecture's "indexed draws" point is about, for the whole closed solid at
/// the scene's `--vertices`: (with face normals, one vertex per face at each corner: the mesh
/// split at 0°; with averaged normals, or split at the scene's crease if it has one).
pub fn vertex_counts(scene: &Scene) -> Result<(usize, usize), Error> {
    let (solid, _) = solid_of(scene)?;
    let mesh = solid.mesh(scene.vertices)?;
    let face = crate::normals::face_normals(&mesh);
    let per_face = crate::normals::split_at_creases(&mesh, &face, 0.0).0;
    let shaded = match scene.crease {
        Some(c) => crate::normals::split_at_creases(&mesh, &face, c).0,
        None => mesh,
    };
    Ok((per_face.num_vertices(), shaded.num_vertices()))
}

/// What `render --print-mesh` prints: the drawn mesh's counts and, for a solid, the vertex counts
/// of the whole closed mesh with face normals and with the scene's normals.
pub fn mesh_report(scene: &Scene) -> Result<String, Error> {
    scene.validate()?;
    let object = scene.object.name();
    let mut out = format!("{object} at --vertices {}\n", scene.vertices);
    if scene.object.solid().is_some() {
        let scene = &seen_scene(scene);
        let (per_face, shaded) = vertex_counts(scene)?;
        let whole = solid_of(scene)?.0.mesh(scene.vertices)?;
        out += &format!(
            "closed mesh: {} vertices, {} triangles\n",
            whole.num_vertices(),
            whole.num_triangles()
        );
        out += &format!("face normals (flat): {per_face} vertices, one per face at each corner\n");
        out += &match scene.crease {
            None => {
                format!("averaged normals (gouraud, phong): {shaded} vertices, one normal each\n")
            }
            Some(c) => format!("normals split at {c}° (gouraud, phong): {shaded} vertices\n"),
        };
        if scene.shading == ShadingMode::Analytic {
            out += "drawn (analytic): no mesh, the exact solid at each pixel\n";
            return Ok(out);
        }
        let ((mesh, _, _), _) = seen_mesh(scene, &Shader::new(scene), &mut StageTimes::default())?;
        out += &format!(
            "drawn ({} shading, elevation {}°, azimuth {}°): {} vertices, {} triangles facing the camera\n",
            scene.shading.name(),
            scene.view.elevation,
            scene.view.azimuth,
            mesh.num_vertices(),
            mesh.num_triangles()
        );
    } else {
        let mesh = object::shaded_mesh(scene, scene.shading == ShadingMode::Flat)?.mesh;
        out += &format!(
            "drawn: {} vertices, {} triangles\n",
            mesh.num_vertices(),
            mesh.num_triangles()
        );
    }
    Ok(out)
}

/// The exact surface point and world normal at each pixel centre (row-major), `None` where the
/// ray misses the solid: the analytic reference, for measurements.
pub fn exact_surfaces(scene: &Scene) -> Result<Vec<Option<(Vec3, Vec3)>>, Error> {
    let scene = &seen_scene(scene);
    let (solid, scale) = solid_of(scene)?;
    let transform = solid::view_transform(solid, scale, scene.view);
    let (camera, d, n) = (scene.camera(), scene.view.to_camera(), scene.size);
    Ok((0..n * n)
        .map(|k| {
            exact_seen(
                solid,
                scale,
                &transform,
                d,
                camera.pixel_centre(k % n, k / n),
            )
        })
        .collect())
}

/// The pixels (row-major) where errors are measured: the solid is seen at the pixel centre and at
/// the centres two pixels away in all eight directions, so the outline, where a mesh's polygon
/// and the exact rim differ by construction, is left out.
pub fn interior(scene: &Scene) -> Result<Vec<bool>, Error> {
    let hits = exact_surfaces(scene)?;
    let n = scene.size as i64;
    let hit =
        |i: i64, j: i64| i >= 0 && j >= 0 && i < n && j < n && hits[(j * n + i) as usize].is_some();
    Ok((0..n * n)
        .map(|k| {
            let (i, j) = (k % n, k / n);
            (-1..=1).all(|dj| (-1..=1).all(|di| hit(i + 2 * di, j + 2 * dj)))
        })
        .collect())
}

/// A mesh mode's colours before clamping and rounding, one per pixel (NaN where no triangle
/// covers the pixel centre), from the programs [`render_frame`] runs: for measurements.
pub fn shade_float(scene: &Scene) -> Result<Vec<Vec3>, Error> {
    let scene = &seen_scene(scene);
    let shader = Shader::new(scene);
    let ((mesh, face_normals, vertex_normals), transform) =
        seen_mesh(scene, &shader, &mut StageTimes::default())?;
    let (regions, depths) = regions(scene, &mesh, &transform);
    let camera = scene.camera();
    Ok(match scene.shading {
        ShadingMode::Flat => {
            let colours = raster::flat_colours(&mesh, &face_normals, &shader);
            let program = raster::FlatProgram::new(&colours, &shader);
            depth::shade_float_depth(camera, &regions, &depths, &program)
        }
        ShadingMode::Gouraud => {
            let vertex_colours = raster::gouraud_colours(&mesh, &vertex_normals, &shader);
            let program = GouraudProgram {
                vertex_colours: &vertex_colours,
                shader: &shader,
            };
            depth::shade_float_depth(camera, &regions, &depths, &program)
        }
        _ => {
            let program = ObliquePhong {
                mesh: &mesh,
                vertex_normals: &vertex_normals,
                shader: &shader,
            };
            depth::shade_float_depth(camera, &regions, &depths, &program)
        }
    })
}
