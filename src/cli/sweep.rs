//! `phong-figures sweep`: one panel per value of the shininess (or another material parameter),
//! on one sheet or as the frames of an animation.

use std::path::PathBuf;

use clap::{ArgMatches, Args};
use phong_figures::figure::{SweepParam, animation, sweep};
use phong_figures::output::Format;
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
    /// Sweep another parameter instead: ambient, diffuse, specular, shininess, sun-azimuth,
    /// sun-altitude, or the camera's azimuth or elevation (the sphere or a terrain; the lights
    /// stay put), with a list or range (ambient=0..1:5 is five values from 0 to 1;
    /// azimuth=0..350:36 one turn in 10° steps).
    #[arg(long, value_name = "PARAM=VALUES", allow_hyphen_values = true)]
    pub sweep: Option<String>,
    /// Also write each panel alone into this directory, as PARAM-VALUE.png (shininess-32.png).
    #[arg(long, value_name = "DIR")]
    pub each: Option<PathBuf>,
    /// The file to write: .png, .svg or .pdf (one sheet of panels), or .gif or .apng (an
    /// animation, one frame per value, looping).
    #[arg(short, long, default_value = "sweep.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg, pdf, gif or apng [default:
    /// the output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = figure_run::parse_format)]
    pub format: Option<Format>,
    /// Frames per second of a .gif or .apng (1 to 50).
    #[arg(long, default_value_t = 8, value_name = "N")]
    pub fps: u16,
}

/// The most frames per second: GIF counts delays in hundredths of a second, and browsers slow
/// down delays under 2 cs.
pub const MAX_FPS: u16 = 50;

/// Plans, then renders and writes the sweep (and the single panels with `--each`).
pub fn run(args: &SweepArgs, matches: &ArgMatches) -> Result<(), Error> {
    let format = figure_run::format_of(&args.output, args.format, &Format::ALL)?;
    if !(1..=MAX_FPS).contains(&args.fps) {
        return Err(Error::invalid(
            "fps",
            args.fps,
            format!("a whole number from 1 to {MAX_FPS}"),
        ));
    }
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
    param.check(&config.scene)?;
    // The scene itself keeps the first value, so a printed scene is self-consistent (but a
    // sphere's orbit turns its lights, which must happen once, on each panel's scene).
    let sphere_orbit =
        param.is_camera() && matches!(config.scene.object, phong_figures::Object::Sphere);
    if !sphere_orbit {
        param.set(&mut config.scene, values[0]);
    }
    if param == SweepParam::Shininess {
        config.shininess = vec![values[0]];
    } else if !config.shininess_given {
        // `--shininess`'s default here is the list a shininess sweep draws; sweeping another
        // parameter keeps the scene's own default shininess.
        let shininess = phong_figures::Material::default().shininess;
        config.shininess = vec![shininess];
        config.scene.material.shininess = shininess;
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
    if format.is_animation() {
        return animate(&config, &plan, format, args, &each);
    }
    // All the files are written together at the end: a failure leaves every one as it was.
    let mut files = output::Outputs::default();
    if !each.is_empty() || format == Format::Png {
        let (panels, sheet) = figure_run::render(&plan)?;
        for (panel, path) in panels.iter().zip(&each) {
            files.add(path, &figure_run::encode_png(&config, panel)?)?;
        }
        if format == Format::Png {
            files.add(&args.output, &figure_run::encode_png(&config, &sheet)?)?;
            return files.commit();
        }
    }
    files.add(
        &args.output,
        &figure_run::figure_bytes(&config, &plan, format)?,
    )?;
    files.commit()
}

/// The animation: frame `k` is the one-panel figure of value `k` with its caption, the same
/// pixels as `sweep` with that one value writes as a PNG.
fn animate(
    config: &Config,
    plan: &figure::Figure,
    format: Format,
    args: &SweepArgs,
    each: &[PathBuf],
) -> Result<(), Error> {
    let frames = animation::render(&animation::frames(plan, config.layout(1)))?;
    let mut files = output::Outputs::default();
    for (frame, path) in frames.iter().zip(each) {
        files.add(path, &figure_run::encode_png(config, &frame.panel)?)?;
    }
    let pixmaps: Vec<tiny_skia::Pixmap> = frames.into_iter().map(|f| f.frame).collect();
    let bytes = match format {
        Format::Gif => output::encode_gif(&pixmaps, args.fps)?,
        _ => output::encode_apng(&pixmaps, config.scene.dpi, args.fps, config.png)?,
    };
    files.add(&args.output, &bytes)?;
    files.commit()
}
