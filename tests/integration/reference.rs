//! An independent oracle: the lecture's Phong model for the analytic sphere, in f64, written
//! from the formulas rather than from the crate's code.

use glam::{DVec2, DVec3};
use phong_figures::Scene;

/// The world (x, y) at pixel (i, j)'s centre, from the framing contract, in f64.
pub fn pixel_xy(size: u32, i: u32, j: u32) -> DVec2 {
    let (n, s) = (size as f64, 0.45 * size as f64);
    DVec2::new(
        (i as f64 + 0.5 - n / 2.0) / s,
        (n / 2.0 - j as f64 - 0.5) / s,
    )
}

fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn linear_to_srgb(c: f64) -> f64 {
    if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// fragColour at the sphere point seen at (x, y) (inside the disc), clamped, before 8-bit
/// quantisation; `None` outside the disc.
pub fn shade(scene: &Scene, xy: DVec2) -> Option<DVec3> {
    let r2 = xy.length_squared();
    if r2 >= 1.0 {
        return None;
    }
    let normal = xy.extend((1.0 - r2).sqrt());
    let decode = |c: glam::Vec3| {
        let c = c.as_dvec3();
        if scene.linear {
            DVec3::new(
                srgb_to_linear(c.x),
                srgb_to_linear(c.y),
                srgb_to_linear(c.z),
            )
        } else {
            c
        }
    };
    let (light, object) = (decode(scene.light.colour), decode(scene.material.colour));
    let m = &scene.material;
    let l = -scene.light.direction.as_dvec3().normalize();
    let v = match scene.viewer {
        None => DVec3::Z,
        Some(eye) => (eye.as_dvec3() - normal).normalize(),
    };
    let n_dot_l = normal.dot(l);
    let diffuse = n_dot_l.max(0.0);
    let specular = if n_dot_l > 0.0 {
        let r = -l + 2.0 * n_dot_l * normal;
        v.dot(r).max(0.0).powf(m.shininess as f64)
    } else {
        0.0
    };
    let sum = m.ambient as f64 + m.diffuse as f64 * diffuse + m.specular as f64 * specular;
    let c = (object * light * sum).clamp(DVec3::ZERO, DVec3::ONE);
    Some(if scene.linear {
        DVec3::new(
            linear_to_srgb(c.x),
            linear_to_srgb(c.y),
            linear_to_srgb(c.z),
        )
    } else {
        c
    })
}

/// The 8-bit value the reference expects at pixel (i, j), if its centre is inside the disc.
pub fn expected_pixel(scene: &Scene, i: u32, j: u32) -> Option<[u8; 3]> {
    shade(scene, pixel_xy(scene.size, i, j))
        .map(|c| (255.0 * c).round().to_array().map(|v| v as u8))
}

/// The largest per-channel difference between a render and the reference over pixels whose
/// centre lies within `radius` of the centre (away from the anti-aliased outline).
pub fn worst_difference(
    scene: &Scene,
    pixmap: &phong_figures::tiny_skia::Pixmap,
    radius: f64,
) -> u8 {
    let mut worst = 0;
    for j in 0..scene.size {
        for i in 0..scene.size {
            if pixel_xy(scene.size, i, j).length() > radius {
                continue;
            }
            let want = expected_pixel(scene, i, j).expect("inside the disc");
            let p = pixmap.pixel(i, j).unwrap();
            for (got, want) in [p.red(), p.green(), p.blue()].into_iter().zip(want) {
                worst = worst.max(got.abs_diff(want));
            }
        }
    }
    worst
}
