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

pub mod budget;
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
mod pipeline;
pub mod raster;
pub mod scene;
pub mod shading;
pub mod solid;
pub mod svg;
pub mod text;
pub mod tradeoff;
pub mod transform;
pub mod triangulate;
pub mod viewpoint;

mod frame;

pub use error::Error;
pub use frame::{Frame, ShadedMesh, StageTimes};
pub use pipeline::{
    draw_mesh, float_colours, frame_float_colours, render, render_frame, render_oblique_frame,
};
pub use scene::{Background, Camera, DirectionalLight, Material, Scene, ShadingMode};
pub use shading::Shader;
pub use tiny_skia;
pub use triangulate::Mesh;
