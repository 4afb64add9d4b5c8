//! `phong-figures compare`: the same scene in several shading modes side by side.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure, output};

use super::config::Config;
use super::figure_args::FigureArgs;
use super::figure_run;

/// `phong-figures compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The scene, overlays, layout and scene file; --shading takes a list [compare's default: flat,gouraud,phong].
    #[command(flatten)]
    pub figure: FigureArgs,
    /// The file to write: .png, .svg or .pdf (written atomically: a failed run leaves any old
    /// file intact).
    #[arg(short, long, default_value = "compare.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg or pdf [default: the
    /// output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = figure_run::parse_format)]
    pub format: Option<phong_figures::output::Format>,
}

/// Plans, then renders and writes the comparison.
pub fn run(args: &CompareArgs, matches: &ArgMatches) -> Result<(), Error> {
    let format = figure_run::format_of(&args.output, args.format, &output::STILL)?;
    let mut config = Config::build(args.figure.flags(None, matches))?;
    // Without --shading (here or in the file), compare the three mesh-based modes.
    if !config.shading_given {
        use phong_figures::ShadingMode::*;
        config.shadings = vec![Flat, Gouraud, Phong];
    }
    config.single(false, true)?;
    if figure_run::print_scene(&config, &args.figure.run, "compare")? {
        return Ok(());
    }
    let plan = if config.specular_models.len() > 1 || config.normal_transforms.len() > 1 {
        variants(&config)?
    } else {
        let layout = config.layout(config.shadings.len());
        figure::compare(&config.scene, &config.shadings, layout, config.overlays)
    };
    figure_run::write_figure(&config, &plan, &args.output, format)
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
