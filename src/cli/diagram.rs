//! `phong-figures diagram KIND`: the lecture's vector diagrams, as PNG, SVG or PDF.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use phong_figures::diagram::{self, Drawing, Options};
use phong_figures::output::Format;
use phong_figures::scene::Background;
use phong_figures::{Error, output};

use super::scene_args::parse_background;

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

/// Builds the diagram the flags describe (validating them).
pub fn build(args: &DiagramArgs) -> Result<Drawing, Error> {
    let options = Options {
        size: args.size,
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
        Kind::Normals => diagram::normals::figure(&options),
        Kind::Lights => diagram::lights::figure(&options),
    }
}

/// Validates, draws, and writes the PNG, SVG or PDF.
pub fn run(args: &DiagramArgs) -> Result<(), Error> {
    let format = super::figure_run::format_of(&args.output, args.format, &output::STILL)?;
    output::check_writable(&args.output)?;
    let drawing = build(args)?;
    let bytes = match format {
        Format::Svg => phong_figures::svg::drawing(&drawing)?.into_bytes(),
        Format::Pdf => phong_figures::pdf::drawing(&drawing)?,
        _ => {
            // Line art is small and quick to encode: always the smallest file.
            let pixmap = drawing.to_pixmap()?;
            output::encode_png(&pixmap, drawing.dpi, output::PngCompression::Best)?
        }
    };
    output::write_atomic(&args.output, &bytes)
}
