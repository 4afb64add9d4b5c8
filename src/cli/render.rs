//! `phong-figures render`: one sphere, one mode, one PNG.

use std::path::PathBuf;

use clap::Args;
use phong_figures::{Error, output};

use super::SceneArgs;

/// `phong-figures render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Every scene and lighting parameter.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The file to write: PNG, or SVG if it ends in .svg (written atomically: a failed run
    /// leaves any old file intact).
    #[arg(short, long, default_value = "figure.png")]
    pub output: PathBuf,
}

/// Validates everything, then renders and writes the PNG.
pub fn run(args: &RenderArgs) -> Result<(), Error> {
    let scene = args.scene.to_scene();
    scene.validate()?;
    output::check_writable(&args.output)?;
    if super::diagram::is_svg(&args.output) {
        let svg = phong_figures::svg::render(&scene)?;
        return output::write_atomic(&args.output, svg.as_bytes());
    }
    let pixmap = phong_figures::render(&scene)?;
    let png = output::encode_png(&pixmap, scene.dpi, args.scene.png.into())?;
    output::write_atomic(&args.output, &png)
}
