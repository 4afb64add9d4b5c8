//! # phong-figures
//!
//! Teaching figures of the Phong lighting model, rendered on the CPU.
//!
//! A unit sphere lit by one directional light, shaded in one of four modes
//! ([`ShadingMode`]): flat (one colour per triangle), Gouraud (colours interpolated from the
//! vertices), Phong (normals interpolated, lit per pixel) and analytic (the exact sphere, the
//! reference the others are measured against).
//!
//! The modules follow the data flow of one render:
//!
//! ```text
//! scene ─▶ geometry ─▶ triangulate ─▶ normals ─▶ shading ─▶ raster ─▶ output
//! Scene    samples     Mesh (spade)   per face,   Phong      tiny-skia  PNG + pHYs,
//!          of the                     averaged,   terms      fills and  atomic write
//!          visible half               exact                  a per-pixel pass
//! ```
//!
//! ```
//! # fn main() -> Result<(), phong_figures::Error> {
//! use phong_figures::{Scene, ShadingMode};
//! let scene = Scene { size: 64, shading: ShadingMode::Flat, ..Scene::default() };
//! let pixmap = phong_figures::render(&scene)?;
//! assert_eq!(pixmap.width(), 64);
//! let png = phong_figures::output::encode_png(&pixmap, scene.dpi, Default::default())?;
//! assert!(png.starts_with(b"\x89PNG"));
//! # Ok(()) }
//! ```

#![warn(missing_docs)]
#![forbid(unsafe_code)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod diagram;
pub mod error;
pub mod figure;
pub mod geometry;
pub mod measure;
pub mod normals;
pub mod object;
pub mod oblique;
pub mod output;
pub mod pdf;
pub mod raster;
pub mod scene;
pub mod shading;
pub mod svg;
pub mod tradeoff;
pub mod transform;
pub mod triangulate;

use std::time::{Duration, Instant};

pub use error::Error;
pub use scene::{Background, Camera, DirectionalLight, Material, Scene, ShadingMode};
pub use shading::Shader;
pub use tiny_skia;
pub use triangulate::Mesh;

/// Renders a scene into a new pixmap (premultiplied RGBA, as tiny-skia stores it).
pub fn render(scene: &Scene) -> Result<tiny_skia::Pixmap, Error> {
    render_frame(scene).map(|frame| frame.pixmap)
}

/// How long each stage of one render took.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    /// Sampling the visible hemisphere and triangulating it with spade.
    pub triangulate: Duration,
    /// Face and averaged vertex normals.
    pub normals: Duration,
    /// Lighting, rasterising and compositing over the background.
    pub shade: Duration,
}

/// The mesh a frame was drawn from, with its normals, for overlays and measurements.
#[derive(Clone, Debug, Default)]
pub struct ShadedMesh {
    /// The triangles.
    pub mesh: Mesh,
    /// One unit normal per triangle.
    pub face_normals: Vec<glam::Vec3>,
    /// One averaged unit normal per vertex (empty for flat shading, which does not need them).
    pub vertex_normals: Vec<glam::Vec3>,
}

/// One rendered panel: its pixels, the mesh behind them (none for the analytic mode) and how
/// long each stage took.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The image, premultiplied RGBA.
    pub pixmap: tiny_skia::Pixmap,
    /// The mesh and normals the image was shaded from; `None` in analytic mode.
    pub mesh: Option<ShadedMesh>,
    /// Stage timings of this render.
    pub times: StageTimes,
}

/// [`render`], keeping the mesh and the stage timings.
pub fn render_frame(scene: &Scene) -> Result<Frame, Error> {
    if oblique::is_oblique(scene) {
        return oblique::render_frame(scene); // which validates the scene itself
    }
    scene.validate()?;
    let camera = scene.camera();
    let shader = Shader::new(scene);
    let mut times = StageTimes::default();
    let mut pixmap = raster::new_pixmap(camera)?;

    if scene.shading == ShadingMode::Analytic {
        let start = Instant::now();
        let mask = raster::surface::outline_mask(camera, &scene.object)?;
        raster::surface::draw_analytic(&mut pixmap, camera, &mask, &shader, &scene.object);
        raster::composite(&mut pixmap, &mask, scene.background);
        times.shade = start.elapsed();
        return Ok(Frame {
            pixmap,
            mesh: None,
            times,
        });
    }

    let (mesh, face_normals, vertex_normals) =
        object::timed_world_mesh(scene, &shader, &mut times)?;

    let start = Instant::now();
    draw_mesh(
        &mut pixmap,
        scene,
        &shader,
        &mesh,
        &face_normals,
        &vertex_normals,
    );
    let mask = raster::silhouette_mask(camera, &mesh)?;
    raster::composite(&mut pixmap, &mask, scene.background);
    times.shade = start.elapsed();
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

/// Shades a mesh in the scene's (mesh-based) mode into `pixmap`, without compositing.
pub fn draw_mesh(
    pixmap: &mut tiny_skia::Pixmap,
    scene: &Scene,
    shader: &Shader,
    mesh: &Mesh,
    face_normals: &[glam::Vec3],
    vertex_normals: &[glam::Vec3],
) {
    let camera = scene.camera();
    match scene.shading {
        ShadingMode::Flat => {
            let colours = raster::flat_colours(mesh, face_normals, shader);
            raster::draw_flat(pixmap, camera, mesh, &colours, shader);
        }
        ShadingMode::Gouraud => {
            let colours = raster::gouraud_colours(mesh, vertex_normals, shader);
            raster::draw_gouraud(pixmap, camera, mesh, &colours, shader);
        }
        ShadingMode::Phong => raster::draw_phong(pixmap, camera, mesh, vertex_normals, shader),
        ShadingMode::Analytic => {
            let mask = raster::surface::outline_mask(camera, &scene.object)
                .expect("invariant broken: the mask has the pixmap's size");
            raster::surface::draw_analytic(pixmap, camera, &mask, shader, &scene.object);
        }
    }
}
