//! What each mesh-based mode computes per region and per pixel, apart from which pixels a region
//! covers (`per_pixel`) and how the work is split ([`draw`](super::draw)).

use std::ops::Range;

use glam::{Vec2, Vec3};

use super::Region;
use super::per_pixel::Planes;
use crate::scene::Camera;
use crate::shading::Shader;
use crate::shading::lanes::{Lane, Vector};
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
    /// [`PixelProgram::fill_span`] on the instruction set `simd`, for a pass that chose it once
    /// for a whole band ([`super::draw`]): the same bytes. By default the plain span fill; a
    /// program that shades several pixels at once runs them on `simd` here rather than choosing
    /// the instruction set again for every span.
    #[inline(always)]
    fn fill_span_in<S: pulp::Simd>(
        &self,
        simd: S,
        setup: &Self::Setup,
        j: u32,
        columns: Range<u32>,
        pixels: &mut [u8],
    ) {
        let _ = simd;
        self.fill_span(setup, j, columns, pixels)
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

/// A mode whose colour at a pixel depends on three attributes interpolated there and on nothing
/// else (Gouraud; Phong under the lecture's one light seen from afar): a band of it can first be
/// rasterised into a buffer of those attributes, then shaded whole rows at a time
/// ([`super::rows`]).
pub trait Attributes: Sync {
    /// The shader that encodes the colours.
    fn shader(&self) -> &Shader;
    /// The region's planes of the three attributes, or `None` if it is degenerate.
    fn planes(&self, region: &Region) -> Option<Planes<3>>;
    /// The unclamped colour from the attributes interpolated at a pixel, for one pixel (`Vec3`)
    /// or several at once ([`lanes`](crate::shading::lanes)).
    fn colour_of<V: Vector>(&self, attributes: [V::Lane; 3]) -> V;
}

impl Attributes for GouraudProgram<'_> {
    fn shader(&self) -> &Shader {
        self.shader
    }
    #[inline]
    fn planes(&self, region: &Region) -> Option<Planes<3>> {
        self.setup(region)
    }
    #[inline(always)]
    fn colour_of<V: Vector>(&self, [r, g, b]: [V::Lane; 3]) -> V {
        V::from_lanes(r, g, b)
    }
}

/// Phong shading under the lecture's one directional light seen from afar
/// ([`Shader::one_light_from_afar`]): the colour depends on the interpolated normal only.
pub struct PhongFromAfar<'a>(pub &'a PhongProgram<'a>);

impl Attributes for PhongFromAfar<'_> {
    fn shader(&self) -> &Shader {
        self.0.shader
    }
    #[inline]
    fn planes(&self, region: &Region) -> Option<Planes<3>> {
        let normal = |k: usize| self.0.vertex_normals[region.carriers[k] as usize].to_array();
        Planes::new(region.corners, [normal(0), normal(1), normal(2)])
    }
    #[inline(always)]
    fn colour_of<V: Vector>(&self, normal: [V::Lane; 3]) -> V {
        lit_from_afar(self.0.shader, normal)
    }
}

/// The interpolated normal's components renormalised and lit by the one light seen from afar.
#[inline(always)]
fn lit_from_afar<V: Vector>(shader: &Shader, [nx, ny, nz]: [V::Lane; 3]) -> V {
    let normal = unit(V::from_lanes(nx, ny, nz));
    shader.lit_by_one_light(normal, normal.splat(shader.view_dir))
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
    /// One colour for the whole span: its four bytes repeated.
    #[inline]
    fn fill_span(&self, &triangle: &usize, _: u32, _: Range<u32>, pixels: &mut [u8]) {
        let [r, g, b] = self.encoded[triangle];
        fill_words(pixels, u32::from_le_bytes([r, g, b, 255]));
    }
    /// The span's pixels written a vector of lanes at a time, the last vector ending at the
    /// span's end and overlapping the one before it (every pixel is the same), and a span
    /// shorter than a vector by two overlapping pieces of half, a quarter, … of it, as `memset`
    /// does: most spans are a few pixels, which `fill`'s loop wrote one store and one branch a
    /// pixel.
    #[inline(always)]
    fn fill_span_in<S: pulp::Simd>(
        &self,
        simd: S,
        &triangle: &usize,
        _: u32,
        _: Range<u32>,
        pixels: &mut [u8],
    ) {
        let [r, g, b] = self.encoded[triangle];
        let word = u32::from_ne_bytes([r, g, b, 255]);
        let vector = simd.splat_u32s(word);
        let bytes: &[u8] = pulp::bytemuck::cast_slice(std::slice::from_ref(&vector));
        let (n, width) = (pixels.len(), bytes.len());
        if n >= width {
            let mut at = 0;
            while at + width <= n {
                pixels[at..at + width].copy_from_slice(bytes);
                at += width;
            }
            if at < n {
                pixels[n - width..].copy_from_slice(bytes);
            }
            return;
        }
        // Pieces of a constant size each (a loop over the sizes was compiled into `memcpy`
        // calls); `width` is the instruction set's, so only its own cases remain. `N` is in
        // bytes: N ≤ n < 2·N, the two pieces at the start and ending at the end.
        #[inline(always)]
        fn byte_ends<const N: usize>(pixels: &mut [u8], bytes: &[u8]) {
            let n = pixels.len();
            pixels[..N].copy_from_slice(&bytes[..N]);
            pixels[n - N..].copy_from_slice(&bytes[..N]);
        }
        if width >= 64 && n >= 32 {
            byte_ends::<32>(pixels, bytes)
        } else if width >= 32 && n >= 16 {
            byte_ends::<16>(pixels, bytes)
        } else if width >= 16 && n >= 8 {
            byte_ends::<8>(pixels, bytes)
        } else if n >= 4 {
            byte_ends::<4>(pixels, bytes)
        }
    }
}

/// Fills RGBA `pixels` with one pixel's four bytes, `word` in little-endian order: as 32-bit
/// stores where the bytes are aligned for them (a pixmap's always are), not four byte stores a
/// pixel, which is what the compiler made of a byte-array copy.
#[inline]
fn fill_words(pixels: &mut [u8], word: u32) {
    match pulp::bytemuck::try_cast_slice_mut::<u8, u32>(pixels) {
        Ok(words) => words.fill(u32::from_ne_bytes(word.to_le_bytes())),
        Err(_) => {
            for pixel in pixels.as_chunks_mut::<4>().0 {
                *pixel = word.to_le_bytes();
            }
        }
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
        // The buffered rows' colour ([`Attributes::colour_of`]) for one pixel at a time.
        let row = planes.row(j as f32 + 0.5);
        write_span(self.shader, columns, pixels, |_, x| {
            self.colour_of::<Vec3>(row.at(x))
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
        } else if shader.one_light_from_afar() {
            // As the buffered rows light it ([`PhongFromAfar`]), one pixel at a time.
            write_span(shader, columns, pixels, |_, x| {
                let [nx, ny, nz, _] = row.at(x);
                lit_from_afar::<Vec3>(shader, [nx, ny, nz])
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
/// normals of one triangle cannot give): one square root and one division, for one pixel
/// (`Vec3`) or several at once ([`lanes`](crate::shading::lanes)).
#[inline(always)]
fn unit<V: Vector>(normal: V) -> V {
    let length_squared = normal.dot(normal);
    let lane = length_squared;
    let scaled = normal * (lane.splat(1.0) / length_squared.sqrt());
    normal.select(
        length_squared.greater_than(lane.splat(0.0)),
        scaled,
        normal.splat(Vec3::Z),
    )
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    /// Runs `fill_span_in` on `simd` for a span of `len` pixels inside a row of 40 and returns
    /// the row.
    struct FillOn<'a> {
        program: &'a FlatProgram<'a>,
        start: usize,
        len: usize,
    }

    impl pulp::WithSimd for FillOn<'_> {
        type Output = Vec<u8>;
        fn with_simd<S: pulp::Simd>(self, simd: S) -> Vec<u8> {
            let mut row = vec![7u8; 4 * 40];
            let span = self.start as u32..(self.start + self.len) as u32;
            let pixels = &mut row[4 * self.start..4 * (self.start + self.len)];
            self.program.fill_span_in(simd, &0, 0, span, pixels);
            row
        }
    }

    #[test]
    fn a_flat_span_is_filled_exactly_on_every_instruction_set_at_every_length() {
        let shader = Shader::new(&Scene::default());
        let colours = [Vec3::new(0.2, 0.5, 0.9)];
        let program = FlatProgram::new(&colours, &shader);
        let [r, g, b] = program.encoded[0];
        for arch in crate::shading::lanes::every_instruction_set() {
            for start in [0, 3] {
                // Every length from none to past two vectors of the widest lanes (16).
                for len in 0..=(40 - start).min(35) {
                    let row = arch.dispatch(FillOn {
                        program: &program,
                        start,
                        len,
                    });
                    for (i, pixel) in row.chunks_exact(4).enumerate() {
                        let inside = (start..start + len).contains(&i);
                        let want = if inside { [r, g, b, 255] } else { [7; 4] };
                        assert_eq!(pixel, want, "{arch:?}: span {start}+{len}, pixel {i}");
                    }
                }
            }
        }
    }
}
