//! Overlays drawn over a rendered panel: the mesh's edges, its normals, the light's direction.
//!
//! These are the lecture's "normals per face vs averaged normals" pictures. Every arrow is a 3D
//! vector projected by the panel's own camera (orthographic, looking down −z), so a normal that
//! points at the viewer shows as a short stub and one at the rim as a long arrow, as it should.
//! Strokes are drawn twice, a dark outline under a light line, so they read on the lit side, on
//! the dark side and on a white or transparent background alike.

use glam::{Vec2, Vec3};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform,
};

use crate::frame::ShadedMesh;
use crate::normals;
use crate::scene::{Camera, Scene};
use crate::triangulate::Mesh;

/// Which normals to draw as arrows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum NormalKind {
    /// One arrow per triangle, from its centroid, along its face normal (flat shading's normals).
    #[cfg_attr(
        feature = "cli",
        value(help = "One arrow per triangle, along its face normal")
    )]
    Face,
    /// One arrow per vertex, along its averaged normal (Gouraud and Phong shading's normals).
    #[cfg_attr(
        feature = "cli",
        value(help = "One arrow per vertex, along its averaged normal")
    )]
    Vertex,
}

impl NormalKind {
    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            NormalKind::Face => "face",
            NormalKind::Vertex => "vertex",
        }
    }
}

/// What to draw over each panel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Overlays {
    /// The triangle edges.
    pub wireframe: bool,
    /// Normal arrows, per face or per vertex.
    pub normals: Option<NormalKind>,
    /// An arrow showing the direction the light travels, ending where the surface faces it.
    pub light_arrow: bool,
}

impl Overlays {
    /// Whether anything is drawn at all.
    pub fn any(&self) -> bool {
        self.wireframe || self.normals.is_some() || self.light_arrow
    }
}

/// What overlays draw on: a [`Pixmap`] for PNG, or a recorder of the paths for vector output
/// (`figure::vector`), so the SVG and PDF get the same strokes and fills as the PNG, as shapes.
/// The methods are tiny-skia's own, so drawing code reads the same for both.
pub trait Canvas {
    /// Fills `path`, as [`Pixmap::fill_path`].
    fn fill_path(
        &mut self,
        path: &tiny_skia::Path,
        paint: &Paint,
        fill_rule: FillRule,
        transform: Transform,
        mask: Option<&tiny_skia::Mask>,
    );
    /// Strokes `path`, as [`Pixmap::stroke_path`].
    fn stroke_path(
        &mut self,
        path: &tiny_skia::Path,
        paint: &Paint,
        stroke: &Stroke,
        transform: Transform,
        mask: Option<&tiny_skia::Mask>,
    );
}

impl Canvas for Pixmap {
    fn fill_path(
        &mut self,
        path: &tiny_skia::Path,
        paint: &Paint,
        fill_rule: FillRule,
        transform: Transform,
        mask: Option<&tiny_skia::Mask>,
    ) {
        Pixmap::fill_path(self, path, paint, fill_rule, transform, mask);
    }
    fn stroke_path(
        &mut self,
        path: &tiny_skia::Path,
        paint: &Paint,
        stroke: &Stroke,
        transform: Transform,
        mask: Option<&tiny_skia::Mask>,
    ) {
        Pixmap::stroke_path(self, path, paint, stroke, transform, mask);
    }
}

/// The light stroke over the dark outline.
const INK: Color = Color::WHITE;
/// The dark outline under every stroke.
pub(crate) fn outline() -> Color {
    Color::from_rgba8(20, 20, 20, 230)
}

/// Draws `overlays` over a panel rendered from `scene`. `mesh` is the frame's mesh; the analytic
/// mode has none, so its overlays show the mesh the other modes would use at `scene.vertices`.
pub fn draw(
    pixmap: &mut impl Canvas,
    scene: &Scene,
    mesh: Option<&ShadedMesh>,
    overlays: Overlays,
) {
    if !overlays.any() {
        return;
    }
    let camera = scene.camera();
    let rebuilt;
    let mesh = match mesh {
        Some(m) => m,
        None if overlays.wireframe || overlays.normals.is_some() => {
            let Ok(m) = crate::object::shaded_mesh(scene, true) else {
                return;
            };
            rebuilt = m;
            &rebuilt
        }
        None => &ShadedMesh::default(),
    };
    let width = line_width(camera);
    if overlays.wireframe {
        wireframe(pixmap, camera, &mesh.mesh, width * 0.6);
    }
    if let Some(kind) = overlays.normals {
        normal_arrows(pixmap, camera, mesh, kind, width);
    }
    if overlays.light_arrow {
        crate::figure::light_overlay::draw(pixmap, camera, scene, width * 1.8);
    }
}

/// The light stroke's width in pixels: thin on small panels, never below one pixel.
fn line_width(camera: Camera) -> f32 {
    (camera.size as f32 / 256.0).max(1.0)
}

/// Strokes `path` with the dark outline, then the light line on top.
pub(crate) fn stroke_twice(
    pixmap: &mut impl Canvas,
    path: &tiny_skia::Path,
    width: f32,
    ink: Color,
) {
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    let mut stroke = Stroke {
        width: width + 2.0,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    paint.set_color(outline());
    pixmap.stroke_path(path, &paint, &stroke, Transform::identity(), None);
    stroke.width = width;
    paint.set_color(ink);
    pixmap.stroke_path(path, &paint, &stroke, Transform::identity(), None);
}

fn wireframe(pixmap: &mut impl Canvas, camera: Camera, mesh: &Mesh, width: f32) {
    let silhouette: std::collections::HashSet<[u32; 2]> =
        mesh.silhouette.iter().map(|e| e.vertices).collect();
    let mut builder = PathBuilder::new();
    for tri in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            // Each interior edge appears in two triangles, once in each direction: draw it once.
            if a < b || silhouette.contains(&[a, b]) {
                let (p, q) = snap_axis_aligned(
                    camera.project(mesh.positions[a as usize]),
                    camera.project(mesh.positions[b as usize]),
                );
                builder.move_to(p.x, p.y);
                builder.line_to(q.x, q.y);
            }
        }
    }
    if let Some(path) = builder.finish() {
        stroke_twice(pixmap, &path, width, INK);
    }
}

/// An edge within half a pixel of horizontal (or vertical) moved onto the nearest row (column)
/// of pixel centres: a thin line on a pixel boundary would otherwise be spread over two rows at
/// half strength, a grey two-pixel bar among crisp edges. It moves by at most half a pixel.
fn snap_axis_aligned(mut p: Vec2, mut q: Vec2) -> (Vec2, Vec2) {
    if (p.y - q.y).abs() < 0.5 {
        let y = (0.5 * (p.y + q.y)).floor() + 0.5;
        (p.y, q.y) = (y, y);
    }
    if (p.x - q.x).abs() < 0.5 {
        let x = (0.5 * (p.x + q.x)).floor() + 0.5;
        (p.x, q.x) = (x, x);
    }
    (p, q)
}

fn normal_arrows(
    pixmap: &mut impl Canvas,
    camera: Camera,
    mesh: &ShadedMesh,
    kind: NormalKind,
    width: f32,
) {
    let m = &mesh.mesh;
    // Long enough to see, short enough not to reach the neighbouring arrow's base.
    let length = m.mean_edge_length().min(0.1);
    let arrows: Vec<(Vec3, Vec3)> = match kind {
        NormalKind::Face => (0..m.num_triangles())
            .map(|t| {
                let [a, b, c] = m.corners(t);
                ((a + b + c) / 3.0, mesh.face_normals[t])
            })
            .collect(),
        // Flat and analytic frames keep no vertex normals: average them here.
        NormalKind::Vertex if mesh.vertex_normals.is_empty() => {
            let averaged = normals::vertex_normals(m, &mesh.face_normals);
            m.positions.iter().copied().zip(averaged).collect()
        }
        NormalKind::Vertex => m
            .positions
            .iter()
            .copied()
            .zip(mesh.vertex_normals.iter().copied())
            .collect(),
    };
    for (base, normal) in arrows {
        let (from, to) = (camera.project(base), camera.project(base + length * normal));
        arrow(pixmap, from, to, width, INK);
    }
}

/// An arrow from `from` to `to` (pixels): a shaft and a filled head, outlined. Arrows shorter than
/// their own head show as a dot, the end-on view of a vector pointing at the viewer.
pub fn arrow(pixmap: &mut impl Canvas, from: Vec2, to: Vec2, width: f32, ink: Color) {
    let delta = to - from;
    let head = (3.5 * width).max(4.0);
    let mut builder = PathBuilder::new();
    if delta.length() < head {
        builder.push_circle(to.x, to.y, 0.9 * width);
        if let Some(path) = builder.finish() {
            stroke_twice(pixmap, &path, 0.5 * width, ink);
        }
        return;
    }
    let dir = delta / delta.length();
    let side = dir.perp() * (0.5 * head);
    let neck = to - dir * head;
    builder.move_to(from.x, from.y);
    builder.line_to(neck.x, neck.y);
    let Some(shaft) = builder.finish() else {
        return;
    };
    let mut builder = PathBuilder::new();
    let [l, r] = [neck + side, neck - side];
    builder.move_to(to.x, to.y);
    builder.line_to(l.x, l.y);
    builder.line_to(r.x, r.y);
    builder.close();
    let Some(tip) = builder.finish() else { return };
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    let head_outline = Stroke {
        width: 2.0,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    paint.set_color(outline());
    pixmap.stroke_path(&tip, &paint, &head_outline, Transform::identity(), None);
    stroke_twice(pixmap, &shaft, width, ink);
    paint.set_color(ink);
    pixmap.fill_path(&tip, &paint, FillRule::Winding, Transform::identity(), None);
}
