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
use crate::shading::Shader;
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

/// The analytic reference: its image, its colours before rounding (as written: tone-mapped,
/// sRGB-encoded in linear mode; NaN where it draws nothing), and which pixels lie in its
/// highlight.
struct Reference {
    image: tiny_skia::Pixmap,
    colours: Vec<Vec3>,
    highlight: Vec<bool>,
}

/// The analytic render of `scene` (already seen, [`crate::viewpoint::seen`]) and its float pass
/// ([`crate::frame_float_colours`]: the same per-pixel program, the colours before rounding).
/// The highlight is where the specular term of every light that shades the scene, in the
/// scene's specular model, exceeds [`HIGHLIGHT_THRESHOLD`] in its largest channel: the float
/// pass of [`specular_only`].
fn reference(scene: &Scene) -> Result<Reference, Error> {
    let scene = Scene {
        shading: ShadingMode::Analytic,
        ..scene.clone()
    };
    let colours = frame_colours(&scene)?;
    let highlight = crate::frame_float_colours(&specular_only(&scene))?
        .into_iter()
        .map(|c| c.max_element() > HIGHLIGHT_THRESHOLD)
        .collect();
    Ok(Reference {
        image: crate::render(&scene)?,
        colours,
        highlight,
    })
}

/// The scene lit by its specular terms alone: ambient and diffuse strength 0 and a white object
/// (1 in sRGB is 1 in linear light too), so fragColour = 1 · (0 + 0 + Σ specular) is the sum
/// of the lights' specular terms, lightColour · specularStrength · factor, as the shader
/// computes them (the lights' colours decoded in linear mode).
fn specular_only(scene: &Scene) -> Scene {
    let mut only = scene.clone();
    only.material.ambient = 0.0;
    only.material.diffuse = 0.0;
    only.material.colour = Vec3::ONE;
    only
}

/// The frame's colours as written, before rounding ([`Shader::output_value`] of
/// [`crate::frame_float_colours`]), one per pixel, NaN where nothing is drawn.
fn frame_colours(scene: &Scene) -> Result<Vec<Vec3>, Error> {
    let shader = Shader::new(&crate::viewpoint::seen(scene));
    Ok(crate::frame_float_colours(scene)?
        .into_iter()
        .map(|c| {
            if c.is_finite() {
                shader.output_value(c)
            } else {
                c
            }
        })
        .collect())
}

/// The pixels (row-major) where errors are measured: those where the exact surface is seen at
/// the pixel centre and at the centres two pixels away in all eight directions (`reference`
/// finite there), so the outline, where a mesh's polygon and the exact rim differ by
/// construction, and the background are left out; for the top-down views also only those within
/// [`measure::INTERIOR_RADIUS`] of the centre, the sphere's documented interior (from 64 px up its
/// disc lies more than two pixels inside the rim, so for the sphere the disc alone decides; below
/// that the rim's pixels are left out too). A solid, framed by its own camera, is measured over
/// all of it.
fn interior(camera: crate::Camera, reference: &[Vec3], solid: bool) -> Vec<bool> {
    let n = camera.size as i64;
    let seen = |i: i64, j: i64| {
        i >= 0 && j >= 0 && i < n && j < n && reference[(j * n + i) as usize].is_finite()
    };
    (0..n * n)
        .map(|k| {
            let (i, j) = (k % n, k / n);
            (solid || measure::in_interior(camera, i as u32, j as u32))
                && (-1..=1).all(|dj| (-1..=1).all(|di| seen(i + 2 * di, j + 2 * dj)))
        })
        .collect()
}

/// RMSE in levels between two float images over the pixels `keep` selects (pixels either image
/// leaves undrawn, NaN, are skipped).
fn float_rmse(a: &[Vec3], b: &[Vec3], keep: impl Fn(usize) -> bool) -> f64 {
    let (mut sum, mut count) = (0f64, 0usize);
    for (index, (x, y)) in a.iter().zip(b).enumerate() {
        if keep(index) && x.is_finite() && y.is_finite() {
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
    let interior = interior(camera, &reference.colours, solid);
    let interior = |index: usize| interior[index];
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
            let colours = frame_colours(&scene)?;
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

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use crate::{Light, SpecularModel};

    fn srgb_to_linear(c: f64) -> f64 {
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    }

    #[test]
    fn the_highlight_is_the_specular_sum_of_every_light_in_the_scenes_model() {
        // Two lights (a directional one from the top left, a coloured point light at the
        // bottom right), Blinn–Phong, linear light: the highlight mask of the specular-only
        // float pass against the definition written out in f64 from the lecture's formulas,
        // Σ lightColour · specularStrength · max(N·H, 0)^shininess · attenuation, with no
        // highlight where N·L ≤ 0, the light colours decoded from sRGB.
        let lights: Vec<Light> = vec![
            Light::directional(Vec3::new(1.0, -1.0, -1.0)),
            "point:pos=2,-2,3:colour=0.5,0.6,1:atten=1,0.09,0.032"
                .parse()
                .unwrap(),
        ];
        let scene = Scene {
            size: 96,
            lights,
            specular_model: SpecularModel::Blinn,
            linear: true,
            material: crate::Material {
                shininess: 64.0,
                ..Default::default()
            },
            ..Scene::default()
        };
        let got = reference(&crate::viewpoint::seen(&scene))
            .unwrap()
            .highlight;

        let n = scene.size as f64;
        let (specular, shininess) = (scene.material.specular as f64, 64.0);
        let decoded = |c: [f64; 3]| DVec3::from_array(c.map(srgb_to_linear));
        let sources = [
            (
                None,
                DVec3::new(-1.0, 1.0, 1.0).normalize(),
                decoded([1.0; 3]),
            ),
            (
                Some(DVec3::new(2.0, -2.0, 3.0)),
                DVec3::ZERO,
                decoded([0.5, 0.6, 1.0]),
            ),
        ];
        let (mut near_threshold, mut upper_left, mut lower_right) = (0, 0, 0);
        for j in 0..scene.size {
            for i in 0..scene.size {
                let s = 0.45 * n;
                let (x, y) = (
                    (i as f64 + 0.5 - n / 2.0) / s,
                    (n / 2.0 - j as f64 - 0.5) / s,
                );
                let r2 = x * x + y * y;
                if r2 >= 1.0 {
                    continue;
                }
                let normal = DVec3::new(x, y, (1.0 - r2).sqrt()); // also the surface point
                let to_viewer = DVec3::Z;
                let mut sum = DVec3::ZERO;
                for (position, direction, colour) in sources {
                    let (to_light, intensity) = match position {
                        None => (direction, 1.0),
                        Some(p) => {
                            let d = (p - normal).length();
                            ((p - normal) / d, 1.0 / (1.0 + 0.09 * d + 0.032 * d * d))
                        }
                    };
                    if normal.dot(to_light) <= 0.0 {
                        continue;
                    }
                    let halfway = (to_light + to_viewer).normalize();
                    let factor = normal.dot(halfway).max(0.0).powf(shininess);
                    sum += colour * specular * factor * intensity;
                }
                let peak = sum.max_element();
                let k = (j * scene.size + i) as usize;
                if (peak - HIGHLIGHT_THRESHOLD as f64).abs() < 1e-4 {
                    near_threshold += 1;
                    continue;
                }
                let want = peak > HIGHLIGHT_THRESHOLD as f64;
                assert_eq!(got[k], want, "pixel ({i}, {j}): specular peak {peak}");
                if want && x < 0.0 && y > 0.0 {
                    upper_left += 1;
                }
                if want && x > 0.0 && y < 0.0 {
                    lower_right += 1;
                }
            }
        }
        assert!(
            near_threshold < 5,
            "{near_threshold} pixels at the threshold"
        );
        // Both lights make a highlight.
        assert!(
            upper_left > 20 && lower_right > 5,
            "{upper_left}, {lower_right}"
        );
    }
}
