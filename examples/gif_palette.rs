//! What the GIF's 256 colours cost: for NeuQuant speeds 1, 3, 10 and 30, the time to encode a
//! 36-frame 512 px orbit of the sphere (frames rendered first, in parallel, timed apart) and the
//! error of the decoded frames against the lossless frames (RMSE and maximum, 8-bit levels).
//! Run with `cargo run --release --example gif_palette`; prints a table, writes nothing.

use std::time::Instant;

use phong_figures::figure::{self, Layout, PanelSize, SweepParam, animation, sweep};
use phong_figures::{Error, Scene, output};

fn main() -> Result<(), Error> {
    let layout = Layout {
        size: PanelSize::Pixels(512),
        ..Layout::default()
    };
    let azimuths = sweep::parse_values("0..350:36").expect("a valid range");
    let plan = figure::sweep(
        &Scene::default(),
        SweepParam::Azimuth,
        &azimuths,
        layout,
        Default::default(),
    );
    let start = Instant::now();
    let frames = animation::render(&animation::frames(&plan, layout))?;
    let frames: Vec<_> = frames.into_iter().map(|f| f.frame).collect();
    println!(
        "{} frames of {}×{} px rendered in {:.0} ms",
        frames.len(),
        frames[0].width(),
        frames[0].height(),
        start.elapsed().as_secs_f64() * 1e3
    );
    let start = Instant::now();
    let apng = output::encode_apng(&frames, 300.0, 8, output::PngCompression::default())?;
    println!(
        "APNG: {:.0} ms, {} KB, lossless",
        start.elapsed().as_secs_f64() * 1e3,
        apng.len() / 1024
    );
    for speed in [1, 3, 10, 30] {
        let start = Instant::now();
        let bytes = output::encode_gif_with(&frames, 8, speed)?;
        let ms = start.elapsed().as_secs_f64() * 1e3;
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options
            .read_info(std::io::Cursor::new(&bytes))
            .expect("our GIF decodes");
        let (mut sum, mut count, mut max) = (0.0f64, 0usize, 0u8);
        for frame in &frames {
            let got = decoder
                .read_next_frame()
                .expect("decodes")
                .expect("a frame");
            let want = output::straight_rgba(frame);
            for (a, b) in got.buffer.chunks_exact(4).zip(want.chunks_exact(4)) {
                for c in 0..3 {
                    let d = a[c].abs_diff(b[c]);
                    sum += f64::from(d).powi(2);
                    max = max.max(d);
                    count += 1;
                }
            }
        }
        println!(
            "GIF speed {speed:2}: {ms:6.0} ms, {:5} KB, RMSE {:.2}, max {max} levels",
            bytes.len() / 1024,
            (sum / count as f64).sqrt()
        );
    }
    Ok(())
}
