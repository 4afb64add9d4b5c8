//! `diagram specular`: N, L, R = reflect(−L, N) and V at a surface point, the angle between V
//! and R, the specular lobe, and the specular factor for each shininess.

use glam::{Vec2, Vec3};

use super::diffuse::{Frame, angle_arc, sun, surface};
use super::draw::{BLUE, Canvas, GREEN, GREY, INK, PURPLE, Panel, VERMILLION};
use super::{Drawing, Options, Shape, Stroke, format_degrees, format_factor, validate_values};
use crate::Error;
use crate::shading::phong::{reflect, specular_factor};

/// The angles of incidence (N to L) a panel accepts, in degrees.
pub const LIGHT_ANGLES: std::ops::RangeInclusive<f32> = 0.0..=80.0;
/// The viewer angles (N to V, positive towards R's side) a panel accepts, in degrees.
pub const VIEW_ANGLES: std::ops::RangeInclusive<f32> = -80.0..=80.0;
/// The shininesses a panel accepts.
pub const SHININESS: std::ops::RangeInclusive<f32> = 0.0..=10_000.0;

/// What one specular panel shows, computed by the shading code.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpecularGeometry {
    /// N, straight up in the diagram plane (x right, y up).
    pub normal: Vec3,
    /// L, the unit vector towards the light (leaning left).
    pub to_light: Vec3,
    /// R = reflect(−L, N).
    pub reflection: Vec3,
    /// V, the unit vector towards the viewer.
    pub to_viewer: Vec3,
    /// The angle between V and R, in degrees.
    pub theta: f32,
    /// V·R.
    pub v_dot_r: f32,
    /// The exponent.
    pub shininess: f32,
    /// max(V·R, 0)^shininess, from `specular_factor`.
    pub factor: f32,
}

/// A unit vector of the diagram plane `degrees` from straight up, positive to the right.
fn from_up(degrees: f32) -> Vec3 {
    let t = degrees.to_radians();
    Vec3::new(t.sin(), t.cos(), 0.0)
}

impl SpecularGeometry {
    /// The geometry for a light `light_angle`° left of N, a viewer `view_angle`° right of it.
    pub fn at(light_angle: f32, view_angle: f32, shininess: f32) -> Self {
        let normal = Vec3::Y;
        let to_light = from_up(-light_angle);
        let reflection = reflect(-to_light, normal);
        let to_viewer = from_up(view_angle);
        let v_dot_r = to_viewer.dot(reflection);
        SpecularGeometry {
            normal,
            to_light,
            reflection,
            to_viewer,
            theta: to_viewer.angle_between(reflection).to_degrees(),
            v_dot_r,
            shininess,
            factor: specular_factor(normal, to_light, to_viewer, shininess),
        }
    }

    /// The caption lines: the angle and V·R, then the factor with its exponent.
    pub fn captions(&self) -> [String; 2] {
        let (theta, dot) = (format_degrees(self.theta), format_factor(self.v_dot_r));
        let power = superscript(self.shininess);
        let factor = format_factor(self.factor);
        [
            format!("θ = {theta}, V·R = {dot}"),
            format!("specular = max(V·R, 0){power} = {factor}"),
        ]
    }
}

/// The exponent as superscript digits when it is a whole number, else as `^x`.
fn superscript(shininess: f32) -> String {
    if shininess.fract() != 0.0 {
        return format!("^{shininess}");
    }
    let digits = "⁰¹²³⁴⁵⁶⁷⁸⁹";
    let text = format!("{shininess:.0}");
    text.chars()
        .map(|c| {
            digits
                .chars()
                .nth(c.to_digit(10).unwrap_or(0) as usize)
                .unwrap_or(c)
        })
        .collect()
}

/// One panel per shininess, side by side, for the same light and viewer.
pub fn figure(
    light_angle: f32,
    view_angle: f32,
    shininess: &[f32],
    options: &Options,
) -> Result<Drawing, Error> {
    options.validate()?;
    validate_values("angle", &[light_angle], LIGHT_ANGLES)?;
    validate_values("view-angle", &[view_angle], VIEW_ANGLES)?;
    validate_values("shininess", shininess, SHININESS)?;
    let mut drawing = Drawing::new(options, shininess.len(), 1.0);
    for (i, &s) in shininess.iter().enumerate() {
        let panel = Panel::nth_square(i, options.size as f32);
        let g = SpecularGeometry::at(light_angle, view_angle, s);
        let frame = Frame::new(panel, 0.5, false);
        draw_panel(&mut Canvas::new(&mut drawing, panel), &frame, &g);
    }
    Ok(drawing)
}

/// The specular lobe: in each direction d above the surface, a radius proportional to the
/// specular factor a viewer in direction d would see.
fn lobe(c: &mut Canvas, f: &Frame, g: &SpecularGeometry) {
    let p = c.panel;
    let steps = 180;
    let points: Vec<Vec2> = (0..=steps)
        .map(|k| {
            let d = from_up(-90.0 + 180.0 * k as f32 / steps as f32);
            let factor = specular_factor(g.normal, g.to_light, d, g.shininess);
            f.point() + p.len(0.9 * f.unit) * factor * Vec2::new(d.x, -d.y)
        })
        .collect();
    let [r, gr, b, _] = GREEN;
    let outline = Stroke {
        colour: [r, gr, b, 140],
        width: p.len(0.004),
        dash: None,
    };
    let shape = Shape::Polyline {
        points,
        closed: true,
    };
    c.drawing.push(shape, Some([r, gr, b, 45]), Some(outline));
}

/// A small eye at `at` looking along `-facing`.
fn eye(c: &mut Canvas, at: Vec2, facing: Vec2, r: f32) {
    let stroke = Stroke {
        colour: PURPLE,
        width: 0.2 * r,
        dash: None,
    };
    let white = Shape::Circle {
        centre: at,
        radius: r,
    };
    c.drawing
        .push(white, Some([255, 255, 255, 255]), Some(stroke));
    let pupil = Shape::Circle {
        centre: at - 0.45 * r * facing,
        radius: 0.45 * r,
    };
    c.drawing.push(pupil, Some(PURPLE), None);
    let reach = 1.2 * r;
    let rect = tiny_skia::Rect::from_xywh(at.x - reach, at.y - reach, 2.0 * reach, 2.0 * reach);
    c.keep_clear(rect.expect("eye has a positive size"));
}

fn draw_panel(c: &mut Canvas, f: &Frame, g: &SpecularGeometry) {
    let p = c.panel;
    let point = f.point();
    lobe(c, f, g);
    surface(c, 0.08, 0.92, f.surface);
    let tips = [g.normal, g.to_light, g.reflection, g.to_viewer].map(|v| f.project(v));
    let [n_tip, l_tip, r_tip, v_tip] = tips;
    let dir = |tip: Vec2| (tip - point).normalize();
    let r = p.len(0.026);
    sun(c, l_tip + dir(l_tip) * 2.6 * r, r);
    eye(
        c,
        v_tip + dir(v_tip) * p.len(0.05),
        dir(v_tip),
        p.len(0.026),
    );
    let width = p.len(0.011);
    c.arrow("N", point, n_tip, BLUE, width);
    c.arrow("L", point, l_tip, VERMILLION, width);
    c.arrow("R", point, r_tip, GREEN, width);
    c.arrow("V", point, v_tip, PURPLE, width);
    angle_arc(c, f, g.to_viewer, g.reflection, 0.3, "θ");
    let dot = Shape::Circle {
        centre: point,
        radius: p.len(0.012),
    };
    c.drawing.push(dot, Some(INK), None);
    let size = p.len(0.075);
    c.label("N", size, n_tip, Vec2::NEG_Y, BLUE);
    c.label("L", size, l_tip, -dir(l_tip).perp(), VERMILLION);
    c.label("R", size, r_tip, dir(r_tip).perp(), GREEN);
    c.label("V", size, v_tip, -dir(v_tip).perp(), PURPLE);
    let [first, second] = g.captions();
    c.caption(&first, p.len(0.068), 0.07, INK);
    c.caption(&second, p.len(0.05), 0.145, GREY);
    let title = format!("shininess {}", g.shininess);
    c.caption(&title, p.len(0.055), 0.9, INK);
    let note = "green lobe: the factor for a viewer in each direction";
    c.caption(note, p.len(0.038), 0.96, GREY);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_geometry_and_captions() {
        let g = SpecularGeometry::at(45.0, 20.0, 32.0);
        // R mirrors L about N; V is 25° from R.
        assert!((g.reflection - from_up(45.0)).length() < 1e-6);
        assert!((g.theta - 25.0).abs() < 1e-3);
        let expected = 25f64.to_radians().cos().powi(32) as f32;
        assert!((g.factor - expected).abs() < 1e-5);
        assert_eq!(g.captions()[1], "specular = max(V·R, 0)³² = 0.04");
        assert_eq!(superscript(2.5), "^2.5");
    }
}
