//! From shaded meshes to pixels.
//!
//! Every mode draws opaque colours into a colour pixmap without anti-aliasing, so neighbouring
//! triangles can neither leave a crack nor blend twice along their shared edge. The silhouette is
//! anti-aliased once, at the end, by compositing that pixmap over the background through a
//! coverage mask of the outline ([`silhouette_mask`], [`disc_mask`]), drawn by tiny-skia.
//!
//! Pixels the mask only partly covers may have their centre just outside the mesh. So that they
//! still get the colour of the surface they touch, each silhouette edge gets a thin *skirt*
//! beyond it: a quad reaching [`SKIRT_PIXELS`] outward, coloured with its triangle's colour
//! (flat) or with the edge's attributes carried radially outward (Gouraud, Phong). Skirts lie between rays
//! from the centre, so they tile the fringe without overlapping each other.

pub mod per_pixel;

use glam::{Vec2, Vec3};
use tiny_skia::{FillRule, Mask, Paint, PathBuilder, Pixmap, Transform};

use crate::Error;
use crate::scene::{Background, Camera};
use crate::shading::{Shader, analytic_sphere_normal};
use crate::triangulate::Mesh;
use per_pixel::{Planes, Target, fill_triangle};

/// How far the skirts reach beyond the silhouette, in pixels: more than the anti-aliasing fringe.
pub const SKIRT_PIXELS: f32 = 1.5;

/// A new, fully transparent image of the camera's size.
pub fn new_pixmap(camera: Camera) -> Result<Pixmap, Error> {
    Pixmap::new(camera.size, camera.size)
        .ok_or_else(|| Error::invalid("size", camera.size, "the image could not be allocated"))
}

fn target(pixmap: &mut Pixmap) -> Target<'_> {
    let (width, height) = (pixmap.width(), pixmap.height());
    Target {
        data: pixmap.data_mut(),
        width,
        height,
    }
}

/// The triangles' corners in screen pixels.
fn screen_corners(camera: Camera, mesh: &Mesh, t: usize) -> [Vec2; 3] {
    mesh.corners(t).map(|p| camera.project(p))
}

/// The skirt beyond each silhouette edge, as two screen triangles, with the mesh triangle it
/// continues and, for each of the skirt triangle's corners, the mesh vertex whose attributes it
/// carries: the outer corners copy their edge vertex, so attributes run radially outward unchanged
/// (extrapolating a sliver's gradient would overshoot).
fn skirts(camera: Camera, mesh: &Mesh) -> impl Iterator<Item = ([Vec2; 3], usize, [u32; 3])> + '_ {
    let reach = 1.0 + SKIRT_PIXELS / camera.scale();
    mesh.silhouette.iter().flat_map(move |edge| {
        let [va, vb] = edge.vertices;
        let [a, b] = edge.vertices.map(|v| mesh.positions[v as usize]);
        let (a_out, b_out) = (a * reach, b * reach);
        let [a, b, a_out, b_out] = [a, b, a_out, b_out].map(|p| camera.project(p));
        let t = edge.triangle as usize;
        [
            ([a, b, b_out], t, [va, vb, vb]),
            ([a, b_out, a_out], t, [va, vb, va]),
        ]
    })
}

/// Every region the per-pixel pass fills: each triangle with its own corners, then the skirts.
/// Yields the screen triangle and the mesh vertex whose attributes each corner carries.
fn regions(camera: Camera, mesh: &Mesh) -> impl Iterator<Item = ([Vec2; 3], usize, [u32; 3])> + '_ {
    (0..mesh.num_triangles())
        .map(move |t| (screen_corners(camera, mesh, t), t, mesh.triangles[t]))
        .chain(skirts(camera, mesh))
}

/// Flat shading: one tiny-skia path fill per triangle, in that triangle's colour.
pub fn draw_flat(pixmap: &mut Pixmap, camera: Camera, mesh: &Mesh, colours: &[[u8; 3]]) {
    let mut paint = Paint {
        anti_alias: false,
        ..Paint::default()
    };
    let mut builder = PathBuilder::new();
    for (corners, t, _) in regions(camera, mesh) {
        builder.move_to(corners[0].x, corners[0].y);
        builder.line_to(corners[1].x, corners[1].y);
        builder.line_to(corners[2].x, corners[2].y);
        builder.close();
        let Some(path) = builder.finish() else {
            builder = PathBuilder::new();
            continue;
        };
        let [r, g, b] = colours[t];
        paint.set_color_rgba8(r, g, b, 255);
        pixmap.fill_path(
            &path,
            &paint,
            FillRule::Winding,
            Transform::identity(),
            None,
        );
        builder = path.clear();
    }
}

/// Gouraud shading: colours computed at the vertices (before clamping) and interpolated across
/// each triangle, then clamped and encoded per pixel.
pub fn draw_gouraud(
    pixmap: &mut Pixmap,
    camera: Camera,
    mesh: &Mesh,
    vertex_colours: &[Vec3],
    shader: &Shader,
) {
    let mut target = target(pixmap);
    let rows = 0..camera.size;
    for (region, _, carriers) in regions(camera, mesh) {
        let values = carriers.map(|v| vertex_colours[v as usize].to_array());
        let Some(planes) = Planes::new(region, values) else {
            continue;
        };
        fill_triangle(&mut target, region, rows.clone(), |i, j| {
            let p = Vec2::new(i as f32 + 0.5, j as f32 + 0.5);
            shader.encode(Vec3::from_array(planes.at(p)))
        });
    }
}

/// Phong shading: the averaged vertex normals (and the depth) interpolated across each triangle,
/// renormalised, and lit per pixel.
pub fn draw_phong(
    pixmap: &mut Pixmap,
    camera: Camera,
    mesh: &Mesh,
    vertex_normals: &[Vec3],
    shader: &Shader,
) {
    let mut target = target(pixmap);
    let rows = 0..camera.size;
    for (region, _, carriers) in regions(camera, mesh) {
        let values = carriers.map(|v| {
            let n = vertex_normals[v as usize];
            [n.x, n.y, n.z, mesh.positions[v as usize].z]
        });
        let Some(planes) = Planes::new(region, values) else {
            continue;
        };
        fill_triangle(&mut target, region, rows.clone(), |i, j| {
            let [nx, ny, nz, z] = planes.at(Vec2::new(i as f32 + 0.5, j as f32 + 0.5));
            let normal = Vec3::new(nx, ny, nz).normalize_or(Vec3::Z);
            let position = camera.pixel_centre(i, j).extend(z);
            shader.encode(shader.shade(position, normal))
        });
    }
}

/// The analytic reference: the exact sphere normal at every pixel the disc's mask touches.
pub fn draw_analytic(pixmap: &mut Pixmap, camera: Camera, mask: &Mask, shader: &Shader) {
    let width = pixmap.width();
    let coverage = mask.data();
    for (index, pixel) in pixmap.data_mut().chunks_exact_mut(4).enumerate() {
        if coverage[index] == 0 {
            continue;
        }
        let (i, j) = (index as u32 % width, index as u32 / width);
        let xy = camera.pixel_centre(i, j);
        let normal = analytic_sphere_normal(xy);
        let position = normal; // on the unit sphere, the point is its own normal
        let [r, g, b] = shader.encode(shader.shade(position, normal));
        pixel.copy_from_slice(&[r, g, b, 255]);
    }
}

/// Anti-aliased coverage of the mesh's outline, the polygon of its silhouette edges.
pub fn silhouette_mask(camera: Camera, mesh: &Mesh) -> Result<Mask, Error> {
    let next: std::collections::HashMap<u32, u32> = mesh
        .silhouette
        .iter()
        .map(|e| (e.vertices[0], e.vertices[1]))
        .collect();
    let first = mesh.silhouette.first().map(|e| e.vertices[0]).unwrap_or(0);
    let mut builder = PathBuilder::new();
    let start = camera.project(mesh.positions[first as usize]);
    builder.move_to(start.x, start.y);
    let mut at = next.get(&first).copied();
    while let Some(v) = at.filter(|&v| v != first) {
        let p = camera.project(mesh.positions[v as usize]);
        builder.line_to(p.x, p.y);
        at = next.get(&v).copied();
    }
    builder.close();
    mask_of(camera, builder)
}

/// Anti-aliased coverage of the sphere's exact silhouette, the circle of radius 0.45·size.
pub fn disc_mask(camera: Camera) -> Result<Mask, Error> {
    let centre = 0.5 * camera.size as f32;
    let mut builder = PathBuilder::new();
    builder.push_circle(centre, centre, camera.scale());
    mask_of(camera, builder)
}

fn mask_of(camera: Camera, builder: PathBuilder) -> Result<Mask, Error> {
    let mut mask = Mask::new(camera.size, camera.size)
        .ok_or_else(|| Error::invalid("size", camera.size, "the mask could not be allocated"))?;
    if let Some(path) = builder.finish() {
        mask.fill_path(&path, FillRule::Winding, true, Transform::identity());
    }
    Ok(mask)
}

/// Puts the opaque shaded colours over the background through the silhouette's coverage, in
/// place: out = background·(1 − coverage) + colour·coverage (premultiplied for transparency).
pub fn composite(pixmap: &mut Pixmap, mask: &Mask, background: Background) {
    let coverage = mask.data();
    let bg = match background {
        Background::Colour(c) => Some(
            (255.0 * c.clamp(Vec3::ZERO, Vec3::ONE))
                .round()
                .to_array()
                .map(|v| v as u32),
        ),
        Background::Transparent => None,
    };
    for (pixel, &m) in pixmap.data_mut().chunks_exact_mut(4).zip(coverage) {
        let m = m as u32;
        let mix = |c: u8, b: u32| ((c as u32 * m + b * (255 - m) + 127) / 255) as u8;
        match bg {
            Some([r, g, b]) => {
                let out = [mix(pixel[0], r), mix(pixel[1], g), mix(pixel[2], b), 255];
                pixel.copy_from_slice(&out);
            }
            None => {
                let out = [
                    mix(pixel[0], 0),
                    mix(pixel[1], 0),
                    mix(pixel[2], 0),
                    m as u8,
                ];
                pixel.copy_from_slice(&out);
            }
        }
    }
}
