//! Every mode measured against the analytic reference over the disc's interior.

use phong_figures::measure::{ErrorStats, error_stats, in_interior};
use phong_figures::{Scene, ShadingMode, render};

fn error(shading: ShadingMode, vertices: u32) -> ErrorStats {
    let scene = Scene {
        shading,
        vertices,
        ..Scene::default()
    };
    let reference = render(&Scene {
        shading: ShadingMode::Analytic,
        ..scene.clone()
    })
    .unwrap();
    let image = render(&scene).unwrap();
    let camera = scene.camera();
    error_stats(&image, &reference, |i, j| in_interior(camera, i, j))
}

#[test]
fn smooth_modes_converge_as_the_mesh_is_refined() {
    for mode in [ShadingMode::Gouraud, ShadingMode::Phong] {
        let errors: Vec<f64> = [25, 100, 400, 1600].map(|v| error(mode, v).rmse).to_vec();
        for pair in errors.windows(2) {
            assert!(
                pair[1] < pair[0],
                "{mode:?}: error did not fall: {errors:?}"
            );
        }
    }
}

#[test]
fn flat_is_worse_than_phong_on_the_same_mesh() {
    for vertices in [25, 400, 1600] {
        let (flat, phong) = (
            error(ShadingMode::Flat, vertices),
            error(ShadingMode::Phong, vertices),
        );
        assert!(
            flat.rmse > 3.0 * phong.rmse,
            "--vertices {vertices}: flat {flat:?} phong {phong:?}"
        );
    }
}

#[test]
fn phong_at_the_default_mesh_is_close_to_the_reference() {
    // Measured 0.36 levels RMSE, max 2 levels, at 512 px and 400 vertices.
    let stats = error(ShadingMode::Phong, 400);
    assert!(stats.rmse < 0.5, "{stats:?}");
    assert!(stats.max <= 3, "{stats:?}");
    assert!(stats.pixels > 130_000);
}

#[test]
fn flat_error_halves_when_the_edge_length_halves() {
    // First-order convergence: 4× the vertices halves the edge length h and so the error.
    let (coarse, fine) = (
        error(ShadingMode::Flat, 400).rmse,
        error(ShadingMode::Flat, 1600).rmse,
    );
    let ratio = coarse / fine;
    assert!((1.6..2.5).contains(&ratio), "ratio {ratio}");
}
