//! Where `--mesh adaptive` puts its vertices (Gouraud, 400 vertices, wireframe; compare the
//! uniform wireframe of `normals_overlay` or `--mesh uniform`): the sphere gives back its unlit side's vertices for the lit side, the
//! crater crowds its rim and steep bowl. `output/adaptive_mesh.png`.
//!
//! ```text
//! phong-figures render --shading gouraud --vertices 400 --wireframe --mesh adaptive
//! phong-figures render --object terrain --terrain crater --shading gouraud --vertices 400 \
//!     --wireframe --mesh adaptive --ambient 0.25 --specular 0.2
//! ```

use phong_figures::TerrainPreset;
use phong_figures::figure::{Figure, Layout, Overlays, Panel, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::sun::sun_directional;
use phong_figures::{MeshKind, Object};
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(180),
        dpi: 150.0,
        ..Layout::default()
    };
    let sphere = Scene {
        vertices: 400,
        shading: ShadingMode::Gouraud,
        ..Scene::default()
    };
    let mut crater = Scene {
        object: Object::Terrain {
            preset: TerrainPreset::Crater,
            seed: 1,
        },
        light: sun_directional(315.0, 45.0),
        ..sphere.clone()
    };
    crater.material.ambient = 0.25;
    crater.material.specular = 0.2;
    let panel = |scene: &Scene, mesh, caption: &str| {
        let scene = Scene {
            mesh,
            ..scene.clone()
        };
        Panel::new(scene, caption)
    };
    let plan = Figure::new(
        vec![
            panel(&sphere, MeshKind::Adaptive, "Sphere, adaptive"),
            panel(&crater, MeshKind::Adaptive, "Crater, adaptive"),
        ],
        layout,
        Overlays {
            wireframe: true,
            ..Overlays::default()
        },
    );
    let path = "output/adaptive_mesh.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
