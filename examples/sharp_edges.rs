//! The lecture's sharp-edge slides, where averaged normals fail: the cube and the cylinder shaded
//! flat (face normals), Phong with the lecture's averaged normals (edges smeared into rounded
//! bands), Phong with the normals split at a 30° crease (crisp again) and exact, in
//! `output/cube_normals.png` (top row the lecture's 8-vertex cube, bottom row about 400
//! vertices) and `output/cylinder_normals.png` (about 100 and 400 vertices); and the cube's
//! cross-section, `output/diagram_normals_square.png`. The captions give the vertex counts of the
//! whole solid, the lecture's "indexed draws" point.
//!
//! From the command line:
//!
//! ```text
//! phong-figures compare --object cube --shading flat,phong,analytic -o cube.png
//! phong-figures compare --object cube --shading flat,phong,analytic --crease 30 -o cube_crease.png
//! phong-figures compare --object cylinder --shading flat,phong,analytic --crease 30 -o cylinder.png
//! phong-figures diagram normals --shape square -o square.png
//! ```

use glam::Vec3;
use phong_figures::Object;
use phong_figures::diagram::{self, Options};
use phong_figures::figure::{Figure, Layout, Panel, PanelSize};
use phong_figures::output::{self, PngCompression};
use phong_figures::vertex_counts;
use phong_figures::{Scene, ShadingMode};

/// The four panels of a solid's sharp-edge figure, with vertex counts in the captions.
fn panels(object: Object, vertices: u32, exact: &str) -> Result<Vec<Panel>, phong_figures::Error> {
    let scene = |shading, crease| Scene {
        shading,
        crease,
        object,
        vertices,
        // The sun the CLI gives the solids.
        ..Scene::of(object)
    };
    let (per_face, averaged) = vertex_counts(&scene(ShadingMode::Phong, None))?;
    let (_, split) = vertex_counts(&scene(ShadingMode::Phong, Some(30.0)))?;
    Ok(vec![
        Panel::new(
            scene(ShadingMode::Flat, None),
            format!("Flat: face normals ({per_face} vertices)"),
        ),
        Panel::new(
            scene(ShadingMode::Phong, None),
            format!("Phong: averaged ({averaged} vertices)"),
        ),
        Panel::new(
            scene(ShadingMode::Phong, Some(30.0)),
            format!("Phong: split at 30° ({split} vertices)"),
        ),
        Panel::new(scene(ShadingMode::Analytic, None), exact),
    ])
}

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(300),
        columns: Some(4),
        dpi: 150.0,
        ..Layout::default()
    };
    let figures = [
        (
            Object::Cube { scale: Vec3::ONE },
            [8, 400],
            "Exact cube",
            "output/cube_normals.png",
        ),
        (
            Object::Cylinder { scale: Vec3::ONE },
            [100, 400],
            "Exact cylinder",
            "output/cylinder_normals.png",
        ),
    ];
    for (object, sizes, exact, path) in figures {
        let mut all = panels(object, sizes[0], exact)?;
        all.extend(panels(object, sizes[1], exact)?);
        let plan = Figure::new(all, layout, Default::default());
        let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
        println!("wrote {path} ({bytes} bytes)");
    }
    // As examples/diagrams.rs draws the sphere's cross-section, and `diagram normals --shape
    // square` with its defaults.
    let drawing = diagram::normals::square_figure(&Options::default())?;
    let path = "output/diagram_normals_square.png";
    let png = output::encode_png(&drawing.to_pixmap()?, drawing.dpi, PngCompression::Best)?;
    output::write_atomic(path.as_ref(), &png)?;
    println!("wrote {path} ({} bytes)", png.len());
    Ok(())
}
