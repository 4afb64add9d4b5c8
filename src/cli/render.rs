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
    /// The file to write: PNG, or SVG if it ends in .svg (written atomically: a failed run
    /// leaves any old file intact).
    #[arg(short, long, default_value = "figure.png")]
    pub output: PathBuf,
    /// Print the mesh's vertex and triangle counts (for the cube and the cylinder: with face
    /// normals and with averaged or split normals, the lecture's indexed-draw point) and exit.
    #[arg(long)]
    pub print_mesh: bool,
}

/// Validates everything, then renders and writes the PNG.
pub fn run(args: &RenderArgs, matches: &ArgMatches) -> Result<(), Error> {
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
    if args.print_mesh {
        print!("{}", phong_figures::solid::mesh_report(&config.scene)?);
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
