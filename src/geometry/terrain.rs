//! Analytic heightfields z = h(x, y) over the square [−1, 1]², with exact normals.
//!
//! Each preset is a closed-form h with a closed-form gradient (h_x, h_y), so the exact normal
//! normalize(−h_x, −h_y, 1) is known at every point and the analytic shading mode works for
//! terrain as it does for the sphere. The mesh is built from samples of h (see [`grid_samples`])
//! and is only ever an approximation of it.
//!
//! The presets, with p = (x, y) and r² = x² + y²:
//!
//! ```text
//! hills   h = Σₖ aₖ · exp(−|p − cₖ|² / (2σₖ²))            k = 1..6, from --terrain-seed
//!         cₖ ∈ [−0.7, 0.7]², aₖ ∈ [0.15, 0.35], σₖ ∈ [0.15, 0.3]
//! waves   h = 0.15 · sin(1.5π·x) · sin(1.5π·y)
//! crater  h = 0.25 · exp(−((r² − 0.3025) / 0.12)²)  −  0.35 · exp(−r² / 0.12)
//!         a rim of radius 0.55 around a bowl; written in r² so it is smooth at the centre
//! ```

use glam::{DVec2, Vec3};

pub use crate::scene::TerrainPreset;

/// One Gaussian hill of the `hills` preset: a · exp(−|p − centre|² / (2σ²)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hill {
    /// Where the hill peaks.
    pub centre: DVec2,
    /// Its height a.
    pub height: f64,
    /// Its width σ.
    pub sigma: f64,
}

/// The wave number of `waves`: 1.5π gives three half-periods across the square each way.
const WAVE_K: f64 = 1.5 * std::f64::consts::PI;
const WAVE_AMPLITUDE: f64 = 0.15;
const CRATER_RIM: f64 = 0.25;
const CRATER_RIM_R2: f64 = 0.55 * 0.55;
const CRATER_RIM_WIDTH: f64 = 0.12;
const CRATER_DEPTH: f64 = 0.35;
const CRATER_BOWL_S2: f64 = 0.12;

/// A heightfield over [−1, 1]²: a preset, and for `hills` the hills its seed placed.
///
/// Arithmetic is in f64 so the gradient can be checked against finite differences of h to many
/// digits; positions and normals leave as f32 for the mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    /// Which formula.
    pub preset: TerrainPreset,
    /// The seed the hills were drawn from (the other presets do not use it).
    pub seed: u64,
    /// The hills of the `hills` preset (empty for the others).
    pub hills: Vec<Hill>,
}

/// How many Gaussians `hills` sums.
pub const NUM_HILLS: usize = 6;

impl Terrain {
    /// The terrain of a preset; `seed` places the hills and is ignored by the other presets.
    pub fn new(preset: TerrainPreset, seed: u64) -> Self {
        let hills = match preset {
            TerrainPreset::Hills => {
                let mut rng = SplitMix64(seed);
                (0..NUM_HILLS)
                    .map(|_| Hill {
                        centre: DVec2::new(rng.range(-0.7, 0.7), rng.range(-0.7, 0.7)),
                        height: rng.range(0.15, 0.35),
                        sigma: rng.range(0.15, 0.3),
                    })
                    .collect()
            }
            _ => Vec::new(),
        };
        Terrain {
            preset,
            seed,
            hills,
        }
    }

    /// The height h(x, y).
    pub fn height(&self, p: DVec2) -> f64 {
        match self.preset {
            TerrainPreset::Hills => self
                .hills
                .iter()
                .map(|hill| hill.height * gaussian(p - hill.centre, hill.sigma))
                .sum(),
            TerrainPreset::Waves => WAVE_AMPLITUDE * (WAVE_K * p.x).sin() * (WAVE_K * p.y).sin(),
            TerrainPreset::Crater => {
                let r2 = p.length_squared();
                let t = (r2 - CRATER_RIM_R2) / CRATER_RIM_WIDTH;
                CRATER_RIM * (-t * t).exp() - CRATER_DEPTH * (-r2 / CRATER_BOWL_S2).exp()
            }
        }
    }

    /// The exact gradient (∂h/∂x, ∂h/∂y).
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        match self.preset {
            // ∇[a·exp(−|d|²/2σ²)] = −a·d/σ² · exp(−|d|²/2σ²), d = p − c.
            TerrainPreset::Hills => self
                .hills
                .iter()
                .map(|hill| {
                    let d = p - hill.centre;
                    -hill.height * gaussian(d, hill.sigma) / (hill.sigma * hill.sigma) * d
                })
                .sum(),
            TerrainPreset::Waves => {
                let (sx, cx) = (WAVE_K * p.x).sin_cos();
                let (sy, cy) = (WAVE_K * p.y).sin_cos();
                WAVE_AMPLITUDE * WAVE_K * DVec2::new(cx * sy, sx * cy)
            }
            // h depends on u = r² only, so ∇h = h'(u) · 2p.
            TerrainPreset::Crater => {
                let r2 = p.length_squared();
                let t = (r2 - CRATER_RIM_R2) / CRATER_RIM_WIDTH;
                let rim = CRATER_RIM * (-t * t).exp() * (-2.0 * t / CRATER_RIM_WIDTH);
                let bowl = CRATER_DEPTH / CRATER_BOWL_S2 * (-r2 / CRATER_BOWL_S2).exp();
                2.0 * (rim + bowl) * p
            }
        }
    }

    /// The exact unit normal normalize(−h_x, −h_y, 1): always facing up (+z).
    pub fn normal(&self, p: DVec2) -> Vec3 {
        let g = self.gradient(p);
        glam::DVec3::new(-g.x, -g.y, 1.0).normalize().as_vec3()
    }

    /// The surface point (x, y, h(x, y)) above a point of the square: the lift for
    /// [`triangulate`](crate::triangulate::triangulate).
    pub fn point(&self, p: DVec2) -> Vec3 {
        Vec3::new(p.x as f32, p.y as f32, self.height(p) as f32)
    }

    /// ([`point`](Terrain::point)(p), [`normal`](Terrain::normal)(p)), bit for bit, with each
    /// exponential (or sine) that h and its gradient share evaluated once: the analytic mode
    /// needs both at every pixel.
    pub fn surface(&self, p: DVec2) -> (Vec3, Vec3) {
        let (height, gradient) = self.height_and_gradient(p);
        let point = Vec3::new(p.x as f32, p.y as f32, height as f32);
        let normal = glam::DVec3::new(-gradient.x, -gradient.y, 1.0).normalize();
        (point, normal.as_vec3())
    }

    /// ([`height`](Terrain::height)(p), [`gradient`](Terrain::gradient)(p)): the same terms,
    /// summed in the same order from the same starting values (−0 for `f64`'s `Sum`, +0 for
    /// `DVec2`'s), so the same bits.
    fn height_and_gradient(&self, p: DVec2) -> (f64, DVec2) {
        match self.preset {
            TerrainPreset::Hills => {
                let (mut height, mut gradient) = (-0.0, DVec2::ZERO);
                for hill in &self.hills {
                    let d = p - hill.centre;
                    let g = gaussian(d, hill.sigma);
                    height += hill.height * g;
                    gradient += -hill.height * g / (hill.sigma * hill.sigma) * d;
                }
                (height, gradient)
            }
            TerrainPreset::Waves => {
                let (sx, cx) = (WAVE_K * p.x).sin_cos();
                let (sy, cy) = (WAVE_K * p.y).sin_cos();
                (
                    WAVE_AMPLITUDE * sx * sy,
                    WAVE_AMPLITUDE * WAVE_K * DVec2::new(cx * sy, sx * cy),
                )
            }
            TerrainPreset::Crater => {
                let r2 = p.length_squared();
                let t = (r2 - CRATER_RIM_R2) / CRATER_RIM_WIDTH;
                let (rim, bowl) = (CRATER_RIM * (-t * t).exp(), (-r2 / CRATER_BOWL_S2).exp());
                let height = rim - CRATER_DEPTH * bowl;
                let slope =
                    rim * (-2.0 * t / CRATER_RIM_WIDTH) + CRATER_DEPTH / CRATER_BOWL_S2 * bowl;
                (height, 2.0 * slope * p)
            }
        }
    }
}

/// exp(−|d|²/(2σ²)).
fn gaussian(d: DVec2, sigma: f64) -> f64 {
    (-d.length_squared() / (2.0 * sigma * sigma)).exp()
}

/// Sample points of [−1, 1]² for about `vertices` mesh vertices: a triangular lattice (rows a
/// step·√3/2 apart, odd rows shifted by half a step) so the Delaunay triangles are near-equilateral
/// and no diagonal direction is favoured. Every row starts at x = −1 and ends at x = +1, and the
/// first and last rows lie on y = ∓1, so the square's boundary is covered exactly: the mesh's
/// outline is the square itself. At least 3×3 points.
pub fn grid_samples(vertices: u32) -> Vec<DVec2> {
    // Rows m ≈ (n − 1)·2/√3 + 1 for n columns (equilateral), give or take a row, whichever pair
    // (n, m) gives the count closest to the request; odd interior rows hold n + 1 points.
    let count = |n: u32, m: u32| n * m + m / 2 - u32::from(m.is_multiple_of(2));
    let target = vertices.max(9);
    let (columns, rows) = (3u32..)
        .take_while(|&n| n * n <= 4 * target)
        .flat_map(|n| {
            let ideal = ((n - 1) as f64 * 2.0 / 3f64.sqrt()).round() as u32 + 1;
            [ideal.saturating_sub(1), ideal, ideal + 1]
                .into_iter()
                .filter(|&m| m >= 3)
                .map(move |m| (n, m))
        })
        .min_by_key(|&(n, m)| count(n, m).abs_diff(target))
        .unwrap_or((3, 3));
    let step = 2.0 / (columns - 1) as f64;
    let mut points = Vec::with_capacity((columns * rows + rows) as usize);
    for j in 0..rows {
        let y = -1.0 + 2.0 * j as f64 / (rows - 1) as f64;
        if j % 2 == 0 || j == rows - 1 {
            points.extend((0..columns).map(|i| DVec2::new(-1.0 + i as f64 * step, y)));
        } else {
            points.push(DVec2::new(-1.0, y));
            points.extend((0..columns - 1).map(|i| DVec2::new(-1.0 + (i as f64 + 0.5) * step, y)));
            points.push(DVec2::new(1.0, y));
        }
        // Keep the right edge exact (−1 + (n − 1)·step can round off 1).
        if let Some(last) = points.last_mut() {
            last.x = 1.0;
        }
    }
    points
}

/// SplitMix64 (Steele, Lea and Flood, 2014): a tiny, well-known deterministic generator, so a
/// seed gives the same hills on every platform and every version of every dependency.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi), from the top 53 bits.
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::triangulate::triangulate;

    fn probes() -> impl Iterator<Item = DVec2> {
        (0..=20).flat_map(|j| (0..=20).map(move |i| DVec2::new(i as f64, j as f64) / 10.0 - 1.0))
    }

    #[test]
    fn gradients_match_central_differences_of_h() {
        let step = 1e-5;
        for preset in TerrainPreset::ALL {
            for seed in [0, 1, 42] {
                let terrain = Terrain::new(preset, seed);
                for p in probes() {
                    let dx = DVec2::new(step, 0.0);
                    let dy = DVec2::new(0.0, step);
                    let fd = DVec2::new(
                        terrain.height(p + dx) - terrain.height(p - dx),
                        terrain.height(p + dy) - terrain.height(p - dy),
                    ) / (2.0 * step);
                    let g = terrain.gradient(p);
                    assert!(
                        (g - fd).length() < 1e-7 * (1.0 + g.length()),
                        "{preset} seed {seed} at {p}: {g} vs {fd}"
                    );
                }
            }
        }
    }

    #[test]
    fn normals_are_unit_up_and_perpendicular_to_the_surface() {
        for preset in TerrainPreset::ALL {
            let terrain = Terrain::new(preset, 7);
            for p in probes() {
                let n = terrain.normal(p);
                assert!((n.length() - 1.0).abs() < 1e-6 && n.z > 0.0);
                // Tangents from finite differences of the lifted surface are perpendicular to n.
                let e = 1e-4;
                let tx = (terrain.point(p + DVec2::new(e, 0.0))
                    - terrain.point(p - DVec2::new(e, 0.0)))
                .normalize();
                let ty = (terrain.point(p + DVec2::new(0.0, e))
                    - terrain.point(p - DVec2::new(0.0, e)))
                .normalize();
                assert!(
                    n.dot(tx).abs() < 2e-3 && n.dot(ty).abs() < 2e-3,
                    "{preset} {p}"
                );
            }
        }
    }

    #[test]
    fn surface_is_point_and_normal_bit_for_bit() {
        // A dense grid over the square and a little beyond, the corners and centre, and points
        // far enough from every hill that the Gaussians underflow to 0.
        let mut points: Vec<DVec2> = (0..=200)
            .flat_map(|j| (0..=200).map(move |i| DVec2::new(i as f64, j as f64) / 90.0 - 1.1))
            .collect();
        points.extend([
            DVec2::ZERO,
            DVec2::ONE,
            DVec2::NEG_ONE,
            DVec2::new(40.0, -40.0),
        ]);
        let mut terrains: Vec<Terrain> = [0, 1, 7, 42]
            .into_iter()
            .flat_map(|seed| TerrainPreset::ALL.map(|preset| Terrain::new(preset, seed)))
            .collect();
        terrains.push(Terrain {
            hills: Vec::new(),
            ..Terrain::new(TerrainPreset::Hills, 0)
        });
        for terrain in &terrains {
            for &p in &points {
                let (point, normal) = terrain.surface(p);
                let (want_point, want_normal) = (terrain.point(p), terrain.normal(p));
                // Bits, so that −0 and +0 differ and NaN would fail.
                assert_eq!(
                    (
                        point.to_array().map(f32::to_bits),
                        normal.to_array().map(f32::to_bits)
                    ),
                    (
                        want_point.to_array().map(f32::to_bits),
                        want_normal.to_array().map(f32::to_bits)
                    ),
                    "{} seed {} at {p}",
                    terrain.preset,
                    terrain.seed
                );
                assert!(point == want_point && normal == want_normal);
            }
        }
    }

    #[test]
    fn presets_have_the_documented_shapes() {
        let waves = Terrain::new(TerrainPreset::Waves, 0);
        // sin(1.5π/3)² = 1 at x = y = 1/3: the crest.
        assert!((waves.height(DVec2::splat(1.0 / 3.0)) - 0.15).abs() < 1e-12);
        assert_eq!(waves.height(DVec2::ZERO), 0.0);
        let crater = Terrain::new(TerrainPreset::Crater, 0);
        // Bowl below the rim, rim above the plain, the centre a stationary point.
        let (centre, rim, plain) = (
            crater.height(DVec2::ZERO),
            crater.height(DVec2::new(0.6, 0.0)),
            crater.height(DVec2::new(1.0, 0.0)),
        );
        assert!(
            centre < -0.2 && rim > 0.15 && plain.abs() < 0.01,
            "{centre} {rim} {plain}"
        );
        assert_eq!(crater.gradient(DVec2::ZERO), DVec2::ZERO);
        // Hills are non-negative and peak somewhere above 0.15.
        let hills = Terrain::new(TerrainPreset::Hills, 3);
        assert_eq!(hills.hills.len(), NUM_HILLS);
        let peak = probes().map(|p| hills.height(p)).fold(0.0, f64::max);
        assert!(peak > 0.15 && probes().all(|p| hills.height(p) >= 0.0));
    }

    #[test]
    fn the_same_seed_gives_the_same_hills_and_another_seed_others() {
        let a = Terrain::new(TerrainPreset::Hills, 5);
        assert_eq!(a, Terrain::new(TerrainPreset::Hills, 5));
        assert_ne!(a.hills, Terrain::new(TerrainPreset::Hills, 6).hills);
        // Pinned to SplitMix64's published first output for seed 0, so the generator cannot
        // change silently (it would change every figure made with a seed).
        assert_eq!(SplitMix64(0).next_u64(), 0xE220_A839_7B1D_CDAF);
        // Seeds do not matter to the other presets.
        assert_eq!(
            Terrain::new(TerrainPreset::Crater, 1).height(DVec2::new(0.3, 0.2)),
            Terrain::new(TerrainPreset::Crater, 2).height(DVec2::new(0.3, 0.2))
        );
    }

    #[test]
    fn grid_tracks_the_budget_and_covers_the_square_exactly() {
        for n in [9u32, 25, 100, 400, 1600, 6400] {
            let points = grid_samples(n);
            let relative = (points.len() as f64 - n as f64).abs() / n as f64;
            assert!(relative < 0.15, "asked for {n}, got {}", points.len());
            assert!(points.iter().all(|p| p.abs().max_element() <= 1.0));
            let terrain = Terrain::new(TerrainPreset::Crater, 0);
            let mesh = triangulate(&points, |p| terrain.point(p)).unwrap();
            mesh.sanity_check().unwrap_or_else(|e| panic!("{n}: {e}"));
            // The projected triangles tile the square: total area 4, no holes, no overlaps.
            let area: f64 = (0..mesh.num_triangles())
                .map(|t| {
                    let [a, b, c] = mesh.corners(t).map(|p| p.truncate().as_dvec2());
                    0.5 * (b - a).perp_dot(c - a)
                })
                .sum();
            assert!((area - 4.0).abs() < 1e-9, "{n}: area {area}");
            // And the outline lies on the square's edges.
            for edge in &mesh.silhouette {
                for &v in &edge.vertices {
                    let p = mesh.positions[v as usize].truncate();
                    assert_eq!(p.abs().max_element(), 1.0, "{n}: outline vertex {p}");
                }
            }
        }
    }
}
