//! The one pipeline of every frame: a scene to pixels, for the top-down map (sphere, ellipsoid,
//! terrain from straight above), the oblique terrain view, the solids (cube, cylinder) and the
//! measuring float pass (every mode, the analytic reference included). The facade (`lib.rs`)
//! re-exports [`render`], [`render_frame`] and the rest.

use std::time::Instant;

use crate::frame::{Frame, ShadedMesh, StageTimes};
use crate::scene::{Camera, Scene, ShadingMode};
use crate::shading::Shader;
use crate::triangulate::Mesh;
use crate::{Error, geometry, object, oblique, raster, solid, viewpoint};

/// Renders a scene into a new pixmap (premultiplied RGBA, as tiny-skia stores it).
pub fn render(scene: &Scene) -> Result<tiny_skia::Pixmap, Error> {
    render_frame(scene).map(|frame| frame.pixmap)
}

/// [`render`], keeping the mesh and the stage timings.
///
/// The one pipeline of every frame, for the top-down map (sphere, ellipsoid, terrain from
/// straight above), the oblique terrain view and the solids (cube, cylinder) alike: validate,
/// mesh and normals, then the shading mode (`shade`, the one place that dispatches on it) drawn
/// by the view's rasteriser (a `Target`), then the outline composited over the background.
pub fn render_frame(scene: &Scene) -> Result<Frame, Error> {
    render_frame_in(scene, ViewKind::of(scene))
}

/// Renders the terrain in the oblique view whatever the elevation (at 90° it is the map drawn
/// through the depth buffer): [`render_frame`]'s pipeline with that view forced, for comparing
/// the two views.
pub fn render_oblique_frame(scene: &Scene) -> Result<Frame, Error> {
    render_frame_in(scene, ViewKind::Oblique)
}

/// How a frame's triangles reach the pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ViewKind {
    /// Orthographic, straight down −z: fills in any order, no depth test.
    Map,
    /// The terrain from `--elevation`/`--azimuth`: hidden surfaces removed.
    Oblique,
    /// The cube or the cylinder from their camera, or the ellipsoid from anywhere but straight
    /// above: the triangles facing the camera, lit in world space, rasterised in view space
    /// ([`solid`]).
    Solid,
}

impl ViewKind {
    /// The view a scene is drawn in.
    pub(crate) fn of(scene: &Scene) -> ViewKind {
        if solid::draws(scene) {
            ViewKind::Solid
        } else if oblique::is_oblique(scene) {
            ViewKind::Oblique
        } else {
            ViewKind::Map
        }
    }
}

/// The mesh stage of a frame in `view`: the mesh and its normals, in world space (for a solid
/// the triangles its camera sees); `None` where the mode needs no mesh (analytic on the map and
/// on a solid).
fn mesh_stage(
    scene: &Scene,
    shader: &Shader,
    view: ViewKind,
    times: &mut StageTimes,
) -> Result<Option<NormalMesh>, Error> {
    Ok(match view {
        ViewKind::Oblique => Some(oblique::timed_oblique_mesh(scene, shader, times)?),
        _ if !scene.shading.uses_mesh() => None,
        ViewKind::Solid => Some(solid::seen_mesh(scene, shader, times)?.0),
        ViewKind::Map => Some(object::timed_world_mesh(scene, shader, times)?),
    })
}

/// A mesh with its face normals and (possibly empty) vertex normals.
type NormalMesh = (Mesh, Vec<glam::Vec3>, Vec<glam::Vec3>);

/// [`render_frame`] in the given view (the oblique view may be forced on a map, for tests).
pub(crate) fn render_frame_in(scene: &Scene, view: ViewKind) -> Result<Frame, Error> {
    scene.validate()?;
    // The camera filled in (the object's default view), the sphere's world turned into it.
    let scene = &viewpoint::seen(scene);
    let camera = scene.camera();
    let shader = Shader::new(scene);
    let mut times = StageTimes::default();
    let empty = NormalMesh::default();
    // On a second core: the image is allocated (and its pages touched) while the mesh is
    // built, and the mesh's outline mask drawn while it is shaded.
    let (pixmap, staged) = rayon::join(
        || raster::new_pixmap(camera),
        || -> Result<_, Error> {
            let meshed = mesh_stage(scene, &shader, view, &mut times)?;
            let start = Instant::now();
            let mesh = meshed.as_ref().map_or(&empty.0, |m| &m.0);
            let target = Target::new(scene, view, mesh)?;
            Ok((meshed, target, start.elapsed()))
        },
    );
    let (mut pixmap, (meshed, target, target_time)) = (pixmap?, staged?);
    let (mesh, face_normals, vertex_normals) = meshed.as_ref().unwrap_or(&empty);

    let start = Instant::now();
    let (shaded, early_mask) = rayon::join(
        || {
            shade(
                &mut pixmap,
                scene,
                &shader,
                (mesh, face_normals, vertex_normals),
                &target,
            )
        },
        || target.mesh_outline(camera, mesh).transpose(),
    );
    shaded?;
    let (mask, to_frame) = match early_mask? {
        Some(mask) => (mask, None),
        None => target.outline(&mut pixmap, camera, mesh)?,
    };
    raster::composite(&mut pixmap, &mask, scene.background);
    times.shade = target_time + start.elapsed();
    // The analytic mode keeps no mesh (the oblique one drew through a dense depth mesh); a
    // solid's is handed on in view space, where the overlays draw it.
    let mesh = meshed.filter(|_| scene.shading.uses_mesh()).map(|meshed| {
        let (mesh, face_normals, vertex_normals) = match &to_frame {
            Some(transform) => geometry::solid::in_view(transform, meshed),
            None => meshed,
        };
        ShadedMesh {
            mesh,
            face_normals,
            vertex_normals,
        }
    });
    Ok(Frame {
        pixmap,
        mesh,
        times,
    })
}

/// The view's rasteriser (what each kind of shading is drawn with), and optionally the float
/// pass instead of the pixels.
pub(crate) struct Target {
    raster: Raster,
    /// When set, the colours before rounding, one per pixel (NaN where nothing is drawn), from
    /// the same pixel programs the view's pass runs (the analytic mode's included), instead of
    /// drawing: what `tradeoff` measures.
    float: Option<std::sync::Mutex<Vec<glam::Vec3>>>,
}

/// The three rasterisers.
enum Raster {
    /// Fills and the per-pixel pass of the top-down map; the analytic mode's outline.
    Map { outline: Option<tiny_skia::Mask> },
    /// The oblique view's regions and depths.
    Oblique(oblique::ObliqueRaster),
    /// A solid's culled triangles in view space, or its exact outline (analytic).
    Solid(solid::SolidRaster),
}

impl Target {
    /// The rasteriser of `view` for `mesh` (empty where the mode needs none).
    pub(crate) fn new(scene: &Scene, view: ViewKind, mesh: &Mesh) -> Result<Target, Error> {
        let analytic = scene.shading == ShadingMode::Analytic;
        let raster = match view {
            ViewKind::Map => Raster::Map {
                outline: analytic
                    .then(|| raster::surface::outline_mask(scene.camera(), &scene.object))
                    .transpose()?,
            },
            ViewKind::Oblique => Raster::Oblique(oblique::ObliqueRaster::new(scene, mesh)?),
            ViewKind::Solid => Raster::Solid(solid::SolidRaster::new(scene, mesh)?),
        };
        Ok(Target {
            raster,
            float: None,
        })
    }

    /// The same rasteriser running the float pass.
    fn float(self) -> Target {
        Target {
            float: Some(Default::default()),
            ..self
        }
    }

    /// Runs `program` as the float pass if this target is one: then true.
    fn run_float<P: raster::PixelProgram>(
        &self,
        camera: Camera,
        mesh: &Mesh,
        program: &P,
    ) -> Result<bool, Error> {
        let Some(out) = &self.float else {
            return Ok(false);
        };
        *out.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) = match &self.raster {
            Raster::Map { .. } => {
                raster::shade_float(camera, &raster::regions(camera, mesh), program)?
            }
            Raster::Oblique(view) => view.shade_float(camera, program),
            Raster::Solid(view) => view.depth().shade_float(camera, program),
        };
        Ok(true)
    }

    /// Runs the analytic mode's per-pixel program (`surface` at each pixel centre `mask` touches,
    /// lit by `shader`) as the float pass if this target is one: then true.
    fn run_float_seen(
        &self,
        camera: Camera,
        mask: &tiny_skia::Mask,
        shader: &Shader,
        surface: impl Fn(glam::Vec2) -> Option<(glam::Vec3, glam::Vec3)> + Sync,
    ) -> Result<bool, Error> {
        let Some(out) = &self.float else {
            return Ok(false);
        };
        *out.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) =
            raster::surface::shade_float_seen(camera, mask, shader, surface)?;
        Ok(true)
    }

    /// The outline of the top-down map's mesh, which depends on the mesh alone (so it may be
    /// drawn while the mesh is shaded); `None` where the outline is another's (the analytic
    /// mode's exact one, the oblique and solid views').
    fn mesh_outline(&self, camera: Camera, mesh: &Mesh) -> Option<Result<tiny_skia::Mask, Error>> {
        matches!(self.raster, Raster::Map { outline: None })
            .then(|| raster::silhouette_mask(camera, mesh))
    }

    /// The outline to composite with (the oblique views also fill their fringe pixels here),
    /// and for a solid the view transform its frame's mesh is handed on in.
    fn outline(
        self,
        pixmap: &mut tiny_skia::Pixmap,
        camera: Camera,
        mesh: &Mesh,
    ) -> Result<(tiny_skia::Mask, Option<geometry::view::ViewTransform>), Error> {
        Ok(match self.raster {
            Raster::Map {
                outline: Some(mask),
            } => (mask, None),
            Raster::Map { outline: None } => (raster::silhouette_mask(camera, mesh)?, None),
            Raster::Oblique(view) => (view.outline(pixmap, camera)?, None),
            Raster::Solid(view) => view.outline(pixmap, camera)?,
        })
    }
}

/// The one place that dispatches on the shading mode: what each mode computes from the mesh
/// (a colour per face, a colour per vertex, interpolated normals, the exact surface), drawn by
/// `target`'s rasteriser (or run as its float pass). Does not composite.
pub(crate) fn shade(
    pixmap: &mut tiny_skia::Pixmap,
    scene: &Scene,
    shader: &Shader,
    (mesh, face_normals, vertex_normals): (&Mesh, &[glam::Vec3], &[glam::Vec3]),
    target: &Target,
) -> Result<(), Error> {
    let camera = scene.camera();
    match scene.shading {
        ShadingMode::Flat => {
            let colours = raster::flat_colours(mesh, face_normals, shader);
            if target.run_float(camera, mesh, &raster::FlatProgram::new(&colours, shader))? {
                return Ok(());
            }
            match &target.raster {
                Raster::Map { .. } => raster::draw_flat(pixmap, camera, mesh, &colours, shader),
                Raster::Oblique(view) => view.draw_flat(pixmap, scene, mesh, &colours, shader),
                Raster::Solid(view) => view.draw_flat(pixmap, mesh, &colours, shader),
            }
        }
        ShadingMode::Gouraud => {
            let colours = raster::gouraud_colours(mesh, vertex_normals, shader);
            let program = raster::GouraudProgram {
                vertex_colours: &colours,
                shader,
            };
            if target.run_float(camera, mesh, &program)? {
                return Ok(());
            }
            match &target.raster {
                Raster::Map { .. } => raster::draw_gouraud(pixmap, camera, mesh, &colours, shader),
                Raster::Oblique(view) => view.draw_depth(pixmap, &program),
                Raster::Solid(view) => view.depth().draw_depth(pixmap, &program),
            }
        }
        ShadingMode::Phong => match &target.raster {
            Raster::Map { .. } => {
                let program = raster::PhongProgram {
                    camera,
                    mesh,
                    vertex_normals,
                    shader,
                };
                if !target.run_float(camera, mesh, &program)? {
                    raster::draw_phong(pixmap, camera, mesh, vertex_normals, shader)
                }
            }
            // Lit in world space, rasterised in view space: the world normal and point
            // interpolated through the depth buffer.
            Raster::Oblique(_) | Raster::Solid(_) => {
                let program = oblique::ObliquePhong {
                    mesh,
                    vertex_normals,
                    shader,
                };
                if !target.run_float(camera, mesh, &program)? {
                    match &target.raster {
                        Raster::Oblique(view) => view.draw_depth(pixmap, &program),
                        Raster::Solid(view) => view.depth().draw_depth(pixmap, &program),
                        Raster::Map { .. } => unreachable!("matched above"),
                    }
                }
            }
        },
        // The exact surface at each pixel: found by the view (the map's exact_surface at the
        // pixel centre, the oblique terrain through its dense depth mesh, a solid's ray), lit by
        // the shader; the float pass runs the same per-pixel program.
        ShadingMode::Analytic => match &target.raster {
            Raster::Map { outline } => {
                let mask = match outline {
                    Some(mask) => mask,
                    None => &raster::surface::outline_mask(camera, &scene.object)?,
                };
                let surface = raster::surface::map_surface(&scene.object);
                if !target.run_float_seen(camera, mask, shader, surface)? {
                    raster::surface::draw_analytic(pixmap, camera, mask, shader, &scene.object);
                }
            }
            Raster::Oblique(view) => {
                let program = oblique::ExactTerrain::new(scene, mesh, shader)?;
                if !target.run_float(camera, mesh, &program)? {
                    view.draw_depth(pixmap, &program);
                }
            }
            Raster::Solid(view) => {
                let (mask, surface) = view.exact(scene);
                if !target.run_float_seen(camera, mask, shader, &surface)? {
                    raster::surface::draw_seen(pixmap, camera, mask, shader, surface);
                }
            }
        },
    }
    Ok(())
}

/// Shades a mesh in the scene's mode into `pixmap` as the top-down map draws it, without
/// compositing (the analytic mode draws the exact surface).
#[cfg(test)]
pub fn draw_mesh(
    pixmap: &mut tiny_skia::Pixmap,
    scene: &Scene,
    shader: &Shader,
    mesh: &Mesh,
    face_normals: &[glam::Vec3],
    vertex_normals: &[glam::Vec3],
) {
    shade(
        pixmap,
        scene,
        shader,
        (mesh, face_normals, vertex_normals),
        &Target {
            raster: Raster::Map { outline: None },
            float: None,
        },
    )
    .expect("invariant broken: the mask has the pixmap's size");
}

/// The frame's colours before rounding (unclamped; NaN where nothing is drawn: no triangle
/// covers the pixel centre, or for the analytic mode the outline does not touch the pixel or
/// its centre misses the surface), one per pixel, through [`render_frame`]'s own stages (mesh,
/// normals, the view's rasteriser and its pixel programs, in every shading mode) with the float
/// pass as target: for measuring any view and mode, the analytic reference included. Rounded by
/// the shader's encode they are the render's pixels before the outline is composited (and, in
/// the oblique and solid views, the undrawn fringe filled).
pub fn frame_float_colours(scene: &Scene) -> Result<Vec<glam::Vec3>, Error> {
    scene.validate()?;
    let view = ViewKind::of(scene);
    let scene = &viewpoint::seen(scene);
    let shader = Shader::new(scene);
    let meshed = mesh_stage(scene, &shader, view, &mut StageTimes::default())?;
    let (mesh, face, vertex) = meshed.unwrap_or_default();
    let target = Target::new(scene, view, &mesh)?;
    float_pass(scene, (&mesh, &face, &vertex), target)
}

fn float_pass(
    scene: &Scene,
    mesh: (&Mesh, &[glam::Vec3], &[glam::Vec3]),
    target: Target,
) -> Result<Vec<glam::Vec3>, Error> {
    let target = target.float();
    let mut unused = raster::new_pixmap(Camera { size: 1 })?;
    shade(&mut unused, scene, &Shader::new(scene), mesh, &target)?;
    Ok(target
        .float
        .expect("invariant broken: the target is the float pass")
        .into_inner()
        .unwrap_or_else(|poisoned| poisoned.into_inner()))
}
