//! `--print-scene`: the effective [`Config`] written back as a scene file.

use clap::ValueEnum;
use phong_figures::Background;
use phong_figures::Object;
use phong_figures::figure::NormalKind;

use super::config::Config;
use super::scene_file::{OneOrMany, SceneFile, TripleOr, widen, widen3};

impl Config {
    /// The full effective settings as a scene file.
    pub fn to_file(&self) -> SceneFile {
        let s = &self.scene;
        let m = &s.material;
        SceneFile {
            shading: Some(OneOrMany::from_vec(
                self.shadings.iter().map(|m| m.name().to_string()).collect(),
            )),
            size: Some(s.size),
            vertices: Some(s.vertices),
            light_dir: Some(widen3(s.light.direction)),
            light_colour: Some(widen3(s.light.colour)),
            colour: Some(widen3(m.colour)),
            ambient: Some(widen(m.ambient)),
            diffuse: Some(widen(m.diffuse)),
            specular: Some(widen(m.specular)),
            shininess: Some(OneOrMany::from_vec(
                self.shininess.iter().copied().map(widen).collect(),
            )),
            viewer: Some(s.viewer.map_or(TripleOr::Word("infinity".into()), |v| {
                TripleOr::Triple(widen3(v))
            })),
            background: Some(match s.background {
                Background::Colour(c) => TripleOr::Triple(widen3(c)),
                Background::Transparent => TripleOr::Word("transparent".into()),
            }),
            dpi: Some(widen(s.dpi)),
            linear: Some(s.linear),
            tone: Some(s.tone.name().to_string()),
            png: Some(flag_word(self.png)),
            wireframe: Some(self.overlays.wireframe),
            normals: Some(
                self.overlays
                    .normals
                    .map_or("none", NormalKind::name)
                    .to_string(),
            ),
            light_arrow: Some(self.overlays.light_arrow),
            width_cm: self.width_cm.map(widen),
            columns: Some(self.columns),
            caption_pt: Some(widen(self.caption_pt)),
            sweep: self.sweep.as_ref().map(|(p, v)| {
                let values: Vec<String> = v.iter().map(f32::to_string).collect();
                format!("{}={}", p.name(), values.join(","))
            }),
            // Always a list, empty for the single-light flags' directional light.
            light: Some(OneOrMany::Many(
                s.lights.iter().map(|l| l.to_string()).collect(),
            )),
            area_samples: Some(s.area_samples),
            specular_model: Some(OneOrMany::from_vec(
                self.specular_models
                    .iter()
                    .map(|m| m.name().to_string())
                    .collect(),
            )),
            object: Some(s.object.name().to_string()),
            scale: match s.object {
                Object::Ellipsoid { scale, .. }
                | Object::Cube { scale }
                | Object::Cylinder { scale } => Some(widen3(scale)),
                _ => None,
            },
            normal_transform: match s.object {
                Object::Ellipsoid { .. } => Some(OneOrMany::from_vec(
                    self.normal_transforms
                        .iter()
                        .map(|&n| flag_word(n))
                        .collect(),
                )),
                _ => None,
            },
            terrain: match s.object {
                Object::Terrain { preset, .. } => Some(preset.name().to_string()),
                _ => None,
            },
            terrain_seed: match s.object {
                Object::Terrain { seed, .. } => Some(seed),
                _ => None,
            },
            // The sun is written as the light-dir it set.
            sun_azimuth: None,
            sun_altitude: None,
            mesh: Some(s.mesh.name().to_string()),
            elevation: Some(s.view().elevation as f64),
            azimuth: Some(s.view().azimuth as f64),
            // Empty for none, so every flag has its key.
            title: Some(self.title.clone().unwrap_or_default()),
            caption: Some(self.caption.clone().unwrap_or_default()),
            panel: (!self.panels.is_empty()).then(|| self.panels.clone()),
            crease: s.crease.map(f64::from),
        }
    }
}

/// The flag's word for a value, as clap names it.
fn flag_word<E: ValueEnum>(value: E) -> String {
    value
        .to_possible_value()
        .expect("no value is skipped")
        .get_name()
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_figures::NormalTransform;
    use phong_figures::output::PngCompression;

    #[test]
    fn flag_words_are_the_flags_values() {
        assert_eq!(flag_word(NormalTransform::NormalMatrix), "correct");
        assert_eq!(flag_word(NormalTransform::Naive), "naive");
        assert_eq!(flag_word(PngCompression::Balanced), "balanced");
    }
}
