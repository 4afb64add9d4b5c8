//! The scene and lighting flags every figure shares, and their translation into a [`Scene`].

use clap::{Args, ValueEnum};
use glam::Vec3;
use phong_figures::output::PngCompression;
use phong_figures::{Background, DirectionalLight, Material, Scene, ShadingMode};

/// The scene and lighting flags shared by every figure.
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// How colour is computed across each triangle.
    #[arg(long, value_enum, default_value_t = Shading::Phong)]
    pub shading: Shading,
    /// Image width and height in pixels; the sphere's silhouette has radius 0.45·size.
    #[arg(long, default_value_t = 512, allow_hyphen_values = true)]
    pub size: u32,
    /// Approximate number of mesh vertices on the visible hemisphere (at least 5).
    #[arg(long, default_value_t = 400, allow_hyphen_values = true)]
    pub vertices: u32,
    /// The direction the light travels, x,y,z (x right, y up, z towards the viewer).
    #[arg(long, value_name = "X,Y,Z", default_value = "1,-1,-1", value_parser = parse_triple, allow_hyphen_values = true)]
    pub light_dir: Vec3,
    /// The light's colour r,g,b.
    #[arg(long, visible_alias = "light-color", value_name = "R,G,B", default_value = "1,1,1", value_parser = parse_triple, allow_hyphen_values = true)]
    pub light_colour: Vec3,
    /// The object's colour r,g,b.
    #[arg(long, visible_alias = "color", value_name = "R,G,B", default_value = "1,0.5,0.31", value_parser = parse_triple, allow_hyphen_values = true)]
    pub colour: Vec3,
    /// ambientStrength.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub ambient: f32,
    /// diffuseStrength.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub diffuse: f32,
    /// specularStrength.
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub specular: f32,
    /// The specular exponent (0 gives a uniform specular term wherever the surface is lit).
    #[arg(long, default_value_t = 32.0, allow_hyphen_values = true)]
    pub shininess: f32,
    /// The viewer's position x,y,z (outside the sphere) [default: at infinity along +z].
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_triple, allow_hyphen_values = true)]
    pub viewer: Option<Vec3>,
    /// Background: an r,g,b colour or 'transparent'.
    #[arg(long, value_name = "R,G,B|transparent", default_value = "1,1,1", value_parser = parse_background, allow_hyphen_values = true)]
    pub background: Background,
    /// Resolution recorded in the PNG (pHYs), in dots per inch.
    #[arg(long, default_value_t = 300.0, allow_hyphen_values = true)]
    pub dpi: f32,
    /// Light in linear space: read colours as sRGB, decode, light, encode back to sRGB.
    #[arg(long)]
    pub linear: bool,
    /// PNG compression: fast (drafts), balanced, best (smallest files).
    #[arg(long, value_enum, default_value_t = Png::Balanced)]
    pub png: Png,
}

/// `--shading`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Shading {
    /// One colour per triangle, from its face normal.
    Flat,
    /// Lit at the vertices, colour interpolated.
    Gouraud,
    /// Normals interpolated, lit per pixel.
    Phong,
    /// The exact sphere normal per pixel (the reference).
    Analytic,
}

/// `--png`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Png {
    /// Quick to write, larger file.
    Fast,
    /// The default.
    Balanced,
    /// Smallest file, slowest.
    Best,
}

impl From<Png> for PngCompression {
    fn from(png: Png) -> Self {
        match png {
            Png::Fast => PngCompression::Fast,
            Png::Balanced => PngCompression::Balanced,
            Png::Best => PngCompression::Best,
        }
    }
}

impl From<Shading> for ShadingMode {
    fn from(shading: Shading) -> Self {
        match shading {
            Shading::Flat => ShadingMode::Flat,
            Shading::Gouraud => ShadingMode::Gouraud,
            Shading::Phong => ShadingMode::Phong,
            Shading::Analytic => ShadingMode::Analytic,
        }
    }
}

impl SceneArgs {
    /// The scene these flags describe (not yet validated).
    pub fn to_scene(&self) -> Scene {
        Scene {
            size: self.size,
            vertices: self.vertices,
            shading: self.shading.into(),
            light: DirectionalLight {
                direction: self.light_dir,
                colour: self.light_colour,
            },
            material: Material {
                colour: self.colour,
                ambient: self.ambient,
                diffuse: self.diffuse,
                specular: self.specular,
                shininess: self.shininess,
            },
            viewer: self.viewer,
            background: self.background,
            dpi: self.dpi,
            linear: self.linear,
        }
    }
}

/// Parses `x,y,z` (three finite-or-not numbers; range checks belong to [`Scene::validate`]).
pub fn parse_triple(text: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let numbers: Option<Vec<f32>> = parts.iter().map(|p| p.parse().ok()).collect();
    match numbers.as_deref() {
        Some(&[x, y, z]) => Ok(Vec3::new(x, y, z)),
        _ => Err("expected three comma-separated numbers, like 1,-1,-1".into()),
    }
}

fn parse_background(text: &str) -> Result<Background, String> {
    if text.eq_ignore_ascii_case("transparent") {
        Ok(Background::Transparent)
    } else {
        parse_triple(text)
            .map(Background::Colour)
            .map_err(|_| "expected r,g,b (each in [0, 1]) or 'transparent'".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Cli, Command};
    use clap::Parser;

    #[test]
    fn defaults_are_the_library_defaults() {
        let cli = Cli::try_parse_from(["phong-figures", "render"]).unwrap();
        let Command::Render(args) = cli.command else {
            panic!("expected render")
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
                panic!("expected render")
            };
            assert_eq!(args.scene.light_dir, Vec3::splat(-1.0));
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
