//! The Phong reflection model of the lecture, term by term.
//!
//! ```text
//! ambient    = lightColour · ambientStrength
//! diffuse    = max(N·L, 0) · diffuseStrength · lightColour
//! specular   = max(V·R, 0)^shininess · specularStrength · lightColour,  R = reflect(−L, N)
//! fragColour = objectColour · (ambient + diffuse + specular)
//! ```
//!
//! N is the unit surface normal, L the unit vector towards the light, V the unit vector towards
//! the viewer. Every function here takes unit vectors and returns plain numbers, so each can be
//! checked against the lecture's own examples.

use glam::Vec3;

/// GLSL's `reflect(incident, normal)`: `incident − 2·(normal·incident)·normal`.
///
/// `normal` must be a unit vector. Reflecting −L (the light's travel direction) gives R, the
/// direction the light leaves the surface in.
pub fn reflect(incident: Vec3, normal: Vec3) -> Vec3 {
    incident - 2.0 * normal.dot(incident) * normal
}

/// The diffuse factor max(N·L, 0) = max(cos θ, 0): 1 facing the light, 0 side-on or behind.
pub fn diffuse_factor(normal: Vec3, to_light: Vec3) -> f32 {
    normal.dot(to_light).max(0.0)
}

/// The specular factor max(V·R, 0)^shininess, with no highlight where the surface faces away
/// from the light (N·L ≤ 0).
///
/// Evaluated as exp(shininess · ln(1 − x)) with x = 1 − V·R computed as |V − R|²/2. Near the
/// highlight V·R is within f32 rounding of 1, so `powf(V·R, shininess)` would quantise the lobe
/// to a few steps at high shininess; |V − R|²/2 keeps x's relative precision and `ln_1p` keeps
/// it through the logarithm, so the lobe is smooth up to shininess 10⁷.
///
/// Shininess 0 follows IEEE 754's pow(x, 0) = 1 for every x, 0 included: the factor is 1 at
/// every lit point, a uniform specular brightening.
pub fn specular_factor(normal: Vec3, to_light: Vec3, to_viewer: Vec3, shininess: f32) -> f32 {
    if normal.dot(to_light) <= 0.0 {
        return 0.0;
    }
    if shininess == 0.0 {
        return 1.0;
    }
    let reflection = reflect(-to_light, normal);
    if to_viewer.dot(reflection) <= 0.0 {
        return 0.0;
    }
    // x = 1 − V·R without cancellation; clamped below 1 so ln(1 − x) stays finite.
    let x = (0.5 * (to_viewer - reflection).length_squared()).min(1.0);
    (shininess * (-x).ln_1p()).exp()
}

/// The three Phong terms at one point, each already multiplied by its strength and the light's
/// colour (but not yet by the object's colour).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhongTerms {
    /// lightColour · ambientStrength.
    pub ambient: Vec3,
    /// max(N·L, 0) · diffuseStrength · lightColour.
    pub diffuse: Vec3,
    /// max(V·R, 0)^shininess · specularStrength · lightColour.
    pub specular: Vec3,
}

impl PhongTerms {
    /// fragColour = objectColour · (ambient + diffuse + specular), before clamping.
    pub fn frag_colour(&self, object_colour: Vec3) -> Vec3 {
        object_colour * (self.ambient + self.diffuse + self.specular)
    }
}

/// The light and material constants of one frame: what the lecture's fragment shader reads from
/// its uniforms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lighting {
    /// L, the unit vector towards the (directional) light, the same everywhere.
    pub to_light: Vec3,
    /// lightColour.
    pub light_colour: Vec3,
    /// objectColour.
    pub object_colour: Vec3,
    /// ambientStrength.
    pub ambient_strength: f32,
    /// diffuseStrength.
    pub diffuse_strength: f32,
    /// specularStrength.
    pub specular_strength: f32,
    /// shininess.
    pub shininess: f32,
}

impl Lighting {
    /// The three terms at a point with unit normal `normal` seen from direction `to_viewer`.
    pub fn terms(&self, normal: Vec3, to_viewer: Vec3) -> PhongTerms {
        let ambient = self.light_colour * self.ambient_strength;
        let diffuse =
            diffuse_factor(normal, self.to_light) * self.diffuse_strength * self.light_colour;
        let specular = if self.specular_strength > 0.0 {
            specular_factor(normal, self.to_light, to_viewer, self.shininess)
                * self.specular_strength
                * self.light_colour
        } else {
            Vec3::ZERO
        };
        PhongTerms {
            ambient,
            diffuse,
            specular,
        }
    }

    /// fragColour at a point, before clamping.
    pub fn frag_colour(&self, normal: Vec3, to_viewer: Vec3) -> Vec3 {
        self.terms(normal, to_viewer)
            .frag_colour(self.object_colour)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at_angle(degrees: f32) -> Vec3 {
        let t = degrees.to_radians();
        Vec3::new(t.sin(), 0.0, t.cos())
    }

    #[test]
    fn diffuse_factor_matches_the_lecture() {
        // The lecture's slides: θ = 0°, 45°, 90° give 1, 0.71, 0.
        let n = Vec3::Z;
        assert!((diffuse_factor(n, at_angle(0.0)) - 1.0).abs() < 1e-6);
        assert!((diffuse_factor(n, at_angle(45.0)) - 0.71).abs() < 0.005);
        assert!(diffuse_factor(n, at_angle(90.0)).abs() < 1e-6);
        // Behind the surface: negative, so clamped to 0.
        assert_eq!(diffuse_factor(n, at_angle(120.0)), 0.0);
    }

    #[test]
    fn reflect_matches_glsl() {
        let r = reflect(Vec3::new(1.0, 0.0, -1.0).normalize(), Vec3::Z);
        assert!((r - Vec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-6);
        // Angle of incidence equals angle of reflection, and length is kept.
        let i = Vec3::new(0.3, -0.5, -0.8).normalize();
        let n = Vec3::new(0.1, 0.2, 1.0).normalize();
        let r = reflect(i, n);
        assert!((r.length() - 1.0).abs() < 1e-6);
        assert!((r.dot(n) + i.dot(n)).abs() < 1e-6);
    }

    #[test]
    fn specular_peaks_at_the_mirror_direction() {
        let n = Vec3::Z;
        let l = at_angle(30.0);
        let mirror = at_angle(-30.0);
        assert!((specular_factor(n, l, mirror, 32.0) - 1.0).abs() < 1e-6);
        // 10° off the mirror direction: cos(10°)^32, computed directly in f64.
        let off = at_angle(-40.0);
        let expected = 10f64.to_radians().cos().powi(32) as f32;
        assert!((specular_factor(n, l, off, 32.0) - expected).abs() < 1e-5);
    }

    #[test]
    fn no_highlight_when_unlit() {
        // Light from below the surface: even a viewer on the mirror ray sees nothing.
        let n = Vec3::Z;
        let l = Vec3::new(0.0, 0.6, -0.8);
        let v = reflect(-l, n);
        assert_eq!(specular_factor(n, l, v, 8.0), 0.0);
        assert_eq!(specular_factor(n, l, v, 0.0), 0.0);
    }

    #[test]
    fn shininess_zero_is_uniform_where_lit() {
        let n = Vec3::Z;
        let l = at_angle(30.0);
        for v in [at_angle(-30.0), at_angle(60.0), Vec3::X] {
            assert_eq!(specular_factor(n, l, v, 0.0), 1.0);
        }
    }

    #[test]
    fn frag_colour_sums_the_terms_times_the_object_colour() {
        let lighting = Lighting {
            to_light: Vec3::Z,
            light_colour: Vec3::ONE,
            object_colour: Vec3::new(1.0, 0.5, 0.25),
            ambient_strength: 0.1,
            diffuse_strength: 1.0,
            specular_strength: 0.5,
            shininess: 32.0,
        };
        // Facing the light and the viewer: ambient 0.1 + diffuse 1 + specular 0.5.
        let c = lighting.frag_colour(Vec3::Z, Vec3::Z);
        assert!((c - Vec3::new(1.6, 0.8, 0.4)).length() < 1e-6);
    }
}
