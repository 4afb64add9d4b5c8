//! The analytic mode for every object: its exact outline as a coverage mask, and its exact
//! surface point and normal at each pixel the mask touches.

use glam::{Vec2, Vec3};
use rayon::prelude::*;
use tiny_skia::{Mask, PathBuilder, Rect};

use super::{disc_mask, for_each_band, mask_of};
use crate::Error;
use crate::object::{Object, fitted};
use crate::scene::Camera;
use crate::shading::lanes::{self, Lane, MAX_LANES, V3, Vector, Wide};
use crate::shading::{Shader, sphere_normal_at};

/// Anti-aliased coverage of the object's exact outline: the sphere's disc, the ellipse of the
/// fitted semi-axes, or the terrain's square [−1, 1]².
pub fn outline_mask(camera: Camera, object: &Object) -> Result<Mask, Error> {
    let half = 0.5 * camera.size as f32;
    let rect = |rx: f32, ry: f32| {
        Rect::from_ltrb(half - rx, half - ry, half + rx, half + ry)
            .expect("invariant broken: a positive extent")
    };
    let path = match object {
        Object::Sphere => return disc_mask(camera),
        Object::Ellipsoid { scale, .. } => {
            let axes = fitted(*scale) * camera.scale();
            PathBuilder::from_oval(rect(axes.x, axes.y))
        }
        Object::Terrain { .. } => {
            Some(PathBuilder::from_rect(rect(camera.scale(), camera.scale())))
        }
        Object::Cube { .. } | Object::Cylinder { .. } => {
            return Err(Error::invalid(
                "object",
                object.name(),
                "a solid's outline depends on its view: it is drawn by crate::solid",
            ));
        }
    };
    let mut builder = PathBuilder::new();
    if let Some(path) = path {
        builder.push_path(&path);
    }
    mask_of(camera, builder)
}

/// The analytic reference for `object`: its exact surface ([`map_surface`]) at every pixel
/// `mask` touches.
pub fn draw_analytic(
    pixmap: &mut tiny_skia::Pixmap,
    camera: Camera,
    mask: &Mask,
    shader: &Shader,
    object: &Object,
) {
    if let (Object::Sphere, Some(arch), true) =
        (object, lanes::arch(), shader.one_light_from_afar())
    {
        return draw_sphere_rows(pixmap, camera, mask, shader, arch);
    }
    draw_seen(pixmap, camera, mask, shader, map_surface(object));
}

/// The analytic mode's surface of an object seen from straight above: the exact surface point
/// and unit normal ([`exact_surface`](crate::object::exact_surface)) at a pixel centre's world
/// (x, y), for [`draw_seen`] and [`shade_float_seen`].
pub fn map_surface(object: &Object) -> impl Fn(Vec2) -> Option<(Vec3, Vec3)> + Sync + '_ {
    let terrain = crate::object::terrain_of(object);
    move |xy| Some(crate::object::exact_surface(object, terrain.as_ref(), xy))
}

/// The sphere's analytic pass under the lecture's one light seen from afar, shaded along each
/// row as many pixels at a time as the instruction set has lanes: the pixel centres' world
/// (x, y) as [`Camera::pixel_centre`] computes them, the exact normal
/// ([`sphere_normal_at`]), lit and encoded, written where the mask covers the pixel. The same
/// bytes as the pixel-by-pixel pass ([`draw_seen`] of [`map_surface`]).
fn draw_sphere_rows(
    pixmap: &mut tiny_skia::Pixmap,
    camera: Camera,
    mask: &Mask,
    shader: &Shader,
    arch: pulp::Arch,
) {
    let coverage = mask.data();
    let width = camera.size as usize;
    for_each_band(pixmap, |_, target| {
        let first = target.rows.start as usize;
        for (r, pixels) in target.data.chunks_exact_mut(4 * width).enumerate() {
            let row = first + r;
            let covered = &coverage[row * width..(row + 1) * width];
            let Some((lo, hi)) = covered_columns(covered) else {
                continue;
            };
            arch.dispatch(SphereRow {
                camera,
                shader,
                row: row as u32,
                columns: lo..hi,
                covered,
                pixels,
            });
        }
    });
}

/// The columns from a mask row's first covered pixel to its last, or `None` if none is: the
/// uncovered ends skipped 16 bytes at a time (scanned a byte at a time, they cost about 2.9 M
/// instructions of a 1024 px analytic pass).
fn covered_columns(row: &[u8]) -> Option<(usize, usize)> {
    const STEP: usize = 16;
    let clear = |chunk: &&[u8]| u128::from_ne_bytes((*chunk).try_into().expect("16 bytes")) == 0;
    // Whole clear chunks from each end, then the bytes left a byte at a time.
    let left = row.chunks_exact(STEP).take_while(clear).count() * STEP;
    let lo = left + row[left..].iter().position(|&c| c != 0)?;
    let right = row.len() - row.rchunks_exact(STEP).take_while(clear).count() * STEP;
    let hi = row[..right].iter().rposition(|&c| c != 0)? + 1;
    Some((lo, hi))
}

/// One row of [`draw_sphere_rows`] on one instruction set.
struct SphereRow<'a> {
    camera: Camera,
    shader: &'a Shader,
    row: u32,
    columns: std::ops::Range<usize>,
    covered: &'a [u8],
    pixels: &'a mut [u8],
}

impl pulp::WithSimd for SphereRow<'_> {
    type Output = ();
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        let lanes = S::F32_LANES;
        let (shader, width) = (self.shader, self.covered.len());
        let half = 0.5 * self.camera.size as f32;
        let scale = Wide::splat_in(simd, self.camera.scale());
        // Camera::pixel_centre's y, the same for the whole row.
        let y = Wide::splat_in(simd, self.camera.pixel_centre(0, self.row).y);
        let mut bytes = [0u8; 4 * MAX_LANES];
        let mut start = self.columns.start;
        while start < self.columns.end {
            let end = (start + lanes).min(width);
            let (covered, whole) = (&self.covered[start..end], end - start == lanes);
            // A whole group's slice taken at its constant length, so that the scan is unrolled.
            let (all, any) = if whole {
                all_and_any(&self.covered[start..start + lanes])
            } else {
                all_and_any(covered)
            };
            if any {
                let x = (lanes::centres(simd, start as u32) - Wide::splat_in(simd, half)) / scale;
                let normal: V3<Wide<S>> = sphere_normal_at(x, y);
                let colour = shader.lit_by_one_light(normal, normal.splat(shader.view_dir));
                let levels = shader.levels(colour);
                levels.x.rgba(levels.y, levels.z, &mut bytes);
                if all && whole {
                    // Inside the disc: the whole group at once.
                    let out = 4 * start;
                    self.pixels[out..out + 4 * lanes].copy_from_slice(&bytes[..4 * lanes]);
                } else {
                    let out = &mut self.pixels[4 * start..4 * end];
                    for ((&c, pixel), colour) in covered
                        .iter()
                        .zip(out.chunks_exact_mut(4))
                        .zip(bytes.chunks_exact(4))
                    {
                        if c != 0 {
                            pixel.copy_from_slice(colour);
                        }
                    }
                }
            }
            start += lanes;
        }
    }
}

/// Whether every pixel of a group is covered, and whether any is, from its mask bytes: eight
/// at a time as one word (a zero byte found by the borrow it leaves), the rest one at a time.
#[inline(always)]
fn all_and_any(coverage: &[u8]) -> (bool, bool) {
    const ONES: u64 = 0x0101_0101_0101_0101;
    let mut words = coverage.chunks_exact(8);
    let (mut all, mut any) = (true, false);
    for word in &mut words {
        let w = u64::from_ne_bytes(word.try_into().expect("8 bytes"));
        all &= w.wrapping_sub(ONES) & !w & (ONES << 7) == 0;
        any |= w != 0;
    }
    for &c in words.remainder() {
        all &= c != 0;
        any |= c != 0;
    }
    (all, any)
}

/// The analytic mode: at every pixel the mask touches, `surface(x, y)` gives the exact surface
/// point and unit normal the pixel centre sees, lit ([`Shader::shade`]) and encoded; a pixel
/// whose centre misses the surface (`None`) is left transparent, for
/// [`super::depth::fill_fringe`]. The pixel centre is given in the camera's framing units (view
/// space for an oblique camera).
pub fn draw_seen(
    pixmap: &mut tiny_skia::Pixmap,
    camera: Camera,
    mask: &Mask,
    shader: &Shader,
    surface: impl Fn(Vec2) -> Option<(Vec3, Vec3)> + Sync,
) {
    let coverage = mask.data();
    let width = camera.size as usize;
    for_each_band(pixmap, |_, target| {
        let first = target.rows.start as usize * width;
        let band_coverage = &coverage[first..first + target.data.len() / 4];
        for (index, pixel) in target.data.chunks_exact_mut(4).enumerate() {
            if band_coverage[index] == 0 {
                continue;
            }
            let index = first + index;
            let (i, j) = ((index % width) as u32, (index / width) as u32);
            let Some((position, normal)) = surface(camera.pixel_centre(i, j)) else {
                continue;
            };
            let [r, g, b] = shader.encode(shader.shade(position, normal));
            pixel.copy_from_slice(&[r, g, b, 255]);
        }
    });
}

/// [`draw_seen`]'s colours before rounding (unclamped), one per pixel, row-major: the analytic
/// mode's float pass, the same surface point and normal lit by the same [`Shader::shade`]. NaN
/// where the mask does not touch the pixel or its centre misses the surface, as [`draw_seen`]
/// leaves those pixels undrawn. A buffer that cannot be allocated is [`Error::OutOfMemory`] (a
/// "measurement image", 12 bytes per pixel).
pub fn shade_float_seen(
    camera: Camera,
    mask: &Mask,
    shader: &Shader,
    surface: impl Fn(Vec2) -> Option<(Vec3, Vec3)> + Sync,
) -> Result<Vec<Vec3>, Error> {
    let mut out = super::float_image(camera)?;
    let width = camera.size as usize;
    out.par_chunks_mut(width)
        .zip(mask.data().par_chunks(width))
        .enumerate()
        .for_each(|(j, (row, coverage))| {
            for (i, (colour, &c)) in row.iter_mut().zip(coverage).enumerate() {
                if c != 0
                    && let Some((position, normal)) =
                        surface(camera.pixel_centre(i as u32, j as u32))
                {
                    *colour = shader.shade(position, normal);
                }
            }
        });
    Ok(out)
}

/// Anti-aliased coverage of the convex hull of `points` (in pixels): the exact outline of a convex
/// solid from the points that bound it ([`crate::geometry::solid::Solid::outline_points`]).
pub fn convex_mask(camera: Camera, points: &[Vec2]) -> Result<Mask, Error> {
    // Andrew's monotone chain.
    let mut sorted = points.to_vec();
    sorted.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let mut hull: Vec<Vec2> = Vec::with_capacity(sorted.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        for &p in &sorted {
            while hull.len() >= start + 2 {
                let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
                if (b - a).perp_dot(p - a) > 0.0 {
                    break;
                }
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
        if pass == 0 {
            sorted.reverse();
        }
    }
    let mut builder = PathBuilder::new();
    if let Some((first, rest)) = hull.split_first() {
        builder.move_to(first.x, first.y);
        for p in rest {
            builder.line_to(p.x, p.y);
        }
        builder.close();
    }
    mask_of(camera, builder)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_group_is_all_covered_or_any_covered_as_its_bytes_say() {
        // Every length to 20 (whole words and a rest), the bytes 0, 1, 128 or 255 at one or two
        // places among covered ones, and all zero.
        for len in 0..20 {
            assert_eq!(all_and_any(&vec![0u8; len]), (len == 0, false));
            for k in 0..len {
                for m in 0..len {
                    for (a, b) in [(0u8, 0u8), (0, 255), (1, 0), (128, 1), (255, 128)] {
                        let mut bytes = vec![255u8; len];
                        bytes[k] = a;
                        bytes[m] = b;
                        let want = (bytes.iter().all(|&c| c != 0), bytes.iter().any(|&c| c != 0));
                        assert_eq!(all_and_any(&bytes), want, "{bytes:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn covered_columns_are_the_first_and_last_covered_pixels() {
        // Rows of every length to 70 with the covered run anywhere (and none), against the plain
        // byte-by-byte search; a gap inside the run changes nothing.
        for len in 0..70 {
            let mut cases = vec![vec![0u8; len]];
            for lo in 0..len {
                for hi in lo + 1..=len {
                    let mut row = vec![0u8; len];
                    row[lo..hi].fill(255);
                    row[lo] = 3;
                    if hi - lo > 2 {
                        row[lo + 1] = 0;
                    }
                    cases.push(row);
                }
            }
            for row in cases {
                let want = row
                    .iter()
                    .position(|&c| c != 0)
                    .map(|lo| (lo, row.iter().rposition(|&c| c != 0).unwrap() + 1));
                assert_eq!(covered_columns(&row), want, "{row:?}");
            }
        }
    }
}
