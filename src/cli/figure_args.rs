//! Flags every figure shares beyond the scene: overlays, layout, the scene file.

use std::path::PathBuf;

use clap::Args;

use super::SceneArgs;
pub use super::params::{LayoutArgs, OverlayArgs};

/// `--scene`, `--print-scene`: where the values come from.
#[derive(Args, Debug, Clone, Default)]
pub struct RunArgs {
    /// Read every flag from a TOML file (keys named like the flags); flags given here win.
    #[arg(long, value_name = "FILE.toml")]
    pub scene: Option<PathBuf>,
    /// Print the full effective scene as TOML on stdout and exit without rendering.
    #[arg(long)]
    pub print_scene: bool,
}

/// The flags of every multi-panel figure (`compare`, `terms`, `sweep`): the scene, overlays,
/// layout and scene file.
#[derive(Args, Debug)]
pub struct FigureArgs {
    /// Every scene and lighting parameter.
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Overlays on every panel.
    #[command(flatten)]
    pub overlays: OverlayArgs,
    /// Panel arrangement.
    #[command(flatten)]
    pub layout: LayoutArgs,
    /// The scene file.
    #[command(flatten)]
    pub run: RunArgs,
}
