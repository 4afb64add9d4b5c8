//! What one render returns: the pixels, the mesh behind them and the stage times. Plain data,
//! below the stages that fill it in (`object`, `oblique`) and the pipeline that runs them
//! ([`crate::render_frame`]), so none of them imports the crate root for it.

use std::time::Duration;

use crate::triangulate::Mesh;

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
