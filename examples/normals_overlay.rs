//! Normals per face vs averaged normals, on a coarse mesh, with the light's direction:
//! `output/normals_overlay.png`. The flat panel also shows the triangle edges.
//!
//! Close to `phong-figures compare --shading flat,phong --normals face --wireframe --light-arrow
//! --vertices 40 --size 200 --dpi 150`, except that the Phong panel shows the averaged (vertex)
//! normals, the ones it interpolates.

use phong_figures::figure::{Figure, Layout, NormalKind, Overlays, Panel, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::{Scene, ShadingMode};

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
    let plan = Figure::new(
        vec![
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
        layout,
        Overlays::default(),
    );
    let path = "output/normals_overlay.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
