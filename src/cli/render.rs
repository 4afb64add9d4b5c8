//! `phong-figures render`: one sphere, one mode, one PNG.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::output::Format;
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
    /// Make the image this wide, in centimetres at --dpi (overrides --size).
    #[arg(long, allow_hyphen_values = true)]
    pub width_cm: Option<f32>,
    /// A title over the picture (the sphere then sits on a sheet with margins, like a figure).
    #[arg(long, allow_hyphen_values = true)]
    pub title: Option<String>,
    /// A caption under the picture (as --title: on a sheet with margins).
    #[arg(long, allow_hyphen_values = true)]
    pub caption: Option<String>,
    /// The file to write: .png, .svg or .pdf (written atomically: a failed run leaves any old
    /// file intact).
    #[arg(short, long, default_value = "figure.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg or pdf [default: the
    /// output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = figure_run::parse_format)]
    pub format: Option<phong_figures::output::Format>,
    /// Print the mesh's vertex and triangle counts (for the cube and the cylinder: with face
    /// normals and with averaged or split normals, the lecture's indexed-draw point) and exit.
    #[arg(long)]
    pub print_mesh: bool,
}

/// The settings `render` draws with, merged and checked (one mode, one shininess); `serve`
/// draws through this too.
pub fn configure(args: &RenderArgs, matches: &ArgMatches) -> Result<Config, Error> {
    let mut config = Config::build(Flags {
        scene: &args.scene,
        overlays: &args.overlays,
        layout: None,
        run: &args.run,
        sweep: None,
        matches,
    })?;
    if let Some(cm) = args.width_cm.or(config.width_cm) {
        config.scene.size = width_cm_to_px(cm, config.scene.dpi)?;
        config.width_cm = Some(cm);
    }
    config.title = args.title.clone().or(config.title.take());
    config.caption = args.caption.clone().or(config.caption.take());
    config.single(true, true)?;
    phong_figures::figure::check_truthful(&config.scene)?;
    Ok(config)
}

/// Validates everything, then renders and writes the PNG.
pub fn run(args: &RenderArgs, matches: &ArgMatches) -> Result<(), Error> {
    // One frame, then the process ends: no later frame would use a kept copy of its mesh.
    phong_figures::without_mesh_cache(|| render_one(args, matches))
}

/// [`run`]'s one frame (or one-panel figure), written.
fn render_one(args: &RenderArgs, matches: &ArgMatches) -> Result<(), Error> {
    let format = figure_run::format_of(&args.output, args.format, &output::STILL)?;
    let config = configure(args, matches)?;
    if figure_run::print_scene(&config, &args.run, "render")? {
        return Ok(());
    }
    if args.print_mesh {
        print!("{}", phong_figures::mesh_report(&config.scene)?);
        return Ok(());
    }
    let (title, caption) = (config.title.clone(), config.caption.clone());
    if title.is_some() || caption.is_some() {
        // A one-panel figure: the panel, its caption, the title, the sheet's margins.
        if format != Format::Png {
            let flag = if title.is_some() { "title" } else { "caption" };
            return Err(Error::invalid(
                flag,
                title.or(caption).unwrap_or_default(),
                "a titled or captioned render is written as PNG only for now; write a PNG, or leave out --title and --caption",
            ));
        }
        let panel = phong_figures::figure::Panel {
            scene: config.scene.clone(),
            caption: config.caption.clone().unwrap_or_default(),
            overlays: Some(config.overlays),
        };
        let layout = phong_figures::figure::Layout {
            columns: Some(1),
            ..config.layout(1)
        };
        let mut plan = phong_figures::figure::Figure::new(vec![panel], layout, config.overlays);
        plan.title = config.title.clone().unwrap_or_default();
        return figure_run::write_figure(&config, &plan, &args.output, format);
    }
    output::check_writable(&args.output)?;
    phong_figures::budget::check_scene(&config.scene, config.overlays)?;
    output::write_atomic(&args.output, &figure_run::render_bytes(&config, format)?)
}

/// A number as a person would write it: `1e30`, not thirty-one digits.
fn compact(x: f32) -> String {
    let plain = x.to_string();
    if plain.len() > 12 {
        format!("{x:e}")
    } else {
        plain
    }
}

/// `--width-cm` at `dpi` in whole pixels, refused by name when it is not a positive number or
/// gives an image too small or too large to draw.
pub fn width_cm_to_px(cm: f32, dpi: f32) -> Result<u32, Error> {
    if !(cm.is_finite() && cm > 0.0) {
        return Err(Error::invalid("width-cm", cm, "must be a number > 0"));
    }
    let px = (cm / 2.54 * dpi).round();
    let max = phong_figures::scene::max_size();
    if !(16.0..=max as f32).contains(&px) {
        let cm_of = |px: f32| px / dpi * 2.54;
        let rule = format!(
            "the image would be {} px wide at --dpi {dpi}; 16 to {max} px are allowed \
             ({:.2} to {:.1} cm at this dpi)",
            compact(px),
            cm_of(16.0),
            cm_of(max as f32)
        );
        return Err(Error::invalid("width-cm", compact(cm), rule));
    }
    Ok(px as u32)
}
