//! `phong-figures terms`: Ambient + Diffuse + Specular = Phong.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::{Error, figure, output};

use super::config::Config;
use super::figure_args::FigureArgs;
use super::figure_run;

/// `phong-figures terms`.
#[derive(Args, Debug)]
pub struct TermsArgs {
    /// The scene, overlays, layout and scene file.
    #[command(flatten)]
    pub figure: FigureArgs,
    /// The file to write: .png, .svg or .pdf (written atomically: a failed run leaves any old
    /// file intact).
    #[arg(short, long, default_value = "terms.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg or pdf [default: the
    /// output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = figure_run::parse_format)]
    pub format: Option<phong_figures::output::Format>,
}

/// Plans, then renders and writes the term breakdown.
pub fn run(args: &TermsArgs, matches: &ArgMatches) -> Result<(), Error> {
    let format = figure_run::format_of(&args.output, args.format, &output::STILL)?;
    let config = Config::build(args.figure.flags(None, matches))?;
    config.single(true, true)?;
    if figure_run::print_scene(&config, &args.figure.run, "terms")? {
        return Ok(());
    }
    let mut plan = figure::terms(&config.scene, config.layout(4), config.overlays);
    plan.title = config.title.clone().unwrap_or_default();
    figure_run::write_figure(&config, &plan, &args.output, format)
}
