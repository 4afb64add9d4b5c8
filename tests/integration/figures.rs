//! Figures: layout measured from the pixels, the sweep's highlight, scene files, determinism.

use std::path::{Path, PathBuf};

use crate::support::phong_figures;
use image::RgbaImage;
use phong_figures::figure::{self, Layout, PanelSize, RenderOptions, layout};
use phong_figures::{Scene, ShadingMode};

fn run_ok(args: &[&str]) -> Vec<u8> {
    let out = phong_figures().args(args).assert().success();
    // stderr is not a terminal here, so there is no progress bar and nothing else either.
    assert!(
        out.get_output().stderr.is_empty(),
        "{args:?} wrote to stderr"
    );
    out.get_output().stdout.clone()
}

fn load(path: &Path) -> RgbaImage {
    image::open(path).unwrap().to_rgba8()
}

fn is_white(p: &image::Rgba<u8>) -> bool {
    p.0 == [255, 255, 255, 255]
}

/// Runs of consecutive indices for which `hit` is true: (start, length).
fn runs(len: u32, hit: impl Fn(u32) -> bool) -> Vec<(u32, u32)> {
    let mut out: Vec<(u32, u32)> = Vec::new();
    for i in 0..len {
        if hit(i) {
            match out.last_mut() {
                Some((s, n)) if *s + *n == i => *n += 1,
                _ => out.push((i, 1)),
            }
        }
    }
    out
}

#[test]
fn compare_layout_is_measured_from_the_pixels() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("compare.png");
    let (size, dpi) = (96u32, 96.0f32);
    run_ok(&[
        "compare",
        "--size",
        "96",
        "--dpi",
        "96",
        "--vertices",
        "60",
        "-o",
        out.to_str().unwrap(),
    ]);
    let img = load(&out);
    let grid = Layout {
        size: PanelSize::Pixels(size),
        dpi,
        ..Layout::default()
    }
    .grid(3, layout::GAP, true)
    .unwrap();
    assert_eq!(img.dimensions(), (grid.width, grid.height));
    // Inside the panel band, columns with any non-white pixel group into one run per sphere,
    // separated by white columns; each sphere is 0.9·size wide and centred in its panel.
    let band = grid.margin..grid.margin + size;
    let spheres = runs(img.width(), |x| {
        band.clone().any(|y| !is_white(img.get_pixel(x, y)))
    });
    assert_eq!(spheres.len(), 3, "{spheres:?}");
    for (k, &(start, len)) in spheres.iter().enumerate() {
        let (x0, _) = grid.panel_origin(k as u32);
        let centre = start as f32 + 0.5 * len as f32;
        assert!(
            (centre - (x0 as f32 + 0.5 * size as f32)).abs() <= 1.0,
            "panel {k}: {start}+{len}"
        );
        assert!(
            (len as f32 - 0.9 * size as f32).abs() <= 2.0,
            "panel {k}: width {len}"
        );
    }
    // Each caption strip has dark (text) pixels under its own panel and nowhere else in the strip.
    let strip = grid.margin + size..grid.margin + size + grid.caption;
    let dark = |x: u32| strip.clone().any(|y| img.get_pixel(x, y).0[0] < 100);
    for k in 0..3 {
        let (x0, _) = grid.panel_origin(k);
        assert!((x0..x0 + size).any(dark), "caption {k} has no text");
    }
    let text_runs = runs(img.width(), dark);
    let first = text_runs.first().unwrap().0;
    let last = text_runs.last().map(|(s, n)| s + n).unwrap();
    assert!(
        first > grid.margin && last < grid.width - grid.margin,
        "{text_runs:?}"
    );
    // Nothing below the caption strip but the margin.
    assert!(
        (strip.end..img.height()).all(|y| (0..img.width()).all(|x| is_white(img.get_pixel(x, y))))
    );
}

#[test]
fn terms_figure_has_signs_between_panels_and_works_transparent() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("terms.png");
    run_ok(&[
        "terms",
        "--size",
        "64",
        "--dpi",
        "96",
        "--background",
        "transparent",
        "-o",
        out.to_str().unwrap(),
    ]);
    let img = load(&out);
    let grid = Layout {
        size: PanelSize::Pixels(64),
        dpi: 96.0,
        ..Layout::default()
    }
    .grid(4, layout::SIGN_GAP, true)
    .unwrap();
    assert_eq!(img.dimensions(), (grid.width, grid.height));
    assert_eq!(img.get_pixel(0, 0).0[3], 0, "the background is transparent");
    for k in 0..3 {
        // The + / = sign: opaque ink in the gap, level with the panel's middle.
        let (gx, gy) = grid.gap_centre(k);
        let ink = (gx as u32 - grid.gap / 2..gx as u32 + grid.gap / 2)
            .flat_map(|x| (gy as u32 - 8..gy as u32 + 8).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0[3] > 100)
            .count();
        assert!(ink > 6, "no sign after panel {k}");
    }
    // Captions are drawn on the transparent sheet too.
    let strip = grid.margin + 64..grid.margin + 64 + grid.caption;
    let caption_ink = strip
        .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
        .filter(|&(x, y)| img.get_pixel(x, y).0[3] > 128)
        .count();
    assert!(caption_ink > 40, "{caption_ink}");
}

#[test]
fn term_panels_add_up_to_the_phong_panel() {
    let layout = Layout {
        size: PanelSize::Pixels(96),
        ..Layout::default()
    };
    // On a transparent background, so the anti-aliased rim (which mixes in the background) is
    // told apart by its alpha.
    let scene = Scene {
        background: phong_figures::Background::Transparent,
        ..Scene::default()
    };
    let plan = figure::terms(&scene, layout, Default::default());
    let panels = plan.render_panels(&RenderOptions::default()).unwrap();
    let (mut compared, mut worst) = (0, 0i32);
    for i in 0..panels[0].pixels().len() {
        let [a, d, s, p] = [0, 1, 2, 3].map(|k| panels[k].pixels()[i]);
        if p.alpha() < 255 || [a, d, s].iter().any(|c| c.alpha() < 255) {
            continue; // the anti-aliased rim mixes in the background
        }
        for (sum, phong) in [
            (
                a.red() as i32 + d.red() as i32 + s.red() as i32,
                p.red() as i32,
            ),
            (
                a.green() as i32 + d.green() as i32 + s.green() as i32,
                p.green() as i32,
            ),
            (
                a.blue() as i32 + d.blue() as i32 + s.blue() as i32,
                p.blue() as i32,
            ),
        ] {
            if phong < 255 {
                worst = worst.max((sum - phong).abs());
                compared += 1;
            }
        }
    }
    // Three roundings of ±0.5 each.
    assert!(
        compared > 10_000 && worst <= 2,
        "compared {compared}, worst {worst}"
    );
}

/// Pixels of `img` that differ from `base` by more than 6 in some channel.
fn differing(img: &RgbaImage, base: &RgbaImage) -> usize {
    img.pixels()
        .zip(base.pixels())
        .filter(|(a, b)| {
            a.0.iter()
                .zip(b.0)
                .any(|(x, y)| (*x as i32 - y as i32).abs() > 6)
        })
        .count()
}

#[test]
fn sweep_highlight_shrinks_with_shininess() {
    let dir = tempfile::tempdir().unwrap();
    let each = dir.path().join("each");
    std::fs::create_dir(&each).unwrap();
    let sheet = dir.path().join("sweep.png");
    let common = ["--size", "96", "--dpi", "96", "--vertices", "200"];
    let mut args = vec![
        "sweep",
        "--shininess",
        "2..64",
        "--each",
        each.to_str().unwrap(),
    ];
    args.extend(common);
    args.extend(["-o", sheet.to_str().unwrap()]);
    run_ok(&args);
    // The specular-free render is the baseline: the highlight is whatever differs from it.
    let base = dir.path().join("base.png");
    let mut args = vec!["render", "--specular", "0", "-o", base.to_str().unwrap()];
    args.extend(common);
    run_ok(&args);
    let base = load(&base);
    let areas: Vec<usize> = [2, 4, 8, 16, 32, 64]
        .iter()
        .map(|v| {
            let path: PathBuf = each.join(format!("shininess-{v}.png"));
            differing(&load(&path), &base)
        })
        .collect();
    assert!(areas.windows(2).all(|w| w[1] < w[0]), "{areas:?}");
    assert!(areas[0] > 4 * areas[5], "{areas:?}");
    assert_eq!(std::fs::read_dir(&each).unwrap().count(), 6);
    let img = load(&sheet);
    assert!(
        img.width() > 3 * 96 && img.height() > 2 * 96,
        "six panels in a 3 × 2 grid"
    );
}

#[test]
fn print_scene_round_trips_to_the_identical_png() {
    let dir = tempfile::tempdir().unwrap();
    let path = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    let flags = [
        "--size",
        "80",
        "--dpi",
        "120",
        "--shading",
        "flat,analytic",
        "--light-dir=-1,-0.5,-1",
        "--colour",
        "0.2,0.5,0.9",
        "--ambient",
        "0.15",
        "--shininess",
        "12.5",
        "--wireframe",
        "--normals",
        "vertex",
        "--background",
        "transparent",
        "--caption-pt",
        "7",
        "--vertices",
        "40",
    ];
    let mut direct = vec!["compare"];
    direct.extend(flags);
    let a = path("a.png");
    let mut args = direct.clone();
    args.extend(["-o", &a]);
    run_ok(&args);
    let mut print = direct.clone();
    print.push("--print-scene");
    let toml = run_ok(&print);
    let scene = path("scene.toml");
    std::fs::write(&scene, &toml).unwrap();
    let b = path("b.png");
    run_ok(&["compare", "--scene", &scene, "-o", &b]);
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    // Printing the loaded file gives the same file back.
    assert_eq!(
        run_ok(&["compare", "--scene", &scene, "--print-scene"]),
        toml
    );
    // A flag on the command line wins over the file.
    let c = path("c.png");
    run_ok(&["compare", "--scene", &scene, "--size", "40", "-o", &c]);
    assert!(load(Path::new(&c)).width() < load(Path::new(&a)).width());
}

#[test]
fn sweeps_of_other_parameters_round_trip_too() {
    let dir = tempfile::tempdir().unwrap();
    let path = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    let flags = [
        "sweep",
        "--sweep",
        "ambient=0..0.6:4",
        "--size",
        "48",
        "--dpi",
        "96",
        "--columns",
        "2",
    ];
    let a = path("a.png");
    let mut args = flags.to_vec();
    args.extend(["-o", &a]);
    run_ok(&args);
    let mut print = flags.to_vec();
    print.push("--print-scene");
    let toml = String::from_utf8(run_ok(&print)).unwrap();
    assert!(toml.contains("sweep = \"ambient=0,0.2,0.4,0.6\""), "{toml}");
    let scene = path("s.toml");
    std::fs::write(&scene, &toml).unwrap();
    let b = path("b.png");
    run_ok(&["sweep", "--scene", &scene, "-o", &b]);
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

fn refused_file(text: &str, expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("bad.toml");
    std::fs::write(&scene, text).unwrap();
    let out = dir.path().join("figure.png");
    let assert = phong_figures()
        .args([
            "compare",
            "--scene",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ])
        .assert()
        .code(2);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    for e in expect {
        assert!(stderr.contains(e), "{stderr} lacks {e}");
    }
    assert!(!out.exists());
}

#[test]
fn bad_scene_files_name_the_file_line_and_key() {
    refused_file(
        "size = 64\nshinyness = 8\n",
        &["bad.toml", "line 2", "'shinyness'", "unknown field"],
    );
    refused_file(
        "size = 64\nambient = \"lots\"\n",
        &["bad.toml", "line 2", "'ambient'"],
    );
    refused_file(
        "size = 64\n\nambient = -1.0\n",
        &["bad.toml", "line 3", "'ambient'", "≥ 0"],
    );
    refused_file(
        "shading = [\"flat\", \"toon\"]\n",
        &["bad.toml", "line 1", "'shading'", "toon"],
    );
    refused_file("normals = \"both\"\n", &["line 1", "'normals'"]);
    refused_file("size = 64\nsize = 65\n", &["bad.toml", "line 2"]);
}

#[test]
fn lists_are_refused_where_one_value_is_drawn() {
    for (args, flag) in [
        (vec!["render", "--shading", "flat,phong"], "--shading"),
        (vec!["terms", "--shininess", "1..8"], "--shininess"),
        (vec!["sweep", "--sweep", "colour=1..2"], "--sweep"),
        (vec!["sweep", "--shininess", "0..8"], "--shininess"),
        (vec!["compare", "--width-cm", "0.2"], "--width-cm"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("x.png");
        let assert = phong_figures()
            .args(&args)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(stderr.contains(flag), "{args:?}: {stderr}");
        assert!(!out.exists());
    }
}

#[test]
fn parallel_panels_are_byte_identical_to_serial() {
    let layout = Layout {
        size: PanelSize::Pixels(72),
        columns: Some(3),
        ..Layout::default()
    };
    let overlays = figure::Overlays {
        wireframe: true,
        light_arrow: true,
        ..Default::default()
    };
    let plan = figure::sweep(
        &Scene::default(),
        figure::SweepParam::Shininess,
        &[1.0, 4.0, 16.0, 64.0, 256.0],
        layout,
        overlays,
    );
    let serial = plan
        .render(&RenderOptions {
            serial: true,
            progress: None,
        })
        .unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(4)
        .build()
        .unwrap();
    let parallel = pool
        .install(|| plan.render(&RenderOptions::default()))
        .unwrap();
    assert_eq!(serial.data(), parallel.data());
    let modes = [ShadingMode::Flat, ShadingMode::Gouraud];
    let plan = figure::compare(&Scene::default(), &modes, layout, overlays);
    let serial = plan
        .render(&RenderOptions {
            serial: true,
            progress: None,
        })
        .unwrap();
    assert_eq!(
        serial.data(),
        pool.install(|| plan.render(&RenderOptions::default()))
            .unwrap()
            .data()
    );
    // And through the binary, on one thread and on three.
    let dir = tempfile::tempdir().unwrap();
    let render = |threads: &str| {
        let out = dir.path().join(format!("t{threads}.png"));
        run_ok(&[
            "sweep",
            "--shininess",
            "2,8,32",
            "--size",
            "64",
            "--threads",
            threads,
            "-o",
            out.to_str().unwrap(),
        ]);
        std::fs::read(out).unwrap()
    };
    assert_eq!(render("1"), render("3"));
}

#[test]
fn physical_width_sets_the_figure_size() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("w.png");
    run_ok(&[
        "compare",
        "--width-cm",
        "8",
        "--dpi",
        "100",
        "-o",
        out.to_str().unwrap(),
    ]);
    let target = 8.0 / 2.54 * 100.0; // 315 px
    let width = load(&out).width() as f32;
    assert!(
        width <= target + 1.0 && width >= target - 6.0,
        "{width} vs {target}"
    );
}

/// Every flag a figure takes can come from a scene file, so `--print-scene` must print a key for
/// each (a new flag without one would be silently lost in a round trip).
#[test]
fn print_scene_has_a_key_for_every_scene_flag() {
    // Flags that are about the run, not the scene, and optional keys printed only when set.
    let not_scene = [
        "help",
        "output",
        "scene",
        "print-scene",
        "threads",
        "each",
        "format",
        "fps",
        "width-cm",
        "color",
        "light-color",
        // Keys of another object, printed when that object is drawn.
        "scale",
        "normal-transform",
        "terrain",
        "terrain-seed",
        // The sun, a shorthand printed as the light-dir it sets.
        "sun-azimuth",
        "sun-altitude",
        // Printed as [[panel]] tables when given.
        "panel",
        // Printed when set (unset: the lecture's plain average); a run flag.
        "crease",
        "print-mesh",
    ];
    for subcommand in ["render", "compare", "terms", "sweep"] {
        let help = String::from_utf8(run_ok(&[subcommand, "--help"])).unwrap();
        let toml = String::from_utf8(run_ok(&[subcommand, "--print-scene"])).unwrap();
        let keys: Vec<&str> = toml
            .lines()
            .filter_map(|line| line.split_once(" = ").map(|(key, _)| key.trim()))
            .collect();
        // The option lines of --help start with the flag ("  -o, --output <OUTPUT>").
        let flags = help.lines().filter_map(|line| {
            let line = line.trim_start();
            let line = line.strip_prefix("-o, ").unwrap_or(line);
            let name = line.strip_prefix("--")?;
            name.split([' ', '=', '<']).next().filter(|n| !n.is_empty())
        });
        for flag in flags {
            if not_scene.contains(&flag) {
                continue;
            }
            assert!(
                keys.contains(&flag),
                "{subcommand}: --{flag} has no key in --print-scene:\n{toml}"
            );
        }
    }
}

#[test]
fn overlays_on_an_analytic_terrain_show_the_terrains_mesh() {
    use phong_figures::Object;
    use phong_figures::TerrainPreset;
    use phong_figures::figure::{Overlays, render_panel};
    let scene = Scene {
        size: 128,
        vertices: 100,
        shading: ShadingMode::Analytic,
        object: Object::Terrain {
            preset: TerrainPreset::Hills,
            seed: 1,
        },
        ..Scene::default()
    };
    let wireframe = Overlays {
        wireframe: true,
        ..Overlays::default()
    };
    let (plain, lined) = (
        render_panel(&scene, Overlays::default()).unwrap(),
        render_panel(&scene, wireframe).unwrap(),
    );
    let camera = scene.camera();
    // Wireframe pixels beyond the unit circle, in the square's corners: a sphere's mesh (what
    // this used to draw for every object) has none there.
    let outside = (0..128 * 128)
        .filter(|&k| plain.pixels()[k] != lined.pixels()[k])
        .filter(|&k| camera.pixel_centre(k as u32 % 128, k as u32 / 128).length() > 1.1)
        .count();
    assert!(outside > 50, "{outside} wireframe pixels in the corners");
}
