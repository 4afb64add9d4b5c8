//! Figures: panels laid out with captions, overlays and text.

pub mod text;
