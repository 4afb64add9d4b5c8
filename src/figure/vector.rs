//! A figure as shapes: the list the SVG and PDF writers take ([`crate::svg`], [`crate::pdf`]).
//!
//! The same [`Drawing`] the diagrams use, built from a [`Figure`] and its [`Grid`], so the vector
//! files are laid out exactly as the PNG ([`Figure::compose`]): each panel at
//! [`Grid::panel_origin`], clipped to the rows the PNG crops it to ([`Figure::panel_rows`]);
//! captions, title and signs where `Figure::labels` puts them, as lines of text of the same size
//! (outlines in the SVG, text in the embedded font in the PDF).
//!
//! What a panel becomes:
//! - **flat shading, seen from above**: one filled polygon per triangle, in the colour the PNG
//!   fills it with, inside the silhouette. Each is also stroked 1 px wide in its own colour
//!   (half of it inside the triangle, half in its neighbour, and all of it clipped to the
//!   silhouette): anti-aliasing renderers otherwise let the background show through every
//!   shared edge, at any zoom;
//! - **flat shading of a solid** (cube, cylinder): the same, for the triangles its camera sees
//!   (back faces culled, so a convex solid's polygons never overlap), far to near, coloured
//!   exactly as the PNG (lit in world space, projected from view space);
//! - **per-pixel modes** (Gouraud, Phong, analytic) and the oblique terrain (whose hidden
//!   surfaces are the renderer's): the panel's raster, embedded losslessly at its pixel size;
//! - **overlays** (wireframe, normals, the light arrow and its label): the paths
//!   [`overlay::draw`] strokes and fills on the PNG, recorded through [`Canvas`] instead of
//!   rasterised, so they stay vector over either kind of panel.

use glam::Vec2;
use rayon::prelude::*;
use tiny_skia::{FillRule, Paint, Path, PathBuilder, Rect, Shader, Transform};

use crate::Error;
use crate::diagram::{Drawing, Item, Rgba, Shape, Stroke};
use crate::figure::overlay::{self, Canvas, Overlays};
use crate::figure::sheet::text_colour;
use crate::figure::{Figure, Grid};
use crate::scene::{Background, Scene, ShadingMode};
use crate::shading::Shader as PhongShader;
use crate::text::{self, Anchor};

/// Records what overlays draw as [`Item`]s, moved by `offset` (the panel's origin on the sheet).
struct Recorder {
    items: Vec<Item>,
    offset: Vec2,
}

impl Recorder {
    fn place(&self, path: &Path, transform: Transform) -> Option<Path> {
        let moved = transform.post_translate(self.offset.x, self.offset.y);
        path.clone().transform(moved)
    }
}

/// The colour of a solid paint, straight alpha (overlays paint only solid colours).
fn paint_colour(paint: &Paint) -> Rgba {
    match &paint.shader {
        Shader::SolidColor(c) => {
            let c = c.to_color_u8();
            [c.red(), c.green(), c.blue(), c.alpha()]
        }
        _ => [0, 0, 0, 255],
    }
}

impl Canvas for Recorder {
    fn fill_path(
        &mut self,
        path: &Path,
        paint: &Paint,
        _fill_rule: FillRule,
        transform: Transform,
        _mask: Option<&tiny_skia::Mask>,
    ) {
        if let Some(path) = self.place(path, transform) {
            self.items.push(Item {
                shape: Shape::Path(path),
                fill: Some(paint_colour(paint)),
                stroke: None,
            });
        }
    }

    fn stroke_path(
        &mut self,
        path: &Path,
        paint: &Paint,
        stroke: &tiny_skia::Stroke,
        transform: Transform,
        _mask: Option<&tiny_skia::Mask>,
    ) {
        if let Some(path) = self.place(path, transform) {
            self.items.push(Item {
                shape: Shape::Path(path),
                fill: None,
                stroke: Some(Stroke {
                    colour: paint_colour(paint),
                    width: stroke.width,
                    dash: None,
                }),
            });
        }
    }
}

/// A rectangle as a path.
fn rect_path(x: f32, y: f32, w: f32, h: f32) -> Option<Path> {
    Rect::from_xywh(x, y, w, h).map(PathBuilder::from_rect)
}

/// Whether a panel of `scene` is written as polygons (else as its raster).
pub fn is_polygons(scene: &Scene) -> bool {
    scene.shading == ShadingMode::Flat
        && (!crate::oblique::is_oblique(scene) || crate::solid::draws(scene))
}

/// One panel of `scene` (validated, at its panel size): polygons or raster, then the overlays,
/// clipped to the square's rows `top .. top + height` (the sheet's crop, [`Figure::panel_rows`])
/// and placed with the first of them at `origin`. `background` is the sheet's: a panel on
/// another background gets its own.
pub fn panel(
    scene: &Scene,
    overlays: Overlays,
    origin: Vec2,
    (top, height): (u32, u32),
    background: Background,
) -> Result<Item, Error> {
    // The camera filled in, a sphere's world turned into it (as the raster pipeline does).
    let scene = &crate::viewpoint::seen(scene);
    let size = scene.size as f32;
    let visible = rect_path(origin.x, origin.y, size, height as f32);
    // Where the uncropped square's corner lands.
    let origin = origin - Vec2::new(0.0, top as f32);
    let mut items = Vec::new();
    let mesh = if is_polygons(scene) {
        if scene.background != background
            && let Some([r, g, b]) = scene.background.rgb8()
            && let Some(square) = visible.clone()
        {
            items.push(Item {
                shape: Shape::Path(square),
                fill: Some([r, g, b, 255]),
                stroke: None,
            });
        }
        let shaded = if crate::solid::draws(scene) {
            let flat = crate::solid::flat_polygons(scene)?;
            let mesh = &flat.shaded.mesh;
            items.extend(polygons(scene, mesh, &flat.colours, &flat.order, origin));
            flat.shaded
        } else {
            let shaded = crate::object::shaded_mesh(scene, true)?;
            items.extend(triangles(scene, &shaded, origin));
            shaded
        };
        Some(shaded)
    } else {
        let frame = crate::render_frame(scene)?;
        items.push(Item {
            shape: Shape::Image {
                pixmap: frame.pixmap,
                origin,
            },
            fill: None,
            stroke: None,
        });
        frame.mesh
    };
    let mut recorder = Recorder {
        items,
        offset: origin,
    };
    overlay::draw(&mut recorder, scene, mesh.as_ref(), overlays);
    let clip = visible
        .ok_or_else(|| Error::invalid("size", scene.size, "a panel must be at least 1 px"))?;
    Ok(Item {
        shape: Shape::Clip {
            clip,
            items: recorder.items,
        },
        fill: None,
        stroke: None,
    })
}

/// A flat-shaded mesh as one polygon per triangle, inside the silhouette (a [`Shape::Clip`]).
fn triangles(scene: &Scene, shaded: &crate::ShadedMesh, origin: Vec2) -> Option<Item> {
    let shader = PhongShader::new(scene);
    let colours: Vec<[u8; 3]> =
        crate::raster::flat_colours(&shaded.mesh, &shaded.face_normals, &shader)
            .into_iter()
            .map(|c| shader.encode(c))
            .collect();
    let order: Vec<usize> = (0..colours.len()).collect();
    polygons(scene, &shaded.mesh, &colours, &order, origin)
}

/// Triangles of `mesh` (projected by the scene's camera) filled with their 8-bit `colours`, in
/// `order` (painter's: later over earlier), inside the silhouette (a [`Shape::Clip`]). A solid's
/// mesh is the front faces in view space, back faces already culled.
fn polygons(
    scene: &Scene,
    mesh: &crate::Mesh,
    colours: &[[u8; 3]],
    order: &[usize],
    origin: Vec2,
) -> Option<Item> {
    let camera = scene.camera();
    let project = |p| camera.project(p) + origin;
    let mut outline = PathBuilder::new();
    for (k, v) in mesh.silhouette_loop().into_iter().enumerate() {
        let p = project(mesh.positions[v as usize]);
        if k == 0 {
            outline.move_to(p.x, p.y);
        } else {
            outline.line_to(p.x, p.y);
        }
    }
    outline.close();
    let polygon = |t: usize, fill: bool, stroke: bool| {
        let [r, g, b] = colours[t];
        let colour = [r, g, b, 255];
        Item {
            shape: Shape::Polyline {
                points: mesh.corners(t).map(project).to_vec(),
                closed: true,
            },
            fill: fill.then_some(colour),
            stroke: stroke.then_some(Stroke {
                colour,
                width: 1.0,
                dash: None,
            }),
        }
    };
    let polygons = if scene.object.solid().is_some() {
        // Sharp creases between faces of very different colours: a seam stroke drawn with its
        // own fill would push the later face half a pixel over the earlier one. Every stroke
        // goes underneath instead and the fills on top, so the edges lie exactly where the PNG
        // has them and what shows through an anti-aliased shared edge is a neighbour's colour,
        // not the background.
        let strokes = order.iter().map(|&t| polygon(t, false, true));
        strokes
            .chain(order.iter().map(|&t| polygon(t, true, false)))
            .collect()
    } else {
        order.iter().map(|&t| polygon(t, true, true)).collect()
    };
    Some(Item {
        shape: Shape::Clip {
            clip: outline.finish()?,
            items: polygons,
        },
        fill: None,
        stroke: None,
    })
}

/// One scene alone (the `render` subcommand): a drawing of its panel size, without margins.
pub fn render(scene: &Scene, overlays: Overlays) -> Result<Drawing, Error> {
    scene.validate()?;
    let item = panel(
        scene,
        overlays,
        Vec2::ZERO,
        (0, scene.size),
        scene.background,
    )?;
    Ok(Drawing {
        width: scene.size,
        height: scene.size,
        background: scene.background,
        dpi: scene.dpi,
        items: vec![item],
        arrows: Vec::new(),
        labels: Vec::new(),
    })
}

/// The whole figure: panels (in parallel, in order), cut to the sheet's rows, then captions,
/// title and signs, placed as [`Figure::compose`] places them.
pub fn figure(figure: &Figure) -> Result<Drawing, Error> {
    let scenes = figure.panel_scenes()?;
    let grid = figure.grid()?;
    let (top, _) = figure.panel_rows(grid.panel);
    let background = figure
        .panels
        .first()
        .map(|p| p.scene.background)
        .unwrap_or_default();
    let mut items = scenes
        .par_iter()
        .zip(&figure.panels)
        .enumerate()
        .map(|(k, (scene, p))| {
            let (x, y) = grid.panel_origin(k as u32);
            let overlays = p.overlays.unwrap_or(figure.overlays);
            let origin = Vec2::new(x as f32, y as f32);
            panel(
                scene,
                overlays,
                origin,
                (top, grid.panel_height),
                background,
            )
        })
        .collect::<Result<Vec<Item>, Error>>()?;
    items.extend(labels(figure, &grid, background));
    Ok(Drawing {
        width: grid.width,
        height: grid.height,
        background,
        dpi: figure.layout.dpi,
        items,
        arrows: Vec::new(),
        labels: Vec::new(),
    })
}

/// The captions, title and signs as text ([`Figure::labels`]: the sizes and places
/// [`Figure::compose`] uses).
fn labels(figure: &Figure, grid: &Grid, background: Background) -> Vec<Item> {
    let ink = text_colour(background).to_color_u8();
    let ink = [ink.red(), ink.green(), ink.blue(), ink.alpha()];
    figure
        .labels(grid)
        .into_iter()
        .filter_map(|label| {
            let (x, y) = label.centre;
            let line = text::line(label.text, label.size, x, y, Anchor::Centre);
            let outline = line.outline()?;
            Some(Item {
                shape: Shape::Text { line, outline },
                fill: Some(ink),
                stroke: None,
            })
        })
        .collect()
}
