//! The trade-off measurements: convergence orders, monotone errors, thread-count independence.

use phong_figures::tradeoff::{self, MODES, Measurement, convergence_order};
use phong_figures::{Scene, ShadingMode, render};

fn ladder() -> Vec<Measurement> {
    // Small: 256 px, 4 mesh sizes, one warm render each (the times are not checked here).
    let scene = Scene {
        size: 256,
        ..Scene::default()
    };
    tradeoff::measure(&scene, &MODES, &[25, 100, 400, 1600], 1, Default::default()).unwrap()
}

fn of(rows: &[Measurement], mode: ShadingMode) -> Vec<Measurement> {
    rows.iter().filter(|r| r.mode == mode).copied().collect()
}

#[test]
fn convergence_orders_are_one_for_flat_and_two_for_phong() {
    // Fitted to the RMSE before rounding over 25–1600 vertices at 256 px. Measured here: flat
    // 0.99, phong about 1.9 (falling towards 1.5 at finer meshes, as the averaged vertex normals'
    // own error shrinks only about linearly in h). Tolerance: ±0.15 for flat, ±0.35 for phong.
    let rows = ladder();
    let flat = convergence_order(&of(&rows, ShadingMode::Flat), |r| r.rmse_float).unwrap();
    let phong = convergence_order(&of(&rows, ShadingMode::Phong), |r| r.rmse_float).unwrap();
    assert!((flat - 1.0).abs() < 0.15, "flat p = {flat}");
    assert!((phong - 2.0).abs() < 0.35, "phong p = {phong}");
}

#[test]
fn every_error_falls_along_the_ladder() {
    let rows = ladder();
    for mode in MODES {
        let mine = of(&rows, mode);
        for pair in mine.windows(2) {
            let (coarse, fine) = (pair[0], pair[1]);
            assert!(fine.edge_length < coarse.edge_length);
            assert!(
                fine.rmse < coarse.rmse,
                "{mode:?} rmse {coarse:?} → {fine:?}"
            );
            assert!(fine.rmse_float < coarse.rmse_float, "{mode:?} float");
            assert!(
                fine.rmse_highlight < coarse.rmse_highlight,
                "{mode:?} highlight"
            );
            assert!(fine.max_error <= coarse.max_error, "{mode:?} max");
        }
        // The highlight is where coarse shading fails first.
        assert!(mine[0].rmse_highlight > mine[0].rmse, "{mode:?}");
    }
}

#[test]
fn a_scene_without_specular_has_no_highlight_region() {
    let mut scene = Scene {
        size: 64,
        ..Scene::default()
    };
    scene.material.specular = 0.0;
    let rows =
        tradeoff::measure(&scene, &[ShadingMode::Phong], &[100], 1, Default::default()).unwrap();
    assert!(rows[0].rmse_highlight.is_nan() && rows[0].rmse.is_finite());
    let csv = tradeoff::to_csv(&rows);
    assert!(csv.starts_with(tradeoff::CSV_HEADER));
    assert_eq!(csv.lines().nth(1).unwrap().split(',').nth(11), Some(""));
}

#[test]
fn renders_are_byte_identical_on_any_number_of_threads() {
    for shading in ShadingMode::ALL {
        let scene = Scene {
            size: 200,
            vertices: 300,
            shading,
            ..Scene::default()
        };
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| render(&scene).unwrap()).data().to_vec()
        };
        let one = on(1);
        for threads in [2, 3, 7] {
            assert!(
                on(threads) == one,
                "{shading:?} differs on {threads} threads"
            );
        }
    }
}

#[test]
fn the_command_writes_its_csv_and_chart_and_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, plot) = (dir.path().join("t.csv"), dir.path().join("t.png"));
    let run = |extra: &[&str]| {
        let mut cmd = crate::support::phong_figures();
        cmd.args([
            "tradeoff",
            "--size",
            "64",
            "--vertices",
            "25,100",
            "--repeats",
            "1",
        ]);
        cmd.args(extra).assert()
    };
    let out = run(&[
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ])
    .success();
    let stdout = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    assert!(stdout.contains("convergence order") && stdout.contains("phong"));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 1 + 3 * 2);
    assert_eq!(text.lines().next(), Some(tradeoff::CSV_HEADER));
    assert!(std::fs::read(&plot).unwrap().starts_with(b"\x89PNG"));
    for (bad, flag) in [
        (vec!["--threads", "0"], "threads"),
        (vec!["--vertices", "4,100"], "vertices"),
        (vec!["--repeats", "0"], "repeats"),
    ] {
        // Each bad flag given once (a repeated --repeats would be clap's usage error instead).
        let fresh = dir.path().join("fresh.csv");
        let mut cmd = crate::support::phong_figures();
        cmd.args(["tradeoff", "--size", "64"]).args(&bad);
        cmd.args(["--csv", fresh.to_str().unwrap()]);
        let out = cmd.assert().code(2);
        let stderr = String::from_utf8(out.get_output().stderr.clone()).unwrap();
        assert!(
            stderr.contains(flag) && stderr.lines().count() == 1,
            "{stderr}"
        );
        assert!(!fresh.exists());
    }
}

#[test]
fn a_saved_csv_reads_back_to_the_same_rows_and_replots_without_measuring() {
    let rows = tradeoff::from_csv(include_str!("../../output/tradeoff.csv")).unwrap();
    assert_eq!(rows.len(), 18);
    // Written again, the rows are the file (the CSV keeps every field at its printed precision).
    assert_eq!(
        tradeoff::to_csv(&rows),
        include_str!("../../output/tradeoff.csv")
    );
    let dir = tempfile::tempdir().unwrap();
    let (csv, plot) = (dir.path().join("t.csv"), dir.path().join("t.png"));
    std::fs::write(&csv, tradeoff::to_csv(&rows[..6])).unwrap();
    let replot = |csv: &std::path::Path| {
        let mut cmd = crate::support::phong_figures();
        cmd.args(["tradeoff", "--from-csv", csv.to_str().unwrap()]);
        cmd.args(["--plot", plot.to_str().unwrap()]).assert()
    };
    let out = replot(&csv).success();
    let stdout = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    assert_eq!(stdout.lines().count(), 1 + 6 + 1, "{stdout}");
    assert!(std::fs::read(&plot).unwrap().starts_with(b"\x89PNG"));
    std::fs::remove_file(&plot).unwrap();
    // A damaged row: one line naming the flag, the file and the line; no chart written.
    let text = tradeoff::to_csv(&rows[..3]).replace(",38,", ",many,");
    std::fs::write(&csv, text).unwrap();
    let out = replot(&csv).code(2);
    let stderr = String::from_utf8(out.get_output().stderr.clone()).unwrap();
    assert!(
        stderr.contains("--from-csv") && stderr.contains("line 2") && stderr.contains("many"),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1);
    assert!(!plot.exists());
}

#[test]
fn a_terrains_measurement_is_against_the_terrains_own_analytic_render() {
    // The before-rounding error and the highlight mask come from the object's exact surface (they
    // used to come from the sphere's for every object: 55–62 levels "before rounding" against
    // 4–17 after). Rounding moves the error by well under a level.
    use phong_figures::Object;
    use phong_figures::TerrainPreset;
    let scene = Scene {
        size: 128,
        object: Object::Terrain {
            preset: TerrainPreset::Hills,
            seed: 1,
        },
        ..Scene::default()
    };
    let rows = tradeoff::measure(&scene, &MODES, &[100, 400], 1, Default::default()).unwrap();
    for r in &rows {
        assert!(
            (r.rmse_float - r.rmse).abs() < 0.5,
            "{} {}: {} before rounding, {} after",
            r.mode.name(),
            r.vertices,
            r.rmse_float,
            r.rmse
        );
    }
}

#[test]
fn the_top_down_ellipsoids_error_before_rounding_converges() {
    // The float error is taken where both the mesh and the analytic render draw: the interior
    // disc r ≤ 0.9 reaches beyond the ellipse (semi-axes 1 and 0.5), where it used to compare
    // pixels no triangle covers (their NaN turned black by the tone map) with the exact surface
    // extrapolated past its rim: a floor of about 52 levels and a fitted order of 0.01 for
    // every mode. Measured here: flat 0.98, Gouraud 1.21, Phong 1.15. Likewise the 8-bit error
    // is taken only where the ellipse is seen two pixels around (not the disc's background and
    // outline): it used to rise from 2.68 to 3.25 levels (Gouraud, 400 → 1600 vertices); measured
    // here it falls, Gouraud 2.90 → 0.98 → 0.36, Phong 2.10 → 0.56 → 0.25.
    use glam::Vec3;
    use phong_figures::Object;
    let scene = Scene {
        size: 128,
        object: Object::Ellipsoid {
            scale: Vec3::new(2.0, 1.0, 0.5),
            normals: Default::default(),
        },
        ..Scene::default()
    };
    let rows = tradeoff::measure(&scene, &MODES, &[100, 400, 1600], 1, Default::default()).unwrap();
    for mode in MODES {
        let mine = of(&rows, mode);
        let order = convergence_order(&mine, |r| r.rmse_float).unwrap();
        assert!(order > 0.8, "{mode:?} p = {order}");
        assert!(mine[2].rmse_float < 2.0, "{mode:?}: {:?}", mine[2]);
        assert!(
            mine.windows(2).all(|w| w[1].rmse < w[0].rmse),
            "{mode:?}: the 8-bit error must fall with the mesh: {:?}",
            mine.iter().map(|r| r.rmse).collect::<Vec<_>>()
        );
        if mode != ShadingMode::Flat {
            assert!(mine[2].rmse < 0.5, "{mode:?}: {:?}", mine[2]);
        }
    }
}
