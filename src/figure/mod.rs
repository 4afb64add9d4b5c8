//! Figures: panels of rendered spheres laid out on one sheet, with captions, signs and overlays.
//!
//! A [`Figure`] is a plan: a list of [`Panel`]s (a scene and its caption), the text between
//! panels (the `+` and `=` of the terms figure), a [`Layout`] and the [`Overlays`] drawn on every
//! panel. [`compare`], [`terms`] and [`sweep()`] build the lecture's three kinds of figure;
//! [`Figure::render`] draws one (panels in parallel, byte-identical to a serial run), and the
//! command line and the examples both go through here.
//!
//! ```
//! # fn main() -> Result<(), phong_figures::Error> {
//! use phong_figures::figure::{self, Layout, PanelSize, RenderOptions};
//! use phong_figures::{Scene, ShadingMode};
//! let layout = Layout { size: PanelSize::Pixels(48), dpi: 96.0, ..Layout::default() };
//! let modes = [ShadingMode::Flat, ShadingMode::Phong];
//! let plan = figure::compare(&Scene::default(), &modes, layout, Default::default());
//! let sheet = plan.render(&RenderOptions::default())?;
//! assert!(sheet.width() > 2 * 48);
//! # Ok(()) }
//! ```

pub mod animation;
pub mod fit;
pub mod layout;
mod light_overlay;
pub mod overlay;
mod sheet;
pub mod sweep;
pub mod vector;

pub use layout::{Grid, Layout, PanelSize};
pub use overlay::{NormalKind, Overlays};
pub use sheet::{RenderOptions, render_panel};
pub use sweep::SweepParam;

use crate::{Scene, ShadingMode};

/// One panel of a figure: what to render and the caption under it.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The scene (its `size` is replaced by the layout's panel size).
    pub scene: Scene,
    /// The caption under the panel; empty for none.
    pub caption: String,
    /// This panel's overlays, instead of the figure's.
    pub overlays: Option<Overlays>,
}

impl Figure {
    /// A figure of `panels` with no signs between them.
    pub fn new(panels: Vec<Panel>, layout: Layout, overlays: Overlays) -> Self {
        Figure {
            panels,
            signs: Vec::new(),
            layout,
            overlays,
            title: String::new(),
            extent: None,
        }
    }
}

impl Panel {
    /// A panel of `scene` captioned `caption`, with the figure's overlays.
    pub fn new(scene: Scene, caption: impl Into<String>) -> Self {
        Panel {
            scene,
            caption: caption.into(),
            overlays: None,
        }
    }
}

/// A figure to draw: panels, the signs between them, the layout and the overlays.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The panels, row-major.
    pub panels: Vec<Panel>,
    /// Text centred in the gap after each panel (`signs[k]` follows panel `k`); empty for none.
    pub signs: Vec<String>,
    /// Sizes and arrangement.
    pub layout: Layout,
    /// What is drawn over every panel.
    pub overlays: Overlays,
    /// The title over the whole figure; empty for none.
    pub title: String,
    /// The vertical extent (world units, y up) every panel is cut to ([`fit`]); `None`: the one
    /// its own panels' shapes cover. An animation's frames share their sweep's, so that every
    /// frame has one size.
    pub extent: Option<(f32, f32)>,
}

/// Refuses a scene whose picture would not show what its flags say: analytic shading lights the
/// exact surface normal, so an ellipsoid with the naive (model-matrix) normals would be drawn
/// exactly like the correct one, under a caption that says otherwise.
pub fn check_truthful(scene: &Scene) -> Result<(), crate::Error> {
    use crate::object::Object;
    use crate::transform::NormalTransform;
    if scene.shading == ShadingMode::Analytic
        && matches!(
            scene.object,
            Object::Ellipsoid {
                normals: NormalTransform::Naive,
                ..
            }
        )
    {
        return Err(crate::Error::invalid(
            "normal-transform",
            "naive",
            "--shading analytic lights the exact ellipsoid normal, so no transformed normal is \
             drawn; give --normal-transform correct, or a mesh-based --shading (flat, gouraud, phong)",
        ));
    }
    Ok(())
}

/// The caption of a shading mode's panel.
pub fn mode_caption(mode: ShadingMode) -> &'static str {
    match mode {
        ShadingMode::Flat => "Flat shading",
        ShadingMode::Gouraud => "Gouraud shading",
        ShadingMode::Phong => "Phong shading",
        ShadingMode::Analytic => "Analytic",
    }
}

/// The caption of a specular model's panel.
pub fn specular_caption(model: crate::shading::blinn::SpecularModel) -> &'static str {
    match model {
        crate::shading::blinn::SpecularModel::Phong => "Phong: max(V·R, 0)^s",
        crate::shading::blinn::SpecularModel::Blinn => "Blinn: max(N·H, 0)^s",
    }
}

/// The caption of a normal transform's panel.
pub fn normal_transform_caption(method: crate::transform::NormalTransform) -> &'static str {
    match method {
        crate::transform::NormalTransform::NormalMatrix => "Normal matrix (correct)",
        crate::transform::NormalTransform::Naive => "Model matrix (naive)",
    }
}

/// The same scene in several shading modes side by side, each captioned with its mode.
pub fn compare(scene: &Scene, modes: &[ShadingMode], layout: Layout, overlays: Overlays) -> Figure {
    let panels = modes
        .iter()
        .map(|&shading| {
            let scene = Scene {
                shading,
                ..scene.clone()
            };
            Panel::new(scene, mode_caption(shading))
        })
        .collect();
    Figure::new(panels, layout, overlays)
}

/// The lecture's first picture: Ambient + Diffuse + Specular = Phong.
///
/// Each term panel shows that term alone: the other two strengths are set to zero, so each panel
/// is exactly objectColour · term, and the three term panels add up, pixel by pixel, to the Phong
/// panel (up to clamping and rounding). The specular panel is therefore the highlight on a
/// **black** sphere (where V·R is small the sum of nothing is black), drawn over the figure's
/// background like every other panel; a black sphere, rather than a sphere in the background
/// colour, is what keeps the sum honest and shows where the term is zero.
pub fn terms(scene: &Scene, layout: Layout, overlays: Overlays) -> Figure {
    let m = scene.material;
    let with = |ambient, diffuse, specular| Scene {
        material: crate::Material {
            ambient,
            diffuse,
            specular,
            ..m
        },
        ..scene.clone()
    };
    let panels = [
        (with(m.ambient, 0.0, 0.0), "Ambient"),
        (with(0.0, m.diffuse, 0.0), "Diffuse"),
        (with(0.0, 0.0, m.specular), "Specular"),
        (scene.clone(), "Phong"),
    ]
    .into_iter()
    .map(|(scene, caption)| Panel::new(scene, caption))
    .collect();
    Figure {
        panels,
        signs: ["+", "+", "="].map(String::from).to_vec(),
        layout,
        overlays,
        title: String::new(),
        extent: None,
    }
}

/// One panel per value of a parameter (the shininess, usually), captioned "shininess = 32".
pub fn sweep(
    scene: &Scene,
    param: SweepParam,
    values: &[f32],
    layout: Layout,
    overlays: Overlays,
) -> Figure {
    let panels = values
        .iter()
        .map(|&v| {
            let mut scene = scene.clone();
            param.set(&mut scene, v);
            Panel::new(
                scene,
                format!("{} = {}", param.name(), sweep::format_value(v)),
            )
        })
        .collect();
    Figure::new(panels, layout, overlays)
}
