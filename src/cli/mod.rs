//! The command line: one module per subcommand, plus the flags they share.

mod compare;
mod config;
mod figure_args;
mod figure_run;
mod render;
mod scene_args;
mod scene_file;
mod scene_print;
mod sweep;
mod terms;

use clap::{ArgMatches, Parser, Subcommand};
use phong_figures::Error;

pub use render::RenderArgs;
pub use scene_args::SceneArgs;

/// Teaching figures of the Phong lighting model: a sphere shaded flat, Gouraud, Phong or
/// analytically, rendered on the CPU to PNG.
#[derive(Parser, Debug)]
#[command(name = "phong-figures", version, about, long_about = None)]
pub struct Cli {
    /// What to draw.
    #[command(subcommand)]
    pub command: Command,
}

/// The figures the tool makes.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// One lit sphere in one shading mode.
    Render(RenderArgs),
    /// The same scene in several shading modes side by side (default flat,gouraud,phong).
    Compare(compare::CompareArgs),
    /// Ambient + Diffuse + Specular = Phong: each term alone, then their sum.
    Terms(terms::TermsArgs),
    /// One panel per shininess value (or per value of another material parameter).
    Sweep(sweep::SweepArgs),
}

/// Runs one subcommand; `matches` are the parsed arguments `cli` came from (they tell which
/// flags were given on the command line, so those win over a scene file).
pub fn run(cli: Cli, matches: &ArgMatches) -> Result<(), Error> {
    let sub = matches.subcommand().map_or(matches, |(_, m)| m);
    match cli.command {
        Command::Render(args) => render::run(&args, sub),
        Command::Compare(args) => compare::run(&args, sub),
        Command::Terms(args) => terms::run(&args, sub),
        Command::Sweep(args) => sweep::run(&args, sub),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cli_is_well_formed() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }
}
