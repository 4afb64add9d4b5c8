//! An explicit camera: `--elevation`/`--azimuth` given are always honoured (the top-down cube
//! included), the defaults are the library's, and the sphere seen from an orbit keeps its light
//! fixed in the world.

use std::path::Path;

use glam::Vec3;
use phong_figures::Object;
use phong_figures::View;
use phong_figures::{Background, DirectionalLight, Scene, ShadingMode, render};

use crate::support::max_difference;

fn cli_png(dir: &Path, name: &str, args: &[&str]) -> Vec<u8> {
    let all = [&["render", "--size", "96"][..], args].concat();
    crate::support::written_by(&all, dir, name)
}

#[test]
fn a_cube_seen_from_straight_above_shows_its_top_face_only() {
    let scene = Scene {
        size: 128,
        shading: ShadingMode::Flat,
        object: Object::Cube { scale: Vec3::ONE },
        view: Some(View::default()),
        background: Background::Transparent,
        // The cube's own sun, as the command line gives it.
        ..Scene::of(Object::Cube { scale: Vec3::ONE })
    };
    let frame = phong_figures::render_frame(&scene).unwrap();
    // Every drawn triangle is the top face's (its view-space normal towards the camera) ...
    let mesh = frame.mesh.unwrap();
    assert!(
        mesh.face_normals
            .iter()
            .all(|n| (*n - Vec3::Z).length() < 1e-5)
    );
    // ... and every fully covered pixel has that one face's colour.
    let colours: std::collections::BTreeSet<[u8; 3]> = frame
        .pixmap
        .pixels()
        .iter()
        .filter(|p| p.alpha() == 255)
        .map(|p| [p.red(), p.green(), p.blue()])
        .collect();
    assert_eq!(colours.len(), 1, "{colours:?}");
    // The default view shows three faces.
    let default = render(&Scene {
        view: None,
        ..scene.clone()
    })
    .unwrap();
    let three: std::collections::BTreeSet<[u8; 3]> = default
        .pixels()
        .iter()
        .filter(|p| p.alpha() == 255)
        .map(|p| [p.red(), p.green(), p.blue()])
        .collect();
    assert!(three.len() >= 3, "{three:?}");
}

#[test]
fn a_given_view_is_honoured_and_the_default_is_the_librarys() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cube = ["--object", "cube", "--shading", "flat"];
    let default = cli_png(d, "default.png", &cube);
    let given = cli_png(
        d,
        "given.png",
        &[&cube[..], &["--elevation", "30", "--azimuth", "35"]].concat(),
    );
    assert_eq!(default, given, "30/35 given is the default");
    let top = cli_png(
        d,
        "top.png",
        &[&cube[..], &["--elevation", "90", "--azimuth", "180"]].concat(),
    );
    assert_ne!(default, top, "90/180 given on the cube is drawn from above");
    // One angle given: the other is the object's default (the cube's azimuth 35).
    let low = cli_png(d, "low.png", &[&cube[..], &["--elevation", "30"]].concat());
    assert_eq!(default, low);
    // The sphere's default is straight down, given or not.
    let sphere = cli_png(d, "sphere.png", &[]);
    let down = cli_png(d, "down.png", &["--elevation", "90", "--azimuth", "180"]);
    assert_eq!(sphere, down);
    // The ellipsoid's default is straight down too; a view from the side is drawn.
    let ellipsoid = ["--object", "ellipsoid", "--scale", "2,1,1"];
    let flat_top = cli_png(d, "e.png", &ellipsoid);
    let e_down = cli_png(
        d,
        "e-down.png",
        &[&ellipsoid[..], &["--elevation", "90", "--azimuth", "180"]].concat(),
    );
    assert_eq!(flat_top, e_down);
    let e_side = cli_png(
        d,
        "e-side.png",
        &[&ellipsoid[..], &["--azimuth", "0"]].concat(),
    );
    assert_ne!(flat_top, e_side);
}

#[test]
fn the_sphere_seen_from_the_opposite_side_is_lit_by_the_light_turned_half_round() {
    // The camera at azimuth 0 is the one at 180 turned half a turn about the vertical axis;
    // with the light fixed in the world, that picture is the one from azimuth 180 with the light
    // turned half a turn the other way: (x, y, z) → (−x, −y, z).
    for elevation in [90.0, 30.0] {
        for shading in [ShadingMode::Analytic, ShadingMode::Phong] {
            let at = |azimuth, direction| Scene {
                size: 128,
                shading,
                view: Some(View { elevation, azimuth }),
                light: DirectionalLight {
                    direction,
                    ..DirectionalLight::default()
                },
                ..Scene::default()
            };
            let a = render(&at(180.0, Vec3::new(1.0, -1.0, -1.0))).unwrap();
            let b = render(&at(0.0, Vec3::new(-1.0, 1.0, -1.0))).unwrap();
            let worst = max_difference(a.data(), b.data());
            assert!(worst <= 1, "elevation {elevation} {shading:?}: {worst}");
        }
    }
    // And the view moves the highlight: from 30° above the horizon the picture differs.
    let top = render(&Scene {
        size: 128,
        ..Scene::default()
    })
    .unwrap();
    let low = render(&Scene {
        size: 128,
        view: Some(View {
            elevation: 30.0,
            azimuth: 180.0,
        }),
        ..Scene::default()
    })
    .unwrap();
    assert!(max_difference(top.data(), low.data()) > 100);
}

#[test]
fn a_sweep_orbit_frame_is_render_at_that_azimuth() {
    let dir = tempfile::tempdir().unwrap();
    let each = crate::support::sweep_frames(
        dir.path(),
        &[
            "--size",
            "96",
            "--elevation",
            "40",
            "--sweep",
            "azimuth=100,250",
        ],
        "orbit.apng",
    );
    for azimuth in ["100", "250"] {
        let frame = std::fs::read(each.join(format!("azimuth-{azimuth}.png"))).unwrap();
        let png = cli_png(
            dir.path(),
            "r.png",
            &["--elevation", "40", "--azimuth", azimuth],
        );
        let (frame, png) = (
            phong_figures::tiny_skia::Pixmap::decode_png(&frame).unwrap(),
            phong_figures::tiny_skia::Pixmap::decode_png(&png).unwrap(),
        );
        assert_eq!(frame.data(), png.data(), "azimuth {azimuth}");
    }
}

#[test]
fn the_camera_orbits_the_cube_as_render_draws_it() {
    let dir = tempfile::tempdir().unwrap();
    let each = crate::support::sweep_frames(
        dir.path(),
        &[
            "--object",
            "cube",
            "--size",
            "96",
            "--sweep",
            "azimuth=35,125",
        ],
        "orbit.apng",
    );
    let decode = |bytes: &[u8]| phong_figures::tiny_skia::Pixmap::decode_png(bytes).unwrap();
    let first = decode(&std::fs::read(each.join("azimuth-35.png")).unwrap());
    let turned = decode(&std::fs::read(each.join("azimuth-125.png")).unwrap());
    let default = decode(&cli_png(dir.path(), "d.png", &["--object", "cube"]));
    let at_125 = decode(&cli_png(
        dir.path(),
        "t.png",
        &["--object", "cube", "--azimuth", "125"],
    ));
    assert_eq!(
        first.data(),
        default.data(),
        "azimuth 35 is the default view"
    );
    assert_eq!(turned.data(), at_125.data());
    assert_ne!(first.data(), turned.data());
}

/// The sphere turned into the camera's frame is seen from where the cube's oblique camera
/// stands: at elevation 45°, azimuth 180 (from the south), the sphere's pixel whose normal is
/// the world's up has the colour of the cube's top face, and the pixel whose normal faces south
/// the colour of the cube's south face (both analytic, one directional light from the
/// north-west, so the top is lit and the south face is in shadow). Failed when the sphere was
/// seen from the north.
#[test]
fn the_sphere_and_the_cube_are_seen_from_the_same_place() {
    let (size, elevation) = (128u32, 45f32);
    let view = Some(View {
        elevation,
        azimuth: 180.0,
    });
    let light = DirectionalLight::default();
    let scene = |object| Scene {
        size,
        shading: ShadingMode::Analytic,
        object,
        view,
        light,
        ..Scene::default()
    };
    let sphere = render(&scene(Object::Sphere)).unwrap();
    let cube = render(&scene(Object::Cube { scale: Vec3::ONE })).unwrap();
    let at = |pixmap: &phong_figures::tiny_skia::Pixmap, x: f32, y: f32| {
        let p = pixmap.pixel(x.floor() as u32, y.floor() as u32).unwrap();
        assert_eq!(p.alpha(), 255);
        [p.red(), p.green(), p.blue()]
    };
    let (centre, radius) = (size as f32 / 2.0, 0.45 * size as f32);
    let (up, down) = (elevation.to_radians().cos(), elevation.to_radians().sin());
    // Up the image is the top face (the cube's centre is the image's, its top half the top face).
    let top = (
        at(&sphere, centre, centre - radius * up),
        at(&cube, centre, centre - size as f32 / 8.0),
    );
    let south = (
        at(&sphere, centre, centre + radius * down),
        at(&cube, centre, centre + size as f32 / 8.0),
    );
    for (what, (sphere, cube)) in [("top", top), ("south", south)] {
        let gap = (0..3).map(|c| sphere[c].abs_diff(cube[c])).max().unwrap();
        // The sphere's pixel centre is within half a pixel of the point whose normal that is.
        assert!(gap <= 3, "{what}: sphere {sphere:?}, cube {cube:?}");
    }
    assert!(
        top.1[0] > south.1[0] + 50,
        "the top is lit, the south face not: {top:?} {south:?}"
    );
}
