//! The highlight shrinking as the shininess doubles, as a looping GIF for slides:
//! output/shininess_sweep.gif, nine frames from 1 to 256 at 4 frames a second. The same as
//! `phong-figures sweep --shininess 1..256 --size 256 --dpi 150 --fps 4 -o output/shininess_sweep.gif`.

use phong_figures::figure::{self, Layout, PanelSize, SweepParam, animation, sweep};
use phong_figures::{Error, Scene, output};

fn main() -> Result<(), Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
    let layout = Layout {
        size: PanelSize::Pixels(256),
        dpi: 150.0,
        ..Layout::default()
    };
    let values = sweep::parse_values("1..256").expect("a valid range");
    let plan = figure::sweep(
        &Scene::default(),
        SweepParam::Shininess,
        &values,
        layout,
        Default::default(),
    );
    let frames = animation::render(&animation::frames(&plan, layout))?;
    let pixmaps: Vec<_> = frames.into_iter().map(|f| f.frame).collect();
    let gif = output::encode_gif(&pixmaps, 4)?;
    let path = std::path::Path::new("output/shininess_sweep.gif");
    output::write_atomic(path, &gif)?;
    println!(
        "{} ({} frames, {} bytes)",
        path.display(),
        pixmaps.len(),
        gif.len()
    );
    Ok(())
}
