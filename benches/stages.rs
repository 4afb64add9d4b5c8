//! Each stage of a render, on one thread unless the name says otherwise.
//!
//! `cargo bench --bench stages` (add a filter, e.g. `-- phong`, to run some).

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use phong_figures::output::{PngCompression, encode_png};
use phong_figures::raster;
use phong_figures::{Scene, Shader, ShadingMode, normals, render, tradeoff, triangulate};

/// A pool of one thread: the passes' parallel loops run on it sequentially.
fn one_thread() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool")
}

fn mesh_stages(c: &mut Criterion) {
    let mut group = c.benchmark_group("triangulate");
    for vertices in [400, 6400, 102_400] {
        group.bench_with_input(BenchmarkId::from_parameter(vertices), &vertices, |b, &v| {
            b.iter(|| triangulate::sphere_mesh(black_box(v)).unwrap())
        });
    }
    group.finish();
    let mesh = triangulate::sphere_mesh(6400).unwrap();
    c.bench_function("normals/6400", |b| {
        b.iter(|| {
            let faces = normals::face_normals(black_box(&mesh));
            normals::vertex_normals(&mesh, &faces)
        })
    });
}

/// The per-pixel passes alone (regions set up, no mask, no composite), at 6,400 vertices, through
/// the same functions `render` calls.
fn raster_stages(c: &mut Criterion) {
    let mesh = triangulate::sphere_mesh(6400).unwrap();
    let faces = normals::face_normals(&mesh);
    let vertex_normals = normals::vertex_normals(&mesh, &faces);
    let scene = Scene::default();
    let shader = Shader::new(&scene);
    let flat: Vec<_> = (0..mesh.num_triangles())
        .map(|t| {
            let [a, b, c] = mesh.corners(t);
            shader.shade((a + b + c) / 3.0, faces[t])
        })
        .collect();
    let gouraud: Vec<_> = mesh
        .positions
        .iter()
        .zip(&vertex_normals)
        .map(|(p, n)| shader.shade(*p, *n))
        .collect();
    let mut group = c.benchmark_group("pass");
    for size in [512, 1024] {
        let camera = Scene {
            size,
            ..Scene::default()
        }
        .camera();
        let mut pixmap = raster::new_pixmap(camera).unwrap();
        let mask = raster::disc_mask(camera).unwrap();
        let pool = one_thread();
        group.bench_function(BenchmarkId::new("flat", size), |b| {
            b.iter(|| {
                pool.install(|| raster::draw_flat(&mut pixmap, camera, &mesh, &flat, &shader))
            })
        });
        // The same flat colours through the per-pixel pass's edge-function rasteriser, for
        // comparison with tiny-skia's path fills.
        let regions = raster::regions(camera, &mesh);
        let program = raster::FlatProgram::new(&flat, &shader);
        group.bench_function(BenchmarkId::new("flat-edge-functions", size), |b| {
            b.iter(|| pool.install(|| raster::draw(&mut pixmap, &regions, &program)))
        });
        group.bench_function(BenchmarkId::new("gouraud", size), |b| {
            b.iter(|| {
                pool.install(|| raster::draw_gouraud(&mut pixmap, camera, &mesh, &gouraud, &shader))
            })
        });
        group.bench_function(BenchmarkId::new("phong", size), |b| {
            b.iter(|| {
                pool.install(|| {
                    raster::draw_phong(&mut pixmap, camera, &mesh, &vertex_normals, &shader)
                })
            })
        });
        group.bench_function(BenchmarkId::new("analytic", size), |b| {
            b.iter(|| pool.install(|| raster::draw_analytic(&mut pixmap, camera, &mask, &shader)))
        });
        group.bench_function(BenchmarkId::new("mask+composite", size), |b| {
            b.iter(|| {
                pool.install(|| {
                    let mask = raster::silhouette_mask(camera, &mesh).unwrap();
                    raster::composite(&mut pixmap, &mask, scene.background)
                })
            })
        });
        group.bench_function(BenchmarkId::new("phong-all-threads", size), |b| {
            b.iter(|| raster::draw_phong(&mut pixmap, camera, &mesh, &vertex_normals, &shader))
        });
        group.bench_function(BenchmarkId::new("flat-all-threads", size), |b| {
            b.iter(|| raster::draw_flat(&mut pixmap, camera, &mesh, &flat, &shader))
        });
    }
    group.finish();
}

fn encode_and_render(c: &mut Criterion) {
    let scene = Scene {
        size: 1024,
        vertices: 6400,
        ..Scene::default()
    };
    let pixmap = render(&scene).unwrap();
    let mut group = c.benchmark_group("encode/1024");
    for (name, level) in [
        ("fast", PngCompression::Fast),
        ("balanced", PngCompression::Balanced),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| encode_png(&pixmap, 300.0, level).unwrap())
        });
    }
    group.finish();
    let mut group = c.benchmark_group("render/1024/6400");
    for shading in ShadingMode::ALL {
        let scene = Scene {
            shading,
            ..scene.clone()
        };
        let pool = one_thread();
        group.bench_function(shading.name(), |b| {
            b.iter(|| pool.install(|| render(black_box(&scene)).unwrap()))
        });
    }
    group.finish();
}

/// The frames the trade-off times, through the same function (`tradeoff::timed_frame`: render
/// then encode), on all threads as `phong-figures tradeoff` runs them.
fn tradeoff_frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("tradeoff/512");
    for mode in tradeoff::MODES {
        for vertices in [400, 6400] {
            let scene = Scene {
                shading: mode,
                vertices,
                ..Scene::default()
            };
            group.bench_function(BenchmarkId::new(mode.name(), vertices), |b| {
                b.iter(|| tradeoff::timed_frame(&scene, PngCompression::Balanced).unwrap())
            });
        }
    }
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

criterion_group! { name = stages; config = config(); targets = mesh_stages, raster_stages, encode_and_render, tradeoff_frames }
criterion_main!(stages);
