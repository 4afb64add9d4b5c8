//! The general lighting path: several lights of any kind, summed, with either specular model.
//!
//! [`Shader`](super::Shader) keeps its fast path for the lecture's case, one directional light and
//! Phong's specular term, where L is computed once per frame; the case is recognised from the
//! lights themselves, so `--light-dir d` and `--light directional:dir=d` are the same light and
//! give the same bytes. Every other scene is shaded here: each light's diffuse and specular
//! factors at the point (L computed per vertex or per pixel for point, spot and area lights, not
//! at all for directional ones), turned into its terms by the one Phong sum
//! ([`TermColours::terms`]) with the per-frame colours hoisted, summed term by term, then
//! fragColour = objectColour · (ambient + diffuse + specular).

use glam::Vec3;

use super::blinn::SpecularModel;
use super::lights::{Light, LightKind, PreparedLight, sum_terms};
use super::phong::TermColours;
use crate::scene::{Material, Scene};

/// The lights of a frame, prepared once, with the material they light.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneLights {
    /// Every light, its colour in the frame's colour space.
    pub lights: Vec<PreparedLight>,
    /// The material's strengths and shininess (its colour is `object_colour`).
    pub material: Material,
    /// objectColour in the frame's colour space.
    pub object_colour: Vec3,
    /// Reflection vector (Phong) or halfway vector (Blinn–Phong).
    pub specular_model: SpecularModel,
    /// Whether any light has a position (then L depends on the surface point).
    pub positioned: bool,
    /// Each light's colour times the material's strengths, in the order of `lights`.
    term_colours: Vec<TermColours>,
}

impl SceneLights {
    /// The scene's lights, or `None` when the shader's single-directional-light Phong fast path
    /// covers it ([`single_directional`]). `decode` turns a stored colour into the frame's colour
    /// space.
    pub fn of(scene: &Scene, decode: impl Fn(Vec3) -> Vec3) -> Option<SceneLights> {
        if single_directional(scene).is_some() {
            return None;
        }
        let lights = effective_lights(scene);
        let positioned = lights
            .iter()
            .any(|l| !matches!(l.kind, LightKind::Directional { .. }));
        let lights: Vec<PreparedLight> = lights
            .iter()
            .map(|light| {
                let mut prepared = light.prepare(scene.area_samples);
                prepared.colour = decode(prepared.colour);
                prepared
            })
            .collect();
        let term_colours = lights
            .iter()
            .map(|l| l.term_colours(&scene.material))
            .collect();
        Some(SceneLights {
            lights,
            material: scene.material,
            object_colour: decode(scene.material.colour),
            specular_model: scene.specular_model,
            positioned,
            term_colours,
        })
    }

    /// fragColour at `position` with unit normal `normal` seen along `to_viewer`, before clamping.
    #[inline]
    pub fn shade(&self, position: Vec3, normal: Vec3, to_viewer: Vec3) -> Vec3 {
        sum_terms(
            &self.lights,
            &self.term_colours,
            &self.material,
            self.specular_model,
            position,
            normal,
            to_viewer,
        )
        .frag_colour(self.object_colour)
    }

    /// The sum of the lights' colours: the brightest light any point can receive from them, for
    /// the tone map's white point (an attenuation constant below 1 could exceed it; clamped then).
    pub fn total_colour(&self) -> Vec3 {
        self.lights.iter().map(|l| l.colour).sum()
    }
}

/// The lights a scene is lit by: its `lights`, or, when there are none, the one directional light
/// of the single-light flags (`--light-dir`, `--light-colour`).
pub fn effective_lights(scene: &Scene) -> Vec<Light> {
    if scene.lights.is_empty() {
        vec![Light {
            colour: scene.light.colour,
            ..Light::directional(scene.light.direction)
        }]
    } else {
        scene.lights.clone()
    }
}

/// The one light of the lecture's case, when the scene is lit by exactly one directional light
/// with Phong's specular term (however it was spelled: the single-light flags or one `--light`).
pub fn single_directional(scene: &Scene) -> Option<Light> {
    if scene.specular_model != SpecularModel::Phong {
        return None;
    }
    match effective_lights(scene).as_slice() {
        [
            light @ Light {
                kind: LightKind::Directional { .. },
                ..
            },
        ] => Some(*light),
        _ => None,
    }
}
