//! A flat-shaded sphere as SVG, one polygon per triangle: writes output/flat_sphere.svg, the
//! same as `phong-figures render --shading flat --size 256 --vertices 60 -o output/flat_sphere.svg`.

use phong_figures::{Error, Scene, ShadingMode, output};

fn main() -> Result<(), Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
    let scene = Scene {
        size: 256,
        vertices: 60,
        shading: ShadingMode::Flat,
        ..Scene::default()
    };
    let svg = phong_figures::svg::render(&scene)?;
    let path = std::path::Path::new("output/flat_sphere.svg");
    output::write_atomic(path, svg.as_bytes())?;
    println!("{} ({} bytes)", path.display(), svg.len());
    Ok(())
}
