//! Point, spot, several lights and Blinn–Phong through the renderer: pixels against values
//! computed here by hand (f64, from the formulas, not from the library's shading code).

use glam::{DVec3, Vec3};
use phong_figures::SpecularModel;
use phong_figures::{Attenuation, Light, LightKind};
use phong_figures::{Background, Scene, ShadingMode, render};

const SIZE: u32 = 128;

fn scene(lights: Vec<Light>, shading: ShadingMode) -> Scene {
    Scene {
        size: SIZE,
        shading,
        lights,
        background: Background::Colour(Vec3::ZERO),
        ..Scene::default()
    }
}

fn pixel(pixmap: &phong_figures::tiny_skia::Pixmap, i: u32, j: u32) -> [u8; 3] {
    let p = pixmap.pixel(i, j).unwrap();
    [p.red(), p.green(), p.blue()]
}

/// The unit-sphere point seen at pixel (i, j) (its own normal), by the framing contract.
fn sphere_point(i: u32, j: u32) -> DVec3 {
    let s = 0.45 * SIZE as f64;
    let half = 0.5 * SIZE as f64;
    let (x, y) = ((i as f64 + 0.5 - half) / s, (half - j as f64 - 0.5) / s);
    DVec3::new(x, y, (1.0 - x * x - y * y).sqrt())
}

/// The lecture's sum for one positioned light with a factor `k` (attenuation × cone) on diffuse
/// and specular, viewer at infinity along +z, default material, white light; 8-bit, clamped.
fn by_hand(p: DVec3, light_pos: DVec3, k: impl Fn(DVec3, f64) -> f64) -> [u8; 3] {
    let (object, ambient, diffuse, specular, shininess) =
        (DVec3::new(1.0, 0.5, 0.31), 0.1, 1.0, 0.5, 32.0);
    let n = p;
    let to_light = light_pos - p;
    let d = to_light.length();
    let l = to_light / d;
    let factor = k(l, d);
    let n_dot_l = n.dot(l).max(0.0);
    let r = 2.0 * n.dot(l) * n - l;
    let spec = if n.dot(l) > 0.0 {
        r.z.max(0.0).powf(shininess)
    } else {
        0.0
    };
    let c = object * (ambient + factor * (diffuse * n_dot_l + specular * spec));
    c.to_array()
        .map(|v| (255.0 * v.clamp(0.0, 1.0)).round() as u8)
}

fn close(got: [u8; 3], want: [u8; 3], tolerance: i32, at: (u32, u32)) {
    for k in 0..3 {
        assert!(
            (got[k] as i32 - want[k] as i32).abs() <= tolerance,
            "pixel {at:?}: got {got:?}, by hand {want:?}"
        );
    }
}

/// Pixels across the lit half, the highlight and the shadow side.
const POINTS: [(u32, u32); 6] = [(64, 64), (80, 48), (90, 40), (40, 90), (30, 64), (64, 100)];

#[test]
fn point_light_pixels_match_the_hand_computed_values() {
    let pos = DVec3::new(2.0, 2.0, 3.0);
    let atten = Attenuation::default();
    let light = Light {
        kind: LightKind::Point {
            position: pos.as_vec3(),
            attenuation: atten,
        },
        colour: Vec3::ONE,
    };
    let (c, l, q) = (0.0 + 1.0, 0.09, 0.032);
    let k = |_: DVec3, d: f64| 1.0 / (c + l * d + q * d * d);
    let analytic = render(&scene(vec![light], ShadingMode::Analytic)).unwrap();
    // Phong shading on a fine mesh: L per pixel from the interpolated surface point.
    let phong = render(&Scene {
        vertices: 6400,
        ..scene(vec![light], ShadingMode::Phong)
    })
    .unwrap();
    for (i, j) in POINTS {
        let want = by_hand(sphere_point(i, j), pos, k);
        close(pixel(&analytic, i, j), want, 1, (i, j));
        close(pixel(&phong, i, j), want, 3, (i, j));
    }
    // The light is the same: moving it changes the picture (L is not a constant).
    let moved = Light {
        kind: LightKind::Point {
            position: Vec3::new(-2.0, 2.0, 3.0),
            attenuation: atten,
        },
        ..light
    };
    let other = render(&scene(vec![moved], ShadingMode::Analytic)).unwrap();
    assert_ne!(pixel(&other, 90, 40), pixel(&analytic, 90, 40));
}

#[test]
fn spot_light_pixels_match_inside_on_the_edge_and_outside_the_cone() {
    let pos = DVec3::new(0.0, 0.0, 3.0);
    let (inner, outer) = (6.0f64, 15.0f64);
    let light = Light {
        kind: LightKind::Spot {
            position: pos.as_vec3(),
            direction: Vec3::new(0.0, 0.0, -1.0),
            inner_deg: inner as f32,
            outer_deg: outer as f32,
            attenuation: Attenuation::NONE,
        },
        colour: Vec3::ONE,
    };
    let cone = |l: DVec3, _: f64| {
        let cos_theta = -l.dot(DVec3::new(0.0, 0.0, -1.0)); // −L·axis
        let (ci, co) = (inner.to_radians().cos(), outer.to_radians().cos());
        let t = ((cos_theta - co) / (ci - co)).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    };
    let image = render(&scene(vec![light], ShadingMode::Analytic)).unwrap();
    // Angle from the axis at the sphere point seen at pixel (64 + k, 64).
    let angle = |i: u32| {
        let p = sphere_point(i, 64);
        (pos - p).normalize().dot(DVec3::Z).acos().to_degrees()
    };
    let (mut inside, mut edge, mut outside) = (0, 0, 0);
    for i in (64..120).step_by(3) {
        let want = by_hand(sphere_point(i, 64), pos, cone);
        close(pixel(&image, i, 64), want, 1, (i, 64));
        let a = angle(i);
        if a < inner {
            inside += 1;
        } else if a < outer {
            edge += 1;
        } else {
            outside += 1;
        }
    }
    assert!(
        inside > 0 && edge > 1 && outside > 0,
        "{inside} {edge} {outside}"
    );
    // Outside the cone only ambient is left.
    let ambient = (255.0f64 * 0.1).round() as u8;
    assert_eq!(pixel(&image, 118, 64)[0], ambient);
}

#[test]
fn several_lights_add_up() {
    let a = Light::directional(Vec3::new(1.0, -1.0, -1.0));
    let b = Light {
        kind: LightKind::Point {
            position: Vec3::new(-2.0, 1.0, 2.0),
            attenuation: Attenuation::default(),
        },
        colour: Vec3::new(0.2, 0.3, 1.0),
    };
    let dim = |mut s: Scene| {
        s.material.colour = Vec3::splat(0.4);
        s.material.ambient = 0.0;
        s
    };
    let [one, two, both] = [vec![a], vec![b], vec![a, b]]
        .map(|lights| render(&dim(scene(lights, ShadingMode::Analytic))).unwrap());
    let mut checked = 0;
    for (i, j) in POINTS {
        let (x, y, z) = (pixel(&one, i, j), pixel(&two, i, j), pixel(&both, i, j));
        for k in 0..3 {
            let sum = x[k] as i32 + y[k] as i32;
            if sum < 250 {
                assert!(
                    (z[k] as i32 - sum).abs() <= 1,
                    "{i},{j}: {x:?}+{y:?} vs {z:?}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 10);
}

#[test]
fn blinn_uses_the_halfway_vector() {
    let mut s = scene(Vec::new(), ShadingMode::Analytic);
    s.specular_model = SpecularModel::Blinn;
    s.material.shininess = 4.0;
    let image = render(&s).unwrap();
    let l = DVec3::new(-1.0, 1.0, 1.0).normalize();
    let h = (l + DVec3::Z).normalize();
    for (i, j) in POINTS {
        let n = sphere_point(i, j);
        let spec = if n.dot(l) > 0.0 {
            n.dot(h).max(0.0).powf(4.0)
        } else {
            0.0
        };
        let c = DVec3::new(1.0, 0.5, 0.31) * (0.1 + n.dot(l).max(0.0) + 0.5 * spec);
        let want = c
            .to_array()
            .map(|v| (255.0 * v.clamp(0.0, 1.0)).round() as u8);
        close(pixel(&image, i, j), want, 1, (i, j));
    }
}

/// Issue 11, item 7: the shorthand single light (`--light-dir`, `--light-colour`) and the same
/// light spelled as `--light directional:…` are one light, shaded by one code path, so they give
/// the same bytes, in every mode (at 128 px the two used to differ by one level on 69 pixels).
#[test]
fn the_shorthand_light_and_one_directional_light_give_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let render = |name: &str, args: &[&str]| {
        let all = [&["render", "--size", "128"][..], args].concat();
        crate::support::written_by(&all, dir.path(), name)
    };
    for shading in ["flat", "gouraud", "phong", "analytic"] {
        for (d, colour) in [("1,-1,-1", "1,1,1"), ("-0.3,0.8,-1", "0.9,0.6,1.2")] {
            let shorthand = render(
                "short.png",
                &[
                    "--shading",
                    shading,
                    "--light-dir",
                    d,
                    "--light-colour",
                    colour,
                ],
            );
            let general = render(
                "general.png",
                &[
                    "--shading",
                    shading,
                    "--light",
                    &format!("directional:dir={d}:colour={colour}"),
                ],
            );
            assert!(
                shorthand == general,
                "{shading}, dir {d}, colour {colour}: the two spellings differ"
            );
        }
    }
}

/// A positioned light inside the object lights nothing that is seen (the picture would be
/// ambient only, with no hint why): refused, naming --light, for each object with an inside;
/// just outside is drawn.
#[test]
fn a_light_inside_the_object_is_refused_and_one_just_outside_is_drawn() {
    use super::support::{phong_figures, refused};
    let inside: [&[&str]; 6] = [
        &["--light", "point:pos=0,0,0.5"],
        &["--light", "spot:pos=0.6,0,0.6:dir=0,0,-1"],
        &["--light", "area:pos=0,0,0:normal=0,0,1:size=1,1"],
        // The ellipsoid is drawn with semi-axes scale / max(sx, sy) = (1, 0.5, 0.25).
        &[
            "--object",
            "ellipsoid",
            "--scale",
            "2,1,0.5",
            "--light",
            "point:pos=0,0,0.2",
        ],
        &["--object", "cube", "--light", "point:pos=0.9,-0.9,0.9"],
        &["--object", "cylinder", "--light", "point:pos=0.7,0.7,0.5"],
    ];
    for args in inside {
        refused(args, "--light");
    }
    let outside: [&[&str]; 4] = [
        &["--light", "point:pos=0,0,1.01"],
        &[
            "--object",
            "ellipsoid",
            "--scale",
            "2,1,0.5",
            "--light",
            "point:pos=0,0,0.3",
        ],
        &["--object", "cube", "--light", "point:pos=0.9,-0.9,1.1"],
        &["--object", "cylinder", "--light", "point:pos=0.75,0.75,0.5"],
    ];
    let dir = tempfile::tempdir().unwrap();
    for args in outside {
        phong_figures()
            .arg("render")
            .args(args)
            .args(["--size", "32", "-o"])
            .arg(dir.path().join("f.png"))
            .assert()
            .success();
    }
}
