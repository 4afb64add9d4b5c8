//! PDFs for LaTeX: the terms figure and the specular diagram, at their physical size, written
//! to output/terms.pdf and output/diagram_specular.pdf. The same as
//! `phong-figures terms --size 200 --dpi 150 -o output/terms.pdf` and
//! `phong-figures diagram specular --shininess 2,8,32 -o output/diagram_specular.pdf`.

use phong_figures::diagram::{self, Options};
use phong_figures::figure::{self, Layout, PanelSize, vector};
use phong_figures::{Error, Scene, output, pdf};

fn save(bytes: &[u8], name: &str) -> Result<(), Error> {
    let path = std::path::Path::new("output").join(name);
    output::write_atomic(&path, bytes)?;
    println!("{} ({} bytes)", path.display(), bytes.len());
    Ok(())
}

fn main() -> Result<(), Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
    let layout = Layout {
        size: PanelSize::Pixels(200),
        dpi: 150.0,
        ..Layout::default()
    };
    let terms = figure::terms(&Scene::default(), layout, Default::default());
    save(&pdf::drawing(&vector::figure(&terms)?)?, "terms.pdf")?;
    let specular = diagram::specular::figure(45.0, 20.0, &[2.0, 8.0, 32.0], &Options::default())?;
    save(&pdf::drawing(&specular)?, "diagram_specular.pdf")
}
