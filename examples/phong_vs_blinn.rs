//! Phong's reflection vector against Blinn–Phong's halfway vector at low shininess:
//! `output/phong_vs_blinn.png`.
//!
//! The light is in front, to the upper left. Near the terminator the surface still faces the
//! light (N·L > 0) but the mirror ray R points away from the viewer (V·R < 0): Phong's highlight
//! (shininess 1) ends there, inside the lit area, while Blinn's N·H stays positive up to the
//! terminator, where the N·L ≤ 0 rule cuts it off with a hard edge. The specular term alone
//! (right pair) shows where each lobe ends. (The usual rule, not drawn: a Blinn exponent about
//! 4× the Phong one gives a highlight of about the same size.)
//!
//! ```text
//! phong-figures compare --shading phong --specular-model phong,blinn --shininess 1 \
//!     --light-dir 1,-0.6,-0.4 --diffuse 0.5 --specular 0.6
//! ```

use glam::Vec3;
use phong_figures::SpecularModel;
use phong_figures::figure::{Figure, Layout, Panel, PanelSize};
use phong_figures::output::PngCompression;
use phong_figures::{DirectionalLight, Scene};

fn main() -> Result<(), phong_figures::Error> {
    let layout = Layout {
        size: PanelSize::Pixels(208),
        dpi: 150.0,
        ..Layout::default()
    };
    let base = Scene {
        light: DirectionalLight {
            direction: Vec3::new(1.0, -0.6, -0.4),
            ..DirectionalLight::default()
        },
        ..Scene::default()
    };
    let panel = |model, specular_only: bool, caption: &str| {
        let mut scene = Scene {
            specular_model: model,
            ..base.clone()
        };
        scene.material.shininess = 1.0;
        scene.material.diffuse = if specular_only { 0.0 } else { 0.5 };
        scene.material.ambient = if specular_only { 0.0 } else { 0.1 };
        scene.material.specular = 0.6;
        Panel::new(scene, caption)
    };
    let plan = Figure::new(
        vec![
            panel(SpecularModel::Phong, false, "Phong"),
            panel(SpecularModel::Blinn, false, "Blinn"),
            panel(SpecularModel::Phong, true, "Phong, specular"),
            panel(SpecularModel::Blinn, true, "Blinn, specular"),
        ],
        layout,
        Default::default(),
    );
    let path = "output/phong_vs_blinn.png";
    let bytes = plan.write_png(path.as_ref(), PngCompression::Best)?;
    println!("wrote {path} ({bytes} bytes)");
    Ok(())
}
