//! Where panels, gaps, margins and captions go on a figure sheet.
//!
//! Everything follows from one length, the panel side in pixels: given directly (`--size`) or
//! derived from a physical figure width (`--width-cm` at `--dpi`), so the figure drops into a
//! document at a known size. Gaps and margins are fractions of the panel; the caption strip's
//! height follows from the caption's size in points at the figure's dpi, so text reads the same
//! size on paper whatever the resolution.

use crate::Error;
use crate::text;

/// How big each panel is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PanelSize {
    /// Each panel is this many pixels square.
    Pixels(u32),
    /// The whole figure is this many centimetres wide at the layout's dpi.
    WidthCm(f32),
}

/// How a figure is arranged: panel size, columns, resolution and caption size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    /// The panel side, or the figure's physical width.
    pub size: PanelSize,
    /// Panels per row; `None` puts every panel in one row.
    pub columns: Option<u32>,
    /// Dots per inch: converts points and centimetres to pixels (and is written into the PNG).
    pub dpi: f32,
    /// Caption size in points (shrunk only where a caption would be wider than its panel).
    pub caption_pt: f32,
}

impl Default for Layout {
    fn default() -> Self {
        Layout {
            size: PanelSize::Pixels(256),
            columns: None,
            dpi: 300.0,
            caption_pt: 9.0,
        }
    }
}

/// Margin around the figure, as a fraction of the panel side.
pub const MARGIN: f32 = 0.04;
/// Gap between panels, as a fraction of the panel side.
pub const GAP: f32 = 0.06;
/// Gap that holds a `+` or `=` sign between panels (the terms figure).
pub const SIGN_GAP: f32 = 0.22;
/// The caption strip is this many times the caption's pixel size tall.
pub const CAPTION_LEADING: f32 = 1.6;
/// The title's size relative to the captions'.
pub const TITLE_SCALE: f32 = 1.3;
/// The smallest panel a layout accepts, in pixels.
pub const MIN_PANEL: u32 = 16;

/// A resolved layout: every position in whole pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Grid {
    /// Number of panels.
    pub count: u32,
    /// Panels per row.
    pub columns: u32,
    /// Number of rows.
    pub rows: u32,
    /// Panel side in pixels (the panels' width).
    pub panel: u32,
    /// Panel height in pixels: the side, or less where the shapes are wider than tall.
    pub panel_height: u32,
    /// Horizontal gap between panels.
    pub gap: u32,
    /// Vertical gap between one row's caption strip and the next row's panels.
    pub row_gap: u32,
    /// Margin on every side.
    pub margin: u32,
    /// Height of the caption strip under each panel (0 without captions).
    pub caption: u32,
    /// Height of the title strip over the panels (0 without a title).
    pub title: u32,
    /// Sheet width.
    pub width: u32,
    /// Sheet height.
    pub height: u32,
}

impl Layout {
    /// The caption's em size in pixels at this layout's dpi (before any shrinking to fit).
    pub fn caption_px(&self) -> f32 {
        text::points_to_pixels(self.caption_pt, self.dpi)
    }

    /// Resolves the layout for `count` panels with gaps of `gap_ratio` panel sides.
    pub fn grid(&self, count: u32, gap_ratio: f32, captions: bool) -> Result<Grid, Error> {
        self.grid_with_trailing_gap(count, gap_ratio, captions, false)
    }

    /// [`grid`](Layout::grid), with one more gap after each row's last panel when
    /// `trailing_gap`: room for the sign where a sum wraps onto the next row (`Diffuse +`).
    pub fn grid_with_trailing_gap(
        &self,
        count: u32,
        gap_ratio: f32,
        captions: bool,
        trailing_gap: bool,
    ) -> Result<Grid, Error> {
        let trailing = if trailing_gap { 1.0 } else { 0.0 };
        let count = count.max(1);
        let columns = self.columns.unwrap_or(count).clamp(1, count);
        let rows = count.div_ceil(columns);
        let panel = match self.size {
            PanelSize::Pixels(px) => px,
            PanelSize::WidthCm(cm) => {
                if !(cm.is_finite() && cm > 0.0) {
                    return Err(Error::invalid("width-cm", cm, "must be a number > 0"));
                }
                let width_px = cm / 2.54 * self.dpi;
                let c = columns as f32;
                let units = c + (c - 1.0 + trailing) * gap_ratio + 2.0 * MARGIN;
                (width_px / units).floor() as u32
            }
        };
        if panel < MIN_PANEL {
            let (name, value) = match self.size {
                PanelSize::Pixels(px) => ("size", px.to_string()),
                PanelSize::WidthCm(cm) => ("width-cm", cm.to_string()),
            };
            return Err(Error::invalid(
                name,
                value,
                format!("each panel would be {panel} px; at least {MIN_PANEL} px are needed"),
            ));
        }
        let p = panel as f32;
        let gap = (p * gap_ratio).round() as u32;
        let row_gap = (p * GAP).round() as u32;
        let margin = (p * MARGIN).round().max(2.0) as u32;
        let caption = if captions {
            (self.caption_px() * CAPTION_LEADING).ceil() as u32
        } else {
            0
        };
        let width = 2 * margin + columns * panel + (columns - 1 + trailing as u32) * gap;
        let height = 2 * margin + rows * (panel + caption) + (rows - 1) * row_gap;
        Ok(Grid {
            count,
            columns,
            rows,
            panel,
            panel_height: panel,
            gap,
            row_gap,
            margin,
            caption,
            title: 0,
            width,
            height,
        })
    }
}

impl Grid {
    /// This grid with panels `height` pixels tall (at most the side): the sheet shrinks with
    /// them; widths, gaps, margins and captions stay.
    pub fn with_panel_height(self, height: u32) -> Grid {
        let panel_height = height.clamp(1, self.panel);
        let rows = self.rows;
        Grid {
            panel_height,
            height: 2 * self.margin
                + self.title
                + rows * (panel_height + self.caption)
                + (rows - 1) * self.row_gap,
            ..self
        }
    }

    /// This grid with a title strip `height` pixels tall over the panels.
    pub fn with_title(self, height: u32) -> Grid {
        Grid {
            title: height,
            height: self.height - self.title + height,
            ..self
        }
    }

    /// Centre of the title strip.
    pub fn title_centre(&self) -> (f32, f32) {
        (
            0.5 * self.width as f32,
            self.margin as f32 + 0.5 * self.title as f32,
        )
    }

    /// Top-left corner of panel `k` (row-major).
    pub fn panel_origin(&self, k: u32) -> (u32, u32) {
        let (col, row) = (k % self.columns, k / self.columns);
        let x = self.margin + col * (self.panel + self.gap);
        let y = self.margin + self.title + row * (self.panel_height + self.caption + self.row_gap);
        (x, y)
    }

    /// Centre of the caption strip under panel `k`.
    pub fn caption_centre(&self, k: u32) -> (f32, f32) {
        let (x, y) = self.panel_origin(k);
        let half = 0.5 * self.panel as f32;
        (
            x as f32 + half,
            (y + self.panel_height) as f32 + 0.5 * self.caption as f32,
        )
    }

    /// Centre of the gap to the right of panel `k`, level with the panel's middle.
    pub fn gap_centre(&self, k: u32) -> (f32, f32) {
        let (x, y) = self.panel_origin(k);
        let half = 0.5 * self.panel_height as f32;
        (
            (x + self.panel) as f32 + 0.5 * self.gap as f32,
            y as f32 + half,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_layout_adds_up() {
        let layout = Layout {
            size: PanelSize::Pixels(100),
            columns: Some(2),
            ..Layout::default()
        };
        let g = layout.grid(3, GAP, true).unwrap();
        assert_eq!((g.columns, g.rows, g.gap, g.margin), (2, 2, 6, 4));
        assert_eq!(g.width, 2 * 4 + 2 * 100 + 6);
        assert_eq!(g.panel_origin(1), (4 + 106, 4));
        assert_eq!(g.panel_origin(2), (4, 4 + 100 + g.caption + 6));
        // 9 pt at 300 dpi is 37.5 px; the strip is 1.6 times that.
        assert_eq!(g.caption, 60);
    }

    #[test]
    fn physical_width_fits_the_sheet() {
        for (cm, dpi, n) in [(16.0, 300.0, 3), (8.5, 150.0, 4), (30.0, 96.0, 11)] {
            let layout = Layout {
                size: PanelSize::WidthCm(cm),
                dpi,
                ..Layout::default()
            };
            let g = layout.grid(n, SIGN_GAP, true).unwrap();
            let target = cm / 2.54 * dpi;
            // Whole-pixel rounding of the panel, gaps and margins loses at most a few pixels each.
            let slack = (n + 2) as f32 * 1.0 + n as f32;
            assert!(g.width as f32 <= target + 2.0, "{g:?} vs {target}");
            assert!(g.width as f32 >= target - slack, "{g:?} vs {target}");
        }
    }

    #[test]
    fn too_small_panels_are_refused_by_flag() {
        let layout = Layout {
            size: PanelSize::WidthCm(0.5),
            dpi: 72.0,
            ..Layout::default()
        };
        let err = layout.grid(4, GAP, true).unwrap_err().to_string();
        assert!(err.contains("--width-cm"), "{err}");
    }
}
