//! The crater terrain seen from straight above (a hillshade map, sun from the north-west at 45°), flat
//! against Phong shading, with the exact normal for reference: `output/terrain_flat_vs_phong.png`.
//!
//! ```text
//! phong-figures compare --object terrain --terrain crater \
//!     --shading flat,phong,analytic --ambient 0.25 --specular 0.2 --vertices 900
//! ```

use phong_figures::Object;
use phong_figures::TerrainPreset;
use phong_figures::figure::{self, Layout, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::sun::sun_directional;
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(224),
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
        ..Scene::default()
    };
    scene.material.ambient = 0.25;
    scene.material.specular = 0.2;
    let modes = [ShadingMode::Flat, ShadingMode::Phong, ShadingMode::Analytic];
    let plan = figure::compare(&scene, &modes, layout, Default::default());
    let path = "output/terrain_flat_vs_phong.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
