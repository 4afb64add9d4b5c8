//! Adaptive sampling: budget, sanity, where the vertices go, and whether it pays off.

use super::*;
use crate::geometry::terrain::TerrainPreset;
use crate::normals;
use crate::shading::phong::Lighting;
use crate::shading::sun;

/// A quarter pixel at the default 512 px (0.45 · 512 pixels per unit).
const TOLERANCE: f64 = 0.25 / (0.45 * 512.0);

fn lecture_lighting(to_light: Vec3) -> Lighting {
    Lighting {
        to_light,
        light_colour: Vec3::ONE,
        object_colour: Vec3::new(1.0, 0.5, 0.31),
        ambient_strength: 0.1,
        diffuse_strength: 1.0,
        specular_strength: 0.5,
        shininess: 32.0,
    }
}

/// The default scene's light, L = normalize(−1, 1, 1), seen from +z.
fn sphere_colour() -> impl Fn(Vec3, Vec3) -> Vec3 {
    let lighting = lecture_lighting(Vec3::new(-1.0, 1.0, 1.0).normalize());
    move |_, n| lighting.frag_colour(n, Vec3::Z)
}

fn terrain_colour() -> impl Fn(Vec3, Vec3) -> Vec3 {
    let lighting = lecture_lighting(sun::to_sun(315.0, 45.0));
    move |_, n| lighting.frag_colour(n, Vec3::Z)
}

#[derive(Clone, Copy)]
enum Mode {
    Gouraud,
    Phong,
}

/// RMS colour error (per channel, in [0, 1] units) of a mesh with vertex normals `normals`,
/// shaded in `mode`, against the exact
/// surface, over a 160 × 160 grid of points `keep` selects: a rasteriser-free stand-in for
/// measure::error_stats, so the adaptive sampler can be judged before it is wired into render.
fn rmse(
    mesh: &Mesh,
    normals: &[Vec3],
    mode: Mode,
    colour: &impl Fn(Vec3, Vec3) -> Vec3,
    exact_at: impl Fn(DVec2) -> Vec3,
    keep: impl Fn(DVec2) -> bool,
) -> f64 {
    const G: usize = 160;
    let vertex_colours: Vec<Vec3> = mesh
        .positions
        .iter()
        .zip(normals)
        .map(|(p, n)| colour(*p, *n))
        .collect();
    let grid = |k: usize| -1.0 + (k as f64 + 0.5) * 2.0 / G as f64;
    let mut done = vec![false; G * G];
    let (mut sum, mut count) = (0.0, 0usize);
    for tri in &mesh.triangles {
        let [a, b, c] = tri.map(|i| mesh.positions[i as usize].truncate().as_dvec2());
        let area2 = (b - a).perp_dot(c - a);
        let index = |x: f64| (((x + 1.0) * G as f64 / 2.0 - 0.5).max(0.0) as usize).min(G - 1);
        let (lo, hi) = (a.min(b).min(c), a.max(b).max(c));
        for j in index(lo.y)..=index(hi.y) + 1 {
            for i in index(lo.x)..=index(hi.x) + 1 {
                if i >= G || j >= G || done[j * G + i] {
                    continue;
                }
                let p = DVec2::new(grid(i), grid(j));
                let w = [
                    (c - b).perp_dot(p - b),
                    (a - c).perp_dot(p - c),
                    (b - a).perp_dot(p - a),
                ]
                .map(|x| x / area2);
                if w.iter().any(|&x| x < -1e-12) || !keep(p) {
                    continue;
                }
                done[j * G + i] = true;
                let [wa, wb, wc] = w.map(|x| x as f32);
                let [ia, ib, ic] = tri.map(|i| i as usize);
                let got = match mode {
                    Mode::Gouraud => {
                        wa * vertex_colours[ia] + wb * vertex_colours[ib] + wc * vertex_colours[ic]
                    }
                    Mode::Phong => {
                        let n =
                            (wa * normals[ia] + wb * normals[ib] + wc * normals[ic]).normalize();
                        colour(Vec3::ZERO, n)
                    }
                };
                let e = (got.clamp(Vec3::ZERO, Vec3::ONE)
                    - exact_at(p).clamp(Vec3::ZERO, Vec3::ONE))
                .as_dvec3();
                sum += e.length_squared();
                count += 3;
            }
        }
    }
    (sum / count.max(1) as f64).sqrt()
}

#[test]
fn budget_is_respected_and_meshes_are_sane() {
    for budget in [20u32, 100, 400, 1600] {
        let points = adaptive_samples(
            &SphereMap,
            budget,
            TOLERANCE,
            Interpolation::Colour,
            sphere_colour(),
        );
        assert!(
            points.len() <= budget as usize && points.len() as f64 >= 0.95 * budget as f64,
            "{budget}: {}",
            points.len()
        );
        let mesh = triangulate::triangulate(&points, sphere::lift_from_map).unwrap();
        mesh.sanity_check()
            .unwrap_or_else(|e| panic!("sphere {budget}: {e}"));
        for edge in &mesh.silhouette {
            let p = mesh.positions[edge.vertices[0] as usize];
            assert!(
                p.z == 0.0 && (p.truncate().length() - 1.0).abs() < 1e-6,
                "{budget}: {p}"
            );
        }
    }
    for preset in TerrainPreset::ALL {
        let terrain = Terrain::new(preset, 3);
        let mesh = adaptive_mesh(
            &terrain,
            400,
            TOLERANCE,
            Interpolation::Colour,
            terrain_colour(),
        )
        .unwrap();
        mesh.sanity_check()
            .unwrap_or_else(|e| panic!("{preset}: {e}"));
        // The budget binds the adaptive mesh; the uniform one kept instead (waves: not predicted
        // a fifth closer) has the grid's own count, "about" the budget (406 here).
        let uniform = terrain::grid_samples(400).len();
        assert!(
            mesh.num_vertices() == uniform
                || (mesh.num_vertices() <= 400 && mesh.num_vertices() >= 380),
            "{preset}: {}",
            mesh.num_vertices()
        );
        for edge in &mesh.silhouette {
            let p = mesh.positions[edge.vertices[0] as usize].truncate();
            assert_eq!(p.abs().max_element(), 1.0, "{preset}: outline vertex {p}");
        }
    }
}

#[test]
fn the_same_scene_gives_the_same_points() {
    let a = adaptive_samples(
        &SphereMap,
        300,
        TOLERANCE,
        Interpolation::Colour,
        sphere_colour(),
    );
    assert_eq!(
        a,
        adaptive_samples(
            &SphereMap,
            300,
            TOLERANCE,
            Interpolation::Colour,
            sphere_colour()
        )
    );
}

#[test]
fn vertices_crowd_the_highlight_not_the_dark() {
    let highlight = (Vec3::new(-1.0, 1.0, 1.0).normalize() + Vec3::Z).normalize();
    // A cap as far from the silhouette as the highlight, in the unlit (ambient-only) part.
    let dark = Vec3::new(0.6, -0.6, 0.5).normalize();
    assert!(dark.dot(Vec3::new(-1.0, 1.0, 1.0)) < 0.0);
    let near = |mesh: &Mesh, centre: Vec3| {
        mesh.positions
            .iter()
            .filter(|p| p.angle_between(centre) < 20f32.to_radians())
            .count()
    };
    let adaptive = adaptive_mesh(
        &SphereMap,
        400,
        TOLERANCE,
        Interpolation::Colour,
        sphere_colour(),
    )
    .unwrap();
    let uniform = crate::geometry::sphere_mesh(400).unwrap();
    let (hot, cold, before) = (
        near(&adaptive, highlight),
        near(&adaptive, dark),
        near(&uniform, highlight),
    );
    assert!(hot >= 2 * cold, "highlight {hot} vs dark {cold}");
    assert!(
        2 * hot >= 3 * before,
        "adaptive {hot} vs uniform {before} near the highlight"
    );
}

#[test]
fn a_constant_colour_refines_only_the_curved_outline() {
    let flat = |_: Vec3, _: Vec3| Vec3::splat(0.5);
    // Terrain: nothing to refine (straight outline, no shading error): the coarse start only.
    let terrain = Terrain::new(TerrainPreset::Waves, 0);
    let points = adaptive_samples(&terrain, 400, TOLERANCE, Interpolation::Colour, flat);
    assert!(points.len() < 150, "{}", points.len());
    // Sphere: the outline is still split until every chord is within the tolerance of the
    // circle, and no further (no shading error pulls vertices anywhere).
    let points = adaptive_samples(&SphereMap, 400, TOLERANCE, Interpolation::Colour, flat);
    let mesh = triangulate::triangulate(&points, sphere::lift_from_map).unwrap();
    for edge in &mesh.silhouette {
        let [a, b] = edge.vertices.map(|v| mesh.positions[v as usize].truncate());
        let sagitta = 1.0 - (0.5 * (a + b)).length() as f64;
        assert!(
            sagitta <= TOLERANCE + 1e-6,
            "chord {a} {b} strays {sagitta}"
        );
    }
    assert!(points.len() < 400, "{}", points.len());
}

fn averaged(mesh: &Mesh) -> Vec<Vec3> {
    normals::vertex_normals(mesh, &normals::face_normals(mesh))
}

/// With the exact normal at each vertex, adaptive Gouraud beats uniform at equal vertex count.
/// (Phong mode and the lecture's averaged normals are printed, not asserted: see
/// docs/objects-and-lights.md for what they showed.)
#[test]
fn adaptive_gouraud_is_closer_to_analytic_than_uniform() {
    let colour = sphere_colour();
    let exact = |p: DVec2| colour(Vec3::ZERO, sphere::normal(sphere::point(p.as_vec2())));
    let interior = |p: DVec2| p.length() <= 0.9;
    let uniform = crate::geometry::sphere_mesh(400).unwrap();
    let budget = uniform.num_vertices() as u32;
    let adaptive = adaptive_mesh(
        &SphereMap,
        budget,
        TOLERANCE,
        Interpolation::Colour,
        &colour,
    )
    .unwrap();
    assert!(adaptive.num_vertices() <= uniform.num_vertices());
    let exact_normals = |m: &Mesh| m.positions.iter().map(|p| sphere::normal(*p)).collect();
    compare(
        "sphere",
        [&uniform, &adaptive],
        exact_normals,
        &colour,
        exact,
        interior,
    );

    let colour = terrain_colour();
    let terrain = Terrain::new(TerrainPreset::Hills, 1);
    let exact = |p: DVec2| colour(Vec3::ZERO, terrain.normal(p));
    let inside = |p: DVec2| p.abs().max_element() <= 0.98;
    let uniform =
        triangulate::triangulate(&terrain::grid_samples(400), |p| terrain.point(p)).unwrap();
    let budget = uniform.num_vertices() as u32;
    let adaptive =
        adaptive_mesh(&terrain, budget, TOLERANCE, Interpolation::Colour, &colour).unwrap();
    let exact_normals = |m: &Mesh| {
        let at = |p: &Vec3| terrain.normal(p.truncate().as_dvec2());
        m.positions.iter().map(at).collect()
    };
    compare(
        "terrain",
        [&uniform, &adaptive],
        exact_normals,
        &colour,
        exact,
        inside,
    );
}

fn compare(
    name: &str,
    [uniform, adaptive]: [&Mesh; 2],
    exact_normals: impl Fn(&Mesh) -> Vec<Vec3>,
    colour: &impl Fn(Vec3, Vec3) -> Vec3,
    exact: impl Fn(DVec2) -> Vec3 + Copy,
    keep: impl Fn(DVec2) -> bool + Copy,
) {
    for (mode, label) in [(Mode::Gouraud, "gouraud"), (Mode::Phong, "phong")] {
        let error = |m: &Mesh, n: &[Vec3]| rmse(m, n, mode, colour, exact, keep);
        let u = error(uniform, &exact_normals(uniform));
        let a = error(adaptive, &exact_normals(adaptive));
        let (ua, aa) = (
            error(uniform, &averaged(uniform)),
            error(adaptive, &averaged(adaptive)),
        );
        eprintln!(
            "{name} {label}: exact vertex normals uniform {u:.5} adaptive {a:.5}; \
             averaged uniform {ua:.5} adaptive {aa:.5}"
        );
        if let Mode::Gouraud = mode {
            assert!(a < 0.8 * u, "{name}: adaptive {a} vs uniform {u}");
        }
    }
}

#[test]
fn the_unlit_side_gives_its_vertices_back() {
    // Light from +x: the half x < 0 of the visible hemisphere is ambient only, drawn exactly by any
    // mesh, so the sampler moves its interior vertices to the lit half. (With this light the final
    // check in `adaptive_mesh` then keeps the ring mesh: the averaged normals next to the thinned
    // half are predicted 6× worse; see docs/objects-and-lights.md.)
    let lighting = lecture_lighting(Vec3::X);
    let colour = move |_: Vec3, n: Vec3| lighting.frag_colour(n, Vec3::Z);
    let uniform = crate::geometry::sphere_mesh(400).unwrap();
    let points = adaptive_samples(&SphereMap, 400, TOLERANCE, Interpolation::Colour, colour);
    let adaptive = triangulate::triangulate(&points, sphere::lift_from_map).unwrap();
    let count = |m: &Mesh, keep: fn(&Vec3) -> bool| m.positions.iter().filter(|p| keep(p)).count();
    let unlit = |p: &Vec3| p.x < -0.2 && p.z > 0.1;
    let lit = |p: &Vec3| p.x > 0.0 && p.z > 0.1;
    let (unlit_before, unlit_after) = (count(&uniform, unlit), count(&adaptive, unlit));
    assert!(
        3 * unlit_after < unlit_before,
        "unlit interior: {unlit_after} adaptive vs {unlit_before} uniform"
    );
    assert!(count(&adaptive, lit) > count(&uniform, lit) + unlit_before / 2);
    adaptive.sanity_check().unwrap();
}

#[test]
fn the_ring_mesh_is_kept_where_it_is_predicted_closer() {
    let colour = sphere_colour();
    let uniform = crate::geometry::sphere_mesh(400).unwrap();
    let predicted = |m: &Mesh, i| predicted_error(&SphereMap, m, i, &colour);
    // Phong on the sphere: no adaptive placement beats the ring mesh with averaged normals.
    let phong = adaptive_mesh(&SphereMap, 400, TOLERANCE, Interpolation::Normal, &colour).unwrap();
    assert_eq!(phong.positions, uniform.positions);
    // Gouraud: the adaptive mesh is kept, and predicted clearly closer.
    let gouraud =
        adaptive_mesh(&SphereMap, 400, TOLERANCE, Interpolation::Colour, &colour).unwrap();
    assert_ne!(gouraud.positions, uniform.positions);
    let (a, u) = (
        predicted(&gouraud, Interpolation::Colour),
        predicted(&uniform, Interpolation::Colour),
    );
    assert!(a < 0.8 * u, "predicted {a} adaptive vs {u} uniform");
}
