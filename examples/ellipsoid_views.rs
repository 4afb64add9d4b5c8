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

use glam::Vec3;
use phong_figures::figure::{Figure, Layout, Panel, PanelSize};
use phong_figures::geometry::view::View;
use phong_figures::object::Object;
use phong_figures::output::PngCompression;
use phong_figures::transform::NormalTransform;
use phong_figures::{DirectionalLight, Scene, ShadingMode};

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
    Ok(())
}
