//! Diagrams: the drawn geometry is the computed geometry, labels stay off the arrows, and the
//! SVG renders (with resvg) like the PNG.

use crate::support::phong_figures;
use phong_figures::diagram::draw::segment_rect_distance;
use phong_figures::diagram::{self, Drawing, Options};
use phong_figures::scene::Background;
use phong_figures::tiny_skia::{Pixmap, Transform};
use phong_figures::{Scene, ShadingMode};

fn options(size: u32) -> Options {
    Options {
        size,
        ..Options::default()
    }
}

fn all_diagrams(size: u32) -> Vec<Drawing> {
    let o = options(size);
    let mut all = vec![
        diagram::normals::figure(&o).unwrap(),
        diagram::lights::figure(&o).unwrap(),
        diagram::diffuse::figure(&[0.0, 45.0, 90.0], &o).unwrap(),
    ];
    let angles: Vec<f32> = (0..=12).map(|k| 15.0 * k as f32).collect();
    for chunk in angles.chunks(4) {
        all.push(diagram::diffuse::figure(chunk, &o).unwrap());
    }
    for (light, view) in [
        (45.0, 20.0),
        (10.0, 0.0),
        (60.0, -30.0),
        (30.0, 60.0),
        (0.0, 0.0),
    ] {
        all.push(diagram::specular::figure(light, view, &[2.0, 32.0], &o).unwrap());
    }
    all
}

#[test]
fn labels_do_not_overlap_arrows_or_each_other() {
    for size in [160, 400] {
        for d in all_diagrams(size) {
            for (i, label) in d.labels.iter().enumerate() {
                let b = label.bounds;
                assert!(
                    b.left() >= 0.0 && b.top() >= 0.0,
                    "{} off the image",
                    label.text
                );
                assert!(b.right() <= d.width as f32 && b.bottom() <= d.height as f32);
                for a in &d.arrows {
                    let gap = segment_rect_distance(a.tail, a.tip, &b) - a.half_width;
                    assert!(
                        gap > 0.5,
                        "label {} touches arrow {} (gap {gap})",
                        label.text,
                        a.name
                    );
                }
                for other in &d.labels[i + 1..] {
                    let o = other.bounds;
                    let apart = b.right() < o.left()
                        || o.right() < b.left()
                        || b.bottom() < o.top()
                        || o.bottom() < b.top();
                    assert!(apart, "labels {} and {} overlap", label.text, other.text);
                }
            }
        }
    }
}

/// Renders SVG text with resvg into a pixmap of the given size.
fn resvg_render(svg: &str, width: u32, height: u32) -> Pixmap {
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default()).unwrap();
    let mut pixmap = Pixmap::new(width, height).unwrap();
    let (sx, sy) = (
        width as f32 / tree.size().width(),
        height as f32 / tree.size().height(),
    );
    resvg::render(&tree, Transform::from_scale(sx, sy), &mut pixmap.as_mut());
    pixmap
}

/// The largest per-channel difference, and the fraction of pixels differing by more than 16.
fn difference(a: &Pixmap, b: &Pixmap) -> (u8, f64) {
    let pairs = a.data().chunks_exact(4).zip(b.data().chunks_exact(4));
    let per_pixel: Vec<u8> = pairs
        .map(|(p, q)| p.iter().zip(q).map(|(x, y)| x.abs_diff(*y)).max().unwrap())
        .collect();
    let over = per_pixel.iter().filter(|&&d| d > 16).count();
    (
        *per_pixel.iter().max().unwrap(),
        over as f64 / per_pixel.len() as f64,
    )
}

/// The largest difference of any channel's mean over `n`×`n` blocks.
fn block_difference(a: &Pixmap, b: &Pixmap, n: u32) -> f32 {
    let mean = |p: &Pixmap, bx: u32, by: u32, c: usize| {
        let mut sum = 0.0;
        for y in by * n..(by + 1) * n {
            for x in bx * n..(bx + 1) * n {
                sum += p.data()[4 * (y * p.width() + x) as usize + c] as f32;
            }
        }
        sum / (n * n) as f32
    };
    let mut worst = 0.0f32;
    for by in 0..a.height() / n {
        for bx in 0..a.width() / n {
            for c in 0..4 {
                worst = worst.max((mean(a, bx, by, c) - mean(b, bx, by, c)).abs());
            }
        }
    }
    worst
}

#[test]
fn svg_diagrams_render_like_the_png() {
    for mut d in all_diagrams(160).into_iter().take(4) {
        for background in [Background::default(), Background::Transparent] {
            d.background = background;
            let png = d.to_pixmap().unwrap();
            let svg = phong_figures::svg::drawing(&d, phong_figures::output::PngCompression::Best)
                .unwrap();
            let back = resvg_render(&svg, d.width, d.height);
            let (max, over) = difference(&png, &back);
            let blocks = block_difference(&png, &back, 4);
            eprintln!(
                "{}×{}: max {max}, {:.3}% over 16, 4×4 blocks max {blocks:.1}",
                d.width,
                d.height,
                100.0 * over
            );
            // Same shapes, same rasteriser (tiny-skia): only arc-to-curve conversion and
            // three-decimal coordinates differ.
            assert!(
                over < 0.002 && blocks < 12.0,
                "max {max}, {:.4}% over 16",
                100.0 * over
            );
        }
    }
}

#[test]
fn svg_renders_match_the_png_renders() {
    for shading in [ShadingMode::Flat, ShadingMode::Phong] {
        let scene = Scene {
            size: 128,
            vertices: 60,
            shading,
            ..Scene::default()
        };
        let png = phong_figures::render(&scene).unwrap();
        let svg = phong_figures::svg::render(&scene).unwrap();
        if shading == ShadingMode::Flat {
            assert!(!svg.contains("<image"), "flat is written as polygons");
            assert_eq!(
                svg.matches("<polygon").count(),
                phong_figures::render_frame(&scene)
                    .unwrap()
                    .mesh
                    .unwrap()
                    .mesh
                    .num_triangles(),
                "one polygon per triangle"
            );
        }
        let back = resvg_render(&svg, 128, 128);
        let (max, over) = difference(&png, &back);
        let blocks = block_difference(&png, &back, 8);
        eprintln!(
            "{shading:?}: max {max}, {:.3}% over 16, 8×8 blocks max {blocks:.1}",
            100.0 * over
        );
        // Flat: along shared edges the SVG's anti-aliased polygons (with their 1 px seam strokes)
        // give a pixel its neighbour's colour where the PNG's non-AA fill gave its own; averaged
        // over 8×8 blocks the two agree closely. The silhouette is anti-aliased in both.
        assert!(
            over < 0.04,
            "{shading:?}: max {max}, {:.3}% over 16",
            100.0 * over
        );
        assert!(
            blocks < 10.0,
            "{shading:?}: 8×8 block means differ by {blocks}"
        );
        if shading == ShadingMode::Phong {
            assert!(max <= 1, "the embedded raster is the PNG: max {max}");
        }
    }
}

#[test]
fn diagram_command_writes_png_or_svg_with_the_dpi() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("d.png");
    let args = ["diagram", "diffuse", "--angles", "0,45,90", "--size", "128"];
    phong_figures()
        .args(args)
        .args(["--dpi", "150", "--background", "transparent", "-o"])
        .arg(&png)
        .assert()
        .success();
    let image = image::open(&png).unwrap().to_rgba8();
    assert_eq!(image.dimensions(), (3 * 128, 128));
    assert_eq!(image.get_pixel(1, 1).0[3], 0, "transparent background");
    let reader = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()))
        .read_info()
        .unwrap();
    assert_eq!(reader.info().pixel_dims.unwrap().xppu, 5906);
    let svg = dir.path().join("d.SVG");
    phong_figures()
        .args(args)
        .args(["--dpi", "128", "-o"])
        .arg(&svg)
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("width=\"76.2mm\" height=\"25.4mm\"")
            && text.contains("aria-label=\"θ = 45°, N·L = 0.71\"")
    );
}

#[test]
fn bad_diagram_input_is_refused_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("d.png");
    for (args, flag) in [
        (vec!["diffuse", "--angles", "0,200"], "--angles"),
        (vec!["diffuse", "--size", "10"], "--size"),
        (vec!["specular", "--shininess", "8,-1"], "--shininess"),
        (vec!["specular", "--view-angle", "nan"], "--view-angle"),
        (vec!["lights", "--dpi", "0"], "--dpi"),
    ] {
        let assert = phong_figures()
            .arg("diagram")
            .args(&args)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(flag), "{args:?}: {stderr}");
        assert!(!out.exists());
    }
}

#[test]
fn a_flat_terrain_or_ellipsoid_svg_is_that_objects_mesh() {
    use phong_figures::NormalTransform;
    use phong_figures::Object;
    use phong_figures::TerrainPreset;
    for object in [
        Object::Terrain {
            preset: TerrainPreset::Crater,
            seed: 1,
        },
        Object::Ellipsoid {
            scale: glam::Vec3::new(2.0, 1.0, 0.5),
            normals: NormalTransform::NormalMatrix,
        },
    ] {
        let scene = Scene {
            size: 128,
            vertices: 60,
            shading: ShadingMode::Flat,
            object,
            ..Scene::default()
        };
        let png = phong_figures::render(&scene).unwrap();
        let svg = phong_figures::svg::render(&scene).unwrap();
        let back = resvg_render(&svg, 128, 128);
        let (max, over) = difference(&png, &back);
        let blocks = block_difference(&png, &back, 8);
        // As for the sphere, except that the terrain's lattice rows lie on pixel centres, where
        // a polygon's seam stroke takes whole rows from its neighbour (blocks ≈ 21 measured).
        // The sphere's SVG, which this used to write for every object, is far off (checked).
        let sphere_svg = phong_figures::svg::render(&Scene {
            object: Object::Sphere,
            ..scene.clone()
        })
        .unwrap();
        let wrong = block_difference(&png, &resvg_render(&sphere_svg, 128, 128), 8);
        eprintln!(
            "{}: max {max}, over {over:.4}, blocks {blocks:.1}; the sphere's SVG: blocks {wrong:.1}",
            object.name()
        );
        assert!(
            wrong > 60.0,
            "{}: the sphere's SVG is {wrong} away",
            object.name()
        );
        assert!(
            over < 0.05,
            "{}: max {max}, {:.3}% over 16",
            object.name(),
            100.0 * over
        );
        assert!(
            blocks < 30.0,
            "{}: 8×8 block means differ by {blocks}",
            object.name()
        );
    }
}
