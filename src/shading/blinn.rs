//! Blinn–Phong's specular term: the halfway vector instead of the reflection vector.
//!
//! ```text
//! H        = normalize(L + V)
//! specular = max(N·H, 0)^shininess · specularStrength · lightColour
//! ```
//!
//! Phong's max(V·R, 0) drops to 0 as soon as the viewer is more than 90° from the mirror ray,
//! which at low shininess cuts the highlight off with a visible edge; N·H stays positive as long
//! as the surface faces both the light and the viewer. Near the peak the angle between N and H is
//! half the angle between V and R, so a Blinn exponent about 4× the Phong one gives a highlight of
//! about the same size: cos(δ/2)^(4s) ≈ exp(−s·δ²/2) ≈ cos(δ)^s.

use glam::Vec3;

use super::phong::{lobe, specular_factor};

pub use crate::scene::SpecularModel;

impl SpecularModel {
    /// The specular factor of this model, with no highlight where N·L ≤ 0.
    pub fn factor(self, normal: Vec3, to_light: Vec3, to_viewer: Vec3, shininess: f32) -> f32 {
        match self {
            SpecularModel::Phong => specular_factor(normal, to_light, to_viewer, shininess),
            SpecularModel::Blinn => blinn_specular_factor(normal, to_light, to_viewer, shininess),
        }
    }
}

/// The Blinn–Phong specular factor max(N·H, 0)^shininess, H = normalize(L + V), with no
/// highlight where the surface faces away from the light (N·L ≤ 0), as for Phong's.
///
/// Evaluated like [`specular_factor`]: exp(shininess · ln(1 − x)) with x = 1 − N·H computed as
/// |N − H|²/2 (exact for unit vectors, and free of the cancellation in 1 − N·H near the peak).
/// Shininess 0 gives 1 wherever the surface is lit. A viewer exactly opposite the light (L + V = 0)
/// has no halfway vector and sees no highlight.
pub fn blinn_specular_factor(normal: Vec3, to_light: Vec3, to_viewer: Vec3, shininess: f32) -> f32 {
    if normal.dot(to_light) <= 0.0 {
        return 0.0;
    }
    if shininess == 0.0 {
        return 1.0;
    }
    let Some(halfway) = (to_light + to_viewer).try_normalize() else {
        return 0.0;
    };
    if normal.dot(halfway) <= 0.0 {
        return 0.0;
    }
    lobe(0.5 * (normal - halfway).length_squared(), shininess)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at_angle(degrees: f32) -> Vec3 {
        let t = degrees.to_radians();
        Vec3::new(t.sin(), 0.0, t.cos())
    }

    #[test]
    fn peaks_where_the_halfway_vector_is_the_normal() {
        let n = Vec3::Z;
        // L at 30° one side, V at 30° the other: H = N.
        assert!(
            (blinn_specular_factor(n, at_angle(30.0), at_angle(-30.0), 64.0) - 1.0).abs() < 1e-6
        );
        // V at −50°: H is at −10°, so the factor is cos(10°)^s, computed in f64.
        let expected = 10f64.to_radians().cos().powi(16) as f32;
        let got = blinn_specular_factor(n, at_angle(30.0), at_angle(-50.0), 16.0);
        assert!((got - expected).abs() < 1e-5, "{got} vs {expected}");
    }

    #[test]
    fn no_highlight_when_unlit_or_opposite() {
        let n = Vec3::Z;
        let below = Vec3::new(0.0, 0.6, -0.8);
        assert_eq!(blinn_specular_factor(n, below, Vec3::Z, 8.0), 0.0);
        assert_eq!(blinn_specular_factor(n, below, Vec3::Z, 0.0), 0.0);
        let l = at_angle(20.0);
        assert_eq!(blinn_specular_factor(n, l, -l, 8.0), 0.0);
        assert_eq!(blinn_specular_factor(n, l, at_angle(60.0), 0.0), 1.0);
    }

    #[test]
    fn a_four_times_larger_exponent_matches_phong_near_the_peak() {
        let n = Vec3::Z;
        let l = at_angle(30.0);
        for off in [2.0f32, 5.0, 10.0] {
            let v = at_angle(-30.0 - off);
            let phong = specular_factor(n, l, v, 32.0);
            let blinn = blinn_specular_factor(n, l, v, 128.0);
            assert!(
                (phong - blinn).abs() < 0.02,
                "{off}°: phong {phong}, blinn {blinn}"
            );
            // With the same exponent Blinn's lobe is much wider.
            assert!(blinn_specular_factor(n, l, v, 32.0) > phong);
        }
    }

    #[test]
    fn blinn_has_no_cut_off_where_phong_does() {
        // Shininess 1, light at 60°, mirror ray at −60°; a viewer at 40° is 100° from the mirror
        // ray: Phong is exactly 0, while H sits at 50° and Blinn gives cos 50° ≈ 0.64.
        let n = Vec3::Z;
        let l = at_angle(60.0);
        let v = at_angle(40.0);
        let r = super::super::phong::reflect(-l, n);
        assert!(v.dot(r) < 0.0);
        assert_eq!(specular_factor(n, l, v, 1.0), 0.0);
        let expected = 50f32.to_radians().cos();
        assert!((blinn_specular_factor(n, l, v, 1.0) - expected).abs() < 1e-5);
    }

    #[test]
    fn the_lobe_is_smooth_at_high_shininess() {
        // Steps of 1e-4 rad near the peak at shininess 1e6 change the factor by small amounts,
        // never in the jumps a powf(N·H) in f32 would produce.
        let n = Vec3::Z;
        let l = at_angle(0.0);
        let values: Vec<f32> = (0..20)
            .map(|k| {
                let v = Vec3::new((2e-4 * k as f32).sin(), 0.0, (2e-4 * k as f32).cos());
                blinn_specular_factor(n, l, v, 1e6)
            })
            .collect();
        assert!(values.windows(2).all(|w| w[1] < w[0]), "{values:?}");
        let expected = (1e-4f64).cos().powf(1e6) as f32;
        assert!(
            (values[1] - expected).abs() < 1e-3,
            "{} vs {expected}",
            values[1]
        );
    }
}
