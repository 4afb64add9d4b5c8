//! The command line: one module per subcommand, plus the flags they share.

mod compare;
mod config;
mod diagram;
mod figure_args;
mod figure_run;
mod params;
mod render;
#[cfg(any(test, fuzzing))]
pub mod robust;
mod scene_args;
mod scene_file;
mod scene_print;
mod serve;
mod sweep;
mod terms;
mod tradeoff;

use clap::{ArgMatches, Parser, Subcommand};
use phong_figures::Error;

pub use diagram::DiagramArgs;
pub use render::RenderArgs;
pub use scene_args::SceneArgs;
pub use tradeoff::TradeoffArgs;

/// Teaching figures of the Phong lighting model: a sphere shaded flat, Gouraud, Phong or
/// analytically, rendered on the CPU to PNG.
#[derive(Parser, Debug)]
#[command(name = "phong-figures", version, about, long_about = None)]
pub struct Cli {
    /// What to draw.
    #[command(subcommand)]
    pub command: Command,
    /// Threads to render with [default: all cores]; the output is the same on any number.
    #[arg(long, global = true, value_name = "N")]
    pub threads: Option<usize>,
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
    /// A vector diagram of the lighting geometry: diffuse, specular, normals or lights.
    Diagram(DiagramArgs),
    /// Speed against accuracy: flat, Gouraud and Phong over a ladder of mesh sizes, timed and
    /// measured against the analytic reference; a table, CSV and a chart.
    Tradeoff(TradeoffArgs),
    /// A live page on a local web server: the figure follows sliders and dragging, and exports
    /// exactly what is shown, with the command line that writes the same bytes.
    Serve(serve::ServeArgs),
}

/// What Ctrl-C (SIGINT, SIGTERM) does instead of exiting, for a subcommand that stops itself
/// cleanly (`serve`); `main` installs the one signal handler and calls this from it.
pub static ON_INTERRUPT: std::sync::OnceLock<Box<dyn Fn() + Send + Sync>> =
    std::sync::OnceLock::new();

/// The most `--threads`: far more than any machine's cores (the work is split into bands, so
/// more threads than cores only cost memory and start-up time).
pub const MAX_THREADS: usize = 1024;

/// Runs one subcommand on a pool of `--threads` workers; `matches` are the parsed arguments
/// `cli` came from (they tell which flags were given on the command line, so those win over a
/// scene file).
pub fn run(cli: Cli, matches: &ArgMatches) -> Result<(), Error> {
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(threads) = cli.threads {
        if threads == 0 || threads > MAX_THREADS {
            return Err(Error::invalid(
                "threads",
                threads,
                format!("must be between 1 and {MAX_THREADS}"),
            ));
        }
        pool = pool.num_threads(threads);
    }
    let pool = pool
        .build()
        .map_err(|e| Error::invalid("threads", cli.threads.unwrap_or(0), e.to_string()))?;
    let sub = matches.subcommand().map_or(matches, |(_, m)| m);
    pool.install(|| match &cli.command {
        Command::Render(args) => render::run(args, sub),
        Command::Compare(args) => compare::run(args, sub),
        Command::Terms(args) => terms::run(args, sub),
        Command::Sweep(args) => sweep::run(args, sub),
        Command::Diagram(args) => diagram::run(args),
        Command::Tradeoff(args) => tradeoff::run(args, sub),
        Command::Serve(args) => serve::run(args),
    })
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
