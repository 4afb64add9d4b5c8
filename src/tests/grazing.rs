//! Lights at the edges of the lit hemisphere, the terminator, and degenerate meshes.

use crate::geometry::sphere_mesh;
use crate::normals::{face_normals, vertex_normals};
use crate::triangulate::Mesh;
use crate::{Scene, ShadingMode, render};
use glam::Vec3;

use super::reference::{expected_pixel, pixel_xy};

fn red(pixmap: &crate::tiny_skia::Pixmap, i: u32, j: u32) -> u8 {
    pixmap.pixel(i, j).unwrap().red()
}

/// A white sphere, strong specular at shininess 0 (the factor is 1 wherever N·L > 0, the
/// harshest test of "no highlight where unlit"), lit from `direction`.
fn leak_test(shading: ShadingMode, direction: Vec3) -> Scene {
    let mut s = Scene {
        size: 96,
        shading,
        vertices: 200,
        ..Scene::default()
    };
    s.light.direction = direction;
    s.material.colour = Vec3::ONE;
    s.material.specular = 1.0;
    s.material.shininess = 0.0;
    s
}

#[test]
fn a_light_from_behind_leaves_only_ambient() {
    // Every visible normal (exact, face, averaged or interpolated) has N·L ≤ 0: no diffuse, no
    // specular, in every mode; the rim, where N·L = 0 exactly, is unlit too.
    let ambient = (0.1f32 * 255.0).round() as u8;
    for shading in ShadingMode::ALL {
        let image = render(&leak_test(shading, Vec3::Z)).unwrap();
        for j in 0..96 {
            for i in 0..96 {
                if pixel_xy(96, i, j).length() < 0.69 {
                    assert_eq!(red(&image, i, j), ambient, "{shading:?} ({i}, {j})");
                }
            }
        }
    }
}

#[test]
fn no_specular_where_the_exact_normal_faces_away() {
    // Analytic mode: wherever the exact normal has N·L ≤ 0, only ambient. Lights tangent to the
    // view (the terminator a diameter), grazing from behind, and along the view direction.
    let ambient = (0.1f32 * 255.0).round() as u8;
    for direction in [
        Vec3::new(-1.0, 0.0, 0.0),
        Vec3::new(-1.0, 0.5, 0.3),
        -Vec3::Z,
        Vec3::new(0.0, -1.0, 1e-7),
    ] {
        let s = leak_test(ShadingMode::Analytic, direction);
        let image = render(&s).unwrap();
        let to_light = -direction.as_dvec3().normalize();
        for j in 0..96 {
            for i in 0..96 {
                let xy = pixel_xy(96, i, j);
                if xy.length() > 0.95 {
                    continue;
                }
                let n = xy.extend((1.0 - xy.length_squared()).sqrt());
                if n.dot(to_light) <= 0.0 {
                    assert_eq!(red(&image, i, j), ambient, "{direction}: ({i}, {j})");
                } else {
                    let want = expected_pixel(&s, i, j).unwrap()[0];
                    assert!(
                        red(&image, i, j).abs_diff(want) <= 1,
                        "{direction}: ({i}, {j})"
                    );
                }
            }
        }
    }
}

#[test]
fn a_light_parallel_to_a_vertex_normal_is_finite_everywhere() {
    // The light exactly along a mesh vertex's averaged normal (N·L = 1 there, R = N).
    let mesh = sphere_mesh(200).unwrap();
    let normals = vertex_normals(&mesh, &face_normals(&mesh));
    for &n in normals.iter().step_by(37) {
        for shading in [ShadingMode::Gouraud, ShadingMode::Phong] {
            let s = leak_test(shading, -n);
            let image = render(&s).unwrap();
            // A NaN would encode as 0, below the ambient floor of 26.
            let darkest = (0..96 * 96)
                .filter(|k| pixel_xy(96, k % 96, k / 96).length() < 0.69)
                .map(|k| red(&image, k % 96, k / 96))
                .min()
                .unwrap();
            assert!(darkest >= 25, "{shading:?} light along {n}: {darkest}");
        }
    }
}

#[test]
fn the_terminator_has_no_banding_beyond_8_bit() {
    // Diffuse only, light from the right: on the centre row N·L = x, a linear ramp, so adjacent
    // pixels differ by the ideal step (255·Δx ≈ 2.2 levels at 256 px) ± the rounding, and the
    // ramp reaches the ambient floor without a jump.
    for shading in [
        ShadingMode::Analytic,
        ShadingMode::Phong,
        ShadingMode::Gouraud,
    ] {
        let mut s = Scene {
            size: 256,
            shading,
            vertices: 1600,
            ..Scene::default()
        };
        s.light.direction = Vec3::new(-1.0, 0.0, 0.0);
        s.material.colour = Vec3::ONE;
        s.material.specular = 0.0;
        let image = render(&s).unwrap();
        let step: f32 = 255.0 / (0.45 * 256.0);
        let row = 128;
        let values: Vec<f32> = (0..256)
            .filter(|&i| pixel_xy(256, i, row).length() < 0.9)
            .map(|i| red(&image, i, row) as f32)
            .collect();
        for pair in values.windows(2) {
            let d = pair[1] - pair[0];
            assert!(
                d >= 0.0 && d <= step.ceil() + 1.0,
                "{shading:?}: jump {d} in {values:?}"
            );
        }
    }
}

#[test]
fn the_coarsest_mesh_renders_its_four_triangles() {
    // Five vertices, four triangles: the outline is the inscribed square (area 2r²) and flat
    // shading shows four colours.
    let mesh = sphere_mesh(5).unwrap();
    mesh.sanity_check().unwrap();
    for shading in [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong] {
        let mut s = Scene {
            size: 128,
            shading,
            vertices: 5,
            background: crate::Background::Colour(Vec3::ZERO),
            ..Scene::default()
        };
        s.light.direction = Vec3::new(0.3, -1.0, -0.6); // lights each face differently
        let image = render(&s).unwrap();
        let coverage: f32 = image
            .pixels()
            .iter()
            .map(|p| p.alpha() as f32 / 255.0 * (p.red() > 0 || p.green() > 0) as u8 as f32)
            .sum();
        let r = 0.45 * 128.0;
        let square = 2.0 * r * r;
        assert!(
            (coverage / square - 1.0).abs() < 0.02,
            "{shading:?}: {coverage} vs {square}"
        );
        if shading == ShadingMode::Flat {
            // Well inside the square, exactly one colour per face.
            let interior: std::collections::HashSet<[u8; 3]> = (40..88)
                .flat_map(|j| (40..88).map(move |i| (i, j)))
                .map(|(i, j)| {
                    let p = image.pixel(i, j).unwrap();
                    [p.red(), p.green(), p.blue()]
                })
                .collect();
            assert_eq!(interior.len(), 4, "{interior:?}");
        }
    }
}

#[test]
fn silhouette_slivers_leave_no_hole() {
    // 20 000 vertices at 128 px: the rings near the silhouette are squashed into sub-pixel
    // slivers in the image. Ambient only: every pixel 2 px inside the outline is the ambient
    // colour (a hole would show the background).
    for shading in ShadingMode::ALL {
        let mut s = Scene {
            size: 128,
            shading,
            vertices: 20_000,
            ..Scene::default()
        };
        s.material.diffuse = 0.0;
        s.material.specular = 0.0;
        let image = render(&s).unwrap();
        let want = (0.1f32 * 255.0).round() as u8;
        for j in 0..128 {
            for i in 0..128 {
                if pixel_xy(128, i, j).length() < 1.0 - 2.0 / (0.45 * 128.0) {
                    assert_eq!(red(&image, i, j), want, "{shading:?} ({i}, {j})");
                }
            }
        }
    }
}

#[test]
fn vertex_normals_that_cancel_fall_back_to_a_unit_normal() {
    // A folded fan: two faces meeting at vertex 0 with opposite normals and equal angles, so the
    // angle-weighted and the plain sums are both zero; and a nearly cancelling pair.
    for tilt in [0.0f32, 1e-6, 1e-3] {
        let mesh = Mesh {
            positions: vec![
                Vec3::ZERO,
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
                Vec3::new(-1.0, 0.0, tilt),
                Vec3::new(0.0, -1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2], [0, 4, 3]],
            silhouette: vec![],
        };
        let faces = face_normals(&mesh);
        assert!((faces[0] + faces[1]).length() < 1e-2);
        let normals = vertex_normals(&mesh, &faces);
        for n in &normals {
            assert!(
                n.is_finite() && (n.length() - 1.0).abs() < 1e-5,
                "tilt {tilt}: {n}"
            );
        }
        // Shaded, the fallback normal gives finite colours.
        let shader = crate::shading::Shader::new(&Scene::default());
        assert!(shader.shade(Vec3::ZERO, normals[0]).is_finite());
    }
}
