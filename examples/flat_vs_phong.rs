//! Flat, Gouraud and Phong shading of the same sphere, side by side: `output/flat_vs_phong.png`.
//!
//! Same as `phong-figures compare --size 256 --dpi 150 --png best -o output/flat_vs_phong.png`.

use phong_figures::figure::{self, Layout, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(256),
        dpi: 150.0,
        ..Layout::default()
    };
    let modes = [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong];
    let scene = Scene { ..Scene::default() };
    let plan = figure::compare(&scene, &modes, layout, Default::default());
    let path = "output/flat_vs_phong.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
