//! `--panel`, `[[panel]]`, `--title` and `--caption` (issue 11, "Per-panel settings and your
//! own words").

use std::path::Path;

use crate::support::phong_figures;

const NORMALS_SLIDE: [&str; 4] = [
    "--panel",
    "caption=Face normals; shading=flat; normals=face",
    "--panel",
    "caption=Averaged normals; shading=phong; normals=vertex; light=directional:dir=-1,-1,-1; light=point:pos=0,2,3",
];

fn bytes(dir: &Path, name: &str, args: &[&str]) -> Vec<u8> {
    crate::support::written_by(args, dir, name)
}

#[test]
fn panels_from_flags_and_from_a_scene_file_give_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let common = ["compare", "--size", "64", "--dpi", "96", "--vertices", "40"];
    let flags = bytes(
        dir.path(),
        "a.png",
        &[&common[..], &NORMALS_SLIDE[..]].concat(),
    );
    let file = dir.path().join("slide.toml");
    std::fs::write(
        &file,
        r#"
[[panel]]
caption = "Face normals"
shading = "flat"
normals = "face"

[[panel]]
caption = "Averaged normals"
shading = "phong"
normals = "vertex"
light = ["directional:dir=-1,-1,-1", "point:pos=0,2,3"]
"#,
    )
    .unwrap();
    let from_file = bytes(
        dir.path(),
        "b.png",
        &[&common[..], &["--scene", file.to_str().unwrap()]].concat(),
    );
    assert!(flags == from_file, "--panel and [[panel]] differ");
    // The panels differ from the plain comparison (they took effect).
    let plain = bytes(dir.path(), "c.png", &common);
    assert!(plain != flags);
}

#[test]
fn print_scene_of_a_paneled_figure_round_trips() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        &[
            "compare", "--size", "64", "--dpi", "96", "--title", "Normals",
        ][..],
        &NORMALS_SLIDE[..],
    ]
    .concat();
    let direct = bytes(dir.path(), "a.png", &args);
    let printed = phong_figures()
        .args(&args)
        .arg("--print-scene")
        .assert()
        .success();
    let text = String::from_utf8(printed.get_output().stdout.clone()).unwrap();
    assert!(
        text.contains("[[panel]]") && text.contains("title = \"Normals\""),
        "{text}"
    );
    let file = dir.path().join("printed.toml");
    std::fs::write(&file, text).unwrap();
    let back = bytes(
        dir.path(),
        "b.png",
        &["compare", "--scene", file.to_str().unwrap()],
    );
    assert!(direct == back, "the printed scene draws a different figure");
}

#[test]
fn a_bad_panel_is_refused_naming_its_number_caption_and_key() {
    for (panel, key) in [
        ("caption=Shiny; shinyness=8", "shinyness"),
        ("caption=Shiny; ambient=lots", "ambient"),
        ("caption=Shiny; ambient=-1", "ambient"),
        ("caption=Shiny; shading=toon", "shading"),
        ("caption=Shiny; size=64", "size"),
        (
            "caption=Shiny; shading=analytic; object=ellipsoid; normal-transform=naive",
            "normal-transform",
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("x.png");
        std::fs::write(&out, b"old").unwrap();
        let assert = phong_figures()
            .args(["compare", "--panel", "caption=Fine", "--panel", panel, "-o"])
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(
            stderr.contains("panel 2") && stderr.contains("\"Shiny\"") && stderr.contains(key),
            "{panel}: {stderr}"
        );
        assert_eq!(std::fs::read(&out).unwrap(), b"old");
    }
}

#[test]
fn title_and_caption_are_drawn_and_take_room() {
    let dir = tempfile::tempdir().unwrap();
    let png = |name: &str, args: &[&str]| {
        let b = bytes(dir.path(), name, args);
        image::load_from_memory(&b).unwrap().to_rgba8()
    };
    let plain = png("a.png", &["compare", "--size", "64", "--dpi", "96"]);
    let titled = png(
        "b.png",
        &[
            "compare",
            "--size",
            "64",
            "--dpi",
            "96",
            "--title",
            "Three modes",
        ],
    );
    assert_eq!(plain.width(), titled.width());
    assert!(titled.height() > plain.height() + 10);
    // Dark title ink in the strip above the panels.
    let strip = titled.height() - plain.height();
    let ink = titled
        .enumerate_pixels()
        .filter(|(_, y, p)| *y < strip && p.0[0] < 100)
        .count();
    assert!(ink > 20, "no title drawn");
    // render: a bare square without words, a sheet with a caption under it with one.
    let bare = png("c.png", &["render", "--size", "64"]);
    assert_eq!(bare.dimensions(), (64, 64));
    let captioned = png(
        "d.png",
        &[
            "render",
            "--size",
            "64",
            "--dpi",
            "96",
            "--caption",
            "Phong",
        ],
    );
    assert!(captioned.height() > captioned.width());
}

/// An orbit of a terrain changes its shape's height from frame to frame; the frames of an
/// animation are all cut to the rows every frame covers, so they share one size (the fitted
/// panels of issue 11 item 12 had made them differ, and the writer refused them).
#[test]
fn an_orbit_of_a_fitted_shape_animates_with_frames_of_one_size() {
    let dir = tempfile::tempdir().unwrap();
    let each = crate::support::sweep_frames(
        dir.path(),
        &[
            "--object",
            "terrain",
            "--terrain",
            "crater",
            "--elevation",
            "35",
            "--sweep",
            "azimuth=0..270:4",
            "--size",
            "64",
        ],
        "orbit.apng",
    );
    let sizes: Vec<(u32, u32)> = ["0", "90", "180", "270"]
        .iter()
        .map(|a| {
            image::open(each.join(format!("azimuth-{a}.png")))
                .unwrap()
                .to_rgba8()
                .dimensions()
        })
        .collect();
    assert!(sizes.iter().all(|&s| s == sizes[0]), "{sizes:?}");
    // Cut to the shapes, not left square: the oblique crater is wider than it is tall.
    assert!(sizes[0].1 < sizes[0].0, "{sizes:?}");
}
