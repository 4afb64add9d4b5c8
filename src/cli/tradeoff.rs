//! `phong-figures tradeoff`: each mode over a ladder of mesh sizes, timed and measured.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::scene::{MAX_VERTICES, MIN_VERTICES};
use phong_figures::tradeoff::{self, MODES, Measurement};
use phong_figures::{Error, output};

use super::SceneArgs;
use super::config::{Config, Flags};
use super::figure_args::{OverlayArgs, RunArgs};

/// `phong-figures tradeoff`.
#[derive(Args, Debug)]
#[command(mut_arg("vertices", |a| a.long("single-vertices").hide(true)))]
#[command(mut_arg("shading", |a| a.hide(true)))]
pub struct TradeoffArgs {
    /// Every scene and lighting parameter (`--shading` is ignored: all of flat, gouraud and
    /// phong are measured against analytic).
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The mesh sizes to measure, as approximate vertex counts.
    #[arg(
        long = "vertices",
        id = "ladder",
        value_name = "N,N,…",
        value_delimiter = ',',
        default_value = "25,100,400,1600,6400,25600"
    )]
    pub ladder: Vec<u32>,
    /// Warm renders per mode and mesh size; times are their medians.
    #[arg(long, default_value_t = 9)]
    pub repeats: usize,
    /// Write the measurements as CSV, one row per mode × mesh size after a header row:
    /// mode, vertices, triangles, edge_length (mean, sphere radius 1), ms_triangulate,
    /// ms_normals, ms_shade, ms_encode, ms_total (milliseconds, medians), rmse, max_error,
    /// rmse_highlight (8-bit levels over the interior: the pixels within r ≤ 0.9 where the
    /// exact surface is seen two pixels around, all of a solid's such pixels; and over its
    /// pixels where the analytic specular term > 0.1; empty if none), rmse_float (levels,
    /// before rounding).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write a log–log chart of error against time per frame (.png, .svg or .pdf).
    #[arg(long, value_name = "FILE.png|svg|pdf")]
    pub plot: Option<PathBuf>,
    /// Measure nothing: read the rows from a CSV written by `--csv` and print, plot or write
    /// them (to redraw a chart with the times of a quiet run).
    #[arg(long, value_name = "FILE.csv", conflicts_with = "csv")]
    pub from_csv: Option<PathBuf>,
}

/// Validates everything, measures, prints the table and the convergence orders, writes files.
pub fn run(args: &TradeoffArgs, matches: &ArgMatches) -> Result<(), Error> {
    // The scene as every figure reads it (the sun, the terrain's default light), so every flag
    // tradeoff accepts takes effect.
    let (overlays, run) = (OverlayArgs::default(), RunArgs::default());
    let config = Config::build(Flags {
        scene: &args.scene,
        overlays: &overlays,
        layout: None,
        run: &run,
        sweep: None,
        matches,
    })?;
    let scene = config.scene;
    let allowed = MIN_VERTICES..=MAX_VERTICES;
    if let Some(&bad) = args.ladder.iter().find(|v| !allowed.contains(v)) {
        let rule = format!("each mesh size must be between {MIN_VERTICES} and {MAX_VERTICES}");
        return Err(Error::invalid("vertices", bad, rule));
    }
    let largest = args.ladder.iter().copied().max().unwrap_or(0);
    let what = format!("the trade-off at {0}×{0} px", scene.size);
    let need = phong_figures::budget::tradeoff_bytes(&scene, largest);
    phong_figures::budget::check(need, "size", scene.size, &what)?;
    if args.repeats == 0 {
        return Err(Error::invalid("repeats", 0, "must be at least 1"));
    }
    let plot_format = match &args.plot {
        Some(path) => Some(output::Format::for_path(
            "plot",
            path,
            None,
            &output::STILL,
        )?),
        None => None,
    };
    for path in args.csv.iter().chain(&args.plot) {
        output::check_writable(path)?;
    }
    let rows = match &args.from_csv {
        Some(path) => read_csv(path)?,
        None => tradeoff::measure(&scene, &MODES, &args.ladder, args.repeats, args.scene.png)?,
    };
    print!("{}", table(&rows));
    // Both files are made, then written together: a failure leaves both as they were.
    let mut files = output::Outputs::default();
    if let Some(path) = &args.csv {
        files.add(path, tradeoff::to_csv(&rows).as_bytes())?;
    }
    if let Some(path) = &args.plot {
        let (size, object) = (scene.size, scene.object.name());
        let title = match scene.crease {
            // Shorter, to fit the chart's width.
            Some(c) => format!("Speed vs accuracy, {size} px {object}, crease {c}°"),
            None => format!("Speed vs accuracy, {size} px {object} (lower left is better)"),
        };
        let chart = tradeoff::chart::drawing(&rows, &title);
        let bytes = match plot_format {
            Some(output::Format::Svg) => {
                phong_figures::svg::drawing(&chart, output::PngCompression::Best)?.into_bytes()
            }
            Some(output::Format::Pdf) => phong_figures::pdf::drawing(&chart)?,
            _ => output::encode_png(&chart.to_pixmap()?, chart.dpi, output::PngCompression::Best)?,
        };
        files.add(path, &bytes)?;
    }
    files.commit()
}

/// The rows of a CSV written by `--csv`; a bad file is refused naming `--from-csv`, the file and
/// the line.
fn read_csv(path: &std::path::Path) -> Result<Vec<Measurement>, Error> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    tradeoff::from_csv(&text).map_err(|e| Error::invalid("from-csv", path.display(), e))
}

/// The short stdout table, then each mode's fitted convergence order.
fn table(rows: &[Measurement]) -> String {
    let mut out = format!(
        "{:<8} {:>6} {:>6} {:>7} {:>9} {:>8} {:>6} {:>10}\n",
        "mode", "verts", "tris", "h", "ms total", "rmse", "max", "rmse hl"
    );
    for r in rows {
        out += &format!(
            "{:<8} {:>6} {:>6} {:>7.4} {:>9.2} {:>8.3} {:>6} {:>10.3}\n",
            r.mode.name(),
            r.vertices,
            r.triangles,
            r.edge_length,
            r.times.total,
            r.rmse,
            r.max_error,
            r.rmse_highlight
        );
    }
    out += "convergence order p (error ∝ hᵖ, fitted to the RMSE before rounding):";
    for mode in MODES {
        let mine: Vec<Measurement> = rows.iter().filter(|r| r.mode == mode).copied().collect();
        match tradeoff::convergence_order(&mine, |r| r.rmse_float) {
            Some(p) => out += &format!(" {} {p:.2}", mode.name()),
            None => out += &format!(" {} –", mode.name()),
        }
    }
    out + "\n"
}
