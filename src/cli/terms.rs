//! `phong-figures terms`: Ambient + Diffuse + Specular = Phong.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure};

use super::config::Config;
use super::figure_args::FigureArgs;
use super::figure_run;

/// `phong-figures terms`.
#[derive(Args, Debug)]
pub struct TermsArgs {
    /// The scene, overlays, layout and scene file.
    #[command(flatten)]
    pub figure: FigureArgs,
    /// The PNG file to write.
    #[arg(short, long, default_value = "terms.png")]
    pub output: PathBuf,
}

/// Plans, then renders and writes the term breakdown.
pub fn run(args: &TermsArgs, matches: &ArgMatches) -> Result<(), Error> {
    let config = Config::build(args.figure.flags(None, matches))?;
    config.single(true, true)?;
    if figure_run::print_scene(&config, &args.figure.run, "terms")? {
        return Ok(());
    }
    let mut plan = figure::terms(&config.scene, config.layout(4), config.overlays);
    plan.title = config.title.clone().unwrap_or_default();
    figure_run::write_figure(&config, &plan, &args.output)
}
