//! Raster quality: no seams, an anti-aliased outline, the framing contract.

use glam::Vec3;
use phong_figures::{Background, Scene, ShadingMode, render};

fn ambient_only(shading: ShadingMode, vertices: u32) -> Scene {
    let mut scene = Scene {
        shading,
        vertices,
        ..Scene::default()
    };
    scene.material.diffuse = 0.0;
    scene.material.specular = 0.0;
    scene
}

#[test]
fn ambient_only_renders_are_one_colour_inside_the_disc() {
    // Any crack, hole or double-blended edge between triangles would show as a pixel of another
    // colour.
    for shading in ShadingMode::ALL {
        for vertices in [5, 100, 2000] {
            let scene = ambient_only(shading, vertices);
            let pixmap = render(&scene).unwrap();
            let camera = scene.camera();
            let expected = (0.1f32 * Vec3::new(1.0, 0.5, 0.31) * 255.0).round();
            let mut inside = 0;
            for j in 0..camera.size {
                for i in 0..camera.size {
                    // Well inside the polygon of even the coarsest mesh (inradius cos 45°).
                    if camera.pixel_centre(i, j).length() > 0.69 {
                        continue;
                    }
                    inside += 1;
                    let p = pixmap.pixel(i, j).unwrap();
                    let got = [p.red(), p.green(), p.blue(), p.alpha()];
                    let want = [expected.x as u8, expected.y as u8, expected.z as u8, 255];
                    assert_eq!(got, want, "{shading:?} {vertices}: pixel ({i}, {j})");
                }
            }
            assert!(inside > 70_000);
        }
    }
}

#[test]
fn silhouette_is_anti_aliased_and_background_is_untouched() {
    for shading in ShadingMode::ALL {
        let scene = Scene {
            shading,
            background: Background::Transparent,
            ..Scene::default()
        };
        let pixmap = render(&scene).unwrap();
        let alphas: Vec<u8> = pixmap.pixels().iter().map(|p| p.alpha()).collect();
        let partial = alphas.iter().filter(|&&a| a > 0 && a < 255).count();
        // The outline is about 2π·230 ≈ 1450 px long; most of its pixels are partly covered.
        assert!(
            partial > 800,
            "{shading:?}: only {partial} edge pixels are partly covered"
        );
        let camera = scene.camera();
        // Outside the circle (beyond one pixel) nothing is drawn.
        for (index, a) in alphas.iter().enumerate() {
            let (i, j) = (index as u32 % camera.size, index as u32 / camera.size);
            if camera.pixel_centre(i, j).length() > 1.0 + 1.5 / camera.scale() {
                assert_eq!(
                    *a, 0,
                    "{shading:?}: pixel ({i}, {j}) outside the sphere is drawn"
                );
            }
        }
    }
}

#[test]
fn brightest_pixel_is_where_the_analytic_highlight_is() {
    // With V = +z and L = −(1, −1, −1)/√3, the mirror normal is H = normalize(L + V); the
    // highlight is where the sphere's normal equals it.
    let scene = Scene {
        shading: ShadingMode::Analytic,
        background: Background::Transparent,
        ..Scene::default()
    };
    let pixmap = render(&scene).unwrap();
    let (best, _) = pixmap
        .pixels()
        .iter()
        .enumerate()
        .filter(|(_, p)| p.alpha() == 255)
        .max_by_key(|(_, p)| p.red() as u32 + p.green() as u32 + p.blue() as u32)
        .unwrap();
    let camera = scene.camera();
    let (i, j) = (best as u32 % camera.size, best as u32 / camera.size);
    let h = (Vec3::new(-1.0, 1.0, 1.0).normalize() + Vec3::Z).normalize();
    let expected = camera.project(h);
    let got = glam::Vec2::new(i as f32 + 0.5, j as f32 + 0.5);
    assert!(
        (got - expected).length() < 6.0,
        "highlight at {got}, expected {expected}"
    );
}

#[test]
fn renders_are_deterministic() {
    for shading in ShadingMode::ALL {
        let scene = Scene {
            shading,
            size: 200,
            ..Scene::default()
        };
        assert_eq!(
            render(&scene).unwrap().data(),
            render(&scene).unwrap().data()
        );
    }
}
