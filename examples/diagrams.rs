//! The lecture's diagrams, drawn from the shading code: writes output/diagram_diffuse.png
//! (θ = 0°, 45°, 90°), diagram_specular.png (shininess 2, 8, 32), diagram_normals.png and
//! diagram_lights.png. Each equals `phong-figures diagram KIND ...` (see docs/diagrams.md).

use phong_figures::diagram::{self, Drawing, Options};
use phong_figures::{Error, output};

fn save(drawing: &Drawing, name: &str) -> Result<(), Error> {
    let png = output::encode_png(
        &drawing.to_pixmap()?,
        drawing.dpi,
        output::PngCompression::Best,
    )?;
    let path = std::path::Path::new("output").join(name);
    output::write_atomic(&path, &png)?;
    println!("{} ({} bytes)", path.display(), png.len());
    Ok(())
}

fn main() -> Result<(), Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
    let options = Options::default();
    save(
        &diagram::diffuse::figure(&[0.0, 45.0, 90.0], &options)?,
        "diagram_diffuse.png",
    )?;
    let specular = diagram::specular::figure(45.0, 20.0, &[2.0, 8.0, 32.0], &options)?;
    save(&specular, "diagram_specular.png")?;
    save(&diagram::normals::figure(&options)?, "diagram_normals.png")?;
    save(&diagram::lights::figure(&options)?, "diagram_lights.png")
}
