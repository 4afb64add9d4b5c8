//! The four light types in one titled, captioned figure, each light drawn where it shines
//! from (`--light-arrow`: the sun as an arrow from outside, the others as a marker at the
//! light's position with an arrow along its light): `output/light_types_slide.png`.
//!
//! The same bytes from the command line:
//!
//! ```text
//! phong-figures compare --title "The four light types" --light-arrow --size 208 --dpi 150 \
//!     --png best --area-samples 64 \
//!     --panel 'caption=Directional; light=directional:dir=1,-1,-1' \
//!     --panel 'caption=Point; light=point:pos=1.2,1.2,1.6:atten=1,0.09,0.032' \
//!     --panel 'caption=Spot; light=spot:pos=0.4,0.4,3:dir=-0.1,-0.1,-1:cone=12.5,17.5' \
//!     --panel 'caption=Area; light=area:pos=-1.5,1.5,1.5:normal=1,-1,-1:size=1.6,0.4' \
//!     -o output/light_types_slide.png
//! ```

use phong_figures::Light;
use phong_figures::Scene;
use phong_figures::figure::{Figure, Layout, Overlays, Panel, PanelSize};
use phong_figures::output::PngCompression;

const LIGHTS: [(&str, &str); 4] = [
    ("Directional", "directional:dir=1,-1,-1"),
    ("Point", "point:pos=1.2,1.2,1.6:atten=1,0.09,0.032"),
    ("Spot", "spot:pos=0.4,0.4,3:dir=-0.1,-0.1,-1:cone=12.5,17.5"),
    ("Area", "area:pos=-1.5,1.5,1.5:normal=1,-1,-1:size=1.6,0.4"),
];

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(208),
        dpi: 150.0,
        ..Layout::default()
    };
    let arrow = Overlays {
        light_arrow: true,
        ..Overlays::default()
    };
    let panels = LIGHTS
        .iter()
        .map(|(caption, light)| {
            let light: Light = light.parse().expect("the example's lights parse");
            let scene = Scene {
                lights: vec![light],
                area_samples: 64,
                ..Scene::default()
            };
            Panel {
                overlays: Some(arrow),
                ..Panel::new(scene, *caption)
            }
        })
        .collect();
    let mut plan = Figure::new(panels, layout, arrow);
    plan.title = "The four light types".to_string();
    let path = "output/light_types_slide.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
