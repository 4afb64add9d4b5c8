//! `phong-figures compare`: the same scene in several shading modes side by side.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure, output};

use serde::Deserialize;

use super::config::Config;
use super::figure_args::FigureArgs;
use super::figure_run;
use super::params::{figure_keys, repeated_keys};
use super::scene_file::SceneFile;

/// `phong-figures compare`: its own help and default for the flags that take a list here.
#[derive(Args, Debug)]
#[command(mut_arg("shading", |a| a
    .default_value("flat,gouraud,phong")
    .help("How colour is computed across each triangle: a list, one panel per mode")))]
#[command(mut_arg("specular_model", |a| a.help(
    "The specular term: phong (max(V·R, 0)^s) or blinn (max(N·H, 0)^s, H = normalize(L + V)); \
     a list (phong,blinn) gives one panel per model, in one --shading mode")))]
#[command(mut_arg("normal_transform", |a| a.help(
    "How the ellipsoid's normals are transformed: correct (the normal matrix) or naive (the \
     model matrix); a list (naive,correct) gives one panel per transform, in one --shading mode \
     [default there: phong]")))]
pub struct CompareArgs {
    /// The scene, overlays, layout and scene file.
    #[command(flatten)]
    pub figure: FigureArgs,
    /// One panel, repeatable, instead of one per mode: 'KEY=VALUE; KEY=VALUE; …' with the scene
    /// file's keys over the figure's scene (light= may repeat), and caption=TEXT, e.g.
    /// --panel 'caption=Face normals; shading=flat; normals=face'.
    #[arg(long, value_name = "KEY=VALUE; …", allow_hyphen_values = true)]
    pub panel: Vec<String>,
    /// The file to write: .png, .svg or .pdf (written atomically: a failed run leaves any old
    /// file intact).
    #[arg(short, long, default_value = "compare.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg or pdf [default: the
    /// output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = figure_run::parse_format)]
    pub format: Option<phong_figures::output::Format>,
}

/// The settings `compare` draws with, merged and checked (the `--panel`s among them); `serve`
/// draws through this too.
pub fn configure(args: &CompareArgs, matches: &ArgMatches) -> Result<Config, Error> {
    use phong_figures::ShadingMode::*;
    let mut config = Config::build(args.figure.flags(None, matches))?;
    if !args.panel.is_empty() {
        config.panels = args
            .panel
            .iter()
            .enumerate()
            .map(|(k, text)| parse_panel(text).map_err(|e| numbered(e, k, text)))
            .collect::<Result<_, _>>()?;
    }
    if !config.panels.is_empty() {
        // Without --shading (here or in the file), a panel that names none is Phong-shaded.
        if !config.shading_given {
            config.shadings = vec![Phong];
            config.scene.shading = Phong;
        }
        config.single(true, true)?;
        return Ok(config);
    }
    let varies = config.specular_models.len() > 1 || config.normal_transforms.len() > 1;
    // Without --shading (here or in the file), compare the three mesh-based modes, or draw a
    // list of specular models or normal transforms in Phong shading.
    if !config.shading_given {
        config.shadings = if varies {
            vec![Phong]
        } else {
            vec![Flat, Gouraud, Phong]
        };
        config.scene.shading = config.shadings[0];
    }
    config.single(false, true)?;
    Ok(config)
}

/// The comparison's panels: the `--panel`s, or one per shading mode, or one per value of the
/// list given; with the title.
pub fn plan(
    args: &CompareArgs,
    matches: &ArgMatches,
    config: &Config,
) -> Result<figure::Figure, Error> {
    let mut plan = if !config.panels.is_empty() {
        paneled(args, matches, config)?
    } else if config.specular_models.len() > 1 || config.normal_transforms.len() > 1 {
        variants(config)?
    } else {
        let layout = config.layout(config.shadings.len());
        figure::compare(&config.scene, &config.shadings, layout, config.overlays)
    };
    plan.title = config.title.clone().unwrap_or_default();
    Ok(plan)
}

/// Plans, then renders and writes the comparison.
pub fn run(args: &CompareArgs, matches: &ArgMatches) -> Result<(), Error> {
    let format = figure_run::format_of(&args.output, args.format, &output::STILL)?;
    let config = configure(args, matches)?;
    if figure_run::print_scene(&config, &args.figure.run, "compare")? {
        return Ok(());
    }
    let plan = plan(args, matches, &config)?;
    figure_run::write_figure(&config, &plan, &args.output, format)
}

/// One `--panel` text as the scene-file keys it sets: `KEY=VALUE` items split at `;`, each value
/// read as TOML would read it (a number, a boolean, `1,-1,-1` as a list), else as text;
/// `caption` and `light` are always text, and `light` may repeat.
pub fn parse_panel(text: &str) -> Result<SceneFile, Error> {
    let bad = |key: &str, message: String| Error::Panel {
        number: 0,
        caption: String::new(),
        key: Some(key.to_string()),
        message,
    };
    let mut table = toml::Table::new();
    // The `@repeat` keys' values, in order (`light=…; light=…`).
    let repeated = repeated_keys();
    let mut lists: Vec<(String, Vec<toml::Value>)> = Vec::new();
    for item in text.split(';').map(str::trim).filter(|i| !i.is_empty()) {
        let Some((key, value)) = item.split_once('=') else {
            return Err(bad(item, format!("'{item}' is not KEY=VALUE")));
        };
        let (key, value) = (key.trim(), value.trim());
        if figure_keys().iter().any(|k| k == key) || key == "panel" {
            return Err(bad(
                key,
                "is the figure's, not a panel's: give it once, outside --panel".into(),
            ));
        }
        if repeated.iter().any(|k| k == key) {
            let item = toml::Value::String(value.to_string());
            match lists.iter_mut().find(|(k, _)| k == key) {
                Some((_, values)) => values.push(item),
                None => lists.push((key.to_string(), vec![item])),
            }
            continue;
        }
        let value = match key {
            "caption" => toml::Value::String(value.to_string()),
            _ => toml_value(value),
        };
        if table.insert(key.to_string(), value).is_some() {
            return Err(bad(key, "is given twice".into()));
        }
    }
    for (key, values) in lists {
        table.insert(key, toml::Value::Array(values));
    }
    // Each key alone first, so an error names it.
    for (key, value) in &table {
        let mut one = toml::Table::new();
        one.insert(key.clone(), value.clone());
        if let Err(e) = SceneFile::deserialize(one) {
            let message = e.message().lines().next().unwrap_or("").to_string();
            return Err(bad(key, message));
        }
    }
    let keys = SceneFile::deserialize(table).map_err(|e| bad("", e.to_string()))?;
    // A panel draws one mode, one shininess, one model, one transform.
    let lists = [
        ("shading", keys.shading.as_ref().map(|v| v.to_vec().len())),
        (
            "shininess",
            keys.shininess.as_ref().map(|v| v.to_vec().len()),
        ),
        (
            "specular-model",
            keys.specular_model.as_ref().map(|v| v.to_vec().len()),
        ),
        (
            "normal-transform",
            keys.normal_transform.as_ref().map(|v| v.to_vec().len()),
        ),
    ];
    if let Some((key, _)) = lists.iter().find(|(_, n)| n.is_some_and(|n| n != 1)) {
        return Err(bad(key, "a panel takes one value".into()));
    }
    Ok(keys)
}

/// A `--panel` value as TOML reads it: a number, boolean or list if it parses as one, else text.
fn toml_value(text: &str) -> toml::Value {
    let parse = |t: String| {
        toml::from_str::<toml::Table>(&format!("v = {t}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
    };
    parse(text.to_string())
        .or_else(|| {
            text.contains(',')
                .then(|| parse(format!("[{text}]")))
                .flatten()
        })
        .filter(|v| !v.is_str())
        .unwrap_or_else(|| toml::Value::String(text.to_string()))
}

/// `e` as panel `k`'s error (numbered from 1), with the caption of `keys` when it has one.
fn numbered_with(e: Error, k: usize, caption: &str) -> Error {
    match e {
        Error::Panel { key, message, .. } => Error::Panel {
            number: k + 1,
            caption: caption.to_string(),
            key,
            message,
        },
        Error::InvalidParameter {
            name,
            value,
            allowed,
        } => Error::Panel {
            number: k + 1,
            caption: caption.to_string(),
            key: Some(name.to_string()),
            message: format!("invalid value '{value}': {allowed}"),
        },
        other => Error::Panel {
            number: k + 1,
            caption: caption.to_string(),
            key: None,
            message: other.to_string(),
        },
    }
}

/// A `--panel` text's error, numbered, with the caption the text gives (if any).
fn numbered(e: Error, k: usize, text: &str) -> Error {
    let caption = text
        .split(';')
        .filter_map(|i| i.split_once('='))
        .find(|(key, _)| key.trim() == "caption")
        .map_or("", |(_, v)| v.trim());
    numbered_with(e, k, caption)
}

/// The figure of `config.panels`: each panel's keys over the figure's scene (flags and file).
fn paneled(
    args: &CompareArgs,
    matches: &ArgMatches,
    config: &Config,
) -> Result<figure::Figure, Error> {
    let mut panels = Vec::new();
    for (k, keys) in config.panels.iter().enumerate() {
        let caption = keys.caption.clone().unwrap_or_default();
        let one = || -> Result<figure::Panel, Error> {
            let mut own = Config::build_over(args.figure.flags(None, matches), Some(keys))?;
            if keys.shading.is_none() {
                own.scene.shading = config.scene.shading;
            }
            figure::check_truthful(&own.scene)?;
            let caption = keys
                .caption
                .clone()
                .unwrap_or_else(|| figure::mode_caption(own.scene.shading).to_string());
            Ok(figure::Panel {
                scene: own.scene,
                caption,
                overlays: Some(own.overlays),
            })
        };
        panels.push(one().map_err(|e| numbered_with(e, k, &caption))?);
    }
    Ok(figure::Figure::new(
        panels,
        config.layout(config.panels.len()),
        config.overlays,
    ))
}

/// `--specular-model phong,blinn` or `--normal-transform naive,correct`: one panel per value, in
/// the one shading mode given.
fn variants(config: &Config) -> Result<figure::Figure, Error> {
    use phong_figures::Object;
    if config.specular_models.len() > 1 && config.normal_transforms.len() > 1 {
        return Err(Error::invalid(
            "specular-model",
            config.specular_models.len(),
            "compare varies one list at a time: give several --specular-model or several --normal-transform values, not both",
        ));
    }
    if config.shadings.len() > 1 {
        return config.blame(Err(Error::invalid(
            "shading",
            config.shadings.len(),
            "with several --specular-model or --normal-transform values, give one --shading",
        )));
    }
    let scenes: Vec<(phong_figures::Scene, String)> = if config.specular_models.len() > 1 {
        config
            .specular_models
            .iter()
            .map(|&model| {
                let scene = phong_figures::Scene {
                    specular_model: model,
                    ..config.scene.clone()
                };
                (scene, figure::specular_caption(model).to_string())
            })
            .collect()
    } else {
        let Object::Ellipsoid { scale, .. } = config.scene.object else {
            return Err(Error::invalid(
                "normal-transform",
                "naive,correct",
                "a list of normal transforms needs --object ellipsoid",
            ));
        };
        config
            .normal_transforms
            .iter()
            .map(|&normals| {
                let scene = phong_figures::Scene {
                    object: Object::Ellipsoid { scale, normals },
                    ..config.scene.clone()
                };
                (scene, figure::normal_transform_caption(normals).to_string())
            })
            .collect()
    };
    let layout = config.layout(scenes.len());
    let panels = scenes
        .into_iter()
        .map(|(scene, caption)| figure::Panel::new(scene, caption))
        .collect();
    Ok(figure::Figure::new(panels, layout, config.overlays))
}
