//! Tests of the stages themselves (the triangulation, the normals, the rasteriser, the oblique
//! view's depth buffer, the solids' meshes): they moved here from `tests/integration/` when the
//! stage modules became private, so the public API need not grow for them. The tests that use
//! only the public API (and the binary) stay in `tests/integration/`.
//!
//! `reference.rs` is the integration tests' independent f64 model of the lecture's shading,
//! shared with them (`#[path]`), not copied.

#[path = "../../tests/integration/reference.rs"]
mod reference;

mod diagrams;
mod edges;
mod float_pass;
mod grazing;
mod objects;
mod oblique;
mod properties;
mod solids;

/// The RGBA bytes of `scene`'s render on a pool of `threads` threads: for the checks that the
/// output does not depend on the thread count.
fn render_on_threads(scene: &crate::Scene, threads: usize) -> Vec<u8> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| crate::render(scene).unwrap().data().to_vec())
}
