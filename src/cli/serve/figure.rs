//! An [`Invocation`] drawn by the command line's own code: clap parses its argv, then
//! `render::configure` or `compare::configure` + `compare::plan`, then `figure_run`'s
//! rendering and PNG encoding. Only the last step differs: bytes are returned, not written.

use clap::{CommandFactory, FromArgMatches};
use phong_figures::Error;
use phong_figures::figure::{self, Grid};
use phong_figures::output::Format;
use phong_figures::{Light, LightKind};

use super::Limits;
use super::query::Invocation;
use crate::cli::config::Config;
use crate::cli::{Cli, Command, compare, figure_run, render};

/// Most panels in one figure.
pub const MAX_PANELS: usize = 8;

/// A figure ready to draw: its settings and, for a comparison, its panels.
pub struct Planned {
    /// The merged settings.
    pub config: Config,
    /// The panels (`None` for `render`, which draws the one scene without a sheet).
    pub figure: Option<figure::Figure>,
    /// The subcommand, for the scene file's header.
    pub subcommand: &'static str,
}

/// What the page needs to map a pointer to a panel's sphere: panel side, then each panel's
/// top-left corner on the sheet (`512;0,0` for one panel).
pub fn layout_header(planned: &Planned) -> String {
    match &planned.figure {
        None => format!("{};0,0", planned.config.scene.size),
        Some(f) => f
            .grid()
            .map_or_else(|_| String::new(), |grid| grid_header(&grid)),
    }
}

fn grid_header(grid: &Grid) -> String {
    let origins: Vec<String> = (0..grid.count)
        .map(|k| {
            let (x, y) = grid.panel_origin(k);
            format!("{x},{y}")
        })
        .collect();
    format!("{};{}", grid.panel, origins.join(";"))
}

/// Parses and plans the invocation as the command line would, then checks the server's limits.
/// The `Err` is the line the command line prints on stderr.
pub fn plan(invocation: &Invocation, limits: &Limits) -> Result<Planned, String> {
    let matches = Cli::command()
        .try_get_matches_from(invocation.argv())
        .map_err(clap_line)?;
    let cli = Cli::from_arg_matches(&matches).map_err(clap_line)?;
    let sub = matches.subcommand().map_or(&matches, |(_, m)| m);
    let line = |e: Error| format!("error: {e}");
    let planned = match &cli.command {
        Command::Render(args) => Planned {
            config: render::configure(args, sub).map_err(line)?,
            figure: None,
            subcommand: "render",
        },
        Command::Compare(args) => {
            let config = compare::configure(args, sub).map_err(line)?;
            let figure = compare::plan(args, sub, &config).map_err(line)?;
            config.blame(figure.panel_scenes()).map_err(line)?;
            Planned {
                config,
                figure: Some(figure),
                subcommand: "compare",
            }
        }
        _ => unreachable!("invariant broken: query::parse makes only render and compare"),
    };
    within(&planned, limits).map_err(line)?;
    Ok(planned)
}

/// Refuses a figure larger than `--max-size`/`--max-vertices` allow, or of too many panels.
fn within(planned: &Planned, limits: &Limits) -> Result<(), Error> {
    let scene = &planned.config.scene;
    let (size, panels) = match &planned.figure {
        None => (scene.size, 1),
        Some(f) => (f.grid()?.panel, f.panels.len()),
    };
    if size > limits.max_size {
        return Err(Error::invalid(
            "size",
            size,
            format!(
                "this server draws panels of at most {} px (serve --max-size)",
                limits.max_size
            ),
        ));
    }
    if scene.vertices > limits.max_vertices {
        return Err(Error::invalid(
            "vertices",
            scene.vertices,
            format!(
                "this server meshes at most {} vertices (serve --max-vertices)",
                limits.max_vertices
            ),
        ));
    }
    if panels > MAX_PANELS {
        return Err(Error::invalid(
            "shading",
            panels,
            format!("this server draws at most {MAX_PANELS} panels"),
        ));
    }
    // Light samples per pixel: one per light, `area_samples` per area light. A 512 px panel
    // under one area light of 4096 samples takes about 27 s of CPU: the budget keeps a request
    // near the cost of 16 full-size panels of one light.
    let samples: u64 = if scene.lights.is_empty() {
        1
    } else {
        let per_light = |l: &Light| match l.kind {
            LightKind::Area { .. } => u64::from(scene.area_samples),
            _ => 1,
        };
        scene.lights.iter().map(per_light).sum()
    };
    let budget = 16 * u64::from(limits.max_size).pow(2);
    let work = panels as u64 * u64::from(size).pow(2) * samples;
    if work > budget {
        return Err(Error::invalid(
            "area-samples",
            scene.area_samples,
            format!(
                "this figure would shade {work} light samples; this server shades at most {budget} (panels × size² × samples per pixel, 16 × (serve --max-size)²)"
            ),
        ));
    }
    Ok(())
}

/// The bytes the command line writes for this figure as a PNG, SVG or PDF (the same function
/// `render` and `compare` write through).
pub fn still(planned: &Planned, format: Format) -> Result<Vec<u8>, String> {
    let line = |e: Error| format!("error: {e}");
    match &planned.figure {
        None => figure_run::render_bytes(&planned.config, format).map_err(line),
        Some(f) => figure_run::figure_bytes(&planned.config, f, format).map_err(line),
    }
}

/// The scene file `--print-scene` prints for this figure.
pub fn scene_toml(planned: &Planned) -> Result<String, String> {
    figure_run::scene_toml(&planned.config, planned.subcommand).map_err(|e| format!("error: {e}"))
}

/// clap's first line, as `main` prints it.
fn clap_line(e: clap::Error) -> String {
    let rendered = e.render().to_string();
    rendered
        .lines()
        .next()
        .unwrap_or("error: invalid arguments")
        .to_string()
}
