//! The specular highlight at the shininess extremes: 0, fractional, 10³, 10⁵, 10⁷, measured in
//! rendered pixels against the f64 reference.

use glam::Vec3;
use phong_figures::{Background, DirectionalLight, Material, Scene, ShadingMode, render};

use crate::reference::{expected_pixel, worst_difference};

/// Specular only, white, light travelling along the view direction: the pixel value is
/// 255·max(V·R, 0)^n with V·R = cos 2θ = 1 − 2ρ² at distance ρ from the disc's centre.
pub fn highlight_scene(shading: ShadingMode, size: u32, shininess: f32) -> Scene {
    Scene {
        size,
        shading,
        light: DirectionalLight {
            direction: -Vec3::Z,
            colour: Vec3::ONE,
        },
        material: Material {
            colour: Vec3::ONE,
            ambient: 0.0,
            diffuse: 0.0,
            specular: 1.0,
            shininess,
        },
        background: Background::Colour(Vec3::ZERO),
        ..Scene::default()
    }
}

/// ρ½ in pixels: where the factor is 1/2, cos 2θ = 2^(−1/n), ρ = sin θ.
fn predicted_half_radius(size: u32, shininess: f64) -> f64 {
    0.45 * size as f64 * (0.5 * 2f64.powf(-1.0 / shininess).acos()).sin()
}

/// Where the centre row's red channel falls through 127.5, in pixels from the centre (odd
/// sizes only, so a pixel sits on the centre), linearly interpolated between pixel centres.
fn measured_half_radius(pixmap: &phong_figures::tiny_skia::Pixmap) -> f64 {
    let size = pixmap.width();
    let centre = size / 2;
    let value = |i: u32| pixmap.pixel(i, centre).unwrap().red() as f64;
    for d in 1..=centre {
        let (inner, outer) = (value(centre + d - 1), value(centre + d));
        if outer < 127.5 {
            return (d - 1) as f64 + (inner - 127.5) / (inner - outer);
        }
    }
    panic!("no half-value crossing on the centre row");
}

#[test]
fn analytic_highlight_matches_the_reference_pixel_for_pixel() {
    // Peak and radius at once: every interior pixel within 1 level of the f64 prediction.
    for shininess in [0.0, 0.25, 0.5, 1.0, 32.0, 1e3, 1e5, 1e7] {
        let scene = highlight_scene(ShadingMode::Analytic, 255, shininess);
        let pixmap = render(&scene).unwrap();
        let worst = worst_difference(&scene, &pixmap, 0.95);
        assert!(worst <= 1, "shininess {shininess}: off by {worst} levels");
        // The odd size puts a pixel centre on the peak: it is full white at every shininess.
        assert_eq!(
            pixmap.pixel(127, 127).unwrap().red(),
            255,
            "shininess {shininess}"
        );
    }
}

#[test]
fn half_radius_at_shininess_1e3_matches_the_prediction() {
    // ρ½ ≈ 4.280 px at 511 px. Measured: analytic 4.288 px, phong 4.207 px (its normals tilt a
    // little more than the sphere's, see below).
    let predicted = predicted_half_radius(511, 1e3);
    assert!((predicted - 4.28).abs() < 0.01);
    for (shading, tolerance) in [(ShadingMode::Analytic, 0.05), (ShadingMode::Phong, 0.15)] {
        let pixmap = render(&highlight_scene(shading, 511, 1e3)).unwrap();
        let measured = measured_half_radius(&pixmap);
        assert!(
            (measured - predicted).abs() < tolerance,
            "{shading:?}: ρ½ {measured:.3} px, predicted {predicted:.3} px"
        );
    }
}

#[test]
fn phong_mode_keeps_the_peak_up_to_shininess_1e7_and_the_falloff_where_it_spans_pixels() {
    // A naive f32 powf would lose or quantise these. The centre pixel sits on the mesh's centre
    // vertex, whose averaged normal is the view axis, so the peak must be full white at every
    // shininess. Where the lobe spans pixels (10³, 10⁴ at 255 px; 10⁵ at 1023 px) the pixels
    // next to the peak must follow the f64 reference. Phong's interpolated normals tilt about 2 %
    // more than the sphere's near the centre (a mesh error, not a rounding one), measured up to
    // 4 levels darker; 10⁶ and 10⁷ are sub-pixel at any allowed image size, so their lobe shape
    // is checked at the function level (`shading::phong` tests).
    for (size, shininess) in [(255, 1e3), (255, 1e4), (1023, 1e5), (255, 1e6), (255, 1e7)] {
        let scene = highlight_scene(ShadingMode::Phong, size, shininess);
        let pixmap = render(&scene).unwrap();
        let value = |i: u32, j: u32| pixmap.pixel(i, j).unwrap().red();
        let c = size / 2;
        assert_eq!(value(c, c), 255, "shininess {shininess}: peak");
        for (i, j) in [(c + 1, c), (c + 2, c), (c, c + 3), (c + 4, c + 4)] {
            let want = expected_pixel(&scene, i, j).unwrap()[0];
            let got = value(i, j);
            assert!(
                got.abs_diff(want) <= 5,
                "shininess {shininess}: pixel ({i}, {j}) is {got}, expected {want}"
            );
        }
    }
}

#[test]
fn shininess_zero_is_a_uniform_specular_wherever_lit() {
    // max(V·R, 0)^0 = 1 by IEEE pow(x, 0) = 1, even where V·R ≤ 0: the lit side is uniformly
    // brightened and no edge appears where V·R crosses 0. The terminator (N·L = 0) is the only
    // edge: the lecture's "no highlight where unlit".
    for shading in ShadingMode::ALL {
        let mut scene = highlight_scene(shading, 129, 0.0);
        scene.light.direction = Vec3::new(-1.0, 0.0, 0.0); // lights the x > 0 half
        let pixmap = render(&scene).unwrap();
        let camera = scene.camera();
        for j in 0..scene.size {
            for i in 0..scene.size {
                let xy = camera.pixel_centre(i, j);
                if xy.length() > 0.9 || xy.x.abs() < 0.15 {
                    continue; // the outline, and the terminator's band of mesh triangles
                }
                let want = if xy.x > 0.0 { 255 } else { 0 };
                let got = pixmap.pixel(i, j).unwrap().red();
                assert_eq!(got, want, "{shading:?} ({i}, {j})");
            }
        }
    }
}
