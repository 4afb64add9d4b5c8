//! The lecture's four types of light, as data, and what each delivers at a surface point.
//!
//! Every light gives the Phong terms of [`phong`](super::phong) one or more *incidences*: a unit
//! light vector L towards it and an intensity that scales its diffuse and specular terms.
//!
//! ```text
//! directional  L = −normalize(direction)                 the same everywhere: nothing to compute
//! point        L = normalize(pos − p), d = |pos − p|,    intensity = 1 / (c + l·d + q·d²)
//! spot         as point, times smoothstep(cos outer, cos inner, −L·axis)
//! area         N fixed samples sᵢ of the rectangle, each a point light of weight 1/N
//!              times its emission cosine max(n·(−Lᵢ), 0); one-sided, towards its normal
//! ```
//!
//! The ambient term (lightColour · ambientStrength, "light bouncing off other objects") is added
//! once per light and is neither attenuated nor cut by a spot's cone. The contributions of several
//! lights are summed.

use glam::{Vec2, Vec3};

use super::blinn::SpecularModel;
use super::phong::{PhongTerms, TermColours, diffuse_factor};
use crate::scene::Material;
pub use crate::scene::light::{Attenuation, Light, LightKind};

impl Attenuation {
    /// The factor at distance `distance`. A denominator of 0 (c = 0 at the light itself) is
    /// taken as 10⁻⁶, so the value stays finite.
    pub fn factor(&self, distance: f32) -> f32 {
        let denominator = self.constant + distance * (self.linear + distance * self.quadratic);
        1.0 / denominator.max(1e-6)
    }
}

impl Light {
    /// The per-frame form of this light; an area light is sampled at `area_samples` points
    /// (at least 1). Call [`validate`](Light::validate) first.
    pub fn prepare(&self, area_samples: u32) -> PreparedLight {
        let source = match self.kind {
            LightKind::Directional { direction } => Source::Directional {
                to_light: -crate::scene::unit(direction),
            },
            LightKind::Point {
                position,
                attenuation,
            } => Source::Point {
                position,
                attenuation,
            },
            LightKind::Spot {
                position,
                direction,
                inner_deg,
                outer_deg,
                attenuation,
            } => Source::Spot {
                position,
                axis: crate::scene::unit(direction),
                cos_inner: inner_deg.to_radians().cos(),
                cos_outer: outer_deg.to_radians().cos(),
                attenuation,
            },
            LightKind::Area {
                position,
                normal,
                size,
                attenuation,
            } => Source::Area {
                samples: area_sample_points(position, normal, size, area_samples),
                normal: normal.normalize(),
                attenuation,
            },
        };
        PreparedLight {
            colour: self.colour,
            source,
        }
    }
}

/// L and how strongly it lights: one direction a light arrives from at a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Incidence {
    /// L, the unit vector from the point towards the light (or one sample of it).
    pub to_light: Vec3,
    /// The factor on this incidence's diffuse and specular terms.
    pub intensity: f32,
}

/// A light ready for shading: unit vectors, cone cosines and area samples computed once per frame.
#[derive(Clone, Debug, PartialEq)]
pub struct PreparedLight {
    /// lightColour (decoded to linear light if the frame shades in linear light).
    pub colour: Vec3,
    source: Source,
}

#[derive(Clone, Debug, PartialEq)]
enum Source {
    Directional {
        to_light: Vec3,
    },
    Point {
        position: Vec3,
        attenuation: Attenuation,
    },
    Spot {
        position: Vec3,
        axis: Vec3,
        cos_inner: f32,
        cos_outer: f32,
        attenuation: Attenuation,
    },
    Area {
        samples: Vec<Vec3>,
        normal: Vec3,
        attenuation: Attenuation,
    },
}

impl PreparedLight {
    /// Calls `visit` with each incidence of this light at `point`: one for directional, point and
    /// spot lights, one per sample for an area light. Incidences of zero intensity are skipped.
    pub fn for_each_incidence(&self, point: Vec3, mut visit: impl FnMut(Incidence)) {
        match &self.source {
            // The lecture's point: L is the same everywhere, so it was computed once, in prepare.
            Source::Directional { to_light } => visit(Incidence {
                to_light: *to_light,
                intensity: 1.0,
            }),
            Source::Point {
                position,
                attenuation,
            } => {
                if let Some((to_light, distance)) = towards(*position, point) {
                    visit(Incidence {
                        to_light,
                        intensity: attenuation.factor(distance),
                    });
                }
            }
            Source::Spot {
                position,
                axis,
                cos_inner,
                cos_outer,
                attenuation,
            } => {
                if let Some((to_light, distance)) = towards(*position, point) {
                    let cone = spot_cone(-to_light.dot(*axis), *cos_inner, *cos_outer);
                    if cone > 0.0 {
                        visit(Incidence {
                            to_light,
                            intensity: cone * attenuation.factor(distance),
                        });
                    }
                }
            }
            Source::Area {
                samples,
                normal,
                attenuation,
            } => {
                let weight = 1.0 / samples.len() as f32;
                for &sample in samples {
                    let Some((to_light, distance)) = towards(sample, point) else {
                        continue;
                    };
                    let emission = (-to_light).dot(*normal);
                    if emission > 0.0 {
                        visit(Incidence {
                            to_light,
                            intensity: weight * emission * attenuation.factor(distance),
                        });
                    }
                }
            }
        }
    }

    /// The diffuse and specular factors this light gives a point with unit normal `normal` seen
    /// from `to_viewer`, each summed over the light's incidences with their intensities (the
    /// specular one only when `specular` is on: the material has a specular strength).
    #[inline]
    pub fn factors(
        &self,
        specular_model: SpecularModel,
        shininess: f32,
        specular: bool,
        point: Vec3,
        normal: Vec3,
        to_viewer: Vec3,
    ) -> (f32, f32) {
        let (mut diffuse_sum, mut specular_sum) = (0.0, 0.0);
        self.for_each_incidence(point, |incidence| {
            diffuse_sum += diffuse_factor(normal, incidence.to_light) * incidence.intensity;
            if specular {
                specular_sum +=
                    specular_model.factor(normal, incidence.to_light, to_viewer, shininess)
                        * incidence.intensity;
            }
        });
        (diffuse_sum, specular_sum)
    }

    /// The Phong terms this light gives a point with unit normal `normal` seen from `to_viewer`,
    /// with the material's strengths (its colour is applied later, by
    /// [`PhongTerms::frag_colour`]): [`TermColours::terms`] of this light's [`factors`](Self::factors).
    pub fn terms(
        &self,
        material: &Material,
        specular_model: SpecularModel,
        point: Vec3,
        normal: Vec3,
        to_viewer: Vec3,
    ) -> PhongTerms {
        let (diffuse, specular) = self.factors(
            specular_model,
            material.shininess,
            material.specular > 0.0,
            point,
            normal,
            to_viewer,
        );
        self.term_colours(material).terms(diffuse, specular)
    }

    /// lightColour times the material's strengths: this light's per-frame [`TermColours`].
    pub fn term_colours(&self, material: &Material) -> TermColours {
        TermColours::new(
            self.colour,
            material.ambient,
            material.diffuse,
            material.specular,
        )
    }
}

/// The terms of several lights at one point, summed term by term; `colours` holds each light's
/// [`TermColours`] for `material` (computed once per frame), in the order of `lights`.
#[inline]
pub fn sum_terms(
    lights: &[PreparedLight],
    colours: &[TermColours],
    material: &Material,
    specular_model: SpecularModel,
    point: Vec3,
    normal: Vec3,
    to_viewer: Vec3,
) -> PhongTerms {
    let specular = material.specular > 0.0;
    lights
        .iter()
        .zip(colours)
        .fold(PhongTerms::ZERO, |sum, (light, colours)| {
            let (diffuse, specular) = light.factors(
                specular_model,
                material.shininess,
                specular,
                point,
                normal,
                to_viewer,
            );
            sum.plus(colours.terms(diffuse, specular))
        })
}

/// The unit vector from `point` to `source` and the distance; `None` when they coincide.
fn towards(source: Vec3, point: Vec3) -> Option<(Vec3, f32)> {
    let offset = source - point;
    let distance = offset.length();
    if !distance.is_finite() && offset.is_finite() {
        // Farther than an f32 can square (a light at 1e20): the direction still is exact.
        return Some((crate::scene::unit(offset), f32::INFINITY));
    }
    (distance > 0.0).then(|| (offset / distance, distance))
}

/// A spot's cone factor for cos θ = −L·axis: 1 inside the inner cone, 0 outside the outer one,
/// smoothstep in cos θ between (monotone, and flat at both edges so no ring shows). Equal cones
/// are a hard edge.
pub fn spot_cone(cos_theta: f32, cos_inner: f32, cos_outer: f32) -> f32 {
    if cos_theta >= cos_inner {
        return 1.0;
    }
    if cos_theta <= cos_outer {
        return 0.0;
    }
    let t = (cos_theta - cos_outer) / (cos_inner - cos_outer);
    t * t * (3.0 - 2.0 * t)
}

/// The rectangle's two in-plane unit axes (width, height) for a unit `normal`: width runs along
/// normalize(+z × normal) — horizontal for a panel standing up — or along +x when the normal is
/// vertical; height along normal × width.
pub fn area_axes(normal: Vec3) -> (Vec3, Vec3) {
    let n = normal.normalize();
    let width = Vec3::Z.cross(n).try_normalize().unwrap_or(Vec3::X);
    (width, n.cross(width))
}

/// `count` (at least 1) fixed sample points of the rectangle: the R2 low-discrepancy sequence
/// (Roberts, 2018), started at the centre. Deterministic, evenly spread for every count (a grid
/// would need a count that factors), and the first sample is the centre itself.
pub fn area_sample_points(centre: Vec3, normal: Vec3, size: Vec2, count: u32) -> Vec<Vec3> {
    // 1/g and 1/g² for the plastic number g, the real root of x³ = x + 1.
    const G: f64 = 1.324_717_957_244_746;
    let (a1, a2) = (1.0 / G, 1.0 / (G * G));
    let (width, height) = area_axes(normal);
    (0..count.max(1))
        .map(|i| {
            let u = (0.5 + a1 * i as f64).fract() as f32 - 0.5;
            let v = (0.5 + a2 * i as f64).fract() as f32 - 0.5;
            centre + u * size.x * width + v * size.y * height
        })
        .collect()
}

#[cfg(test)]
#[path = "lights_tests.rs"]
mod tests;
