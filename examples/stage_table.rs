//! Prints milliseconds per stage (median of warm renders) for each shading mode at 512 and
//! 1024 px and two mesh sizes, on the current rayon pool (set `RAYON_NUM_THREADS=1` for one core).
//!
//! `cargo run --release --example stage_table`

use std::time::{Duration, Instant};

use phong_figures::output::{PngCompression, encode_png};
use phong_figures::{Scene, ShadingMode, render_frame};

const REPEATS: usize = 15;

fn median(mut xs: Vec<Duration>) -> f64 {
    xs.sort();
    xs[xs.len() / 2].as_secs_f64() * 1e3
}

fn main() {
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
