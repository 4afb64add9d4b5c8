//! Uniform against adaptive meshes at equal vertex counts: RMS error against the analytic
//! reference (8-bit levels, interior pixels) and the median render time, for Gouraud and Phong on
//! the sphere and two terrains. Prints a Markdown table.
//!
//! `cargo run --release --example adaptive_tradeoff` (the machine is shared: times are noisy).
//!
//! `cargo run --release --example adaptive_tradeoff -- ladder [MAX_VERTICES] [REPEATS]` measures
//! instead the tradeoff's ladder (25 … 25,600 vertices, and on to `MAX_VERTICES`, default
//! 102,400) at 512 px through `tradeoff::measure`, for every mesh mode on the sphere and both
//! terrains: the meshing time (median of `REPEATS`, default 5, warm renders) uniform and
//! adaptive and their ratio, the float RMSE of each, and the fitted exponent of the meshing time
//! (least-squares slope of ln t against ln n from 400 vertices on).

use std::time::{Duration, Instant};

use phong_figures::TerrainPreset;
use phong_figures::measure::log_log_slope;
use phong_figures::measure::{error_stats, in_interior};
use phong_figures::output::PngCompression;
use phong_figures::sun::sun_directional;
use phong_figures::tradeoff::{self, MODES};
use phong_figures::{MeshKind, Object};
use phong_figures::{Scene, ShadingMode, render, render_frame};

const REPEATS: usize = 7;

fn main() -> Result<(), phong_figures::Error> {
    let mut args = std::env::args().skip(1);
    if args.next().as_deref() == Some("ladder") {
        let max = args
            .next()
            .map_or(102_400, |a| a.parse().expect("MAX_VERTICES"));
        let repeats = args.next().map_or(5, |a| a.parse().expect("REPEATS"));
        return ladder(max, repeats);
    }
    println!(
        "| object | mode | vertices | uniform RMSE | adaptive RMSE | uniform ms | adaptive ms |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (name, object) in objects() {
        for shading in [ShadingMode::Gouraud, ShadingMode::Phong] {
            for vertices in [400, 1600] {
                let mut scene = Scene {
                    size: 256,
                    vertices,
                    shading,
                    object,
                    ..Scene::default()
                };
                if name != "sphere" {
                    scene.light = sun_directional(315.0, 45.0);
                }
                let reference = render(&Scene {
                    shading: ShadingMode::Analytic,
                    ..scene.clone()
                })?;
                let camera = scene.camera();
                let keep = |i, j| {
                    if name == "sphere" {
                        in_interior(camera, i, j)
                    } else {
                        camera.pixel_centre(i, j).abs().max_element() < 0.9
                    }
                };
                let mut row = Vec::new();
                let mut times = Vec::new();
                for mesh in [MeshKind::Uniform, MeshKind::Adaptive] {
                    let scene = Scene {
                        mesh,
                        ..scene.clone()
                    };
                    let image = render(&scene)?;
                    row.push(error_stats(&image, &reference, keep).rmse);
                    let mut t: Vec<Duration> = (0..REPEATS)
                        .map(|_| {
                            let start = Instant::now();
                            render_frame(&scene).expect("valid");
                            start.elapsed()
                        })
                        .collect();
                    t.sort();
                    times.push(t[REPEATS / 2].as_secs_f64() * 1e3);
                }
                println!(
                    "| {name} | {} | {vertices} | {:.3} | {:.3} | {:.1} | {:.1} |",
                    shading.name(),
                    row[0],
                    row[1],
                    times[0],
                    times[1]
                );
            }
        }
    }
    Ok(())
}

fn objects() -> [(&'static str, Object); 3] {
    [
        ("sphere", Object::Sphere),
        (
            "terrain hills",
            Object::Terrain {
                preset: TerrainPreset::Hills,
                seed: 1,
            },
        ),
        (
            "terrain crater",
            Object::Terrain {
                preset: TerrainPreset::Crater,
                seed: 1,
            },
        ),
    ]
}

fn ladder(max: u32, repeats: usize) -> Result<(), phong_figures::Error> {
    let rungs: Vec<u32> = [25, 100, 400, 1600, 6400, 25_600, 102_400, 409_600]
        .into_iter()
        .filter(|&n| n <= max)
        .collect();
    println!(
        "| object | mode | vertices | uniform ms | adaptive ms | ratio | uniform RMSE (float) | adaptive RMSE (float) |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|");
    let mut exponents = Vec::new();
    for (name, object) in objects() {
        let mut scene = Scene {
            size: 512,
            object,
            ..Scene::default()
        };
        if name != "sphere" {
            scene.light = sun_directional(315.0, 45.0);
        }
        let measure = |mesh| {
            let scene = Scene {
                mesh,
                ..scene.clone()
            };
            tradeoff::measure(&scene, &MODES, &rungs, repeats, PngCompression::Fast)
        };
        let (uniform, adaptive) = (measure(MeshKind::Uniform)?, measure(MeshKind::Adaptive)?);
        for mode in MODES {
            let rows: Vec<_> = uniform
                .iter()
                .zip(&adaptive)
                .filter(|(u, _)| u.mode == mode)
                .collect();
            for (u, a) in &rows {
                println!(
                    "| {name} | {} | {} | {:.3} | {:.3} | {:.2} | {:.4} | {:.4} |",
                    mode.name(),
                    u.requested,
                    u.times.triangulate,
                    a.times.triangulate,
                    a.times.triangulate / u.times.triangulate,
                    u.rmse_float,
                    a.rmse_float
                );
            }
            let fit = |pick: &dyn Fn(&(&tradeoff::Measurement, &tradeoff::Measurement)) -> f64| {
                let points: Vec<(f64, f64)> = rows
                    .iter()
                    .filter(|(u, _)| u.requested >= 400)
                    .map(|r| (r.0.requested as f64, pick(r)))
                    .collect();
                log_log_slope(points).unwrap_or(f64::NAN)
            };
            exponents.push((
                name,
                mode,
                fit(&|(u, _)| u.times.triangulate),
                fit(&|(_, a)| a.times.triangulate),
            ));
        }
    }
    println!();
    println!("| object | mode | exponent uniform | exponent adaptive |");
    println!("|---|---|---:|---:|");
    for (name, mode, u, a) in exponents {
        println!("| {name} | {} | {u:.2} | {a:.2} |", mode.name());
    }
    Ok(())
}
