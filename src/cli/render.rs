//! `phong-figures render`: one sphere, one mode, one PNG.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::figure::{render_panel, vector};
use phong_figures::output::Format;
use phong_figures::{Error, output};

use super::config::{Config, Flags};
use super::figure_args::{OverlayArgs, RunArgs};
use super::{SceneArgs, figure_run};

/// `phong-figures render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Every scene and lighting parameter.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Overlays on the sphere.
    #[command(flatten)]
    pub overlays: OverlayArgs,
    /// Scene file.
    #[command(flatten)]
    pub run: RunArgs,
    /// The file to write: .png, .svg or .pdf (written atomically: a failed run leaves any old
    /// file intact).
    #[arg(short, long, default_value = "figure.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg or pdf [default: the
    /// output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = figure_run::parse_format)]
    pub format: Option<phong_figures::output::Format>,
}

/// Validates everything, then renders and writes the PNG.
pub fn run(args: &RenderArgs, matches: &ArgMatches) -> Result<(), Error> {
    let format = figure_run::format_of(&args.output, args.format, &output::STILL)?;
    let config = Config::build(Flags {
        scene: &args.scene,
        overlays: &args.overlays,
        layout: None,
        run: &args.run,
        sweep: None,
        matches,
    })?;
    config.single(true, true)?;
    if figure_run::print_scene(&config, &args.run, "render")? {
        return Ok(());
    }
    output::check_writable(&args.output)?;
    match format {
        Format::Svg => {
            let svg = phong_figures::svg::render_with(&config.scene, config.overlays)?;
            output::write_atomic(&args.output, svg.as_bytes())
        }
        Format::Pdf => {
            let drawing = vector::render(&config.scene, config.overlays)?;
            output::write_atomic(&args.output, &phong_figures::pdf::drawing(&drawing)?)
        }
        _ => {
            let pixmap = render_panel(&config.scene, config.overlays)?;
            figure_run::write_png(&config, &pixmap, &args.output)
        }
    }
}
