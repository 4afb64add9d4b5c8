//! The one pipeline of every frame: a scene to pixels, for the top-down map (sphere, ellipsoid,
//! terrain from straight above), the oblique terrain view and the measuring float pass. The
//! facade (`lib.rs`) re-exports [`render`], [`render_frame`] and the rest.

use std::time::Instant;

use crate::frame::{Frame, ShadedMesh, StageTimes};
use crate::scene::{Camera, Scene, ShadingMode};
use crate::shading::Shader;
use crate::triangulate::Mesh;
use crate::{Error, object, oblique, raster, solid};

/// Renders a scene into a new pixmap (premultiplied RGBA, as tiny-skia stores it).
pub fn render(scene: &Scene) -> Result<tiny_skia::Pixmap, Error> {
    render_frame(scene).map(|frame| frame.pixmap)
}

/// [`render`], keeping the mesh and the stage timings.
///
/// The one pipeline of every frame, for the top-down map (sphere, ellipsoid, terrain from
/// straight above) and the oblique terrain view alike: validate, mesh and normals, then the
/// shading mode (`shade`, the one place that dispatches on it) drawn by the view's rasteriser,
/// then the outline composited over the background.
pub fn render_frame(scene: &Scene) -> Result<Frame, Error> {
    // The cube and the cylinder: meshed, culled and lit in their own view space.
    if scene.object.solid().is_some() {
        return solid::render_frame(scene); // which validates the scene itself
    }
    let view = if oblique::is_oblique(scene) {
        ViewKind::Oblique
    } else {
        ViewKind::Map
    };
    render_frame_in(scene, view)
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
}

/// [`render_frame`] in the given view (the oblique view may be forced on a map, for tests).
pub(crate) fn render_frame_in(scene: &Scene, view: ViewKind) -> Result<Frame, Error> {
    scene.validate()?;
    let camera = scene.camera();
    let shader = Shader::new(scene);
    let mut times = StageTimes::default();
    let mut pixmap = raster::new_pixmap(camera)?;
    // The mesh and its normals; the map's analytic mode needs none.
    let meshed = match view {
        ViewKind::Oblique => Some(oblique::timed_oblique_mesh(scene, &shader, &mut times)?),
        ViewKind::Map if scene.shading.uses_mesh() => {
            Some(object::timed_world_mesh(scene, &shader, &mut times)?)
        }
        ViewKind::Map => None,
    };

    let start = Instant::now();
    let mask = match &meshed {
        None => {
            let mask = raster::surface::outline_mask(camera, &scene.object)?;
            raster::surface::draw_analytic(&mut pixmap, camera, &mask, &shader, &scene.object);
            mask
        }
        Some((mesh, face_normals, vertex_normals)) => {
            let target = match view {
                ViewKind::Map => Target::Map,
                ViewKind::Oblique => Target::Oblique(oblique::ObliqueRaster::new(scene, mesh)?),
            };
            shade(
                &mut pixmap,
                scene,
                &shader,
                (mesh, face_normals, vertex_normals),
                &target,
            )?;
            target.outline(&mut pixmap, camera, mesh)?
        }
    };
    raster::composite(&mut pixmap, &mask, scene.background);
    times.shade = start.elapsed();
    // The analytic mode keeps no mesh (the oblique one drew through a dense depth mesh).
    let mesh =
        meshed
            .filter(|_| scene.shading.uses_mesh())
            .map(|(mesh, face_normals, vertex_normals)| ShadedMesh {
                mesh,
                face_normals,
                vertex_normals,
            });
    Ok(Frame {
        pixmap,
        mesh,
        times,
    })
}

/// The view's rasteriser: what each kind of shading is drawn with.
pub(crate) enum Target {
    /// Fills and the per-pixel pass of the top-down map.
    Map,
    /// The oblique view's regions and depths.
    Oblique(oblique::ObliqueRaster),
    /// The top-down map's colours before rounding, one per pixel (NaN where no triangle
    /// covers it), from the same pixel programs the map's pass runs: what `tradeoff` measures.
    MapFloat(std::cell::RefCell<Vec<glam::Vec3>>),
}

impl Target {
    /// The outline to composite with (the oblique view also fills its fringe pixels here).
    fn outline(
        &self,
        pixmap: &mut tiny_skia::Pixmap,
        camera: Camera,
        mesh: &Mesh,
    ) -> Result<tiny_skia::Mask, Error> {
        match self {
            Target::Map | Target::MapFloat(_) => raster::silhouette_mask(camera, mesh),
            Target::Oblique(view) => view.outline(pixmap, camera),
        }
    }
}

/// The one place that dispatches on the shading mode: what each mode computes from the mesh
/// (a colour per face, a colour per vertex, interpolated normals, the exact surface), drawn by
/// `target`'s rasteriser. Does not composite.
pub(crate) fn shade(
    pixmap: &mut tiny_skia::Pixmap,
    scene: &Scene,
    shader: &Shader,
    (mesh, face_normals, vertex_normals): (&Mesh, &[glam::Vec3], &[glam::Vec3]),
    target: &Target,
) -> Result<(), Error> {
    let camera = scene.camera();
    let float = |out: &std::cell::RefCell<Vec<glam::Vec3>>, program: &dyn FloatPass| {
        *out.borrow_mut() = program.run(camera, &raster::regions(camera, mesh));
    };
    match (scene.shading, target) {
        (ShadingMode::Flat, _) => {
            let colours = raster::flat_colours(mesh, face_normals, shader);
            match target {
                Target::Map => raster::draw_flat(pixmap, camera, mesh, &colours, shader),
                Target::Oblique(view) => view.draw_flat(pixmap, scene, mesh, &colours, shader),
                Target::MapFloat(out) => float(out, &raster::FlatProgram::new(&colours, shader)),
            }
        }
        (ShadingMode::Gouraud, _) => {
            let colours = raster::gouraud_colours(mesh, vertex_normals, shader);
            match target {
                Target::Map => raster::draw_gouraud(pixmap, camera, mesh, &colours, shader),
                Target::Oblique(view) => view.draw_gouraud(pixmap, &colours, shader),
                Target::MapFloat(out) => {
                    let program = raster::GouraudProgram {
                        vertex_colours: &colours,
                        shader,
                    };
                    float(out, &program)
                }
            }
        }
        (ShadingMode::Phong, Target::Map) => {
            raster::draw_phong(pixmap, camera, mesh, vertex_normals, shader)
        }
        (ShadingMode::Phong, Target::Oblique(view)) => {
            view.draw_phong(pixmap, mesh, vertex_normals, shader)
        }
        (ShadingMode::Phong, Target::MapFloat(out)) => {
            let program = raster::PhongProgram {
                camera,
                mesh,
                vertex_normals,
                shader,
            };
            float(out, &program)
        }
        (ShadingMode::Analytic, Target::MapFloat(_)) => {
            return Err(Error::invalid(
                "shading",
                "analytic",
                "the float pass is for the mesh modes; the analytic reference is exact",
            ));
        }
        (ShadingMode::Analytic, Target::Map) => {
            let mask = raster::surface::outline_mask(camera, &scene.object)?;
            raster::surface::draw_analytic(pixmap, camera, &mask, shader, &scene.object);
        }
        (ShadingMode::Analytic, Target::Oblique(view)) => {
            view.draw_analytic(pixmap, scene, mesh, shader)?
        }
    }
    Ok(())
}

/// Shades a mesh in the scene's mode into `pixmap` as the top-down map draws it, without
/// compositing (the analytic mode draws the exact surface).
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
        &Target::Map,
    )
    .expect("invariant broken: the mask has the pixmap's size");
}

/// A pixel program's float pass, object-safe so [`shade`] can hand any program over.
trait FloatPass {
    fn run(&self, camera: Camera, regions: &[raster::Region]) -> Vec<glam::Vec3>;
}

impl<P: raster::PixelProgram> FloatPass for P {
    fn run(&self, camera: Camera, regions: &[raster::Region]) -> Vec<glam::Vec3> {
        raster::shade_float(camera, regions, self)
    }
}

/// The frame's colours before rounding (unclamped, NaN outside the mesh), one per pixel, by the
/// same dispatch and pixel programs as the top-down map's render: for measuring.
pub fn float_colours(scene: &Scene, mesh: &ShadedMesh) -> Result<Vec<glam::Vec3>, Error> {
    let target = Target::MapFloat(Default::default());
    let mut unused = raster::new_pixmap(Camera { size: 1 })?;
    shade(
        &mut unused,
        scene,
        &Shader::new(scene),
        (&mesh.mesh, &mesh.face_normals, &mesh.vertex_normals),
        &target,
    )?;
    match target {
        Target::MapFloat(out) => Ok(out.into_inner()),
        _ => unreachable!("the target is the float pass"),
    }
}
