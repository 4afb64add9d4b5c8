//! The lecture's first picture, Ambient + Diffuse + Specular = Phong: `output/terms.png`.
//!
//! Same as `phong-figures terms --size 200 --dpi 150 --png best -o output/terms.png`.

use phong_figures::Scene;
use phong_figures::figure::{self, Layout, PanelSize};
use phong_figures::output::PngCompression;

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(200),
        dpi: 150.0,
        ..Layout::default()
    };
    let plan = figure::terms(&Scene::default(), layout, Default::default());
    let path = "output/terms.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
