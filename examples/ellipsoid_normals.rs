//! The lecture's normal-matrix slide: the unit sphere scaled by (2, 1, 0.5), its normals
//! transformed by the model matrix (wrong) and by the normal matrix (right), beside the exact
//! ellipsoid normal: `output/ellipsoid_normals.png`.
//!
//! The first two panels from the command line:
//!
//! ```text
//! phong-figures compare --object ellipsoid --scale 2,1,0.5 --shading phong \
//!     --normal-transform naive,correct
//! ```

use glam::Vec3;
use phong_figures::figure::{Figure, Layout, Panel, PanelSize, RenderOptions};
use phong_figures::object::Object;
use phong_figures::transform::NormalTransform;
use phong_figures::{Scene, ShadingMode, output};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(240),
        dpi: 150.0,
        ..Layout::default()
    };
    let panel = |normals, shading, caption: &str| {
        let scene = Scene {
            dpi: 150.0,
            shading,
            object: Object::Ellipsoid {
                scale: Vec3::new(2.0, 1.0, 0.5),
                normals,
            },
            ..Scene::default()
        };
        Panel::new(scene, caption)
    };
    let plan = Figure {
        panels: vec![
            panel(NormalTransform::Naive, ShadingMode::Phong, "mat3(model)"),
            panel(
                NormalTransform::NormalMatrix,
                ShadingMode::Phong,
                "Normal matrix",
            ),
            panel(
                NormalTransform::NormalMatrix,
                ShadingMode::Analytic,
                "Exact normal",
            ),
        ],
        signs: Vec::new(),
        layout,
        overlays: Default::default(),
    };
    let sheet = plan.render(&RenderOptions::default())?;
    let png = output::encode_png(&sheet, layout.dpi, output::PngCompression::Best)?;
    output::write_atomic("output/ellipsoid_normals.png".as_ref(), &png)?;
    println!("wrote output/ellipsoid_normals.png ({} bytes)", png.len());
    Ok(())
}
