//! The effective settings of one run: the command line over the scene file over the defaults.

use clap::ArgMatches;
use clap::ValueEnum;
use clap::parser::ValueSource;
use phong_figures::figure::sweep::MAX_VALUES;
use phong_figures::figure::{Layout, NormalKind, Overlays, PanelSize, SweepParam, sweep};

use phong_figures::Light;
use phong_figures::NormalTransform;
use phong_figures::SpecularModel;
use phong_figures::ToneMap;
use phong_figures::output::PngCompression;
use phong_figures::sun;
use phong_figures::{Background, Error, Scene, ShadingMode};

use super::figure_args::{FigureArgs, LayoutArgs, OverlayArgs, RunArgs};
use super::params::panel_list_keys;
use super::scene_args::SceneArgs;
use super::scene_file::{Loaded, OneOrMany, SceneFile, TripleOr, narrow3};

/// Everything a figure subcommand needs, merged and ready.
#[derive(Clone, Debug)]
pub struct Config {
    /// The scene (first shading mode, first shininess).
    pub scene: Scene,
    /// Every shading mode given.
    pub shadings: Vec<ShadingMode>,
    /// Every shininess value given.
    pub shininess: Vec<f32>,
    /// Whether the shading came from the command line or the file (not the default).
    pub shading_given: bool,
    /// Whether the shininess came from the command line or the file (not the default).
    pub shininess_given: bool,
    /// Overlays on every panel.
    pub overlays: Overlays,
    /// `--width-cm`.
    pub width_cm: Option<f32>,
    /// `--columns` (0: automatic).
    pub columns: u32,
    /// `--caption-pt`.
    pub caption_pt: f32,
    /// `--png`.
    pub png: PngCompression,
    /// `--sweep PARAM=VALUES`.
    pub sweep: Option<(SweepParam, Vec<f32>)>,
    /// Every `--specular-model` given (the scene has the first).
    pub specular_models: Vec<SpecularModel>,
    /// Every `--normal-transform` given (the scene's ellipsoid has the first).
    pub normal_transforms: Vec<NormalTransform>,

    /// `--title`: over the whole figure.
    pub title: Option<String>,
    /// `--caption`: under a one-panel figure.
    pub caption: Option<String>,
    /// Each panel's own keys (`--panel`, or the file's `[[panel]]` tables), as given.
    pub panels: Vec<SceneFile>,

    /// The scene file, if one was read.
    pub file: Option<Loaded>,
    given: CommandLine,
}

/// The flags given on the command line (not defaulted), by clap id (`light_dir`).
#[derive(Clone, Debug)]
struct CommandLine(Vec<String>);

impl CommandLine {
    fn of(matches: &ArgMatches) -> CommandLine {
        let ids = matches.ids().map(|id| id.as_str().to_string());
        CommandLine(
            ids.filter(|id| matches.value_source(id) == Some(ValueSource::CommandLine))
                .collect(),
        )
    }

    /// Whether the flag with clap id `id` (`light_dir`) was given.
    fn has(&self, id: &str) -> bool {
        self.0.iter().any(|g| g == id)
    }

    /// Whether the flag named `name` as in messages (`light-dir`) was given.
    fn has_flag(&self, name: &str) -> bool {
        self.0.iter().any(|g| g.replace('_', "-") == name)
    }
}

/// The flags of one subcommand, as parsed.
pub struct Flags<'a> {
    pub scene: &'a SceneArgs,
    pub overlays: &'a OverlayArgs,
    pub layout: Option<&'a LayoutArgs>,
    pub run: &'a RunArgs,
    pub sweep: Option<&'a str>,
    pub matches: &'a ArgMatches,
}

impl FigureArgs {
    /// These flags as the input of [`Config::build`] (here, not beside the flags, so the flags
    /// do not import the merge that reads them).
    pub fn flags<'a>(&'a self, sweep: Option<&'a str>, matches: &'a ArgMatches) -> Flags<'a> {
        Flags {
            scene: &self.scene,
            overlays: &self.overlays,
            layout: Some(&self.layout),
            run: &self.run,
            sweep,
            matches,
        }
    }
}

/// Parses `PARAM=VALUES` (`ambient=0..1:5`).
pub fn parse_sweep(text: &str) -> Result<(SweepParam, Vec<f32>), String> {
    let (name, values) = text
        .split_once('=')
        .ok_or("expected PARAM=VALUES, like shininess=1..1024")?;
    let names = SweepParam::ALL.map(SweepParam::name).join(", ");
    let param = SweepParam::from_name(name.trim())
        .ok_or_else(|| format!("'{name}' cannot be swept; use one of {names}"))?;
    Ok((param, sweep::parse_values(values)?))
}

impl Config {
    /// Merges the flags given on the command line over the scene file over the defaults.
    pub fn build(flags: Flags) -> Result<Config, Error> {
        Config::build_over(flags, None)
    }

    /// [`build`](Config::build) with one panel's keys over everything else (flags included);
    /// an error in them is the panel's, naming the key.
    pub fn build_over(flags: Flags, over: Option<&SceneFile>) -> Result<Config, Error> {
        let file = flags.run.scene.as_deref().map(Loaded::read).transpose()?;
        let keys = file.as_ref().map(|f| f.keys.clone()).unwrap_or_default();
        let given = CommandLine::of(flags.matches);
        let on_cli = |id: &str| given.has(id);
        let bad = |key: &str, msg: String| match &file {
            _ if over.is_some() => Error::Panel {
                number: 0,
                caption: String::new(),
                key: Some(key.to_string()),
                message: msg,
            },
            Some(f) => f.error(key, &msg),
            None => Error::invalid("scene", key, msg),
        };
        let a = flags.scene;
        let mut scene = a.to_scene();
        let mut shadings = a.shadings();
        let mut shininess = a.shininess_values();
        // Each key as taken (a panel's first; a file's only where its flag was not given on the
        // command line), bound one by one: a key of the table without its `take!` below is an
        // unused variable (a warning, an error under clippy's -D warnings), a key missing here
        // does not compile.
        let SceneFile {
            shading: taken_shading,
            size: taken_size,
            vertices: taken_vertices,
            light_dir: taken_light_dir,
            light_colour: taken_light_colour,
            colour: taken_colour,
            ambient: taken_ambient,
            diffuse: taken_diffuse,
            specular: taken_specular,
            shininess: taken_shininess,
            viewer: taken_viewer,
            background: taken_background,
            dpi: taken_dpi,
            linear: taken_linear,
            tone: taken_tone,
            specular_model: taken_specular_model,
            light: taken_light,
            area_samples: taken_area_samples,
            object: taken_object,
            scale: taken_scale,
            normal_transform: taken_normal_transform,
            terrain: taken_terrain,
            terrain_seed: taken_terrain_seed,
            mesh: taken_mesh,
            crease: taken_crease,
            elevation: taken_elevation,
            azimuth: taken_azimuth,
            sun_azimuth: taken_sun_azimuth,
            sun_altitude: taken_sun_altitude,
            png: taken_png,
            wireframe: taken_wireframe,
            light_arrow: taken_light_arrow,
            normals: taken_normals,
            width_cm: taken_width_cm,
            columns: taken_columns,
            caption_pt: taken_caption_pt,
            sweep: taken_sweep,
            title: taken_title,
            caption: taken_caption,
            panel: _, // the file's panels are the figure's, taken whole below
        } = SceneFile::taken(over, &keys, on_cli);
        macro_rules! take {
            ($key:ident, $v:ident => $apply:expr) => {
                if let Some($v) = $key {
                    $apply;
                }
            };
        }
        take!(taken_shading, v => shadings = words::<ShadingMode>("shading", &v, &bad)?);
        scene.shading = shadings.first().copied().unwrap_or_default();
        take!(taken_size, v => scene.size = v);
        take!(taken_vertices, v => scene.vertices = v);
        take!(taken_light_dir, v => scene.light.direction = narrow3(v));
        take!(taken_light_colour, v => scene.light.colour = narrow3(v));
        take!(taken_colour, v => scene.material.colour = narrow3(v));
        take!(taken_ambient, v => scene.material.ambient = v as f32);
        take!(taken_diffuse, v => scene.material.diffuse = v as f32);
        take!(taken_specular, v => scene.material.specular = v as f32);
        take!(taken_shininess, v => {
            shininess = v.to_vec().into_iter().map(|s| s as f32).collect();
        });
        scene.material.shininess = shininess.first().copied().unwrap_or(32.0);
        take!(taken_viewer, v => {
            scene.viewer = match v {
                TripleOr::Triple(t) => Some(narrow3(t)),
                TripleOr::Word(w) if w == "infinity" => None,
                TripleOr::Word(w) => {
                    let msg = format!("'{w}' is neither [x, y, z] nor \"infinity\"");
                    return Err(bad("viewer", msg));
                }
            }
        });
        take!(taken_background, v => {
            scene.background = match v {
                TripleOr::Triple(t) => Background::Colour(narrow3(t)),
                TripleOr::Word(w) if w == "transparent" => Background::Transparent,
                TripleOr::Word(w) => {
                    let msg = format!("'{w}' is neither [r, g, b] nor \"transparent\"");
                    return Err(bad("background", msg));
                }
            }
        });
        take!(taken_dpi, v => scene.dpi = v as f32);
        take!(taken_linear, v => scene.linear = v);
        take!(taken_tone, v => scene.tone = word::<ToneMap>("tone", &v, &bad)?);
        let mut specular_models = a.specular_model.clone();
        take!(taken_specular_model, v => {
            specular_models = words::<SpecularModel>("specular-model", &v, &bad)?;
        });
        scene.specular_model = specular_models.first().copied().unwrap_or_default();
        take!(taken_light, v => {
            scene.lights = v
                .to_vec()
                .iter()
                .map(|text| text.parse::<Light>().map_err(|m| bad("light", m)))
                .collect::<Result<_, _>>()?;
        });
        take!(taken_area_samples, v => scene.area_samples = v);
        let (mut kind, mut scale, mut terrain, mut seed) =
            (a.object, a.scale, a.terrain, a.terrain_seed);
        let mut normal_transforms = a.normal_transform.clone();
        take!(taken_object, v => kind = word("object", &v, &bad)?);
        take!(taken_scale, v => scale = Some(narrow3(v)));
        take!(taken_normal_transform, v => {
            normal_transforms = words::<NormalTransform>("normal-transform", &v, &bad)?;
        });
        take!(taken_terrain, v => terrain = word("terrain", &v, &bad)?);
        take!(taken_terrain_seed, v => seed = v);
        // The scale is checked when given, whatever the object (a typo is never ignored).
        if let Some(given) = scale.filter(|_| on_cli("scale") || keys.scale.is_some()) {
            let checked = phong_figures::scene::validate_scale(given);
            if keys.scale.is_some() && !on_cli("scale") {
                checked.map_err(|e| bad("scale", allowed_of(&e)))?;
            } else {
                checked?;
            }
        }
        scene.object = kind.object(
            scale,
            normal_transforms.first().copied().unwrap_or_default(),
            terrain,
            seed,
        );
        let mut mesh = a.mesh;
        take!(taken_mesh, v => mesh = word("mesh", &v, &bad)?);
        scene.mesh = mesh;
        take!(taken_crease, v => scene.crease = Some(v as f32));
        let (mut elevation, mut azimuth) = (a.elevation, a.azimuth);
        take!(taken_elevation, v => elevation = Some(v as f32));
        take!(taken_azimuth, v => azimuth = Some(v as f32));
        // What was given, the other angle the object's default (the library decides it).
        scene.view = phong_figures::scene::given_view(&scene.object, elevation, azimuth);
        // The sun: given (flag or file), or the terrain's default light unless a direction was.
        let (mut azimuth, mut altitude) = (a.sun_azimuth, a.sun_altitude);
        take!(taken_sun_azimuth, v => azimuth = Some(v as f32));
        take!(taken_sun_altitude, v => altitude = Some(v as f32));
        let direction_given = on_cli("light_dir")
            || keys.light_dir.is_some()
            || over.is_some_and(|o| o.light_dir.is_some());
        let sun_given = azimuth.is_some() || altitude.is_some();
        if sun_given && direction_given {
            let (name, value) = match azimuth {
                Some(az) => ("sun-azimuth", az),
                None => ("sun-altitude", altitude.unwrap_or_default()),
            };
            let err = Error::invalid(
                name,
                value,
                "give either --light-dir or --sun-azimuth/--sun-altitude, not both",
            );
            return Err(if on_cli(&name.replace('-', "_")) {
                err
            } else {
                bad(name, allowed_of(&err))
            });
        }
        // Given (flag or file), or the object's own default sun (the library's,
        // `Object::default_sun`, applied here so --print-scene shows it) unless a direction was.
        let (default_azimuth, default_altitude) = scene
            .object
            .default_sun()
            .unwrap_or(phong_figures::scene::TERRAIN_SUN_DEG);
        let sun = if sun_given {
            Some((
                azimuth.unwrap_or(default_azimuth),
                altitude.unwrap_or(default_altitude),
            ))
        } else if direction_given {
            None
        } else {
            scene.object.default_sun()
        };
        if let Some((az, alt)) = sun {
            sun::validate_sun(az, alt)?;
            scene.light.direction = -sun::to_sun(az, alt);
        }
        let mut png = a.png;
        take!(taken_png, v => png = word("png", &v, &bad)?);
        let o = flags.overlays;
        let mut overlays = Overlays {
            wireframe: o.wireframe,
            normals: o.normals,
            light_arrow: o.light_arrow,
        };
        take!(taken_wireframe, v => overlays.wireframe = v);
        take!(taken_light_arrow, v => overlays.light_arrow = v);
        take!(taken_normals, v => {
            // "none" is the file's word for no --normals flag.
            overlays.normals = match v.as_str() {
                "none" => None,
                _ => {
                    let kind = NormalKind::from_str(&v, false).map_err(|_| {
                        let allowed = names::<NormalKind>();
                        bad("normals", format!("'{v}' is not one of none, {allowed}"))
                    })?;
                    Some(kind)
                }
            }
        });
        let (mut width_cm, mut columns, mut caption_pt) = flags
            .layout
            .map_or((None, 0, 9.0), |l| (l.width_cm, l.columns, l.caption_pt));
        take!(taken_width_cm, v => width_cm = Some(v as f32));
        take!(taken_columns, v => columns = v);
        take!(taken_caption_pt, v => caption_pt = v as f32);
        let mut sweep = flags
            .sweep
            .map(parse_sweep)
            .transpose()
            .map_err(|m| Error::invalid("sweep", flags.sweep.unwrap_or(""), m))?;
        take!(taken_sweep, v => sweep = Some(parse_sweep(&v).map_err(|m| bad("sweep", m))?));
        let mut title = flags.layout.and_then(|l| l.title.clone());
        take!(taken_title, v => title = Some(v));
        let mut caption = None;
        take!(taken_caption, v => caption = Some(v));
        // An empty title or caption (as --print-scene writes "none") is none.
        let (title, caption) = (
            title.filter(|t| !t.trim().is_empty()),
            caption.filter(|c| !c.trim().is_empty()),
        );
        // Every swept value must make a valid scene, named as the sweep (not the parameter).
        if let Some((param, values)) = &sweep {
            for &v in values {
                let mut swept = scene.clone();
                param.set(&mut swept, v);
                if let Err(e) = swept.validate() {
                    let msg = format!("{}={v}: {}", param.name(), allowed_of(&e));
                    return Err(match flags.sweep {
                        Some(text) => Error::invalid("sweep", text, msg),
                        None => bad("sweep", msg),
                    });
                }
            }
        }
        let shading_given = on_cli("shading") || keys.shading.is_some();
        let shininess_given = on_cli("shininess") || keys.shininess.is_some();
        let config = Config {
            scene,
            shadings,
            shininess,
            shading_given,
            shininess_given,
            overlays,
            width_cm,
            columns,
            caption_pt,
            png,
            sweep,
            specular_models,
            normal_transforms,
            title,
            caption,
            panels: keys.panel.clone().unwrap_or_default(),
            file,
            given,
        };
        config.blame(config.scene.validate())?;
        config.check_given()?;
        if !(caption_pt.is_finite() && caption_pt > 0.0 && caption_pt <= 200.0) {
            return config.blame(Err(Error::invalid(
                "caption-pt",
                caption_pt,
                "must be a number in (0, 200]",
            )));
        }
        Ok(config)
    }

    /// How many values the `@panels` key `key` has (its use: where the merged list is kept).
    /// Every build checks every such key, so a key marked without an arm here fails every test
    /// that builds a `Config`.
    fn values_given(&self, key: &str) -> (&'static str, usize) {
        match key {
            "shading" => ("shading", self.shadings.len()),
            "shininess" => ("shininess", self.shininess.len()),
            "specular-model" => ("specular-model", self.specular_models.len()),
            "normal-transform" => ("normal-transform", self.normal_transforms.len()),
            _ => unreachable!("the @panels key '{key}' has no list in Config"),
        }
    }

    /// Checks what a figure may not use but was given (lists, layout), and the bounds that are
    /// the same for flags and files: at most [`MAX_VALUES`] values per list, a `--width-cm`
    /// that fits at the `--dpi`.
    fn check_given(&self) -> Result<(), Error> {
        // The `@panels` keys of the parameter table (`params.rs`), each one panel per value.
        for key in panel_list_keys() {
            let (name, count) = self.values_given(&key);
            if count > MAX_VALUES {
                return self.blame(Err(Error::invalid(
                    name,
                    format!("({count} values)"),
                    format!("at most {MAX_VALUES} values (one panel each)"),
                )));
            }
        }
        if self.columns as usize > MAX_VALUES {
            return self.blame(Err(Error::invalid(
                "columns",
                self.columns,
                format!("must be between 0 (automatic) and {MAX_VALUES}"),
            )));
        }
        if let Some(cm) = self.width_cm {
            if !(cm.is_finite() && cm > 0.0 && cm <= MAX_WIDTH_CM) {
                return self.blame(Err(Error::invalid(
                    "width-cm",
                    cm,
                    format!("must be a number in (0, {MAX_WIDTH_CM}] centimetres"),
                )));
            }
            let pixels = (cm as f64 / 2.54 * self.scene.dpi as f64).round();
            if pixels > MAX_FIGURE_PIXELS as f64 {
                return self.blame(Err(Error::invalid(
                    "width-cm",
                    cm,
                    format!(
                        "at --dpi {} that is {pixels} px wide; the most is {MAX_FIGURE_PIXELS} px (give a smaller width or --dpi)",
                        self.scene.dpi
                    ),
                )));
            }
        }
        Ok(())
    }

    /// Whether the flag with clap id `id` (`shininess`, `light_dir`) was given on the command
    /// line, where it beats the scene file.
    pub fn on_cli(&self, id: &str) -> bool {
        self.given.has(id)
    }

    /// Points an invalid value that came from the scene file at its line in that file.
    pub fn blame<T>(&self, result: Result<T, Error>) -> Result<T, Error> {
        match (result, &self.file) {
            (
                Err(Error::InvalidParameter {
                    name,
                    value,
                    allowed,
                }),
                Some(file),
            ) if !self.given.has_flag(name)
                && file
                    .text
                    .lines()
                    .any(|l| l.split('=').next().map(str::trim) == Some(name)) =>
            {
                Err(file.error(name, &format!("invalid value '{value}': {allowed}")))
            }
            (result, _) => result,
        }
    }

    /// Refuses a list where the subcommand draws one value.
    pub fn single(&self, shading: bool, shininess: bool) -> Result<(), Error> {
        if shading && self.shadings.len() != 1 {
            let list = self
                .shadings
                .iter()
                .map(|m| m.name())
                .collect::<Vec<_>>()
                .join(",");
            return self.blame(Err(Error::invalid(
                "shading",
                list,
                "this figure draws one mode; `compare` takes a list",
            )));
        }
        if shininess && self.shininess.len() != 1 {
            let list = self
                .shininess
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",");
            return self.blame(Err(Error::invalid(
                "shininess",
                list,
                "this figure draws one value; `sweep` takes a list",
            )));
        }
        Ok(())
    }

    /// The layout for a figure of `count` panels.
    pub fn layout(&self, count: usize) -> Layout {
        let auto = if count <= 5 {
            count
        } else {
            (count as f64).sqrt().ceil() as usize
        };
        Layout {
            size: self
                .width_cm
                .map_or(PanelSize::Pixels(self.scene.size), PanelSize::WidthCm),
            columns: Some(if self.columns == 0 {
                auto as u32
            } else {
                self.columns
            }),
            dpi: self.scene.dpi,
            caption_pt: self.caption_pt,
        }
    }
}

/// The widest `--width-cm`: ten metres, beyond any poster.
pub const MAX_WIDTH_CM: f32 = 1000.0;
/// The widest figure `--width-cm` may ask for, in pixels (the largest `--size`).
pub const MAX_FIGURE_PIXELS: u32 = 32_768;

/// What an error says is allowed (its message without the flag), for re-pointing it at a file.
fn allowed_of(e: &Error) -> String {
    match e {
        Error::InvalidParameter { value, allowed, .. } => {
            format!("invalid value '{value}': {allowed}")
        }
        other => other.to_string(),
    }
}

/// `E`'s words as clap lists them (`flat, gouraud, phong, analytic`).
fn names<E: ValueEnum>() -> String {
    let names: Vec<String> = E::value_variants()
        .iter()
        .filter_map(E::to_possible_value)
        .map(|p| p.get_name().to_string())
        .collect();
    names.join(", ")
}

/// A scene-file word read as the flag's value, or `bad(key, "'v' is not one of …")`.
fn word<E: ValueEnum>(
    key: &str,
    v: &str,
    bad: &impl Fn(&str, String) -> Error,
) -> Result<E, Error> {
    E::from_str(v, false).map_err(|_| bad(key, format!("'{v}' is not one of {}", names::<E>())))
}

/// A scene-file word or list of words, each read as [`word`].
fn words<E: ValueEnum>(
    key: &str,
    v: &OneOrMany<String>,
    bad: &impl Fn(&str, String) -> Error,
) -> Result<Vec<E>, Error> {
    v.to_vec()
        .iter()
        .map(|name| word::<E>(key, name, bad))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_figures::MeshKind;
    use phong_figures::scene::{ObjectKind, TerrainPreset};

    /// The scene-file errors list each flag's words in this order; a reordered or renamed
    /// variant would change a message.
    #[test]
    fn word_lists_are_the_flags_values_in_order() {
        assert_eq!(names::<ShadingMode>(), "flat, gouraud, phong, analytic");
        assert_eq!(names::<ToneMap>(), "clamp, reinhard");
        assert_eq!(names::<SpecularModel>(), "phong, blinn");
        assert_eq!(
            names::<ObjectKind>(),
            "sphere, ellipsoid, terrain, cube, cylinder"
        );
        assert_eq!(names::<NormalTransform>(), "correct, naive");
        assert_eq!(names::<TerrainPreset>(), "hills, waves, crater");
        assert_eq!(names::<MeshKind>(), "uniform, adaptive");
        assert_eq!(names::<PngCompression>(), "fast, balanced, best");
        assert_eq!(names::<NormalKind>(), "face, vertex");
    }

    #[test]
    fn a_word_outside_the_list_is_refused_by_name() {
        let bad = |key: &str, msg: String| Error::invalid("scene", key, msg);
        assert_eq!(
            word::<ToneMap>("tone", "reinhard", &bad).ok(),
            Some(ToneMap::Reinhard)
        );
        let err = word::<ToneMap>("tone", "Clamp", &bad).unwrap_err();
        assert_eq!(
            err.to_string(),
            Error::invalid("scene", "tone", "'Clamp' is not one of clamp, reinhard").to_string()
        );
        let list = OneOrMany::Many(vec!["flat".to_string(), "phong".to_string()]);
        let modes: Vec<ShadingMode> = words("shading", &list, &bad).unwrap();
        assert_eq!(modes, [ShadingMode::Flat, ShadingMode::Phong]);
    }
}
