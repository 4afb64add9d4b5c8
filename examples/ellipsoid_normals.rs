//! The lecture's normal-matrix slide: the unit sphere scaled by (2, 1, 0.5), its normals
//! transformed by the model matrix (wrong) and by the normal matrix (right), beside the exact
//! ellipsoid normal: `output/ellipsoid_normals.png`.
//!
//! The same bytes from the command line:
//!
//! ```text
//! phong-figures compare --object ellipsoid --scale 2,1,0.5 --size 240 --dpi 150 --png best \
//!     --panel 'caption=mat3(model); normal-transform=naive' \
//!     --panel 'caption=Normal matrix; normal-transform=correct' \
//!     --panel 'caption=Exact normal; shading=analytic' -o output/ellipsoid_normals.png
//! ```

use glam::Vec3;
use phong_figures::NormalTransform;
use phong_figures::Object;
use phong_figures::figure::{Figure, Layout, Panel, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(240),
        dpi: 150.0,
        ..Layout::default()
    };
    let panel = |normals, shading, caption: &str| {
        let scene = Scene {
            shading,
            object: Object::Ellipsoid {
                scale: Vec3::new(2.0, 1.0, 0.5),
                normals,
            },
            ..Scene::default()
        };
        Panel::new(scene, caption)
    };
    let plan = Figure::new(
        vec![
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
        layout,
        Default::default(),
    );
    let path = "output/ellipsoid_normals.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
