//! Normals per face vs averaged normals, on a coarse mesh, with the light's direction:
//! `output/normals_overlay.png`. The flat panel also shows the triangle edges.
//!
//! Close to `phong-figures compare --shading flat,phong --normals face --wireframe --light-arrow
//! --vertices 40 --size 200 --dpi 150`, except that the Phong panel shows the averaged (vertex)
//! normals, the ones it interpolates.

use phong_figures::figure::{
    Figure, Layout, NormalKind, Overlays, Panel, PanelSize, RenderOptions,
};
use phong_figures::{Scene, ShadingMode, output};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(200),
        dpi: 150.0,
        ..Layout::default()
    };
    let scene = Scene {
        vertices: 40,
        ..Scene::default()
    };
    let panel = |shading, normals, wireframe, caption: &str| Panel {
        scene: Scene {
            shading,
            ..scene.clone()
        },
        caption: caption.to_string(),
        overlays: Some(Overlays {
            wireframe,
            normals: Some(normals),
            light_arrow: true,
        }),
    };
    let plan = Figure {
        panels: vec![
            panel(
                ShadingMode::Flat,
                NormalKind::Face,
                true,
                "Face normals (flat)",
            ),
            panel(
                ShadingMode::Phong,
                NormalKind::Vertex,
                false,
                "Averaged normals (Phong)",
            ),
        ],
        signs: Vec::new(),
        layout,
        overlays: Overlays::default(),
    };
    let sheet = plan.render(&RenderOptions::default())?;
    let png = output::encode_png(&sheet, layout.dpi, output::PngCompression::Best)?;
    output::write_atomic("output/normals_overlay.png".as_ref(), &png)?;
    println!("wrote output/normals_overlay.png ({} bytes)", png.len());
    Ok(())
}
