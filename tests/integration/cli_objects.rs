//! The binary's issue-6 flags: lights, specular model, objects, sun, mesh; scene-file keys.

use crate::support::{phong_figures, refused};

#[test]
fn bad_lights_objects_and_suns_are_refused_naming_the_flag() {
    refused(&["--light", "laser:pos=0,0,3"], "--light");
    refused(&["--light", "point:pos=1,2"], "--light");
    refused(&["--light", "spot:pos=0,0,3:dir=0,0,0"], "--light");
    refused(&["--area-samples", "0"], "--area-samples");
    refused(&["--specular-model", "cook"], "--specular-model");
    refused(&["--object", "torus"], "--object");
    refused(&["--object", "ellipsoid", "--scale", "1,0,1"], "--scale");
    refused(&["--object", "ellipsoid", "--scale", "1,1e-6,1"], "--scale");
    refused(
        &["--object", "terrain", "--sun-altitude", "0"],
        "--sun-altitude",
    );
    refused(&["--object", "terrain", "--terrain", "alps"], "--terrain");
    refused(
        &["--sun-azimuth", "10", "--light-dir", "1,1,1"],
        "--sun-azimuth",
    );
    refused(&["--object", "ellipsoid", "--mesh", "adaptive"], "--mesh");
}

fn bytes_of(args: &[&str], scene: Option<&str>) -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.png");
    let mut cmd = phong_figures();
    cmd.arg("render").args(["--size", "64"]).args(args);
    if let Some(text) = scene {
        let path = dir.path().join("s.toml");
        std::fs::write(&path, text).unwrap();
        cmd.arg("--scene").arg(&path);
    }
    cmd.arg("-o").arg(&out).assert().success();
    std::fs::read(&out).unwrap()
}

#[test]
fn lights_and_objects_read_the_same_from_flags_and_from_a_scene_file() {
    let flags = bytes_of(
        &[
            "--light",
            "point:pos=2,2,3",
            "--light",
            "spot:pos=0,0,3:dir=0,0,-1:colour=0.3,0.3,1",
            "--specular-model",
            "blinn",
        ],
        None,
    );
    let file = bytes_of(
        &[],
        Some(
            "light = [\"point:pos=2,2,3\", \"spot:pos=0,0,3:dir=0,0,-1:colour=0.3,0.3,1\"]\n\
             specular-model = \"blinn\"\n",
        ),
    );
    assert_eq!(flags, file);
    assert_ne!(flags, bytes_of(&[], None), "the lights changed nothing");
    let terrain = [
        "--object",
        "terrain",
        "--terrain",
        "crater",
        "--sun-azimuth",
        "90",
    ];
    let file = "object = \"terrain\"\nterrain = \"crater\"\nsun-azimuth = 90\n";
    assert_eq!(bytes_of(&terrain, None), bytes_of(&[], Some(file)));
}

#[test]
fn print_scene_reads_back_to_the_same_picture() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--size",
        "64",
        "--object",
        "ellipsoid",
        "--scale",
        "1.5,1,0.4",
        "--normal-transform",
        "naive",
        "--light",
        "area:pos=0,2,2:normal=0,-1,-1:size=1,0.5",
        "--area-samples",
        "8",
    ];
    let printed = phong_figures()
        .arg("render")
        .args(args)
        .arg("--print-scene")
        .output()
        .unwrap();
    assert!(printed.status.success());
    let path = dir.path().join("s.toml");
    std::fs::write(&path, &printed.stdout).unwrap();
    let direct = bytes_of(&args[2..], None);
    let dir2 = tempfile::tempdir().unwrap();
    let out = dir2.path().join("f.png");
    phong_figures()
        .args(["render", "--scene"])
        .arg(&path)
        .arg("-o")
        .arg(&out)
        .assert()
        .success();
    assert_eq!(std::fs::read(&out).unwrap(), direct);
}

/// The terrain's and the solids' default suns are the library's (`Scene::of`): a library user
/// who gives no light gets the pixels the command line draws.
#[test]
fn the_default_sun_is_the_librarys() {
    use glam::Vec3;
    use phong_figures::scene::{Object, TerrainPreset};
    use phong_figures::{Scene, output, render};
    let terrain = Object::Terrain {
        preset: TerrainPreset::Hills,
        seed: 1,
    };
    let cube = Object::Cube { scale: Vec3::ONE };
    for (args, object) in [
        (["--object", "terrain"], terrain),
        (["--object", "cube"], cube),
    ] {
        let mut scene = Scene::of(object);
        scene.size = 64;
        if object.is_solid() {
            scene.view = Some(scene.view());
        }
        let pixmap = render(&scene).unwrap();
        let png = output::encode_png(&pixmap, scene.dpi, Default::default()).unwrap();
        assert_eq!(bytes_of(&args, None), png, "{args:?}");
        // Not the sphere's light: the default matters.
        assert_ne!(scene.light, Scene::default().light);
    }
}
