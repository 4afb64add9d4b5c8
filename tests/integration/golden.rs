//! Golden images: a small PNG per figure kind in `tests/golden/`, compared within one level per
//! channel, so a refactor can prove that the pictures did not change.
//!
//! `MAKE_REF=1 cargo test --test integration golden::` rewrites the references from the current
//! code (look at them before committing). On a mismatch the test writes
//! `tests/diffs/NAME.png`: expected | difference (red where a channel differs by more than one
//! level, grey elsewhere) | actual, and fails naming the file.

use std::path::{Path, PathBuf};

use image::{Rgba, RgbaImage};

/// Each case: a name and the command that draws it (`-o FILE` is added).
const CASES: &[(&str, &[&str])] = &[
    ("render_phong", &["render", "--size", "64"]),
    (
        "render_flat_overlays",
        &[
            "render",
            "--shading",
            "flat",
            "--size",
            "96",
            "--vertices",
            "40",
            "--wireframe",
            "--normals",
            "face",
            "--light-arrow",
        ],
    ),
    (
        "render_analytic_linear",
        &[
            "render",
            "--shading",
            "analytic",
            "--size",
            "64",
            "--linear",
        ],
    ),
    ("compare", &["compare", "--size", "48", "--dpi", "96"]),
    ("terms", &["terms", "--size", "48", "--dpi", "96"]),
    (
        "sweep",
        &[
            "sweep",
            "--shininess",
            "4..64",
            "--size",
            "40",
            "--dpi",
            "96",
            "--columns",
            "3",
        ],
    ),
    (
        "panels_titled",
        &[
            "compare",
            "--size",
            "64",
            "--dpi",
            "96",
            "--title",
            "Normals",
            "--vertices",
            "40",
            "--panel",
            "caption=Face; shading=flat; normals=face",
            "--panel",
            "caption=Averaged; shading=phong; normals=vertex",
        ],
    ),
    (
        "light_types_arrows",
        &[
            "compare",
            "--size",
            "64",
            "--dpi",
            "96",
            "--light-arrow",
            "--area-samples",
            "16",
            "--panel",
            "caption=Directional; light=directional:dir=1,-1,-1",
            "--panel",
            "caption=Point; light=point:pos=1.2,1.2,1.6",
            "--panel",
            "caption=Spot; light=spot:pos=0.4,0.4,3:dir=-0.1,-0.1,-1",
            "--panel",
            "caption=Area; light=area:pos=-1.5,1.5,1.5:normal=1,-1,-1:size=1.6,0.4",
        ],
    ),
    (
        "ellipsoid",
        &[
            "compare",
            "--object",
            "ellipsoid",
            "--size",
            "64",
            "--dpi",
            "96",
            "--panel",
            "caption=Naive; normal-transform=naive",
            "--panel",
            "caption=Normal matrix",
            "--panel",
            "caption=Exact; shading=analytic",
        ],
    ),
    (
        "terrain_oblique",
        &[
            "compare",
            "--object",
            "terrain",
            "--terrain",
            "crater",
            "--shading",
            "flat,phong",
            "--elevation",
            "30",
            "--azimuth",
            "200",
            "--vertices",
            "400",
            "--size",
            "64",
            "--dpi",
            "96",
        ],
    ),
    (
        "terrain_map",
        &[
            "render",
            "--object",
            "terrain",
            "--size",
            "64",
            "--vertices",
            "400",
        ],
    ),
    (
        "diagram_diffuse",
        &["diagram", "diffuse", "--angles", "0,60", "--size", "96"],
    ),
    ("diagram_lights", &["diagram", "lights", "--size", "96"]),
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests")
}

/// The image a case draws now.
fn draw(args: &[&str]) -> RgbaImage {
    let dir = tempfile::tempdir().unwrap();
    let bytes = crate::support::written_by(args, dir.path(), "actual.png");
    image::load_from_memory(&bytes).unwrap().to_rgba8()
}

/// Whether two pixels are within one level per channel.
fn close(a: &Rgba<u8>, b: &Rgba<u8>) -> bool {
    a.0.iter().zip(b.0).all(|(&x, y)| x.abs_diff(y) <= 1)
}

/// expected | difference | actual, side by side (differently sized images: top-left aligned).
fn diff_image(expected: &RgbaImage, actual: &RgbaImage) -> RgbaImage {
    let (w, h) = (
        expected.width().max(actual.width()),
        expected.height().max(actual.height()),
    );
    let mut out = RgbaImage::from_pixel(3 * w, h, Rgba([255, 255, 255, 255]));
    for (x, y, p) in expected.enumerate_pixels() {
        out.put_pixel(x, y, *p);
    }
    for (x, y, p) in actual.enumerate_pixels() {
        out.put_pixel(2 * w + x, y, *p);
    }
    for y in 0..h {
        for x in 0..w {
            let (e, a) = (
                expected.get_pixel_checked(x, y),
                actual.get_pixel_checked(x, y),
            );
            let same = matches!((e, a), (Some(e), Some(a)) if close(e, a));
            let mark = if same {
                Rgba([200, 200, 200, 255])
            } else {
                Rgba([230, 0, 0, 255])
            };
            out.put_pixel(w + x, y, mark);
        }
    }
    out
}

#[test]
fn every_figure_kind_matches_its_golden_image() {
    let remake = std::env::var_os("MAKE_REF").is_some_and(|v| v == "1");
    let mut failures = Vec::new();
    for (name, args) in CASES {
        let actual = draw(args);
        let reference = root().join("golden").join(format!("{name}.png"));
        if remake {
            actual.save(&reference).unwrap();
            continue;
        }
        let expected = image::open(&reference)
            .unwrap_or_else(|e| panic!("{}: {e} (MAKE_REF=1 makes it)", reference.display()))
            .to_rgba8();
        let differing = if expected.dimensions() == actual.dimensions() {
            expected
                .pixels()
                .zip(actual.pixels())
                .filter(|(e, a)| !close(e, a))
                .count()
        } else {
            usize::MAX
        };
        if differing > 0 {
            let diffs = root().join("diffs");
            std::fs::create_dir_all(&diffs).unwrap();
            let path = diffs.join(format!("{name}.png"));
            diff_image(&expected, &actual).save(&path).unwrap();
            failures.push(format!(
                "{name}: {} (expected {:?}, got {:?}); see {}",
                if differing == usize::MAX {
                    "size differs".to_string()
                } else {
                    format!("{differing} pixels differ by more than one level")
                },
                expected.dimensions(),
                actual.dimensions(),
                path.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The comparison itself: one level passes, two fail, and the diff image marks the pixel.
#[test]
fn the_comparison_allows_one_level_and_marks_more() {
    let a = RgbaImage::from_pixel(2, 1, Rgba([100, 100, 100, 255]));
    let mut b = a.clone();
    b.put_pixel(0, 0, Rgba([101, 99, 100, 255]));
    assert!(a.pixels().zip(b.pixels()).all(|(x, y)| close(x, y)));
    b.put_pixel(1, 0, Rgba([102, 100, 100, 255]));
    let d = diff_image(&a, &b);
    assert_eq!(d.dimensions(), (6, 1));
    assert_eq!(d.get_pixel(2, 0).0, [200, 200, 200, 255]);
    assert_eq!(d.get_pixel(3, 0).0, [230, 0, 0, 255]);
}
