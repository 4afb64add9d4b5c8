//! `phong-figures terms`: Ambient + Diffuse + Specular = Phong.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure};

use super::config::{Config, Flags};
use super::figure_args::{LayoutArgs, OverlayArgs, RunArgs};
use super::{SceneArgs, figure_run};

/// `phong-figures terms`.
#[derive(Args, Debug)]
pub struct TermsArgs {
    /// Every scene and lighting parameter.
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
    #[arg(short, long, default_value = "terms.png")]
    pub output: PathBuf,
}

/// Plans, then renders and writes the term breakdown.
pub fn run(args: &TermsArgs, matches: &ArgMatches) -> Result<(), Error> {
    let config = Config::build(Flags {
        scene: &args.scene,
        overlays: &args.overlays,
        layout: Some(&args.layout),
        run: &args.run,
        sweep: None,
        matches,
    })?;
    config.single(true, true)?;
    if figure_run::print_scene(&config, &args.run, "terms")? {
        return Ok(());
    }
    let plan = figure::terms(&config.scene, config.layout(4), config.overlays);
    figure_run::write_figure(&config, &plan, &args.output)
}
