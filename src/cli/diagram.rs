//! `phong-figures diagram KIND`: the lecture's vector diagrams, as PNG, SVG or PDF.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use phong_figures::diagram::{self, Drawing, Options};
use phong_figures::output::{Format, PngCompression};
use phong_figures::scene::Background;
use phong_figures::{Error, output};

use super::params::parse_background;

/// `phong-figures diagram`.
#[derive(Args, Debug)]
pub struct DiagramArgs {
    /// Which diagram.
    #[arg(value_enum)]
    pub kind: Kind,
    /// θ in degrees: N to L (diffuse, 0 to 180), the angle of incidence (specular, 0 to 80).
    #[arg(
        long,
        default_value_t = 45.0,
        allow_hyphen_values = true,
        conflicts_with = "angles"
    )]
    pub angle: f32,
    /// One diffuse panel per angle, e.g. 0,45,90 (overrides --angle).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub angles: Vec<f32>,
    /// Specular: V's angle from N in degrees, positive towards R (-80 to 80).
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
    pub view_angle: f32,
    /// Specular: one panel per shininess, e.g. 2,8,32.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "32",
        allow_hyphen_values = true
    )]
    pub shininess: Vec<f32>,
    /// Edge of one panel in pixels (96 to 4096); text and lines scale with it.
    #[arg(long, default_value_t = 400, allow_hyphen_values = true)]
    pub size: u32,
    /// Background: an r,g,b colour or 'transparent'.
    #[arg(long, value_name = "R,G,B|transparent", default_value = "1,1,1", value_parser = parse_background, allow_hyphen_values = true)]
    pub background: Background,
    /// Resolution recorded in the PNG (pHYs) and the SVG's physical size, in dots per inch.
    #[arg(long, default_value_t = 300.0, allow_hyphen_values = true)]
    pub dpi: f32,
    /// Make the whole diagram this wide, in centimetres at --dpi (overrides --size).
    #[arg(long, allow_hyphen_values = true)]
    pub width_cm: Option<f32>,
    /// `normals` only: the cross-section, of a coarse sphere or of the cube (square: face
    /// normals, the diagonal averaged corner normal, and the normals split at a crease).
    #[arg(long, value_enum, default_value_t = Section::Sphere)]
    pub shape: Section,
    /// The file to write: .png, .svg or .pdf.
    #[arg(short, long, default_value = "diagram.png")]
    pub output: PathBuf,
    /// The format to write, whatever the file is called: png, svg or pdf [default: the
    /// output's extension].
    #[arg(long, value_name = "FORMAT", value_parser = super::figure_run::parse_format)]
    pub format: Option<Format>,
}

/// `diagram KIND`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Kind {
    /// N, L and θ with the diffuse factor max(N·L, 0).
    Diffuse,
    /// N, L, R, V and the angle between V and R with the specular factor.
    Specular,
    /// Face, averaged vertex and analytic normals on a cross-section.
    Normals,
    /// Directional, point, spot and area lights.
    Lights,
}

/// `diagram normals --shape`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Section {
    /// A coarse sphere's cross-section (uneven octagon).
    Sphere,
    /// The cube's cross-section.
    Square,
}

/// Builds the diagram the flags describe (validating them); with `--width-cm`, the panel size
/// is chosen so the whole drawing has that width at `--dpi`.
pub fn build(args: &DiagramArgs) -> Result<Drawing, Error> {
    // Every value given is checked, whether or not this kind of diagram draws it: the widest
    // range any kind accepts (the specular diagram checks its narrower angle range itself).
    use phong_figures::diagram::{diffuse, specular, validate_values};
    validate_values("angle", &[args.angle], diffuse::ANGLES)?;
    if !args.angles.is_empty() {
        validate_values("angles", &args.angles, diffuse::ANGLES)?;
    }
    validate_values("view-angle", &[args.view_angle], specular::VIEW_ANGLES)?;
    validate_values("shininess", &args.shininess, specular::SHININESS)?;
    let drawing = build_at(args, args.size)?;
    let Some(cm) = args.width_cm else {
        return Ok(drawing);
    };
    let target = super::render::width_cm_to_px(cm, args.dpi)?;
    let size = (args.size as f32 * target as f32 / drawing.width as f32).round() as u32;
    let allowed = diagram::PANEL_SIZES;
    if !allowed.contains(&size) {
        let rule = format!(
            "each panel would be {size} px; {} to {} px are allowed",
            allowed.start(),
            allowed.end()
        );
        return Err(Error::invalid("width-cm", cm, rule));
    }
    build_at(args, size)
}

/// The diagram with panels of `size` pixels.
fn build_at(args: &DiagramArgs, size: u32) -> Result<Drawing, Error> {
    let options = Options {
        size,
        background: args.background,
        dpi: args.dpi,
    };
    match args.kind {
        Kind::Diffuse => {
            let angles = if args.angles.is_empty() {
                vec![args.angle]
            } else {
                args.angles.clone()
            };
            diagram::diffuse::figure(&angles, &options)
        }
        Kind::Specular => {
            diagram::specular::figure(args.angle, args.view_angle, &args.shininess, &options)
        }
        Kind::Normals if args.shape == Section::Square => diagram::normals::square_figure(&options),
        Kind::Normals => diagram::normals::figure(&options),
        Kind::Lights => diagram::lights::figure(&options),
    }
}

/// Validates, draws, and writes the PNG or SVG.
pub fn run(args: &DiagramArgs) -> Result<(), Error> {
    let format = super::figure_run::format_of(&args.output, args.format, &output::STILL)?;
    output::check_writable(&args.output)?;
    let drawing = build(args)?;
    let bytes = match format {
        // Line art is small and quick to encode: always the smallest file.
        Format::Svg => phong_figures::svg::drawing(&drawing, PngCompression::Best)?.into_bytes(),
        Format::Pdf => phong_figures::pdf::drawing(&drawing)?,
        _ => {
            let pixmap = drawing.to_pixmap()?;
            output::encode_png(&pixmap, drawing.dpi, PngCompression::Best)?
        }
    };
    output::write_atomic(&args.output, &bytes)
}
