//! The one list of parameters: every scene-file key is declared once, in [`parameters!`]'s table
//! below, with its flag (name, type, default, help, check: clap's attributes) and the type its
//! scene-file key is read as. From that one declaration come the clap flag groups
//! ([`SceneArgs`], [`OverlayArgs`], [`LayoutArgs`]), the scene-file struct [`SceneFile`] (so
//! every flag is a key of the same name, `--panel` keys included, and `--print-scene` writes
//! them), [`SceneFile::taken`] (which value of each key counts: a panel's over the flag over the file's), the keys by
//! marker (`@figure`, `@panels`, `@repeat`) and the list the tests check against `--help` and
//! `--print-scene`. What each parameter does to the scene is its use: `Config::build` and
//! `Config::to_file` (`--print-scene`). docs/design.md explains the choice.

use clap::Args;
use glam::Vec3;
use phong_figures::Light;
use phong_figures::MeshKind;
use phong_figures::NormalTransform;
use phong_figures::SpecularModel;
use phong_figures::ToneMap;
use phong_figures::figure::NormalKind;
use phong_figures::output::PngCompression;
use phong_figures::scene::{ObjectKind, TerrainPreset};
use phong_figures::{Background, ShadingMode};
use serde::{Deserialize, Serialize};

/// Declares the flag groups and the scene file from one table. Each entry is a flag's doc
/// comment and `#[arg]` attributes, an optional marker, `name: FlagType`, then `file KeyType`
/// (with `serde(...)` attributes for the key where it needs them). The markers: `@figure`, the
/// key is the whole figure's (not a panel's); `@panels`, a list whose values are one panel each
/// (at most `MAX_VALUES`); `@repeat`, a key a `--panel` may give more than once (its values
/// collected into a list). `file_only` lists the keys whose flags are one subcommand's own
/// (`render --caption`, `sweep --sweep`, `compare --panel`).
macro_rules! parameters {
    (
        $(
            $(#[$group_attr:meta])*
            pub struct $group:ident {
                $(
                    $(#[$attr:meta])*
                    $(@$scope:ident)?
                    $name:ident: $flag:ty, file $key:ty $(, serde($($key_attr:tt)*))?;
                )*
            }
        )*
        file_only {
            $(
                $(#[$only_attr:meta])*
                $(@$only_scope:ident)?
                $only:ident: $only_key:ty;
            )*
        }
    ) => {
        $(
            $(#[$group_attr])*
            pub struct $group {
                $(
                    $(#[$attr])*
                    pub $name: $flag,
                )*
            }
        )*

        /// Every key a scene file (and a `--panel`) may hold; each is the flag of the same name.
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields, rename_all = "kebab-case")]
        pub struct SceneFile {
            $($(
                $(#[serde($($key_attr)*)])?
                pub $name: $key,
            )*)*
            $(
                $(#[$only_attr])*
                pub $only: $only_key,
            )*
        }

        impl SceneFile {
            /// Every key as `Config::build` takes it: a panel's key (`over`) first, else the
            /// file's where its flag was not given on the command line (`on_cli`, by clap id,
            /// which is the row's name). One line per row, so no key can be left out.
            pub fn taken(
                over: Option<&SceneFile>,
                file: &SceneFile,
                on_cli: impl Fn(&str) -> bool,
            ) -> SceneFile {
                SceneFile {
                    $($(
                        $name: over.and_then(|o| o.$name.clone()).or_else(|| {
                            (!on_cli(stringify!($name))).then(|| file.$name.clone()).flatten()
                        }),
                    )*)*
                    $(
                        $only: over.and_then(|o| o.$only.clone()).or_else(|| {
                            (!on_cli(stringify!($only))).then(|| file.$only.clone()).flatten()
                        }),
                    )*
                }
            }
        }

        /// Every marked key (as written in a file) with its marker: `("figure", "size")`.
        fn marked() -> Vec<(&'static str, String)> {
            [
                $($($((stringify!($scope), stringify!($name)),)?)*)*
                $($((stringify!($only_scope), stringify!($only)),)?)*
            ]
            .iter()
            .map(|&(marker, k): &(&'static str, &str)| (marker, k.replace('_', "-")))
            .collect()
        }

        /// Every scene-file key (as written in a file: `light-dir`), in the order
        /// `--print-scene` writes them.
        #[cfg(test)]
        pub fn keys() -> Vec<String> {
            [$($(stringify!($name),)*)* $(stringify!($only),)*]
                .iter()
                .map(|k| k.replace('_', "-"))
                .collect()
        }
    };
}

parameters! {
    /// The scene and lighting flags shared by every figure.
    #[derive(Args, Debug, Clone)]
    pub struct SceneArgs {
        /// How colour is computed across each triangle.
        #[arg(long, value_enum, value_delimiter = ',', default_value = "phong")]
        @panels shading: Vec<ShadingMode>, file Option<OneOrMany<String>>;
        /// Image width and height in pixels; the sphere's silhouette has radius 0.45·size.
        #[arg(long, default_value_t = 512, allow_hyphen_values = true)]
        @figure size: u32, file Option<u32>;
        /// Approximate number of mesh vertices on the visible hemisphere (at least 5).
        #[arg(long, default_value_t = 400, allow_hyphen_values = true)]
        vertices: u32, file Option<u32>;
        /// The direction the light travels, x,y,z (x right, y up, z towards the viewer).
        #[arg(long, value_name = "X,Y,Z", default_value = "1,-1,-1", value_parser = parse_triple, allow_hyphen_values = true)]
        light_dir: Vec3, file Option<[f64; 3]>, serde(default, deserialize_with = "exactly_three");
        /// The light's colour r,g,b, each ≥ 0 (above 1 is a light brighter than white: the sum is
        /// clipped, or tone-mapped with --tone).
        #[arg(long, visible_alias = "light-color", value_name = "R,G,B", default_value = "1,1,1", value_parser = parse_triple, allow_hyphen_values = true)]
        light_colour: Vec3, file Option<[f64; 3]>, serde(default, deserialize_with = "exactly_three");
        /// The object's colour r,g,b, each ≥ 0 (a reflectance; above 1 reflects more than arrives).
        #[arg(long, visible_alias = "color", value_name = "R,G,B", default_value = "1,0.5,0.31", value_parser = parse_triple, allow_hyphen_values = true)]
        colour: Vec3, file Option<[f64; 3]>, serde(default, deserialize_with = "exactly_three");
        /// ambientStrength.
        #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
        ambient: f32, file Option<f64>;
        /// diffuseStrength.
        #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
        diffuse: f32, file Option<f64>;
        /// specularStrength.
        #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
        specular: f32, file Option<f64>;
        /// The specular exponent: higher is a smaller, sharper highlight (0 gives a uniform specular
        /// term wherever the surface is lit).
        #[arg(long, value_delimiter = ',', default_value = "32", value_parser = parse_values, allow_hyphen_values = true)]
        @panels shininess: Vec<Values>, file Option<OneOrMany<f64>>;
        /// The viewer's position x,y,z (outside the sphere) [default: at infinity along +z].
        #[arg(long, value_name = "X,Y,Z", value_parser = parse_triple, allow_hyphen_values = true)]
        viewer: Option<Vec3>, file Option<TripleOr>;
        /// Background: an r,g,b colour or 'transparent'.
        #[arg(long, value_name = "R,G,B|transparent", default_value = "1,1,1", value_parser = parse_background, allow_hyphen_values = true)]
        background: Background, file Option<TripleOr>;
        /// Resolution recorded in the PNG (pHYs), in dots per inch.
        #[arg(long, default_value_t = 300.0, allow_hyphen_values = true)]
        @figure dpi: f32, file Option<f64>;
        /// Light in linear space: read colours as sRGB, decode, light, encode back to sRGB.
        #[arg(long)]
        linear: bool, file Option<bool>;
        /// Values above 1: clamp (the lecture's shader) or reinhard (compressed so the brightest
        /// possible value is white and nothing clips).
        #[arg(long, value_enum, default_value_t = ToneMap::Clamp)]
        tone: ToneMap, file Option<String>;
        /// PNG compression of a .png or .apng and of the per-pixel panels inside an .svg: fast
        /// (drafts), balanced, best (smallest files, slowest). A .pdf deflates its images at one
        /// level of its own and a .gif is LZW: neither reads it.
        #[arg(long, value_enum, default_value_t = PngCompression::Balanced)]
        @figure png: PngCompression, file Option<String>;
        /// A light, repeatable, contributions summed (replaces --light-dir/--light-colour):
        /// directional:dir=X,Y,Z | point:pos=X,Y,Z[:atten=C,L,Q] |
        /// spot:pos=X,Y,Z:dir=X,Y,Z[:cone=INNER,OUTER][:atten=C,L,Q] |
        /// area:pos=X,Y,Z:normal=X,Y,Z:size=W,H[:atten=C,L,Q], each with [:colour=R,G,B];
        /// defaults atten=1,0.09,0.032 (1/(c + l·d + q·d²)), cone=12.5,17.5 degrees.
        #[arg(long = "light", value_name = "KIND:KEY=VALUE:...", value_parser = parse_light, allow_hyphen_values = true)]
        @repeat light: Vec<Light>, file Option<OneOrMany<String>>;
        /// Sample points per area light (a fixed pattern: fewer is faster and noisier).
        #[arg(long, default_value_t = phong_figures::scene::DEFAULT_AREA_SAMPLES, allow_hyphen_values = true)]
        area_samples: u32, file Option<u32>;
        /// The specular term: phong (max(V·R, 0)^s) or blinn (max(N·H, 0)^s, H = normalize(L + V);
        /// an exponent about 4× Phong's gives a similar highlight).
        #[arg(long, value_enum, value_delimiter = ',', default_value = "phong")]
        @panels specular_model: Vec<SpecularModel>, file Option<OneOrMany<String>>;
        /// What to draw: the unit sphere, an ellipsoid (the sphere scaled by --scale) or a terrain.
        #[arg(long, value_enum, default_value_t = ObjectKind::Sphere)]
        object: ObjectKind, file Option<String>;
        /// The ellipsoid's scale sx,sy,sz (its model matrix); drawn divided by max(sx, sy) to fit.
        /// Also the cube's and the cylinder's model matrix [default: 2,1,0.5 for the ellipsoid,
        /// 1,1,1 for the cube and the cylinder].
        #[arg(long, value_name = "SX,SY,SZ", value_parser = parse_triple, allow_hyphen_values = true)]
        scale: Option<Vec3>, file Option<[f64; 3]>, serde(default, deserialize_with = "exactly_three");
        /// How the ellipsoid's normals are transformed: correct (the normal matrix,
        /// mat3(transpose(inverse(model)))) or naive (the model matrix).
        #[arg(long, value_enum, value_delimiter = ',', default_value = "correct")]
        @panels normal_transform: Vec<NormalTransform>, file Option<OneOrMany<String>>;
        /// The terrain: hills (h = Σ aₖ·exp(−|p − cₖ|²/(2σₖ²)), 6 Gaussians placed by the seed),
        /// waves (h = 0.15·sin(1.5πx)·sin(1.5πy)) or crater (h = 0.25·exp(−((r² − 0.3025)/0.12)²)
        /// − 0.35·exp(−r²/0.12)), over [−1, 1]².
        #[arg(long, value_enum, default_value_t = TerrainPreset::Hills)]
        terrain: TerrainPreset, file Option<String>;
        /// The seed of the hills terrain.
        #[arg(long, default_value_t = 1)]
        terrain_seed: u64, file Option<u64>;
        /// The sun's azimuth in degrees, clockwise from north (up the image); 315 is north-west.
        /// Sets the directional light; the terrain's default light [default: 315].
        #[arg(long, allow_hyphen_values = true)]
        sun_azimuth: Option<f32>, file Option<f64>;
        /// The sun's altitude above the horizon in degrees, (0, 90] [default: 45].
        #[arg(long, allow_hyphen_values = true)]
        sun_altitude: Option<f32>, file Option<f64>;
        /// The camera's elevation above the horizon in degrees, (0, 90]: 90 looks straight down (the
        /// map); lower values give an oblique orthographic view where hills hide valleys. The light
        /// stays fixed in the world [default: 90; 30 for the cube and the cylinder].
        #[arg(long, allow_hyphen_values = true)]
        elevation: Option<f32>, file Option<f64>;
        /// The camera's azimuth in degrees, as the sun's: where the camera stands, clockwise from
        /// north (+y); 180 looks from the south, so north is up the image [default: 180; 35 for the
        /// cube and the cylinder].
        #[arg(long, allow_hyphen_values = true)]
        azimuth: Option<f32>, file Option<f64>;
        /// Where the vertices go: uniform, or adaptive (where the shading changes fastest, same
        /// --vertices budget).
        #[arg(long, value_enum, default_value_t = MeshKind::Uniform)]
        mesh: MeshKind, file Option<String>;
        /// Split vertex normals where faces meet at more than DEG degrees, in [0, 180] (each side
        /// keeps its own normal: the fix for the cube's and the cylinder's edges); by default every
        /// vertex averages all its faces, as the lecture says.
        #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
        crease: Option<f32>, file Option<f64>;
    }

    /// `--wireframe`, `--normals`, `--light-arrow`: drawn over every panel.
    #[derive(Args, Debug, Clone, Default)]
    pub struct OverlayArgs {
        /// Draw the triangle edges over each panel.
        #[arg(long)]
        wireframe: bool, file Option<bool>;
        /// Draw normals as arrows: one per face (from its centroid) or one per vertex (averaged).
        #[arg(long, value_enum)]
        normals: Option<NormalKind>, file Option<String>;
        /// Draw an arrow along the direction the light travels, ending where the surface faces it.
        #[arg(long)]
        light_arrow: bool, file Option<bool>;
    }

    /// `--width-cm`, `--columns`, `--caption-pt`: how panels are arranged on the sheet.
    #[derive(Args, Debug, Clone)]
    pub struct LayoutArgs {
        /// Make the whole figure this wide, in centimetres at --dpi (overrides --size).
        #[arg(long, allow_hyphen_values = true)]
        @figure width_cm: Option<f32>, file Option<f64>;
        /// Panels per row (0: one row of up to 5 panels, else a near-square grid).
        #[arg(long, default_value_t = 0)]
        @figure columns: u32, file Option<u32>;
        /// Caption size in points (shrunk only where a caption would not fit its panel).
        #[arg(long, default_value_t = 9.0, allow_hyphen_values = true)]
        @figure caption_pt: f32, file Option<f64>;
        /// A title over the whole figure.
        #[arg(long, allow_hyphen_values = true)]
        @figure title: Option<String>, file Option<String>;
    }

    file_only {
        /// `sweep --sweep`.
        @figure sweep: Option<String>;
        /// `render --caption`.
        caption: Option<String>;
        /// `[[panel]]` tables: each panel's own keys over the figure's (`compare --panel`).
        panel: Option<Vec<SceneFile>>;
    }
}

/// The keys with this marker (`figure`, `panels`, `repeat`), as written in a file.
fn keys_marked(marker: &str) -> Vec<String> {
    marked()
        .into_iter()
        .filter(|(m, _)| *m == marker)
        .map(|(_, key)| key)
        .collect()
}

/// The keys marked `@figure`: the whole figure's, never one panel's (a `--panel` or a
/// `[[panel]]` table may not set them).
pub fn figure_keys() -> Vec<String> {
    keys_marked("figure")
}

/// The keys marked `@panels`: lists whose values are one panel each (`--shading flat,phong`).
pub fn panel_list_keys() -> Vec<String> {
    keys_marked("panels")
}

/// The keys marked `@repeat`: a `--panel` may give them more than once (`light=…; light=…`).
pub fn repeated_keys() -> Vec<String> {
    keys_marked("repeat")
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

/// A string or a list of strings (`shading = "phong"`, `shading = ["flat", "phong"]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum OneOrMany<T> {
    /// One value.
    One(T),
    /// Several values.
    Many(Vec<T>),
}

impl<T: Clone> OneOrMany<T> {
    /// The values as a list.
    pub fn to_vec(&self) -> Vec<T> {
        match self {
            OneOrMany::One(v) => vec![v.clone()],
            OneOrMany::Many(v) => v.clone(),
        }
    }

    /// One value as `One`, several as `Many`.
    pub fn from_vec(mut v: Vec<T>) -> Self {
        if v.len() == 1 {
            OneOrMany::One(v.remove(0))
        } else {
            OneOrMany::Many(v)
        }
    }
}

/// A triple, or a word (`"transparent"` for the background, `"infinity"` for the viewer).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum TripleOr {
    /// x, y, z or r, g, b.
    Triple([f64; 3]),
    /// A keyword.
    Word(String),
}

/// A triple as read: exactly three numbers (serde's arrays would drop a fourth).
fn exactly_three<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<[f64; 3]>, D::Error> {
    d.deserialize_seq(TripleVisitor).map(|t| match t {
        TripleOr::Triple(t) => Some(t),
        TripleOr::Word(_) => None,
    })
}

impl<'de> Deserialize<'de> for TripleOr {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(TripleVisitor)
    }
}

struct TripleVisitor;

impl<'de> serde::de::Visitor<'de> for TripleVisitor {
    type Value = TripleOr;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("exactly three numbers, as [x, y, z]")
    }

    fn visit_str<E: serde::de::Error>(self, word: &str) -> Result<TripleOr, E> {
        Ok(TripleOr::Word(word.to_string()))
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<TripleOr, A::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Item {
            Number(f64),
            Other(serde::de::IgnoredAny),
        }
        let (mut numbers, mut count) = ([0.0; 3], 0);
        while let Some(item) = seq.next_element::<Item>()? {
            match item {
                Item::Number(v) if count < 3 => numbers[count] = v,
                Item::Number(_) => {}
                Item::Other(_) => {
                    return Err(serde::de::Error::custom(
                        "expected exactly three numbers, found something else in the list",
                    ));
                }
            }
            count += 1;
        }
        if count != 3 {
            return Err(serde::de::Error::custom(format!(
                "expected exactly three numbers, found {count}"
            )));
        }
        Ok(TripleOr::Triple(numbers))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::config::Config;
    use crate::cli::{Cli, Command, compare, render};
    use clap::{CommandFactory, FromArgMatches};

    /// The effective settings `argv` gives, as `--print-scene` writes them.
    fn printed(argv: &[&str]) -> toml::Table {
        let argv: Vec<&str> = ["phong-figures"].iter().chain(argv).copied().collect();
        let matches = Cli::command().try_get_matches_from(&argv).expect("parses");
        let cli = Cli::from_arg_matches(&matches).expect("converts");
        let sub = matches.subcommand().expect("a subcommand").1;
        let config = match &cli.command {
            Command::Render(a) => render::configure(a, sub),
            Command::Compare(a) => compare::configure(a, sub),
            Command::Sweep(a) => Config::build(a.figure.flags(a.sweep.as_deref(), sub)),
            _ => unreachable!("only these are sampled"),
        };
        let config = config.unwrap_or_else(|e| panic!("{argv:?}: {e}"));
        toml::from_str(&toml::to_string(&config.to_file()).unwrap()).unwrap()
    }

    /// For every key: (the key, the key `--print-scene` shows it as, a base command, the flags
    /// that give the key a value other than the base's). A parameter added to the table without
    /// a sample here fails [`every_key_is_a_flag_printed_and_read_back`].
    const SAMPLES: &[(&str, &str, &[&str], &[&str])] = &[
        ("shading", "shading", &["render"], &["--shading", "flat"]),
        ("size", "size", &["render"], &["--size", "64"]),
        ("vertices", "vertices", &["render"], &["--vertices", "50"]),
        (
            "light-dir",
            "light-dir",
            &["render"],
            &["--light-dir=-1,-1,-1"],
        ),
        (
            "light-colour",
            "light-colour",
            &["render"],
            &["--light-colour", "1,0.5,0.5"],
        ),
        (
            "colour",
            "colour",
            &["render"],
            &["--colour", "0.2,0.3,0.4"],
        ),
        ("ambient", "ambient", &["render"], &["--ambient", "0.2"]),
        ("diffuse", "diffuse", &["render"], &["--diffuse", "0.7"]),
        ("specular", "specular", &["render"], &["--specular", "0.3"]),
        ("shininess", "shininess", &["render"], &["--shininess", "8"]),
        ("viewer", "viewer", &["render"], &["--viewer", "0,0,5"]),
        (
            "background",
            "background",
            &["render"],
            &["--background", "transparent"],
        ),
        ("dpi", "dpi", &["render"], &["--dpi", "150"]),
        ("linear", "linear", &["render"], &["--linear"]),
        ("tone", "tone", &["render"], &["--tone", "reinhard"]),
        ("png", "png", &["render"], &["--png", "best"]),
        (
            "light",
            "light",
            &["render"],
            &["--light", "point:pos=2,2,3"],
        ),
        (
            "area-samples",
            "area-samples",
            &["render"],
            &["--area-samples", "8"],
        ),
        (
            "specular-model",
            "specular-model",
            &["render"],
            &["--specular-model", "blinn"],
        ),
        ("object", "object", &["render"], &["--object", "cube"]),
        (
            "scale",
            "scale",
            &["render", "--object", "cube"],
            &["--scale", "2,1,1"],
        ),
        (
            "normal-transform",
            "normal-transform",
            &["render", "--object", "ellipsoid"],
            &["--normal-transform", "naive"],
        ),
        (
            "terrain",
            "terrain",
            &["render", "--object", "terrain"],
            &["--terrain", "crater"],
        ),
        (
            "terrain-seed",
            "terrain-seed",
            &["render", "--object", "terrain"],
            &["--terrain-seed", "7"],
        ),
        // The sun is printed as the light direction it sets.
        (
            "sun-azimuth",
            "light-dir",
            &["render"],
            &["--sun-azimuth", "300"],
        ),
        (
            "sun-altitude",
            "light-dir",
            &["render"],
            &["--sun-altitude", "30"],
        ),
        (
            "elevation",
            "elevation",
            &["render", "--object", "cube"],
            &["--elevation", "50"],
        ),
        (
            "azimuth",
            "azimuth",
            &["render", "--object", "cube"],
            &["--azimuth", "100"],
        ),
        ("mesh", "mesh", &["render"], &["--mesh", "adaptive"]),
        (
            "crease",
            "crease",
            &["render", "--object", "cube"],
            &["--crease", "30"],
        ),
        ("wireframe", "wireframe", &["render"], &["--wireframe"]),
        ("normals", "normals", &["render"], &["--normals", "face"]),
        (
            "light-arrow",
            "light-arrow",
            &["render"],
            &["--light-arrow"],
        ),
        ("width-cm", "width-cm", &["compare"], &["--width-cm", "10"]),
        ("columns", "columns", &["compare"], &["--columns", "2"]),
        (
            "caption-pt",
            "caption-pt",
            &["compare"],
            &["--caption-pt", "12"],
        ),
        ("title", "title", &["compare"], &["--title", "A title"]),
        (
            "sweep",
            "sweep",
            &["sweep"],
            &["--sweep", "ambient=0.1,0.2"],
        ),
        (
            "caption",
            "caption",
            &["render"],
            &["--caption", "A caption"],
        ),
        (
            "panel",
            "panel",
            &["compare"],
            &["--panel", "caption=Flat; shading=flat"],
        ),
    ];

    /// The one list reaches everywhere: each declared key is a visible flag of some subcommand
    /// (so in its `--help`); the flag changes what `--print-scene` writes for it; and that
    /// output, read back as a scene file, gives the same settings (so the key is read and
    /// applied). A parameter missing from the layering or the print list fails here.
    #[test]
    fn every_key_is_a_flag_printed_and_read_back() {
        let cli = Cli::command();
        let flags: Vec<String> = cli
            .get_subcommands()
            .flat_map(|s| s.get_arguments())
            .filter(|a| !a.is_hide_set())
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect();
        let sampled: Vec<&str> = SAMPLES.iter().map(|s| s.0).collect();
        assert_eq!(
            keys(),
            sampled,
            "one sample per declared key, in the table's order"
        );
        let dir = tempfile::tempdir().unwrap();
        for &(key, shown, base, extra) in SAMPLES {
            assert!(flags.iter().any(|f| f == key), "--{key} is no flag");
            let before = printed(base);
            let with: Vec<&str> = base.iter().chain(extra).copied().collect();
            let after = printed(&with);
            assert!(after.contains_key(shown), "{with:?} prints no {shown}");
            assert_ne!(
                before.get(shown),
                after.get(shown),
                "{with:?} leaves {shown}"
            );
            let path = dir.path().join(format!("{key}.toml"));
            std::fs::write(&path, toml::to_string(&after).unwrap()).unwrap();
            let from_file = printed(&[base[0], "--scene", path.to_str().unwrap()]);
            assert_eq!(
                from_file, after,
                "{key}: the file does not give back {with:?}"
            );
        }
        // And what is printed is exactly the declared keys (less the sun's, printed as
        // light-dir), over all the samples.
        let mut shown: Vec<String> = SAMPLES
            .iter()
            .flat_map(|&(_, _, base, extra)| {
                let with: Vec<&str> = base.iter().chain(extra).copied().collect();
                printed(&with).keys().cloned().collect::<Vec<_>>()
            })
            .collect();
        shown.sort();
        shown.dedup();
        let mut declared: Vec<String> = keys()
            .into_iter()
            .filter(|k| !k.starts_with("sun-"))
            .collect();
        declared.sort();
        assert_eq!(shown, declared);
    }

    /// The keys marked `@figure` are the ones a panel may not set, each refused by name; every
    /// other key is a panel's.
    #[test]
    fn the_figure_keys_are_refused_in_a_panel() {
        assert_eq!(
            figure_keys(),
            [
                "size",
                "dpi",
                "png",
                "width-cm",
                "columns",
                "caption-pt",
                "title",
                "sweep"
            ]
        );
        for key in keys() {
            let refused = compare::parse_panel(&format!("{key}=x"))
                .err()
                .is_some_and(|e| e.to_string().contains("is the figure's, not a panel's"));
            let figure = figure_keys().contains(&key) || key == "panel";
            assert_eq!(refused, figure, "{key}");
        }
    }

    /// Each marker is one of the three the table knows; the `@panels` keys are the lists that
    /// make one panel per value, each refused past `MAX_VALUES` by its name; a `@repeat` key
    /// given twice in a `--panel` is a list of both, any other key given twice is refused.
    #[test]
    fn the_markers_are_known_and_each_list_key_takes_effect() {
        for (marker, key) in marked() {
            assert!(
                ["figure", "panels", "repeat"].contains(&marker),
                "{key}: @{marker}"
            );
        }
        assert_eq!(
            panel_list_keys(),
            ["shading", "shininess", "specular-model", "normal-transform"]
        );
        let many = vec!["1"; phong_figures::figure::sweep::MAX_VALUES + 1].join(",");
        for (key, one) in [
            ("shading", "flat"),
            ("shininess", "1"),
            ("specular-model", "phong"),
            ("normal-transform", "naive"),
        ] {
            let value = if key == "shininess" {
                many.clone()
            } else {
                vec![one; phong_figures::figure::sweep::MAX_VALUES + 1].join(",")
            };
            let argv = ["phong-figures", "compare", &format!("--{key}"), &value];
            let matches = Cli::command().try_get_matches_from(argv).expect("parses");
            let cli = Cli::from_arg_matches(&matches).expect("converts");
            let Command::Compare(a) = &cli.command else {
                unreachable!()
            };
            let sub = matches.subcommand().expect("a subcommand").1;
            let err = compare::configure(a, sub).expect_err(key).to_string();
            assert!(err.contains(key) && err.contains("at most"), "{key}: {err}");
        }
        assert_eq!(repeated_keys(), ["light"]);
        let panel = compare::parse_panel("light=point:pos=2,2,3; light=directional:dir=1,-1,-1")
            .expect("two lights");
        assert_eq!(panel.light.map(|l| l.to_vec().len()), Some(2));
        let twice = compare::parse_panel("ambient=0.1; ambient=0.2").unwrap_err();
        assert!(twice.to_string().contains("given twice"), "{twice}");
    }
}
