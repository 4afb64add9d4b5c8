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
    let text = toml::to_string(&config.to_file()).map_err(|e| Error::Encode(e.to_string()))?;
    println!("# phong-figures {subcommand}: the full effective scene.");
    println!("# Regenerate with: phong-figures {subcommand} --scene THIS_FILE.toml -o FIGURE.png");
    print!("{text}");
    Ok(true)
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

/// Renders every panel of `figure`, with a progress bar on stderr only when it is a terminal.
pub fn render_panels(figure: &Figure) -> Result<Vec<Pixmap>, Error> {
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
    let panels = figure.render_panels(&options);
    bar.finish_and_clear();
    panels
}

/// Renders the figure and writes it to `path` as a PNG, SVG or PDF.
pub fn write_figure(
    config: &Config,
    figure: &Figure,
    path: &Path,
    format: Format,
) -> Result<(), Error> {
    check(config, figure, path)?;
    match format {
        Format::Png => {
            let (_, sheet) = render(figure)?;
            write_png(config, &sheet, path)
        }
        Format::Svg => output::write_atomic(path, svg::figure(figure)?.as_bytes()),
        Format::Pdf => output::write_atomic(path, &pdf::drawing(&vector::figure(figure)?)?),
        Format::Gif | Format::Apng => Err(Error::invalid(
            "output",
            path.display(),
            "a still figure is written as .png, .svg or .pdf",
        )),
    }
}

/// What is refused before any rendering: an invalid panel scene (pointed at the scene file where
/// it came from), then an output `path` that cannot be written.
pub fn check(config: &Config, figure: &Figure, path: &Path) -> Result<(), Error> {
    config.blame(figure.panel_scenes())?;
    output::check_writable(path)
}

/// Renders every panel and composes them into the sheet; returns both.
pub fn render(figure: &Figure) -> Result<(Vec<Pixmap>, Pixmap), Error> {
    let panels = render_panels(figure)?;
    let sheet = figure.compose(&panels)?;
    Ok((panels, sheet))
}

/// Encodes a pixmap at the configured dpi and compression and writes it atomically.
pub fn write_png(config: &Config, pixmap: &Pixmap, path: &Path) -> Result<(), Error> {
    let png = output::encode_png(pixmap, config.scene.dpi, config.png.into())?;
    output::write_atomic(path, &png)
}
