//! Prints milliseconds per stage (median of warm renders) for each shading mode at 512 and
//! 1024 px and two mesh sizes, on the current rayon pool (set `RAYON_NUM_THREADS=1` for one core),
//! then the time and size of the PNG at each compression setting for 1024 px renders.
//!
//! `cargo run --release --example stage_table` (add `-- scaling` for how each stage grows with
//! image size and vertex count, with fitted exponents)

use std::time::{Duration, Instant};

use phong_figures::measure::log_log_slope;
use phong_figures::output::{PngCompression, encode_png, encode_png_with};
use phong_figures::tradeoff::timed_frame;
use phong_figures::{Scene, ShadingMode, render_frame};

const REPEATS: usize = 15;

fn median(mut xs: Vec<Duration>) -> f64 {
    xs.sort();
    xs[xs.len() / 2].as_secs_f64() * 1e3
}

fn main() {
    if std::env::args().any(|a| a == "scaling") {
        scaling();
        return;
    }
    stages();
    png_levels();
}

/// Median ms of `f` over `repeats` runs after one cold run.
fn median_of(repeats: usize, mut f: impl FnMut() -> Vec<Duration>) -> Vec<f64> {
    f();
    let runs: Vec<Vec<Duration>> = (0..repeats).map(|_| f()).collect();
    (0..runs[0].len())
        .map(|k| median(runs.iter().map(|r| r[k]).collect()))
        .collect()
}

/// How each stage grows: the shading pass and the encode against image size (6,400 vertices),
/// the mesh and normals against vertex count (at 256 px), with the fitted exponent.
/// `cargo run --release --example stage_table -- scaling` (set `RAYON_NUM_THREADS=1`).
fn scaling() {
    let sizes = [256u32, 512, 1024, 2048, 4096, 8192];
    println!("image size (6400 vertices): median ms of 3 warm frames, shade / PNG balanced");
    print!("{:<9}", "mode");
    for size in sizes {
        print!(" {size:>13}");
    }
    println!("  exponent shade / encode");
    for shading in ShadingMode::ALL {
        let rows: Vec<Vec<f64>> = sizes
            .iter()
            .map(|&size| {
                let scene = Scene {
                    size,
                    vertices: 6400,
                    shading,
                    ..Scene::default()
                };
                median_of(3, || {
                    let frame = render_frame(&scene).expect("the scene is valid");
                    let start = Instant::now();
                    let png = encode_png(&frame.pixmap, scene.dpi, PngCompression::Balanced);
                    let encode = start.elapsed();
                    std::hint::black_box(png.expect("encoding succeeds"));
                    vec![frame.times.shade, encode]
                })
            })
            .collect();
        print!("{:<9}", shading.name());
        for r in &rows {
            print!(" {:>6.1}/{:>6.1}", r[0], r[1]);
        }
        let fit = |k: usize| {
            let points: Vec<(f64, f64)> = sizes
                .iter()
                .zip(&rows)
                .map(|(&s, r)| (s as f64, r[k]))
                .collect();
            log_log_slope(points).unwrap_or(f64::NAN)
        };
        println!(
            "  {:.2} / {:.2} (in the side; 2 = per pixel)",
            fit(0),
            fit(1)
        );
    }
    let counts = [25u32, 100, 400, 1600, 6400, 25600, 102_400];
    println!();
    println!("vertex count (256 px, Phong): median ms of 3 warm frames");
    println!("{:>8} {:>10} {:>10}", "vertices", "mesh", "normals");
    let rows: Vec<Vec<f64>> = counts
        .iter()
        .map(|&vertices| {
            let scene = Scene {
                size: 256,
                vertices,
                ..Scene::default()
            };
            let r = median_of(3, || {
                // tradeoff's timed frame: the mesh made every time (no mesh cache).
                let (frame, _) =
                    timed_frame(&scene, PngCompression::Fast).expect("the scene is valid");
                vec![frame.times.triangulate, frame.times.normals]
            });
            println!("{vertices:>8} {:>10.3} {:>10.3}", r[0], r[1]);
            r
        })
        .collect();
    // Fitted over 400 vertices and more, where the fixed costs no longer dominate.
    let fit = |k: usize| {
        let points: Vec<(f64, f64)> = counts
            .iter()
            .zip(&rows)
            .filter(|(n, _)| **n >= 400)
            .map(|(&n, r)| (n as f64, r[k]))
            .collect();
        log_log_slope(points).unwrap_or(f64::NAN)
    };
    println!(
        "exponent (400 vertices and up): mesh {:.2}, normals {:.2}",
        fit(0),
        fit(1)
    );
}

/// Encoding time (median of REPEATS) and file size of a 1024 px, 6,400-vertex render of each mode
/// for the png crate's settings: fdeflate, zlib levels 1–9, each with the adaptive filter,
/// fdeflate with the Up filter (png's `Fastest`), and zlib 2–3 with one fixed filter. The renders
/// are opaque, so each is written as RGB.
fn png_levels() {
    use png::{DeflateCompression, Filter};
    let mut settings = vec![
        (
            "fdeflate+up",
            DeflateCompression::FdeflateUltraFast,
            Filter::Up,
        ),
        (
            "fdeflate",
            DeflateCompression::FdeflateUltraFast,
            Filter::Adaptive,
        ),
    ];
    let names = [
        "zlib-1", "zlib-2", "zlib-3", "zlib-4", "zlib-5", "zlib-6", "zlib-7", "zlib-8", "zlib-9",
    ];
    for (level, name) in (1..=9).zip(names) {
        settings.push((name, DeflateCompression::Level(level), Filter::Adaptive));
    }
    // Balanced is zlib-3 with Paeth on every row; its neighbours for comparison.
    settings.push(("zlib-2+paeth", DeflateCompression::Level(2), Filter::Paeth));
    settings.push(("zlib-3+paeth", DeflateCompression::Level(3), Filter::Paeth));
    settings.push(("zlib-3+up", DeflateCompression::Level(3), Filter::Up));
    println!();
    println!("PNG encoding at 1024 px, 6400 vertices: median ms / KB");
    print!("{:<13}", "setting");
    for shading in ShadingMode::ALL {
        print!(" {:>17}", shading.name());
    }
    println!();
    let frames: Vec<_> = ShadingMode::ALL
        .iter()
        .map(|&shading| {
            let scene = Scene {
                size: 1024,
                vertices: 6400,
                shading,
                ..Scene::default()
            };
            render_frame(&scene).expect("the scene is valid").pixmap
        })
        .collect();
    for (name, deflate, filter) in settings {
        print!("{name:<13}");
        for pixmap in &frames {
            let mut times = vec![];
            let mut size = 0;
            for _ in 0..REPEATS {
                let start = Instant::now();
                let png =
                    encode_png_with(pixmap, 300.0, deflate, filter).expect("encoding succeeds");
                times.push(start.elapsed());
                size = png.len();
            }
            print!(" {:>8.1} / {:>5.0}", median(times), size as f64 / 1024.0);
        }
        println!();
    }
    // The default: zlib-3 + Paeth in 64-row strips deflated in parallel (output::encode_png).
    print!("{:<13}", "balanced");
    for pixmap in &frames {
        let mut times = vec![];
        let mut size = 0;
        for _ in 0..REPEATS {
            let start = Instant::now();
            let png = encode_png(pixmap, 300.0, PngCompression::Balanced).expect("encodes");
            times.push(start.elapsed());
            size = png.len();
        }
        print!(" {:>8.1} / {:>5.0}", median(times), size as f64 / 1024.0);
    }
    println!();
}

fn stages() {
    let threads = rayon::current_num_threads();
    println!("median of {REPEATS} warm renders, {threads} thread(s); times in ms");
    println!(
        "{:<9} {:>5} {:>6} {:>10} {:>8} {:>8} {:>8} {:>8}",
        "mode", "size", "verts", "triangles", "mesh", "normals", "shade", "encode"
    );
    for size in [512, 1024] {
        for vertices in [400, 6400] {
            for shading in ShadingMode::ALL {
                if shading == ShadingMode::Analytic && vertices != 400 {
                    continue;
                }
                let scene = Scene {
                    size,
                    vertices,
                    shading,
                    ..Scene::default()
                };
                let mut stages: [Vec<Duration>; 4] = Default::default();
                let mut triangles = 0;
                for _ in 0..REPEATS + 1 {
                    // tradeoff's timed frame: the mesh made every time (no mesh cache), then
                    // the balanced encode timed.
                    let (frame, encode) =
                        timed_frame(&scene, PngCompression::Balanced).expect("the scene is valid");
                    triangles = frame.mesh.map_or(0, |m| m.mesh.num_triangles());
                    let t = frame.times;
                    for (v, d) in stages
                        .iter_mut()
                        .zip([t.triangulate, t.normals, t.shade, encode])
                    {
                        v.push(d);
                    }
                }
                let [m, n, s, e] = stages.map(|mut v| {
                    v.remove(0); // the cold run
                    median(v)
                });
                let verts = if shading.uses_mesh() {
                    vertices.to_string()
                } else {
                    "-".into()
                };
                println!(
                    "{:<9} {:>5} {:>6} {:>10} {:>8.2} {:>8.2} {:>8.2} {:>8.2}",
                    shading.name(),
                    size,
                    verts,
                    triangles,
                    m,
                    n,
                    s,
                    e
                );
            }
        }
    }
}
