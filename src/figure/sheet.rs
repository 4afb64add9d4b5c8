//! Rendering a [`Figure`]: every panel (in parallel), then one sheet with captions and signs.

use rayon::prelude::*;
use tiny_skia::{Color, Pixmap, PixmapPaint, Transform};

use crate::figure::layout::{GAP, Grid, SIGN_GAP};
use crate::figure::text::{self, Anchor};
use crate::figure::{Figure, overlay};
use crate::{Background, Error, Scene};

/// How to run a render.
#[derive(Clone, Copy, Default)]
pub struct RenderOptions<'a> {
    /// Render panels one after another on this thread instead of on rayon's pool. The output is
    /// the same bytes either way; this exists so that can be tested.
    pub serial: bool,
    /// Called once each time a panel is finished (from whichever thread finished it).
    pub progress: Option<&'a (dyn Fn() + Sync)>,
}

impl std::fmt::Debug for RenderOptions<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RenderOptions")
            .field("serial", &self.serial)
            .field("progress", &self.progress.is_some())
            .finish()
    }
}

/// Renders one panel with its overlays.
pub fn render_panel(scene: &Scene, overlays: overlay::Overlays) -> Result<Pixmap, Error> {
    let mut frame = crate::render_frame(scene)?;
    overlay::draw(&mut frame.pixmap, scene, frame.mesh.as_ref(), overlays);
    Ok(frame.pixmap)
}

impl Figure {
    /// Whether any panel is followed by a sign (which needs the wider gap).
    fn has_signs(&self) -> bool {
        self.signs.iter().any(|s| !s.trim().is_empty())
    }

    /// Where everything goes.
    pub fn grid(&self) -> Result<Grid, Error> {
        let gap = if self.has_signs() { SIGN_GAP } else { GAP };
        let captions = self.panels.iter().any(|p| !p.caption.is_empty());
        self.layout.grid(self.panels.len() as u32, gap, captions)
    }

    /// The panels' scenes at the layout's panel size and dpi, each validated.
    pub fn panel_scenes(&self) -> Result<Vec<Scene>, Error> {
        if self.panels.is_empty() {
            return Err(Error::invalid(
                "panels",
                0,
                "a figure needs at least one panel",
            ));
        }
        let grid = self.grid()?;
        self.panels
            .iter()
            .map(|p| {
                let scene = Scene {
                    size: grid.panel,
                    dpi: self.layout.dpi,
                    ..p.scene.clone()
                };
                scene.validate().map(|()| scene)
            })
            .collect()
    }

    /// Renders every panel (with overlays, without captions), in panel order.
    pub fn render_panels(&self, options: &RenderOptions) -> Result<Vec<Pixmap>, Error> {
        let scenes = self.panel_scenes()?;
        let jobs: Vec<_> = scenes
            .iter()
            .zip(&self.panels)
            .map(|(scene, p)| (scene, p.overlays.unwrap_or(self.overlays)))
            .collect();
        let one = |&(scene, overlays): &(&Scene, overlay::Overlays)| {
            let pixmap = render_panel(scene, overlays);
            if let Some(tick) = options.progress {
                tick();
            }
            pixmap
        };
        if options.serial {
            jobs.iter().map(one).collect()
        } else {
            jobs.par_iter().map(one).collect()
        }
    }

    /// Renders the whole figure.
    pub fn render(&self, options: &RenderOptions) -> Result<Pixmap, Error> {
        let panels = self.render_panels(options)?;
        self.compose(&panels)
    }

    /// Renders the whole figure and writes it to `path` as a PNG at the layout's dpi, atomically
    /// (a temporary file beside it, then a rename); returns the file's size in bytes.
    pub fn write_png(
        &self,
        path: &std::path::Path,
        compression: crate::output::PngCompression,
    ) -> Result<usize, Error> {
        let sheet = self.render(&RenderOptions::default())?;
        let png = crate::output::encode_png(&sheet, self.layout.dpi, compression)?;
        crate::output::write_atomic(path, &png)?;
        Ok(png.len())
    }

    /// Lays rendered panels out on a sheet and sets the captions and signs.
    pub fn compose(&self, panels: &[Pixmap]) -> Result<Pixmap, Error> {
        let grid = self.grid()?;
        let mut sheet = Pixmap::new(grid.width, grid.height).ok_or_else(|| {
            Error::invalid(
                "size",
                grid.panel,
                format!(
                    "a {}×{} px figure could not be allocated",
                    grid.width, grid.height
                ),
            )
        })?;
        let background = self
            .panels
            .first()
            .map(|p| p.scene.background)
            .unwrap_or_default();
        if let Some([r, g, b]) = background.rgb8() {
            sheet.fill(Color::from_rgba8(r, g, b, 255));
        }
        let paint = PixmapPaint {
            blend_mode: tiny_skia::BlendMode::Source,
            ..PixmapPaint::default()
        };
        for (k, panel) in panels.iter().enumerate() {
            let (x, y) = grid.panel_origin(k as u32);
            sheet.draw_pixmap(
                x as i32,
                y as i32,
                panel.as_ref(),
                &paint,
                Transform::identity(),
                None,
            );
        }
        let ink = text_colour(background);
        let caption_px = self.layout.caption_px();
        // One size for every caption: the point size, or less if the widest would not fit.
        let size = self
            .panels
            .iter()
            .map(|p| fit(&p.caption, caption_px, 0.94 * grid.panel as f32))
            .fold(caption_px, f32::min);
        for (k, panel) in self.panels.iter().enumerate() {
            let (x, y) = grid.caption_centre(k as u32);
            text::draw_text(&mut sheet, &panel.caption, size, x, y, Anchor::Centre, ink);
        }
        let sign_px = (2.0 * caption_px).min(1.2 * grid.gap as f32);
        for (k, sign) in self
            .signs
            .iter()
            .enumerate()
            .take(self.panels.len().saturating_sub(1))
        {
            // A sign sits between two panels of one row, never at a row's end.
            if !(k as u32 + 1).is_multiple_of(grid.columns) {
                let (x, y) = grid.gap_centre(k as u32);
                let size = fit(sign, sign_px, 0.9 * grid.gap as f32);
                text::draw_text(&mut sheet, sign, size, x, y, Anchor::Centre, ink);
            }
        }
        Ok(sheet)
    }
}

/// `size_px`, or smaller if `caption` would otherwise be wider than `width` pixels.
pub(crate) fn fit(caption: &str, size_px: f32, width: f32) -> f32 {
    let w = text::measure(caption, size_px).width;
    if w > width {
        size_px * width / w
    } else {
        size_px
    }
}

/// Near-black text on light or transparent backgrounds, near-white on dark ones.
pub(crate) fn text_colour(background: Background) -> Color {
    let light = match background {
        Background::Colour(c) => c.dot(glam::Vec3::new(0.2126, 0.7152, 0.0722)) > 0.45,
        Background::Transparent => true,
    };
    if light {
        Color::from_rgba8(26, 26, 26, 255)
    } else {
        Color::from_rgba8(240, 240, 240, 255)
    }
}
