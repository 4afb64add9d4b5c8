//! The command line: one module per subcommand, plus the scene flags they share.

mod diagram;
mod render;
mod scene_args;

use clap::{Parser, Subcommand};
use phong_figures::Error;

pub use diagram::DiagramArgs;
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
    /// A vector diagram of the lighting geometry: diffuse, specular, normals or lights.
    Diagram(DiagramArgs),
}

/// Runs one subcommand.
pub fn run(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Render(args) => render::run(&args),
        Command::Diagram(args) => diagram::run(&args),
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
