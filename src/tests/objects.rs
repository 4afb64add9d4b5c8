//! The ellipsoid (normal matrix against the naive model matrix) and the terrain (hillshade)
//! through the renderer.

use crate::geometry::terrain::{Terrain, TerrainPreset};
use crate::measure::error_stats;
use crate::object::{Object, fitted, world_mesh};
use crate::sun::{sun_directional, to_sun};
use crate::transform::{NormalTransform, ellipsoid_normal};
use crate::{Background, DirectionalLight, Material, Scene, ShadingMode, render};
use glam::{DVec2, DVec3, Vec3};

const SCALE: Vec3 = Vec3::new(2.0, 1.0, 0.5);

fn ellipsoid(normals: NormalTransform, shading: ShadingMode) -> Scene {
    Scene {
        size: 160,
        vertices: 1600,
        shading,
        object: Object::Ellipsoid {
            scale: SCALE,
            normals,
        },
        ..Scene::default()
    }
}

#[test]
fn correct_vertex_normals_are_the_exact_ellipsoid_normal_and_naive_ones_are_not() {
    let scene = ellipsoid(NormalTransform::NormalMatrix, ShadingMode::Phong);
    let model = crate::geometry::sphere_mesh(scene.vertices).unwrap();
    let worst = |method| {
        let scene = ellipsoid(method, ShadingMode::Phong);
        let (mesh, _, vertex) = world_mesh(&scene, model.clone(), false);
        // Away from the rim, where averaging sees triangles on one side only.
        mesh.positions
            .iter()
            .zip(&vertex)
            .zip(&model.positions)
            .filter(|(_, on_sphere)| on_sphere.z > 0.3)
            .map(|((&p, n), _)| {
                n.angle_between(ellipsoid_normal(p, fitted(SCALE)))
                    .to_degrees()
            })
            .fold(0.0f32, f32::max)
    };
    let (correct, naive) = (
        worst(NormalTransform::NormalMatrix),
        worst(NormalTransform::Naive),
    );
    // Averaged normals of a 1600-vertex mesh: measured 0.16° worst; the model matrix: 62°.
    eprintln!("worst vertex-normal angle: correct {correct}°, naive {naive}°");
    assert!(correct < 1.0, "correct: worst {correct}°");
    assert!(naive > 30.0, "naive: worst {naive}°");
}

#[test]
fn naive_normals_are_measurably_wrong_in_the_rendered_pixels() {
    let reference = render(&ellipsoid(
        NormalTransform::NormalMatrix,
        ShadingMode::Analytic,
    ))
    .unwrap();
    let inside = |i: u32, j: u32| {
        let s = 0.45 * 160.0;
        let (x, y) = ((i as f32 + 0.5 - 80.0) / s, (80.0 - j as f32 - 0.5) / s);
        let a = fitted(SCALE);
        (x / a.x).powi(2) + (y / a.y).powi(2) < 0.8
    };
    let error = |method| {
        let image = render(&ellipsoid(method, ShadingMode::Phong)).unwrap();
        error_stats(&image, &reference, inside).rmse
    };
    let (correct, naive) = (
        error(NormalTransform::NormalMatrix),
        error(NormalTransform::Naive),
    );
    assert!(correct < 1.5, "correct: RMS {correct} levels");
    assert!(
        naive > 10.0 * correct && naive > 15.0,
        "naive: RMS {naive} levels"
    );
}

#[test]
fn the_analytic_ellipsoid_is_lit_with_its_exact_normal() {
    let scene = Scene {
        material: Material {
            specular: 0.0,
            ..Material::default()
        },
        background: Background::Colour(Vec3::ZERO),
        ..ellipsoid(NormalTransform::Naive, ShadingMode::Analytic)
    };
    let image = render(&scene).unwrap();
    let (a, b, c) = (1.0f64, 0.5, 0.25); // (2, 1, 0.5) fitted by max(sx, sy) = 2
    let l = -DVec3::new(1.0, -1.0, -1.0).normalize();
    for (i, j) in [(80u32, 80u32), (40, 70), (120, 90), (60, 60)] {
        let s = 0.45 * 160.0;
        let (x, y) = ((i as f64 + 0.5 - 80.0) / s, (80.0 - j as f64 - 0.5) / s);
        let z = c * (1.0 - x * x / (a * a) - y * y / (b * b)).sqrt();
        let n = DVec3::new(x / (a * a), y / (b * b), z / (c * c)).normalize();
        let want = 255.0 * (0.31 * (0.1 + n.dot(l).max(0.0)));
        let got = image.pixel(i, j).unwrap().blue() as f64;
        assert!((got - want).abs() <= 1.0, "({i}, {j}): {got} vs {want}");
    }
}

/// The standard hillshade from h's gradient by central differences (independent of the library's
/// analytic gradient): cos of the angle between the normal (−h_x, −h_y, 1) and the sun.
fn hillshade(terrain: &Terrain, p: DVec2, azimuth: f64, altitude: f64) -> f64 {
    let e = 1e-5;
    let hx = (terrain.height(p + DVec2::X * e) - terrain.height(p - DVec2::X * e)) / (2.0 * e);
    let hy = (terrain.height(p + DVec2::Y * e) - terrain.height(p - DVec2::Y * e)) / (2.0 * e);
    let (az, alt) = (azimuth.to_radians(), altitude.to_radians());
    let sun = DVec3::new(az.sin() * alt.cos(), az.cos() * alt.cos(), alt.sin());
    DVec3::new(-hx, -hy, 1.0).normalize().dot(sun).max(0.0)
}

#[test]
fn top_down_diffuse_terrain_is_the_hillshade() {
    for (preset, azimuth, altitude) in [
        (TerrainPreset::Hills, 315.0, 45.0),
        (TerrainPreset::Crater, 90.0, 30.0),
        (TerrainPreset::Waves, 200.0, 60.0),
    ] {
        let scene = |shading, vertices| Scene {
            size: 128,
            vertices,
            shading,
            object: Object::Terrain { preset, seed: 3 },
            light: DirectionalLight {
                direction: -to_sun(azimuth as f32, altitude as f32),
                colour: Vec3::ONE,
            },
            material: Material {
                colour: Vec3::ONE,
                ambient: 0.0,
                diffuse: 1.0,
                specular: 0.0,
                shininess: 32.0,
            },
            ..Scene::default()
        };
        let analytic = render(&scene(ShadingMode::Analytic, 400)).unwrap();
        let phong = render(&scene(ShadingMode::Phong, 20_000)).unwrap();
        let terrain = Terrain::new(preset, 3);
        let (mut worst_analytic, mut worst_phong, mut sum_phong, mut count) =
            (0.0f64, 0.0f64, 0.0, 0);
        for j in (10..118).step_by(7) {
            for i in (10..118).step_by(7) {
                let s = 0.45 * 128.0;
                let p = DVec2::new((i as f64 + 0.5 - 64.0) / s, (64.0 - j as f64 - 0.5) / s);
                let want = 255.0 * hillshade(&terrain, p, azimuth, altitude);
                let got = |img: &crate::tiny_skia::Pixmap| img.pixel(i, j).unwrap().red() as f64;
                worst_analytic = worst_analytic.max((got(&analytic) - want).abs());
                worst_phong = worst_phong.max((got(&phong) - want).abs());
                sum_phong += (got(&phong) - want).abs();
                count += 1;
            }
        }
        assert!(
            worst_analytic <= 1.0,
            "{preset}: analytic off by {worst_analytic}"
        );
        // Phong shading of a 20 000-vertex mesh: close on average, worst on the crater's rim.
        let mean_phong = sum_phong / count as f64;
        eprintln!("{preset}: phong mean {mean_phong:.2}, worst {worst_phong}");
        assert!(
            mean_phong <= 1.5,
            "{preset}: phong off by {mean_phong} on average"
        );
        assert!(worst_phong <= 15.0, "{preset}: phong off by {worst_phong}");
    }
}

/// The claim, through the real renderer: at equal vertex count an adaptive mesh is at
/// least as close to the analytic render as the uniform one, and clearly closer wherever the
/// sampler moves vertices (terrain in both modes, the sphere in Gouraud mode). On the sphere in
/// Phong mode the sampler keeps the ring mesh (its own prediction: the averaged normals of any
/// irregular mesh tried lose more than the placement gains), so that render is the uniform one.
#[test]
fn adaptive_meshes_are_closer_to_analytic_than_uniform_at_equal_vertex_count() {
    use crate::MeshKind;
    use crate::measure::in_interior;
    let sun = sun_directional(315.0, 45.0);
    let hills = Object::Terrain {
        preset: TerrainPreset::Hills,
        seed: 1,
    };
    let crater = Object::Terrain {
        preset: TerrainPreset::Crater,
        seed: 1,
    };
    for (name, object) in [
        ("sphere", Object::Sphere),
        ("hills", hills),
        ("crater", crater),
    ] {
        for shading in [ShadingMode::Gouraud, ShadingMode::Phong] {
            let mut scene = Scene {
                size: 192,
                vertices: 400,
                shading,
                object,
                ..Scene::default()
            };
            if name != "sphere" {
                scene.light = sun;
            }
            let camera = scene.camera();
            let reference = render(&Scene {
                shading: ShadingMode::Analytic,
                ..scene.clone()
            })
            .unwrap();
            let error = |mesh| {
                let image = render(&Scene {
                    mesh,
                    ..scene.clone()
                })
                .unwrap();
                error_stats(&image, &reference, |i, j| in_interior(camera, i, j)).rmse
            };
            let (uniform, adaptive) = (error(MeshKind::Uniform), error(MeshKind::Adaptive));
            eprintln!(
                "{name} {}: uniform {uniform:.3} adaptive {adaptive:.3}",
                shading.name()
            );
            if name == "sphere" && shading == ShadingMode::Phong {
                assert_eq!(adaptive, uniform, "{name} phong: the ring mesh is kept");
            } else {
                assert!(
                    adaptive < 0.9 * uniform,
                    "{name} {}: adaptive {adaptive} vs uniform {uniform}",
                    shading.name()
                );
            }
        }
    }
}
