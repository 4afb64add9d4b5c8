//! The default scene, Phong-shaded: `cargo run --release --example sphere` writes
//! `output/sphere.png` (the same as `phong-figures render --size 320 --png best -o output/sphere.png`).

use phong_figures::{Scene, output};

fn main() -> Result<(), phong_figures::Error> {
    let scene = Scene {
        size: 320,
        ..Scene::default()
    };
    let pixmap = phong_figures::render(&scene)?;
    let png = output::encode_png(&pixmap, scene.dpi, output::PngCompression::Best)?;
    std::fs::create_dir_all("output").map_err(|source| phong_figures::Error::Io {
        path: "output".into(),
        source,
    })?;
    output::write_atomic("output/sphere.png".as_ref(), &png)?;
    println!("wrote output/sphere.png");
    Ok(())
}
