//! The oblique terrain view: occlusion, hidden surfaces against ray sampling of the exact
//! heightfield, no holes, elevation 90 = the map, determinism.

use crate::geometry::terrain::{Terrain, TerrainPreset};
use crate::geometry::view::{View, ViewTransform};
use crate::oblique;
use crate::raster::depth;
use crate::raster::{FlatProgram, flat_colours};
use crate::shading::Shader;
use crate::sun::to_sun;
use crate::{Background, DirectionalLight, Material, Scene, ShadingMode, render};
use glam::{DVec2, Vec3};

fn terrain_scene(preset: TerrainPreset, view: View, shading: ShadingMode) -> Scene {
    Scene {
        size: 160,
        vertices: 4000,
        shading,
        object: crate::Object::Terrain { preset, seed: 1 },
        view: Some(view),
        background: Background::Colour(Vec3::ZERO),
        ..Scene::default()
    }
}

/// White, diffuse only, ambient 0: a pixel is 255·max(N·L, 0).
fn diffuse_only(mut scene: Scene, sun: Vec3) -> Scene {
    scene.light = DirectionalLight {
        direction: -sun,
        colour: Vec3::ONE,
    };
    scene.material = Material {
        colour: Vec3::ONE,
        ambient: 0.0,
        diffuse: 1.0,
        specular: 0.0,
        shininess: 1.0,
    };
    scene
}

/// The pixel ray at (i, j): the world point at view depth `z`.
fn ray(scene: &Scene, t: &ViewTransform, i: u32, j: u32) -> impl Fn(f64) -> Vec3 {
    let xy = scene.camera().pixel_centre(i, j);
    let t = *t;
    move |z| t.unapply(xy.extend(z as f32))
}

/// Where a pixel ray (from the camera down, step 0.002 in depth) enters the terrain and where it
/// leaves it again, in order: (entry depth, exit depth).
fn crossings(terrain: &Terrain, at: &impl Fn(f64) -> Vec3) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut above = true;
    let mut z = 3.0;
    while z > -3.0 {
        let p = at(z);
        let inside = p.x.abs() <= 1.0 && p.y.abs() <= 1.0;
        let under = inside && (p.z as f64) < terrain.height(p.truncate().as_dvec2());
        if under && above {
            out.push((z, f64::NEG_INFINITY));
        }
        if !under && !above {
            out.last_mut().unwrap().1 = z;
        }
        above = !under;
        z -= 0.002;
    }
    out
}

const LOW_VIEW: View = View {
    elevation: 20.0,
    azimuth: 180.0,
};

#[test]
fn the_ridge_in_front_wins_over_the_valley_behind_it() {
    // The crater from the south, 20° up: the near rim hides part of the bowl behind it. Lit from
    // the south-east, low: the rim's outer slope is bright, the bowl's near inner slope dark.
    let sun = to_sun(150.0, 25.0);
    let terrain = Terrain::new(TerrainPreset::Crater, 1);
    let t = ViewTransform::of_terrain(LOW_VIEW, &terrain);
    let shade = |p: Vec3| {
        let n = terrain.normal(p.truncate().as_dvec2());
        255.0 * n.dot(sun).max(0.0)
    };
    for shading in [ShadingMode::Analytic, ShadingMode::Phong, ShadingMode::Flat] {
        let mut scene = diffuse_only(terrain_scene(TerrainPreset::Crater, LOW_VIEW, shading), sun);
        scene.vertices = 20_000;
        let image = render(&scene).unwrap();
        let (mut overlaps, mut worst) = (0, 0.0f32);
        for j in (2..158).step_by(2) {
            for i in (2..158).step_by(2) {
                let at = ray(&scene, &t, i, j);
                let hits = crossings(&terrain, &at);
                // Two surfaces on the ray, the front one more than grazed (away from silhouettes,
                // where one pixel's footprint holds both).
                if hits.len() < 2 || hits[0].0 - hits[0].1 < 0.1 {
                    continue;
                }
                let (front, hidden) = (shade(at(hits[0].0)), shade(at(hits[1].0)));
                if (front - hidden).abs() < 60.0 {
                    continue; // only where the two surfaces look clearly different
                }
                overlaps += 1;
                let got = image.pixel(i, j).unwrap().red() as f32;
                let err = (got - front).abs();
                assert!(
                    err < (got - hidden).abs(),
                    "{shading:?} ({i}, {j}): {got} is nearer the hidden {hidden} than the front {front}"
                );
                worst = worst.max(err);
            }
        }
        eprintln!("{shading:?}: {overlaps} overlap pixels, worst {worst}");
        assert!(
            overlaps >= 20,
            "{shading:?}: only {overlaps} overlap pixels tested"
        );
        let limit = match shading {
            ShadingMode::Analytic => 8.0,
            _ => 40.0,
        };
        assert!(
            worst < limit,
            "{shading:?}: worst {worst} vs the front surface"
        );
    }
}

#[test]
fn no_pixel_shows_a_point_behind_another_surface_point() {
    for (preset, view) in [
        (TerrainPreset::Crater, LOW_VIEW),
        (
            TerrainPreset::Hills,
            View {
                elevation: 25.0,
                azimuth: 135.0,
            },
        ),
        (
            TerrainPreset::Waves,
            View {
                elevation: 15.0,
                azimuth: 300.0,
            },
        ),
    ] {
        let terrain = Terrain::new(preset, 1);
        let t = ViewTransform::of_terrain(view, &terrain);
        for (shading, tol) in [(ShadingMode::Phong, 0.02), (ShadingMode::Analytic, 0.006)] {
            let scene = terrain_scene(preset, view, shading);
            let seen = oblique::seen_points(&scene).unwrap();
            let mut checked = 0;
            for j in (3..160).step_by(8) {
                for i in (3..160).step_by(8) {
                    let Some(p) = seen[(j * 160 + i) as usize] else {
                        continue;
                    };
                    checked += 1;
                    let h = |q: Vec3| {
                        terrain.height(q.truncate().as_dvec2().clamp(DVec2::NEG_ONE, DVec2::ONE))
                    };
                    assert!(
                        (p.z as f64 - h(p)).abs() < tol,
                        "{preset} {shading:?}: off the surface"
                    );
                    // No surface point nearer the camera than p: along the ray, over the square,
                    // z − h keeps one sign (beyond the tolerance) until p. Both signs occur where
                    // the ray first enters under the sheet through the square's open border
                    // (waves), which is not a surface point: only a change of sign is one.
                    let at = ray(&scene, &t, i, j);
                    let depth = t.apply(p).z as f64;
                    let (mut above, mut below) = (None, None);
                    let mut z = 3.0;
                    while z > depth + 0.01 {
                        let q = at(z);
                        if q.x.abs() <= 1.0 && q.y.abs() <= 1.0 {
                            let v = q.z as f64 - h(q);
                            if v > tol {
                                above.get_or_insert(z);
                            }
                            if v < -tol {
                                below.get_or_insert(z);
                            }
                        }
                        z -= 0.002;
                    }
                    assert!(
                        above.is_none() || below.is_none(),
                        "{preset} {shading:?} ({i}, {j}): the ray crosses the surface at depths {above:?}/{below:?} before the point shown at {depth}"
                    );
                }
            }
            assert!(checked > 40, "{preset}: {checked} pixels checked");
        }
    }
}

#[test]
fn no_holes_inside_the_outline() {
    for view in [
        LOW_VIEW,
        View {
            elevation: 35.0,
            azimuth: 45.0,
        },
    ] {
        let scene = terrain_scene(TerrainPreset::Hills, view, ShadingMode::Phong);
        let shader = Shader::new(&scene);
        let (mesh, _, _) = oblique::oblique_mesh(&scene, &shader).unwrap();
        let (regions, _) = oblique::view_regions(&scene, &mesh).unwrap();
        let mask = depth::union_mask(scene.camera(), &regions).unwrap();
        let seen = oblique::seen_points(&scene).unwrap();
        let full = mask.data().iter().filter(|&&m| m == 255).count();
        let holes = mask
            .data()
            .iter()
            .zip(&seen)
            .filter(|(m, s)| **m == 255 && s.is_none())
            .count();
        assert!(full > 5000, "{full}");
        assert_eq!(
            holes, 0,
            "{holes} fully covered pixels drawn by no triangle"
        );
    }
}

#[test]
fn the_painters_order_agrees_with_the_depth_buffer() {
    for view in [
        LOW_VIEW,
        View {
            elevation: 12.0,
            azimuth: 70.0,
        },
    ] {
        let scene = terrain_scene(TerrainPreset::Crater, view, ShadingMode::Flat);
        let shader = Shader::new(&scene);
        let (mesh, faces, _) = oblique::oblique_mesh(&scene, &shader).unwrap();
        let (regions, depths) = oblique::view_regions(&scene, &mesh).unwrap();
        let colours = flat_colours(&mesh, &faces, &shader);
        let program = FlatProgram::new(&colours, &shader);
        let by_depth = depth::shade_float_depth(scene.camera(), &regions, &depths, &program);
        let order = depth::back_to_front(&mesh, view.horizontal());
        assert_eq!(order.len(), mesh.num_triangles());
        let mut painted = vec![Vec3::NAN; by_depth.len()];
        for &t in &order {
            let r = regions[t];
            crate::raster::covered_pixels(r.corners, 160, 0..160, |i, j| {
                painted[(j * 160 + i) as usize] = colours[t];
            });
        }
        let drawn = by_depth.iter().filter(|c| c.is_finite()).count();
        let differ = by_depth
            .iter()
            .zip(&painted)
            .filter(|(a, b)| a.is_finite() && (**a - **b).abs().max_element() > 1e-6)
            .count();
        assert!(drawn > 3000, "{drawn}");
        assert!(differ * 1000 <= drawn, "{differ} of {drawn} pixels differ");
        // The plain far-to-near sort by centroid, without the neighbour constraints, is not
        // what is tested here; the order must also differ from the index order.
        assert!(order.iter().enumerate().any(|(k, &t)| k != t));
    }
}

#[test]
fn elevation_90_is_the_top_down_map() {
    for shading in ShadingMode::ALL {
        let map = terrain_scene(TerrainPreset::Hills, View::default(), shading);
        let spun = Scene {
            view: Some(View {
                elevation: 90.0,
                azimuth: 540.0,
            }),
            ..map.clone()
        };
        assert_eq!(render(&map).unwrap().data(), render(&spun).unwrap().data());
        // The oblique path itself, forced at elevation 90, draws the same interior pixels.
        let forced = crate::render_oblique_frame(&map).unwrap().pixmap;
        let top = render(&map).unwrap();
        let (mut same, mut total) = (0, 0);
        for j in 20..140 {
            for i in 20..140 {
                total += 1;
                let (a, b) = (top.pixel(i, j).unwrap(), forced.pixel(i, j).unwrap());
                let d = (a.red() as i32 - b.red() as i32).abs();
                assert!(d <= 1, "{shading:?} ({i}, {j}): {d}");
                same += (d == 0) as u32;
            }
        }
        assert!(same * 100 >= total * 99, "{shading:?}: {same} of {total}");
    }
}

#[test]
fn oblique_output_is_the_same_on_any_number_of_threads() {
    let view = View {
        elevation: 30.0,
        azimuth: 200.0,
    };
    for shading in ShadingMode::ALL {
        let scene = terrain_scene(TerrainPreset::Hills, view, shading);
        assert_eq!(
            super::render_on_threads(&scene, 1),
            super::render_on_threads(&scene, 3),
            "{shading:?}"
        );
    }
}

#[test]
fn a_view_below_the_horizon_is_refused() {
    let low = Scene {
        view: Some(View {
            elevation: 0.0,
            azimuth: 0.0,
        }),
        ..terrain_scene(TerrainPreset::Hills, View::default(), ShadingMode::Flat)
    };
    assert!(render(&low).unwrap_err().to_string().contains("elevation"));
}
