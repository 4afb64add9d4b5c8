//! Vector diagrams of the lighting geometry: the lecture's θ pictures, drawn from the same maths
//! the renderer shades with.
//!
//! Each kind ([`diffuse`], [`specular`], [`normals`], [`lights`]) builds a [`Drawing`]: a list of
//! shapes in pixel coordinates (polylines, true circular arcs, circles, glyph outlines, images).
//! One drawing is written two ways from the same list, so the PNG and the SVG cannot disagree:
//! [`Drawing::to_pixmap`] fills and strokes it with tiny-skia, [`crate::svg::drawing`] writes it
//! as SVG elements.
//!
//! The vectors and printed numbers come from `crate::shading::phong` (`diffuse_factor`,
//! `reflect`, `specular_factor`) and the normals from `crate::normals`, so a diagram shows the
//! numbers the renderer uses. A drawing also records where it put each arrow and label
//! ([`ArrowRecord`], [`LabelRecord`]) so tests can check the pixels against the maths and that
//! no label covers an arrow.
//!
//! Sizes scale with the panel (`--size`), so a diagram looks the same at every resolution; the
//! dpi only sets the physical size (the PNG's pHYs, the SVG's width and height in inches).

pub mod diffuse;
pub mod draw;
pub mod lights;
pub mod normals;
pub mod render;
pub mod specular;

use glam::Vec2;
use tiny_skia::{Path, Pixmap, Rect};

use crate::Error;
use crate::scene::Background;

/// A straight-alpha sRGB colour, 8 bits per channel.
pub type Rgba = [u8; 4];

/// The geometry of one shape, in pixels (x right, y down).
#[derive(Clone, Debug)]
pub enum Shape {
    /// Straight segments through `points`, closed back to the first if `closed`.
    Polyline {
        /// The corners.
        points: Vec<Vec2>,
        /// Whether the last point joins the first.
        closed: bool,
    },
    /// A circular arc from angle `start` to `end` (radians, measured from +x towards +y, i.e.
    /// clockwise on screen); the sign of `end − start` is the direction.
    Arc {
        /// The circle's centre.
        centre: Vec2,
        /// The circle's radius.
        radius: f32,
        /// Angle of the first point.
        start: f32,
        /// Angle of the last point.
        end: f32,
    },
    /// A whole circle.
    Circle {
        /// The centre.
        centre: Vec2,
        /// The radius.
        radius: f32,
    },
    /// A line of text: its glyph outlines (what the PNG fills and the SVG writes, with the
    /// string as `aria-label`) and the line itself (what the PDF writes as text in the embedded
    /// font, at the same places).
    Text {
        /// The string, size and pen position.
        line: crate::text::Line,
        /// The outlines, in pixels.
        outline: Path,
    },
    /// Any path (an overlay's arrow or wireframe); a stroke has round caps and joins, the
    /// overlays' pen.
    Path(Path),
    /// `items` drawn only inside `clip` (non-zero winding): a flat-shaded panel's triangles
    /// inside its silhouette, a panel's overlays inside its frame.
    Clip {
        /// The clipping outline.
        clip: Path,
        /// What is drawn inside it, back to front.
        items: Vec<Item>,
    },
    /// A raster image placed with its top-left corner at `origin`, one image pixel per pixel.
    Image {
        /// The image (premultiplied, as tiny-skia stores it).
        pixmap: Pixmap,
        /// Where its top-left corner goes.
        origin: Vec2,
    },
}

/// How a shape's outline is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    /// Line colour.
    pub colour: Rgba,
    /// Line width in pixels.
    pub width: f32,
    /// Dash and gap lengths in pixels, or `None` for a solid line.
    pub dash: Option<[f32; 2]>,
}

/// A shape with its fill and stroke.
#[derive(Clone, Debug)]
pub struct Item {
    /// The geometry.
    pub shape: Shape,
    /// Fill colour (non-zero winding), if filled.
    pub fill: Option<Rgba>,
    /// Outline, if stroked.
    pub stroke: Option<Stroke>,
}

/// Where an arrow was drawn: its tail, its tip (the apex of the head) and its extent.
#[derive(Clone, Debug, PartialEq)]
pub struct ArrowRecord {
    /// What the arrow shows (`"N"`, `"L"`, `"face normal"`, …).
    pub name: String,
    /// Start of the shaft.
    pub tail: Vec2,
    /// The point of the head.
    pub tip: Vec2,
    /// Half the widest part of the arrow (the head's half-width), in pixels.
    pub half_width: f32,
    /// The arrow's colour.
    pub colour: Rgba,
}

/// Where a label was drawn: its text and the tight bounds of its glyph outlines.
#[derive(Clone, Debug, PartialEq)]
pub struct LabelRecord {
    /// The label's text.
    pub text: String,
    /// Bounds of the drawn outlines.
    pub bounds: Rect,
}

/// A diagram: its size, background, shapes in drawing order, and the record of its arrows and
/// labels.
#[derive(Clone, Debug)]
pub struct Drawing {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// What is behind everything.
    pub background: Background,
    /// Resolution, for the PNG's pHYs and the SVG's physical size.
    pub dpi: f32,
    /// The shapes, back to front.
    pub items: Vec<Item>,
    /// Every arrow drawn, in drawing order.
    pub arrows: Vec<ArrowRecord>,
    /// Every label placed clear of the arrows (captions and legends are not included).
    pub labels: Vec<LabelRecord>,
}

/// The settings every diagram shares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Edge of one square panel in pixels.
    pub size: u32,
    /// What is behind the diagram.
    pub background: Background,
    /// Resolution recorded in the output.
    pub dpi: f32,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            size: 400,
            background: Background::default(),
            dpi: 300.0,
        }
    }
}

/// The smallest and largest panel edge, in pixels: below 96 the labels are unreadable, above
/// 4096 a row of panels is larger than any slide needs.
pub const PANEL_SIZES: std::ops::RangeInclusive<u32> = 96..=4096;
/// The most panels one diagram may have side by side.
pub const MAX_PANELS: usize = 8;

impl Options {
    /// Checks the shared settings.
    pub fn validate(&self) -> Result<(), Error> {
        if !PANEL_SIZES.contains(&self.size) {
            let allowed = format!(
                "a panel edge from {} to {} pixels",
                PANEL_SIZES.start(),
                PANEL_SIZES.end()
            );
            return Err(Error::invalid("size", self.size, allowed));
        }
        crate::scene::validate_dpi(self.dpi)?;
        if let Background::Colour(c) = self.background
            && !c.is_finite()
        {
            return Err(Error::invalid("background", c, "r,g,b each in [0, 1]"));
        }
        Ok(())
    }
}

/// Checks a list of per-panel values (angles, shininesses): 1 to [`MAX_PANELS`] entries, each
/// finite and within `range`.
pub fn validate_values(
    name: &'static str,
    values: &[f32],
    range: std::ops::RangeInclusive<f32>,
) -> Result<(), Error> {
    let list = || {
        let v: Vec<String> = values.iter().map(f32::to_string).collect();
        v.join(",")
    };
    if values.is_empty() || values.len() > MAX_PANELS {
        let allowed = format!("1 to {MAX_PANELS} comma-separated values");
        return Err(Error::invalid(name, list(), allowed));
    }
    match values
        .iter()
        .find(|v| !(v.is_finite() && range.contains(v)))
    {
        Some(v) => {
            let allowed = format!("each from {} to {}", range.start(), range.end());
            Err(Error::invalid(name, v, allowed))
        }
        None => Ok(()),
    }
}

impl Drawing {
    /// An empty drawing of `panels` square panels side by side (`width_factor` stretches each).
    pub fn new(options: &Options, panels: usize, width_factor: f32) -> Self {
        let width = (options.size as f32 * width_factor).round() as u32 * panels as u32;
        Drawing {
            width,
            height: options.size,
            background: options.background,
            dpi: options.dpi,
            items: Vec::new(),
            arrows: Vec::new(),
            labels: Vec::new(),
        }
    }

    /// Appends one shape.
    pub fn push(&mut self, shape: Shape, fill: Option<Rgba>, stroke: Option<Stroke>) {
        self.items.push(Item {
            shape,
            fill,
            stroke,
        });
    }

    /// Renders the drawing with tiny-skia (anti-aliased) over its background.
    pub fn to_pixmap(&self) -> Result<Pixmap, Error> {
        let mut pixmap = crate::raster::try_pixmap(self.width, self.height, "diagram")?;
        if let Some([r, g, b]) = self.background.rgb8() {
            pixmap.fill(tiny_skia::Color::from_rgba8(r, g, b, 255));
        }
        for item in &self.items {
            render::render_item(&mut pixmap, item)?;
        }
        Ok(pixmap)
    }
}

/// Formats a factor as the lecture prints it: two decimals, with −0.00 shown as 0.00.
pub fn format_factor(value: f32) -> String {
    let text = format!("{value:.2}");
    if text == "-0.00" {
        "0.00".into()
    } else {
        text.replace('-', "−")
    }
}

/// Formats an angle in degrees: whole degrees when it is one, else one decimal.
pub fn format_degrees(degrees: f32) -> String {
    let rounded = (degrees * 10.0).round() / 10.0;
    if rounded.fract() == 0.0 {
        format!("{rounded:.0}°")
    } else {
        format!("{rounded:.1}°")
    }
}
