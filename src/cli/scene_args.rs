//! The scene and lighting flags every figure shares, and their translation into a [`Scene`].

use clap::Args;
use glam::Vec3;
use phong_figures::geometry::terrain::TerrainPreset;
use phong_figures::object::MeshKind;
use phong_figures::output::PngCompression;
use phong_figures::scene::ObjectKind;
use phong_figures::shading::ToneMap;
use phong_figures::shading::blinn::SpecularModel;
use phong_figures::shading::lights::Light;
use phong_figures::transform::NormalTransform;
use phong_figures::{Background, DirectionalLight, Material, Scene, ShadingMode};

/// The scene and lighting flags shared by every figure.
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// How colour is computed across each triangle.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "phong")]
    pub shading: Vec<ShadingMode>,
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
    /// The specular exponent: higher is a smaller, sharper highlight (0 gives a uniform specular
    /// term wherever the surface is lit).
    #[arg(long, value_delimiter = ',', default_value = "32", value_parser = parse_values, allow_hyphen_values = true)]
    pub shininess: Vec<Values>,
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
    /// Values above 1: clamp (the lecture's shader) or reinhard (compressed so the brightest
    /// possible value is white and nothing clips).
    #[arg(long, value_enum, default_value_t = ToneMap::Clamp)]
    pub tone: ToneMap,
    /// PNG compression: fast (drafts), balanced, best (smallest files).
    #[arg(long, value_enum, default_value_t = PngCompression::Balanced)]
    pub png: PngCompression,
    /// A light, repeatable, contributions summed (replaces --light-dir/--light-colour):
    /// directional:dir=X,Y,Z | point:pos=X,Y,Z[:atten=C,L,Q] |
    /// spot:pos=X,Y,Z:dir=X,Y,Z[:cone=INNER,OUTER][:atten=C,L,Q] |
    /// area:pos=X,Y,Z:normal=X,Y,Z:size=W,H[:atten=C,L,Q], each with [:colour=R,G,B];
    /// defaults atten=1,0.09,0.032 (1/(c + l·d + q·d²)), cone=12.5,17.5 degrees.
    #[arg(long = "light", value_name = "KIND:KEY=VALUE:...", value_parser = parse_light, allow_hyphen_values = true)]
    pub lights: Vec<Light>,
    /// Sample points per area light (a fixed pattern: fewer is faster and noisier).
    #[arg(long, default_value_t = phong_figures::scene::DEFAULT_AREA_SAMPLES, allow_hyphen_values = true)]
    pub area_samples: u32,
    /// The specular term: phong (max(V·R, 0)^s) or blinn (max(N·H, 0)^s, H = normalize(L + V);
    /// an exponent about 4× Phong's gives a similar highlight).
    #[arg(long, value_enum, value_delimiter = ',', default_value = "phong")]
    pub specular_model: Vec<SpecularModel>,
    /// What to draw: the unit sphere, an ellipsoid (the sphere scaled by --scale) or a terrain.
    #[arg(long, value_enum, default_value_t = ObjectKind::Sphere)]
    pub object: ObjectKind,
    /// The ellipsoid's scale sx,sy,sz (its model matrix); drawn divided by max(sx, sy) to fit.
    /// Also the cube's and the cylinder's model matrix [default: 2,1,0.5 for the ellipsoid,
    /// 1,1,1 for the cube and the cylinder].
    #[arg(long, value_name = "SX,SY,SZ", value_parser = parse_triple, allow_hyphen_values = true)]
    pub scale: Option<Vec3>,
    /// How the ellipsoid's normals are transformed: correct (the normal matrix,
    /// mat3(transpose(inverse(model)))) or naive (the model matrix).
    #[arg(long, value_enum, value_delimiter = ',', default_value = "correct")]
    pub normal_transform: Vec<NormalTransform>,
    /// The terrain: hills (h = Σ aₖ·exp(−|p − cₖ|²/(2σₖ²)), 6 Gaussians placed by the seed),
    /// waves (h = 0.15·sin(1.5πx)·sin(1.5πy)) or crater (h = 0.25·exp(−((r² − 0.3025)/0.12)²)
    /// − 0.35·exp(−r²/0.12)), over [−1, 1]².
    #[arg(long, value_enum, default_value_t = TerrainPreset::Hills)]
    pub terrain: TerrainPreset,
    /// The seed of the hills terrain.
    #[arg(long, default_value_t = 1)]
    pub terrain_seed: u64,
    /// The sun's azimuth in degrees, clockwise from north (up the image); 315 is north-west.
    /// Sets the directional light; the terrain's default light [default: 315].
    #[arg(long, allow_hyphen_values = true)]
    pub sun_azimuth: Option<f32>,
    /// The sun's altitude above the horizon in degrees, (0, 90] [default: 45].
    #[arg(long, allow_hyphen_values = true)]
    pub sun_altitude: Option<f32>,
    /// The camera's elevation above the horizon in degrees, (0, 90]: 90 looks straight down (the
    /// map); lower values give an oblique orthographic view where hills hide valleys. The light
    /// stays fixed in the world [default: 90; 30 for the cube and the cylinder].
    #[arg(long, allow_hyphen_values = true)]
    pub elevation: Option<f32>,
    /// The camera's azimuth in degrees, as the sun's: where the camera stands, clockwise from
    /// north (+y); 180 looks from the south, so north is up the image [default: 180; 35 for the
    /// cube and the cylinder].
    #[arg(long, allow_hyphen_values = true)]
    pub azimuth: Option<f32>,
    /// Where the vertices go: uniform, or adaptive (where the shading changes fastest, same
    /// --vertices budget).
    #[arg(long, value_enum, default_value_t = MeshKind::Uniform)]
    pub mesh: MeshKind,
    /// Split vertex normals where faces meet at more than DEG degrees, in [0, 180] (each side
    /// keeps its own normal: the fix for the cube's and the cylinder's edges); by default every
    /// vertex averages all its faces, as the lecture says.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub crease: Option<f32>,
}

fn parse_light(text: &str) -> Result<Light, String> {
    text.parse()
}

/// The numbers one `--shininess` item stands for: `32`, or a range such as `1..1024`.
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f32>);

fn parse_values(text: &str) -> Result<Values, String> {
    phong_figures::figure::sweep::parse_item(text).map(Values)
}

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
            lights: self.lights.clone(),
            specular_model: self.specular_model.first().copied().unwrap_or_default(),
            area_samples: self.area_samples,
            object,
            mesh: self.mesh,
            view: phong_figures::scene::given_view(&object, self.elevation, self.azimuth),
            crease: self.crease,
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

pub fn parse_background(text: &str) -> Result<Background, String> {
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
