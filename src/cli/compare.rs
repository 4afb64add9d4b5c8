//! `phong-figures compare`: the same scene in several shading modes side by side.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure};

use super::config::{Config, Flags};
use super::figure_args::{LayoutArgs, OverlayArgs, RunArgs};
use super::{SceneArgs, figure_run};

/// `phong-figures compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// Every scene and lighting parameter; --shading takes a list [compare's default: flat,gouraud,phong].
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Overlays on every panel.
    #[command(flatten)]
    pub overlays: OverlayArgs,
    /// Panel arrangement.
    #[command(flatten)]
    pub layout: LayoutArgs,
    /// Scene file and threads.
    #[command(flatten)]
    pub run: RunArgs,
    /// The PNG file to write.
    #[arg(short, long, default_value = "compare.png")]
    pub output: PathBuf,
}

/// Plans, then renders and writes the comparison.
pub fn run(args: &CompareArgs, matches: &ArgMatches) -> Result<(), Error> {
    let mut config = Config::build(Flags {
        scene: &args.scene,
        overlays: &args.overlays,
        layout: Some(&args.layout),
        run: &args.run,
        sweep: None,
        matches,
    })?;
    // Without --shading (here or in the file), compare the three mesh-based modes.
    let from_file = config
        .file
        .as_ref()
        .is_some_and(|f| f.keys.shading.is_some());
    if matches.value_source("shading") != Some(clap::parser::ValueSource::CommandLine) && !from_file
    {
        use phong_figures::ShadingMode::*;
        config.shadings = vec![Flat, Gouraud, Phong];
    }
    config.single(false, true)?;
    if figure_run::print_scene(&config, &args.run, "compare")? {
        return Ok(());
    }
    let layout = config.layout(config.shadings.len());
    let plan = figure::compare(&config.scene, &config.shadings, layout, config.overlays);
    figure_run::write_figure(&config, &plan, &args.output)
}
