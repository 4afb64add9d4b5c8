//! Each per-pixel pass alone (the sphere, 6,400 vertices, default light) on a pool of one thread
//! and on a pool of two, the pools taking turns round after round so that both see the same
//! machine, with the medians and their ratio: the two-thread scaling of issue 12.
//!
//! `cargo run --release --features bench --example thread_scaling -- [SIZE] [ROUNDS]`
//! (defaults 2048 px, 12 rounds of 15 passes each)

use std::time::Instant;

use phong_figures::{Object, Scene, Shader, geometry, normals, raster};

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn main() {
    let arg = |k: usize, default: usize| {
        std::env::args()
            .nth(k)
            .map_or(default, |s| s.parse().expect("a whole number"))
    };
    let (size, rounds) = (arg(1, 2048) as u32, arg(2, 12));
    let mesh = geometry::sphere_mesh(6400).expect("the sphere's mesh");
    let faces = normals::face_normals(&mesh);
    let vertex_normals = normals::vertex_normals(&mesh, &faces);
    let scene = Scene {
        size,
        ..Scene::default()
    };
    let shader = Shader::new(&scene);
    let camera = scene.camera();
    let flat = raster::flat_colours(&mesh, &faces, &shader);
    let gouraud = raster::gouraud_colours(&mesh, &vertex_normals, &shader);
    let mask = raster::disc_mask(camera).expect("the disc's mask");
    let mut pixmap = raster::new_pixmap(camera).expect("the image");
    let pools = [1, 2].map(|n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("a pool")
    });
    println!(
        "{size} px, 6,400 vertices, {rounds} rounds of 15 passes, medians of the rounds' medians"
    );
    println!(
        "| pass | one thread ms | two threads ms | ratio | host steal |\n|---|---:|---:|---:|---:|"
    );
    for mode in ["flat", "gouraud", "phong", "analytic"] {
        let mut times = [Vec::new(), Vec::new()];
        let (steal_start, start) = (steal_ms(), Instant::now());
        for round in 0..rounds {
            // Alternate which pool goes first.
            for k in [round % 2, 1 - round % 2] {
                let mut passes = Vec::new();
                for _ in 0..15 {
                    let start = Instant::now();
                    pools[k].install(|| match mode {
                        "flat" => raster::draw_flat(&mut pixmap, camera, &mesh, &flat, &shader),
                        "gouraud" => {
                            raster::draw_gouraud(&mut pixmap, camera, &mesh, &gouraud, &shader)
                        }
                        "phong" => {
                            raster::draw_phong(&mut pixmap, camera, &mesh, &vertex_normals, &shader)
                        }
                        _ => raster::surface::draw_analytic(
                            &mut pixmap,
                            camera,
                            &mask,
                            &shader,
                            &Object::Sphere,
                        ),
                    });
                    passes.push(start.elapsed().as_secs_f64() * 1e3);
                }
                times[k].push(median(passes));
            }
        }
        let [one, two] = times.map(median);
        let steal =
            steal_ms()
                .zip(steal_start)
                .map_or("-".to_string(), |((end, cpus), (start_ms, _))| {
                    let share =
                        (end - start_ms) / (start.elapsed().as_secs_f64() * 1e3 * cpus as f64);
                    format!("{:.0} %", 100.0 * share)
                });
        println!(
            "| {mode} | {one:.2} | {two:.2} | {:.2} | {steal} |",
            one / two
        );
    }
}

/// The host's steal time so far, all CPUs, in ms, with the number of CPUs it is summed over
/// (Linux's `/proc/stat`: its first line in clock ticks of 10 ms, one `cpuN` line a CPU; `None`
/// elsewhere): time the hypervisor gave this VM's CPUs to other guests. On this project's VM it
/// reached 26–43 % in some quarter hours whenever both CPUs were busy, and two threads then
/// gained nothing: a row measured under it says more about the host than the pass.
fn steal_ms() -> Option<(f64, usize)> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let mut lines = stat.lines();
    let ticks: f64 = lines.next()?.split_whitespace().nth(8)?.parse().ok()?;
    let cpus = lines
        .take_while(|line| line.starts_with("cpu"))
        .count()
        .max(1);
    Some((ticks * 10.0, cpus))
}
