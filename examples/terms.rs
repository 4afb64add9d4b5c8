//! The lecture's first picture, Ambient + Diffuse + Specular = Phong: `output/terms.png`.
//!
//! Same as `phong-figures terms --size 200 --dpi 150 --png best -o output/terms.png`.

use phong_figures::figure::{self, Layout, PanelSize, RenderOptions};
use phong_figures::{Scene, output};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(200),
        dpi: 150.0,
        ..Layout::default()
    };
    let plan = figure::terms(&Scene::default(), layout, Default::default());
    let sheet = plan.render(&RenderOptions::default())?;
    let png = output::encode_png(&sheet, layout.dpi, output::PngCompression::Best)?;
    output::write_atomic("output/terms.png".as_ref(), &png)?;
    println!("wrote output/terms.png ({} bytes)", png.len());
    Ok(())
}
