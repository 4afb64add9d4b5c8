//! `diagram normals`: a cross-section of a coarse sphere, with one normal per face (at its
//! midpoint), one averaged normal per vertex, and the analytic normal, plus a legend; with
//! `--shape square`, the cube's cross-section with its face normals, the diagonal averaged corner
//! normals and the normals split at a crease.
//!
//! The averaged normals are computed by the renderer's own `crate::normals::vertex_normals`:
//! the cross-section's polygon is extruded into a strip of quads (two triangles each) one unit
//! deep, and the normals of its front edge are read off. In that strip every quad meets each of
//! its corners at 90° in total, so the renderer's angle weighting gives each of a vertex's two
//! faces the same weight: in a 2D cross-section angle-weighted averaging *is* the plain average
//! of the two neighbouring face normals.

use glam::Vec2;

use super::draw::{BLUE, Canvas, GREEN, GREY, INK, Panel, VERMILLION};
use super::{Drawing, Options, Shape, Stroke};
use crate::Error;
use crate::text::{Anchor, measure};
use crate::triangulate::Mesh;

/// Angles of the cross-section's vertices around the circle, in degrees: a coarse octagon with
/// uneven spacing, as a real mesh has, so averaged normals differ visibly from the exact ones.
pub const VERTEX_ANGLES: [f32; 8] = [8.0, 52.0, 80.0, 128.0, 170.0, 206.0, 262.0, 318.0];

/// The cross-section and its three kinds of normal, in the unit circle's plane (y up).
#[derive(Clone, Debug, PartialEq)]
pub struct CrossSection {
    /// The polygon's vertices on the unit circle, counter-clockwise.
    pub vertices: Vec<Vec2>,
    /// One unit normal per face (face i runs from vertex i to vertex i + 1).
    pub face_normals: Vec<Vec2>,
    /// One averaged unit normal per vertex, from `crate::normals::vertex_normals`.
    pub vertex_normals: Vec<Vec2>,
    /// The exact sphere normal at each vertex (the vertex itself, on the unit circle).
    pub analytic_normals: Vec<Vec2>,
}

impl CrossSection {
    /// The cross-section through vertices at `degrees` (counter-clockwise, increasing).
    pub fn new(degrees: &[f32]) -> Self {
        let vertices: Vec<Vec2> = degrees
            .iter()
            .map(|d| Vec2::from_angle(d.to_radians()))
            .collect();
        let strip = extrude(&vertices);
        let faces = crate::normals::face_normals(&strip);
        let averaged = crate::normals::vertex_normals(&strip, &faces);
        // Triangles 2i and 2i + 1 are face i's quad; vertices 0..n are the front edge.
        let n = vertices.len();
        CrossSection {
            face_normals: (0..n).map(|i| faces[2 * i].truncate()).collect(),
            vertex_normals: averaged[..n]
                .iter()
                .map(|v| v.truncate().normalize())
                .collect(),
            analytic_normals: vertices.clone(),
            vertices,
        }
    }

    /// The midpoint of face i.
    pub fn face_midpoint(&self, i: usize) -> Vec2 {
        let n = self.vertices.len();
        0.5 * (self.vertices[i] + self.vertices[(i + 1) % n])
    }
}

/// The closed polygon extruded one unit along z into quads, each split into two triangles whose
/// normals face outward. Vertex i is at depth 0, vertex n + i at depth 1.
fn extrude(polygon: &[Vec2]) -> Mesh {
    let n = polygon.len() as u32;
    let positions = polygon
        .iter()
        .map(|p| p.extend(0.0))
        .chain(polygon.iter().map(|p| p.extend(1.0)))
        .collect();
    let triangles = (0..n)
        .flat_map(|i| {
            let j = (i + 1) % n;
            // (b − a) × (a' − a) points outward for a counter-clockwise polygon.
            [[i, j, n + j], [i, n + j, n + i]]
        })
        .collect();
    Mesh {
        positions,
        triangles,
        silhouette: Vec::new(),
    }
}

/// A square cross-section of the cube (corners at (±1, ±1)): its face normals, the averaged
/// normal at each corner (pointing diagonally, between the two faces), and the normals split at
/// a 30° crease (one per face at each corner, as `--crease 30` makes them), all computed by the
/// renderer's own `crate::normals` on the extruded strip.
#[derive(Clone, Debug, PartialEq)]
pub struct SquareSection {
    /// The corners, counter-clockwise from (1, 1).
    pub corners: Vec<Vec2>,
    /// One unit normal per face (face i runs from corner i to corner i + 1).
    pub face_normals: Vec<Vec2>,
    /// One averaged unit normal per corner.
    pub averaged: Vec<Vec2>,
    /// Per face i, its split normals at corners i and i + 1.
    pub split: Vec<[Vec2; 2]>,
}

impl SquareSection {
    /// The section and its normals.
    pub fn new() -> Self {
        let corners = vec![
            Vec2::new(1.0, 1.0),
            Vec2::new(-1.0, 1.0),
            Vec2::new(-1.0, -1.0),
            Vec2::new(1.0, -1.0),
        ];
        let strip = extrude(&corners);
        let faces = crate::normals::face_normals(&strip);
        let averaged = crate::normals::vertex_normals(&strip, &faces);
        let (split_mesh, split) = crate::normals::split_at_creases(&strip, &faces, 30.0);
        let n = corners.len();
        SquareSection {
            face_normals: (0..n).map(|i| faces[2 * i].truncate()).collect(),
            averaged: averaged[..n]
                .iter()
                .map(|v| v.truncate().normalize())
                .collect(),
            // Triangle 2i is [i, i + 1, n + i + 1]: its first two corners are on the front edge.
            split: (0..n)
                .map(|i| {
                    let tri = split_mesh.triangles[2 * i];
                    [0, 1].map(|k| split[tri[k] as usize].truncate().normalize())
                })
                .collect(),
            corners,
        }
    }

    /// The midpoint of face i.
    pub fn face_midpoint(&self, i: usize) -> Vec2 {
        let n = self.corners.len();
        0.5 * (self.corners[i] + self.corners[(i + 1) % n])
    }
}

impl Default for SquareSection {
    fn default() -> Self {
        SquareSection::new()
    }
}

/// The square's legend.
const SQUARE_LEGEND: [(super::Rgba, bool, &str); 3] = [
    (VERMILLION, false, "face normal (flat shading)"),
    (BLUE, false, "averaged corner normal (Phong shading)"),
    (GREEN, true, "split normals (--crease 30)"),
];

/// `diagram normals --shape square`: the cube's cross-section, its legend on the right.
pub fn square_figure(options: &Options) -> Result<Drawing, Error> {
    section_figure(options, &SQUARE_LEGEND, |c| {
        draw_square(c, &SquareSection::new())
    })
}

fn draw_square(c: &mut Canvas, s: &SquareSection) {
    let p = c.panel;
    let centre = p.at(CENTRE.0, CENTRE.1);
    let half = 0.22;
    let to_screen = |v: Vec2| centre + p.len(half) * Vec2::new(v.x, -v.y);
    let edge = Stroke {
        colour: INK,
        width: p.len(0.007),
        dash: None,
    };
    let polygon = Shape::Polyline {
        points: s.corners.iter().map(|&v| to_screen(v)).collect(),
        closed: true,
    };
    c.drawing.push(polygon, None, Some(edge));
    let (width, length) = (p.len(0.008), p.len(ARROW));
    let arrow_to = |v: Vec2| length * Vec2::new(v.x, -v.y);
    let dash = Some([p.len(0.014), p.len(0.009)]);
    let n = s.corners.len();
    for i in 0..n {
        let at = to_screen(s.corners[i]);
        c.arrow(
            "averaged corner normal",
            at,
            at + 1.2 * arrow_to(s.averaged[i]),
            BLUE,
            width,
        );
        let mid = to_screen(s.face_midpoint(i));
        c.arrow(
            "face normal",
            mid,
            mid + arrow_to(s.face_normals[i]),
            VERMILLION,
            width,
        );
        // Face i's own normal at each of its two corners.
        for (k, corner) in [i, (i + 1) % n].into_iter().enumerate() {
            let at = to_screen(s.corners[corner]);
            c.arrow_styled(
                "split normal",
                at,
                at + arrow_to(s.split[i][k]),
                GREEN,
                0.7 * width,
                dash,
            );
        }
    }
    for &v in &s.corners {
        let dot = Shape::Circle {
            centre: to_screen(v),
            radius: p.len(0.011),
        };
        c.drawing.push(dot, Some(INK), None);
    }
    c.text(
        "cross-section of a cube",
        p.len(0.05),
        p.at(CENTRE.0, 0.05),
        Anchor::Centre,
        GREY,
    );
}

/// The legend's entries: colour, dashed or not, and text.
const LEGEND: [(super::Rgba, bool, &str); 3] = [
    (VERMILLION, false, "face normal (flat shading)"),
    (BLUE, false, "averaged vertex normal (Phong shading)"),
    (GREEN, true, "analytic normal (the exact sphere)"),
];

/// The diagram: the cross-section on the left, the legend on the right.
pub fn figure(options: &Options) -> Result<Drawing, Error> {
    section_figure(options, &LEGEND, |c| {
        draw_section(c, &CrossSection::new(&VERTEX_ANGLES))
    })
}

/// A cross-section drawn by `draw` in a square on the left, `legend` beside it on the right.
fn section_figure(
    options: &Options,
    legend: &[(super::Rgba, bool, &str)],
    draw: impl FnOnce(&mut Canvas),
) -> Result<Drawing, Error> {
    options.validate()?;
    let size = options.size as f32;
    let text_size = 0.045 * size;
    let widest = legend
        .iter()
        .map(|e| measure(e.2, text_size).width)
        .fold(0.0, f32::max);
    let width_factor = 1.0 + (0.17 * size + widest) / size;
    let mut drawing = Drawing::new(options, 1, width_factor);
    let panel = Panel {
        x0: 0.0,
        size,
        width: drawing.width as f32,
    };
    let mut c = Canvas::new(&mut drawing, panel);
    draw(&mut c);
    legend_of(&mut c, text_size, legend);
    Ok(drawing)
}

/// Circle centre and radius, and arrow length, in panel units.
const CENTRE: (f32, f32) = (0.5, 0.55);
const RADIUS: f32 = 0.28;
const ARROW: f32 = 0.13;

fn draw_section(c: &mut Canvas, s: &CrossSection) {
    let p = c.panel;
    let centre = p.at(CENTRE.0, CENTRE.1);
    let to_screen = |v: Vec2| centre + p.len(RADIUS) * Vec2::new(v.x, -v.y);
    let circle = Shape::Circle {
        centre,
        radius: p.len(RADIUS),
    };
    let thin = Stroke {
        colour: [170, 170, 170, 255],
        width: p.len(0.004),
        dash: Some([p.len(0.012), p.len(0.01)]),
    };
    c.drawing.push(circle, None, Some(thin));
    let polygon = Shape::Polyline {
        points: s.vertices.iter().map(|&v| to_screen(v)).collect(),
        closed: true,
    };
    let edge = Stroke {
        colour: INK,
        width: p.len(0.007),
        dash: None,
    };
    c.drawing.push(polygon, None, Some(edge));
    let (width, length) = (p.len(0.008), p.len(ARROW));
    let arrow_to = |v: Vec2| length * Vec2::new(v.x, -v.y);
    let dash = Some([p.len(0.014), p.len(0.009)]);
    for (i, &v) in s.vertices.iter().enumerate() {
        let at = to_screen(v);
        // The analytic normal on top, thinner and dashed, so it shows where the two nearly agree.
        c.arrow(
            "averaged vertex normal",
            at,
            at + arrow_to(s.vertex_normals[i]),
            BLUE,
            width,
        );
        let analytic = at + 1.25 * arrow_to(s.analytic_normals[i]);
        c.arrow_styled("analytic normal", at, analytic, GREEN, 0.6 * width, dash);
        let mid = to_screen(s.face_midpoint(i));
        c.arrow(
            "face normal",
            mid,
            mid + arrow_to(s.face_normals[i]),
            VERMILLION,
            width,
        );
    }
    for &v in &s.vertices {
        let dot = Shape::Circle {
            centre: to_screen(v),
            radius: p.len(0.011),
        };
        c.drawing.push(dot, Some(INK), None);
    }
    c.text(
        "cross-section of a coarse sphere",
        p.len(0.05),
        p.at(CENTRE.0, 0.05),
        Anchor::Centre,
        GREY,
    );
}

fn legend_of(c: &mut Canvas, text_size: f32, entries: &[(super::Rgba, bool, &str)]) {
    let p = c.panel;
    let x = p.len(1.0);
    for (k, (colour, dashed, text)) in entries.iter().enumerate() {
        let y = p.len(0.4 + 0.1 * k as f32);
        let dash = dashed.then(|| [p.len(0.014), p.len(0.009)]);
        let (tail, tip) = (Vec2::new(x, y), Vec2::new(x + p.len(0.11), y));
        c.arrow_styled(text, tail, tip, *colour, p.len(0.008), dash);
        let at = Vec2::new(x + p.len(0.14), y);
        c.text(text, text_size, at, Anchor::CentreLeft, INK);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_squares_corner_normal_is_diagonal_and_the_split_ones_are_the_faces() {
        let s = SquareSection::new();
        for i in 0..4 {
            let diagonal = s.corners[i].normalize();
            assert!((s.averaged[i] - diagonal).length() < 1e-5, "corner {i}");
            for k in 0..2 {
                assert!((s.split[i][k] - s.face_normals[i]).length() < 1e-5);
            }
            assert!(s.face_normals[i].dot(s.face_midpoint(i)) > 0.99);
        }
    }

    #[test]
    fn averaged_normals_are_the_plain_mean_of_the_two_faces() {
        let s = CrossSection::new(&VERTEX_ANGLES);
        let n = s.vertices.len();
        for i in 0..n {
            let (a, b) = (s.vertices[i], s.vertices[(i + 1) % n]);
            // Face normals are perpendicular to their face and point outward.
            let f = s.face_normals[i];
            assert!(f.dot(b - a).abs() < 1e-5 && f.dot(s.face_midpoint(i)) > 0.0);
            let mean = (s.face_normals[(i + n - 1) % n] + s.face_normals[i]).normalize();
            assert!((s.vertex_normals[i] - mean).length() < 1e-5, "vertex {i}");
        }
        // Uneven spacing: at least one averaged normal is visibly off the exact one (> 3°).
        let worst = (0..n)
            .map(|i| s.vertex_normals[i].angle_to(s.analytic_normals[i]).abs())
            .fold(0.0, f32::max);
        assert!(worst.to_degrees() > 3.0, "{}", worst.to_degrees());
    }
}
