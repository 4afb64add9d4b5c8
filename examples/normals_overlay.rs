//! Normals per face vs averaged normals, on a coarse mesh, with the light's direction:
//! `output/normals_overlay.png`. The flat panel also shows the triangle edges.
//!
//! The same bytes from the command line:
//!
//! ```text
//! phong-figures compare --vertices 40 --size 200 --dpi 150 --png best --light-arrow \
//!     --panel 'caption=Face normals (flat); shading=flat; normals=face; wireframe=true' \
//!     --panel 'caption=Averaged normals (Phong); shading=phong; normals=vertex' \
//!     -o output/normals_overlay.png
//! ```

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
