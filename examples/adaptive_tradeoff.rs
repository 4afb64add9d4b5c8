//! Uniform against adaptive meshes at equal vertex counts: RMS error against the analytic
//! reference (8-bit levels, interior pixels) and the median render time, for Gouraud and Phong on
//! the sphere and two terrains. Prints a Markdown table.
//!
//! `cargo run --release --example adaptive_tradeoff` (the machine is shared: times are noisy).

use std::time::{Duration, Instant};

use phong_figures::TerrainPreset;
use phong_figures::measure::{error_stats, in_interior};
use phong_figures::sun::sun_directional;
use phong_figures::{MeshKind, Object};
use phong_figures::{Scene, ShadingMode, render, render_frame};

const REPEATS: usize = 7;

fn main() -> Result<(), phong_figures::Error> {
    let objects = [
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
    ];
    println!(
        "| object | mode | vertices | uniform RMSE | adaptive RMSE | uniform ms | adaptive ms |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (name, object) in objects {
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
