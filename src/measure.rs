//! How far a render is from the analytic reference, in 8-bit levels.

use tiny_skia::Pixmap;

use crate::scene::Camera;

/// The fraction of the silhouette radius inside which errors are measured: the disc's interior,
/// away from the outline where a mesh's polygon and the true circle differ by construction.
pub const INTERIOR_RADIUS: f32 = 0.9;

/// Error statistics over a set of pixels, in 8-bit levels of the colour channels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorStats {
    /// Root mean square of the per-channel differences.
    pub rmse: f64,
    /// The largest per-channel difference.
    pub max: u8,
    /// How many pixels were compared.
    pub pixels: usize,
}

/// Compares the RGB channels of `image` with `reference` over the pixels `keep` selects.
pub fn error_stats(
    image: &Pixmap,
    reference: &Pixmap,
    keep: impl Fn(u32, u32) -> bool,
) -> ErrorStats {
    assert_eq!(
        (image.width(), image.height()),
        (reference.width(), reference.height()),
        "invariant broken: compared images differ in size"
    );
    let width = image.width();
    let (mut sum, mut max, mut pixels) = (0f64, 0u8, 0usize);
    for (index, (a, b)) in image.pixels().iter().zip(reference.pixels()).enumerate() {
        let (i, j) = (index as u32 % width, index as u32 / width);
        if !keep(i, j) {
            continue;
        }
        pixels += 1;
        for (x, y) in [
            (a.red(), b.red()),
            (a.green(), b.green()),
            (a.blue(), b.blue()),
        ] {
            let d = x.abs_diff(y);
            max = max.max(d);
            sum += (d as f64).powi(2);
        }
    }
    ErrorStats {
        rmse: if pixels == 0 {
            0.0
        } else {
            (sum / (3 * pixels) as f64).sqrt()
        },
        max,
        pixels,
    }
}

/// Whether pixel (i, j)'s centre lies within [`INTERIOR_RADIUS`] of the sphere's centre.
pub fn in_interior(camera: Camera, i: u32, j: u32) -> bool {
    camera.pixel_centre(i, j).length() <= INTERIOR_RADIUS
}

/// The least-squares slope of ln y against ln x: p in y ∝ xᵖ (a convergence order, a cost's
/// growth with the image size or the vertex count). Points with x or y not positive and finite
/// are skipped; `None` with fewer than two distinct x.
pub fn log_log_slope(points: impl IntoIterator<Item = (f64, f64)>) -> Option<f64> {
    let usable = |v: f64| v > 0.0 && v.is_finite();
    let logs: Vec<(f64, f64)> = points
        .into_iter()
        .filter(|&(x, y)| usable(x) && usable(y))
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    if logs.len() < 2 {
        return None;
    }
    let n = logs.len() as f64;
    let (mx, my) = logs
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let sxy: f64 = logs.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = logs.iter().map(|(x, _)| (x - mx).powi(2)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_log_log_slope_is_the_exponent_and_skips_what_has_no_logarithm() {
        let square = (1..=6).map(|k| (k as f64, 3.0 * (k as f64).powi(2)));
        assert!((log_log_slope(square).unwrap() - 2.0).abs() < 1e-12);
        let with_gaps = [
            (1.0, 1.0),
            (2.0, 0.0),
            (4.0, f64::NAN),
            (4.0, 0.25),
            (-1.0, 5.0),
        ];
        assert!((log_log_slope(with_gaps).unwrap() + 1.0).abs() < 1e-12);
        assert_eq!(log_log_slope([(2.0, 3.0)]), None);
        assert_eq!(log_log_slope([(2.0, 3.0), (2.0, 5.0)]), None);
    }

    #[test]
    fn identical_images_have_no_error_and_a_shift_is_measured() {
        let mut a = Pixmap::new(4, 4).unwrap();
        a.fill(tiny_skia::Color::from_rgba8(100, 100, 100, 255));
        let mut b = a.clone();
        assert_eq!(error_stats(&a, &b, |_, _| true).rmse, 0.0);
        b.fill(tiny_skia::Color::from_rgba8(103, 100, 100, 255));
        let stats = error_stats(&a, &b, |_, _| true);
        assert_eq!(stats.max, 3);
        assert!((stats.rmse - (9.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(stats.pixels, 16);
    }
}
