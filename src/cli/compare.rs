//! `phong-figures compare`: the same scene in several shading modes side by side.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure};

use super::config::Config;
use super::figure_args::FigureArgs;
use super::figure_run;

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
    /// The PNG file to write.
    #[arg(short, long, default_value = "compare.png")]
    pub output: PathBuf,
}

/// Plans, then renders and writes the comparison.
pub fn run(args: &CompareArgs, matches: &ArgMatches) -> Result<(), Error> {
    let mut config = Config::build(args.figure.flags(None, matches))?;
    let varies = config.specular_models.len() > 1 || config.normal_transforms.len() > 1;
    // Without --shading (here or in the file), compare the three mesh-based modes, or draw a
    // list of specular models or normal transforms in Phong shading.
    if !config.shading_given {
        use phong_figures::ShadingMode::*;
        config.shadings = if varies {
            vec![Phong]
        } else {
            vec![Flat, Gouraud, Phong]
        };
        config.scene.shading = config.shadings[0];
    }
    config.single(false, true)?;
    if figure_run::print_scene(&config, &args.figure.run, "compare")? {
        return Ok(());
    }
    let plan = if varies {
        variants(&config)?
    } else {
        let layout = config.layout(config.shadings.len());
        figure::compare(&config.scene, &config.shadings, layout, config.overlays)
    };
    figure_run::write_figure(&config, &plan, &args.output)
}

/// `--specular-model phong,blinn` or `--normal-transform naive,correct`: one panel per value, in
/// the one shading mode given.
fn variants(config: &Config) -> Result<figure::Figure, Error> {
    use phong_figures::object::Object;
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
