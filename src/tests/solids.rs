//! The cube and the cylinder: face normals exact on a cube, averaged normals wrong towards its
//! edges, `--crease` fixing them, the cylinder's side converging, no cracks, occlusion from every
//! side, and `--crease` leaving smooth objects alone.

use crate::Object;
use crate::View;
use crate::geometry::solid::{self, Solid};
use crate::{Background, Material, Scene, ShadingMode, render, render_frame};
use glam::{DVec3, Vec3};

fn scene(object: Object, shading: ShadingMode, crease: Option<f32>, view: View) -> Scene {
    Scene {
        size: 160,
        vertices: 400,
        shading,
        object,
        view: Some(view),
        crease,
        background: Background::Colour(Vec3::ZERO),
        // The solids' own sun, as the command line gives them.
        ..Scene::of(object)
    }
}

const CUBE: Object = Object::Cube { scale: Vec3::ONE };
const CYLINDER: Object = Object::Cylinder { scale: Vec3::ONE };

fn view(elevation: f32, azimuth: f32) -> View {
    View { elevation, azimuth }
}

/// What the exact solid shows at each pixel (row-major): its model point and outward normal.
fn seen(scene: &Scene) -> Vec<Option<(DVec3, DVec3)>> {
    let scene = crate::solid::seen_scene(scene);
    let (solid, scale) = scene.object.solid().unwrap();
    let t = solid::view_transform(solid, scale, scene.view());
    let (n, d) = (scene.size, scene.view().to_camera());
    (0..n * n)
        .map(|k| {
            let xy = scene.camera().pixel_centre(k % n, k / n);
            crate::solid::exact_seen(solid, scale, &t, d, xy)
                .map(|(p, n)| (p.as_dvec3(), n.as_dvec3()))
        })
        .collect()
}

/// The pixels whose 5 × 5 neighbourhood sees one face (one exact normal, for the cylinder's
/// side: the side), with the model point seen: inside a face, away from edges and outline.
fn inside_faces(scene: &Scene) -> Vec<(u32, u32, DVec3, DVec3)> {
    let n = scene.size;
    let seen = seen(scene);
    let face: Vec<Option<i32>> = seen
        .iter()
        .map(|s| {
            s.map(|(_, n)| {
                if n.z.abs() > 0.999 {
                    n.z.signum() as i32 * 3
                } else if n.x.abs() > 0.999 {
                    n.x.signum() as i32
                } else if n.y.abs() > 0.999 {
                    n.y.signum() as i32 * 2
                } else {
                    7 // the cylinder's side
                }
            })
        })
        .collect();
    let at = |i: u32, j: u32| face[(j * n + i) as usize];
    let mut out = Vec::new();
    for j in 2..n - 2 {
        for i in 2..n - 2 {
            let Some(f) = at(i, j) else { continue };
            let same = (j - 2..=j + 2).all(|y| (i - 2..=i + 2).all(|x| at(x, y) == Some(f)));
            if same {
                let (p, normal) = seen[(j * n + i) as usize].unwrap();
                out.push((i, j, p, normal));
            }
        }
    }
    out
}

fn pixel(p: &tiny_skia::Pixmap, i: u32, j: u32) -> [u8; 4] {
    let c = p.pixel(i, j).unwrap();
    [c.red(), c.green(), c.blue(), c.alpha()]
}

fn diff(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..3).map(|k| a[k].abs_diff(b[k])).max().unwrap()
}

/// The largest channel difference between two renders over the given pixels, and its mean.
fn compare(a: &Scene, b: &Scene, pixels: &[(u32, u32, DVec3, DVec3)]) -> (u8, f64) {
    let (pa, pb) = (render(a).unwrap(), render(b).unwrap());
    let d: Vec<u8> = pixels
        .iter()
        .map(|&(i, j, _, _)| diff(pixel(&pa, i, j), pixel(&pb, i, j)))
        .collect();
    let mean = d.iter().map(|&x| x as f64).sum::<f64>() / d.len().max(1) as f64;
    (d.into_iter().max().unwrap_or(0), mean)
}

fn with(scene: &Scene, shading: ShadingMode, crease: Option<f32>) -> Scene {
    Scene {
        shading,
        crease,
        ..scene.clone()
    }
}

#[test]
fn flat_cube_is_the_analytic_cube_inside_every_face_from_every_side() {
    // Face normals are exact on a cube; and were a back face drawn over a front one, its
    // different normal would show. Three faces in sight from every azimuth and elevation here.
    for el in [20.0, 45.0, 70.0] {
        for az in (0..12).map(|k| 15.0 + 30.0 * k as f32) {
            let s = scene(CUBE, ShadingMode::Flat, None, view(el, az));
            let pixels = inside_faces(&s);
            assert!(pixels.len() > 5000, "el {el} az {az}: {}", pixels.len());
            let (max, _) = compare(&s, &with(&s, ShadingMode::Analytic, None), &pixels);
            assert!(
                max <= 1,
                "el {el} az {az}: flat differs from analytic by {max}"
            );
        }
    }
}

#[test]
fn averaged_normals_are_wrong_inside_the_cubes_faces_and_worse_towards_the_edges() {
    let s = scene(
        CUBE,
        ShadingMode::Phong,
        None,
        crate::scene::view::SOLID_VIEW,
    );
    let analytic = render(&with(&s, ShadingMode::Analytic, None)).unwrap();
    let phong = render(&s).unwrap();
    // Distance from the model point to its face's nearest edge, 0 at the edge, 1 at the centre.
    let mut bands = [(0.0f64, 0usize); 4];
    for (i, j, p, n) in inside_faces(&s) {
        let inplane = p - n * p.dot(n);
        let to_edge = 1.0 - inplane.abs().max_element();
        let band = ((to_edge / 0.25) as usize).min(3);
        bands[band].0 += diff(pixel(&phong, i, j), pixel(&analytic, i, j)) as f64;
        bands[band].1 += 1;
    }
    let means: Vec<f64> = bands.iter().map(|(s, n)| s / *n as f64).collect();
    assert!(means[0] > 10.0, "near the edges only {means:?} levels off");
    assert!(
        means[0] > 4.0 * means[3].max(0.5),
        "the error does not grow towards the edges: {means:?}"
    );
}

#[test]
fn split_at_30_degrees_the_phong_cube_is_the_analytic_cube_within_one_level() {
    for v in [view(30.0, 35.0), view(55.0, 200.0), view(15.0, 290.0)] {
        let s = scene(CUBE, ShadingMode::Phong, Some(30.0), v);
        let pixels = inside_faces(&s);
        let (max, _) = compare(&s, &with(&s, ShadingMode::Analytic, None), &pixels);
        assert!(max <= 1, "{v:?}: Phong split at 30° is {max} levels off");
        let gouraud = with(&s, ShadingMode::Gouraud, Some(30.0));
        let (max, _) = compare(&gouraud, &with(&s, ShadingMode::Analytic, None), &pixels);
        assert!(max <= 1, "{v:?}: Gouraud split at 30° is {max} levels off");
    }
}

/// Least-squares slope of ln y against ln x.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (mx, my) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + x.ln() / n, b + y.ln() / n)
    });
    let sxy: f64 = points
        .iter()
        .map(|(x, y)| (x.ln() - mx) * (y.ln() - my))
        .sum();
    let sxx: f64 = points.iter().map(|(x, _)| (x.ln() - mx).powi(2)).sum();
    sxy / sxx
}

#[test]
fn the_cylinders_side_converges_to_analytic_and_its_cap_edge_stays_sharp_with_the_crease() {
    // White and diffuse only, so the 8-bit levels resolve the error as far as possible.
    let base = Scene {
        size: 200,
        material: Material {
            colour: Vec3::ONE,
            ambient: 0.0,
            diffuse: 1.0,
            specular: 0.0,
            shininess: 1.0,
        },
        ..scene(
            CYLINDER,
            ShadingMode::Phong,
            Some(30.0),
            crate::scene::view::SOLID_VIEW,
        )
    };
    let side: Vec<_> = inside_faces(&base)
        .into_iter()
        .filter(|&(_, _, p, n)| n.z.abs() < 0.5 && p.z.abs() < 0.8)
        .collect();
    assert!(side.len() > 3000, "{}", side.len());
    let analytic = render(&with(&base, ShadingMode::Analytic, None)).unwrap();
    let mut orders = Vec::new();
    for mode in [ShadingMode::Flat, ShadingMode::Phong] {
        let mut points = Vec::new();
        for vertices in [40, 60, 100, 160, 250] {
            // Split at 60°: the caps' 90° edges, never the side's facets (under 60° apart
            // from 7 columns on), which at 30° would be split on the coarsest meshes.
            let s = Scene {
                vertices,
                ..with(&base, mode, Some(60.0))
            };
            let frame = render_frame(&s).unwrap();
            let h = frame.mesh.as_ref().unwrap().mesh.mean_edge_length() as f64;
            let sq: f64 = side
                .iter()
                .map(|&(i, j, _, _)| {
                    (diff(pixel(&frame.pixmap, i, j), pixel(&analytic, i, j)) as f64).powi(2)
                })
                .sum();
            points.push((h, (sq / side.len() as f64).sqrt().max(1e-3)));
        }
        let order = slope(&points);
        orders.push(order);
        assert!(
            points.last().unwrap().1 < points[0].1 / 2.0,
            "{mode:?}: {points:?}"
        );
        eprintln!("{mode:?}: order {order:.2} {points:?}");
    }
    // Flat: first order in the edge length; Phong's interpolated normals: about second.
    assert!(
        orders[0] > 0.7 && orders[0] < 1.5,
        "flat order {}",
        orders[0]
    );
    assert!(orders[1] > 1.4, "Phong order {}", orders[1]);

    // The top cap's rim: exact with the crease (the rim vertices keep the cap's normal), smeared
    // towards the side's normal without it.
    let rim: Vec<_> = inside_faces(&base)
        .into_iter()
        .filter(|&(_, _, p, n)| n.z > 0.999 && p.truncate().length() > 0.85)
        .collect();
    assert!(rim.len() > 200, "{}", rim.len());
    let analytic = with(&base, ShadingMode::Analytic, None);
    let (sharp, _) = compare(&base, &analytic, &rim);
    assert!(sharp <= 1, "cap rim with the crease is {sharp} levels off");
    let (_, smeared) = compare(&with(&base, ShadingMode::Phong, None), &analytic, &rim);
    assert!(
        smeared > 5.0,
        "cap rim without the crease only {smeared} levels off"
    );
}

#[test]
fn an_ambient_only_solid_is_one_colour_with_no_crack_along_its_edges() {
    for object in [CUBE, CYLINDER] {
        for shading in [
            ShadingMode::Flat,
            ShadingMode::Gouraud,
            ShadingMode::Phong,
            ShadingMode::Analytic,
        ] {
            for (crease, vertices) in [(None, 400), (Some(30.0), 400), (None, 3200)] {
                let s = Scene {
                    vertices,
                    material: Material {
                        ambient: 1.0,
                        diffuse: 0.0,
                        specular: 0.0,
                        ..Material::default()
                    },
                    background: Background::Transparent,
                    ..scene(object, shading, crease, view(35.0, 130.0))
                };
                let p = render(&s).unwrap();
                let n = s.size as i32;
                let mut colours = std::collections::BTreeSet::new();
                for j in 0..n {
                    for i in 0..n {
                        let c = pixel(&p, i as u32, j as u32);
                        if c[3] == 255 {
                            colours.insert([c[0], c[1], c[2]]);
                        } else if c[3] > 0 {
                            // A partly covered pixel lies on the outline: next to an empty one.
                            let edge = (-1..=1).any(|dj| {
                                (-1..=1).any(|di| {
                                    let (x, y) = (i + di, j + dj);
                                    x < 0 || y < 0 || x >= n || y >= n || {
                                        let q = pixel(&p, x as u32, y as u32);
                                        q[3] < c[3] || q[3] == 0
                                    }
                                })
                            });
                            assert!(edge, "{object:?} {shading:?}: a hole at ({i}, {j})");
                        }
                    }
                }
                assert_eq!(
                    colours.len(),
                    1,
                    "{object:?} {shading:?} {crease:?}: {colours:?}"
                );
            }
        }
    }
}

#[test]
fn the_cylinders_top_cap_is_never_hidden_by_what_lies_behind_it() {
    // The cap is flat, so flat shading is exact there; the bottom cap or the far side drawn over
    // it would change its colour.
    for az in (0..8).map(|k| 10.0 + 45.0 * k as f32) {
        let s = scene(CYLINDER, ShadingMode::Flat, None, view(40.0, az));
        let cap: Vec<_> = inside_faces(&s)
            .into_iter()
            .filter(|&(_, _, _, n)| n.z > 0.999)
            .collect();
        assert!(cap.len() > 1000, "az {az}: {}", cap.len());
        let (max, _) = compare(&s, &with(&s, ShadingMode::Analytic, None), &cap);
        assert!(max <= 1, "az {az}: the cap is {max} levels off");
    }
}

#[test]
fn a_crease_changes_nothing_on_the_sphere_and_smooth_terrain() {
    use crate::TerrainPreset;
    let terrain = Object::Terrain {
        preset: TerrainPreset::Waves,
        seed: 1,
    };
    for (object, v) in [
        (Object::Sphere, View::default()),
        (terrain, View::default()),
        (terrain, view(35.0, 150.0)),
    ] {
        for shading in [ShadingMode::Gouraud, ShadingMode::Phong] {
            let plain = Scene {
                object,
                view: Some(v),
                shading,
                size: 128,
                ..Scene::default()
            };
            let creased = Scene {
                crease: Some(30.0),
                ..plain.clone()
            };
            assert_eq!(
                render(&plain).unwrap().data(),
                render(&creased).unwrap().data(),
                "{object:?} {shading:?}"
            );
        }
    }
}

#[test]
fn vertex_counts_are_the_lectures() {
    let s = |object, vertices, crease| Scene {
        object,
        vertices,
        crease,
        ..Scene::default()
    };
    // Face normals: one vertex per face at each corner (24); averaged: one per corner (8).
    assert_eq!(crate::vertex_counts(&s(CUBE, 8, None)).unwrap(), (24, 8));
    assert_eq!(
        crate::vertex_counts(&s(CUBE, 8, Some(30.0))).unwrap(),
        (24, 24)
    );
    // A 91° crease keeps the cube's 90° edges smooth.
    assert_eq!(
        crate::vertex_counts(&s(CUBE, 8, Some(91.0))).unwrap(),
        (24, 8)
    );
    let cube = Solid::Cube.mesh(8).unwrap();
    assert_eq!(cube.num_vertices(), 8);
}

#[test]
fn tradeoff_measures_the_cube_with_and_without_the_crease() {
    use crate::tradeoff::{self, convergence_order};
    let ladder = [50, 200, 800, 3200];
    let rows = |crease| {
        let s = Scene {
            size: 128,
            ..scene(
                CUBE,
                ShadingMode::Phong,
                crease,
                crate::scene::view::SOLID_VIEW,
            )
        };
        tradeoff::measure(&s, &[ShadingMode::Phong], &ladder, 1, Default::default()).unwrap()
    };
    let (averaged, split) = (rows(None), rows(Some(30.0)));
    // Averaged: the error lives in a band one triangle wide along the edges, so its RMSE falls
    // only like √h (fitted order about 0.5). Split: exact but for single pixels on the edges.
    let order = convergence_order(&averaged, |r| r.rmse_float).unwrap();
    assert!((0.3..0.8).contains(&order), "averaged order {order}");
    for (a, s) in averaged.iter().zip(&split) {
        assert!(
            a.rmse_float > 5.0,
            "averaged at {}: {}",
            a.requested,
            a.rmse_float
        );
        assert!(s.rmse < 0.5, "split at {}: {}", s.requested, s.rmse);
    }
}

#[test]
fn a_scaled_cube_keeps_exact_face_normals_through_the_normal_matrix() {
    let boxy = Object::Cube {
        scale: Vec3::new(2.0, 1.0, 0.5),
    };
    for shading in [ShadingMode::Flat, ShadingMode::Phong] {
        let s = scene(boxy, shading, Some(30.0), view(35.0, 60.0));
        let pixels = inside_faces(&s);
        assert!(pixels.len() > 3000, "{}", pixels.len());
        let (max, _) = compare(&s, &with(&s, ShadingMode::Analytic, None), &pixels);
        assert!(max <= 1, "{shading:?}: {max} levels off");
    }
}

#[test]
fn solids_render_the_same_bytes_on_any_number_of_threads() {
    for object in [CUBE, CYLINDER] {
        for shading in ShadingMode::ALL {
            let s = scene(object, shading, Some(30.0), crate::scene::view::SOLID_VIEW);
            assert_eq!(
                super::render_on_threads(&s, 1),
                super::render_on_threads(&s, 3),
                "{object:?} {shading:?}"
            );
        }
    }
}

#[test]
fn the_default_view_sees_half_the_closed_cube() {
    // Three faces of six in the default view: half the closed mesh, the back faces culled.
    let scene = Scene {
        size: 128,
        vertices: 200,
        shading: ShadingMode::Flat,
        object: CUBE,
        ..Scene::default()
    };
    let whole = Solid::Cube.mesh(200).unwrap();
    let visible = crate::object::shaded_mesh(&scene, true).unwrap().mesh;
    assert_eq!(2 * visible.num_triangles(), whole.num_triangles());
    // What the frame hands on is that visible mesh.
    let frame = render_frame(&scene).unwrap().mesh.unwrap().mesh;
    assert_eq!(frame.num_triangles(), visible.num_triangles());
}
