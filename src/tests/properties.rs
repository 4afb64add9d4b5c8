//! Property tests over random lights, strengths, shininess in [0, 10⁷] and mesh sizes. Case
//! counts are kept small so the suite stays fast.

use crate::geometry::sphere;
use crate::normals::{face_normals, vertex_normals};
use crate::pipeline::draw_mesh;
use crate::shading::Shader;
use crate::shading::phong::Lighting;
use crate::triangulate::triangulate;
use crate::{Scene, ShadingMode, render};
use glam::{DVec2, Quat, Vec3};
use proptest::prelude::*;

use super::reference::pixel_xy;

fn unit_vector() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("non-zero", |(x, y, z)| x * x + y * y + z * z > 1e-3)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

/// 0, or log-uniform in [10⁻², 10⁷].
fn shininess() -> impl Strategy<Value = f32> {
    prop_oneof![Just(0.0f32), (-2.0f32..7.0).prop_map(|e| 10f32.powf(e))]
}

fn colour() -> impl Strategy<Value = Vec3> {
    (0.0f32..3.0, 0.0f32..3.0, 0.0f32..3.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

prop_compose! {
    fn lighting()(to_light in unit_vector(), light_colour in colour(), object_colour in colour(),
                  ambient in 0.0f32..2.0, diffuse in 0.0f32..2.0, specular in 0.0f32..2.0,
                  shininess in shininess()) -> Lighting {
        Lighting { to_light, light_colour, object_colour, ambient_strength: ambient,
                   diffuse_strength: diffuse, specular_strength: specular, shininess }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn terms_are_finite_non_negative_and_bounded(l in lighting(), n in unit_vector(), v in unit_vector()) {
        let t = l.terms(n, v);
        for term in [t.ambient, t.diffuse, t.specular] {
            prop_assert!(term.is_finite() && term.min_element() >= 0.0, "{t:?}");
        }
        // Each factor is at most 1: diffuse ≤ strength·colour, specular ≤ strength·colour.
        prop_assert!(t.diffuse.cmple(l.light_colour * l.diffuse_strength * 1.000_01 + 1e-6).all());
        prop_assert!(t.specular.cmple(l.light_colour * l.specular_strength * 1.000_01 + 1e-6).all());
        if n.dot(l.to_light) <= 0.0 {
            prop_assert_eq!(t.specular, Vec3::ZERO);
            prop_assert_eq!(t.diffuse, Vec3::ZERO);
        }
        prop_assert!(l.frag_colour(n, v).is_finite());
    }

    #[test]
    fn lighting_is_invariant_under_rotating_light_viewer_and_normal_together(
        l in lighting(), n in unit_vector(), v in unit_vector(), axis in unit_vector(), angle in -3.2f32..3.2,
    ) {
        let q = Quat::from_axis_angle(axis, angle);
        let rotated = Lighting { to_light: (q * l.to_light).normalize(), ..l };
        let (a, b) = (l.terms(n, v), rotated.terms((q * n).normalize(), (q * v).normalize()));
        // Rounding of the rotation moves V·R by ~10⁻⁷, which the lobe amplifies by n at most.
        let slack = 1e-4 * (1.0 + l.shininess * 1e-7).max(l.shininess.sqrt() * 1e-3);
        let scale = l.light_colour.max_element() * (l.diffuse_strength + l.specular_strength) + 1e-6;
        prop_assert!((a.diffuse - b.diffuse).abs().max_element() <= 1e-5 * scale);
        prop_assert!((a.specular - b.specular).abs().max_element() <= slack.max(1e-5) * scale,
            "{:?} vs {:?}", a.specular, b.specular);
    }
}

fn scene_strategy() -> impl Strategy<Value = Scene> {
    (
        1u32..48,
        5u32..400,
        prop::sample::select(ShadingMode::ALL.to_vec()),
        unit_vector(),
        lighting(),
        any::<bool>(),
    )
        .prop_map(|(size, vertices, shading, direction, l, linear)| {
            let mut s = Scene {
                size,
                vertices,
                shading,
                linear,
                ..Scene::default()
            };
            s.light.direction = direction;
            s.light.colour = l.light_colour;
            s.material.colour = l.object_colour;
            s.material.ambient = l.ambient_strength;
            s.material.diffuse = l.diffuse_strength;
            s.material.specular = l.specular_strength;
            s.material.shininess = l.shininess;
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn renders_never_fall_below_the_ambient_floor(s in scene_strategy()) {
        // NaN would encode as 0: every fully covered pixel is at least the ambient-only value.
        let image = render(&s).unwrap();
        let shader = Shader::new(&s); // in linear mode its colours are decoded
        let l = shader.lighting;
        let floor = shader.encode(l.object_colour * l.light_colour * l.ambient_strength);
        for j in 0..s.size {
            for i in 0..s.size {
                let p = image.pixel(i, j).unwrap();
                prop_assert_eq!(p.alpha(), 255);
                if pixel_xy(s.size, i, j).length() < 0.69 && s.size >= 8 {
                    for (got, min) in [p.red(), p.green(), p.blue()].into_iter().zip(floor) {
                        prop_assert!(got as u16 + 1 >= min as u16, "({i}, {j}): {got} < {min}");
                    }
                }
            }
        }
    }

    #[test]
    fn analytic_renders_rotate_with_the_light_and_viewer(s in scene_strategy(), eye in unit_vector(), far in 1.5f32..20.0) {
        // Turning light and viewer 90° about the view axis turns the image 90°: pixel (i, j)
        // moves to (j, N − 1 − i), exact on the pixel grid, so the interiors must be identical.
        let mut s = Scene { shading: ShadingMode::Analytic, size: s.size.max(8), ..s };
        s.viewer = Some(eye * far);
        let turn = |v: Vec3| Vec3::new(-v.y, v.x, v.z);
        let turned = Scene { light: crate::DirectionalLight { direction: turn(s.light.direction), ..s.light }, viewer: s.viewer.map(turn), ..s.clone() };
        let (a, b) = (render(&s).unwrap(), render(&turned).unwrap());
        let n = s.size;
        // Inside, by more than a pixel's half-diagonal, so the outline's anti-aliasing (tiny-skia
        // coverage, not exactly symmetric) is left out.
        let inside = 1.0 - 0.75 / (0.45 * n as f64);
        for j in 0..n {
            for i in 0..n {
                if pixel_xy(n, i, j).length() < inside {
                    prop_assert_eq!(a.pixel(i, j), b.pixel(j, n - 1 - i), "({}, {})", i, j);
                }
            }
        }
    }

    #[test]
    fn gouraud_and_phong_equal_flat_on_a_flat_face(
        s in scene_strategy(), slope in (-0.8f32..0.8, -0.8f32..0.8), vertices in 5u32..200,
    ) {
        // A planar mesh (a flat lift of the hemisphere samples) has one normal everywhere, so
        // every mode must give the flat colour, up to one level of f32 rounding.
        let points: Vec<DVec2> = sphere::hemisphere_samples(vertices).iter().map(|p| *p * (0.9 / std::f64::consts::FRAC_PI_2)).collect();
        let (a, b) = slope;
        let mesh = triangulate(&points, |p| {
            let p = p.as_vec2();
            Vec3::new(p.x, p.y, 0.3 + a * p.x + b * p.y)
        }).unwrap();
        let faces = face_normals(&mesh);
        let averaged = vertex_normals(&mesh, &faces);
        let s = Scene { size: s.size.max(16), ..s };
        let shader = Shader::new(&s);
        let draw = |shading| {
            let mut pixmap = crate::tiny_skia::Pixmap::new(s.size, s.size).unwrap();
            draw_mesh(&mut pixmap, &Scene { shading, ..s.clone() }, &shader, &mesh, &faces, &averaged);
            pixmap
        };
        let flat = draw(ShadingMode::Flat);
        for mode in [ShadingMode::Gouraud, ShadingMode::Phong] {
            let smooth = draw(mode);
            for (p, q) in flat.pixels().iter().zip(smooth.pixels()) {
                if p.alpha() == 255 && q.alpha() == 255 {
                    for (x, y) in [(p.red(), q.red()), (p.green(), q.green()), (p.blue(), q.blue())] {
                        prop_assert!(x.abs_diff(y) <= 1, "{mode:?}: {p:?} vs {q:?}");
                    }
                }
            }
        }
    }
}
