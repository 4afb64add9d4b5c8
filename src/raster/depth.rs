//! Hidden surfaces for the oblique terrain view: a depth buffer in the per-pixel pass, an exact
//! back-to-front order for fills that cannot test depth, the outline of overlapping triangles,
//! and colours for the anti-aliased fringe beyond them.
//!
//! Depth is the view-space z of each vertex (larger is nearer), an affine function of the pixel
//! position inside a triangle under the orthographic camera, so it is interpolated with the same
//! `Planes` as the attributes and compared at the pixel centre. Each band keeps its own depth
//! buffer and draws its regions in region order (the first of two equal depths wins), so the
//! image is the same on any number of threads.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use glam::{Vec2, Vec3};
use tiny_skia::{Mask, PathBuilder, Pixmap};

use super::per_pixel::{Planes, covered_pixels};
use super::{PixelProgram, Region, bin_by_band, for_each_band, mask_of};
use crate::Error;
use crate::scene::Camera;
use crate::triangulate::Mesh;

#[inline]
fn centre(i: u32, j: u32) -> Vec2 {
    Vec2::new(i as f32 + 0.5, j as f32 + 0.5)
}

/// The depth plane of a region: `depth` holds one view-space z per mesh vertex.
fn depth_plane(region: &Region, depth: &[f32]) -> Option<Planes<1>> {
    Planes::new(region.corners, region.carriers.map(|v| [depth[v as usize]]))
}

/// Fills the regions with a mode's colours where each is the nearest so far: a depth buffer per
/// band of rows, in parallel. `depth`: one view-space z per mesh vertex, larger nearer.
pub fn draw_depth<P: PixelProgram>(
    pixmap: &mut Pixmap,
    regions: &[Region],
    depth: &[f32],
    program: &P,
) {
    let width = pixmap.width();
    let bins = bin_by_band(regions, pixmap);
    for_each_band(pixmap, |band, target| {
        let first = target.rows.start;
        let mut nearest = vec![f32::NEG_INFINITY; (width * target.rows.len() as u32) as usize];
        for &index in &bins[band] {
            let region = &regions[index as usize];
            let (Some(plane), Some(setup)) = (depth_plane(region, depth), program.setup(region))
            else {
                continue;
            };
            let data = &mut *target.data;
            covered_pixels(region.corners, width, target.rows.clone(), |i, j| {
                let at = ((j - first) * width + i) as usize;
                let z = plane.at(centre(i, j))[0];
                if z > nearest[at] {
                    nearest[at] = z;
                    let [r, g, b] = program.pixel(&setup, i, j);
                    data[4 * at..4 * at + 4].copy_from_slice(&[r, g, b, 255]);
                }
            });
        }
    });
}

/// [`draw_depth`]'s colours before clamping and quantisation, one per pixel, row-major (NaN where
/// no region covers the pixel): for measurements and tests (one thread).
pub fn shade_float_depth<P: PixelProgram>(
    camera: Camera,
    regions: &[Region],
    depth: &[f32],
    program: &P,
) -> Vec<Vec3> {
    let size = camera.size;
    let mut out = vec![Vec3::NAN; (size * size) as usize];
    let mut nearest = vec![f32::NEG_INFINITY; out.len()];
    for region in regions {
        let (Some(plane), Some(setup)) = (depth_plane(region, depth), program.setup(region)) else {
            continue;
        };
        covered_pixels(region.corners, size, 0..size, |i, j| {
            let at = (j * size + i) as usize;
            let z = plane.at(centre(i, j))[0];
            if z > nearest[at] {
                nearest[at] = z;
                out[at] = program.colour(&setup, i, j);
            }
        });
    }
    out
}

/// The triangles of a heightfield mesh in an exact back-to-front (painter's) order for a camera
/// whose horizontal direction towards it is `towards` (world x, y).
///
/// Why it is exact: a pixel ray runs away from the camera horizontally, so of two surface points
/// on one ray the nearer has the larger (x, y)·towards. The triangles' (x, y) footprints tile the
/// convex square without overlapping, so the footprints crossed by the ray's horizontal line come
/// in one order, and between any two of them the line passes through a chain of neighbours across
/// shared edges. Ordering every pair of neighbours (the one on the camera's side of their shared
/// edge later) therefore orders every pair that can overlap on screen; the relation is acyclic for
/// disjoint convex footprints, and a topological sort (Kahn's, ties broken by the far-to-near key
/// of the centroid, then the index: deterministic) gives the order. It relies on the mesh being a
/// heightfield over a convex domain: for a general mesh (a sphere's far side, overhangs) it is not.
pub fn back_to_front(mesh: &Mesh, towards: Vec2) -> Vec<usize> {
    let n = mesh.num_triangles();
    let u = towards.as_dvec2();
    let xy = |v: u32| mesh.positions[v as usize].truncate().as_dvec2();
    let mut edges: HashMap<(u32, u32), usize> = HashMap::with_capacity(3 * n / 2);
    let mut later: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut waiting = vec![0u32; n];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b, third) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
            let key = (a.min(b), a.max(b));
            let Some(other) = edges.remove(&key) else {
                edges.insert(key, t);
                continue;
            };
            let (pa, pb) = (xy(a), xy(b));
            let along = (pb - pa).perp_dot(u);
            if along == 0.0 {
                continue; // the ray's horizontal line never crosses this edge
            }
            let side = (pb - pa).perp_dot(xy(third) - pa);
            // t is on the camera's side (nearer) when it lies where +towards points.
            let (far, near) = if (side > 0.0) == (along > 0.0) {
                (other, t)
            } else {
                (t, other)
            };
            later[far].push(near);
            waiting[near] += 1;
        }
    }
    let key = |t: usize| {
        let [a, b, c] = mesh.corners(t);
        ((a + b + c).truncate().as_dvec2().dot(u) as f32).to_bits() as i32
    };
    // Order-preserving integer key of an f32 (negative floats reversed).
    let ordered = |t: usize| {
        let k = key(t);
        if k < 0 { i32::MIN - k - 1 } else { k }
    };
    let mut ready: BinaryHeap<Reverse<(i32, usize)>> = (0..n)
        .filter(|&t| waiting[t] == 0)
        .map(|t| Reverse((ordered(t), t)))
        .collect();
    let mut order = Vec::with_capacity(n);
    while let Some(Reverse((_, t))) = ready.pop() {
        order.push(t);
        for &near in &later[t] {
            waiting[near] -= 1;
            if waiting[near] == 0 {
                ready.push(Reverse((ordered(near), near)));
            }
        }
    }
    debug_assert_eq!(
        order.len(),
        n,
        "invariant broken: the in-front relation had a cycle"
    );
    order
}

/// Anti-aliased coverage of the union of the regions' triangles (each added counter-clockwise so
/// overlapping ones add up under the winding rule): the outline of a view where triangles fold
/// over one another.
pub fn union_mask(camera: Camera, regions: &[Region]) -> Result<Mask, Error> {
    let mut builder = PathBuilder::new();
    for region in regions {
        let [a, mut b, mut c] = region.corners;
        if (b - a).perp_dot(c - a) < 0.0 {
            std::mem::swap(&mut b, &mut c);
        }
        builder.move_to(a.x, a.y);
        builder.line_to(b.x, b.y);
        builder.line_to(c.x, c.y);
        builder.close();
    }
    mask_of(camera, builder)
}

/// Gives the anti-aliased fringe its colours: every pixel the mask touches that no region drew
/// (alpha 0) takes the colour of its first drawn neighbour (of the eight, in a fixed order),
/// twice over. It replaces the radial skirts, which cannot follow an outline made of ridges.
pub fn fill_fringe(pixmap: &mut Pixmap, mask: &Mask) {
    let (w, h) = (pixmap.width() as i64, pixmap.height() as i64);
    let coverage = mask.data();
    const NEIGHBOURS: [(i64, i64); 8] = [
        (0, 1),
        (0, -1),
        (1, 0),
        (-1, 0),
        (1, 1),
        (-1, 1),
        (1, -1),
        (-1, -1),
    ];
    for _ in 0..2 {
        let before = pixmap.data().to_vec();
        let data = pixmap.data_mut();
        for j in 0..h {
            for i in 0..w {
                let at = (j * w + i) as usize;
                if coverage[at] == 0 || before[4 * at + 3] != 0 {
                    continue;
                }
                let found = NEIGHBOURS.iter().find_map(|&(di, dj)| {
                    let (x, y) = (i + di, j + dj);
                    let n = (y * w + x) as usize;
                    (x >= 0 && y >= 0 && x < w && y < h && before[4 * n + 3] == 255).then_some(n)
                });
                if let Some(n) = found {
                    data[4 * at..4 * at + 4].copy_from_slice(&before[4 * n..4 * n + 4]);
                }
            }
        }
    }
}
