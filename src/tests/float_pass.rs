//! The analytic float pass ([`crate::frame_float_colours`] with `--shading analytic`): the analytic
//! render's own per-pixel program, written as floats instead of rounded. Rounded by the shader's
//! encode it must give the render's bytes, pixel for pixel, in every raster: the top-down map
//! (the sphere, whose render takes the SIMD rows, under one light and under two; the terrain;
//! the ellipsoid), the oblique terrain (the dense depth mesh) and the solids' camera (the cube,
//! the ellipsoid from a camera).

use glam::Vec3;

use crate::shading::Shader;
use crate::{
    Background, Light, Object, Scene, ShadingMode, TerrainPreset, View, frame_float_colours, render,
};

fn analytic(object: Object, view: Option<View>) -> Scene {
    Scene {
        size: 96,
        shading: ShadingMode::Analytic,
        object,
        view,
        // Transparent: the composite leaves the alpha as the outline's coverage and the colour
        // premultiplied by it, so every pixel can be checked, the anti-aliased fringe included.
        background: Background::Transparent,
        ..Scene::of(object)
    }
}

/// Checks every pixel of the render against the float pass rounded: where the outline covers
/// the pixel fully, the encoded float exactly; on the fringe, the encoded float composited with
/// the coverage (where the pass drew it: the oblique and solid views give undrawn fringe pixels
/// a neighbour's colour); outside, nothing drawn. Returns the number of fully covered pixels.
fn assert_rounds_to_render(name: &str, scene: &Scene) -> usize {
    let image = render(scene).unwrap();
    let floats = frame_float_colours(scene).unwrap();
    let shader = Shader::new(&crate::viewpoint::seen(scene));
    assert_eq!(floats.len(), image.data().len() / 4, "{name}");
    let (mut full, mut fringe) = (0, 0);
    for (k, (pixel, float)) in image.data().chunks_exact(4).zip(&floats).enumerate() {
        let alpha = pixel[3] as u32;
        let at = (k as u32 % scene.size, k as u32 / scene.size);
        if alpha == 0 {
            assert_eq!(&pixel[..3], &[0, 0, 0], "{name}: outside at {at:?}");
            continue;
        }
        if alpha == 255 {
            assert!(float.is_finite(), "{name}: no float at the covered {at:?}");
            assert_eq!(shader.encode(*float), pixel[..3], "{name}: at {at:?}");
            full += 1;
        } else if float.is_finite() {
            // composite's mix with a transparent (zero) background: (c·m + 127)/255.
            let mix = |c: u8| ((c as u32 * alpha + 127) / 255) as u8;
            assert_eq!(
                shader.encode(*float).map(mix),
                pixel[..3],
                "{name}: fringe at {at:?}"
            );
            fringe += 1;
        }
    }
    assert!(fringe > 0, "{name}: no fringe pixel checked");
    full
}

#[test]
fn the_analytic_float_pass_rounds_to_the_analytic_render_in_every_raster() {
    let two_lights = Scene {
        lights: vec![
            Light::directional(Vec3::new(1.0, -1.0, -1.0)),
            "point:pos=2,-2,3:colour=0.5,0.6,1".parse().unwrap(),
        ],
        ..analytic(Object::Sphere, None)
    };
    let ellipsoid = Object::Ellipsoid {
        scale: Vec3::new(2.0, 1.0, 0.5),
        normals: Default::default(),
    };
    let cube = Object::Cube { scale: Vec3::ONE };
    let terrain = Object::Terrain {
        preset: TerrainPreset::Hills,
        seed: 1,
    };
    let camera = Some(View {
        elevation: 35.0,
        azimuth: 30.0,
    });
    let cases = [
        ("sphere", analytic(Object::Sphere, None)),
        ("sphere, two lights", two_lights),
        (
            "sphere, linear",
            Scene {
                linear: true,
                ..analytic(Object::Sphere, None)
            },
        ),
        ("terrain", analytic(terrain, None)),
        ("ellipsoid", analytic(ellipsoid, None)),
        ("terrain oblique", analytic(terrain, camera)),
        ("cube", analytic(cube, None)),
        ("ellipsoid from a camera", analytic(ellipsoid, camera)),
    ];
    for (name, scene) in cases {
        let full = assert_rounds_to_render(name, &scene);
        // The shape covers a good part of the 96 × 96 image.
        assert!(full > 96 * 96 / 8, "{name}: only {full} pixels covered");
    }
}
