//! `diagram diffuse`: a side view of a surface point with N, L, the arc of θ between them, and
//! the diffuse factor the shader computes for that angle.

use glam::{Vec2, Vec3};

use super::draw::{BLUE, Canvas, GREY, INK, Panel, VERMILLION, YELLOW};
use super::{Drawing, Options, Shape, Stroke, format_degrees, format_factor, validate_values};
use crate::Error;
use crate::shading::phong::diffuse_factor;

/// The angles θ a diffuse panel accepts, in degrees: from the light overhead to behind the surface.
pub const ANGLES: std::ops::RangeInclusive<f32> = 0.0..=180.0;

/// What one diffuse panel shows, computed by the shading code.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffuseGeometry {
    /// θ in degrees.
    pub theta: f32,
    /// N, the unit surface normal (the diagram plane is x right, y up, z = 0).
    pub normal: Vec3,
    /// L, the unit vector towards the light.
    pub to_light: Vec3,
    /// N·L = cos θ.
    pub n_dot_l: f32,
    /// max(N·L, 0), from `diffuse_factor`.
    pub factor: f32,
}

impl DiffuseGeometry {
    /// The geometry at θ degrees between N (straight up) and L (leaning left).
    pub fn at(theta: f32) -> Self {
        let t = theta.to_radians();
        let normal = Vec3::Y;
        let to_light = Vec3::new(-t.sin(), t.cos(), 0.0);
        DiffuseGeometry {
            theta,
            normal,
            to_light,
            n_dot_l: normal.dot(to_light),
            factor: diffuse_factor(normal, to_light),
        }
    }

    /// The first caption line, e.g. "θ = 45°, N·L = 0.71".
    pub fn caption(&self) -> String {
        let (theta, dot) = (format_degrees(self.theta), format_factor(self.n_dot_l));
        format!("θ = {theta}, N·L = {dot}")
    }
}

/// Where a panel's surface point is and how long its unit vectors are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The panel drawn into.
    pub panel: Panel,
    /// Where across the panel the surface point is, in panel units.
    pub across: f32,
    /// Height of the surface in panel units.
    pub surface: f32,
    /// Length of a unit vector in panel units.
    pub unit: f32,
}

impl Frame {
    /// The frame for vectors above the surface only (the surface low, long vectors), or also
    /// below it (the surface in the middle, shorter vectors), with the surface point `across`
    /// the panel. Vectors reach `unit` sideways, plus 0.1 for the icon at their tip.
    pub fn new(panel: Panel, across: f32, below_too: bool) -> Self {
        let (surface, unit) = if below_too { (0.6, 0.3) } else { (0.8, 0.4) };
        Frame {
            panel,
            across,
            surface,
            unit,
        }
    }

    /// The surface point, in pixels.
    pub fn point(&self) -> Vec2 {
        self.panel.at(self.across, self.surface)
    }

    /// Where a vector of the diagram plane (x right, y up) ends on screen (y down), drawn `unit`
    /// long from the surface point.
    pub fn project(&self, v: Vec3) -> Vec2 {
        self.point() + self.panel.len(self.unit) * Vec2::new(v.x, -v.y)
    }
}

/// One panel per angle, side by side.
pub fn figure(angles: &[f32], options: &Options) -> Result<Drawing, Error> {
    options.validate()?;
    validate_values("angles", angles, ANGLES)?;
    let mut drawing = Drawing::new(options, angles.len(), 1.0);
    for (i, &theta) in angles.iter().enumerate() {
        let panel = Panel::nth_square(i, options.size as f32);
        let frame = Frame::new(panel, 0.54, angles.iter().any(|&t| t > 90.0));
        draw_panel(
            &mut Canvas::new(&mut drawing, panel),
            &frame,
            &DiffuseGeometry::at(theta),
        );
    }
    Ok(drawing)
}

/// A surface line with hatching below it, from u0 to u1 at height v (panel units); labels keep
/// clear of the hatching.
pub fn surface(c: &mut Canvas, u0: f32, u1: f32, v: f32) {
    let p = c.panel;
    let width = p.len(0.008);
    c.line(&[p.at(u0, v), p.at(u1, v)], INK, width);
    let hatch = Stroke {
        colour: GREY,
        width: 0.5 * width,
        dash: None,
    };
    let mut u = u0 + 0.02;
    while u < u1 - 0.02 {
        let points = vec![p.at(u, v + 0.004), p.at(u - 0.03, v + 0.034)];
        let shape = Shape::Polyline {
            points,
            closed: false,
        };
        c.drawing.push(shape, None, Some(hatch));
        u += 0.04;
    }
    let hatched =
        tiny_skia::Rect::from_ltrb(p.at(u0, v).x, p.len(v), p.at(u1, v).x, p.len(v + 0.034));
    c.keep_clear(hatched.expect("the surface has a positive width"));
}

/// A small sun (disc with rays) centred at `at`, radius `r` pixels; labels keep clear of it.
pub fn sun(c: &mut Canvas, at: Vec2, r: f32) {
    let ray = Stroke {
        colour: VERMILLION,
        width: 0.25 * r,
        dash: None,
    };
    for k in 0..8 {
        let d = Vec2::from_angle(k as f32 * std::f32::consts::FRAC_PI_4);
        let points = vec![at + 1.35 * r * d, at + 1.8 * r * d];
        let shape = Shape::Polyline {
            points,
            closed: false,
        };
        c.drawing.push(shape, None, Some(ray));
    }
    let outline = Stroke {
        colour: VERMILLION,
        width: 0.2 * r,
        dash: None,
    };
    let disc = Shape::Circle {
        centre: at,
        radius: r,
    };
    c.drawing.push(disc, Some(YELLOW), Some(outline));
    let reach = 1.9 * r;
    let rect = tiny_skia::Rect::from_xywh(at.x - reach, at.y - reach, 2.0 * reach, 2.0 * reach);
    c.keep_clear(rect.expect("sun has a positive size"));
}

/// An arc marking the angle between two unit vectors at the surface point, labelled `name`.
pub fn angle_arc(c: &mut Canvas, f: &Frame, from: Vec3, to: Vec3, radius: f32, name: &str) {
    let p = c.panel;
    let centre = f.point();
    let (a, b) = (Vec2::new(from.x, -from.y), Vec2::new(to.x, -to.y));
    if a.angle_to(b).abs() < 2f32.to_radians() {
        return; // no angle to mark
    }
    let stroke = Stroke {
        colour: INK,
        width: p.len(0.006),
        dash: None,
    };
    // A narrow angle gets a larger arc, so the label fits inside the wedge beyond it.
    let size = p.len(0.07);
    let ink = crate::text::measure(name, size)
        .ink
        .expect("name is not blank");
    let room = 0.5 * ink.width().max(ink.height()) + 0.4 * size + p.len(0.011);
    let half_angle = 0.5 * a.angle_to(b).abs();
    let r = (room / half_angle.sin() - ink.height())
        .min(p.len(0.6 * f.unit))
        .max(p.len(radius));
    c.arc(centre, r, a, b, stroke);
    let bisector = (a + b).normalize_or(a.perp());
    c.label(name, size, centre + r * bisector, bisector, INK);
}

fn draw_panel(c: &mut Canvas, f: &Frame, g: &DiffuseGeometry) {
    let p = c.panel;
    let point = f.point();
    surface(c, 0.08, 0.92, f.surface);
    let (n_tip, l_tip) = (f.project(g.normal), f.project(g.to_light));
    let width = p.len(0.011);
    let l_dir = (l_tip - point).normalize();
    let r = p.len(0.026);
    sun(c, l_tip + l_dir * 2.6 * r, r);
    // N a little wider than L, so both show where they coincide (θ = 0).
    c.arrow("N", point, n_tip, BLUE, 1.5 * width);
    c.arrow("L", point, l_tip, VERMILLION, width);
    angle_arc(c, f, g.normal, g.to_light, 0.14, "θ");
    let dot = Shape::Circle {
        centre: point,
        radius: p.len(0.012),
    };
    c.drawing.push(dot, Some(INK), None);
    let size = p.len(0.075);
    c.label("N", size, n_tip, Vec2::new(1.0, -0.3), BLUE);
    c.label("L", size, l_tip, l_dir.perp() * -1.0, VERMILLION);
    c.caption(&g.caption(), p.len(0.068), 0.07, INK);
    let second = format!("diffuse = max(N·L, 0) = {}", format_factor(g.factor));
    c.caption(&second, p.len(0.05), 0.145, GREY);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lecture_numbers() {
        let text = |t: f32| DiffuseGeometry::at(t).caption();
        assert_eq!(text(0.0), "θ = 0°, N·L = 1.00");
        assert_eq!(text(45.0), "θ = 45°, N·L = 0.71");
        assert_eq!(text(90.0), "θ = 90°, N·L = 0.00");
        let behind = DiffuseGeometry::at(120.0);
        assert_eq!(
            (format_factor(behind.n_dot_l), behind.factor),
            ("−0.50".into(), 0.0)
        );
    }
}
