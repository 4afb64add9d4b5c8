//! `phong-figures sweep`: one panel per value of the shininess (or another material parameter).

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::figure::{SweepParam, sweep};
use phong_figures::{Error, figure, output};

use super::config::Config;
use super::figure_args::FigureArgs;
use super::figure_run;

/// The shininess values swept when none are given: 1, 2, 4, … 256.
pub const DEFAULT_SHININESS: &str = "1..256";

/// `phong-figures sweep`: `--shininess` is the list swept, with its own help and default.
#[derive(Args, Debug)]
#[command(mut_arg("shininess", |a| a.default_value(DEFAULT_SHININESS).help(
    "The specular exponents swept, one panel each: a list (1,8,64) or a doubling range (1..1024)")))]
pub struct SweepArgs {
    /// The scene, overlays, layout and scene file.
    #[command(flatten)]
    pub figure: FigureArgs,
    /// Sweep another parameter instead: ambient, diffuse, specular or shininess, with a list or
    /// range (ambient=0..1:5 is five values from 0 to 1).
    #[arg(long, value_name = "PARAM=VALUES", allow_hyphen_values = true)]
    pub sweep: Option<String>,
    /// Also write each panel alone into this directory, as PARAM-VALUE.png (shininess-32.png).
    #[arg(long, value_name = "DIR")]
    pub each: Option<PathBuf>,
    /// The PNG file to write.
    #[arg(short, long, default_value = "sweep.png")]
    pub output: PathBuf,
}

/// Plans, then renders and writes the sweep (and the single panels with `--each`).
pub fn run(args: &SweepArgs, matches: &ArgMatches) -> Result<(), Error> {
    let mut config = Config::build(args.figure.flags(args.sweep.as_deref(), matches))?;
    config.single(true, false)?;
    // --shininess on the command line beats a shininess sweep read from the scene file.
    if config.on_cli("shininess")
        && args.sweep.is_none()
        && config
            .sweep
            .as_ref()
            .is_some_and(|s| s.0 == SweepParam::Shininess)
    {
        config.sweep = None;
    }
    if config.sweep.is_none() {
        let values = if config.shininess_given {
            config.shininess.clone()
        } else {
            sweep::parse_values(DEFAULT_SHININESS).expect("the default sweep parses")
        };
        config.sweep = Some((SweepParam::Shininess, values));
    }
    let (param, values) = config.sweep.clone().expect("set above");
    // The scene itself keeps the first value, so a printed scene is self-consistent.
    param.set(&mut config.scene, values[0]);
    if param == SweepParam::Shininess {
        config.shininess = vec![values[0]];
    }
    if figure_run::print_scene(&config, &args.figure.run, "sweep")? {
        return Ok(());
    }
    let mut plan = figure::sweep(
        &config.scene,
        param,
        &values,
        config.layout(values.len()),
        config.overlays,
    );
    plan.title = config.title.clone().unwrap_or_default();
    figure_run::check(&config, &plan, &args.output)?;
    let each: Vec<PathBuf> = match &args.each {
        Some(dir) => {
            let paths: Vec<PathBuf> = values
                .iter()
                .map(|&v| dir.join(sweep::file_name(param, v)))
                .collect();
            if !dir.is_dir() {
                let reason = "is not an existing directory";
                return Err(Error::invalid("each", dir.display(), reason));
            }
            // Every target is checked before any rendering.
            for path in &paths {
                output::check_writable(path)?;
            }
            paths
        }
        None => Vec::new(),
    };
    let (panels, sheet) = figure_run::render(&plan)?;
    // All the files are written together at the end: a failure leaves every one as it was.
    let mut files = output::Outputs::default();
    let compression = config.png.into();
    for (panel, path) in panels.iter().zip(&each) {
        files.add(
            path,
            &output::encode_png(panel, config.scene.dpi, compression)?,
        )?;
    }
    files.add(
        &args.output,
        &output::encode_png(&sheet, config.scene.dpi, compression)?,
    )?;
    files.commit()
}
