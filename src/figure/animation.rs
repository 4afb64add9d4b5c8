//! A figure as an animation: one frame per panel, for the GIF and APNG writers
//! ([`crate::output::encode_gif`], [`crate::output::encode_apng`]).
//!
//! Frame `k` is panel `k` alone as a one-panel figure with its caption (`shininess = 32`), so a
//! slide says which value it shows. Every frame is cut to the rows all the frames' shapes cover,
//! so they share one size; where the shape keeps its size (the sphere, a top-down terrain) each
//! frame is exactly the PNG a one-value sweep writes.
//! Frames render in parallel (rayon) and come back in order, byte-identical to a serial run.

use rayon::prelude::*;
use tiny_skia::Pixmap;

use crate::Error;
use crate::figure::{Figure, Layout, RenderOptions};

/// The frames of `figure`: each panel alone, laid out by `layout` (its columns are ignored).
pub fn frames(figure: &Figure, layout: Layout) -> Vec<Figure> {
    let layout = Layout {
        columns: Some(1),
        ..layout
    };
    // One size for every frame: each is cut to the rows all the sweep's shapes cover (an
    // orbit of a terrain changes its shape's height from frame to frame).
    let extent = figure
        .extent
        .unwrap_or_else(|| super::fit::extent(&figure.panels));
    figure
        .panels
        .iter()
        .map(|p| Figure {
            extent: Some(extent),
            ..Figure::new(vec![p.clone()], layout, figure.overlays)
        })
        .collect()
}

/// One rendered frame: the panel alone (what `--each` writes) and the whole frame.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The panel with its overlays, without margins or caption.
    pub panel: Pixmap,
    /// The one-panel figure: panel, margins, caption.
    pub frame: Pixmap,
}

/// Renders `frames` in parallel, in order.
pub fn render(frames: &[Figure]) -> Result<Vec<Frame>, Error> {
    // Each frame has one panel: parallel over frames, serial inside one.
    let options = RenderOptions {
        serial: true,
        progress: None,
    };
    frames
        .par_iter()
        .map(|f| {
            let (mut panels, frame) = f.render_with_panels(&options)?;
            let panel = panels
                .pop()
                .ok_or_else(|| Error::invalid("panels", 0, "a frame needs a panel"))?;
            Ok(Frame { panel, frame })
        })
        .collect()
}
