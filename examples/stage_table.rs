//! Prints milliseconds per stage (median of warm renders) for each shading mode at 512 and
//! 1024 px and two mesh sizes, on the current rayon pool (set `RAYON_NUM_THREADS=1` for one core),
//! then the time and size of the PNG at each compression setting for 1024 px renders.
//!
//! `cargo run --release --example stage_table`

use std::time::{Duration, Instant};

use phong_figures::output::{PngCompression, encode_png, encode_png_with};
use phong_figures::{Scene, ShadingMode, render_frame};

const REPEATS: usize = 15;

fn median(mut xs: Vec<Duration>) -> f64 {
    xs.sort();
    xs[xs.len() / 2].as_secs_f64() * 1e3
}

fn main() {
    stages();
    png_levels();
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
                    let frame = render_frame(&scene).expect("the scene is valid");
                    let start = Instant::now();
                    let png = encode_png(&frame.pixmap, scene.dpi, PngCompression::Balanced);
                    let encode = start.elapsed();
                    std::hint::black_box(png.expect("encoding succeeds"));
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
