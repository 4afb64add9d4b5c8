//! The scene and lighting flags every figure shares, and their translation into a [`Scene`].

use phong_figures::{DirectionalLight, Material, Scene, ShadingMode};

pub use super::params::SceneArgs;

impl SceneArgs {
    /// Every `--shading` mode given, in order.
    pub fn shadings(&self) -> Vec<ShadingMode> {
        self.shading.clone()
    }

    /// Every `--shininess` value given, ranges expanded, in order.
    pub fn shininess_values(&self) -> Vec<f32> {
        self.shininess
            .iter()
            .flat_map(|v| v.0.iter().copied())
            .collect()
    }

    /// The scene these flags describe (not yet validated). Where a list was given, the scene
    /// takes its first value.
    pub fn to_scene(&self) -> Scene {
        let object = self.object.object(
            self.scale,
            self.normal_transform.first().copied().unwrap_or_default(),
            self.terrain,
            self.terrain_seed,
        );
        Scene {
            size: self.size,
            vertices: self.vertices,
            shading: self.shadings().first().copied().unwrap_or_default(),
            light: DirectionalLight {
                direction: self.light_dir,
                colour: self.light_colour,
            },
            material: Material {
                colour: self.colour,
                ambient: self.ambient,
                diffuse: self.diffuse,
                specular: self.specular,
                shininess: self.shininess_values().first().copied().unwrap_or(32.0),
            },
            viewer: self.viewer,
            background: self.background,
            dpi: self.dpi,
            linear: self.linear,
            tone: self.tone,
            lights: self.light.clone(),
            specular_model: self.specular_model.first().copied().unwrap_or_default(),
            area_samples: self.area_samples,
            object,
            mesh: self.mesh,
            view: phong_figures::scene::given_view(&object, self.elevation, self.azimuth),
            crease: self.crease,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::params::{parse_background, parse_triple};
    use crate::cli::{Cli, Command};
    use clap::Parser;
    use phong_figures::Background;

    #[test]
    fn defaults_are_the_library_defaults() {
        let cli = Cli::try_parse_from(["phong-figures", "render"]).unwrap();
        let Command::Render(args) = cli.command else {
            panic!("not render")
        };
        assert_eq!(args.scene.to_scene(), Scene::default());
    }

    #[test]
    fn negative_triples_parse_with_and_without_equals() {
        for argv in [
            vec!["phong-figures", "render", "--light-dir", "-1,-1,-1"],
            vec!["phong-figures", "render", "--light-dir=-1,-1,-1"],
        ] {
            let Command::Render(args) = Cli::try_parse_from(argv).unwrap().command else {
                panic!("not render")
            };
            assert_eq!(args.scene.light_dir, glam::Vec3::splat(-1.0));
        }
    }

    #[test]
    fn malformed_triples_are_refused() {
        for bad in ["1,2", "1,2,3,4", "a,b,c", ""] {
            assert!(parse_triple(bad).is_err(), "{bad:?}");
        }
        assert_eq!(parse_background("Transparent"), Ok(Background::Transparent));
    }
}
