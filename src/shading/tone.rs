//! What happens to colours above 1: clamped, as the lecture's shader does, or tone-mapped.
//!
//! The lecture's sum ambient + diffuse + specular easily exceeds 1 (the defaults reach 1.6 at the
//! highlight), and its shader simply clamps, so the highlight's core and the brightest diffuse
//! region merge into one flat plateau. [`ToneMap::Reinhard`] instead compresses smoothly so that
//! the brightest value the frame can produce lands exactly on 1 and nothing clips.

use glam::Vec3;

use super::lanes::{Lane, Vector};

pub use crate::scene::ToneMap;

impl ToneMap {
    /// Maps a shaded value into [0, 1]. `white` is the frame's white point; NaN maps to 0. For
    /// one colour (`Vec3`) or several at once (`lanes`).
    #[inline(always)]
    pub fn apply<V: Vector>(self, colour: V, white: f32) -> V {
        let c = colour.map(|c| c.max(c.splat(0.0))); // also turns NaN into 0
        let mapped = match self {
            ToneMap::Clamp => c,
            ToneMap::Reinhard if white <= 1.0 => c,
            ToneMap::Reinhard => {
                let w2 = white * white;
                c.map(|c| {
                    let one = c.splat(1.0);
                    c * (one + c / c.splat(w2)) / (one + c)
                })
            }
        };
        mapped.map(|c| c.min(c.splat(1.0)))
    }
}

/// The largest channel value a frame can reach: objectColour · lightColour · (ambient + diffuse +
/// specular), the sum at a point facing both the light and the mirror direction (N·L = 1 and
/// V·R = 1 at once is possible only where the light is behind the viewer, so this may overstate
/// the true maximum; it is still a bound, which is what keeps the mapping clip-free).
pub fn white_point(object_colour: Vec3, light_colour: Vec3, strengths: f32) -> f32 {
    (object_colour * light_colour * strengths).max_element()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamp_is_the_lectures_shader() {
        let c = ToneMap::Clamp.apply(Vec3::new(-0.5, 0.5, 1.6), 1.6);
        assert_eq!(c, Vec3::new(0.0, 0.5, 1.0));
        assert_eq!(ToneMap::Clamp.apply(Vec3::splat(f32::NAN), 1.0), Vec3::ZERO);
    }

    #[test]
    fn reinhard_maps_the_white_point_to_one_and_keeps_order() {
        for white in [1.6f32, 3.0, 100.0] {
            let top = ToneMap::Reinhard.apply(Vec3::splat(white), white);
            assert!((top - Vec3::ONE).abs().max_element() < 1e-6);
            // Monotone, and strictly below 1 short of the white point: nothing clips.
            let mut last = -1.0;
            for k in 0..=1000 {
                let c = white * k as f32 / 1000.0;
                let v = ToneMap::Reinhard.apply(Vec3::splat(c), white).x;
                assert!(
                    v >= last && (k == 1000 || v < 1.0),
                    "white {white}, c {c}: {v}"
                );
                last = v;
            }
        }
    }

    #[test]
    fn reinhard_is_the_identity_when_nothing_can_clip() {
        let c = Vec3::new(0.0, 0.3, 0.9);
        assert_eq!(ToneMap::Reinhard.apply(c, 1.0), c);
        assert_eq!(ToneMap::Reinhard.apply(c, 0.5), c);
    }
}
