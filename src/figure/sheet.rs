//! Rendering a [`Figure`]: every panel (in parallel), then one sheet with captions and signs.

use rayon::prelude::*;
use tiny_skia::{Color, Pixmap};

use crate::figure::layout::{CAPTION_LEADING, GAP, Grid, SIGN_GAP, TITLE_SCALE};
use crate::figure::{Figure, overlay};
use crate::text::{self, Anchor};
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
    super::check_truthful(scene)?;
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
        let count = self.panels.len() as u32;
        let columns = self.layout.columns.unwrap_or(count).clamp(1, count.max(1));
        // A sign after a row's last panel (the sum wraps) needs a gap at the row's end.
        let wraps = self
            .signs
            .iter()
            .enumerate()
            .take(self.panels.len().saturating_sub(1))
            .any(|(k, sign)| !sign.trim().is_empty() && (k as u32 + 1).is_multiple_of(columns));
        let grid = self
            .layout
            .grid_with_trailing_gap(count, gap, captions, wraps)?;
        let (_, height) = self.panel_rows(grid.panel);
        let grid = grid.with_panel_height(height);
        if self.title.trim().is_empty() {
            return Ok(grid);
        }
        let strip = self.layout.caption_px() * TITLE_SCALE * CAPTION_LEADING;
        Ok(grid.with_title(strip.ceil() as u32))
    }

    /// The rows (first, count) of each square panel that the sheet shows ([`super::fit`]).
    pub fn panel_rows(&self, side: u32) -> (u32, u32) {
        let arrow = self
            .panels
            .iter()
            .any(|p| p.overlays.unwrap_or(self.overlays).light_arrow);
        match self.extent {
            Some(extent) => super::fit::rows_of(extent, arrow, side),
            None => super::fit::panel_rows(&self.panels, arrow, side),
        }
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
                scene.validate()?;
                super::check_truthful(&scene).map(|()| scene)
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
        let (top, height) = self.panel_rows(scenes.first().map_or(0, |s| s.size));
        let one = |&(scene, overlays): &(&Scene, overlay::Overlays)| {
            let pixmap = render_panel(scene, overlays).and_then(|p| crop_rows(p, top, height));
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
        self.render_with_panels(options).map(|(_, sheet)| sheet)
    }

    /// Renders every panel and the whole figure from them; returns both. The blank sheet is made
    /// while the panels render (unless `options.serial`): its pages are touched for the first
    /// time there, which costs as much as the panel copies.
    pub fn render_with_panels(
        &self,
        options: &RenderOptions,
    ) -> Result<(Vec<Pixmap>, Pixmap), Error> {
        let (panels, sheet) = if options.serial {
            (self.render_panels(options), self.blank_sheet())
        } else {
            rayon::join(|| self.render_panels(options), || self.blank_sheet())
        };
        let panels = panels?;
        let sheet = self.compose_onto(sheet?, &panels)?;
        Ok((panels, sheet))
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
        self.compose_onto(self.blank_sheet()?, panels)
    }

    /// The figure's sheet in its background colour, before any panel or caption.
    fn blank_sheet(&self) -> Result<Pixmap, Error> {
        let grid = self.grid()?;
        let mut sheet = crate::raster::try_pixmap(grid.width, grid.height, "figure")?;
        if let Some([r, g, b]) = self.background().rgb8() {
            sheet.fill(Color::from_rgba8(r, g, b, 255));
        }
        Ok(sheet)
    }

    /// The background of the sheet: the first panel's.
    fn background(&self) -> Background {
        self.panels
            .first()
            .map(|p| p.scene.background)
            .unwrap_or_default()
    }

    /// [`Figure::compose`] onto a sheet from [`Figure::blank_sheet`].
    fn compose_onto(&self, mut sheet: Pixmap, panels: &[Pixmap]) -> Result<Pixmap, Error> {
        let grid = self.grid()?;
        let background = self.background();
        for (k, panel) in panels.iter().enumerate() {
            let (x, y) = grid.panel_origin(k as u32);
            copy_pixels(&mut sheet, panel, x, y);
        }
        let ink = text_colour(background);
        for label in self.labels(&grid) {
            let (x, y) = label.centre;
            text::draw_text(
                &mut sheet,
                label.text,
                label.size,
                x,
                y,
                Anchor::Centre,
                ink,
            );
        }
        Ok(sheet)
    }

    /// The captions, the title and the signs, each with its size and centre on `grid`: what
    /// [`compose`](Figure::compose) draws and the vector writers outline, in that order.
    pub(crate) fn labels(&self, grid: &Grid) -> Vec<Label<'_>> {
        let caption_px = self.layout.caption_px();
        // One size for every caption: the point size, or less if the widest would not fit.
        let size = self
            .panels
            .iter()
            .map(|p| fit(&p.caption, caption_px, 0.94 * grid.panel as f32))
            .fold(caption_px, f32::min);
        let mut labels: Vec<Label> = self
            .panels
            .iter()
            .enumerate()
            .map(|(k, panel)| Label {
                text: &panel.caption,
                size,
                centre: grid.caption_centre(k as u32),
            })
            .collect();
        if grid.title > 0 {
            let width = grid.width as f32 - 2.0 * grid.margin as f32;
            labels.push(Label {
                text: &self.title,
                size: fit(&self.title, caption_px * TITLE_SCALE, width),
                centre: grid.title_centre(),
            });
        }
        let sign_px = (2.0 * caption_px).min(1.2 * grid.gap as f32);
        for (k, sign) in self
            .signs
            .iter()
            .enumerate()
            .take(self.panels.len().saturating_sub(1))
        {
            // Between two panels of one row, or in the gap after a row's end where the sum
            // wraps onto the next row.
            labels.push(Label {
                text: sign,
                size: fit(sign, sign_px, 0.9 * grid.gap as f32),
                centre: grid.gap_centre(k as u32),
            });
        }
        labels
    }
}

/// One line of text on a figure sheet, centred on `centre`, `size` pixels to the em.
pub(crate) struct Label<'a> {
    pub text: &'a str,
    pub size: f32,
    pub centre: (f32, f32),
}

/// Copies `panel`'s pixels into `sheet` with its top-left corner at (x, y), row by row, clipped
/// to the sheet: what tiny-skia's `draw_pixmap` with `BlendMode::Source` at an integer offset
/// gives, byte for byte, without its per-pixel pipeline (which took two thirds of a 16-panel
/// sweep's composition, all of it on one thread).
fn copy_pixels(sheet: &mut Pixmap, panel: &Pixmap, x: u32, y: u32) {
    let (sheet_width, sheet_height) = (sheet.width(), sheet.height());
    if x >= sheet_width || y >= sheet_height {
        return;
    }
    let columns = panel.width().min(sheet_width - x) as usize;
    let rows = panel.height().min(sheet_height - y) as usize;
    let (from_stride, to_stride) = (4 * panel.width() as usize, 4 * sheet_width as usize);
    let data = sheet.data_mut();
    for (r, from) in panel
        .data()
        .chunks_exact(from_stride)
        .take(rows)
        .enumerate()
    {
        let at = (y as usize + r) * to_stride + 4 * x as usize;
        data[at..at + 4 * columns].copy_from_slice(&from[..4 * columns]);
    }
}

/// The rows `top .. top + height` of `pixmap` (all of it when that is every row).
fn crop_rows(pixmap: Pixmap, top: u32, height: u32) -> Result<Pixmap, Error> {
    if top == 0 && height == pixmap.height() {
        return Ok(pixmap);
    }
    let rect = tiny_skia::IntRect::from_xywh(0, top as i32, pixmap.width(), height)
        .expect("invariant broken: the rows lie inside the panel");
    pixmap
        .clone_rect(rect)
        .ok_or_else(|| Error::out_of_memory("panel", pixmap.width(), height))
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

#[cfg(test)]
mod tests {
    use tiny_skia::{PixmapPaint, Transform};

    use super::*;

    /// A pixmap of `width` × `height` whose premultiplied pixels are all different, some of
    /// them transparent or partly so.
    fn pattern(width: u32, height: u32, seed: u32) -> Pixmap {
        let mut pixmap = Pixmap::new(width, height).unwrap();
        for (k, pixel) in pixmap.data_mut().chunks_exact_mut(4).enumerate() {
            let v = (k as u32).wrapping_mul(2_654_435_761).wrapping_add(seed);
            let alpha = [0, 1, 128, 254, 255][(v >> 29) as usize % 5];
            let channel = |shift: u32| ((v >> shift) & 0xff).min(alpha) as u8;
            pixel.copy_from_slice(&[channel(0), channel(8), channel(16), alpha as u8]);
        }
        pixmap
    }

    #[test]
    fn copying_a_panel_gives_what_tiny_skias_source_draw_gives_clipped_to_the_sheet() {
        let panel = pattern(37, 23, 7);
        // Inside, touching the corner, and hanging over the right and bottom edges.
        for (x, y) in [
            (0, 0),
            (5, 9),
            (63 - 37, 40 - 23),
            (50, 30),
            (62, 39),
            (63, 40),
        ] {
            let mut ours = pattern(63, 40, 1);
            let mut theirs = ours.clone();
            copy_pixels(&mut ours, &panel, x, y);
            let paint = PixmapPaint {
                blend_mode: tiny_skia::BlendMode::Source,
                ..PixmapPaint::default()
            };
            theirs.draw_pixmap(
                x as i32,
                y as i32,
                panel.as_ref(),
                &paint,
                Transform::identity(),
                None,
            );
            assert!(ours.data() == theirs.data(), "panel at ({x}, {y})");
        }
    }
}
