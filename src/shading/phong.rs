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

use super::exp_ln::{exp_non_positive, ln_one_minus};
use super::lanes::{Lane, Vector};

/// GLSL's `reflect(incident, normal)`: `incident − 2·(normal·incident)·normal`.
///
/// `normal` must be a unit vector. Reflecting −L (the light's travel direction) gives R, the
/// direction the light leaves the surface in. For one point (`Vec3`) or several at once
/// ([`lanes`](super::lanes)).
#[inline(always)]
pub fn reflect<V: Vector>(incident: V, normal: V) -> V {
    let d = normal.dot(incident);
    incident - normal * (d * d.splat(2.0))
}

/// The diffuse factor max(N·L, 0) = max(cos θ, 0): 1 facing the light, 0 side-on or behind.
#[inline(always)]
pub fn diffuse_factor<V: Vector>(normal: V, to_light: V) -> V::Lane {
    let cos = normal.dot(to_light);
    cos.max(cos.splat(0.0))
}

/// The specular factor max(V·R, 0)^shininess, with no highlight where the surface faces away
/// from the light (N·L ≤ 0).
///
/// Evaluated as exp(shininess · ln(1 − x)) with x = 1 − V·R computed as |V − R|²/2. Near the
/// highlight V·R is within f32 rounding of 1, so `powf(V·R, shininess)` would quantise the lobe
/// to a few steps at high shininess; |V − R|²/2 keeps x's relative precision and
/// [`ln_one_minus`] keeps it through the logarithm, so the lobe is smooth up to shininess 10⁷.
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
    // x = 1 − V·R without cancellation.
    lobe(0.5 * (to_viewer - reflection).length_squared(), shininess)
}

/// (1 − x)^shininess for x = 1 − cos in [0, 1], as exp(shininess · ln(1 − x)), for one point
/// (`f32`) or several at once ([`lanes`](super::lanes)): [`ln_one_minus`] keeps x's relative
/// precision near the peak, where cos itself is within rounding of 1. x is clamped to 1 (−∞ only
/// at x = 1, where the result is 0). Shared by Phong's V·R and Blinn–Phong's N·H lobes.
#[inline(always)]
pub fn lobe<L: Lane>(x: L, shininess: L) -> L {
    exp_non_positive(shininess * ln_one_minus(x.min(x.splat(1.0))))
}

/// The three Phong terms at one point (`Vec3`) or at several at once ([`lanes`](super::lanes)),
/// each already multiplied by its strength and the light's colour (but not yet by the object's
/// colour).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhongTerms<V = Vec3> {
    /// lightColour · ambientStrength.
    pub ambient: V,
    /// max(N·L, 0) · diffuseStrength · lightColour.
    pub diffuse: V,
    /// max(V·R, 0)^shininess · specularStrength · lightColour.
    pub specular: V,
}

impl PhongTerms {
    /// No light at all: the start of a sum over lights.
    pub const ZERO: PhongTerms = PhongTerms {
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
    };
}

impl<V: Vector> PhongTerms<V> {
    /// fragColour = objectColour · (ambient + diffuse + specular), before clamping.
    #[inline(always)]
    pub fn frag_colour(&self, object_colour: V) -> V {
        object_colour * (self.ambient + self.diffuse + self.specular)
    }

    /// The terms of two lights, summed term by term (the lecture adds lights' contributions).
    #[inline(always)]
    pub fn plus(self, other: PhongTerms<V>) -> PhongTerms<V> {
        PhongTerms {
            ambient: self.ambient + other.ambient,
            diffuse: self.diffuse + other.diffuse,
            specular: self.specular + other.specular,
        }
    }
}

/// lightColour times each strength: the part of one light's three terms that is the same at
/// every point of a frame, computed once per frame rather than per pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TermColours {
    /// lightColour · ambientStrength, the ambient term itself.
    pub ambient: Vec3,
    /// lightColour · diffuseStrength, what the diffuse factor scales.
    pub diffuse: Vec3,
    /// lightColour · specularStrength, what the specular factor scales.
    pub specular: Vec3,
}

impl TermColours {
    /// The constants of a light of colour `light_colour` on a material with these strengths.
    pub fn new(
        light_colour: Vec3,
        ambient_strength: f32,
        diffuse_strength: f32,
        specular_strength: f32,
    ) -> Self {
        TermColours {
            ambient: light_colour * ambient_strength,
            diffuse: light_colour * diffuse_strength,
            specular: light_colour * specular_strength,
        }
    }

    /// The three terms at a point where the diffuse factor is `diffuse` and the specular factor
    /// `specular` (for a light arriving from several directions, each already summed over them
    /// with their intensities). Every shading path of the crate ends here: the one Phong sum.
    #[inline(always)]
    pub fn terms(&self, diffuse: f32, specular: f32) -> PhongTerms {
        self.terms_at(Vec3::ZERO, diffuse, specular)
    }

    /// [`TermColours::terms`] at several points at once (`like` names the lanes' instruction
    /// set; its value is not used): the same sum.
    #[inline(always)]
    pub fn terms_at<V: Vector>(
        &self,
        like: V,
        diffuse: V::Lane,
        specular: V::Lane,
    ) -> PhongTerms<V> {
        PhongTerms {
            ambient: like.splat(self.ambient),
            diffuse: like.splat(self.diffuse) * diffuse,
            specular: like.splat(self.specular) * specular,
        }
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
    /// lightColour times each strength: the per-frame constants of
    /// [`TermColours::terms_at`].
    pub fn term_colours(&self) -> TermColours {
        TermColours::new(
            self.light_colour,
            self.ambient_strength,
            self.diffuse_strength,
            self.specular_strength,
        )
    }

    /// The three terms at a point with unit normal `normal` seen from direction `to_viewer`
    /// (for the tests: the passes light a pixel through `TermColours::terms_at`).
    #[cfg(test)]
    pub fn terms(&self, normal: Vec3, to_viewer: Vec3) -> PhongTerms {
        let specular = if self.specular_strength > 0.0 {
            specular_factor(normal, self.to_light, to_viewer, self.shininess)
        } else {
            0.0
        };
        self.term_colours()
            .terms(diffuse_factor(normal, self.to_light), specular)
    }

    /// fragColour at a point, before clamping.
    #[cfg(test)]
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

    /// The specular factor of unit f32 inputs, computed independently in f64: R by reflection,
    /// then max(V·R, 0)^n by `powf`, after renormalising the inputs in f64 (the f32 inputs are
    /// unit only to within rounding, and at n = 10⁷ a length error of 6·10⁻⁸ in V·R alone would
    /// move the factor by e^0.6).
    fn specular_f64(n: Vec3, l: Vec3, v: Vec3, shininess: f64) -> f64 {
        let (n, l, v) = (
            n.as_dvec3().normalize(),
            l.as_dvec3().normalize(),
            v.as_dvec3().normalize(),
        );
        if n.dot(l) <= 0.0 {
            return 0.0;
        }
        let r = -l + 2.0 * n.dot(l) * n;
        v.dot(r).max(0.0).powf(shininess)
    }

    /// (N, L, V) with V at angle `off` from the mirror direction of L, built in f64 and rounded
    /// to f32 once, as a renderer's inputs are.
    fn off_mirror(incidence: f64, off: f64, tilt: f64) -> (Vec3, Vec3, Vec3) {
        use glam::DVec3;
        let n = DVec3::new(0.3, -0.2, 0.9).normalize();
        let (u, w) = n.any_orthonormal_pair();
        let l = n * incidence.cos() + u * incidence.sin();
        let mirror = -l + 2.0 * n.dot(l) * n;
        let axis = (w * tilt.cos() + mirror.cross(w).normalize() * tilt.sin()).normalize();
        let axis = (axis - mirror * mirror.dot(axis)).normalize();
        let v = mirror * off.cos() + axis * off.sin();
        (n.as_vec3(), l.as_vec3(), v.as_vec3())
    }

    /// The worst absolute error of `factor` against [`specular_f64`] over viewers whose exact
    /// factor spans [e^−12, 1], at many incidence angles.
    fn worst_error(shininess: f64, factor: impl Fn(Vec3, Vec3, Vec3, f32) -> f32) -> f64 {
        (0..4000)
            .map(|k| {
                let incidence = 0.05 + 1.45 * (k as f64 / 4000.0);
                let exponent = 12.0 * ((k * 7919 % 4000) as f64 / 4000.0);
                let off = (2.0 * exponent / shininess).sqrt().min(1.5);
                let (n, l, v) = off_mirror(incidence, off, k as f64);
                (factor(n, l, v, shininess as f32) as f64 - specular_f64(n, l, v, shininess)).abs()
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn specular_lobe_is_accurate_in_f32_up_to_shininess_1e7() {
        // Within a quarter of an 8-bit level (0.25/255 ≈ 10⁻³) of the f64 reference everywhere.
        // Measured worst errors: 3.5·10⁻⁶ at n = 10³, 3.4·10⁻⁵ at 10⁵, 3.4·10⁻⁴ at 10⁷.
        for shininess in [0.5, 1.0, 32.0, 1e3, 1e5, 1e6, 1e7] {
            let worst = worst_error(shininess, specular_factor);
            assert!(worst < 1e-3, "shininess {shininess}: error {worst:e}");
        }
    }

    #[test]
    fn naive_powf_fails_where_the_stable_form_does_not() {
        // The oracle can tell: `powf(V·R, n)` in f32 is off by more than an 8-bit level at
        // n = 10⁵ and is garbage (V·R rounds to 1 or just above) at 10⁷.
        let naive = |n: Vec3, l: Vec3, v: Vec3, s: f32| {
            if n.dot(l) <= 0.0 {
                return 0.0;
            }
            v.dot(reflect(-l, n)).max(0.0).powf(s)
        };
        assert!(worst_error(1e5, naive) > 4e-3);
        assert!(worst_error(1e7, naive) > 0.1);
    }

    #[test]
    fn half_width_of_the_lobe_matches_the_prediction() {
        // V·R = cos δ, so the factor is 1/2 at δ½ = acos(2^(−1/n)) ≈ √(2 ln 2 / n). Find δ½ of
        // the f32 lobe by bisection and compare it with the f64 prediction.
        for shininess in [1e3f64, 1e5, 1e7] {
            let predicted = 2f64.powf(-1.0 / shininess).acos();
            assert!((predicted / (2.0 * 2f64.ln() / shininess).sqrt() - 1.0).abs() < 1e-3);
            let at = |off: f64| {
                let (n, l, v) = off_mirror(0.7, off, 0.3);
                specular_factor(n, l, v, shininess as f32) as f64
            };
            let (mut lo, mut hi) = (0.0, 4.0 * predicted);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if at(mid) > 0.5 { lo = mid } else { hi = mid }
            }
            let measured = 0.5 * (lo + hi);
            assert!(
                (measured / predicted - 1.0).abs() < 2e-3,
                "shininess {shininess}: δ½ {measured:e} vs predicted {predicted:e}"
            );
            assert!(at(0.0) > 0.999, "shininess {shininess}: peak {}", at(0.0));
        }
    }

    #[test]
    fn specular_is_finite_for_degenerate_geometry() {
        // Light tangent to the surface, light along the normal, viewer opposite the mirror ray,
        // viewer tangent: each gives a finite factor in [0, 1].
        let n = Vec3::Z;
        let cases = [
            (Vec3::X, Vec3::Z),
            (Vec3::Z, Vec3::Z),
            (Vec3::Z, -Vec3::Z),
            (at_angle(30.0), Vec3::Y),
            (at_angle(89.999), at_angle(-89.999)),
        ];
        for (l, v) in cases {
            for shininess in [0.0, 0.5, 1.0, 1e7] {
                let f = specular_factor(n, l, v, shininess);
                assert!((0.0..=1.0).contains(&f), "{l} {v} {shininess}: {f}");
            }
        }
        // Tangent light: N·L = 0 is unlit, so no highlight even on the mirror ray.
        assert_eq!(specular_factor(n, Vec3::X, -Vec3::X, 1.0), 0.0);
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
