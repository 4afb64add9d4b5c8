//! The per-pixel pass: which pixels a triangle owns, and its attributes interpolated there.
//!
//! Coverage and interpolation are kept apart. Coverage uses integer edge functions on vertices
//! snapped to 1/256 pixel with the top-left rule, so a pixel centre on an edge shared by two
//! triangles belongs to exactly one of them: no cracks and nothing drawn twice. Interpolation uses
//! [`Planes`]: each attribute is an affine function of the pixel position, which is exact for
//! barycentric interpolation under an orthographic camera (no perspective division is needed).
//! Keeping them apart lets a triangle's attributes be evaluated, extrapolated, just outside it,
//! which is how the anti-aliased fringe of the silhouette gets its colours.

use std::ops::Range;

use glam::Vec2;

use crate::shading::lanes::Lane;

/// Sub-pixel precision of the snapped vertex positions: 8 bits.
const SUBPIXEL: f32 = 256.0;

/// K attributes of one triangle as affine functions of the pixel position:
/// value(x, y) = at_origin + dx·x + dy·y, with (x, y) in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planes<const K: usize> {
    at_origin: [f32; K],
    dx: [f32; K],
    dy: [f32; K],
}

impl<const K: usize> Planes<K> {
    /// The planes through three screen points with the given attribute values, or `None` for a
    /// degenerate triangle.
    pub fn new(screen: [Vec2; 3], values: [[f32; K]; 3]) -> Option<Self> {
        let (e1, e2) = (screen[1] - screen[0], screen[2] - screen[0]);
        let det = e1.perp_dot(e2);
        if det.abs() < 1e-12 {
            return None;
        }
        let mut planes = Planes {
            at_origin: [0.0; K],
            dx: [0.0; K],
            dy: [0.0; K],
        };
        #[allow(clippy::needless_range_loop)] // k indexes four arrays in step
        for k in 0..K {
            let (d1, d2) = (values[1][k] - values[0][k], values[2][k] - values[0][k]);
            // Solve [e1 e2]ᵀ·(dx, dy) = (d1, d2) by Cramer's rule.
            let dx = (d1 * e2.y - d2 * e1.y) / det;
            let dy = (e1.x * d2 - e2.x * d1) / det;
            planes.dx[k] = dx;
            planes.dy[k] = dy;
            planes.at_origin[k] = values[0][k] - dx * screen[0].x - dy * screen[0].y;
        }
        Some(planes)
    }

    /// The attributes at a point, in pixels.
    #[inline]
    pub fn at(&self, p: Vec2) -> [f32; K] {
        self.row(p.y).at(p.x)
    }

    /// The planes along the row at height y: what stays the same along a row, summed once.
    #[inline]
    pub fn row(&self, y: f32) -> RowPlanes<K> {
        RowPlanes {
            at_row: std::array::from_fn(|k| self.at_origin[k] + self.dy[k] * y),
            dx: self.dx,
        }
    }
}

/// [`Planes`] restricted to one row: value(x) = at_row + dx·x, one multiply-add per attribute
/// and pixel. [`Planes::at`] goes through it, so both give the same bits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RowPlanes<const K: usize> {
    at_row: [f32; K],
    dx: [f32; K],
}

impl<const K: usize> RowPlanes<K> {
    /// The attributes at column position x, in pixels: for one pixel (`f32`) or several at once
    /// ([`lanes`](crate::shading::lanes)), by the same operations.
    #[inline(always)]
    pub fn at<L: Lane>(&self, x: L) -> [L; K] {
        std::array::from_fn(|k| self.at_one(k, x))
    }

    /// Attribute k at column position x, as [`RowPlanes::at`] gives it.
    #[inline(always)]
    pub fn at_one<L: Lane>(&self, k: usize, x: L) -> L {
        x.splat(self.at_row[k]) + x.splat(self.dx[k]) * x
    }
}

/// A band of rows of an RGBA8 image being drawn into: `data` holds rows `rows.start..rows.end`,
/// `width` pixels each. Bands let threads draw disjoint parts of one image.
pub struct Target<'a> {
    /// RGBA bytes, 4 per pixel, of the band's rows only.
    pub data: &'a mut [u8],
    /// Pixels per row.
    pub width: u32,
    /// Which rows of the whole image `data` holds.
    pub rows: Range<u32>,
}

/// Calls `shade` for every pixel of the band whose centre lies inside the triangle `region`
/// (screen pixels, any winding), and writes the opaque colour it returns. `shade` gets the
/// pixel's column and row in the whole image. (For the tests: the passes write spans,
/// [`super::draw`].)
#[cfg(test)]
pub fn fill_triangle(
    target: &mut Target<'_>,
    region: [Vec2; 3],
    mut shade: impl FnMut(u32, u32) -> [u8; 3],
) {
    let (width, first_row) = (target.width, target.rows.start);
    covered_spans(region, width, target.rows.clone(), |j, columns| {
        let start = 4 * ((j - first_row) * width + columns.start) as usize;
        let pixels = &mut target.data[start..start + 4 * columns.len()];
        for (i, pixel) in columns.zip(pixels.chunks_exact_mut(4)) {
            let [r, g, b] = shade(i, j);
            pixel.copy_from_slice(&[r, g, b, 255]);
        }
    });
}

/// Visits, row by row and left to right, every pixel (i, j) with i < `width` and j in `rows`
/// whose centre lies inside the triangle `region` (any winding), by the top-left rule.
pub fn covered_pixels(
    region: [Vec2; 3],
    width: u32,
    rows: Range<u32>,
    mut visit: impl FnMut(u32, u32),
) {
    covered_spans(region, width, rows, |j, columns| {
        for i in columns {
            visit(i, j);
        }
    });
}

/// Visits, top to bottom, each row j in `rows` with the columns i < `width` whose pixel centres
/// lie inside the triangle `region` (any winding), by the top-left rule: one span per row.
///
/// Every pixel is decided by the three integer edge functions, but a row needs only two of
/// them: above the middle vertex (by height) the two edges from the top vertex bound the row
/// (one on the left, one on the right), below it the two edges to the bottom vertex, and the
/// third edge is then strictly satisfied (its line meets that part of the triangle's wedge
/// nowhere). Only a row whose centres lie exactly at the middle vertex's height is tested
/// against all three.
#[inline(always)]
pub fn covered_spans(
    region: [Vec2; 3],
    width: u32,
    rows: Range<u32>,
    visit: impl FnMut(u32, Range<u32>),
) {
    visit_spans(region, width, rows, &mut SpansOf(visit));
}

/// What receives a triangle's spans: row j and its covered columns. A closure is one
/// ([`covered_spans`]); a pass that runs on one instruction set implements it on a struct, whose
/// always-inlined method is compiled for that instruction set, as a closure is not (a closure is
/// a function of its own, without the target features of the code it is inlined into).
pub trait Spans {
    /// One row's covered columns.
    fn span(&mut self, j: u32, columns: Range<u32>);
}

/// A closure as [`Spans`].
struct SpansOf<F>(F);

impl<F: FnMut(u32, Range<u32>)> Spans for SpansOf<F> {
    #[inline(always)]
    fn span(&mut self, j: u32, columns: Range<u32>) {
        (self.0)(j, columns)
    }
}

/// [`covered_spans`] into any [`Spans`].
#[inline(always)]
pub fn visit_spans(region: [Vec2; 3], width: u32, rows: Range<u32>, visit: &mut impl Spans) {
    let mut v = [snap(region[0]), snap(region[1]), snap(region[2])];
    let area = edge_function(v[0], v[1], v[2]);
    if area == 0 {
        return;
    }
    if area < 0 {
        v.swap(1, 2);
    }
    // Pixel bounding box, clipped to the image width and the requested rows.
    let lo = |k: usize| v[0][k].min(v[1][k]).min(v[2][k]);
    let hi = |k: usize| v[0][k].max(v[1][k]).max(v[2][k]);
    let s = SUBPIXEL as i64;
    let i0 = (lo(0).div_euclid(s)).max(0) as u32;
    let i1 = ((hi(0).div_euclid(s)) + 1).min(width as i64).max(0) as u32;
    let j0 = (lo(1).div_euclid(s)).max(rows.start as i64) as u32;
    let j1 = ((hi(1).div_euclid(s)) + 1).min(rows.end as i64).max(0) as u32;
    if i0 >= i1 || j0 >= j1 {
        return;
    }
    // Edge k runs from v[k] to v[k+1]; inside is E ≥ 0. On an edge (E = 0) a pixel is kept only
    // for top or left edges, so neighbours sharing the edge never both take it. E is affine in
    // the pixel position: along a row it changes by step_x per pixel, down a column by step_y.
    let half = s / 2;
    // The centre of row j's first pixel in the box, in subpixels.
    let centre = |j: u32| [i0 as i64 * s + half, j as i64 * s + half];
    let columns = (i1 - i0) as i64;
    // The vertices by height, and the edge joining two of them (edge k joins k and k + 1).
    let [top, mid, bottom] = by_height(v);
    let joining = |a: usize, b: usize| if next(a) == b { a } else { b };
    let (long, upper, lower) = (
        joining(top, bottom),
        joining(top, mid),
        joining(mid, bottom),
    );
    // Row j's centres lie at height j·s + s/2 (y grows downwards): the upper rows are those
    // whose centres lie between the top vertex and the middle one, the lower rows those between
    // the middle vertex and the bottom one. `first_row_from(y)` is the first row whose centre
    // is at height y or below it, ⌈(y − s/2)/s⌉, within the box.
    let first_row_from = |y: i64| (-(half - y).div_euclid(s)).clamp(j0 as i64, j1 as i64) as u32;
    let mid_y = v[mid][1];
    let (start, split) = (first_row_from(v[top][1]), first_row_from(mid_y));
    let below = first_row_from(v[bottom][1] + 1);
    let at_mid = split < below && split as i64 * s + half == mid_y;
    // Two edges bound the rows of each part ([`walks`]): walk them row by row from its first row.
    if start < split {
        let (left, right) = walks(v, [long, upper], centre(start));
        walk_part(left, right, start..split, i0, columns, visit);
    }
    if at_mid {
        // The row through the middle vertex: all three edges, evaluated there.
        let (mut first, mut end) = (0, columns);
        for k in 0..3 {
            let (e, step_x, _) = edge_at(v, k, centre(split));
            if step_x == 0 {
                if e < 0 {
                    end = 0;
                }
            } else {
                let q = e.div_euclid(step_x.abs());
                if step_x > 0 {
                    first = first.max(-q);
                } else {
                    end = end.min(q + 1);
                }
            }
        }
        if first < end {
            visit.span(split, i0 + first as u32..i0 + end as u32);
        }
    }
    let lower_rows = split + u32::from(at_mid)..below;
    if !lower_rows.is_empty() {
        let (left, right) = walks(v, [long, lower], centre(lower_rows.start));
        walk_part(left, right, lower_rows, i0, columns, visit);
    }
}

/// Visits the rows of one part of a triangle, bounded by a `left` and a `right` edge walked from
/// the first of `rows`: the pixels n = 0, 1, … from column `i0` (of `columns`) inside both.
#[inline(always)]
fn walk_part(
    mut left: EdgeWalk,
    mut right: EdgeWalk,
    rows: Range<u32>,
    i0: u32,
    columns: i64,
    visit: &mut impl Spans,
) {
    for j in rows {
        let first = (-left.quotient).max(0);
        let end = (right.quotient + 1).min(columns);
        if first < end {
            visit.span(j, i0 + first as u32..i0 + end as u32);
        }
        left.next_row();
        right.next_row();
    }
}

/// How far from the image's origin a snapped coordinate may lie: 2²⁸ subpixels, a million
/// pixels, far beyond any image (at most 32,768 px a side). A corner beyond it is drawn as if it
/// lay there. Within it every edge function, step and walk stays below 2⁶⁰ in magnitude, so no
/// input, however far off the image, overflows the integer arithmetic.
const SNAP_LIMIT: i64 = 1 << 28;

/// A point in screen pixels snapped to 1/[`SUBPIXEL`] pixel: round(p · 256) per coordinate, as
/// `f32::round` rounds (halves away from zero), clamped to ±[`SNAP_LIMIT`] (NaN gives 0), without
/// `roundf`'s library call (x86-64's baseline has no rounding instruction). The fraction
/// v − trunc(v) of a float is exact, so comparing it with ½ decides as `round` does.
#[inline(always)]
fn snap(p: Vec2) -> [i64; 2] {
    let limit = SNAP_LIMIT as f32; // 2²⁸, exact
    let round = |v: f32| {
        let v = v.clamp(-limit, limit); // NaN stays NaN, and `as` gives 0
        let whole = v as i64; // truncates towards zero
        let fraction = v - whole as f32; // exact (0 where |v| ≥ 2²³, a whole number)
        // Without branches: which way a corner rounds is a coin toss, mispredicted half the time.
        whole + i64::from(fraction >= 0.5) - i64::from(fraction <= -0.5)
    };
    [round(p.x * SUBPIXEL), round(p.y * SUBPIXEL)]
}

/// One edge's bound on the pixels of a row, row after row. With E the edge function at the row's
/// first pixel and s = |step_x| its change per pixel, a left edge (E = E₀ + n·s along the row)
/// lets in the pixels n ≥ ⌈−E/s⌉ = −⌊E/s⌋, a right edge (E = E₀ − n·s) the pixels n ≤ ⌊E/s⌋:
/// both need q = ⌊E/s⌋. It is kept exactly, with the remainder r = E − q·s (0 ≤ r < s), as E
/// grows by step_y each row, like Bresenham's line: no division per row, no branch.
#[derive(Clone, Copy)]
struct EdgeWalk {
    quotient: i64,
    remainder: i64,
    /// s = |step_x| > 0.
    step: i64,
    /// step_y = a·s + b with 0 ≤ b < s: the quotient's and the remainder's change per row.
    per_row: (i64, i64),
}

impl EdgeWalk {
    /// The walk of E = `e` at the first row, changing by `step_y` a row, by ±`step` a pixel
    /// (`step` > 0).
    fn new(e: i64, step: i64, step_y: i64) -> Self {
        EdgeWalk {
            quotient: e.div_euclid(step),
            remainder: e.rem_euclid(step),
            step,
            per_row: (step_y.div_euclid(step), step_y.rem_euclid(step)),
        }
    }

    /// E grows by step_y: r + b, q + a, and one more if the remainder reached s.
    #[inline(always)]
    fn next_row(&mut self) {
        let (a, b) = self.per_row;
        let remainder = self.remainder + b;
        let carry = i64::from(remainder >= self.step);
        self.remainder = remainder - carry * self.step;
        self.quotient += a + carry;
    }
}

/// The walks of the two edges that bound the rows of one part of a triangle, from `centre`, the
/// centre of its first row's first pixel: one lets in the pixels right of it (E grows along the
/// row), the other those left of it; neither is level (a level edge bounds no such part). A
/// function, always inlined, not a closure: the compiler kept closures out of line here (a call
/// per part and region, 6 % of the Phong pass's time), and an array's `map` too.
#[inline(always)]
fn walks(v: [[i64; 2]; 3], edges: [usize; 2], centre: [i64; 2]) -> (EdgeWalk, EdgeWalk) {
    let [(e0, x0, y0), (e1, x1, y1)] = [edge_at(v, edges[0], centre), edge_at(v, edges[1], centre)];
    if x0 > 0 {
        (EdgeWalk::new(e0, x0, y0), EdgeWalk::new(e1, -x1, y1))
    } else {
        (EdgeWalk::new(e1, x1, y1), EdgeWalk::new(e0, -x0, y0))
    }
}

/// Edge k's function at the pixel centre `centre` (in subpixels), biased by the top-left rule
/// (inside is ≥ 0), with its change per pixel along a row and down a column.
#[inline(always)]
fn edge_at(v: [[i64; 2]; 3], k: usize, centre: [i64; 2]) -> (i64, i64, i64) {
    let s = SUBPIXEL as i64;
    let (a, b) = (v[k], v[next(k)]);
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let top_left = dy < 0 || (dy == 0 && dx > 0);
    let e = edge_function(a, b, centre) + if top_left { 0 } else { -1 };
    (e, -dy * s, dx * s)
}

/// The corner after corner k (0, 1 or 2) around the triangle: (k + 1) mod 3, without the
/// division a `%` by 3 compiles to for an index the compiler cannot bound.
#[inline(always)]
fn next(k: usize) -> usize {
    if k == 2 { 0 } else { k + 1 }
}

/// The corners' indices from the highest (least y) to the lowest, corners of equal height in
/// index order: what a stable sort by y gives, by counting each corner's rank, without the
/// branches of compare-and-swaps (which way they go is as good as random from one region to the
/// next, so about half were mispredicted) or a sort call.
#[inline(always)]
fn by_height(v: [[i64; 2]; 3]) -> [usize; 3] {
    // Each corner's rank is the number of corners before it: higher, or as high and earlier.
    let [y0, y1, y2] = [v[0][1], v[1][1], v[2][1]];
    let rank = [
        usize::from(y1 < y0) + usize::from(y2 < y0),
        usize::from(y0 <= y1) + usize::from(y2 < y1),
        usize::from(y0 <= y2) + usize::from(y1 <= y2),
    ];
    let mut order = [0; 3];
    for (k, &r) in rank.iter().enumerate() {
        order[r] = k;
    }
    order
}

/// Twice the signed area of (a, b, p): positive when p lies to the left of a→b (y down).
fn edge_function(a: [i64; 2], b: [i64; 2], p: [i64; 2]) -> i64 {
    (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_by_height_are_a_stable_sort_and_next_is_the_following_corner() {
        assert_eq!([0, 1, 2].map(next), [1, 2, 0]);
        // Every assignment of three heights (ties included) to the corners.
        for code in 0..27 {
            let heights = [code % 3, code / 3 % 3, code / 9];
            let v = heights.map(|y| [0, y as i64]);
            let mut sorted = [0usize, 1, 2];
            sorted.sort_by_key(|&k| v[k][1]);
            assert_eq!(by_height(v), sorted, "heights {heights:?}");
        }
    }

    #[test]
    fn planes_reproduce_the_vertex_values() {
        let screen = [
            Vec2::new(1.0, 2.0),
            Vec2::new(9.0, 3.0),
            Vec2::new(4.0, 8.0),
        ];
        let planes = Planes::new(screen, [[1.0, 0.0], [0.0, 5.0], [-2.0, 1.0]]).unwrap();
        for (p, want) in screen.iter().zip([[1.0, 0.0], [0.0, 5.0], [-2.0, 1.0]]) {
            let got = planes.at(*p);
            assert!((got[0] - want[0]).abs() < 1e-5 && (got[1] - want[1]).abs() < 1e-5);
        }
        assert!(Planes::new([Vec2::ZERO, Vec2::X, Vec2::new(2.0, 0.0)], [[0.0f32]; 3]).is_none());
    }

    #[test]
    fn shared_edges_are_drawn_exactly_once() {
        // A square of 8 × 8 px cut into two triangles along its diagonal, and a fan of triangles
        // around an off-grid centre: every pixel is visited once, none twice, none missed.
        let (w, h) = (16u32, 16u32);
        let mut counts = vec![0u32; (w * h) as usize];
        let mut data = vec![0u8; (4 * w * h) as usize];
        let centre = Vec2::new(8.3, 7.7);
        let ring: Vec<Vec2> = (0..7)
            .map(|k| {
                let a = k as f32 / 7.0 * std::f32::consts::TAU;
                centre + 6.5 * Vec2::new(a.cos(), a.sin())
            })
            .collect();
        for k in 0..ring.len() {
            let tri = [centre, ring[k], ring[(k + 1) % ring.len()]];
            let mut target = Target {
                data: &mut data,
                width: w,
                rows: 0..h,
            };
            fill_triangle(&mut target, tri, |i, j| {
                counts[(j * w + i) as usize] += 1;
                [0, 0, 0]
            });
        }
        assert!(counts.iter().all(|&c| c <= 1), "a pixel was drawn twice");
        // Pixels well inside the polygon are all covered.
        for j in 0..h {
            for i in 0..w {
                let p = Vec2::new(i as f32 + 0.5, j as f32 + 0.5);
                if (p - centre).length() < 5.0 {
                    assert_eq!(counts[(j * w + i) as usize], 1, "hole at ({i}, {j})");
                }
            }
        }
    }

    /// Whether the triangle of snapped corners `v` (any winding) takes pixel (i, j): E_k ≥ 0 on
    /// all three edges with the top-left rule's bias, in 128-bit arithmetic (no overflow).
    fn accepts(v: [[i64; 2]; 3]) -> impl Fn(u32, u32) -> bool {
        let v = v.map(|p| p.map(i128::from));
        let edge = |a: [i128; 2], b: [i128; 2], p: [i128; 2]| {
            (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        };
        let area = edge(v[0], v[1], v[2]);
        let v = if area < 0 { [v[0], v[2], v[1]] } else { v };
        move |i, j| {
            let p = [i128::from(i) * 256 + 128, i128::from(j) * 256 + 128];
            area != 0
                && (0..3).all(|k| {
                    let (a, b) = (v[k], v[(k + 1) % 3]);
                    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                    let top_left = dy < 0 || (dy == 0 && dx > 0);
                    let e = edge(a, b, p);
                    e > 0 || (e == 0 && top_left)
                })
        }
    }

    #[test]
    fn spans_are_exactly_the_pixels_the_edge_functions_accept() {
        // Against a test of every pixel of the box: E_k ≥ 0 on all three edges, with the
        // top-left rule's bias, over many triangles (slivers, near-horizontal and vertical edges,
        // both windings, partly off the image).
        let mut seed = 12345u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        for case in 0..10_000 {
            let mut tri = [0; 3].map(|_| Vec2::new(40.0 * next() - 4.0, 40.0 * next() - 4.0));
            if case % 3 == 0 {
                tri[1].y = tri[0].y + 0.01 * next(); // near-horizontal edge
            }
            if case % 5 == 0 {
                tri[2].x = tri[1].x; // vertical edge
            }
            if case % 2 == 1 {
                // Vertices at whole and half pixels: on rows of pixel centres (where the pass
                // tests all three edges), with level edges through centres and corners.
                tri = tri.map(|p| (p * 2.0).round() / 2.0);
                if case % 4 == 1 {
                    tri[2].y = tri[(case / 4) % 2].y;
                }
            }
            let mut spans = vec![];
            covered_pixels(tri, 32, 0..32, |i, j| spans.push((i, j)));
            let mut brute = vec![];
            let snap = |p: Vec2| [(p.x * 256.0).round() as i64, (p.y * 256.0).round() as i64];
            let accepts = accepts(tri.map(snap));
            for j in 0..32 {
                for i in 0..32 {
                    if accepts(i, j) {
                        brute.push((i, j));
                    }
                }
            }
            assert_eq!(spans, brute, "triangle {tri:?}");
        }
    }

    #[test]
    fn snapping_rounds_as_f32_round_does_within_the_limit() {
        // Every half-step and its neighbours over the range a panel uses, both signs, around the
        // limit, and the extremes: huge values and infinities, which clamp to the limit, and NaN
        // (0, as `as i64` gives it).
        let mut values = vec![0.0f32, -0.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY];
        values.extend([
            1e10f32,
            -1e10,
            9.3e18,
            -9.3e18,
            f32::MAX,
            f32::MIN,
            16_777_215.5,
        ]);
        let limit = SNAP_LIMIT as f32;
        for v in [limit, limit - 64.0, limit + 64.0, limit - 0.5] {
            values.extend([v, v.next_up(), v.next_down()]);
        }
        for k in -600_000..600_000 {
            let v = k as f32 * 0.5;
            values.extend([v, v.next_up(), v.next_down()]);
        }
        let round = |v: f32| (v.round() as i64).clamp(-SNAP_LIMIT, SNAP_LIMIT);
        for v in values {
            let want = [round(v), round(-v)];
            let got = snap(Vec2::new(v, -v) / SUBPIXEL);
            let scaled = Vec2::new(v, -v) / SUBPIXEL * SUBPIXEL;
            assert_eq!(got, [round(scaled.x), round(scaled.y)], "{v}");
            if scaled.x == v {
                assert_eq!(got, want, "{v}");
            }
        }
    }

    #[test]
    fn spans_in_bands_are_the_whole_triangles_spans_even_with_far_corners() {
        // A triangle's spans visited band by band, in bands of 1 to 40 rows, are those of one
        // visit of every row, and each span's ends are exact against the edge functions of the
        // snapped corners. Large, thin and tall triangles, partly off the image, and corners up
        // to 10¹² pixels away (clamped to the snapping limit: no integer overflows).
        let mut seed = 777u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        let (width, height) = (300, 2000);
        for case in 0..400 {
            let mut tri = [0; 3].map(|_| Vec2::new(340.0 * next() - 20.0, 2100.0 * next() - 50.0));
            if case % 4 == 0 {
                tri[1].x = tri[0].x + 0.3 * next(); // a sliver, nearly vertical
            }
            if case % 7 == 0 {
                tri[2] = Vec2::new(-3e6 * next(), 5e6 * (next() - 0.5)); // a million px away
            }
            if case % 11 == 0 {
                tri[0] = Vec2::new(1e12 * (next() - 0.5), -1e12 * next()); // beyond the limit
            }
            let mut whole = vec![];
            covered_spans(tri, width, 0..height, |j, c| whole.push((j, c)));
            let band_rows = 1 + case as u32 % 40;
            let mut banded = vec![];
            for first in (0..height).step_by(band_rows as usize) {
                let rows = first..(first + band_rows).min(height);
                covered_spans(tri, width, rows, |j, c| banded.push((j, c)));
            }
            assert_eq!(banded, whole, "triangle {tri:?}, bands of {band_rows}");
            let accepts = accepts(tri.map(snap));
            let mut last_row = None;
            let mut visited = vec![false; height as usize];
            for (j, columns) in &whole {
                assert!(last_row < Some(*j), "row {j} twice or out of order");
                last_row = Some(*j);
                visited[*j as usize] = true;
                assert!(
                    !columns.is_empty() && columns.end <= width,
                    "row {j}: {columns:?}"
                );
                assert!(accepts(columns.start, *j) && accepts(columns.end - 1, *j));
                assert!(
                    columns.start == 0 || !accepts(columns.start - 1, *j),
                    "row {j}"
                );
                assert!(columns.end == width || !accepts(columns.end, *j), "row {j}");
            }
            // No row the edge functions accept a pixel of is left out (rows checked at the
            // span ends' columns and the image's first and last column).
            for j in (0..height).filter(|&j| !visited[j as usize]) {
                assert!(!accepts(0, j) && !accepts(width - 1, j), "row {j} missing");
            }
        }
    }

    #[test]
    fn rows_restrict_the_pass() {
        // A band holding rows 2..4 only: the pass stays inside it and writes at band offsets.
        let mut data = vec![0u8; 4 * 8 * 2];
        let mut visited = vec![];
        let mut target = Target {
            data: &mut data,
            width: 8,
            rows: 2..4,
        };
        let tri = [Vec2::ZERO, Vec2::new(8.0, 0.0), Vec2::new(0.0, 8.0)];
        fill_triangle(&mut target, tri, |_, j| {
            visited.push(j);
            [1, 2, 3]
        });
        assert!(!visited.is_empty() && visited.iter().all(|j| (2..4).contains(j)));
        assert_eq!(&data[..4], &[1, 2, 3, 255]);
    }
}
