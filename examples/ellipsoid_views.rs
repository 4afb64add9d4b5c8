//! The lecture's normal-matrix slide seen from the side: the sphere scaled by (2, 1, 0.5) from
//! 20° above the horizon (azimuth 150°), its normals transformed by the model matrix (wrong),
//! by the normal matrix (right), beside the exact ellipsoid normal (a ray–ellipsoid intersection
//! per pixel): `output/ellipsoid_orbit_views.png`. From above the wrong normals only tilt the
//! highlight; from the side they light the ellipsoid where it faces away. The light is fixed in
//! the world, so the highlight is where it would be on a GPU seen from there.
//!
//! The same bytes from the command line:
//!
//! ```text
//! phong-figures compare --object ellipsoid --scale 2,1,0.5 --elevation 20 --azimuth 150 \
//!     --light-dir 0.3,0.6,-1 --size 240 --dpi 150 --png best \
//!     --title 'From the side: 20° up, from the south-south-east' \
//!     --panel 'caption=mat3(model); normal-transform=naive' \
//!     --panel 'caption=Normal matrix; normal-transform=correct' \
//!     --panel 'caption=Exact normal; shading=analytic' -o output/ellipsoid_orbit_views.png
//! ```
//!
//! And `output/ellipsoid_orbit.gif`: the camera once round the same ellipsoid at 25°, 12 frames,
//! the light fixed in the world, so the highlight slides over the surface as the view turns:
//!
//! ```text
//! phong-figures sweep --object ellipsoid --scale 2,1,0.5 --elevation 25 --light-dir 0.3,0.6,-1 \
//!     --sweep azimuth=0..330:12 --size 200 --dpi 150 --fps 6 -o output/ellipsoid_orbit.gif
//! ```

use glam::Vec3;
use phong_figures::NormalTransform;
use phong_figures::Object;
use phong_figures::View;
use phong_figures::figure::{self, Figure, Layout, Panel, PanelSize, SweepParam, animation, sweep};
use phong_figures::output::PngCompression;
use phong_figures::{DirectionalLight, Scene, ShadingMode, output};

fn main() -> Result<(), phong_figures::Error> {
    std::fs::create_dir_all("output").expect("output/ can be created");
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
            view: Some(View {
                elevation: 20.0,
                azimuth: 150.0,
            }),
            light: DirectionalLight {
                direction: Vec3::new(0.3, 0.6, -1.0),
                ..DirectionalLight::default()
            },
            ..Scene::default()
        };
        Panel::new(scene, caption)
    };
    let mut plan = Figure::new(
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
    plan.title = "From the side: 20° up, from the south-south-east".to_string();
    let path = "output/ellipsoid_orbit_views.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");

    let orbit_layout = Layout {
        size: PanelSize::Pixels(200),
        dpi: 150.0,
        ..Layout::default()
    };
    let scene = Scene {
        object: Object::Ellipsoid {
            scale: Vec3::new(2.0, 1.0, 0.5),
            normals: NormalTransform::NormalMatrix,
        },
        view: Some(View {
            elevation: 25.0,
            azimuth: 180.0,
        }),
        light: DirectionalLight {
            direction: Vec3::new(0.3, 0.6, -1.0),
            ..DirectionalLight::default()
        },
        ..Scene::default()
    };
    let azimuths = sweep::parse_values("0..330:12").expect("a valid range");
    let plan = figure::sweep(
        &scene,
        SweepParam::Azimuth,
        &azimuths,
        orbit_layout,
        Default::default(),
    );
    let frames = animation::render(&animation::frames(&plan, orbit_layout))?;
    let pixmaps: Vec<_> = frames.into_iter().map(|f| f.frame).collect();
    let gif = output::encode_gif(&pixmaps, 6)?;
    let path = "output/ellipsoid_orbit.gif";
    output::write_atomic(path.as_ref(), &gif)?;
    println!(
        "wrote {path} ({} frames, {} bytes)",
        pixmaps.len(),
        gif.len()
    );
    Ok(())
}
