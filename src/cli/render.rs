//! `phong-figures render`: one sphere, one mode, one PNG.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::figure::render_panel;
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
    /// Make the image this wide, in centimetres at --dpi (overrides --size).
    #[arg(long, allow_hyphen_values = true)]
    pub width_cm: Option<f32>,
    /// The file to write: PNG, or SVG if it ends in .svg (written atomically: a failed run
    /// leaves any old file intact).
    #[arg(short, long, default_value = "figure.png")]
    pub output: PathBuf,
}

/// Validates everything, then renders and writes the PNG.
pub fn run(args: &RenderArgs, matches: &ArgMatches) -> Result<(), Error> {
    let mut config = Config::build(Flags {
        scene: &args.scene,
        overlays: &args.overlays,
        layout: None,
        run: &args.run,
        sweep: None,
        matches,
    })?;
    if let Some(cm) = args.width_cm.or(config.width_cm) {
        config.scene.size = width_cm_to_px(cm, config.scene.dpi)?;
        config.width_cm = Some(cm);
    }
    config.single(true, true)?;
    phong_figures::figure::check_truthful(&config.scene)?;
    if figure_run::print_scene(&config, &args.run, "render")? {
        return Ok(());
    }
    output::check_writable(&args.output)?;
    if super::diagram::is_svg(&args.output) {
        let svg = phong_figures::svg::render(&config.scene)?;
        return output::write_atomic(&args.output, svg.as_bytes());
    }
    let pixmap = render_panel(&config.scene, config.overlays)?;
    figure_run::write_png(&config, &pixmap, &args.output)
}

/// `--width-cm` at `dpi` in whole pixels, refused by name when it is not a positive number or
/// gives an image too small or too large to draw.
pub fn width_cm_to_px(cm: f32, dpi: f32) -> Result<u32, Error> {
    if !(cm.is_finite() && cm > 0.0) {
        return Err(Error::invalid("width-cm", cm, "must be a number > 0"));
    }
    let px = (cm / 2.54 * dpi).round();
    let max = phong_figures::scene::max_size();
    if !(16.0..=max as f32).contains(&px) {
        let rule =
            format!("the image would be {px} px wide at --dpi {dpi}; 16 to {max} px are allowed");
        return Err(Error::invalid("width-cm", cm, rule));
    }
    Ok(px as u32)
}
