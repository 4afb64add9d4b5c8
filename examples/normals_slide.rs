//! The lecture's normals slide in one figure: flat shading with its face normals beside Phong
//! shading with the averaged vertex normals it interpolates, titled and captioned in the
//! lecturer's words: `output/normals_slide.png`.
//!
//! The same bytes from the command line, one `--panel` per panel:
//!
//! ```text
//! phong-figures compare --title "Face normals against averaged normals" --vertices 60 \
//!     --size 240 --dpi 150 --png best \
//!     --panel 'caption=Flat: one normal per face; shading=flat; normals=face' \
//!     --panel 'caption=Phong: averaged normals; shading=phong; normals=vertex' \
//!     -o output/normals_slide.png
//! ```

use phong_figures::figure::{Figure, Layout, NormalKind, Overlays, Panel, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(240),
        dpi: 150.0,
        ..Layout::default()
    };
    let panel = |shading, normals, caption: &str| Panel {
        scene: Scene {
            shading,
            vertices: 60,
            ..Scene::default()
        },
        caption: caption.to_string(),
        overlays: Some(Overlays {
            normals: Some(normals),
            ..Overlays::default()
        }),
    };
    let mut plan = Figure::new(
        vec![
            panel(
                ShadingMode::Flat,
                NormalKind::Face,
                "Flat: one normal per face",
            ),
            panel(
                ShadingMode::Phong,
                NormalKind::Vertex,
                "Phong: averaged normals",
            ),
        ],
        layout,
        Overlays::default(),
    );
    plan.title = "Face normals against averaged normals".to_string();
    let path = "output/normals_slide.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
