//! The highlight shrinking as the shininess doubles, 4 to 512: `output/shininess_sweep.png`.
//!
//! Same as `phong-figures sweep --shininess 4..512 --columns 4 --size 160 --dpi 150
//! --png best -o output/shininess_sweep.png`.

use phong_figures::Scene;
use phong_figures::figure::{self, Layout, PanelSize, SweepParam, sweep};
use phong_figures::output::PngCompression;

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(160),
        columns: Some(4),
        dpi: 150.0,
        ..Layout::default()
    };
    let values = sweep::parse_values("4..512").expect("a valid range");
    let plan = figure::sweep(
        &Scene::default(),
        SweepParam::Shininess,
        &values,
        layout,
        Default::default(),
    );
    let path = "output/shininess_sweep.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
