//! The effective settings of one run: the command line over the scene file over the defaults.

use clap::ArgMatches;
use clap::ValueEnum;
use clap::parser::ValueSource;
use phong_figures::figure::{Layout, NormalKind, Overlays, PanelSize, SweepParam, sweep};
use phong_figures::object::Object;
use phong_figures::shading::ToneMap;
use phong_figures::shading::blinn::SpecularModel;
use phong_figures::shading::lights::Light;
use phong_figures::shading::sun;
use phong_figures::transform::NormalTransform;
use phong_figures::{Background, Error, Scene, ShadingMode};

use super::figure_args::{LayoutArgs, OverlayArgs, RunArgs};
use super::scene_args::{
    MeshArg, Normals, ObjectKind, Png, SceneArgs, Specular, TerrainArg, object_of,
};
use super::scene_file::{Loaded, OneOrMany, TripleOr, narrow3};

/// Everything a figure subcommand needs, merged and ready.
#[derive(Clone, Debug)]
pub struct Config {
    /// The scene (first shading mode, first shininess).
    pub scene: Scene,
    /// Every shading mode given.
    pub shadings: Vec<ShadingMode>,
    /// Every shininess value given.
    pub shininess: Vec<f32>,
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
    pub png: Png,
    /// `--sweep PARAM=VALUES`.
    pub sweep: Option<(SweepParam, Vec<f32>)>,
    /// Every `--specular-model` given (the scene has the first).
    pub specular_models: Vec<SpecularModel>,
    /// Every `--normal-transform` given (the scene's ellipsoid has the first).
    pub normal_transforms: Vec<NormalTransform>,

    /// The scene file, if one was read.
    pub file: Option<Loaded>,
    given: Vec<String>,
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
        let file = flags.run.scene.as_deref().map(Loaded::read).transpose()?;
        let keys = file.as_ref().map(|f| f.keys.clone()).unwrap_or_default();
        let given: Vec<String> = flags
            .matches
            .ids()
            .map(|id| id.as_str().to_string())
            .filter(|id| flags.matches.value_source(id) == Some(ValueSource::CommandLine))
            .collect();
        let on_cli = |id: &str| given.iter().any(|g| g == id);
        let bad = |key: &str, msg: String| match &file {
            Some(f) => f.error(key, &msg),
            None => Error::invalid("scene", key, msg),
        };
        let a = flags.scene;
        let mut scene = a.to_scene();
        let mut shadings = a.shadings();
        let mut shininess = a.shininess_values();
        macro_rules! take {
            ($id:literal, $key:ident, $apply:expr) => {
                if !on_cli($id) {
                    if let Some(v) = keys.$key.clone() {
                        #[allow(clippy::redundant_closure_call)]
                        ($apply)(v)?;
                    }
                }
            };
        }
        take!(
            "shading",
            shading,
            |v: OneOrMany<String>| -> Result<(), Error> {
                shadings = v
                    .to_vec()
                    .iter()
                    .map(|name| {
                        mode_named(name).ok_or_else(|| {
                            bad(
                                "shading",
                                format!("'{name}' is not one of flat, gouraud, phong, analytic"),
                            )
                        })
                    })
                    .collect::<Result<_, _>>()?;
                Ok(())
            }
        );
        scene.shading = shadings.first().copied().unwrap_or_default();
        take!("size", size, |v| -> Result<(), Error> {
            scene.size = v;
            Ok(())
        });
        take!("vertices", vertices, |v| -> Result<(), Error> {
            scene.vertices = v;
            Ok(())
        });
        take!("light_dir", light_dir, |v| -> Result<(), Error> {
            scene.light.direction = narrow3(v);
            Ok(())
        });
        take!("light_colour", light_colour, |v| -> Result<(), Error> {
            scene.light.colour = narrow3(v);
            Ok(())
        });
        take!("colour", colour, |v| -> Result<(), Error> {
            scene.material.colour = narrow3(v);
            Ok(())
        });
        take!("ambient", ambient, |v: f64| -> Result<(), Error> {
            scene.material.ambient = v as f32;
            Ok(())
        });
        take!("diffuse", diffuse, |v: f64| -> Result<(), Error> {
            scene.material.diffuse = v as f32;
            Ok(())
        });
        take!("specular", specular, |v: f64| -> Result<(), Error> {
            scene.material.specular = v as f32;
            Ok(())
        });
        take!(
            "shininess",
            shininess,
            |v: OneOrMany<f64>| -> Result<(), Error> {
                shininess = v.to_vec().into_iter().map(|s| s as f32).collect();
                Ok(())
            }
        );
        scene.material.shininess = shininess.first().copied().unwrap_or(32.0);
        take!("viewer", viewer, |v| -> Result<(), Error> {
            scene.viewer = match v {
                TripleOr::Triple(t) => Some(narrow3(t)),
                TripleOr::Word(w) if w == "infinity" => None,
                TripleOr::Word(w) => {
                    return Err(bad(
                        "viewer",
                        format!("'{w}' is neither [x, y, z] nor \"infinity\""),
                    ));
                }
            };
            Ok(())
        });
        take!("background", background, |v| -> Result<(), Error> {
            scene.background = match v {
                TripleOr::Triple(t) => Background::Colour(narrow3(t)),
                TripleOr::Word(w) if w == "transparent" => Background::Transparent,
                TripleOr::Word(w) => {
                    return Err(bad(
                        "background",
                        format!("'{w}' is neither [r, g, b] nor \"transparent\""),
                    ));
                }
            };
            Ok(())
        });
        take!("dpi", dpi, |v: f64| -> Result<(), Error> {
            scene.dpi = v as f32;
            Ok(())
        });
        take!("linear", linear, |v| -> Result<(), Error> {
            scene.linear = v;
            Ok(())
        });
        take!("tone", tone, |v: String| -> Result<(), Error> {
            scene.tone = match v.as_str() {
                "clamp" => ToneMap::Clamp,
                "reinhard" => ToneMap::Reinhard,
                _ => return Err(bad("tone", format!("'{v}' is not one of clamp, reinhard"))),
            };
            Ok(())
        });
        let mut specular_models: Vec<SpecularModel> =
            a.specular_model.iter().map(|&m| m.into()).collect();
        take!(
            "specular_model",
            specular_model,
            |v: OneOrMany<String>| -> Result<(), Error> {
                specular_models = v
                    .to_vec()
                    .iter()
                    .map(|name| {
                        Specular::from_str(name, false)
                            .map(Into::into)
                            .map_err(|_| {
                                bad(
                                    "specular-model",
                                    format!("'{name}' is not one of phong, blinn"),
                                )
                            })
                    })
                    .collect::<Result<_, _>>()?;
                Ok(())
            }
        );
        scene.specular_model = specular_models.first().copied().unwrap_or_default();
        take!(
            "lights",
            light,
            |v: OneOrMany<String>| -> Result<(), Error> {
                scene.lights = v
                    .to_vec()
                    .iter()
                    .map(|text| text.parse::<Light>().map_err(|m| bad("light", m)))
                    .collect::<Result<_, _>>()?;
                Ok(())
            }
        );
        take!("area_samples", area_samples, |v| -> Result<(), Error> {
            scene.area_samples = v;
            Ok(())
        });
        let (mut kind, mut scale, mut terrain, mut seed) =
            (a.object, a.scale, a.terrain, a.terrain_seed);
        let mut normal_transforms: Vec<NormalTransform> =
            a.normal_transform.iter().map(|&n| n.into()).collect();
        take!("object", object, |v: String| -> Result<(), Error> {
            kind = ObjectKind::from_str(&v, false).map_err(|_| {
                bad(
                    "object",
                    format!("'{v}' is not one of sphere, ellipsoid, terrain"),
                )
            })?;
            Ok(())
        });
        take!("scale", scale, |v| -> Result<(), Error> {
            scale = narrow3(v);
            Ok(())
        });
        take!("normal_transform", normal_transform, |v: OneOrMany<
            String,
        >|
         -> Result<
            (),
            Error,
        > {
            normal_transforms = v
                .to_vec()
                .iter()
                .map(|name| {
                    Normals::from_str(name, false).map(Into::into).map_err(|_| {
                        bad(
                            "normal-transform",
                            format!("'{name}' is not one of correct, naive"),
                        )
                    })
                })
                .collect::<Result<_, _>>()?;
            Ok(())
        });
        take!("terrain", terrain, |v: String| -> Result<(), Error> {
            terrain = TerrainArg::from_str(&v, false).map_err(|_| {
                bad(
                    "terrain",
                    format!("'{v}' is not one of hills, waves, crater"),
                )
            })?;
            Ok(())
        });
        take!("terrain_seed", terrain_seed, |v| -> Result<(), Error> {
            seed = v;
            Ok(())
        });
        scene.object = object_of(
            kind,
            scale,
            normal_transforms.first().copied().unwrap_or_default(),
            terrain.into(),
            seed,
        );
        let mut mesh = a.mesh;
        take!("mesh", mesh, |v: String| -> Result<(), Error> {
            mesh = MeshArg::from_str(&v, false)
                .map_err(|_| bad("mesh", format!("'{v}' is not one of uniform, adaptive")))?;
            Ok(())
        });
        scene.mesh = mesh.into();
        take!("elevation", elevation, |v: f64| -> Result<(), Error> {
            scene.view.elevation = v as f32;
            Ok(())
        });
        take!("azimuth", azimuth, |v: f64| -> Result<(), Error> {
            scene.view.azimuth = v as f32;
            Ok(())
        });
        // The sun: given (flag or file), or the terrain's default light unless a direction was.
        let (mut azimuth, mut altitude) = (a.sun_azimuth, a.sun_altitude);
        take!("sun_azimuth", sun_azimuth, |v: f64| -> Result<(), Error> {
            azimuth = Some(v as f32);
            Ok(())
        });
        take!(
            "sun_altitude",
            sun_altitude,
            |v: f64| -> Result<(), Error> {
                altitude = Some(v as f32);
                Ok(())
            }
        );
        let direction_given = on_cli("light_dir") || keys.light_dir.is_some();
        let sun_given = azimuth.is_some() || altitude.is_some();
        if sun_given && direction_given {
            return Err(Error::invalid(
                "sun-azimuth",
                azimuth.or(altitude).unwrap_or_default(),
                "give either --light-dir or --sun-azimuth/--sun-altitude, not both",
            ));
        }
        let terrain_default = matches!(scene.object, Object::Terrain { .. }) && !direction_given;
        let sun = (sun_given || terrain_default).then(|| {
            (
                azimuth.unwrap_or(sun::DEFAULT_AZIMUTH_DEG),
                altitude.unwrap_or(sun::DEFAULT_ALTITUDE_DEG),
            )
        });
        if let Some((az, alt)) = sun {
            sun::validate_sun(az, alt)?;
            scene.light.direction = -sun::to_sun(az, alt);
        }
        let mut png = a.png;
        take!("png", png, |v: String| -> Result<(), Error> {
            png = Png::from_str(&v, false)
                .map_err(|_| bad("png", format!("'{v}' is not one of fast, balanced, best")))?;
            Ok(())
        });
        let o = flags.overlays;
        let mut overlays = Overlays {
            wireframe: o.wireframe,
            normals: o.normals.map(NormalKind::from),
            light_arrow: o.light_arrow,
        };
        take!("wireframe", wireframe, |v| -> Result<(), Error> {
            overlays.wireframe = v;
            Ok(())
        });
        take!("light_arrow", light_arrow, |v| -> Result<(), Error> {
            overlays.light_arrow = v;
            Ok(())
        });
        take!("normals", normals, |v: String| -> Result<(), Error> {
            overlays.normals = match v.as_str() {
                "none" => None,
                "face" => Some(NormalKind::Face),
                "vertex" => Some(NormalKind::Vertex),
                _ => {
                    return Err(bad(
                        "normals",
                        format!("'{v}' is not one of none, face, vertex"),
                    ));
                }
            };
            Ok(())
        });
        let (mut width_cm, mut columns, mut caption_pt) = flags
            .layout
            .map_or((None, 0, 9.0), |l| (l.width_cm, l.columns, l.caption_pt));
        take!("width_cm", width_cm, |v: f64| -> Result<(), Error> {
            width_cm = Some(v as f32);
            Ok(())
        });
        take!("columns", columns, |v| -> Result<(), Error> {
            columns = v;
            Ok(())
        });
        take!("caption_pt", caption_pt, |v: f64| -> Result<(), Error> {
            caption_pt = v as f32;
            Ok(())
        });
        let mut sweep = flags
            .sweep
            .map(parse_sweep)
            .transpose()
            .map_err(|m| Error::invalid("sweep", flags.sweep.unwrap_or(""), m))?;
        take!("sweep", sweep, |v: String| -> Result<(), Error> {
            sweep = Some(parse_sweep(&v).map_err(|m| bad("sweep", m))?);
            Ok(())
        });
        let shininess_given = on_cli("shininess") || keys.shininess.is_some();
        let config = Config {
            scene,
            shadings,
            shininess,
            shininess_given,
            overlays,
            width_cm,
            columns,
            caption_pt,
            png,
            sweep,
            specular_models,
            normal_transforms,
            file,
            given,
        };
        config.blame(config.scene.validate())?;
        if !(caption_pt.is_finite() && caption_pt > 0.0 && caption_pt <= 200.0) {
            return config.blame(Err(Error::invalid(
                "caption-pt",
                caption_pt,
                "must be a number in (0, 200]",
            )));
        }
        Ok(config)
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
            ) if !self.given.iter().any(|g| g.replace('_', "-") == name)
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

fn mode_named(name: &str) -> Option<ShadingMode> {
    ShadingMode::ALL.into_iter().find(|m| m.name() == name)
}
