//! Each stage of a render, on one thread unless the name says otherwise.
//!
//! `cargo bench --features bench --bench stages` (add a filter, e.g. `-- phong`, to run some; the
//! `bench` feature makes the stage modules timed here public, docs/design.md "The public API").

use std::hint::black_box;
use std::time::Duration;

use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use phong_figures::Object;
use phong_figures::output::{PngCompression, encode_png};
use phong_figures::raster;
use phong_figures::{
    Scene, Shader, ShadingMode, geometry, normals, render, render_frame, tradeoff,
};

/// A pool of one thread: the passes' parallel loops run on it sequentially.
fn one_thread() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool")
}

/// The process's CPU time (all its threads), for the one-thread passes: on this shared machine
/// wall-clock time also counts the time other engineers' builds hold the core, CPU time does not.
struct CpuTime(WallTime);

impl CpuTime {
    fn now() -> Duration {
        let mut t = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: `t` is a valid timespec to write into; the clock id is a constant.
        let status = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
        assert_eq!(status, 0, "clock_gettime(CLOCK_PROCESS_CPUTIME_ID) failed");
        Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
    }
}

impl Measurement for CpuTime {
    type Intermediate = Duration;
    type Value = Duration;
    fn start(&self) -> Duration {
        Self::now()
    }
    fn end(&self, start: Duration) -> Duration {
        Self::now() - start
    }
    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }
    fn zero(&self) -> Duration {
        Duration::ZERO
    }
    fn to_f64(&self, value: &Duration) -> f64 {
        value.as_nanos() as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        self.0.formatter()
    }
}

fn mesh_stages(c: &mut Criterion) {
    let mut group = c.benchmark_group("triangulate");
    for vertices in [400, 6400, 102_400] {
        group.bench_with_input(BenchmarkId::from_parameter(vertices), &vertices, |b, &v| {
            b.iter(|| geometry::sphere_mesh(black_box(v)).unwrap())
        });
    }
    // spade's Delaunay bulk load alone on the same sample points: most of the mesh stage (the
    // rest is the lift onto the sphere and reading the triangles back), and so its floor.
    for vertices in [400, 6400, 102_400] {
        let points: Vec<spade::Point2<f64>> = geometry::sphere::hemisphere_samples(vertices)
            .iter()
            .map(|p| spade::Point2::new(p.x, p.y))
            .collect();
        group.bench_with_input(
            BenchmarkId::new("spade-bulk-load-alone", vertices),
            &points,
            |b, points| {
                b.iter(|| {
                    spade::DelaunayTriangulation::<spade::Point2<f64>>::bulk_load_stable(black_box(
                        points.clone(),
                    ))
                    .unwrap()
                })
            },
        );
    }
    group.finish();
    // The adaptive meshes (geometry::adaptive::adaptive_mesh as render calls it: Gouraud's colour
    // interpolation, 512 px, the default light) against the sphere's uniform mesh.
    let scene = Scene {
        size: 512,
        shading: ShadingMode::Gouraud,
        ..Scene::default()
    };
    let shader = Shader::new(&scene);
    let colour = |p, n| shader.shade(p, n);
    let tolerance = 0.25 / scene.camera().scale() as f64;
    let hills = geometry::terrain::Terrain::new(geometry::terrain::TerrainPreset::Hills, 1);
    let gouraud = geometry::adaptive::Interpolation::Colour;
    let mut group = c.benchmark_group("adaptive");
    group.sample_size(10);
    for vertices in [400, 1600, 6400] {
        group.bench_with_input(
            BenchmarkId::new("sphere-uniform", vertices),
            &vertices,
            |b, &v| b.iter(|| geometry::sphere_mesh(black_box(v)).unwrap()),
        );
        group.bench_with_input(
            BenchmarkId::new("sphere-adaptive", vertices),
            &vertices,
            |b, &v| {
                b.iter(|| {
                    let sphere = geometry::adaptive::SphereMap;
                    geometry::adaptive::adaptive_mesh(
                        &sphere,
                        black_box(v),
                        tolerance,
                        gouraud,
                        colour,
                    )
                    .unwrap()
                })
            },
        );
        group.bench_with_input(
            BenchmarkId::new("hills-adaptive", vertices),
            &vertices,
            |b, &v| {
                b.iter(|| {
                    geometry::adaptive::adaptive_mesh(
                        &hills,
                        black_box(v),
                        tolerance,
                        gouraud,
                        colour,
                    )
                    .unwrap()
                })
            },
        );
    }
    group.finish();
    let mesh = geometry::sphere_mesh(6400).unwrap();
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
    pass_group(c, "pass", true);
}

/// The one-thread passes again, timed in process CPU time.
fn raster_cpu_time(c: &mut Criterion<CpuTime>) {
    pass_group(c, "pass-cpu-time", false);
}

fn pass_group<M: Measurement>(c: &mut Criterion<M>, name: &str, all_threads: bool) {
    let mesh = geometry::sphere_mesh(6400).unwrap();
    let faces = normals::face_normals(&mesh);
    let vertex_normals = normals::vertex_normals(&mesh, &faces);
    let scene = Scene::default();
    let shader = Shader::new(&scene);
    let flat = raster::flat_colours(&mesh, &faces, &shader);
    let gouraud = raster::gouraud_colours(&mesh, &vertex_normals, &shader);
    let mut group = c.benchmark_group(name);
    for size in [512, 1024, 2048] {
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
            b.iter(|| {
                pool.install(|| {
                    raster::surface::draw_analytic(
                        &mut pixmap,
                        camera,
                        &mask,
                        &shader,
                        &Object::Sphere,
                    )
                })
            })
        });
        group.bench_function(BenchmarkId::new("mask+composite", size), |b| {
            b.iter(|| {
                pool.install(|| {
                    let mask = raster::silhouette_mask(camera, &mesh).unwrap();
                    raster::composite(&mut pixmap, &mask, scene.background)
                })
            })
        });
        if !all_threads {
            continue;
        }
        group.bench_function(BenchmarkId::new("phong-all-threads", size), |b| {
            b.iter(|| raster::draw_phong(&mut pixmap, camera, &mesh, &vertex_normals, &shader))
        });
        group.bench_function(BenchmarkId::new("flat-all-threads", size), |b| {
            b.iter(|| raster::draw_flat(&mut pixmap, camera, &mesh, &flat, &shader))
        });
        group.bench_function(BenchmarkId::new("gouraud-all-threads", size), |b| {
            b.iter(|| raster::draw_gouraud(&mut pixmap, camera, &mesh, &gouraud, &shader))
        });
        group.bench_function(BenchmarkId::new("analytic-all-threads", size), |b| {
            b.iter(|| {
                raster::surface::draw_analytic(&mut pixmap, camera, &mask, &shader, &Object::Sphere)
            })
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

/// The oblique terrain view (hills at elevation 30, 512 px, one thread): its shading stage alone
/// (`Frame::times.shade`: view regions, depth pass, outline and composite; wall time), and whole
/// frames in process CPU time (see [`oblique_cpu_time`]).
fn oblique_stages(c: &mut Criterion) {
    let mut group = c.benchmark_group("oblique-shade-stage/512");
    for shading in [
        ShadingMode::Gouraud,
        ShadingMode::Phong,
        ShadingMode::Analytic,
    ] {
        let scene = oblique_scene(shading);
        let pool = one_thread();
        group.bench_function(shading.name(), |b| {
            b.iter_custom(|iterations| {
                (0..iterations)
                    .map(|_| pool.install(|| render_frame(&scene).unwrap().times.shade))
                    .sum()
            })
        });
    }
    group.finish();
}

/// Whole oblique frames (mesh, depth pass, composite) on one thread, in process CPU time.
fn oblique_cpu_time(c: &mut Criterion<CpuTime>) {
    let mut group = c.benchmark_group("oblique-cpu-time/512");
    for shading in [
        ShadingMode::Gouraud,
        ShadingMode::Phong,
        ShadingMode::Analytic,
    ] {
        let scene = oblique_scene(shading);
        let pool = one_thread();
        group.bench_function(shading.name(), |b| {
            b.iter(|| pool.install(|| render_frame(black_box(&scene)).unwrap()))
        });
    }
    group.finish();
}

/// The CLI's default hills terrain (seed 1) seen from elevation 30 at 512 px, 6,400 vertices.
fn oblique_scene(shading: ShadingMode) -> Scene {
    let mut scene = Scene {
        size: 512,
        vertices: 6400,
        shading,
        object: phong_figures::Object::Terrain {
            preset: phong_figures::TerrainPreset::Hills,
            seed: 1,
        },
        ..Scene::default()
    };
    scene.view = phong_figures::scene::given_view(&scene.object, Some(30.0), None);
    scene
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

criterion_group! { name = stages; config = config(); targets = mesh_stages, raster_stages, encode_and_render, tradeoff_frames, oblique_stages }
criterion_group! {
    name = cpu_time;
    config = config().with_measurement(CpuTime(WallTime));
    targets = raster_cpu_time, oblique_cpu_time
}
criterion_main!(stages, cpu_time);
