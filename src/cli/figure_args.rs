//! Flags every figure shares beyond the scene: overlays, layout, the scene file.

use std::path::PathBuf;

use clap::Args;
use phong_figures::figure::NormalKind;

use super::SceneArgs;

/// `--wireframe`, `--normals`, `--light-arrow`: drawn over every panel.
#[derive(Args, Debug, Clone, Default)]
pub struct OverlayArgs {
    /// Draw the triangle edges over each panel.
    #[arg(long)]
    pub wireframe: bool,
    /// Draw normals as arrows: one per face (from its centroid) or one per vertex (averaged).
    #[arg(long, value_enum)]
    pub normals: Option<NormalKind>,
    /// Draw an arrow along the direction the light travels, ending where the surface faces it.
    #[arg(long)]
    pub light_arrow: bool,
}

/// `--width-cm`, `--columns`, `--caption-pt`: how panels are arranged on the sheet.
#[derive(Args, Debug, Clone)]
pub struct LayoutArgs {
    /// Make the whole figure this wide, in centimetres at --dpi (overrides --size).
    #[arg(long, allow_hyphen_values = true)]
    pub width_cm: Option<f32>,
    /// Panels per row (0: one row of up to 5 panels, else a near-square grid).
    #[arg(long, default_value_t = 0)]
    pub columns: u32,
    /// Caption size in points (shrunk only where a caption would not fit its panel).
    #[arg(long, default_value_t = 9.0, allow_hyphen_values = true)]
    pub caption_pt: f32,
    /// A title over the whole figure.
    #[arg(long, allow_hyphen_values = true)]
    pub title: Option<String>,
}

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
