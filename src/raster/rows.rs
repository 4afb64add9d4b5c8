//! The buffered per-pixel pass: a band's attributes first, then its rows shaded whole.
//!
//! At fine meshes a triangle's row is only a few pixels long, so shading span by span leaves most
//! lanes of a SIMD group empty and pays a span's setup every few pixels. Here each band is drawn
//! in two steps: every region's covered pixels get their three attributes from the region's
//! planes (the same evaluation, `at_row + dx·x`, as the span-by-span pass, so the same floats),
//! into a structure of arrays for the band; then each row is shaded left to right in groups of
//! as many pixels as the instruction set has lanes, from contiguous memory, and only the covered
//! pixels are written. A pixel takes the attributes of the last region covering it, as when the
//! regions are filled one after another.

use std::cell::RefCell;
use std::ops::Range;

use pulp::Simd;

use super::modes::Attributes;
use super::per_pixel::{Planes, RowPlanes, Spans, Target, visit_spans};
use super::{Region, bin_by_band, for_each_band};
use crate::shading::lanes::{self, Lane, MAX_LANES, V3, Wide};

/// One band's buffered attributes, reused from band to band on each thread.
#[derive(Default)]
struct Band {
    /// Floats per row: the width and room for one group of lanes past its end.
    stride: usize,
    /// The three attributes, row-major, `stride` per row.
    values: [Vec<f32>; 3],
    /// Where a region covered the pixel in this band: the band's `stamp`; any other value
    /// (an earlier band's stamp, or 0) where none did. Stamps, not flags, so the buffer need not
    /// be cleared between bands (clearing it cost 1.8 M of the 72.8 M instructions of a 1024 px
    /// Phong pass, in `memset` calls).
    covered: Vec<f32>,
    /// This band's mark in `covered`: 1, 2, 3, … from band to band on one thread.
    stamp: f32,
    /// Per row, the columns between the first and the last covered pixel (empty: none).
    extent: Vec<(u32, u32)>,
}

impl Band {
    /// Readies the band for `rows` rows of `width` pixels. The attributes are left as they are
    /// (they are read only where `covered` holds the stamp), and `covered` keeps earlier bands'
    /// stamps, which the new stamp differs from: only a band larger than before (a fill of the
    /// new part), a new width or the stamps' running out (a clearing) cost more.
    fn prepare(&mut self, width: u32, rows: usize) {
        let stride = width as usize + MAX_LANES;
        // The next stamp; once stamps stop being exact integers (2²⁴), start over from a
        // cleared buffer.
        self.stamp += 1.0;
        if stride != self.stride || self.stamp >= STAMPS {
            self.covered.clear();
            self.stamp = 1.0;
        }
        self.stride = stride;
        let len = self.stride * rows;
        for values in &mut self.values {
            if values.len() < len {
                values.resize(len, 0.0);
            }
        }
        if self.covered.len() < len {
            self.covered.resize(len, 0.0);
        }
        self.extent.clear();
        self.extent.resize(rows, (u32::MAX, 0));
    }
}

/// 2²⁴: the stamps 1, 2, … below it are exact in f32.
const STAMPS: f32 = 16_777_216.0;

thread_local! {
    static BAND: RefCell<Band> = RefCell::default();
}

/// Fills every region with `program`'s colours, band by band in parallel, each band buffered and
/// shaded whole rows at a time on `arch`'s instruction set. The same bytes as
/// [`super::draw`] gives with the program's span-by-span pass.
pub fn draw_rows<A: Attributes>(
    pixmap: &mut tiny_skia::Pixmap,
    regions: &[Region],
    program: &A,
    arch: pulp::Arch,
) {
    let width = pixmap.width();
    let bins = bin_by_band(regions, pixmap);
    for_each_band(pixmap, |band_index, target| {
        BAND.with_borrow_mut(|band| {
            band.prepare(width, target.rows.len());
            arch.dispatch(ShadeBand {
                program,
                regions,
                bin: &bins[band_index],
                band,
                target,
            });
        });
    });
}

/// Buffers a band's regions and shades its rows, on one instruction set.
struct ShadeBand<'a, 'b, A> {
    program: &'a A,
    regions: &'a [Region],
    bin: &'a [u32],
    band: &'a mut Band,
    target: &'a mut Target<'b>,
}

/// Writes one region's attributes at the centres of its covered pixels into the band's buffers,
/// as the coverage walk finds each row's span (a [`Spans`], so that it is compiled for the
/// instruction set it runs on).
struct Evaluate<'a, S: Simd> {
    simd: S,
    band: &'a mut Band,
    /// The band's stamp in every lane.
    stamp: Wide<S>,
    planes: Planes<3>,
    first_row: u32,
}

impl<S: Simd> Spans for Evaluate<'_, S> {
    /// The planes evaluated as the span-by-span pass does, at `i + 0.5`, a group of lanes at a
    /// time: whole groups along the span, the last one ending at the span's end and overlapping
    /// the one before (an overlapped pixel gets the same floats twice, from the same operations
    /// on the same centre); a span shorter than a group (most are) as one group from its start,
    /// blended into the buffers in its first lanes only. No pixel outside the span changes.
    #[inline(always)]
    fn span(&mut self, j: u32, columns: Range<u32>) {
        let lanes = S::F32_LANES;
        let r = (j - self.first_row) as usize;
        let extent = &mut self.band.extent[r];
        *extent = (extent.0.min(columns.start), extent.1.max(columns.end));
        let row = self.planes.row(j as f32 + 0.5);
        let len = columns.len();
        if len >= lanes {
            let mut n = 0;
            while n + lanes <= len {
                self.group(&row, r, columns.start + n as u32);
                n += lanes;
            }
            if n < len {
                self.group(&row, r, columns.end - lanes as u32);
            }
        } else if len > 0 {
            self.first_lanes(&row, r, columns.start, len);
        }
    }
}

impl<S: Simd> Evaluate<'_, S> {
    /// A whole group of pixels from column `first` of band row `r`: their attributes and the
    /// band's stamp.
    #[inline(always)]
    fn group(&mut self, row: &RowPlanes<3>, r: usize, first: u32) {
        let band = &mut *self.band;
        let at = r * band.stride + first as usize;
        let x = lanes::centres(self.simd, first);
        for (k, values) in band.values.iter_mut().enumerate() {
            row.at_one(k, x).store(&mut values[at..]);
        }
        self.stamp.store(&mut band.covered[at..]);
    }

    /// The first `len` pixels (fewer than the lanes) of a group from column `first` of band row
    /// `r`, evaluated as a whole group and blended in: each buffer's group loaded, its first
    /// `len` lanes replaced, stored whole (the rows have a group's room past the image's
    /// width). One load, blend and store a buffer, where storing pieces of half a group, a
    /// quarter, … took two evaluations and stores of each.
    #[inline(always)]
    fn first_lanes(&mut self, row: &RowPlanes<3>, r: usize, first: u32, len: usize) {
        let (simd, band) = (self.simd, &mut *self.band);
        let at = r * band.stride + first as usize;
        let x = lanes::centres(simd, first);
        let inside = lanes::iota(simd).less_than(Wide::splat_in(simd, len as f32));
        for (k, values) in band.values.iter_mut().enumerate() {
            let before = Wide::load(simd, &values[at..]);
            x.select(inside, row.at_one(k, x), before)
                .store(&mut values[at..]);
        }
        let before = Wide::load(simd, &band.covered[at..]);
        x.select(inside, self.stamp, before)
            .store(&mut band.covered[at..]);
    }
}

impl<A: Attributes> pulp::WithSimd for ShadeBand<'_, '_, A> {
    type Output = ();
    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        let lanes = S::F32_LANES;
        let (band, shader) = (self.band, self.program.shader());
        let (width, rows) = (self.target.width, self.target.rows.clone());
        let stamp = Wide::splat_in(simd, band.stamp);
        // Every region's covered pixels get their attributes, in region order (a later region
        // overwrites an earlier one where they overlap, as when they are filled one by one).
        for &index in self.bin {
            let region = &self.regions[index as usize];
            let Some(planes) = self.program.planes(region) else {
                continue;
            };
            let mut evaluate = Evaluate {
                simd,
                band: &mut *band,
                stamp,
                planes,
                first_row: rows.start,
            };
            visit_spans(region.corners, width, rows.clone(), &mut evaluate);
        }
        // Each row from its first covered pixel to its last, a group of lanes at a time.
        let width = width as usize;
        let mut bytes = [0u8; 4 * MAX_LANES];
        for (r, &(lo, hi)) in band.extent.iter().enumerate() {
            if lo >= hi {
                continue;
            }
            let (row_values, row_pixels) = (r * band.stride, r * 4 * width);
            let mut start = lo as usize;
            while start < hi as usize {
                let at = row_values + start;
                let mask = Wide::load(simd, &band.covered[at..]).equal(stamp);
                if stamp.any(mask) {
                    let load = |values: &Vec<f32>| Wide::load(simd, &values[at..at + lanes]);
                    let [a, b, c] = &band.values;
                    let colour: V3<Wide<S>> = self.program.colour_of([load(a), load(b), load(c)]);
                    let levels = shader.levels(colour);
                    // The covered pixels of the group, the others kept, in one blend.
                    let out = row_pixels + 4 * start;
                    if start + lanes <= width {
                        let group = &mut self.target.data[out..out + 4 * lanes];
                        levels.x.rgba_where(levels.y, levels.z, mask, group);
                    } else {
                        // The row's last group reaches past the image's edge: blended in a copy
                        // of the pixels it has (no lane past the edge is covered).
                        let pixels = &mut self.target.data[out..row_pixels + 4 * width];
                        let n = pixels.len();
                        bytes[..n].copy_from_slice(pixels);
                        levels.x.rgba_where(levels.y, levels.z, mask, &mut bytes);
                        pixels.copy_from_slice(&bytes[..n]);
                    }
                }
                start += lanes;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::{Vec2, Vec3};

    use super::*;
    use crate::raster::modes::GouraudProgram;
    use crate::raster::{draw, new_pixmap};
    use crate::scene::{Camera, Scene};
    use crate::shading::Shader;

    #[test]
    fn buffered_rows_give_the_bytes_of_the_span_by_span_pass() {
        // Overlapping regions (a later one covers an earlier one, as the passes draw them in
        // order), slivers, regions partly off the image and across bands, an odd width so rows
        // end inside a group of lanes.
        let mut seed = 99u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        let size = 77;
        let colours: Vec<Vec3> = (0..90)
            .map(|_| Vec3::new(next(), next(), next()) * 1.2 - 0.1)
            .collect();
        let regions: Vec<Region> = (0..30u32)
            .map(|t| Region {
                corners: [0; 3].map(|_| Vec2::new(90.0 * next() - 6.0, 90.0 * next() - 6.0)),
                triangle: t as usize,
                carriers: [3 * t, 3 * t + 1, 3 * t + 2],
            })
            .collect();
        let shader = Shader::new(&Scene::default());
        let program = GouraudProgram {
            vertex_colours: &colours,
            shader: &shader,
        };
        let camera = Camera { size };
        // Images that are not blank, so that a pixel no region covers must keep its bytes.
        let image = || {
            let mut pixmap = new_pixmap(camera).unwrap();
            for (i, byte) in pixmap.data_mut().iter_mut().enumerate() {
                *byte = (i * 7 % 251) as u8;
            }
            pixmap
        };
        // Every instruction set (whole groups, overlapping last groups and short spans blended
        // in their first lanes) and the one-lane backend (a group per pixel).
        for arch in lanes::every_instruction_set() {
            let (mut rows, mut spans) = (image(), image());
            draw_rows(&mut rows, &regions, &program, arch);
            draw(&mut spans, &regions, &program);
            assert!(spans.data() != image().data());
            assert_eq!(rows.data(), spans.data(), "{arch:?}");
            // Again with half the regions, into fresh images: the pool's threads keep their
            // buffers from the first draw, whose stamps must not count as covered.
            let (mut rows, mut spans) = (image(), image());
            draw_rows(&mut rows, &regions[15..], &program, arch);
            draw(&mut spans, &regions[15..], &program);
            assert_eq!(rows.data(), spans.data(), "{arch:?}");
        }
    }

    /// Every span of 1 to two groups and a pixel, at a row's start, one column in and at its
    /// end, evaluated into a band whose buffers hold other values.
    struct EverySpan {
        planes: Planes<3>,
        width: u32,
    }

    impl pulp::WithSimd for EverySpan {
        type Output = ();
        fn with_simd<S: Simd>(self, simd: S) {
            let (lanes, width) = (S::F32_LANES as u32, self.width);
            let row = self.planes.row(3.5);
            for len in 1..=2 * lanes + 1 {
                for start in [0, 1, width - len] {
                    let mut band = Band::default();
                    band.prepare(width, 1);
                    for values in &mut band.values {
                        values.fill(-7.0);
                    }
                    let mut evaluate = Evaluate {
                        simd,
                        stamp: Wide::splat_in(simd, band.stamp),
                        band: &mut band,
                        planes: self.planes,
                        first_row: 3,
                    };
                    let columns = start..start + len;
                    evaluate.span(3, columns.clone());
                    assert_eq!(band.extent[0], (columns.start, columns.end));
                    for x in 0..band.stride {
                        let inside = columns.contains(&(x as u32));
                        let at = format!("{lanes} lanes, span {columns:?}, column {x}");
                        assert_eq!(band.covered[x] == band.stamp, inside, "{at}");
                        for (k, values) in band.values.iter().enumerate() {
                            let want = if inside {
                                row.at_one(k, x as f32 + 0.5)
                            } else {
                                -7.0
                            };
                            assert_eq!(values[x].to_bits(), want.to_bits(), "{at}, attribute {k}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_span_of_any_length_writes_its_pixels_attributes_and_nothing_else() {
        let corners = [
            Vec2::new(-3.0, -1.0),
            Vec2::new(50.0, 2.0),
            Vec2::new(10.0, 9.0),
        ];
        let values = [[0.1, 0.9, -0.3], [0.7, -0.2, 0.4], [0.3, 0.5, 1.1]];
        let planes = Planes::new(corners, values).unwrap();
        for arch in lanes::every_instruction_set() {
            arch.dispatch(EverySpan { planes, width: 41 });
        }
    }

    #[test]
    fn stamps_start_over_from_a_cleared_buffer_before_they_stop_being_exact() {
        let mut band = Band::default();
        band.prepare(10, 4);
        assert_eq!(band.stamp, 1.0);
        band.covered.fill(band.stamp);
        band.prepare(10, 4);
        assert_eq!(band.stamp, 2.0, "the next band's stamp");
        assert!(band.covered.iter().all(|&c| c == 1.0), "no clearing");
        band.prepare(12, 4);
        assert_eq!(band.stamp, 1.0, "a new width");
        assert!(
            band.covered.iter().all(|&c| c == 0.0),
            "cleared for a new width"
        );
        band.prepare(12, 4);
        band.stamp = STAMPS - 1.0;
        band.covered.fill(band.stamp);
        band.prepare(10, 4);
        assert_eq!(band.stamp, 1.0);
        assert!(band.covered.iter().all(|&c| c == 0.0), "cleared");
    }
}
