//! The memory estimate is an upper bound: for accepted scenes at small sizes, the heap's real
//! peak while a figure is rendered, composed and encoded never exceeds
//! `budget::figure_bytes` (or `budget::scene_bytes` for one image).
//!
//! A test binary of its own, so its counting global allocator sees only these tests; they run
//! one at a time (a mutex), so the peak is each figure's own.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use phong_figures::Object;
use phong_figures::budget;
use phong_figures::figure::{self, Layout as FigureLayout, Overlays, PanelSize, SweepParam};
use phong_figures::output::{PngCompression, encode_png};
use phong_figures::{Scene, ShadingMode};
use proptest::prelude::*;

struct Counting;

static NOW: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call to the system allocator unchanged; only counts the bytes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is passed on as it is.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = NOW.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as above.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            let now = NOW.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(p, layout) };
        NOW.fetch_sub(layout.size(), Ordering::SeqCst);
    }

    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as above.
        let q = unsafe { System.realloc(p, layout, new_size) };
        if !q.is_null() {
            if new_size >= layout.size() {
                let now = NOW.fetch_add(new_size - layout.size(), Ordering::SeqCst)
                    + (new_size - layout.size());
                PEAK.fetch_max(now, Ordering::SeqCst);
            } else {
                NOW.fetch_sub(layout.size() - new_size, Ordering::SeqCst);
            }
        }
        q
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// The heap's peak above what was in use when `work` started. The first call first renders a
/// small captioned figure, so that what a process loads once (the caption fonts, the thread
/// pool: [`budget::BASE_BYTES`], which [`tight`] leaves out) is not counted against whichever
/// case happens to run first.
fn peak_of(work: impl FnOnce()) -> usize {
    static WARM: std::sync::Once = std::sync::Once::new();
    WARM.call_once(|| {
        let s = scene(32, 50, 0, ShadingMode::Phong);
        let fig = figure::terms(&s, layout(32), Overlays::default());
        let sheet = fig.render(&Default::default()).unwrap();
        encode_png(&sheet, 300.0, PngCompression::Fast).unwrap();
    });
    let base = NOW.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    work();
    PEAK.load(Ordering::SeqCst) - base
}

/// The estimate with 1 MiB of fixed overhead instead of [`budget::BASE_BYTES`] (16 MiB, room
/// for a whole run's fonts and pools), so that at these small sizes the per-pixel and
/// per-vertex terms are what is tested.
fn tight(estimate: u64) -> u64 {
    estimate - budget::BASE_BYTES + (1 << 20)
}

fn layout(size: u32) -> FigureLayout {
    FigureLayout {
        size: PanelSize::Pixels(size),
        columns: None,
        dpi: 300.0,
        caption_pt: 9.0,
    }
}

fn scene(size: u32, vertices: u32, object: u8, shading: ShadingMode) -> Scene {
    Scene {
        size,
        vertices,
        shading,
        object: match object {
            0 => Object::Sphere,
            1 => Object::Ellipsoid {
                scale: glam::Vec3::new(2.0, 1.0, 0.5),
                normals: Default::default(),
            },
            _ => Object::Terrain {
                preset: Default::default(),
                seed: 1,
            },
        },
        // 3: the terrain from 35° up, whose analytic mode meshes densely for its depth test.
        view: (object == 3).then_some(phong_figures::View {
            elevation: 35.0,
            azimuth: 180.0,
        }),
        ..Scene::default()
    }
}

#[test]
fn the_estimate_bounds_the_oblique_analytic_views_dense_mesh() {
    // About one vertex per 2 × 2 pixels, whatever --vertices says: 16,384 at 256 px.
    let s = scene(256, 25, 3, ShadingMode::Analytic);
    s.validate().unwrap();
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let estimate = budget::scene_bytes(&s, Overlays::default());
    let peak = peak_of(|| {
        let pixmap = figure::render_panel(&s, Overlays::default()).unwrap();
        encode_png(&pixmap, 300.0, PngCompression::Fast).unwrap();
    });
    assert!(
        peak as u64 <= tight(estimate),
        "peak {peak} B above the estimate {estimate} B"
    );
}

fn check_figure(fig: &figure::Figure) {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let threads = rayon::current_num_threads();
    let estimate = budget::figure_bytes(fig, threads).unwrap();
    let peak = peak_of(|| {
        let sheet = fig.render(&Default::default()).unwrap();
        let png = encode_png(&sheet, 300.0, PngCompression::Fast).unwrap();
        assert!(!png.is_empty());
    });
    assert!(
        peak as u64 <= tight(estimate),
        "{} panels: peak {peak} B above the estimate {estimate} B",
        fig.panels.len()
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn the_estimate_bounds_the_peak_of_every_figure_kind(
        size in 16u32..160,
        vertices in 5u32..3000,
        object in 0u8..4,
        kind in 0u8..3,
        count in 1usize..6,
    ) {
        let modes = [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Analytic];
        let base = scene(size, vertices, object, ShadingMode::Phong);
        prop_assume!(base.validate().is_ok());
        let overlays = Overlays { wireframe: count % 2 == 0, ..Overlays::default() };
        let fig = match kind {
            0 => figure::compare(&base, &modes[..count.min(4)], layout(size), overlays),
            1 => figure::terms(&base, layout(size), overlays),
            _ => {
                let values: Vec<f32> = (0..count).map(|k| 2f32.powi(k as i32)).collect();
                figure::sweep(&base, SweepParam::Shininess, &values, layout(size), overlays)
            }
        };
        prop_assume!(fig.panel_scenes().is_ok());
        check_figure(&fig);
    }

    #[test]
    fn the_estimate_bounds_the_peak_of_one_image(
        size in 16u32..256,
        vertices in 5u32..5000,
        object in 0u8..4,
        mode in 0usize..4,
    ) {
        let s = scene(size, vertices, object, ShadingMode::ALL[mode]);
        prop_assume!(s.validate().is_ok());
        let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
        let overlays = Overlays { wireframe: mode % 2 == 0, ..Overlays::default() };
        let estimate = budget::scene_bytes(&s, overlays);
        let peak = peak_of(|| {
            let pixmap = figure::render_panel(&s, overlays).unwrap();
            encode_png(&pixmap, 300.0, PngCompression::Best).unwrap();
        });
        prop_assert!(peak as u64 <= tight(estimate), "peak {} B above the estimate {} B", peak, estimate);
    }
}
