//! From normals to colours: the lecture's lighting ([`phong`]) and how it is applied across a
//! triangle ([`ShadingMode`](crate::ShadingMode)), plus the final encoding to 8-bit values.

pub mod blinn;
pub mod light_syntax;
pub mod lights;
pub mod phong;
pub mod sun;
pub mod tone;

use glam::{Vec2, Vec3};

pub use phong::{Lighting, PhongTerms};
pub use tone::ToneMap;

use crate::scene::Scene;

/// Everything needed to turn a surface point and its normal into an output colour: the frame's
/// [`Lighting`] plus the viewer and the colour space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shader {
    /// The light and material constants, in the space the arithmetic happens in.
    pub lighting: Lighting,
    /// The viewer's position; `None` is a viewer at infinity along +z.
    pub viewer: Option<Vec3>,
    /// Whether the arithmetic happens in linear light (and the result is sRGB-encoded).
    pub linear: bool,
    /// How values above 1 are brought into range.
    pub tone: ToneMap,
    /// The largest value the frame can produce, for [`ToneMap::Reinhard`].
    pub white: f32,
}

impl Shader {
    /// The shader for a scene. In linear mode the scene's sRGB colours are decoded first.
    pub fn new(scene: &Scene) -> Self {
        let decode = |c: Vec3| {
            if scene.linear {
                c.map(srgb_to_linear)
            } else {
                c
            }
        };
        let m = &scene.material;
        let (light_colour, object_colour) = (decode(scene.light.colour), decode(m.colour));
        Shader {
            lighting: Lighting {
                to_light: scene.light.to_light(),
                light_colour,
                object_colour,
                ambient_strength: m.ambient,
                diffuse_strength: m.diffuse,
                specular_strength: m.specular,
                shininess: m.shininess,
            },
            viewer: scene.viewer,
            linear: scene.linear,
            tone: scene.tone,
            white: tone::white_point(
                object_colour,
                light_colour,
                m.ambient + m.diffuse + m.specular,
            ),
        }
    }

    /// V: the unit vector from `position` towards the viewer.
    pub fn to_viewer(&self, position: Vec3) -> Vec3 {
        match self.viewer {
            None => Vec3::Z,
            Some(eye) => (eye - position).normalize(),
        }
    }

    /// fragColour at a surface point with unit normal `normal`, before clamping.
    pub fn shade(&self, position: Vec3, normal: Vec3) -> Vec3 {
        self.lighting.frag_colour(normal, self.to_viewer(position))
    }

    /// The 8-bit output of a shaded value: brought into [0, 1] by the tone map (by default
    /// clamped) and written as round(255·c), after sRGB encoding in linear mode.
    pub fn encode(&self, colour: Vec3) -> [u8; 3] {
        let c = self.tone.apply(colour, self.white);
        let c = if self.linear {
            c.map(linear_to_srgb)
        } else {
            c
        };
        let q = (255.0 * c).round();
        [q.x as u8, q.y as u8, q.z as u8]
    }
}

/// The sRGB transfer function's inverse: a stored value in [0, 1] to linear light.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB transfer function: linear light in [0, 1] to a stored value.
pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// The exact sphere normal seen at world (x, y), for the analytic reference. Points beyond the
/// silhouette (only ever anti-aliasing coverage there) take the normal of the nearest rim point.
pub fn analytic_sphere_normal(xy: Vec2) -> Vec3 {
    let r2 = xy.length_squared();
    if r2 < 1.0 {
        xy.extend((1.0 - r2).sqrt())
    } else {
        xy.normalize_or(Vec2::X).extend(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips() {
        for i in 0..=255 {
            let c = i as f32 / 255.0;
            assert!((linear_to_srgb(srgb_to_linear(c)) - c).abs() < 1e-5);
        }
        assert_eq!(srgb_to_linear(0.0), 0.0);
        assert!((srgb_to_linear(1.0) - 1.0).abs() < 1e-6);
        // Mid-grey 0.5 in sRGB is about 21.4 % linear light.
        assert!((srgb_to_linear(0.5) - 0.214).abs() < 1e-3);
    }

    #[test]
    fn encode_clamps_and_rounds() {
        let shader = Shader::new(&Scene::default());
        assert_eq!(shader.encode(Vec3::new(-1.0, 0.5, 2.0)), [0, 128, 255]);
        assert_eq!(shader.encode(Vec3::splat(f32::NAN)).len(), 3);
    }
}
