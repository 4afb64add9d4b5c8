//! The crater terrain seen obliquely (camera 30° up, from azimuth 200°, south-south-west; sun from
//! the north-west at 45°), flat against Phong shading: `output/terrain_oblique.png`. Triangles hide
//! one another: flat fills in back-to-front order, Phong through the depth buffer.
//!
//! ```text
//! phong-figures compare --object terrain --terrain crater \
//!     --shading flat,phong --elevation 30 --azimuth 200 --ambient 0.25 --specular 0.2 --vertices 900
//! ```

use phong_figures::Object;
use phong_figures::TerrainPreset;
use phong_figures::figure::{self, Layout, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::scene::View;
use phong_figures::sun::sun_directional;
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(288),
        dpi: 150.0,
        ..Layout::default()
    };
    let mut scene = Scene {
        vertices: 900,
        object: Object::Terrain {
            preset: TerrainPreset::Crater,
            seed: 1,
        },
        light: sun_directional(315.0, 45.0),
        view: Some(View {
            elevation: 30.0,
            azimuth: 200.0,
        }),
        ..Scene::default()
    };
    scene.material.ambient = 0.25;
    scene.material.specular = 0.2;
    let modes = [ShadingMode::Flat, ShadingMode::Phong];
    let plan = figure::compare(&scene, &modes, layout, Default::default());
    let path = "output/terrain_oblique.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
