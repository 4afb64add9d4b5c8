//! Each light type against values worked out by hand at chosen points.

use super::*;

fn matte() -> Material {
    Material {
        colour: Vec3::ONE,
        ambient: 0.1,
        diffuse: 1.0,
        specular: 0.0,
        shininess: 32.0,
    }
}

fn white(kind: LightKind) -> Light {
    Light {
        kind,
        colour: Vec3::ONE,
    }
}

fn diffuse_at(light: &PreparedLight, point: Vec3, normal: Vec3) -> f32 {
    let terms = light.terms(&matte(), SpecularModel::Phong, point, normal, Vec3::Z);
    terms.diffuse.x
}

fn incidences(light: &PreparedLight, point: Vec3) -> Vec<Incidence> {
    let mut all = Vec::new();
    light.for_each_incidence(point, |i| all.push(i));
    all
}

#[test]
fn directional_light_is_the_same_everywhere() {
    let light = Light::directional(Vec3::new(1.0, -1.0, -1.0)).prepare(1);
    let expected = Vec3::new(-1.0, 1.0, 1.0) / 3f32.sqrt();
    for p in [Vec3::ZERO, Vec3::new(5.0, -3.0, 2.0), Vec3::splat(-100.0)] {
        let got = incidences(&light, p);
        assert_eq!(got.len(), 1);
        assert!((got[0].to_light - expected).length() < 1e-6);
        assert_eq!(got[0].intensity, 1.0);
    }
    // Straight down onto an upward face, seen from above: ambient 0.1, diffuse 1, specular 0.5·1.
    let shiny = Material {
        specular: 0.5,
        ..matte()
    };
    let down = Light::directional(-Vec3::Z).prepare(1);
    let t = down.terms(&shiny, SpecularModel::Phong, Vec3::ZERO, Vec3::Z, Vec3::Z);
    assert!((t.ambient - Vec3::splat(0.1)).length() < 1e-6);
    assert!((t.diffuse - Vec3::ONE).length() < 1e-6);
    assert!((t.specular - Vec3::splat(0.5)).length() < 1e-6);
}

#[test]
fn point_light_by_hand() {
    let light = white(LightKind::Point {
        position: Vec3::new(2.0, 2.0, 3.0),
        attenuation: Attenuation::default(),
    })
    .prepare(1);
    // d = √17 = 4.1231, N·L = 3/√17 = 0.72761, 1/(1 + 0.09·4.1231 + 0.032·17) = 0.52217.
    let got = incidences(&light, Vec3::ZERO);
    assert!((got[0].to_light - Vec3::new(2.0, 2.0, 3.0) / 17f32.sqrt()).length() < 1e-6);
    assert!((got[0].intensity - 0.522_171_5).abs() < 1e-6);
    assert!((diffuse_at(&light, Vec3::ZERO, Vec3::Z) - 0.379_935_6).abs() < 1e-6);
    // Unlike a directional light, L changes from point to point: straight above (2, 2, 0).
    let above = incidences(&light, Vec3::new(2.0, 2.0, 0.0));
    assert!((above[0].to_light - Vec3::Z).length() < 1e-6);
    // d = 3: 1/(1 + 0.27 + 0.288) = 0.64185.
    assert!((above[0].intensity - 0.641_848_5).abs() < 1e-6);
}

#[test]
fn attenuation_terms() {
    let inverse_square = Attenuation {
        constant: 0.0,
        linear: 0.0,
        quadratic: 1.0,
    };
    assert_eq!(inverse_square.factor(2.0), 0.25);
    assert_eq!(inverse_square.factor(0.5), 4.0);
    assert!(inverse_square.factor(0.0).is_finite());
    assert_eq!(Attenuation::NONE.factor(1e6), 1.0);
    let linear = Attenuation {
        constant: 1.0,
        linear: 1.0,
        quadratic: 0.0,
    };
    assert_eq!(linear.factor(3.0), 0.25);
    let a = Attenuation::default();
    assert_eq!(a.factor(0.0), 1.0);
    let falls: Vec<f32> = (0..50).map(|d| a.factor(d as f32 * 0.5)).collect();
    assert!(falls.windows(2).all(|w| w[1] < w[0]));
}

#[test]
fn spot_cone_edges() {
    let (inner, outer) = (12.5f32, 17.5f32);
    let (ci, co) = (inner.to_radians().cos(), outer.to_radians().cos());
    let at = |deg: f32| spot_cone(deg.to_radians().cos(), ci, co);
    for deg in [0.0, 5.0, 12.0, 12.5] {
        assert_eq!(at(deg), 1.0, "{deg}° is inside the inner cone");
    }
    for deg in [17.5, 18.0, 45.0, 90.0, 180.0] {
        assert_eq!(at(deg), 0.0, "{deg}° is outside the outer cone");
    }
    let edge: Vec<f32> = (0..=50).map(|k| at(12.5 + 0.1 * k as f32)).collect();
    assert!(edge.windows(2).all(|w| w[1] <= w[0]), "{edge:?}");
    assert!(edge[1] < 1.0 && edge[49] > 0.0);
    // Halfway in cos θ, smoothstep gives exactly one half.
    assert!((spot_cone(0.5 * (ci + co), ci, co) - 0.5).abs() < 1e-6);
    // Equal cones are a hard edge.
    assert_eq!(spot_cone(0.9, 0.9, 0.9), 1.0);
    assert_eq!(spot_cone(0.899, 0.9, 0.9), 0.0);
}

#[test]
fn spot_light_is_a_point_light_inside_its_cone_and_dark_outside() {
    let attenuation = Attenuation::default();
    let spot = white(LightKind::Spot {
        position: Vec3::new(0.0, 0.0, 3.0),
        direction: Vec3::new(0.0, 0.0, -1.0),
        inner_deg: 12.5,
        outer_deg: 17.5,
        attenuation,
    })
    .prepare(1);
    // On the axis: the point light's 0.64185.
    assert!((diffuse_at(&spot, Vec3::ZERO, Vec3::Z) - 0.641_848_5).abs() < 1e-6);
    // 3·tan(10°) off the axis on the floor z = 0 is still fully inside.
    let inside = Vec3::new(3.0 * 10f32.to_radians().tan(), 0.0, 0.0);
    let d = (9.0 + inside.x * inside.x).sqrt();
    let expected = (3.0 / d) * attenuation.factor(d);
    assert!((diffuse_at(&spot, inside, Vec3::Z) - expected).abs() < 1e-6);
    // 20° off the axis: outside the outer cone, no incidence at all.
    let outside = Vec3::new(3.0 * 20f32.to_radians().tan(), 0.0, 0.0);
    assert!(incidences(&spot, outside).is_empty());
    // 15° (between): partly lit.
    let edge = Vec3::new(3.0 * 15f32.to_radians().tan(), 0.0, 0.0);
    let partial = incidences(&spot, edge)[0].intensity;
    let point_value = attenuation.factor(edge.length_squared().sqrt().hypot(3.0));
    assert!(partial > 0.0 && partial < point_value);
}

fn panel(size: Vec2) -> Light {
    white(LightKind::Area {
        position: Vec3::new(0.0, 2.0, 2.0),
        normal: Vec3::new(0.0, -1.0, -1.0),
        size,
        attenuation: Attenuation::default(),
    })
}

/// The area light's diffuse value, integrated independently: a 400 × 400 midpoint rule in f64.
fn reference_diffuse(size: Vec2, point: Vec3, normal: Vec3) -> f64 {
    let (w, h) = area_axes(Vec3::new(0.0, -1.0, -1.0));
    let emitter = glam::DVec3::new(0.0, -1.0, -1.0).normalize();
    let centre = glam::DVec3::new(0.0, 2.0, 2.0);
    let (p, n) = (point.as_dvec3(), normal.as_dvec3());
    let k = 400;
    let mut sum = 0.0;
    for i in 0..k {
        for j in 0..k {
            let u = (i as f64 + 0.5) / k as f64 - 0.5;
            let v = (j as f64 + 0.5) / k as f64 - 0.5;
            let s = centre + u * size.x as f64 * w.as_dvec3() + v * size.y as f64 * h.as_dvec3();
            let d = (s - p).length();
            let l = (s - p) / d;
            let emission = (-l).dot(emitter).max(0.0);
            sum += n.dot(l).max(0.0) * emission / (1.0 + 0.09 * d + 0.032 * d * d);
        }
    }
    sum / (k * k) as f64
}

#[test]
fn area_light_converges_to_the_integral_as_samples_grow() {
    let size = Vec2::new(2.0, 1.5);
    let cases = [
        (Vec3::ZERO, Vec3::Z),
        (
            Vec3::new(0.5, 0.3, 0.0),
            Vec3::new(0.3, 0.4, 1.0).normalize(),
        ),
        (Vec3::new(-0.8, 0.0, 0.2), Vec3::new(-0.6, 0.0, 0.8)),
    ];
    for (point, normal) in cases {
        let reference = reference_diffuse(size, point, normal);
        let error =
            |n: u32| (diffuse_at(&panel(size).prepare(n), point, normal) as f64 - reference).abs();
        // One sample (the centre) can be lucky; from 16 on, more samples are always closer.
        let errors: Vec<f64> = [16, 256, 4096].map(error).to_vec();
        assert!(
            errors[2] < 1e-3 * reference,
            "{point}: {errors:?} vs {reference}"
        );
        assert!(
            errors.windows(2).all(|w| w[1] < w[0]),
            "{point}: {errors:?}"
        );
    }
}

#[test]
fn a_tiny_area_light_is_a_point_light_times_its_emission_cosine() {
    let point = Vec3::new(0.3, -0.2, 0.1);
    let normal = Vec3::new(0.2, 0.5, 1.0).normalize();
    let tiny = panel(Vec2::splat(1e-3)).prepare(16);
    let bulb = white(LightKind::Point {
        position: Vec3::new(0.0, 2.0, 2.0),
        attenuation: Attenuation::default(),
    })
    .prepare(1);
    let l = (Vec3::new(0.0, 2.0, 2.0) - point).normalize();
    let emission = (-l).dot(Vec3::new(0.0, -1.0, -1.0).normalize());
    let expected = diffuse_at(&bulb, point, normal) * emission;
    assert!((diffuse_at(&tiny, point, normal) - expected).abs() < 1e-4);
}

#[test]
fn area_light_is_one_sided_and_its_samples_lie_on_the_rectangle() {
    let size = Vec2::new(1.0, 0.5);
    // Behind the panel (it faces down towards the origin), nothing arrives.
    let behind = Vec3::new(0.0, 4.0, 4.0);
    assert!(incidences(&panel(size).prepare(64), behind).is_empty());
    // The example panel faces (0, −1, −1): its width runs along x.
    let (w, h) = area_axes(Vec3::new(0.0, -1.0, -1.0));
    assert!((w - Vec3::X).length() < 1e-6);
    assert!(w.dot(h).abs() < 1e-6 && (h.length() - 1.0).abs() < 1e-6);
    assert_eq!(area_axes(Vec3::Z).0, Vec3::X);
    let centre = Vec3::new(0.0, 2.0, 2.0);
    let samples = area_sample_points(centre, Vec3::new(0.0, -1.0, -1.0), size, 100);
    assert_eq!(samples.len(), 100);
    assert_eq!(samples[0], centre);
    for s in &samples {
        let d = *s - centre;
        assert!(d.dot(Vec3::new(0.0, -1.0, -1.0)).abs() < 1e-5);
        assert!(d.dot(w).abs() <= 0.5 + 1e-6 && d.dot(h).abs() <= 0.25 + 1e-6);
    }
    assert_eq!(
        samples,
        area_sample_points(centre, Vec3::new(0.0, -1.0, -1.0), size, 100)
    );
}

#[test]
fn lights_add_term_by_term_and_each_brings_its_ambient() {
    let red = Light {
        colour: Vec3::X,
        ..Light::directional(-Vec3::Z)
    }
    .prepare(1);
    let spot = white(LightKind::Point {
        position: Vec3::new(0.0, 0.0, 3.0),
        attenuation: Attenuation::NONE,
    })
    .prepare(1);
    let m = Material {
        specular: 0.5,
        ..matte()
    };
    let lights = [red.clone(), spot.clone()];
    let colours = lights.each_ref().map(|l| l.term_colours(&m));
    let sum = sum_terms(
        &lights,
        &colours,
        &m,
        SpecularModel::Blinn,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::Z,
    );
    // Red: ambient 0.1, diffuse 1, specular 0.5 in red; white: the same in every channel.
    assert!((sum.ambient - Vec3::new(0.2, 0.1, 0.1)).length() < 1e-6);
    assert!((sum.diffuse - Vec3::new(2.0, 1.0, 1.0)).length() < 1e-6);
    assert!((sum.specular - Vec3::new(1.0, 0.5, 0.5)).length() < 1e-6);
    assert!(
        sum_terms(
            &[],
            &[],
            &m,
            SpecularModel::Phong,
            Vec3::ZERO,
            Vec3::Z,
            Vec3::Z
        )
        .ambient
            == Vec3::ZERO
    );
}
