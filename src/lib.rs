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

// The public API: the modules a figure is built and written with, and the names below.
// `tests/integration/api.rs` checks this list against docs/design.md ("The public API").
pub mod budget;
pub mod diagram;
pub mod figure;
pub mod measure;
pub mod output;
pub mod pdf;
pub mod scene;
pub mod svg;
pub mod tradeoff;

// The stages, private: their paths may change without a user noticing. The `bench` feature
// (for `benches/stages.rs`, which times each stage alone) makes the three it needs public.
mod error;
mod frame;
#[cfg(feature = "bench")]
pub mod geometry;
#[cfg(not(feature = "bench"))]
mod geometry;
#[cfg(feature = "bench")]
pub mod normals;
#[cfg(not(feature = "bench"))]
mod normals;
mod object;
mod oblique;
mod pipeline;
#[cfg(feature = "bench")]
pub mod raster;
#[cfg(not(feature = "bench"))]
mod raster;
mod shading;
mod solid;
mod text;
mod transform;
mod triangulate;
mod viewpoint;

// The stages' own tests (they need the private modules); `tests/` holds those of the public API.
#[cfg(test)]
mod tests;
// So `tests/integration/reference.rs`, shared with the unit tests, names `phong_figures::Scene`
// in both.
#[cfg(test)]
extern crate self as phong_figures;

pub use error::Error;
pub use frame::{Frame, ShadedMesh, StageTimes};
pub use object::without_mesh_cache;
pub use pipeline::{frame_float_colours, render, render_frame, render_oblique_frame};
pub use scene::{
    Attenuation, Background, Camera, DirectionalLight, Light, LightKind, Material, MeshKind,
    NormalTransform, Object, ObjectKind, Scene, ShadingMode, SpecularModel, TerrainPreset, ToneMap,
    View,
};
#[cfg(feature = "bench")]
pub use shading::Shader;
pub use shading::sun;
pub use solid::{mesh_report, vertex_counts};
pub use tiny_skia;
pub use triangulate::Mesh;
