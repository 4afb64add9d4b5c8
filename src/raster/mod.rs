//! From shaded meshes to pixels.
//!
//! Every mode draws opaque colours into a colour pixmap without anti-aliasing, by the one
//! coverage rule of `per_pixel` (flat fills its covered spans with one colour, the others shade
//! them per pixel), so neighbouring triangles can neither leave a crack nor blend twice along
//! their shared edge, and every mode colours the same pixels for the same triangle. The silhouette is
//! anti-aliased once, at the end, by compositing that pixmap over the background through a
//! coverage mask of the outline ([`silhouette_mask`], [`disc_mask`]), drawn by tiny-skia.
//!
//! Pixels the mask only partly covers may have their centre just outside the mesh. So that they
//! still get the colour of the surface they touch, each silhouette edge gets a thin *skirt*
//! beyond it: a quad reaching [`SKIRT_PIXELS`] outward, coloured with its triangle's colour
//! (flat) or with the edge's attributes carried radially outward (Gouraud, Phong). Skirts lie between rays
//! from the centre, so they tile the fringe without overlapping each other.

pub mod depth;
pub mod modes;
pub(crate) mod per_pixel;
mod rows;
pub mod surface;

use glam::{Vec2, Vec3};
use rayon::prelude::*;
use tiny_skia::{FillRule, Mask, PathBuilder, Pixmap, Transform};

use crate::Error;
use crate::scene::{Background, Camera};
use crate::shading::Shader;
use crate::triangulate::Mesh;
pub use modes::{
    FlatProgram, GouraudProgram, PhongProgram, PixelProgram, flat_colours, gouraud_colours,
};
use per_pixel::Target;
pub use per_pixel::covered_pixels;

/// How far the skirts reach beyond the silhouette, in pixels: more than the anti-aliasing fringe.
pub const SKIRT_PIXELS: f32 = 1.5;

/// Rows per band of the parallel passes for an image `width` × `height` pixels. Bands, not
/// threads, divide the work, and every pixel's colour depends only on its own position and
/// triangle, so the image is the same byte for byte on any number of threads (and with any
/// bands: the rows depend on the image's size only, to keep the bytes the same anyway).
///
/// Every region reaching into a band is set up again there (its edges' walks, its planes), so
/// taller bands set up fewer regions twice: at 1024 px and 6,400 vertices a region is about
/// eight rows tall, and 64-row bands against 32 measured faster in two runs of 10 and 12 rounds
/// (flat 1.14× / 1.09×, Gouraud 1.05× / 1.01×, Phong 1.01× / 1.07×). A band's buffers of the
/// buffered rows (16 bytes a pixel) are kept to about two megabytes ([`BAND_PIXELS`]), so wider
/// images get lower bands (peak memory at 4096 px as with 32 rows), and an image has at least
/// [`MIN_BANDS`] bands, so two threads still share small images evenly.
fn band_rows(width: u32, height: u32) -> u32 {
    let by_buffer = BAND_PIXELS / width.max(1);
    let by_count = height / MIN_BANDS;
    by_buffer.min(by_count).clamp(MIN_BAND_ROWS, MAX_BAND_ROWS)
}

/// The most pixels a band holds, unless [`MIN_BAND_ROWS`] rows hold more: 64 rows of 2048.
const BAND_PIXELS: u32 = 1 << 17;
/// The fewest bands an image is cut into, unless its bands would be lower than
/// [`MIN_BAND_ROWS`].
const MIN_BANDS: u32 = 16;
/// The lowest and the tallest bands.
const MIN_BAND_ROWS: u32 = 8;
const MAX_BAND_ROWS: u32 = 64;

/// A new, fully transparent image of the camera's size.
pub fn new_pixmap(camera: Camera) -> Result<Pixmap, Error> {
    try_pixmap(camera.size, camera.size, "panel")
}

/// A new, fully transparent `width`×`height` image, or [`Error::OutOfMemory`] naming `what`
/// (`panel`, `figure`) when its buffer cannot be allocated. `Pixmap::new` aborts the process on
/// a failed allocation; this allocates the buffer fallibly ([`zeroed_buffer`]).
pub fn try_pixmap(width: u32, height: u32, what: &'static str) -> Result<Pixmap, Error> {
    let (size, data) = zeroed_buffer(width, height, 4, what)?;
    Pixmap::from_vec(data, size).ok_or_else(|| Error::out_of_memory(what, width, height))
}

/// A new, empty `width`×`height` coverage mask, or [`Error::OutOfMemory`] naming `what` (`mask`,
/// `clip mask`): as [`try_pixmap`], one byte per pixel allocated fallibly (`Mask::new` aborts the
/// process on a failed allocation).
pub fn try_mask(width: u32, height: u32, what: &'static str) -> Result<Mask, Error> {
    let (size, data) = zeroed_buffer(width, height, 1, what)?;
    Mask::from_vec(data, size).ok_or_else(|| Error::out_of_memory(what, width, height))
}

/// The size and the zero bytes of a `width`×`height` buffer of `bytes_per_pixel` bytes a pixel,
/// allocated fallibly ([`Error::OutOfMemory`] naming `what` when they cannot be), each page
/// written once by whichever thread of the current rayon pool takes its chunk.
///
/// The kernel maps a fresh buffer's pages at their first touch, a page fault each: about 2.5 µs
/// a page on this project's VM (system time over faults), and 4,096 pages for the 16 MiB image
/// at 2048 px. Written by one `resize`, they were all faulted in on one thread while the other
/// core, done with the outline mask, waited for the image. Allocated zeroed (`calloc`: fresh
/// `mmap`'d pages are zero already; memory reused from the heap is cleared by `calloc` itself),
/// the buffer is initialised without `unsafe`, and for a fresh allocation without a pass over
/// it; its zeros are then written here in parallel, so each page is faulted in once, by a
/// write, on whichever thread is free. Left to fault in during the passes (`calloc` alone), the
/// 2048 px Phong render took 1,290 more faults (a page first read maps the shared zero page and
/// faults again when written) and, on two threads, 2–2.8 times the system time.
fn zeroed_buffer(
    width: u32,
    height: u32,
    bytes_per_pixel: usize,
    what: &'static str,
) -> Result<(tiny_skia::IntSize, Vec<u8>), Error> {
    let out_of_memory = || Error::out_of_memory(what, width, height);
    let size = tiny_skia::IntSize::from_wh(width, height).ok_or_else(out_of_memory)?;
    let length = (width as usize)
        .checked_mul(height as usize)
        .and_then(|n| n.checked_mul(bytes_per_pixel))
        .ok_or_else(out_of_memory)?;
    let zeroed = bytemuck::allocation::try_zeroed_slice_box(length).map_err(|_| out_of_memory())?;
    let mut data = Vec::from(zeroed);
    data.par_chunks_mut(1 << 18).for_each(|chunk| chunk.fill(0));
    Ok((size, data))
}

/// One screen triangle the per-pixel pass fills: a mesh triangle, or half a skirt beyond a
/// silhouette edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Region {
    /// Corners in screen pixels.
    pub corners: [Vec2; 3],
    /// The mesh triangle whose colour or attributes it shows.
    pub triangle: usize,
    /// For each corner, the mesh vertex whose attributes it carries.
    pub carriers: [u32; 3],
}

/// Every region the per-pixel pass fills: each triangle with its own corners, then the skirts.
///
/// A skirt continues its triangle across a silhouette edge as two screen triangles; their outer
/// corners copy their edge vertex, so attributes run radially outward unchanged (extrapolating a
/// sliver's gradient would overshoot).
pub fn regions(camera: Camera, mesh: &Mesh) -> Vec<Region> {
    // Projected on every core (in order): before the first band, this runs alone.
    let mut regions = Vec::with_capacity(mesh.num_triangles() + 2 * mesh.silhouette.len());
    regions.par_extend((0..mesh.num_triangles()).into_par_iter().map(|t| Region {
        corners: mesh.corners(t).map(|p| camera.project(p)),
        triangle: t,
        carriers: mesh.triangles[t],
    }));
    let reach = 1.0 + SKIRT_PIXELS / camera.scale();
    let skirts = mesh.silhouette.iter().flat_map(|edge| {
        let [va, vb] = edge.vertices;
        let [a, b] = edge.vertices.map(|v| mesh.positions[v as usize]);
        let [a, b, a_out, b_out] = [a, b, a * reach, b * reach].map(|p| camera.project(p));
        let triangle = edge.triangle as usize;
        [
            ([a, b, b_out], [va, vb, vb]),
            ([a, b_out, a_out], [va, vb, va]),
        ]
        .map(|(corners, carriers)| Region {
            corners,
            triangle,
            carriers,
        })
    });
    regions.extend(skirts);
    regions
}

/// For each band of the pixmap's rows ([`band_rows`], as [`for_each_band`] draws them), the
/// regions that reach into it, in region order.
fn bin_by_band(regions: &[Region], pixmap: &Pixmap) -> Vec<Vec<u32>> {
    let height = pixmap.height();
    let band_rows = band_rows(pixmap.width(), height);
    let bands = height.div_ceil(band_rows) as usize;
    let limit = bands * band_rows as usize;
    // Each region's bands on every core, then the bins filled in region order.
    let reach: Vec<(usize, usize)> = regions
        .par_iter()
        .map(|region| {
            let (top, bottom) = region
                .corners
                .iter()
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(top, bottom), c| {
                    (top.min(c.y), bottom.max(c.y))
                });
            let (top, bottom) = rows_reached(top, bottom, limit);
            (
                (top / band_rows as usize).min(bands),
                (bottom / band_rows as usize + 1).min(bands),
            )
        })
        .collect();
    let mut bins = vec![Vec::new(); bands];
    for (index, &(first, end)) in reach.iter().enumerate() {
        for bin in &mut bins[first..end.max(first)] {
            bin.push(index as u32);
        }
    }
    bins
}

/// ⌊top⌋ and ⌈bottom⌉ of a region's extent in y, clamped to [0, `limit`] (NaN gives 0): by
/// truncation, as `floor` and `ceil` are library calls on x86-64's baseline (two a region).
/// `limit`, a band multiple of an image height (at most 32,768 rows), is exact in f32.
#[inline]
fn rows_reached(top: f32, bottom: f32, limit: usize) -> (usize, usize) {
    let (top, bottom) = (
        top.clamp(0.0, limit as f32),
        bottom.clamp(0.0, limit as f32),
    );
    let below = bottom as usize; // ⌊bottom⌋, bottom ≥ 0
    (top as usize, below + usize::from((below as f32) < bottom))
}

/// Runs `draw` on every band of the pixmap's rows ([`band_rows`]), in parallel on the current
/// rayon pool, one band a task.
///
/// Bands cost unequally (the highlight's bands take the specular lobe's `exp` and `ln`; the
/// top and bottom bands of a sphere are nearly empty), and rayon's adaptive split of an indexed
/// iterator gives each of two threads a few large runs of bands: timed band by band at 2048 px
/// (Phong, 6,400 vertices, two threads) one thread finished 4.5 ms before the other, a fifth of
/// the pass. One band a task (`with_max_len(1)`) keeps both busy to the end; a band's work
/// (0.1–1 ms) dwarfs a task's cost.
fn for_each_band(pixmap: &mut Pixmap, draw: impl Fn(usize, &mut Target<'_>) + Sync) {
    let (width, height) = (pixmap.width(), pixmap.height());
    let band_rows = band_rows(width, height);
    let band_bytes = 4 * (width * band_rows) as usize;
    pixmap
        .data_mut()
        .par_chunks_mut(band_bytes)
        .enumerate()
        .with_max_len(1)
        .for_each(|(band, data)| {
            let first = band as u32 * band_rows;
            let mut target = Target {
                data,
                width,
                rows: first..(first + band_rows).min(height),
            };
            draw(band, &mut target);
        });
}

/// Fills every region with the 8-bit colours a mode's [`PixelProgram`] gives, band by band in
/// parallel.
///
/// The instruction set is chosen once per band ([`crate::shading::lanes::several_lanes`]: the
/// plain per-pixel path where only one lane would run), not per span: entering code compiled for
/// it is a call that cannot be inlined, and most spans are a few pixels long.
pub fn draw<P: PixelProgram>(pixmap: &mut Pixmap, regions: &[Region], program: &P) {
    let bins = bin_by_band(regions, pixmap);
    let arch = crate::shading::lanes::several_lanes();
    for_each_band(pixmap, |band, target| {
        let pass = BandPass {
            regions,
            bin: &bins[band],
            program,
            target,
        };
        match arch {
            Some(arch) => arch.dispatch(pass),
            None => pass.run(None::<pulp::Scalar>),
        }
    });
}

/// One band of [`draw`]: its regions' spans filled, on one instruction set (`None`: the plain
/// per-pixel path, SIMD switched off).
struct BandPass<'a, 'b, P> {
    regions: &'a [Region],
    bin: &'a [u32],
    program: &'a P,
    target: &'a mut Target<'b>,
}

impl<P: PixelProgram> BandPass<'_, '_, P> {
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: Option<S>) {
        let (width, rows) = (self.target.width, self.target.rows.clone());
        for &index in self.bin {
            let region = &self.regions[index as usize];
            if let Some(setup) = self.program.setup(region) {
                let mut fill = FillSpans {
                    program: self.program,
                    setup: &setup,
                    simd,
                    data: &mut *self.target.data,
                    width,
                    first_row: rows.start,
                };
                per_pixel::visit_spans(region.corners, width, rows.clone(), &mut fill);
            }
        }
    }
}

/// Fills one region's spans with a program's colours, on one instruction set (`None`: the plain
/// per-pixel path).
struct FillSpans<'a, P: PixelProgram, S> {
    program: &'a P,
    setup: &'a P::Setup,
    simd: Option<S>,
    data: &'a mut [u8],
    width: u32,
    first_row: u32,
}

impl<P: PixelProgram, S: pulp::Simd> per_pixel::Spans for FillSpans<'_, P, S> {
    #[inline(always)]
    fn span(&mut self, j: u32, columns: std::ops::Range<u32>) {
        let start = 4 * ((j - self.first_row) * self.width + columns.start) as usize;
        let pixels = &mut self.data[start..start + 4 * columns.len()];
        match self.simd {
            Some(simd) => self
                .program
                .fill_span_in(simd, self.setup, j, columns, pixels),
            None => self.program.fill_span(self.setup, j, columns, pixels),
        }
    }
}

impl<P: PixelProgram> pulp::WithSimd for BandPass<'_, '_, P> {
    type Output = ();
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        self.run(Some(simd))
    }
}

/// The colours a [`PixelProgram`] gives before clamping and quantisation, one per pixel, row-major
/// (NaN where no region covers the pixel): for measuring errors in float. A buffer that cannot be
/// allocated is [`Error::OutOfMemory`] (a "measurement image", 12 bytes per pixel).
pub fn shade_float<P: PixelProgram>(
    camera: Camera,
    regions: &[Region],
    program: &P,
) -> Result<Vec<Vec3>, Error> {
    let size = camera.size;
    let mut out = float_image(camera)?;
    for region in regions {
        if let Some(setup) = program.setup(region) {
            covered_pixels(region.corners, size, 0..size, |i, j| {
                out[(j * size + i) as usize] = program.colour(&setup, i, j);
            });
        }
    }
    Ok(out)
}

/// A float image of the camera's size, every pixel NaN (not drawn), reserved fallibly: a buffer
/// that cannot be allocated is [`Error::OutOfMemory`] (a "measurement image", 12 bytes per
/// pixel).
fn float_image(camera: Camera) -> Result<Vec<Vec3>, Error> {
    let size = camera.size;
    let pixels = size as usize * size as usize;
    let mut out = Vec::new();
    out.try_reserve_exact(pixels)
        .map_err(|_| Error::out_of_memory("measurement", size, size))?;
    out.resize(pixels, Vec3::NAN);
    Ok(out)
}

/// Flat shading: one colour per triangle (unclamped, as [`Shader::shade`] gives it), encoded
/// once, the covered spans of the triangles and skirts filled with it.
pub fn draw_flat(
    pixmap: &mut Pixmap,
    camera: Camera,
    mesh: &Mesh,
    colours: &[Vec3],
    shader: &Shader,
) {
    draw(
        pixmap,
        &regions(camera, mesh),
        &FlatProgram::new(colours, shader),
    );
}

/// Flat shading of given regions, filled in the order given (later regions cover earlier ones
/// where they overlap, as the oblique view's back-to-front order needs), with its triangle's
/// colour from `colours`.
pub fn draw_flat_regions(
    pixmap: &mut Pixmap,
    regions: &[Region],
    colours: &[Vec3],
    shader: &Shader,
) {
    draw(pixmap, regions, &FlatProgram::new(colours, shader));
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
    let program = GouraudProgram {
        vertex_colours,
        shader,
    };
    // Through the buffered rows where there are several lanes, as Phong: span by span it had
    // measured faster until session 18 (12.7–13.0 ms against 11.6 on Zen 3 and AVX2, the buffer's
    // memory traffic costing more than the lerp it saves); since the rows pass blends short spans
    // and partly covered groups, the rows measured faster on AVX-512 (3.80 → 3.21 ms, 1.19×, 11 of
    // 12 rounds, 1024 px, one thread) and on AVX2 (1.06×). The one-lane backend stays span by span.
    draw_buffered_or_spans(pixmap, &regions(camera, mesh), Some(&program), &program);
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
    let program = PhongProgram {
        camera,
        mesh,
        vertex_normals,
        shader,
    };
    let from_afar = modes::PhongFromAfar(&program);
    let buffered = shader.one_light_from_afar().then_some(&from_afar);
    draw_buffered_or_spans(pixmap, &regions(camera, mesh), buffered, &program);
}

/// Fills the regions through the buffered rows ([`rows::draw_rows`], with `buffered`'s
/// attributes) where the instruction set has several lanes and the mode has such a program,
/// else span by span with `program` (the same bytes either way).
fn draw_buffered_or_spans<A: modes::Attributes, P: PixelProgram>(
    pixmap: &mut Pixmap,
    regions: &[Region],
    buffered: Option<&A>,
    program: &P,
) {
    match (crate::shading::lanes::several_lanes(), buffered) {
        (Some(arch), Some(buffered)) => rows::draw_rows(pixmap, regions, buffered, arch),
        _ => draw(pixmap, regions, program),
    }
}

/// Anti-aliased coverage of the mesh's outline, the polygon of its silhouette edges.
pub fn silhouette_mask(camera: Camera, mesh: &Mesh) -> Result<Mask, Error> {
    let mut builder = PathBuilder::new();
    let outline = mesh.silhouette_loop();
    if let Some((first, rest)) = outline.split_first() {
        let start = camera.project(mesh.positions[*first as usize]);
        builder.move_to(start.x, start.y);
        for &v in rest {
            let p = camera.project(mesh.positions[v as usize]);
            builder.line_to(p.x, p.y);
        }
        builder.close();
    }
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
    let mut mask = try_mask(camera.size, camera.size, "mask")?;
    if let Some(path) = builder.finish() {
        mask.fill_path(&path, FillRule::Winding, true, Transform::identity());
    }
    Ok(mask)
}

/// Puts the opaque shaded colours over the background through the silhouette's coverage, in
/// place: out = background·(1 − coverage) + colour·coverage (premultiplied for transparency).
///
/// Each byte is round((c·m + b·(255 − m)) / 255) with m the coverage, computed exactly without a
/// division as (t + (t >> 8)) >> 8 for t = c·m + b·(255 − m) + 128 (equal to ⌊(x + 127)/255⌋ for
/// every x ≤ 255², checked in the tests). The alpha byte is the same mix of 255 over the
/// background's alpha (255 opaque, 0 transparent): 255, or m. One formula for every pixel, so
/// fully covered (c stands) and uncovered (b) pixels need no branch and the loop vectorises.
pub fn composite(pixmap: &mut Pixmap, mask: &Mask, background: Background) {
    let [r, g, b] = background.rgb8().unwrap_or_default();
    let under = [r, g, b, if background.rgb8().is_some() { 255 } else { 0 }].map(u16::from);
    let row_bytes = 4 * pixmap.width() as usize;
    pixmap
        .data_mut()
        .par_chunks_mut(row_bytes)
        .zip(mask.data().par_chunks(row_bytes / 4))
        .for_each(|(row, coverage)| {
            // Compiled for the machine's widest instruction set (pulp's dispatch, chosen by
            // `lanes::arch`), where the compiler turns the loop into vector instructions.
            crate::shading::lanes::integer_arch().dispatch(
                #[inline(always)]
                || {
                    for (pixel, &m) in row.chunks_exact_mut(4).zip(coverage) {
                        let over = [pixel[0], pixel[1], pixel[2], 255];
                        for k in 0..4 {
                            pixel[k] = coverage_mix(over[k], under[k], u16::from(m));
                        }
                    }
                },
            );
        });
}

/// round((c·m + b·(255 − m)) / 255), exactly, in 16 bits.
#[inline(always)]
fn coverage_mix(c: u8, b: u16, m: u16) -> u8 {
    let t = u16::from(c) * m + b * (255 - m) + 128;
    ((t + (t >> 8)) >> 8) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_are_tall_where_narrow_and_keep_their_buffers_and_count() {
        let rows = |size: u32| band_rows(size, size);
        assert_eq!(
            [1, 64, 256, 512, 1024, 2048, 4096, 8192, 16384].map(rows),
            [8, 8, 16, 32, 64, 64, 32, 16, 8]
        );
        assert_eq!(band_rows(0, 0), MIN_BAND_ROWS);
        // Every size: within the bounds, and the buffer's and the count's limits kept wherever
        // the lowest bands do not overrule them.
        for (width, height) in [
            (1, 1),
            (100, 3000),
            (3000, 100),
            (777, 1999),
            (32768, 32768),
        ] {
            let r = band_rows(width, height);
            assert!(
                (MIN_BAND_ROWS..=MAX_BAND_ROWS).contains(&r),
                "{width}×{height}: {r}"
            );
            assert!(
                r == MIN_BAND_ROWS || r * width <= BAND_PIXELS,
                "{width}×{height}: {r}"
            );
            assert!(
                r == MIN_BAND_ROWS || height / r >= MIN_BANDS,
                "{width}×{height}: {r}"
            );
        }
    }

    #[test]
    fn rows_reached_are_floor_and_ceil_clamped() {
        // Against floor and ceil at and around whole rows, halves, the clamp's ends, the
        // extremes and NaN.
        let limit = 96;
        let mut values = vec![
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
        ];
        for k in -400..=800 {
            let v = k as f32 * 0.125;
            values.extend([v, v.next_up(), v.next_down()]);
        }
        let want = |v: f32, round: fn(f32) -> f32| {
            let r = round(v).max(0.0); // NaN → 0
            if r > limit as f32 { limit } else { r as usize }
        };
        for v in values {
            let (top, bottom) = rows_reached(v, v, limit);
            assert_eq!(top, want(v, f32::floor), "⌊{v}⌋");
            assert_eq!(bottom, want(v, f32::ceil), "⌈{v}⌉");
        }
    }

    #[test]
    fn the_coverage_mix_is_the_rounded_quotient_for_every_colour_background_and_coverage() {
        for m in 0..=255u16 {
            for c in 0..=255u8 {
                for b in 0..=255u16 {
                    let x = u32::from(c) * u32::from(m) + u32::from(b) * (255 - u32::from(m));
                    assert_eq!(
                        u32::from(coverage_mix(c, b, m)),
                        (x + 127) / 255,
                        "{c} {b} {m}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_sphere_mesh_covers_each_pixel_once_across_triangles_skirts_and_bands() {
        // Every mode (flat included) colours the pixels `covered_pixels` gives each region:
        // over a whole mesh with its skirts, none twice and no hole well inside the polygon.
        for (size, vertices) in [(256, 2000), (200, 400), (97, 60), (1024, 6400)] {
            let camera = crate::scene::Scene {
                size,
                ..Default::default()
            }
            .camera();
            let mesh = crate::geometry::sphere_mesh(vertices).unwrap();
            let mut counts = vec![0u8; (size * size) as usize];
            for region in regions(camera, &mesh) {
                per_pixel::covered_pixels(region.corners, size, 0..size, |i, j| {
                    counts[(j * size + i) as usize] += 1;
                });
            }
            assert!(counts.iter().all(|&c| c <= 1), "{size} px: a pixel twice");
            // Well inside the polygon of the n silhouette vertices on the unit circle.
            let n = mesh.silhouette.len() as f32;
            let inradius = (std::f32::consts::PI / n).cos() - 2.0 / camera.scale();
            let mut inside = 0;
            for j in 0..size {
                for i in 0..size {
                    if camera.pixel_centre(i, j).length() < inradius {
                        assert_eq!(
                            counts[(j * size + i) as usize],
                            1,
                            "{size} px: hole at ({i}, {j})"
                        );
                        inside += 1;
                    }
                }
            }
            assert!(inside > size * size / 2, "{size} px: only {inside} inside");
        }
    }

    #[test]
    fn a_failed_allocation_is_an_error() {
        let small = try_pixmap(3, 2, "panel").unwrap();
        assert_eq!((small.width(), small.height()), (3, 2));
        assert!(
            small.data().iter().all(|&b| b == 0),
            "a new image is transparent"
        );
        // Larger than one of `zeroed_buffer`'s chunks (256 KiB), so written by several tasks.
        let large = try_pixmap(700, 500, "panel").unwrap();
        assert_eq!(large.data().len(), 700 * 500 * 4);
        assert!(large.data().iter().all(|&b| b == 0), "every chunk is zero");
        let mask = try_mask(1300, 700, "mask").unwrap();
        assert_eq!(mask.data().len(), 1300 * 700);
        assert!(
            mask.data().iter().all(|&b| b == 0),
            "a new mask covers nothing"
        );
        // 2 TiB: more than any machine here has, so the reservation fails (with Linux's default
        // heuristic overcommit; "always" would grant it, so the case is skipped there).
        let overcommit = std::fs::read_to_string("/proc/sys/vm/overcommit_memory");
        if overcommit.is_ok_and(|mode| mode.trim() == "1") {
            eprintln!("skipped the 2 TiB case: vm.overcommit_memory = 1 grants any reservation");
            return;
        }
        let err = try_pixmap(536_870_911, 1024, "panel").unwrap_err();
        assert_eq!(
            err.to_string(),
            "not enough memory for a 536870911×1024 panel image"
        );
        let err = try_mask(536_870_911, 4096, "clip mask").unwrap_err();
        assert_eq!(
            err.to_string(),
            "not enough memory for a 536870911×4096 clip mask image"
        );
    }
}
