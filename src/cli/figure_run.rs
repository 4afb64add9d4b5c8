//! What every figure subcommand does once its [`Figure`] is planned: print the scene, or render
//! it (with a progress bar when stderr is a terminal) and write it atomically in the format its
//! file name (or `--format`) asks for.

use std::io::IsTerminal;
use std::path::Path;

use phong_figures::figure::{Figure, RenderOptions, vector};
use phong_figures::output::Format;
use phong_figures::{Error, output, pdf, svg};
use tiny_skia::Pixmap;

use super::config::Config;
use super::figure_args::RunArgs;

/// Prints the effective scene as TOML if `--print-scene` was given; returns whether it did.
pub fn print_scene(config: &Config, run: &RunArgs, subcommand: &str) -> Result<bool, Error> {
    if !run.print_scene {
        return Ok(false);
    }
    print!("{}", scene_toml(config, subcommand)?);
    Ok(true)
}

/// The effective scene as the TOML `--print-scene` prints, with its two comment lines.
pub fn scene_toml(config: &Config, subcommand: &str) -> Result<String, Error> {
    let text = toml::to_string(&config.to_file()).map_err(|e| Error::SceneText(e.to_string()))?;
    Ok(format!(
        "# phong-figures {subcommand}: the full effective scene.\n\
         # Regenerate with: phong-figures {subcommand} --scene THIS_FILE.toml -o FIGURE.png\n\
         {text}"
    ))
}

/// `--format`: a format's name, whatever the file is called.
pub fn parse_format(text: &str) -> Result<Format, String> {
    Format::from_name(text).ok_or_else(|| {
        let names: Vec<&str> = Format::ALL.iter().map(|f| f.name()).collect();
        format!("'{text}' is not a format; use {}", names.join(", "))
    })
}

/// The format `path` will be written in (`--format`, else its extension), refused naming
/// `--output` unless one of `allowed`. Called first, before any work.
pub fn format_of(path: &Path, given: Option<Format>, allowed: &[Format]) -> Result<Format, Error> {
    Format::for_path("output", path, given, allowed)
}

/// Renders every panel of `figure` and composes them into the sheet; returns both. A progress
/// bar counts the panels on stderr, only when it is a terminal.
pub fn render(figure: &Figure) -> Result<(Vec<Pixmap>, Pixmap), Error> {
    let count = figure.panels.len() as u64;
    let bar = if std::io::stderr().is_terminal() && count > 1 {
        indicatif::ProgressBar::new(count)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let tick = || bar.inc(1);
    let options = RenderOptions {
        serial: false,
        progress: Some(&tick),
    };
    // The panels share the pool `--threads` set up for the whole command.
    let rendered = figure.render_with_panels(&options);
    bar.finish_and_clear();
    rendered
}

/// Renders the figure and writes it to `path` as a PNG, SVG or PDF.
pub fn write_figure(
    config: &Config,
    figure: &Figure,
    path: &Path,
    format: Format,
) -> Result<(), Error> {
    check(config, figure, path)?;
    output::write_atomic(path, &figure_bytes(config, figure, format)?)
}

/// The bytes `render` writes for its one panel (no title or caption) as a PNG, SVG or PDF.
pub fn render_bytes(config: &Config, format: Format) -> Result<Vec<u8>, Error> {
    let (scene, overlays) = (&config.scene, config.overlays);
    match format {
        Format::Svg => Ok(svg::render_with(scene, overlays, config.png)?.into_bytes()),
        Format::Pdf => pdf::drawing(&vector::render(scene, overlays)?),
        _ => encode_png(
            config,
            &phong_figures::figure::render_panel(scene, overlays)?,
        ),
    }
}

/// The bytes of `figure` as a PNG, SVG or PDF, rendered.
pub fn figure_bytes(config: &Config, figure: &Figure, format: Format) -> Result<Vec<u8>, Error> {
    match format {
        Format::Png => {
            let (_, sheet) = render(figure)?;
            encode_png(config, &sheet)
        }
        Format::Svg => Ok(svg::figure(figure, config.png)?.into_bytes()),
        Format::Pdf => pdf::drawing(&vector::figure(figure)?),
        Format::Gif | Format::Apng => Err(Error::invalid(
            "format",
            format.name(),
            "a still figure is written as .png, .svg or .pdf",
        )),
    }
}

/// What is refused before any rendering: an invalid panel scene (pointed at the scene file where
/// it came from), then an output `path` that cannot be written.
pub fn check(config: &Config, figure: &Figure, path: &Path) -> Result<(), Error> {
    config.blame(figure.panel_scenes())?;
    let (flag, value) = match config.width_cm {
        Some(cm) => ("width-cm", Some(cm.to_string())),
        None => ("size", None),
    };
    let threads = rayon::current_num_threads();
    phong_figures::budget::check_figure(figure, threads, flag, value)?;
    output::check_writable(path)
}

/// The PNG bytes of `pixmap` at the figure's resolution and PNG setting.
pub fn encode_png(config: &Config, pixmap: &Pixmap) -> Result<Vec<u8>, Error> {
    output::encode_png(pixmap, config.scene.dpi, config.png)
}
