//! The solids through the binary: `--crease`, `--print-mesh`, the scene file (the renders
//! themselves are tested in the crate, `src/tests/solids.rs`).

use crate::support::refused;

#[test]
fn bad_creases_are_refused() {
    for bad in ["-1", "180.5", "NaN", "inf"] {
        refused(&["--object", "cube", "--crease", bad], "--crease");
    }
}

#[test]
fn print_mesh_shows_the_indexed_draw_counts() {
    let out = crate::support::phong_figures()
        .args([
            "render",
            "--object",
            "cube",
            "--vertices",
            "8",
            "--print-mesh",
        ])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    assert!(text.contains("face normals (flat): 24 vertices"), "{text}");
    assert!(
        text.contains("averaged normals (gouraud, phong): 8 vertices"),
        "{text}"
    );
    let out = crate::support::phong_figures()
        .args([
            "render",
            "--object",
            "cube",
            "--vertices",
            "8",
            "--crease",
            "30",
            "--print-mesh",
        ])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    assert!(
        text.contains("split at 30° (gouraud, phong): 24 vertices"),
        "{text}"
    );
}

#[test]
fn the_scene_file_takes_crease_and_print_scene_shows_the_solids_defaults() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("cube.toml");
    std::fs::write(&file, "object = \"cube\"\ncrease = 30.0\n").unwrap();
    let out = crate::support::phong_figures()
        .args(["render", "--print-scene", "--scene"])
        .arg(&file)
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    for line in [
        "crease = 30.0",
        "elevation = 30.0",
        "azimuth = 35.0",
        "scale = [1.0, 1.0, 1.0]",
    ] {
        assert!(text.lines().any(|l| l == line), "no {line:?} in {text}");
    }
    std::fs::write(&file, "object = \"cylinder\"\ncrease = 181.0\n").unwrap();
    let out = crate::support::phong_figures()
        .args(["render", "--scene"])
        .arg(&file)
        .arg("-o")
        .arg(dir.path().join("x.png"))
        .assert()
        .code(2);
    let stderr = String::from_utf8(out.get_output().stderr.clone()).unwrap();
    assert!(stderr.contains("crease"), "{stderr}");
    assert!(!dir.path().join("x.png").exists());
}
