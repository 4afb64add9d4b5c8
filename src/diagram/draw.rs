//! Drawing primitives shared by the diagrams: arrows with heads, true arcs, text, and labels
//! placed clear of everything already drawn.

use glam::Vec2;
use tiny_skia::Rect;

use super::{ArrowRecord, Drawing, LabelRecord, Rgba, Shape, Stroke};
use crate::text::{self, Anchor, measure};

/// Dark grey for surfaces, arcs and captions.
pub const INK: Rgba = [40, 40, 40, 255];
/// Mid grey for secondary text and hatching.
pub const GREY: Rgba = [110, 110, 110, 255];
/// The Okabe–Ito palette (distinguishable with the common colour-vision deficiencies).
pub const BLUE: Rgba = [0, 114, 178, 255];
/// Okabe–Ito vermillion.
pub const VERMILLION: Rgba = [213, 94, 0, 255];
/// Okabe–Ito bluish green.
pub const GREEN: Rgba = [0, 158, 115, 255];
/// Okabe–Ito reddish purple, darkened a little to read as thin lines on white.
pub const PURPLE: Rgba = [170, 80, 140, 255];
/// Okabe–Ito yellow, for light sources.
pub const YELLOW: Rgba = [240, 228, 66, 255];

/// A square panel of a drawing: panel units (0..1 across the panel's height) to pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Panel {
    /// Left edge in pixels.
    pub x0: f32,
    /// Panel height in pixels (the unit of the panel's coordinates).
    pub size: f32,
    /// Panel width in pixels.
    pub width: f32,
}

impl Panel {
    /// The `index`-th square panel of a row of panels `size` pixels wide.
    pub fn nth_square(index: usize, size: f32) -> Self {
        Panel {
            x0: index as f32 * size,
            size,
            width: size,
        }
    }

    /// The pixel at panel coordinates (u, v): u across, v down, both in units of the height.
    pub fn at(&self, u: f32, v: f32) -> Vec2 {
        Vec2::new(self.x0 + u * self.size, v * self.size)
    }

    /// A length in panel units, in pixels.
    pub fn len(&self, units: f32) -> f32 {
        units * self.size
    }

    /// The panel's rectangle.
    pub fn rect(&self) -> Rect {
        Rect::from_xywh(self.x0, 0.0, self.width, self.size).expect("panel has a positive size")
    }
}

/// Draws into one panel of a drawing, remembering what labels must keep clear of.
pub struct Canvas<'a> {
    /// The drawing being built.
    pub drawing: &'a mut Drawing,
    /// The panel drawn into.
    pub panel: Panel,
    /// What labels keep clear of.
    clear: Clearance,
}

/// What a label must keep clear of: the area it must stay inside, segments (with their
/// half-widths) and boxes (other labels, icons, legends). Shared by the diagrams and the
/// trade-off chart.
#[derive(Clone, Debug)]
pub struct Clearance {
    /// Labels stay inside this.
    pub bounds: Rect,
    /// Segments to keep clear of, with their half-widths.
    pub segments: Vec<(Vec2, Vec2, f32)>,
    /// Boxes to keep clear of.
    pub boxes: Vec<Rect>,
}

impl Clearance {
    /// Nothing to avoid yet, inside `bounds`.
    pub fn new(bounds: Rect) -> Self {
        Clearance {
            bounds,
            segments: Vec::new(),
            boxes: Vec::new(),
        }
    }

    /// The first box of half-extent `half` near `near`, ideally in direction `towards` from it
    /// (out along `towards`, then turning either way in 15° steps, then further out), that keeps
    /// `gap` pixels clear of every segment and box and stays inside the bounds; `None` if there
    /// is none.
    pub fn spot(&self, near: Vec2, towards: Vec2, half: Vec2, gap: f32) -> Option<Rect> {
        let towards = towards.normalize_or(Vec2::NEG_Y);
        let turns = (1..12).flat_map(|k| [k, -k]);
        for ring in 0..10 {
            for turn in std::iter::once(0).chain(turns.clone()).chain([12]) {
                let dir = Vec2::from_angle(turn as f32 * 15f32.to_radians()).rotate(towards);
                // Distance from `near` to the box's edge along `dir`, plus the gap.
                let reach =
                    (half.x * dir.x.abs() + half.y * dir.y.abs()) + gap * (1.5 + ring as f32);
                let centre = near + dir * reach;
                let rect = Rect::from_xywh(
                    centre.x - half.x,
                    centre.y - half.y,
                    2.0 * half.x,
                    2.0 * half.y,
                );
                if let Some(rect) = rect.filter(|r| self.is_clear(r, gap)) {
                    return Some(rect);
                }
            }
        }
        None
    }

    /// Places `text` at `size` px near `near`: its ink box at [`Clearance::spot`], or, if nowhere
    /// is clear, at the first position tried; records the outline's bounds as a box to keep clear
    /// of and returns the line and its outline. (Tests check the result where it matters.)
    pub fn place_label(
        &mut self,
        text: &str,
        size: f32,
        near: Vec2,
        towards: Vec2,
        gap: f32,
    ) -> (text::Line, tiny_skia::Path) {
        let ink = measure(text, size).ink.expect("label is not blank");
        let half = Vec2::new(0.5 * ink.width(), 0.5 * ink.height());
        let towards = towards.normalize_or(Vec2::NEG_Y);
        let rect = self.spot(near, towards, half, gap).unwrap_or_else(|| {
            let c = near + towards * (half.length() + gap);
            Rect::from_xywh(c.x - half.x, c.y - half.y, 2.0 * half.x, 2.0 * half.y).unwrap()
        });
        // Place the outline so its ink fills `rect`: the pen origin is offset by the ink box.
        let (x, y) = (rect.left() - ink.left(), rect.top() - ink.top());
        let line = text::line(text, size, x, y, Anchor::BaselineLeft);
        let outline = line.outline().expect("label is not blank");
        self.boxes.push(outline.bounds());
        (line, outline)
    }

    /// Whether `rect`, grown by `gap` (plus a pixel for the baseline's rounding), is inside the
    /// bounds and touches no segment or box.
    fn is_clear(&self, rect: &Rect, gap: f32) -> bool {
        let grown = grow(rect, gap + 1.0);
        let b = self.bounds;
        let inside = grown.left() >= b.left()
            && grown.right() <= b.right()
            && grown.top() >= b.top()
            && grown.bottom() <= b.bottom();
        inside
            && self.boxes.iter().all(|r| !overlaps(&grown, r))
            && self
                .segments
                .iter()
                .all(|&(a, b, w)| segment_rect_distance(a, b, &grown) > w)
    }
}

impl<'a> Canvas<'a> {
    /// A canvas on `panel` of `drawing`.
    pub fn new(drawing: &'a mut Drawing, panel: Panel) -> Self {
        Canvas {
            drawing,
            panel,
            clear: Clearance::new(panel.rect()),
        }
    }

    /// A solid stroked polyline that labels keep clear of.
    pub fn line(&mut self, points: &[Vec2], colour: Rgba, width: f32) {
        for pair in points.windows(2) {
            self.clear.segments.push((pair[0], pair[1], 0.5 * width));
        }
        let stroke = Stroke {
            colour,
            width,
            dash: None,
        };
        let points = points.to_vec();
        let shape = Shape::Polyline {
            points,
            closed: false,
        };
        self.drawing.push(shape, None, Some(stroke));
    }

    /// Marks a box labels must keep clear of (an icon, a legend).
    pub fn keep_clear(&mut self, rect: Rect) {
        self.clear.boxes.push(rect);
    }

    /// An arrow from `tail` to `tip` with a filled triangular head whose apex is exactly `tip`.
    /// The shaft stops inside the head, so the head alone makes the point.
    pub fn arrow(&mut self, name: &str, tail: Vec2, tip: Vec2, colour: Rgba, width: f32) {
        let dash = None;
        self.arrow_styled(name, tail, tip, colour, width, dash);
    }

    /// [`Canvas::arrow`] with an optional dashed shaft.
    pub fn arrow_styled(
        &mut self,
        name: &str,
        tail: Vec2,
        tip: Vec2,
        colour: Rgba,
        width: f32,
        dash: Option<[f32; 2]>,
    ) {
        let length = tail.distance(tip);
        let dir = (tip - tail).normalize_or_zero();
        let head_len = (4.0 * width + 4.0).min(0.45 * length);
        let half = 0.5 * head_len;
        let base = tip - dir * head_len;
        let side = dir.perp() * half;
        let shaft_end = tip - dir * (0.6 * head_len);
        let stroke = Stroke {
            colour,
            width,
            dash,
        };
        let shaft = Shape::Polyline {
            points: vec![tail, shaft_end],
            closed: false,
        };
        self.drawing.push(shaft, None, Some(stroke));
        let head = Shape::Polyline {
            points: vec![tip, base + side, base - side],
            closed: true,
        };
        self.drawing.push(head, Some(colour), None);
        let half_width = half.max(0.5 * width);
        self.clear.segments.push((tail, tip, half_width));
        self.drawing.arrows.push(ArrowRecord {
            name: name.into(),
            tail,
            tip,
            half_width,
            colour,
        });
    }

    /// A circular arc around `centre` from the direction `from` to the direction `to` (the
    /// shorter way round), as a true arc.
    pub fn arc(&mut self, centre: Vec2, radius: f32, from: Vec2, to: Vec2, stroke: Stroke) {
        let start = from.y.atan2(from.x);
        let sweep = from.perp_dot(to).atan2(from.dot(to));
        let end = start + sweep;
        let steps = 16;
        let point = |k: usize| {
            let a = start + sweep * k as f32 / steps as f32;
            centre + radius * Vec2::new(a.cos(), a.sin())
        };
        for k in 0..steps {
            self.clear
                .segments
                .push((point(k), point(k + 1), 0.5 * stroke.width));
        }
        let arc = Shape::Arc {
            centre,
            radius,
            start,
            end,
        };
        self.drawing.push(arc, None, Some(stroke));
    }

    /// Text with its layout box's `anchor` at `at`, not avoiding anything (captions, legends).
    /// Returns the outline's bounds.
    pub fn text(&mut self, text: &str, size: f32, at: Vec2, anchor: Anchor, colour: Rgba) -> Rect {
        let line = text::line(text, size, at.x, at.y, anchor);
        let outline = line.outline().expect("text is not blank");
        let bounds = outline.bounds();
        let shape = Shape::Text { line, outline };
        self.drawing.push(shape, Some(colour), None);
        self.clear.boxes.push(bounds);
        bounds
    }

    /// A centred caption line at height `v` (panel units), shrunk to fit the panel's width.
    pub fn caption(&mut self, text: &str, size: f32, v: f32, colour: Rgba) -> Rect {
        let room = 0.94 * self.panel.width;
        let size = size.min(size * room / measure(text, size).width.max(1.0));
        let centre = Vec2::new(self.panel.x0 + 0.5 * self.panel.width, self.panel.len(v));
        self.text(text, size, centre, Anchor::Centre, colour)
    }

    /// A label near `near`, ideally in direction `towards` from it, at the first position (out
    /// along `towards`, then turning either way in 15° steps, then further out) where its box
    /// keeps 0.18·size pixels clear of every arrow, line and label so far and stays in the panel
    /// ([`Clearance::place_label`]).
    pub fn label(&mut self, text: &str, size: f32, near: Vec2, towards: Vec2, colour: Rgba) {
        let (line, outline) = self
            .clear
            .place_label(text, size, near, towards, 0.18 * size);
        let bounds = outline.bounds();
        self.drawing.labels.push(LabelRecord {
            text: text.into(),
            bounds,
        });
        let shape = Shape::Text { line, outline };
        self.drawing.push(shape, Some(colour), None);
    }
}

/// `rect` grown by `by` on every side.
pub fn grow(rect: &Rect, by: f32) -> Rect {
    Rect::from_ltrb(
        rect.left() - by,
        rect.top() - by,
        rect.right() + by,
        rect.bottom() + by,
    )
    .expect("growing keeps a rectangle valid")
}

/// Whether two rectangles share interior.
pub fn overlaps(a: &Rect, b: &Rect) -> bool {
    a.left() < b.right() && b.left() < a.right() && a.top() < b.bottom() && b.top() < a.bottom()
}

/// The distance from segment ab to the rectangle (0 if they touch or cross).
pub fn segment_rect_distance(a: Vec2, b: Vec2, rect: &Rect) -> f32 {
    let (lo, hi) = (
        Vec2::new(rect.left(), rect.top()),
        Vec2::new(rect.right(), rect.bottom()),
    );
    // Clip the segment to the rectangle (Liang–Barsky): any part inside means distance 0.
    let d = b - a;
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    let mut inside = true;
    for (p, q) in [
        (-d.x, a.x - lo.x),
        (d.x, hi.x - a.x),
        (-d.y, a.y - lo.y),
        (d.y, hi.y - a.y),
    ] {
        if p == 0.0 {
            inside &= q >= 0.0;
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    if inside && t0 <= t1 {
        return 0.0;
    }
    let to_rect = |p: Vec2| (p.clamp(lo, hi) - p).length();
    let to_segment = |p: Vec2| {
        let t = ((p - a).dot(d) / d.length_squared().max(f32::MIN_POSITIVE)).clamp(0.0, 1.0);
        (a + t * d - p).length()
    };
    let corners = [lo, hi, Vec2::new(lo.x, hi.y), Vec2::new(hi.x, lo.y)];
    let from_ends = to_rect(a).min(to_rect(b));
    corners
        .into_iter()
        .map(to_segment)
        .fold(from_ends, f32::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_rect_distance_cases() {
        let r = Rect::from_ltrb(0.0, 0.0, 10.0, 10.0).unwrap();
        let d = |a: (f32, f32), b: (f32, f32)| segment_rect_distance(a.into(), b.into(), &r);
        assert_eq!(d((-5.0, 5.0), (15.0, 5.0)), 0.0); // crosses
        assert_eq!(d((2.0, 2.0), (3.0, 3.0)), 0.0); // inside
        assert!((d((12.0, -5.0), (12.0, 15.0)) - 2.0).abs() < 1e-6); // beside
        assert!((d((13.0, 14.0), (20.0, 20.0)) - 5.0).abs() < 1e-5); // off the corner
        // A diagonal passing the corner (10, 0) at distance √2/2·2.
        assert!((d((10.0, -2.0), (12.0, 0.0)) - 2f32.sqrt()).abs() < 1e-5);
    }
}
