//! The binary: flags, files, errors.

use crate::support::{phong_figures, refused};
use std::path::Path;

#[test]
fn render_writes_a_png_with_the_dpi() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sphere.png");
    phong_figures()
        .args([
            "render",
            "--size",
            "64",
            "--dpi",
            "150",
            "--light-dir",
            "-1,-1,-1",
            "-o",
        ])
        .arg(&out)
        .assert()
        .success();
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&out).unwrap()));
    let reader = decoder.read_info().unwrap();
    assert_eq!((reader.info().width, reader.info().height), (64, 64));
    assert_eq!(reader.info().pixel_dims.unwrap().xppu, 5906); // 150 / 0.0254
}

#[test]
fn the_same_command_writes_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let render_to = |name: &str| {
        let out = dir.path().join(name);
        phong_figures()
            .args([
                "render",
                "--size",
                "96",
                "--shading",
                "gouraud",
                "--color=0.2,0.4,0.9",
                "-o",
            ])
            .arg(&out)
            .assert()
            .success();
        std::fs::read(out).unwrap()
    };
    assert_eq!(render_to("a.png"), render_to("b.png"));
}

#[test]
fn bad_input_is_refused_with_one_line_naming_the_flag() {
    refused(&["--size", "0"], "--size");
    refused(&["--size", "4000000000"], "--size");
    refused(&["--size", "-3"], "--size");
    refused(&["--vertices", "3"], "--vertices");
    refused(&["--ambient", "-0.5"], "--ambient");
    refused(&["--diffuse", "NaN"], "--diffuse");
    refused(&["--specular", "inf"], "--specular");
    refused(&["--shininess", "-1"], "--shininess");
    refused(&["--light-dir", "0,0,0"], "--light-dir");
    refused(&["--light-dir", "1,2"], "--light-dir");
    refused(&["--light-dir", "1,x,2"], "--light-dir");
    refused(&["--colour", "1,1"], "--colour");
    refused(&["--light-colour", "-1,0,0"], "--light-colour");
    refused(&["--background", "purple"], "--background");
    refused(&["--viewer", "0,0,0.5"], "--viewer");
    refused(&["--shading", "toon"], "--shading");
    refused(&["--dpi", "0"], "--dpi");
    // The extremes: a viewer on the surface, at the centre, one past the largest size.
    refused(&["--viewer", "0,0,1"], "--viewer");
    refused(&["--viewer", "0.6,0.8,0"], "--viewer");
    refused(&["--viewer", "0,0,0"], "--viewer");
    refused(&["--size", "32769"], "--size");
    refused(&["--tone", "filmic"], "--tone");
}

#[test]
fn tone_reinhard_is_accepted_and_clamp_is_the_default() {
    let dir = tempfile::tempdir().unwrap();
    let [a, b, c] = ["default.png", "clamp.png", "reinhard.png"].map(|n| dir.path().join(n));
    for (out, extra) in [
        (&a, vec![]),
        (&b, vec!["--tone", "clamp"]),
        (&c, vec!["--tone", "reinhard"]),
    ] {
        phong_figures()
            .args(["render", "--size", "48", "--colour", "1,1,1"])
            .args(extra)
            .arg("-o")
            .arg(out)
            .assert()
            .success();
    }
    let read = |p: &std::path::Path| std::fs::read(p).unwrap();
    assert_eq!(read(&a), read(&b));
    assert_ne!(read(&a), read(&c));
}

#[test]
fn a_missing_output_directory_is_refused_before_rendering() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("missing/figure.png");
    let assert = phong_figures()
        .args(["render", "-o"])
        .arg(&out)
        .assert()
        .code(2);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(stderr.contains("does not exist"), "{stderr}");
    assert!(!Path::new(&out).exists());
}

#[test]
fn help_shows_every_default() {
    let assert = phong_figures()
        .args(["render", "--help"])
        .assert()
        .success();
    let help = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    for default in [
        "[default: phong]",
        "[default: 512]",
        "[default: 400]",
        "[default: 1,-1,-1]",
        "[default: 1,0.5,0.31]",
        "[default: 0.1]",
        "[default: 0.5]",
        "[default: 32]",
        "[default: 300]",
    ] {
        assert!(help.contains(default), "--help lacks {default}");
    }
    assert!(help.contains("--light-color") && help.contains("--color"));
}
