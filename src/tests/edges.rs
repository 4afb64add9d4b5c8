//! Every parameter at its edge: tiny and huge images, the coarsest and degenerate meshes,
//! grazing and hidden lights, zero and saturated colours.

use crate::geometry::sphere;
use crate::normals::{face_normals, vertex_normals};
use crate::scene::max_size;
use crate::triangulate::triangulate;
use crate::{Error, Scene, ShadingMode, render};
use glam::{DVec2, Vec3};

use super::reference::{pixel_xy, worst_difference};

fn rgb(pixmap: &crate::tiny_skia::Pixmap, i: u32, j: u32) -> [u8; 3] {
    let p = pixmap.pixel(i, j).unwrap();
    [p.red(), p.green(), p.blue()]
}

#[test]
fn near_duplicate_points_never_break_the_mesh() {
    // Exact duplicates, points closer than the merge distance, and pairs that straddle a cell
    // of the merge grid (2·10⁻¹⁰ apart but rounding to different cells).
    let base = sphere::hemisphere_samples(60);
    let q = DVec2::new(0.3 + 0.5e-6 - 1e-10, 0.2);
    let extras = [
        vec![base[3], base[3], base[7]],
        vec![
            base[5] + DVec2::new(3e-7, 0.0),
            base[9] + DVec2::new(0.0, -9e-7),
        ],
        vec![q, q + DVec2::new(2e-10, 0.0)],
        vec![q, q + DVec2::new(2e-6, 0.0)],
        vec![DVec2::new(1e-17, 0.0), DVec2::new(-1e-17, 1e-17)],
        // Nearly collinear: a sliver whose f32 area rounds to zero after lifting.
        vec![
            DVec2::new(0.41, 0.13),
            DVec2::new(0.4105, 0.1305 + 1e-9),
            DVec2::new(0.411, 0.131),
        ],
    ];
    for (k, extra) in extras.iter().enumerate() {
        let mut points = base.clone();
        points.extend_from_slice(extra);
        let mesh = triangulate(&points, sphere::lift_from_map).unwrap();
        mesh.sanity_check()
            .unwrap_or_else(|e| panic!("case {k}: {e}"));
        for n in face_normals(&mesh)
            .iter()
            .chain(&vertex_normals(&mesh, &face_normals(&mesh)))
        {
            assert!(
                n.is_finite() && (n.length() - 1.0).abs() < 1e-5,
                "case {k}: {n}"
            );
        }
    }
}

/// The lecture's default scene in one mode, at one size.
fn scene(shading: ShadingMode, size: u32) -> Scene {
    Scene {
        size,
        shading,
        ..Scene::default()
    }
}

#[test]
fn tiny_and_odd_images_render_sensibly() {
    let white = [255u8; 3];
    let centre_reference =
        super::reference::expected_pixel(&scene(ShadingMode::Analytic, 3), 1, 1).unwrap();
    for shading in ShadingMode::ALL {
        // 1×1: the disc (radius 0.45 px) covers about 64 % of the one pixel, which blends the
        // sphere's centre colour with the background (measured: 76 % by tiny-skia's coverage).
        let one = render(&scene(shading, 1)).unwrap();
        let p = rgb(&one, 0, 0);
        assert_eq!(one.pixel(0, 0).unwrap().alpha(), 255);
        if shading != ShadingMode::Flat {
            let coverage = (255.0 - p[0] as f32) / (255.0 - centre_reference[0] as f32);
            assert!((0.5..0.9).contains(&coverage), "{shading:?} 1×1: {p:?}");
        }
        // 2×2: the disc covers part of every pixel.
        let two = render(&scene(shading, 2)).unwrap();
        for (i, j) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            assert_ne!(rgb(&two, i, j), white, "{shading:?} 2×2 ({i}, {j})");
        }
        // Odd sizes put a pixel centre on the sphere's centre, which the smooth modes shade
        // exactly there (the mesh has a vertex on the view axis).
        for size in [3u32, 5, 7, 17, 33] {
            let image = render(&scene(shading, size)).unwrap();
            let c = rgb(&image, size / 2, size / 2);
            if shading != ShadingMode::Flat {
                assert_eq!(c, centre_reference, "{shading:?} {size}×{size}");
            }
            if size >= 7 {
                // The disc reaches no corner pixel from 7 px on ((N/2 − 1)·√2 > 0.45·N).
                assert_eq!(rgb(&image, 0, 0), white, "{shading:?} {size}: corner");
            }
        }
    }
}

#[test]
fn the_largest_size_is_allowed_and_one_more_is_refused_without_allocating() {
    let max = max_size();
    assert!(max >= 1024, "only {max} px would fit");
    // The check itself, at a fixed maximum (the live one moves with the machine's free memory).
    crate::scene::validate_size(max, max).unwrap();
    let message = crate::scene::validate_size(max + 1, max)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("--size")
            && message.contains(&max.to_string())
            && message.contains("memory"),
        "{message}"
    );
    // Above the hard cap of 32768 (a 4 GiB colour buffer) whatever the memory.
    let mut huge = Scene {
        size: 32_769,
        ..Scene::default()
    };
    assert!(matches!(
        huge.validate(),
        Err(Error::InvalidParameter { name: "size", .. })
    ));
    huge.size = u32::MAX;
    assert!(huge.validate().is_err());
}

#[test]
fn zero_strengths_and_a_black_light_give_a_black_disc() {
    let variants: [fn(&mut Scene); 3] = [
        |s| {
            s.material.ambient = 0.0;
            s.material.diffuse = 0.0;
            s.material.specular = 0.0;
        },
        |s| s.light.colour = Vec3::ZERO,
        |s| s.material.colour = Vec3::ZERO,
    ];
    for (k, variant) in variants.iter().enumerate() {
        for shading in ShadingMode::ALL {
            for linear in [false, true] {
                let mut s = Scene {
                    size: 64,
                    shading,
                    linear,
                    ..Scene::default()
                };
                variant(&mut s);
                let image = render(&s).unwrap();
                for j in 0..64 {
                    for i in 0..64 {
                        let r = pixel_xy(64, i, j).length();
                        let p = rgb(&image, i, j);
                        if r < 0.69 {
                            assert_eq!(p, [0, 0, 0], "variant {k} {shading:?} ({i}, {j})");
                        } else if r > 1.1 {
                            assert_eq!(p, [255, 255, 255], "variant {k} {shading:?} ({i}, {j})");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn saturated_and_linear_extremes_match_the_reference() {
    // Sums far above 1, a zero channel, linear light: the analytic render is within one level
    // of the f64 reference everywhere inside, and a zero channel stays exactly zero.
    for linear in [false, true] {
        let mut s = Scene {
            size: 96,
            shading: ShadingMode::Analytic,
            linear,
            ..Scene::default()
        };
        s.material.colour = Vec3::new(1.0, 0.0, 0.31);
        s.light.colour = Vec3::new(3.0, 3.0, 0.5);
        s.material.ambient = 0.5;
        let image = render(&s).unwrap();
        assert!(worst_difference(&s, &image, 0.95) <= 1, "linear {linear}");
        assert!((0..96).all(|j| {
            (0..96).all(|i| pixel_xy(96, i, j).length() > 0.95 || rgb(&image, i, j)[1] == 0)
        }));
    }
}

#[test]
fn reinhard_compresses_only_what_clamping_would_flatten() {
    use crate::ToneMap;
    let mut s = Scene {
        size: 96,
        shading: ShadingMode::Analytic,
        ..Scene::default()
    };
    s.material.colour = Vec3::ONE;
    let clamped = render(&s).unwrap();
    s.tone = ToneMap::Reinhard;
    let mapped = render(&s).unwrap();
    let (mut clipped, mut mapped_full) = (0, 0);
    for j in 0..96 {
        for i in 0..96 {
            if pixel_xy(96, i, j).length() > 0.95 {
                continue;
            }
            clipped += (rgb(&clamped, i, j)[0] == 255) as u32;
            mapped_full += (rgb(&mapped, i, j)[0] == 255) as u32;
            assert!(rgb(&mapped, i, j)[0] <= rgb(&clamped, i, j)[0].max(1));
        }
    }
    // Clamping flattens a whole plateau (sum 1.6 at the highlight); Reinhard keeps it graded.
    assert!(
        clipped > 100 && mapped_full < clipped / 10,
        "clamp {clipped}, reinhard {mapped_full}"
    );
    // With nothing above 1 the two agree exactly.
    s.material.colour = Vec3::splat(0.5);
    let a = render(&Scene {
        tone: ToneMap::Clamp,
        ..s.clone()
    })
    .unwrap();
    let b = render(&s).unwrap();
    assert_eq!(a.data(), b.data());
}

/// Item 9: an image too big to allocate says so, not "invalid value for --size".
#[test]
fn item9_allocation_failure_says_not_enough_memory() {
    let camera = crate::Camera { size: 1 << 30 };
    let err = crate::raster::new_pixmap(camera).unwrap_err().to_string();
    assert_eq!(
        err, "not enough memory for a 1073741824×1073741824 panel image",
        "{err}"
    );
}
