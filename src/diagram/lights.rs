//! `diagram lights`: the lecture's four types of light as labelled pictograms: directional
//! (parallel rays), point (rays in all directions from a position), spot (a cone) and area
//! (a panel).

use glam::Vec2;

use super::diffuse::{sun, surface};
use super::draw::{Canvas, GREY, INK, Panel, VERMILLION, YELLOW};
use super::{Drawing, Options, Shape, Stroke};
use crate::Error;

/// The four light types in the lecture's order, with their caption lines.
pub const TYPES: [(&str, &str); 4] = [
    ("Directional", "parallel rays (the Sun)"),
    ("Point", "all directions (a bulb)"),
    ("Spot", "a cone (a flashlight)"),
    ("Area", "from a panel (a ceiling light)"),
];

/// Height of the ground line in panel units.
const GROUND: f32 = 0.72;

/// Four square panels side by side.
pub fn figure(options: &Options) -> Result<Drawing, Error> {
    options.validate()?;
    let mut drawing = Drawing::new(options, TYPES.len(), 1.0);
    let size = options.size as f32;
    for (i, (name, what)) in TYPES.iter().enumerate() {
        let panel = Panel::nth_square(i, size);
        let mut c = Canvas::new(&mut drawing, panel);
        surface(&mut c, 0.08, 0.92, GROUND);
        match i {
            0 => directional(&mut c),
            1 => point(&mut c),
            2 => spot(&mut c),
            _ => area(&mut c),
        }
        c.caption(name, panel.len(0.08), 0.83, INK);
        c.caption(what, panel.len(0.05), 0.92, GREY);
    }
    Ok(drawing)
}

fn ray(c: &mut Canvas, from: Vec2, to: Vec2) {
    let width = c.panel.len(0.01);
    c.arrow("ray", from, to, VERMILLION, width);
}

fn directional(c: &mut Canvas) {
    let p = c.panel;
    sun(c, p.at(0.1, 0.1), p.len(0.042));
    let dir = Vec2::new(0.45, 1.0).normalize();
    for k in 0..5 {
        let start = p.at(0.17 + 0.13 * k as f32, 0.22);
        let length = (p.len(GROUND - 0.03) - start.y) / dir.y;
        ray(c, start, start + dir * length);
    }
}

fn bulb(c: &mut Canvas, at: Vec2, r: f32) {
    let outline = Stroke {
        colour: VERMILLION,
        width: 0.2 * r,
        dash: None,
    };
    let glass = Shape::Circle {
        centre: at,
        radius: r,
    };
    c.drawing.push(glass, Some(YELLOW), Some(outline));
}

fn point(c: &mut Canvas) {
    let p = c.panel;
    let at = p.at(0.5, 0.38);
    bulb(c, at, p.len(0.05));
    for k in 0..12 {
        let d = Vec2::from_angle((15.0 + 30.0 * k as f32).to_radians());
        ray(c, at + d * p.len(0.085), at + d * p.len(0.29));
    }
}

fn spot(c: &mut Canvas) {
    let p = c.panel;
    let apex = p.at(0.5, 0.14);
    let half_angle = 24f32.to_radians();
    let depth = p.len(GROUND - 0.14);
    let spread = depth * half_angle.tan();
    let (left, right) = (
        apex + Vec2::new(-spread, depth),
        apex + Vec2::new(spread, depth),
    );
    let [r, g, b, _] = YELLOW;
    let cone = Shape::Polyline {
        points: vec![apex, left, right],
        closed: true,
    };
    let edge = Stroke {
        colour: GREY,
        width: p.len(0.005),
        dash: Some([p.len(0.015), p.len(0.01)]),
    };
    c.drawing.push(cone, Some([r, g, b, 110]), Some(edge));
    for t in [-0.6f32, 0.0, 0.6] {
        let d = Vec2::new((t * half_angle).sin(), (t * half_angle).cos());
        let from = apex + d * p.len(0.1);
        ray(c, from, apex + d * (depth - p.len(0.03)) / d.y);
    }
    // The flashlight: a housing behind the apex, opening downwards.
    let housing = Shape::Polyline {
        points: vec![
            apex + Vec2::new(-p.len(0.04), -p.len(0.07)),
            apex + Vec2::new(p.len(0.04), -p.len(0.07)),
            apex + Vec2::new(p.len(0.06), p.len(0.02)),
            apex + Vec2::new(-p.len(0.06), p.len(0.02)),
        ],
        closed: true,
    };
    let outline = Stroke {
        colour: INK,
        width: p.len(0.006),
        dash: None,
    };
    c.drawing
        .push(housing, Some([90, 90, 90, 255]), Some(outline));
}

fn area(c: &mut Canvas) {
    let p = c.panel;
    let (top, bottom) = (0.12, 0.18);
    let rect = Shape::Polyline {
        points: vec![
            p.at(0.2, top),
            p.at(0.8, top),
            p.at(0.8, bottom),
            p.at(0.2, bottom),
        ],
        closed: true,
    };
    let outline = Stroke {
        colour: VERMILLION,
        width: p.len(0.008),
        dash: None,
    };
    c.drawing.push(rect, Some(YELLOW), Some(outline));
    for k in 0..3 {
        let from = p.at(0.3 + 0.2 * k as f32, bottom + 0.03);
        for degrees in [-15.0f32, 0.0, 15.0] {
            let d = Vec2::new(degrees.to_radians().sin(), degrees.to_radians().cos());
            ray(c, from, from + d * p.len(0.32));
        }
    }
}
