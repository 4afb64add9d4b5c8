//! The ellipsoid seen from any camera (`--elevation`/`--azimuth`): its visible hemisphere meshed
//! and drawn by the solids' camera, the analytic mode a ray–ellipsoid intersection per pixel, the
//! lights fixed in the world. Checked against an independent f64 oracle written from the
//! documented conventions (the camera basis, the fit, the lecture's Phong sum), against the
//! sphere, and at the numerical extremes of docs/stability.md.

use glam::{DVec2, DVec3, Vec3};
use phong_figures::NormalTransform;
use phong_figures::Object;
use phong_figures::View;
use phong_figures::measure::error_stats;
use phong_figures::tiny_skia::Pixmap;
use phong_figures::{DirectionalLight, Material, Scene, ShadingMode, render};

use crate::reference::pixel_xy;
use crate::support::{max_difference, phong_figures};

fn ellipsoid(scale: Vec3, normals: NormalTransform) -> Object {
    Object::Ellipsoid { scale, normals }
}

fn seen(object: Object, shading: ShadingMode, elevation: f32, azimuth: f32) -> Scene {
    Scene {
        size: 128,
        shading,
        object,
        view: Some(View { elevation, azimuth }),
        ..Scene::default()
    }
}

/// The camera's (right, up, towards the camera) from the documented convention: the azimuth
/// clockwise from north = +y, d = (sin az·cos el, cos az·cos el, sin el), up the image the
/// horizontal direction away from the camera tilted up.
fn basis(elevation: f64, azimuth: f64) -> [DVec3; 3] {
    let (el, az) = (elevation.to_radians(), azimuth.to_radians());
    let d = DVec3::new(az.sin() * el.cos(), az.cos() * el.cos(), el.sin());
    let up = DVec3::new(-az.sin() * el.sin(), -az.cos() * el.sin(), el.cos());
    [up.cross(d), up, d]
}

/// The oracle: the exact ellipsoid (semi-axes `axes`, already fitted) seen at pixel (i, j) by
/// the orthographic camera, as (point, exact normal), from the plain quadratic in f64; `None`
/// where the ray misses, and `u_rim` the unit-sphere point's distance from the outline
/// (1 − |u⊥|², 0 on the rim) so tests can keep away from it.
fn oracle_hit(
    axes: DVec3,
    (elevation, azimuth): (f64, f64),
    size: u32,
    i: u32,
    j: u32,
) -> Option<(DVec3, DVec3, f64)> {
    let [right, up, d] = basis(elevation, azimuth);
    let xy: DVec2 = pixel_xy(size, i, j);
    let o = (right * xy.x + up * xy.y) / axes;
    let v = d / axes; // the ray towards the camera, in unit-sphere coordinates
    // |o + t·v|² = 1, the root nearest the camera (largest t).
    let (a, b, c) = (v.dot(v), o.dot(v), o.dot(o) - 1.0);
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let t = (-b + disc.sqrt()) / a;
    let u = o + t * v;
    let p = u * axes;
    let n = (p / (axes * axes)).normalize();
    Some((p, n, disc / a))
}

/// The lecture's Phong sum for one directional light, V the camera direction, clamped, in f64.
fn oracle_colour(scene: &Scene, n: DVec3, v: DVec3) -> DVec3 {
    let m = &scene.material;
    let l = -scene.light.direction.as_dvec3().normalize();
    let n_dot_l = n.dot(l);
    let specular = if n_dot_l > 0.0 {
        let r = -l + 2.0 * n_dot_l * n;
        v.dot(r).max(0.0).powf(m.shininess as f64)
    } else {
        0.0
    };
    let sum = m.ambient as f64 + m.diffuse as f64 * n_dot_l.max(0.0) + m.specular as f64 * specular;
    (m.colour.as_dvec3() * scene.light.colour.as_dvec3() * sum).clamp(DVec3::ZERO, DVec3::ONE)
}

/// Whether the oracle's ray hits at pixel (i, j) and at the pixel centres `reach` pixels away in
/// all eight directions: the pixel is fully inside the outline, away from its anti-aliasing.
fn oracle_interior(axes: DVec3, view: (f64, f64), size: u32, i: u32, j: u32, reach: i64) -> bool {
    (-1..=1).all(|dj| {
        (-1..=1).all(|di| {
            let (x, y) = (i as i64 + reach * di, j as i64 + reach * dj);
            x >= 0
                && y >= 0
                && x < size as i64
                && y < size as i64
                && oracle_hit(axes, view, size, x as u32, y as u32).is_some()
        })
    })
}

fn rgb(p: &Pixmap, i: u32, j: u32) -> [u8; 3] {
    let p = p.pixel(i, j).unwrap();
    [p.red(), p.green(), p.blue()]
}

const VIEWS: [(f32, f32); 6] = [
    (45.0, 180.0),
    (30.0, 35.0),
    (10.0, 300.0),
    (90.0, 270.0),
    (60.0, 90.0),
    (2.0, 0.0),
];

/// The analytic ellipsoid from the side is the exact one: every pixel whose centre's ray hits it
/// (away from the outline) within one level of the f64 oracle, from six views and three scales.
#[test]
fn the_analytic_ellipsoid_from_any_view_is_the_exact_ray_cast() {
    for scale in [
        Vec3::new(2.0, 1.0, 0.5),
        Vec3::new(1.0, 0.3, 0.8),
        Vec3::new(0.5, 1.0, 1.0),
    ] {
        // c ≤ max(a, b) here: the fit divides by max(a, b) from every view (docs).
        let axes = (scale / scale.x.max(scale.y)).as_dvec3();
        for (elevation, azimuth) in VIEWS {
            let scene = seen(
                ellipsoid(scale, NormalTransform::NormalMatrix),
                ShadingMode::Analytic,
                elevation,
                azimuth,
            );
            let image = render(&scene).unwrap();
            let d = basis(elevation as f64, azimuth as f64)[2];
            let (mut worst, mut count) = (0u8, 0);
            for j in 0..scene.size {
                for i in 0..scene.size {
                    let view = (elevation as f64, azimuth as f64);
                    if !oracle_interior(axes, view, scene.size, i, j, 1) {
                        continue;
                    }
                    let (_, n, _) = oracle_hit(axes, view, scene.size, i, j).unwrap();
                    let want = (255.0 * oracle_colour(&scene, n, d)).round();
                    let got = rgb(&image, i, j);
                    for c in 0..3 {
                        worst = worst.max((got[c] as f64 - want[c]).abs() as u8);
                    }
                    count += 1;
                }
            }
            assert!(
                count > 500,
                "{scale} from {elevation}/{azimuth}: {count} pixels"
            );
            assert!(
                worst <= 1,
                "{scale} from {elevation}/{azimuth}: {worst} levels from the oracle"
            );
        }
    }
}

/// The ellipsoid with scale 1,1,1 is the unit sphere: from every view, in every mode, it is the
/// sphere's picture from that view (the sphere is drawn by turning its lights into the camera's
/// frame, the ellipsoid by the solids' camera with its lights in the world), within two levels
/// at every pixel away from the outline. On the outline the two rasterisers differ by design
/// (the sphere's skirts carry the rim's attributes outward, the solids' fringe pixels copy a
/// drawn neighbour): there at most 2 % of the covered pixels differ by more than two levels.
#[test]
fn the_round_ellipsoid_is_the_sphere_from_every_view_in_every_mode() {
    let light = DirectionalLight {
        direction: Vec3::new(0.6, -1.0, -0.4),
        ..DirectionalLight::default()
    };
    for (elevation, azimuth) in VIEWS {
        for shading in ShadingMode::ALL {
            let at = |object| Scene {
                light,
                vertices: 300,
                background: phong_figures::Background::Transparent,
                ..seen(object, shading, elevation, azimuth)
            };
            let sphere = render(&at(Object::Sphere)).unwrap();
            let round = render(&at(ellipsoid(Vec3::ONE, NormalTransform::NormalMatrix))).unwrap();
            let n = sphere.width() as i64;
            let full = |i: i64, j: i64| {
                i >= 0
                    && j >= 0
                    && i < n
                    && j < n
                    && [&sphere, &round]
                        .iter()
                        .all(|p| p.pixel(i as u32, j as u32).unwrap().alpha() == 255)
            };
            let (mut worst, mut compared, mut covered, mut rim_off) = (0u8, 0, 0, 0);
            for j in 0..n {
                for i in 0..n {
                    if !full(i, j) {
                        continue;
                    }
                    covered += 1;
                    let (a, b) = (
                        rgb(&sphere, i as u32, j as u32),
                        rgb(&round, i as u32, j as u32),
                    );
                    let d = (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap();
                    if (-1..=1).all(|dj| (-1..=1).all(|di| full(i + di, j + dj))) {
                        compared += 1;
                        worst = worst.max(d);
                    } else if d > 2 {
                        rim_off += 1;
                    }
                }
            }
            let all = max_difference(sphere.data(), round.data());
            eprintln!(
                "{elevation}/{azimuth} {shading:?}: inside {worst}, {rim_off} of {covered} covered pixels > 2 on the rim, all pixels {all}"
            );
            assert!(compared > 8_000, "{compared}");
            assert!(
                rim_off * 50 <= covered,
                "{elevation}/{azimuth} {shading:?}: {rim_off} rim pixels off"
            );
            assert!(
                worst <= 2,
                "{elevation}/{azimuth} {shading:?}: {worst} levels from the sphere"
            );
        }
    }
}

/// The lights stay in the world as the camera orbits: the analytic highlight's brightest pixel
/// is where the exact normal is the halfway vector of L and the camera direction d, i.e. the
/// ellipsoid point S·û with û ∝ S·normalize(L + d), projected: it moves round the ellipsoid as
/// the azimuth turns.
#[test]
fn the_highlight_moves_with_the_camera_where_the_exact_normal_bisects_light_and_view() {
    let scale = Vec3::new(2.0, 1.0, 0.5);
    let axes = (scale / 2.0).as_dvec3();
    let light = DirectionalLight {
        direction: Vec3::new(-0.3, 0.5, -1.0),
        ..DirectionalLight::default()
    };
    let material = Material {
        shininess: 200.0,
        ..Material::default()
    };
    let mut spots = Vec::new();
    for azimuth in [0.0f32, 60.0, 120.0, 180.0, 240.0, 300.0] {
        let elevation = 40.0;
        let scene = Scene {
            size: 200,
            light,
            material,
            background: phong_figures::Background::Transparent,
            ..seen(
                ellipsoid(scale, NormalTransform::NormalMatrix),
                ShadingMode::Analytic,
                elevation,
                azimuth,
            )
        };
        let image = render(&scene).unwrap();
        let [right, up, d] = basis(elevation as f64, azimuth as f64);
        let l = -light.direction.as_dvec3().normalize();
        let h = (l + d).normalize();
        let u = (h * axes).normalize();
        let p = u * axes;
        let s = 0.45 * scene.size as f64;
        let want = DVec2::new(
            scene.size as f64 / 2.0 + s * p.dot(right),
            scene.size as f64 / 2.0 - s * p.dot(up),
        );
        // The brightest pixel (sum of channels; the first in row order on ties).
        let (mut best, mut at) = (0u32, (0, 0));
        for j in 0..scene.size {
            for i in 0..scene.size {
                if image.pixel(i, j).unwrap().alpha() < 255 {
                    continue;
                }
                let [r, g, b] = rgb(&image, i, j);
                let sum = r as u32 + g as u32 + b as u32;
                if sum > best {
                    (best, at) = (sum, (i, j));
                }
            }
        }
        let got = DVec2::new(at.0 as f64 + 0.5, at.1 as f64 + 0.5);
        assert!(
            got.distance(want) < 3.0,
            "azimuth {azimuth}: brightest pixel at {got}, the halfway point projects to {want}"
        );
        spots.push(got);
    }
    // And it does move: the six spots are not all within a few pixels.
    let spread = spots
        .iter()
        .map(|a| spots.iter().map(|b| a.distance(*b)).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(spread > 20.0, "{spots:?}");
}

/// The normal-matrix slide from the side: the correct normals converge to the exact reference
/// as the mesh is refined (Gouraud and Phong), while the model matrix's stay wrong at every
/// mesh size, by far more.
#[test]
fn from_the_side_correct_normals_converge_and_naive_ones_stay_wrong() {
    let scale = Vec3::new(2.0, 1.0, 0.5);
    let axes = (scale / 2.0).as_dvec3();
    let (elevation, azimuth) = (15.0f32, 150.0f32);
    let light = DirectionalLight {
        direction: Vec3::new(0.5, 1.0, -0.6),
        ..DirectionalLight::default()
    };
    let scene = |normals, shading, vertices| Scene {
        size: 192,
        vertices,
        light,
        ..seen(ellipsoid(scale, normals), shading, elevation, azimuth)
    };
    let reference = render(&scene(
        NormalTransform::NormalMatrix,
        ShadingMode::Analytic,
        400,
    ))
    .unwrap();
    let inside =
        |i: u32, j: u32| oracle_interior(axes, (elevation as f64, azimuth as f64), 192, i, j, 2);
    for mode in [ShadingMode::Gouraud, ShadingMode::Phong] {
        let errors: Vec<(f64, f64)> = [25, 100, 400, 1600]
            .map(|v| {
                let err = |normals| {
                    let image = render(&scene(normals, mode, v)).unwrap();
                    error_stats(&image, &reference, inside).rmse
                };
                (
                    err(NormalTransform::NormalMatrix),
                    err(NormalTransform::Naive),
                )
            })
            .to_vec();
        eprintln!("{mode:?} (correct, naive) RMSE by vertices 25, 100, 400, 1600: {errors:?}");
        for pair in errors.windows(2) {
            assert!(pair[1].0 < pair[0].0, "{mode:?}: did not fall: {errors:?}");
        }
        // Measured (192 px): correct 13 → 0.6 levels RMSE from 25 to 1600 vertices (Gouraud),
        // naive 51 → 54: the model matrix's error is in the normals, not the mesh.
        let (finest_correct, finest_naive) = errors[3];
        assert!(finest_correct < 1.0, "{mode:?}: {errors:?}");
        assert!(finest_naive > 30.0 * finest_correct, "{mode:?}: {errors:?}");
        for &(correct, naive) in &errors {
            assert!(
                naive > 30.0 && naive > 3.0 * correct,
                "{mode:?}: naive not visibly wrong: {errors:?}"
            );
        }
    }
}

/// The drawn rows and columns of a render: (first, last) of the pixels with any coverage.
fn covered_box(image: &Pixmap) -> Option<(u32, u32, u32, u32)> {
    let w = image.width();
    let mut b: Option<(u32, u32, u32, u32)> = None;
    for (k, p) in image.pixels().iter().enumerate() {
        if p.alpha() > 0 {
            let (i, j) = (k as u32 % w, k as u32 / w);
            b = Some(match b {
                None => (i, i, j, j),
                Some((a, c, e, f)) => (a.min(i), c.max(i), e.min(j), f.max(j)),
            });
        }
    }
    b
}

/// The numerical extremes: a disc 100 times thinner than wide seen edge-on (exactly, from the
/// side of its plane) and nearly edge-on (elevation 10⁻³ degrees), the flattest scale allowed
/// (ratio 10⁻⁴), and the CLI's scale range (10⁻³ and 10³, which fit to the same picture). Every
/// mode draws, inside the expected outline, and the same bytes on repetition.
#[test]
fn thin_flat_and_extreme_ellipsoids_from_the_side_are_drawn_inside_their_outline() {
    let transparent = phong_figures::Background::Transparent;
    // (scale, view, the outline's expected half-width and half-height in world units)
    let cases = [
        // The disc's plane is x–z, the camera at azimuth 90 lies in it: its thickness 0.01
        // shows across (the screen's right is world −y there), its diameter up.
        (Vec3::new(1.0, 0.01, 1.0), (30.0, 90.0), (0.01, 1.0)),
        // Nearly edge-on from the south: width 1, height √(sin²el + 0.01²·cos²el) ≈ 0.01.
        (Vec3::new(1.0, 1.0, 0.01), (1e-3, 180.0), (1.0, 0.01)),
        (
            Vec3::new(1.0, 1.0, 1e-4),
            (20.0, 200.0),
            (1.0, 20f64.to_radians().sin()),
        ),
        (Vec3::new(1000.0, 1000.0, 1000.0), (35.0, 10.0), (1.0, 1.0)),
        (Vec3::new(1e-3, 1e-3, 1e-3), (35.0, 10.0), (1.0, 1.0)),
    ];
    for (scale, (elevation, azimuth), (half_w, half_h)) in cases {
        for shading in ShadingMode::ALL {
            let scene = Scene {
                background: transparent,
                ..seen(
                    ellipsoid(scale, NormalTransform::NormalMatrix),
                    shading,
                    elevation,
                    azimuth,
                )
            };
            let image = render(&scene).unwrap();
            assert_eq!(image.data(), render(&scene).unwrap().data());
            let what = format!("{scale} from {elevation}/{azimuth} {shading:?}");
            let (i0, i1, j0, j1) = covered_box(&image).unwrap_or_else(|| panic!("{what}: empty"));
            let s = 0.45 * scene.size as f64;
            let c = scene.size as f64 / 2.0;
            // Anti-aliasing reaches at most a pixel beyond the outline.
            let (w, h) = (half_w * s + 1.5, half_h * s + 1.5);
            assert!(
                (i0 as f64) >= c - w - 1.0 && (i1 as f64) < c + w + 1.0,
                "{what}: columns {i0}..{i1}, want within {w} of {c}"
            );
            assert!(
                (j0 as f64) >= c - h - 1.0 && (j1 as f64) < c + h + 1.0,
                "{what}: rows {j0}..{j1}, want within {h} of {c}"
            );
            // And it fills its outline: at least most of the expected width or height.
            assert!(
                (i1 - i0) as f64 >= 2.0 * half_w * s - 3.0
                    && (j1 - j0) as f64 >= 2.0 * half_h * s - 3.0,
                "{what}: only {i0}..{i1} × {j0}..{j1}"
            );
        }
    }
    // The CLI's range: 10³ and 10⁻³ are the round ellipsoid, fitted to one picture.
    let at = |scale| {
        render(&seen(
            ellipsoid(scale, NormalTransform::NormalMatrix),
            ShadingMode::Phong,
            35.0,
            10.0,
        ))
        .unwrap()
    };
    let one = at(Vec3::ONE);
    for scale in [Vec3::splat(1e3), Vec3::splat(1e-3)] {
        assert!(max_difference(one.data(), at(scale).data()) <= 1, "{scale}");
    }
}

/// The top-down view is the map's, unchanged: given explicitly or not, the same bytes; any other
/// view draws a different picture; a positioned viewer from the side is refused by name.
#[test]
fn the_cli_draws_the_ellipsoid_from_any_view_and_keeps_the_top_down_one() {
    let dir = tempfile::tempdir().unwrap();
    let png = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        phong_figures()
            .args([
                "render",
                "--object",
                "ellipsoid",
                "--scale",
                "2,1,0.5",
                "--size",
                "96",
            ])
            .args(extra)
            .arg("-o")
            .arg(&out)
            .assert()
            .success();
        std::fs::read(out).unwrap()
    };
    let default = png("d.png", &[]);
    assert_eq!(
        default,
        png("t.png", &["--elevation", "90", "--azimuth", "180"])
    );
    assert_ne!(default, png("s.png", &["--azimuth", "0"]));
    assert_ne!(default, png("e.png", &["--elevation", "30"]));
    crate::support::refused(
        &[
            "--object",
            "ellipsoid",
            "--elevation",
            "30",
            "--viewer",
            "0,0,5",
        ],
        "--viewer",
    );
}

/// `sweep --sweep azimuth=…` orbits the ellipsoid: each frame is `render --azimuth` at that
/// value, and the frames differ.
#[test]
fn the_camera_orbits_the_ellipsoid_as_render_draws_it() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--object",
        "ellipsoid",
        "--scale",
        "2,1,0.5",
        "--size",
        "96",
        "--elevation",
        "30",
    ];
    let each = crate::support::sweep_frames(
        dir.path(),
        &[&args[..], &["--sweep", "azimuth=0,120"]].concat(),
        "orbit.gif",
    );
    let decode = |bytes: &[u8]| Pixmap::decode_png(bytes).unwrap();
    let mut frames = Vec::new();
    for azimuth in ["0", "120"] {
        let frame = decode(&std::fs::read(each.join(format!("azimuth-{azimuth}.png"))).unwrap());
        let out = dir.path().join(format!("r{azimuth}.png"));
        phong_figures()
            .arg("render")
            .args(args)
            .args(["--azimuth", azimuth, "-o"])
            .arg(&out)
            .assert()
            .success();
        // A sweep's frames share the rows of all its frames (one size for the animation), a
        // render is cut to its own shape's: one is a band of rows of the other, byte for byte.
        let render = decode(&std::fs::read(&out).unwrap());
        assert_eq!(frame.width(), render.width());
        let (tall, short) = if frame.height() >= render.height() {
            (&frame, &render)
        } else {
            (&render, &frame)
        };
        let row = 4 * tall.width() as usize;
        let found = (0..=(tall.height() - short.height()) as usize)
            .any(|top| tall.data()[top * row..top * row + short.data().len()] == *short.data());
        assert!(found, "azimuth {azimuth}: not the same picture");
        frames.push(frame);
    }
    assert_ne!(frames[0].data(), frames[1].data());
}

/// The same bytes on one thread and on three, in every mode, from the side.
#[test]
fn the_ellipsoid_from_the_side_is_the_same_on_any_number_of_threads() {
    for shading in ShadingMode::ALL {
        let scene = Scene {
            size: 160,
            ..seen(
                ellipsoid(Vec3::new(2.0, 1.0, 0.5), NormalTransform::NormalMatrix),
                shading,
                25.0,
                150.0,
            )
        };
        let run = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| render(&scene).unwrap().data().to_vec())
        };
        assert_eq!(run(1), run(3), "{shading:?}");
    }
}
