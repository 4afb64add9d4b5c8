//! The camera as given: `output/cube_top.png` (the cube from straight above shows its top face
//! only, `--elevation 90 --azimuth 180` honoured), `output/sphere_orbit_views.png` (the sphere seen
//! from three places with the light fixed in the world: the highlight moves as the viewer does)
//! and `output/flat_cube.svg` (a flat cube as one polygon per visible triangle). The same bytes
//! as the README's commands:
//!
//! ```text
//! phong-figures render --object cube --shading flat --elevation 90 --azimuth 180 --size 200 \
//!     --dpi 150 --vertices 200 --wireframe -o output/cube_top.png
//! phong-figures compare --size 200 --dpi 150 --shading phong --panel 'caption=From above' \
//!     --panel 'caption=From the south, 45° up; elevation=45' \
//!     --panel 'caption=From the west, 45° up; elevation=45; azimuth=270' \
//!     -o output/sphere_orbit_views.png
//! phong-figures render --object cube --shading flat --size 256 --vertices 200 \
//!     -o output/flat_cube.svg
//! ```

use glam::Vec3;
use phong_figures::Object;
use phong_figures::View;
use phong_figures::figure::{Figure, Layout, Overlays, Panel, PanelSize};
use phong_figures::output::{self, PngCompression};
use phong_figures::{Scene, ShadingMode};

fn main() -> Result<(), phong_figures::Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
    let cube = Object::Cube { scale: Vec3::ONE };
    // The cube's own default light (the CLI's, when no light is given).
    let light = Scene::of(cube).light;

    let top = Scene {
        size: 200,
        dpi: 150.0,
        vertices: 200,
        shading: ShadingMode::Flat,
        object: cube,
        light,
        view: Some(View::default()),
        ..Scene::default()
    };
    let wireframe = Overlays {
        wireframe: true,
        ..Overlays::default()
    };
    let pixmap = phong_figures::figure::render_panel(&top, wireframe)?;
    let png = output::encode_png(&pixmap, top.dpi, PngCompression::default())?;
    output::write_atomic("output/cube_top.png".as_ref(), &png)?;
    println!("wrote output/cube_top.png ({} bytes)", png.len());

    let layout = Layout {
        size: PanelSize::Pixels(200),
        dpi: 150.0,
        ..Layout::default()
    };
    let seen = |view: Option<View>, caption: &str| Panel {
        scene: Scene {
            size: 200,
            dpi: 150.0,
            view,
            ..Scene::default()
        },
        caption: caption.to_string(),
        overlays: None,
    };
    let at = |elevation, azimuth| Some(View { elevation, azimuth });
    let plan = Figure::new(
        vec![
            seen(None, "From above"),
            seen(at(45.0, 180.0), "From the south, 45° up"),
            seen(at(45.0, 270.0), "From the west, 45° up"),
        ],
        layout,
        Overlays::default(),
    );
    let path = "output/sphere_orbit_views.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::default())?;
    println!("wrote {path} ({bytes} bytes)");

    let flat = Scene {
        size: 256,
        vertices: 200,
        shading: ShadingMode::Flat,
        object: cube,
        light,
        ..Scene::default()
    };
    let svg = phong_figures::svg::render(&flat)?;
    output::write_atomic("output/flat_cube.svg".as_ref(), svg.as_bytes())?;
    println!("wrote output/flat_cube.svg ({} bytes)", svg.len());
    Ok(())
}
