//! The speed–accuracy trade: each mesh-based mode over a ladder of mesh sizes, timed stage by
//! stage and measured against the analytic reference.
//!
//! Errors are in 8-bit levels over the disc's interior ([`measure::in_interior`]), and over the
//! highlight alone: the interior pixels where the analytic render's specular term exceeds
//! [`HIGHLIGHT_THRESHOLD`]. The 8-bit errors carry a quantisation floor (both images are rounded,
//! about 0.1–0.2 levels RMSE once the true error is small), which would flatten the fitted slope
//! at fine meshes; so the convergence order is fitted to [`Measurement::rmse_float`], the same
//! comparison made on the colours before rounding.

pub mod chart;

use std::time::{Duration, Instant};

use glam::Vec3;

use crate::frame::Frame;
use crate::measure::{self, error_stats};
use crate::object;
use crate::output::{PngCompression, encode_png};
use crate::shading::lights::sum_terms;
use crate::shading::scene_lights::effective_lights;
use crate::shading::{Shader, linear_to_srgb, srgb_to_linear};
use crate::{Error, Scene, ShadingMode, render_frame};

/// The modes a trade-off compares (analytic is the reference).
pub const MODES: [ShadingMode; 3] = [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong];

/// The analytic specular term (its largest channel) above which a pixel is in the highlight.
pub const HIGHLIGHT_THRESHOLD: f32 = 0.1;

/// One mode at one mesh size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// The shading mode.
    pub mode: ShadingMode,
    /// The `--vertices` asked for.
    pub requested: u32,
    /// Vertices in the mesh.
    pub vertices: usize,
    /// Triangles in the mesh.
    pub triangles: usize,
    /// Mean edge length h (world units; the sphere's radius is 1).
    pub edge_length: f32,
    /// Median stage times of the warm renders, and the median total.
    pub times: Timings,
    /// RMSE over the interior, 8-bit levels.
    pub rmse: f64,
    /// Largest error over the interior, 8-bit levels.
    pub max_error: u8,
    /// RMSE over the highlight region; NaN where the scene has no highlight.
    pub rmse_highlight: f64,
    /// RMSE over the interior of the colours before rounding, in levels: no quantisation floor.
    pub rmse_float: f64,
}

/// Milliseconds per stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Sampling and triangulation.
    pub triangulate: f64,
    /// Face and vertex normals.
    pub normals: f64,
    /// Lighting, rasterising and compositing.
    pub shade: f64,
    /// PNG encoding.
    pub encode: f64,
    /// The median of the per-render totals.
    pub total: f64,
}

/// One timed frame, exactly as the trade-off times it: [`render_frame`], then PNG encoding.
/// The `tradeoff` benchmark runs this too, so the chart's times and the benchmark's agree.
/// The mesh is made for every frame (the mesh cache is bypassed: its copy is not what meshing
/// costs).
pub fn timed_frame(scene: &Scene, png: PngCompression) -> Result<(Frame, Duration), Error> {
    let frame = object::without_mesh_cache(|| render_frame(scene))?;
    let start = Instant::now();
    let bytes = encode_png(&frame.pixmap, scene.dpi, png)?;
    std::hint::black_box(bytes);
    Ok((frame, start.elapsed()))
}

/// Renders `scene` in `mode` with `vertices`: one cold render, then `repeats` warm ones whose
/// per-stage medians are returned, with the last frame.
fn time_renders(
    scene: &Scene,
    png: PngCompression,
    repeats: usize,
) -> Result<(Frame, Timings), Error> {
    let (mut frame, _) = timed_frame(scene, png)?;
    let mut samples: [Vec<f64>; 5] = Default::default();
    for _ in 0..repeats.max(1) {
        let (next, encode) = timed_frame(scene, png)?;
        let t = next.times;
        let stages = [t.triangulate, t.normals, t.shade, encode].map(|d| d.as_secs_f64() * 1e3);
        for (sample, value) in samples
            .iter_mut()
            .zip(stages.iter().chain([&stages.iter().sum()]))
        {
            sample.push(*value);
        }
        frame = next;
    }
    let [triangulate, normals, shade, encode, total] = samples.map(median);
    Ok((
        frame,
        Timings {
            triangulate,
            normals,
            shade,
            encode,
            total,
        },
    ))
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// The analytic reference in float (clamped, encoded to sRGB in linear mode, not rounded), and
/// which pixels of the interior lie in its highlight.
struct Reference {
    image: tiny_skia::Pixmap,
    colours: Vec<Vec3>,
    highlight: Vec<bool>,
}

fn reference(scene: &Scene) -> Result<Reference, Error> {
    let scene = Scene {
        shading: ShadingMode::Analytic,
        ..scene.clone()
    };
    let (camera, shader) = (scene.camera(), Shader::new(&scene));
    let size = camera.size;
    let terrain = object::terrain_of(&scene.object);
    // The highlight is the specular term of every light that shades the scene (its colours
    // decoded as the shader decodes them), in the scene's specular model.
    let lights: Vec<_> = effective_lights(&scene)
        .into_iter()
        .map(|mut light| {
            if scene.linear {
                light.colour = light.colour.map(srgb_to_linear);
            }
            light.prepare(scene.area_samples)
        })
        .collect();
    let solid = match crate::solid::draws(&scene) {
        true => Some(crate::solid::exact_surfaces(&scene)?),
        false => None,
    };
    let term_colours: Vec<_> = lights
        .iter()
        .map(|l| l.term_colours(&scene.material))
        .collect();
    let (mut colours, mut highlight) = (Vec::new(), Vec::new());
    for j in 0..size {
        for i in 0..size {
            // The analytic render's colour there, before rounding (a solid's misses are outside
            // the measured interior).
            let (position, normal) = match &solid {
                Some(seen) => seen[(j * size + i) as usize].unwrap_or((Vec3::ZERO, Vec3::Z)),
                None => object::exact_surface(
                    &scene.object,
                    terrain.as_ref(),
                    camera.pixel_centre(i, j),
                ),
            };
            colours.push(output_value(&shader, shader.shade(position, normal)));
            let to_viewer = shader.to_viewer(position);
            let terms = sum_terms(
                &lights,
                &term_colours,
                &scene.material,
                scene.specular_model,
                position,
                normal,
                to_viewer,
            );
            highlight.push(terms.specular.max_element() > HIGHLIGHT_THRESHOLD);
        }
    }
    Ok(Reference {
        image: crate::render(&scene)?,
        colours,
        highlight,
    })
}

/// A colour as it is written, before rounding: tone-mapped (clamped by default) and
/// sRGB-encoded in linear mode, as [`Shader::encode`] does before it rounds.
fn output_value(shader: &Shader, colour: Vec3) -> Vec3 {
    let c = shader.tone.apply(colour, shader.white);
    if shader.linear {
        c.map(linear_to_srgb)
    } else {
        c
    }
}

/// The frame's colours before rounding, one per pixel, through the render's own dispatch and
/// pixel programs ([`crate::float_colours`]), then written as the image is (tone, sRGB).
fn float_colours(scene: &Scene, frame: &Frame) -> Result<Vec<Vec3>, Error> {
    let shader = Shader::new(scene);
    let shaded = frame
        .mesh
        .as_ref()
        .expect("invariant broken: mesh modes keep their mesh");
    Ok(crate::float_colours(scene, shaded)?
        .into_iter()
        .map(|c| output_value(&shader, c))
        .collect())
}

/// RMSE in levels between two float images over the pixels `keep` selects (uncovered pixels,
/// NaN, are skipped).
fn float_rmse(a: &[Vec3], b: &[Vec3], keep: impl Fn(usize) -> bool) -> f64 {
    let (mut sum, mut count) = (0f64, 0usize);
    for (index, (x, y)) in a.iter().zip(b).enumerate() {
        if keep(index) && x.is_finite() {
            sum += (255.0 * (*x - *y)).length_squared() as f64;
            count += 3;
        }
    }
    if count == 0 {
        f64::NAN
    } else {
        (sum / count as f64).sqrt()
    }
}

/// Measures every mode in `modes` at every mesh size of `ladder`, `repeats` warm renders each.
pub fn measure(
    scene: &Scene,
    modes: &[ShadingMode],
    ladder: &[u32],
    repeats: usize,
    png: PngCompression,
) -> Result<Vec<Measurement>, Error> {
    scene.validate()?;
    // A solid is seen by its own oblique camera (crate::solid): its view and light filled in, its
    // exact surface ray-cast, its interior the pixels away from its outline.
    let solid = crate::solid::draws(scene);
    let scene = &crate::viewpoint::seen(scene);
    let camera = scene.camera();
    let reference = reference(scene)?;
    let size = camera.size as usize;
    let solid_interior = solid.then(|| crate::solid::interior(scene)).transpose()?;
    let interior = |index: usize| match &solid_interior {
        Some(inside) => inside[index],
        None => measure::in_interior(camera, (index % size) as u32, (index / size) as u32),
    };
    let mut rows = Vec::new();
    for &mode in modes {
        for &requested in ladder {
            let scene = Scene {
                shading: mode,
                vertices: requested,
                ..scene.clone()
            };
            let (frame, times) = time_renders(&scene, png, repeats)?;
            let inside = |i: u32, j: u32| interior(j as usize * size + i as usize);
            let all = error_stats(&frame.pixmap, &reference.image, inside);
            let highlight = error_stats(&frame.pixmap, &reference.image, |i, j| {
                inside(i, j) && reference.highlight[j as usize * size + i as usize]
            });
            let colours = if solid {
                let shader = Shader::new(&scene);
                let float = crate::frame_float_colours(&scene)?;
                float
                    .into_iter()
                    .map(|c| output_value(&shader, c))
                    .collect()
            } else {
                float_colours(&scene, &frame)?
            };
            let mesh = &frame
                .mesh
                .as_ref()
                .expect("invariant broken: mesh modes keep their mesh")
                .mesh;
            rows.push(Measurement {
                mode,
                requested,
                vertices: mesh.num_vertices(),
                triangles: mesh.num_triangles(),
                edge_length: mesh.mean_edge_length(),
                times,
                rmse: all.rmse,
                max_error: all.max,
                rmse_highlight: if highlight.pixels == 0 {
                    f64::NAN
                } else {
                    highlight.rmse
                },
                rmse_float: float_rmse(&colours, &reference.colours, interior),
            });
        }
    }
    Ok(rows)
}

/// The observed convergence order p in error ∝ hᵖ: the least-squares slope of ln(error) against
/// ln(h) over a mode's rows, with `error` picking the error measure. `None` with fewer than two
/// usable points.
pub fn convergence_order(rows: &[Measurement], error: impl Fn(&Measurement) -> f64) -> Option<f64> {
    measure::log_log_slope(rows.iter().map(|r| (r.edge_length as f64, error(r))))
}

/// The CSV columns, in order, as `--help` documents them.
pub const CSV_HEADER: &str = "mode,vertices,triangles,edge_length,ms_triangulate,ms_normals,ms_shade,ms_encode,ms_total,rmse,max_error,rmse_highlight,rmse_float";

/// Reads measurements written by [`to_csv`] back, so a chart or table can be redrawn without
/// measuring again (times measured on a quiet machine stay those times). The error names the line
/// and what is wrong with it.
pub fn from_csv(text: &str) -> Result<Vec<Measurement>, String> {
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, header)) if header.trim() == CSV_HEADER => {}
        _ => return Err(format!("line 1: the header must be '{CSV_HEADER}'")),
    }
    lines
        .filter(|(_, line)| !line.trim().is_empty())
        .map(|(index, line)| {
            let at = |what: &str| format!("line {}: {what}", index + 1);
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() != 13 {
                return Err(at(&format!("{} fields, expected 13", fields.len())));
            }
            let number = |k: usize| -> Result<f64, String> {
                fields[k]
                    .parse()
                    .map_err(|_| at(&format!("'{}' is not a number", fields[k])))
            };
            let mode = MODES
                .into_iter()
                .find(|m| m.name() == fields[0])
                .ok_or_else(|| {
                    at(&format!(
                        "'{}' is not one of flat, gouraud, phong",
                        fields[0]
                    ))
                })?;
            let vertices = number(1)? as usize;
            Ok(Measurement {
                mode,
                requested: vertices as u32,
                vertices,
                triangles: number(2)? as usize,
                edge_length: number(3)? as f32,
                times: Timings {
                    triangulate: number(4)?,
                    normals: number(5)?,
                    shade: number(6)?,
                    encode: number(7)?,
                    total: number(8)?,
                },
                rmse: number(9)?,
                max_error: number(10)? as u8,
                rmse_highlight: if fields[11].is_empty() {
                    f64::NAN
                } else {
                    number(11)?
                },
                rmse_float: number(12)?,
            })
        })
        .collect()
}

/// The measurements as CSV: a header row, then one row per mode × mesh size. Times in
/// milliseconds, errors in 8-bit levels; an empty `rmse_highlight` means the scene has none.
pub fn to_csv(rows: &[Measurement]) -> String {
    let mut out = format!("{CSV_HEADER}\n");
    for r in rows {
        let t = r.times;
        let highlight = if r.rmse_highlight.is_nan() {
            String::new()
        } else {
            format!("{:.4}", r.rmse_highlight)
        };
        out += &format!(
            "{},{},{},{:.5},{:.3},{:.3},{:.3},{:.3},{:.3},{:.4},{},{},{:.4}\n",
            r.mode.name(),
            r.vertices,
            r.triangles,
            r.edge_length,
            t.triangulate,
            t.normals,
            t.shade,
            t.encode,
            t.total,
            r.rmse,
            r.max_error,
            highlight,
            r.rmse_float
        );
    }
    out
}
