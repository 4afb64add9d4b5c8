//! The trade-off chart: error against time per frame, log–log, one line per mode, each point
//! labelled with its mesh's vertex count.

use tiny_skia::{Color, PathBuilder, Pixmap, Rect};

use super::Measurement;
use crate::Error;
use crate::ShadingMode;
use glam::Vec2;

use crate::diagram::draw::{Clearance, grow};
use crate::diagram::{Drawing, Item, Rgba, Shape, Stroke as DiagramStroke};
use crate::scene::Background;
use crate::text::{self, Anchor};

/// Chart size in pixels: a 16:10 slide panel.
pub const WIDTH: u32 = 1000;
/// Chart height in pixels.
pub const HEIGHT: u32 = 625;
/// The chart's resolution (PNG pHYs, SVG and PDF page size): 1000 px is 17.6 cm wide.
pub const DPI: f32 = 144.0;

const LEFT: f32 = 120.0;
const RIGHT: f32 = 40.0;
const TOP: f32 = 70.0;
const BOTTOM: f32 = 95.0;
const TICK_TEXT: f32 = 22.0;
const LABEL_TEXT: f32 = 24.0;
/// The vertex-count labels beside the points.
const POINT_TEXT: f32 = 19.0;

/// A mode's colour (Okabe–Ito, safe for colour-blind readers) and marker.
fn style(mode: ShadingMode) -> (Color, Marker) {
    match mode {
        ShadingMode::Flat => (Color::from_rgba8(0, 114, 178, 255), Marker::Square),
        ShadingMode::Gouraud => (Color::from_rgba8(213, 94, 0, 255), Marker::Triangle),
        _ => (Color::from_rgba8(0, 158, 115, 255), Marker::Circle),
    }
}

#[derive(Clone, Copy)]
enum Marker {
    Square,
    Triangle,
    Circle,
}

/// A log₁₀ axis from `lo` to `hi` (data units) onto pixels `from`..`to`.
#[derive(Clone, Copy)]
struct LogAxis {
    lo: f64,
    hi: f64,
    from: f32,
    to: f32,
}

impl LogAxis {
    /// An axis spanning the values with some room, widened to whole 1-2-5 steps.
    fn fit(values: impl Iterator<Item = f64>, from: f32, to: f32) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, 0f64);
        for v in values.filter(|v| *v > 0.0 && v.is_finite()) {
            (lo, hi) = (lo.min(v), hi.max(v));
        }
        if !lo.is_finite() {
            (lo, hi) = (0.1, 10.0);
        }
        let step_below = |v: f64| {
            ticks(v / 10.0, v)
                .into_iter()
                .rev()
                .find(|t| *t <= v)
                .unwrap_or(v)
        };
        let step_above = |v: f64| {
            ticks(v, v * 10.0)
                .into_iter()
                .find(|t| *t >= v)
                .unwrap_or(v)
        };
        LogAxis {
            lo: step_below(lo / 1.15),
            hi: step_above(hi * 1.15),
            from,
            to,
        }
    }
    fn at(&self, v: f64) -> f32 {
        let t = (v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln());
        self.from + (self.to - self.from) * t as f32
    }
}

/// The 1-2-5 values from `lo` to `hi`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut decade = 10f64.powi(lo.log10().floor() as i32 - 1);
    while decade <= hi * 10.0 {
        for m in [1.0, 2.0, 5.0] {
            let v = m * decade;
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                out.push(v);
            }
        }
        decade *= 10.0;
    }
    out
}

fn tick_label(v: f64) -> String {
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        format!("{v}").trim_end_matches('0').to_string()
    }
}

/// The chart being drawn: shapes in drawing order, as the diagrams build theirs.
struct Chart(Vec<Item>);

fn rgba(colour: Color) -> Rgba {
    let c = colour.to_color_u8();
    [c.red(), c.green(), c.blue(), c.alpha()]
}

impl Chart {
    fn line(&mut self, points: &[(f32, f32)], colour: Color, width: f32) {
        let mut builder = PathBuilder::new();
        for (k, &(x, y)) in points.iter().enumerate() {
            if k == 0 {
                builder.move_to(x, y)
            } else {
                builder.line_to(x, y)
            }
        }
        if let Some(path) = builder.finish() {
            self.0.push(Item {
                shape: Shape::Path(path),
                fill: None,
                stroke: Some(DiagramStroke {
                    colour: rgba(colour),
                    width,
                    dash: None,
                }),
            });
        }
    }

    fn marker(&mut self, (x, y): (f32, f32), kind: Marker, colour: Color) {
        let r = 8.0;
        let mut b = PathBuilder::new();
        match kind {
            Marker::Square => b.push_rect(
                Rect::from_xywh(x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r)
                    .expect("a positive square"),
            ),
            Marker::Circle => b.push_circle(x, y, r),
            Marker::Triangle => {
                b.move_to(x, y - 1.15 * r);
                b.line_to(x + r, y + 0.65 * r);
                b.line_to(x - r, y + 0.65 * r);
                b.close();
            }
        }
        if let Some(path) = b.finish() {
            self.0.push(Item {
                shape: Shape::Path(path),
                fill: Some(rgba(colour)),
                stroke: Some(DiagramStroke {
                    colour: [255, 255, 255, 255],
                    width: 1.5,
                    dash: None,
                }),
            });
        }
    }

    fn text(&mut self, line: text::Line, colour: Color) {
        if let Some(outline) = line.outline() {
            self.0.push(Item {
                shape: Shape::Text { line, outline },
                fill: Some(rgba(colour)),
                stroke: None,
            });
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn label(&mut self, text: &str, size: f32, x: f32, y: f32, anchor: Anchor, colour: Color) {
        self.text(text::line(text, size, x, y, anchor), colour);
    }
}

/// Draws the chart of `rows` (8-bit RMSE over the interior against the median total time) as a
/// PNG's pixels.
pub fn draw(rows: &[Measurement], title: &str) -> Result<Pixmap, Error> {
    drawing(rows, title).to_pixmap()
}

/// The chart of `rows` as shapes (lines, markers, text): what the PNG, SVG and PDF writers take.
pub fn drawing(rows: &[Measurement], title: &str) -> Drawing {
    let mut chart = Chart(Vec::new());
    let (w, h) = (WIDTH as f32, HEIGHT as f32);
    let x_axis = LogAxis::fit(rows.iter().map(|r| r.times.total), LEFT, w - RIGHT);
    let y_axis = LogAxis::fit(rows.iter().map(|r| r.rmse), h - BOTTOM, TOP);
    let (ink, grid) = (
        Color::from_rgba8(40, 40, 40, 255),
        Color::from_rgba8(225, 225, 225, 255),
    );
    for v in ticks(x_axis.lo, x_axis.hi) {
        let x = x_axis.at(v);
        chart.line(&[(x, TOP), (x, h - BOTTOM)], grid, 1.0);
        chart.line(&[(x, h - BOTTOM), (x, h - BOTTOM + 7.0)], ink, 1.5);
        let y = h - BOTTOM + 10.0;
        chart.label(&tick_label(v), TICK_TEXT, x, y, Anchor::TopCentre, ink);
    }
    for v in ticks(y_axis.lo, y_axis.hi) {
        let y = y_axis.at(v);
        chart.line(&[(LEFT, y), (w - RIGHT, y)], grid, 1.0);
        chart.line(&[(LEFT - 7.0, y), (LEFT, y)], ink, 1.5);
        let x = LEFT - 12.0;
        chart.label(&tick_label(v), TICK_TEXT, x, y, Anchor::CentreRight, ink);
    }
    chart.line(
        &[(LEFT, TOP), (LEFT, h - BOTTOM), (w - RIGHT, h - BOTTOM)],
        ink,
        1.5,
    );
    let x_label = "time per frame, ms (median: mesh + normals + shading + PNG)";
    let centre = (LEFT + w - RIGHT) / 2.0;
    chart.label(
        x_label,
        LABEL_TEXT,
        centre,
        h - 22.0,
        Anchor::BaselineCentre,
        ink,
    );
    // The y axis's label, turned a quarter left, its top 14 px from the left edge.
    let y_label = "RMSE vs analytic, 8-bit levels";
    let upright = text::line(y_label, LABEL_TEXT, 0.0, 0.0, Anchor::TopCentre);
    let (px, py) = upright.pen;
    let mid = (TOP + h - BOTTOM) / 2.0;
    chart.text(
        text::Line {
            pen: (14.0 + py, mid - px),
            rotation: -90.0,
            ..upright
        },
        ink,
    );
    chart.label(title, 28.0, w / 2.0, 18.0, Anchor::TopCentre, ink);

    // Legend bottom left, below the flat line, where no point falls.
    let (lx, ly) = (LEFT + 24.0, h - BOTTOM - 150.0);
    let legend =
        Rect::from_xywh(lx - 12.0, ly - 8.0, 250.0, 34.0 * 4.0 + 4.0).expect("a positive box");
    chart.0.push(Item {
        shape: Shape::Path(PathBuilder::from_rect(legend)),
        fill: Some([255, 255, 255, 255]),
        stroke: None,
    });
    // Lines and markers first, then the labels, each placed clear of every line, marker, the
    // legend and the labels before it.
    let mut clear = Clearance::new(
        Rect::from_ltrb(LEFT, TOP, w - RIGHT, h - BOTTOM).expect("a positive plot area"),
    );
    clear.boxes.push(legend);
    let mut labels = Vec::new();
    for (index, mode) in super::MODES.iter().enumerate() {
        let (colour, kind) = style(*mode);
        let points: Vec<(&Measurement, Vec2)> = rows
            .iter()
            .filter(|r| r.mode == *mode && r.rmse > 0.0)
            .map(|r| {
                let p = Vec2::new(x_axis.at(r.times.total), y_axis.at(r.rmse));
                (r, p)
            })
            .collect();
        let xy: Vec<(f32, f32)> = points.iter().map(|(_, p)| (p.x, p.y)).collect();
        chart.line(&xy, colour, 3.0);
        for pair in points.windows(2) {
            clear.segments.push((pair[0].1, pair[1].1, 1.5));
        }
        for (r, p) in &points {
            chart.marker((p.x, p.y), kind, colour);
            clear.boxes.push(grow(
                &Rect::from_xywh(p.x - 8.0, p.y - 8.0, 16.0, 16.0).expect("a marker box"),
                1.0,
            ));
            // Preferred side: flat above right; each smooth mode away from the other smooth
            // mode's point of the same mesh (their lines run close together).
            let twin = rows.iter().find(|o| {
                o.requested == r.requested && o.mode != r.mode && o.mode != ShadingMode::Flat
            });
            let right = twin.is_none_or(|o| r.times.total >= o.times.total);
            let towards = match (mode, right) {
                (ShadingMode::Flat, _) => Vec2::new(1.0, -0.6),
                (ShadingMode::Phong, true) => Vec2::new(1.0, 0.3),
                (ShadingMode::Phong, false) => Vec2::new(-1.0, 0.3),
                (_, true) => Vec2::new(1.0, -0.3),
                (_, false) => Vec2::new(-1.0, -0.3),
            };
            labels.push((r.vertices.to_string(), *p, towards, colour));
        }
        // Legend, bottom left, one row per mode.
        let y = ly + 12.0 + 34.0 * index as f32;
        chart.line(&[(lx, y), (lx + 44.0, y)], colour, 3.0);
        chart.marker((lx + 22.0, y), kind, colour);
        chart.label(
            mode.name(),
            LABEL_TEXT,
            lx + 56.0,
            y,
            Anchor::CentreLeft,
            ink,
        );
    }
    for (label, p, towards, colour) in labels {
        let (line, _) = clear.place_label(&label, POINT_TEXT, p, towards, 3.0);
        chart.text(line, colour);
    }
    let note = "labels: mesh vertices";
    chart.label(
        note,
        19.0,
        lx,
        ly + 12.0 + 34.0 * 3.0,
        Anchor::CentreLeft,
        ink,
    );
    Drawing {
        width: WIDTH,
        height: HEIGHT,
        background: Background::Colour(glam::Vec3::ONE),
        dpi: DPI,
        items: chart.0,
        arrows: Vec::new(),
        labels: Vec::new(),
    }
}
