//! The cube and the cylinder seen by the oblique camera (`--elevation`, `--azimuth`; by default
//! [`crate::scene::view::SOLID_VIEW`]): the objects whose sharp edges averaged normals get wrong.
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
//!
//! The ellipsoid seen from anywhere but straight above is drawn here too: its mesh is the visible
//! half (the unit hemisphere around S⁻¹d, [`object::visible_hemisphere`]), so nothing is culled,
//! and its analytic mode intersects each pixel's ray with the exact ellipsoid
//! ([`object::hit_ellipsoid`]) inside the convex hull of its rim.
//!
//! None of this is a pipeline of its own: [`crate::render_frame`] meshes the solid
//! ([`seen_mesh`]), dispatches on the shading mode once (`pipeline::shade`, as for every view) and
//! draws through its `SolidRaster`, so overlays, vector output, stage times and the float pass work
//! for the solids as for the other objects.

use glam::{DVec3, Vec2, Vec3};

use crate::geometry::solid::{self, NormalMesh, Solid};
use crate::geometry::view::ViewTransform;
use crate::oblique::ObliqueRaster;
use crate::raster::{depth, surface};
use crate::shading::Shader;
use crate::triangulate::Mesh;
use crate::{Error, Scene, ShadingMode, StageTimes, object};

/// The scene with its view filled in ([`Scene::view`]: the given one or the solids' default), so
/// V is that camera's.
pub fn seen_scene(scene: &Scene) -> Scene {
    crate::viewpoint::seen(scene)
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

/// What the solids' camera draws: the cube or the cylinder (model space, and its scale), or the
/// ellipsoid seen from anywhere but straight above (the unit sphere scaled by its semi-axes as
/// drawn, [`object::fitted_in`]).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    Solid(Solid, Vec3),
    Ellipsoid(Vec3),
}

impl Shape {
    fn of(scene: &Scene) -> Result<Shape, Error> {
        match object::ellipsoid_axes(scene) {
            Some(axes) if object::is_ellipsoid_seen_obliquely(scene) => Ok(Shape::Ellipsoid(axes)),
            _ => solid_of(scene).map(|(solid, scale)| Shape::Solid(solid, scale)),
        }
    }

    /// World → view space: a solid framed by its outline, the ellipsoid (already fitted) as is.
    fn transform(self, view: crate::scene::View) -> ViewTransform {
        match self {
            Shape::Solid(solid, scale) => solid::view_transform(solid, scale, view),
            Shape::Ellipsoid(_) => ViewTransform::unframed(view),
        }
    }

    /// World points whose projected convex hull is the exact outline: a solid's rims, or the
    /// ellipsoid's contour generator (the rim of its visible hemisphere, 720 points: a polygon
    /// within 10⁻⁵ of the ellipse).
    fn outline_points(self, view: crate::scene::View) -> Vec<Vec3> {
        match self {
            Shape::Solid(solid, scale) => {
                solid.outline_points().iter().map(|&p| p * scale).collect()
            }
            Shape::Ellipsoid(axes) => {
                let turn = object::visible_hemisphere(axes, view);
                (0..720)
                    .map(|k| {
                        let theta = std::f64::consts::TAU * k as f64 / 720.0;
                        let u = turn * DVec3::new(theta.cos(), theta.sin(), 0.0);
                        (u * axes.as_dvec3()).as_vec3()
                    })
                    .collect()
            }
        }
    }

    /// The exact surface point and world normal the pixel centre at view (x, y) sees, if any.
    fn hit(self, transform: &ViewTransform, to_camera: Vec3, xy: Vec2) -> Option<(Vec3, Vec3)> {
        match self {
            Shape::Solid(solid, scale) => exact_seen(solid, scale, transform, to_camera, xy),
            Shape::Ellipsoid(axes) => {
                let origin = transform.unapply(xy.extend(0.0)).as_dvec3();
                let (p, n) = object::hit_ellipsoid(axes, origin, -to_camera.as_dvec3())?;
                Some((p.as_vec3(), n.as_vec3()))
            }
        }
    }
}

/// Whether the solids' camera draws `scene`: the cube and the cylinder always, the ellipsoid
/// from anywhere but straight above (its visible hemisphere, lit in world space, rasterised in
/// view space).
pub fn draws(scene: &Scene) -> bool {
    scene.object.solid().is_some() || object::is_ellipsoid_seen_obliquely(scene)
}

/// The view transform the solids' camera draws `scene` through, if it draws it ([`draws`]).
pub fn view_transform_of(scene: &Scene) -> Option<ViewTransform> {
    draws(scene)
        .then(|| Shape::of(scene).ok())
        .flatten()
        .map(|shape| shape.transform(scene.view()))
}

/// The triangles a camera sees, in world space with their normals, and the view transform.
pub fn seen_mesh(
    scene: &Scene,
    shader: &Shader,
    times: &mut StageTimes,
) -> Result<(NormalMesh, ViewTransform), Error> {
    let shape = Shape::of(scene)?;
    let transform = shape.transform(scene.view());
    if let Shape::Ellipsoid(_) = shape {
        // The mesh is the visible hemisphere already: nothing to cull (and naive normals, which
        // may face away, must not decide what is seen).
        return Ok((object::timed_world_mesh(scene, shader, times)?, transform));
    }
    // Vertex normals even for flat shading (cheap here): they are the closed mesh's, which the
    // `--normals vertex` overlay shows, not an average over the faces left after culling.
    let smooth = Scene {
        shading: ShadingMode::Phong,
        ..scene.clone()
    };
    let world = object::timed_world_mesh(&smooth, shader, times)?;
    let seen = solid::facing(world, scene.view().to_camera());
    Ok((seen, transform))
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

/// The solids' rasteriser in [`crate::render_frame`]'s pipeline: the culled triangles in view
/// space with their depths (flat fills far to near, Gouraud and Phong through the depth buffer),
/// or for the analytic mode the exact solid ray-cast inside its convex outline.
pub(crate) struct SolidRaster {
    shape: Shape,
    transform: ViewTransform,
    depth: ObliqueRaster,
    /// The analytic mode's outline: the convex hull of the projected rims.
    exact_outline: Option<tiny_skia::Mask>,
}

impl SolidRaster {
    /// The rasteriser for the seen scene ([`seen_scene`]) and the world mesh its camera sees
    /// ([`seen_mesh`]; empty for the analytic mode).
    pub(crate) fn new(scene: &Scene, mesh: &Mesh) -> Result<SolidRaster, Error> {
        let shape = Shape::of(scene)?;
        let camera = scene.camera();
        let transform = shape.transform(scene.view());
        let exact_outline = if scene.shading == ShadingMode::Analytic {
            let outline: Vec<Vec2> = shape
                .outline_points(scene.view())
                .iter()
                .map(|&p| camera.project(transform.apply(p)))
                .collect();
            Some(surface::convex_mask(camera, &outline)?)
        } else {
            None
        };
        Ok(SolidRaster {
            shape,
            transform,
            depth: ObliqueRaster::through(camera, mesh, &transform),
            exact_outline,
        })
    }

    /// The triangles' regions and depths, for the per-pixel modes.
    pub(crate) fn depth(&self) -> &ObliqueRaster {
        &self.depth
    }

    /// Flat: far to near by the centroid's depth (index on ties: deterministic). A convex
    /// solid's front faces never overlap, so the order matters only for a mesh not quite convex.
    pub(crate) fn draw_flat(
        &self,
        pixmap: &mut tiny_skia::Pixmap,
        mesh: &Mesh,
        colours: &[Vec3],
        shader: &Shader,
    ) {
        let order = far_to_near(mesh, self.depth.depths());
        self.depth.draw_flat_in(pixmap, &order, colours, shader);
    }

    /// Analytic: the exact outline, and the exact surface point and world normal each pixel
    /// centre's ray meets (`None` where it misses), for [`surface::draw_seen`] and its float
    /// pass.
    pub(crate) fn exact(
        &self,
        scene: &Scene,
    ) -> (
        &tiny_skia::Mask,
        impl Fn(Vec2) -> Option<(Vec3, Vec3)> + Sync + '_,
    ) {
        let mask = self
            .exact_outline
            .as_ref()
            .expect("invariant broken: the analytic mode's raster has its outline");
        let d = scene.view().to_camera();
        let (shape, transform) = (self.shape, &self.transform);
        (mask, move |xy| shape.hit(transform, d, xy))
    }

    /// The outline (after giving its fringe pixels a drawn neighbour's colour) and the view
    /// transform the frame's mesh is handed on in.
    pub(crate) fn outline(
        self,
        pixmap: &mut tiny_skia::Pixmap,
        camera: crate::Camera,
    ) -> Result<(tiny_skia::Mask, Option<ViewTransform>), Error> {
        let mask = match self.exact_outline {
            Some(mask) => {
                depth::fill_fringe(pixmap, &mask);
                mask
            }
            None => self.depth.outline(pixmap, camera)?,
        };
        Ok((mask, Some(self.transform)))
    }
}

/// A flat-shaded solid as its vector output draws it ([`flat_polygons`]).
pub struct FlatPolygons {
    /// The triangles its camera sees, in view space (what the overlays and the projection take).
    pub shaded: crate::ShadedMesh,
    /// Each triangle's colour exactly as the PNG fills it (lit in world space, where the lights
    /// are).
    pub colours: Vec<[u8; 3]>,
    /// The painter's order, far to near.
    pub order: Vec<usize>,
}

/// A flat-shaded solid as its vector output draws it.
pub fn flat_polygons(scene: &Scene) -> Result<FlatPolygons, Error> {
    let scene = &seen_scene(scene);
    let shader = Shader::new(scene);
    let ((mesh, face, vertex), transform) = seen_mesh(scene, &shader, &mut StageTimes::default())?;
    let colours = crate::raster::flat_colours(&mesh, &face, &shader)
        .into_iter()
        .map(|c| shader.encode(c))
        .collect();
    let depths: Vec<f32> = mesh
        .positions
        .iter()
        .map(|&p| transform.apply(p).z)
        .collect();
    let order = far_to_near(&mesh, &depths);
    let (mesh, face_normals, vertex_normals) = solid::in_view(&transform, (mesh, face, vertex));
    let shaded = crate::ShadedMesh {
        mesh,
        face_normals,
        vertex_normals,
    };
    Ok(FlatPolygons {
        shaded,
        colours,
        order,
    })
}

/// The triangles far to near by their centroid's view depth (`depths`: one per vertex), index on
/// ties: the painter's order of a solid's flat fills.
pub fn far_to_near(mesh: &Mesh, depths: &[f32]) -> Vec<usize> {
    let key = |t: usize| {
        let [a, b, c] = mesh.triangles[t].map(|v| depths[v as usize]);
        a + b + c
    };
    let mut order: Vec<usize> = (0..mesh.num_triangles()).collect();
    order.sort_by(|&s, &t| key(s).total_cmp(&key(t)).then(s.cmp(&t)));
    order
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
            scene.view().elevation,
            scene.view().azimuth,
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
