//! Animations for slides, looping GIFs:
//! - output/shininess_sweep.gif: the highlight shrinking as the shininess doubles, nine frames
//!   from 1 to 256 at 4 frames a second; the same as `phong-figures sweep --shininess 1..256
//!   --size 256 --dpi 150 --fps 4 -o output/shininess_sweep.gif`;
//! - output/orbit.gif: the camera once around the crater terrain at 35° elevation, 36 frames,
//!   the sun fixed in the world; the same as `phong-figures sweep --object terrain --terrain crater
//!   --elevation 35 --sweep azimuth=0..350:36 --size 256 --dpi 150 --fps 12 -o output/orbit.gif`.

use phong_figures::Object;
use phong_figures::TerrainPreset;
use phong_figures::View;
use phong_figures::figure::{self, Figure, Layout, PanelSize, SweepParam, animation, sweep};
use phong_figures::sun;
use phong_figures::{Error, Scene, output};

/// Renders the frames of `plan` and writes them as a GIF.
fn save_gif(plan: &Figure, layout: Layout, fps: u16, name: &str) -> Result<(), Error> {
    let frames = animation::render(&animation::frames(plan, layout))?;
    let pixmaps: Vec<_> = frames.into_iter().map(|f| f.frame).collect();
    let gif = output::encode_gif(&pixmaps, fps)?;
    let path = std::path::Path::new("output").join(name);
    output::write_atomic(&path, &gif)?;
    println!(
        "{} ({} frames, {} bytes)",
        path.display(),
        pixmaps.len(),
        gif.len()
    );
    Ok(())
}

fn main() -> Result<(), Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
    let layout = Layout {
        size: PanelSize::Pixels(256),
        dpi: 150.0,
        ..Layout::default()
    };
    let values = sweep::parse_values("1..256").expect("a valid range");
    let plan = figure::sweep(
        &Scene::default(),
        SweepParam::Shininess,
        &values,
        layout,
        Default::default(),
    );
    save_gif(&plan, layout, 4, "shininess_sweep.gif")?;
    let terrain = Scene {
        object: Object::Terrain {
            preset: TerrainPreset::Crater,
            seed: 1,
        },
        view: Some(View {
            elevation: 35.0,
            azimuth: 0.0,
        }),
        light: sun::sun_directional(sun::DEFAULT_AZIMUTH_DEG, sun::DEFAULT_ALTITUDE_DEG),
        ..Scene::default()
    };
    let azimuths = sweep::parse_values("0..350:36").expect("a valid range");
    let orbit = figure::sweep(
        &terrain,
        SweepParam::Azimuth,
        &azimuths,
        layout,
        Default::default(),
    );
    save_gif(&orbit, layout, 12, "orbit.gif")
}
