//! What each mesh-based mode computes per region and per pixel, apart from which pixels a region
//! covers (`per_pixel`) and how the work is split ([`draw`](super::draw)).

use std::ops::Range;

use glam::{Vec2, Vec3};

use super::Region;
use super::per_pixel::Planes;
use crate::scene::Camera;
use crate::shading::Shader;
use crate::triangulate::Mesh;

/// One shading mode as the per-pixel pass runs it: a setup once per region, then a colour per
/// covered pixel.
pub trait PixelProgram: Sync {
    /// What a region computes once: its colour, or its attribute planes.
    type Setup;
    /// The region's setup, or `None` if it covers nothing (degenerate).
    fn setup(&self, region: &Region) -> Option<Self::Setup>;
    /// The colour at pixel (i, j), before clamping and quantisation.
    fn colour(&self, setup: &Self::Setup, i: u32, j: u32) -> Vec3;
    /// The 8-bit colour written at pixel (i, j).
    fn pixel(&self, setup: &Self::Setup, i: u32, j: u32) -> [u8; 3];
    /// Writes the opaque RGBA pixels of row j at the `columns` into `pixels` (4 bytes each): by
    /// default [`PixelProgram::pixel`] for each; a program may hoist what the row shares.
    #[inline]
    fn fill_span(&self, setup: &Self::Setup, j: u32, columns: Range<u32>, pixels: &mut [u8]) {
        for (i, pixel) in columns.zip(pixels.chunks_exact_mut(4)) {
            let [r, g, b] = self.pixel(setup, i, j);
            pixel.copy_from_slice(&[r, g, b, 255]);
        }
    }
}

/// Writes `colour(x)` for each pixel of a span, x the pixel centre's column coordinate, encoded
/// by `shader`.
#[inline(always)]
fn write_span(
    shader: &Shader,
    columns: Range<u32>,
    pixels: &mut [u8],
    mut colour: impl FnMut(u32, f32) -> Vec3,
) {
    for (i, pixel) in columns.zip(pixels.chunks_exact_mut(4)) {
        let [r, g, b] = shader.encode(colour(i, i as f32 + 0.5));
        pixel.copy_from_slice(&[r, g, b, 255]);
    }
}

/// The pixel centre in screen coordinates, where the planes are evaluated.
#[inline]
fn centre(i: u32, j: u32) -> Vec2 {
    Vec2::new(i as f32 + 0.5, j as f32 + 0.5)
}

/// Flat shading: every pixel of a triangle (and its skirt) gets the triangle's colour, encoded
/// once per triangle.
pub struct FlatProgram<'a> {
    colours: &'a [Vec3],
    encoded: Vec<[u8; 3]>,
}

/// Flat shading's colour per triangle: lit at its centroid with its face normal.
pub fn flat_colours(mesh: &Mesh, face_normals: &[Vec3], shader: &Shader) -> Vec<Vec3> {
    (0..mesh.num_triangles())
        .map(|t| {
            let [a, b, c] = mesh.corners(t);
            shader.shade((a + b + c) / 3.0, face_normals[t])
        })
        .collect()
}

/// Gouraud shading's colour per vertex: lit there with its averaged normal.
pub fn gouraud_colours(mesh: &Mesh, vertex_normals: &[Vec3], shader: &Shader) -> Vec<Vec3> {
    mesh.positions
        .iter()
        .zip(vertex_normals)
        .map(|(p, n)| shader.shade(*p, *n))
        .collect()
}

impl<'a> FlatProgram<'a> {
    /// The program for one unclamped colour per triangle.
    pub fn new(colours: &'a [Vec3], shader: &Shader) -> Self {
        let encoded = colours.iter().map(|&c| shader.encode(c)).collect();
        FlatProgram { colours, encoded }
    }
}

impl PixelProgram for FlatProgram<'_> {
    type Setup = usize;
    #[inline]
    fn setup(&self, region: &Region) -> Option<usize> {
        Some(region.triangle)
    }
    #[inline(always)] // returning a Vec3 through memory would stall on store forwarding
    fn colour(&self, &triangle: &usize, _: u32, _: u32) -> Vec3 {
        self.colours[triangle]
    }
    #[inline]
    fn pixel(&self, &triangle: &usize, _: u32, _: u32) -> [u8; 3] {
        self.encoded[triangle]
    }
}

/// Gouraud shading: the vertices' colours (before clamping) interpolated across each triangle.
pub struct GouraudProgram<'a> {
    /// One lit colour per mesh vertex, unclamped.
    pub vertex_colours: &'a [Vec3],
    /// Clamps and encodes the interpolated colour.
    pub shader: &'a Shader,
}

impl PixelProgram for GouraudProgram<'_> {
    type Setup = Planes<3>;
    #[inline]
    fn setup(&self, region: &Region) -> Option<Planes<3>> {
        let values = region
            .carriers
            .map(|v| self.vertex_colours[v as usize].to_array());
        Planes::new(region.corners, values)
    }
    #[inline(always)] // returning a Vec3 through memory would stall on store forwarding
    fn colour(&self, planes: &Planes<3>, i: u32, j: u32) -> Vec3 {
        Vec3::from_array(planes.at(centre(i, j)))
    }
    #[inline]
    fn pixel(&self, planes: &Planes<3>, i: u32, j: u32) -> [u8; 3] {
        self.shader.encode(self.colour(planes, i, j))
    }
    #[inline]
    fn fill_span(&self, planes: &Planes<3>, j: u32, columns: Range<u32>, pixels: &mut [u8]) {
        let row = planes.row(j as f32 + 0.5);
        write_span(self.shader, columns, pixels, |_, x| {
            Vec3::from_array(row.at(x))
        });
    }
}

/// Phong shading: the vertex normals (and depth) interpolated, renormalised and lit per pixel.
pub struct PhongProgram<'a> {
    /// The framing, for the surface point seen at a pixel.
    pub camera: Camera,
    /// The mesh, for its vertices' depths.
    pub mesh: &'a Mesh,
    /// One averaged unit normal per mesh vertex.
    pub vertex_normals: &'a [Vec3],
    /// The lighting.
    pub shader: &'a Shader,
}

impl PixelProgram for PhongProgram<'_> {
    type Setup = Planes<4>;
    #[inline]
    fn setup(&self, region: &Region) -> Option<Planes<4>> {
        let values = region.carriers.map(|v| {
            let n = self.vertex_normals[v as usize];
            [n.x, n.y, n.z, self.mesh.positions[v as usize].z]
        });
        Planes::new(region.corners, values)
    }
    #[inline(always)] // returning a Vec3 through memory would stall on store forwarding
    fn colour(&self, planes: &Planes<4>, i: u32, j: u32) -> Vec3 {
        self.lit(self.shader, planes.at(centre(i, j)), i, j)
    }
    #[inline]
    fn pixel(&self, planes: &Planes<4>, i: u32, j: u32) -> [u8; 3] {
        self.shader.encode(self.colour(planes, i, j))
    }
    #[inline]
    fn fill_span(&self, planes: &Planes<4>, j: u32, columns: Range<u32>, pixels: &mut [u8]) {
        // Whether the surface point is needed is asked once per span, not per pixel.
        let (shader, row) = (self.shader, planes.row(j as f32 + 0.5));
        if shader.needs_position() {
            write_span(shader, columns, pixels, |i, x| {
                self.lit(shader, row.at(x), i, j)
            });
        } else {
            write_span(shader, columns, pixels, |_, x| {
                let [nx, ny, nz, _] = row.at(x);
                shader.shade(Vec3::ZERO, unit(Vec3::new(nx, ny, nz)))
            });
        }
    }
}

/// The interpolated normal renormalised (Z if it has no length, which interpolating the unit
/// normals of one triangle cannot give): one square root and one division.
#[inline(always)]
fn unit(normal: Vec3) -> Vec3 {
    let length_squared = normal.length_squared();
    if length_squared > 0.0 {
        normal * (1.0 / length_squared.sqrt())
    } else {
        Vec3::Z
    }
}

impl PhongProgram<'_> {
    /// The lit colour at pixel (i, j) from the interpolated normal and depth there.
    #[inline(always)]
    fn lit(&self, shader: &Shader, [nx, ny, nz, z]: [f32; 4], i: u32, j: u32) -> Vec3 {
        let normal = unit(Vec3::new(nx, ny, nz));
        // The surface point matters only to a viewer at a finite distance or a positioned light.
        let position = if shader.needs_position() {
            self.camera.pixel_centre(i, j).extend(z)
        } else {
            Vec3::ZERO
        };
        shader.shade(position, normal)
    }
}
