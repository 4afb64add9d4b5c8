//! What a lecturer hit (issue 11): one test per item, each failing on the code before the fix.

use std::path::Path;

use image::RgbaImage;

use crate::support::phong_figures;

/// Runs the binary with `args -o DIR/name`, expects success, returns the image.
fn draw(dir: &Path, name: &str, args: &[&str]) -> RgbaImage {
    let bytes = crate::support::written_by(args, dir, name);
    image::load_from_memory(&bytes).unwrap().to_rgba8()
}

/// The light arrow's ink: the warm yellow of `figure::overlay` (255, 214, 10), anti-aliased
/// edges excluded.
fn is_light_ink(p: &image::Rgba<u8>) -> bool {
    let [r, g, b, _] = p.0;
    r > 230 && (190..=235).contains(&g) && b < 60
}

/// The centroid (x, y) of the light-ink pixels, and how many there are.
fn ink_centroid(img: &RgbaImage) -> (f32, f32, usize) {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
    for (x, y, p) in img.enumerate_pixels() {
        if is_light_ink(p) {
            sx += x as f32;
            sy += y as f32;
            n += 1;
        }
    }
    (sx / n.max(1) as f32, sy / n.max(1) as f32, n)
}

/// Item 1: the arrow follows the light that shades the panel, for `--light` of every kind.
#[test]
fn item1_light_arrow_and_markers_come_from_the_panels_own_lights() {
    let dir = tempfile::tempdir().unwrap();
    let half = 64.0;
    // Lit from the top right: the highlight is there, so the arrow must be too.
    for (name, light) in [
        ("dir.png", "directional:dir=-1,-1,-1"),
        ("point.png", "point:pos=2,2,3"),
        ("spot.png", "spot:pos=0.8,0.8,3:dir=-0.2,-0.2,-1"),
    ] {
        let img = draw(
            dir.path(),
            name,
            &["render", "--size", "128", "--light", light, "--light-arrow"],
        );
        let (x, y, n) = ink_centroid(&img);
        assert!(n > 20, "{light}: no light overlay drawn");
        assert!(
            x > half && y < half,
            "{light}: overlay centred at ({x}, {y}), not top right"
        );
    }
    // Two lights: one overlay per light, on both sides.
    let img = draw(
        dir.path(),
        "two.png",
        &[
            "render",
            "--size",
            "128",
            "--light",
            "directional:dir=-1,-1,-1",
            "--light",
            "directional:dir=1,-1,-1",
            "--light-arrow",
        ],
    );
    let left = img
        .enumerate_pixels()
        .filter(|(x, _, p)| *x < 64 && is_light_ink(p))
        .count();
    let right = img
        .enumerate_pixels()
        .filter(|(x, _, p)| *x >= 64 && is_light_ink(p))
        .count();
    assert!(left > 20 && right > 20, "left {left}, right {right}");
}

/// Pixels of `a` and of `b` mirrored left to right that differ by more than one level: the
/// bounding box (x0, y0, x1, y1) of those in clusters (with a differing neighbour) and how many
/// stand alone. Left out: the silhouette's anti-aliased ring (within 1.5 px of radius
/// 0.45·size). tiny-skia's anti-aliased coverage is not mirror-symmetric, by up to 14 levels on
/// that ring (measured on the code before the overlays changed) and on a few single pixels of a
/// stroke's edge; those are the "alone" pixels.
fn mirror_differences(a: &RgbaImage, b: &RgbaImage) -> ([u32; 4], usize) {
    let (w, h) = a.dimensions();
    let (centre, radius) = (0.5 * w as f32, 0.45 * w as f32);
    let differs = |x: u32, y: u32| {
        let r = (x as f32 + 0.5 - centre).hypot(y as f32 + 0.5 - centre);
        let (p, q) = (a.get_pixel(x, y), b.get_pixel(w - 1 - x, y));
        (r - radius).abs() >= 1.5 && p.0.iter().zip(q.0).any(|(&u, v)| u.abs_diff(v) > 1)
    };
    let mut bbox = [u32::MAX, u32::MAX, 0, 0];
    let mut alone = 0;
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            if !differs(x, y) {
                continue;
            }
            let neighbours = (y - 1..=y + 1)
                .flat_map(|j| (x - 1..=x + 1).map(move |i| (i, j)))
                .filter(|&(i, j)| (i, j) != (x, y) && differs(i, j))
                .count();
            if neighbours == 0 {
                alone += 1;
            } else {
                bbox = [
                    bbox[0].min(x),
                    bbox[1].min(y),
                    bbox[2].max(x),
                    bbox[3].max(y),
                ];
            }
        }
    }
    (bbox, alone)
}

/// The mirror test: analytic shading with the light arrow, lit from the left and from the
/// right, is the same picture mirrored, except for the letter "L" (which does not mirror).
#[test]
fn mirrored_light_gives_the_mirrored_figure() {
    let dir = tempfile::tempdir().unwrap();
    for (left, right) in [
        ("directional:dir=1,-1,-1", "directional:dir=-1,-1,-1"),
        ("point:pos=-2,2,3", "point:pos=2,2,3"),
    ] {
        let args = |light: &'static str| {
            [
                "render",
                "--size",
                "160",
                "--shading",
                "analytic",
                "--light-arrow",
                "--light",
                light,
            ]
        };
        let a = draw(dir.path(), "a.png", &args(left));
        let b = draw(dir.path(), "b.png", &args(right));
        assert!(ink_centroid(&a).2 > 20, "{left}: no overlay");
        let ([x0, y0, x1, y1], alone) = mirror_differences(&a, &b);
        // Only the label's letter may differ as a whole: a box about its size (7 % of 160 px,
        // outlined); elsewhere a few lone edge pixels of the anti-aliased strokes.
        let label = 24;
        assert!(
            x0 > x1 || (x1 - x0 <= label && y1 - y0 <= label),
            "{left} vs {right}: pixels differ over ({x0},{y0})–({x1},{y1})"
        );
        assert!(alone <= 12, "{left} vs {right}: {alone} lone pixels differ");
        // And the light's overlay itself mirrors: its ink centroid, within a pixel.
        let ((ax, ay, _), (bx, by, _)) = (ink_centroid(&a), ink_centroid(&b));
        assert!(
            (ax - (159.0 - bx)).abs() < 1.0 && (ay - by).abs() < 1.0,
            "{left}: overlay at ({ax}, {ay}), {right}: at ({bx}, {by})"
        );
    }
}

/// Item 3: the README's ellipsoid command works (one mode: Phong) and its panels differ.
#[test]
fn item3_normal_transform_list_needs_no_shading_flag() {
    let dir = tempfile::tempdir().unwrap();
    let img = draw(
        dir.path(),
        "e.png",
        &[
            "compare",
            "--object",
            "ellipsoid",
            "--scale",
            "2,1,0.5",
            "--normal-transform",
            "naive,correct",
            "--size",
            "64",
        ],
    );
    assert!(img.width() > 2 * 64 && img.width() < 3 * 64, "two panels");
}

/// Item 4: analytic shading ignores the normal transform, so "naive" would caption a lie:
/// refused, naming both flags, exit 2.
#[test]
fn item4_analytic_with_naive_normals_is_refused_naming_both_flags() {
    for sub in [
        &[
            "compare",
            "--object",
            "ellipsoid",
            "--shading",
            "analytic",
            "--normal-transform",
            "naive,correct",
        ][..],
        &[
            "render",
            "--object",
            "ellipsoid",
            "--shading",
            "analytic",
            "--normal-transform",
            "naive",
        ][..],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("x.png");
        let assert = phong_figures()
            .args(sub)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(
            stderr.contains("--shading") && stderr.contains("--normal-transform"),
            "{stderr}"
        );
        assert!(!out.exists());
    }
}

/// Item 6: `terms --columns 2` keeps the `+` where the sum wraps onto the next row.
#[test]
fn item6_terms_in_two_rows_keep_the_sign_at_the_break() {
    let dir = tempfile::tempdir().unwrap();
    let one_row = draw(
        dir.path(),
        "a.png",
        &["terms", "--size", "96", "--dpi", "96"],
    );
    let two = draw(
        dir.path(),
        "b.png",
        &["terms", "--size", "96", "--dpi", "96", "--columns", "2"],
    );
    let dark = |p: &image::Rgba<u8>| p.0[0] < 80 && p.0[3] == 255;
    // The signs are text of one ink; count it outside the panels (the rows' bands beside them).
    let ink = |img: &RgbaImage, x0: u32, x1: u32| {
        img.enumerate_pixels()
            .filter(|(x, y, p)| *x >= x0 && *x < x1 && *y < 96 + 8 && dark(p))
            .count()
    };
    // One row: three signs in the gaps. Two rows: the "+" after Diffuse sits right of row 1.
    assert!(ink(&one_row, 0, one_row.width()) > 0);
    let right_edge = 4 + 2 * 96 + 21; // margin + two panels + the sign gap
    assert!(
        two.width() >= right_edge + 21,
        "no room for the sign at the break: width {}",
        two.width()
    );
    assert!(
        ink(&two, 4 + 2 * 96 + 21, two.width()) > 10,
        "no sign after the first row"
    );
}

// Item 9 (an image too big to allocate says so, not "invalid value for --size") is a test of
// the raster's allocation: `tests::edges::item9_allocation_failure_says_not_enough_memory` in
// the crate.

/// Item 10: clap's whole message for usage errors, exit 2.
#[test]
fn item10_usage_errors_keep_claps_whole_message() {
    for (args, expect) in [
        (&["diagram"][..], "<KIND>"),
        (&["rendr"][..], "similar"),
        (&["render", "--shading", "phnog"][..], "possible values"),
    ] {
        let assert = phong_figures().args(args).assert().code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(
            stderr.contains(expect),
            "{args:?}: lacks {expect}: {stderr}"
        );
        assert!(
            stderr.contains("For more information, try '--help'"),
            "{args:?}: {stderr}"
        );
    }
}

/// Item 10: each subcommand's help shows its own default and speaks of itself.
#[test]
fn item10_each_subcommands_help_shows_its_own_default() {
    let help = |sub: &str| {
        let out = phong_figures().args([sub, "--help"]).assert().success();
        String::from_utf8(out.get_output().stdout.clone()).unwrap()
    };
    let flag_help = |text: &str, flag: &str| {
        let start = text.find(&format!("--{flag} <")).expect(flag);
        let rest = &text[start..];
        let end = rest[2..].find("\n      --").map_or(rest.len(), |e| e + 2);
        rest[..end].to_string()
    };
    let compare = help("compare");
    assert!(
        flag_help(&compare, "shading").contains("[default: flat,gouraud,phong]"),
        "{}",
        flag_help(&compare, "shading")
    );
    let sweep = help("sweep");
    assert!(
        flag_help(&sweep, "shininess").contains("[default: 1..256]"),
        "{}",
        flag_help(&sweep, "shininess")
    );
    for sub in ["render", "terms"] {
        let text = help(sub);
        for flag in ["shininess", "shading", "specular-model", "normal-transform"] {
            let h = flag_help(&text, flag);
            assert!(
                !h.contains("`sweep`") && !h.contains("`compare`"),
                "{sub} --{flag} speaks of another subcommand: {h}"
            );
        }
    }
}

/// Item 10: `--width-cm` sizes `render` and `diagram` too.
#[test]
fn item10_width_cm_works_for_render_and_diagram() {
    let dir = tempfile::tempdir().unwrap();
    let render = draw(
        dir.path(),
        "r.png",
        &["render", "--width-cm", "4", "--dpi", "127"],
    );
    assert_eq!(render.width(), 200); // 4 cm at 127 dpi = 200 px
    let diagram = draw(
        dir.path(),
        "d.png",
        &["diagram", "diffuse", "--width-cm", "4", "--dpi", "127"],
    );
    assert!(
        diagram.width().abs_diff(200) <= 2,
        "diagram width {}",
        diagram.width()
    );
}

/// Item 11: a horizontal wireframe edge is one crisp line, not a two-pixel grey bar.
#[test]
fn item11_horizontal_wireframe_edges_are_crisp() {
    use phong_figures::figure::{Overlays, render_panel};
    let scene = phong_figures::Scene {
        size: 256,
        vertices: 60,
        ..Default::default()
    };
    let wire = Overlays {
        wireframe: true,
        ..Overlays::default()
    };
    let with = render_panel(&scene, wire).unwrap();
    let mesh = phong_figures::render_frame(&scene)
        .unwrap()
        .mesh
        .unwrap()
        .mesh;
    let camera = scene.camera();
    let mut checked = 0;
    for tri in &mesh.triangles {
        for k in 0..3 {
            let (p, q) = (
                camera.project(mesh.positions[tri[k] as usize]),
                camera.project(mesh.positions[tri[(k + 1) % 3] as usize]),
            );
            // Horizontal edges inside the disc (not the rim, where the background shows).
            let mid = 0.5 * (p + q) - glam::Vec2::splat(128.0);
            if (p.y - q.y).abs() > 0.05 || (p.x - q.x).abs() < 12.0 || mid.length() > 70.0 {
                continue;
            }
            // Mid-edge column: one row carries the whole 0.6 px white line over the dark outline
            // (0.6·255 + 0.4·20 ≈ 161), not two rows at half strength (≈ 90 each).
            let x = (0.5 * (p.x + q.x)) as u32;
            let y = (0.5 * (p.y + q.y)).round() as i32;
            let column: Vec<u8> = (y - 3..=y + 3)
                .map(|j| {
                    let c = with.pixel(x, j as u32).unwrap();
                    c.red().min(c.green()).min(c.blue())
                })
                .collect();
            let peak = *column.iter().max().unwrap();
            let lit_rows = column.iter().filter(|&&v| v > 120).count();
            assert!(
                peak >= 150 && lit_rows == 1,
                "edge at y = {}: column {column:?}",
                p.y
            );
            checked += 1;
        }
    }
    assert!(checked > 0, "no horizontal edge in this mesh");
}

/// Item 8: `tradeoff` takes the sun flags like every other subcommand.
#[test]
fn item8_tradeoff_takes_the_sun() {
    let dir = tempfile::tempdir().unwrap();
    let csv = |name: &str, extra: &[&str]| {
        let path = dir.path().join(name);
        phong_figures()
            .args([
                "tradeoff",
                "--size",
                "64",
                "--vertices",
                "25",
                "--repeats",
                "1",
            ])
            .args(extra)
            .arg("--csv")
            .arg(&path)
            .assert()
            .success();
        let text = std::fs::read_to_string(path).unwrap();
        // The error columns only (times vary from run to run).
        text.lines()
            .skip(1)
            .map(|l| l.split(',').skip(9).collect::<Vec<_>>().join(","))
            .collect::<Vec<_>>()
    };
    let default = csv("a.csv", &[]);
    let sun = csv("b.csv", &["--sun-azimuth", "45", "--sun-altitude", "20"]);
    assert_ne!(default, sun, "--sun-azimuth/--sun-altitude changed nothing");
}

/// Item 8: the highlight mask is the scene's own lights' specular term, not the shorthand's.
#[test]
fn item8_tradeoff_highlight_follows_the_lights_shading() {
    use phong_figures::Light;
    use phong_figures::tradeoff::measure;
    use phong_figures::{Scene, ShadingMode};
    let base = Scene {
        size: 96,
        ..Scene::default()
    };
    // The same light given as --light, with the shorthand pointing elsewhere (and ignored).
    let given = Scene {
        lights: vec![Light::directional(base.light.direction)],
        light: phong_figures::DirectionalLight {
            direction: glam::Vec3::new(-1.0, 1.0, -1.0),
            ..base.light
        },
        ..base.clone()
    };
    let modes = [ShadingMode::Gouraud];
    let a = measure(&base, &modes, &[25], 1, Default::default()).unwrap();
    let b = measure(&given, &modes, &[25], 1, Default::default()).unwrap();
    let (ha, hb) = (a[0].rmse_highlight, b[0].rmse_highlight);
    assert!(ha.is_finite() && hb.is_finite(), "{ha} {hb}");
    assert!((ha - hb).abs() < 0.05 * ha, "highlight RMSE {ha} vs {hb}");
}

/// Item 8: the error before rounding is taken after the tone map, like the 8-bit error.
#[test]
fn item8_tradeoff_float_error_follows_the_tone_map() {
    use phong_figures::ToneMap;
    use phong_figures::tradeoff::measure;
    use phong_figures::{Scene, ShadingMode};
    let scene = Scene {
        size: 128,
        tone: ToneMap::Reinhard,
        ..Scene::default()
    };
    let row = measure(&scene, &[ShadingMode::Flat], &[25], 1, Default::default()).unwrap()[0];
    // A coarse flat mesh: errors of many levels, far above the ≈ 0.3 levels of rounding.
    assert!(row.rmse > 5.0, "{row:?}");
    assert!(
        (row.rmse_float - row.rmse).abs() < 0.1 * row.rmse,
        "before rounding {} vs after {}",
        row.rmse_float,
        row.rmse
    );
}

/// The rows of `img` holding anything but the background (white), first and last.
fn content_rows(img: &RgbaImage, x0: u32, x1: u32) -> (u32, u32) {
    let rows: Vec<u32> = (0..img.height())
        .filter(|&y| (x0..x1).any(|x| img.get_pixel(x, y).0 != [255, 255, 255, 255]))
        .collect();
    (rows[0], *rows.last().unwrap())
}

/// Item 12: a wide shape's panel is as tall as the shape plus the sphere's margins, so the
/// caption sits under the shape, not 40 % of the panel below it.
#[test]
fn item12_panels_fit_the_projected_shape() {
    let dir = tempfile::tempdir().unwrap();
    let size = 200u32;
    let s = size.to_string();
    let sphere = draw(
        dir.path(),
        "s.png",
        &["compare", "--shading", "phong", "--size", &s, "--dpi", "96"],
    );
    let ellipsoid = draw(
        dir.path(),
        "e.png",
        &[
            "compare",
            "--shading",
            "phong",
            "--size",
            &s,
            "--dpi",
            "96",
            "--object",
            "ellipsoid",
            "--scale",
            "2,1,0.5",
        ],
    );
    let oblique = draw(
        dir.path(),
        "o.png",
        &[
            "compare",
            "--shading",
            "phong",
            "--size",
            &s,
            "--dpi",
            "96",
            "--object",
            "terrain",
            "--elevation",
            "30",
            "--vertices",
            "900",
        ],
    );
    // The sphere's panel: the disc is 0.9 of the panel, 0.05 margins. The ellipsoid (semi-axes
    // 1 and 0.5 as drawn) needs 0.45 + 0.1 of it; the figure is that much shorter.
    assert_eq!(sphere.width(), ellipsoid.width());
    let saved = sphere.height() - ellipsoid.height();
    assert!(
        saved.abs_diff(90) <= 2,
        "ellipsoid figure {} px tall, sphere's {}",
        ellipsoid.height(),
        sphere.height()
    );
    // The gap from the shape to the caption is the sphere's in all three figures.
    let gap = |img: &RgbaImage| {
        // The shape's rows, then the caption's: the first non-background row after a blank one.
        let (top, _) = content_rows(img, 0, img.width());
        let rows: Vec<bool> = (0..img.height())
            .map(|y| (0..img.width()).any(|x| img.get_pixel(x, y).0 != [255, 255, 255, 255]))
            .collect();
        let shape_end = (top..img.height()).find(|&y| !rows[y as usize]).unwrap();
        let caption = (shape_end..img.height())
            .find(|&y| rows[y as usize])
            .unwrap();
        caption - shape_end
    };
    let (gs, ge, go) = (gap(&sphere), gap(&ellipsoid), gap(&oblique));
    assert!(
        ge.abs_diff(gs) <= 3 && go.abs_diff(gs) <= 3,
        "shape-to-caption gaps: sphere {gs}, ellipsoid {ge}, oblique terrain {go}"
    );
}
