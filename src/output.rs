//! PNG encoding (8-bit RGB or RGBA with the resolution in a pHYs chunk) and atomic file writes.

use std::io::Write;
use std::path::Path;

use tiny_skia::Pixmap;

use crate::Error;

/// How hard the PNG encoder compresses: a trade of encoding time against file size only (the
/// pixels are identical).
///
/// Deflate is zlib-rs (the png crate's `zlib-rs` feature), whose low levels use zlib's quick
/// match finder with hardware hashing; an image with no transparent pixel is written as RGB,
/// a quarter less data to filter and compress. On a 1024 px Phong render, against the former
/// balanced setting (miniz_oxide level 3, adaptive filter, RGBA: 207 KB) in the same sitting:
/// balanced 2.5–2.9× faster for 203 KB, best 123 KB instead of 160 KB (docs/speed-accuracy.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PngCompression {
    /// fdeflate, the png crate's `Fast`: quick to write, larger files, for drafts.
    Fast,
    /// zlib level 3 with the Paeth filter on every row: about a third of the time of level 3 with
    /// the adaptive filter, for files within 5 % of its size.
    #[default]
    Balanced,
    /// zlib level 9 with the adaptive per-row filter: smallest files, slowest.
    Best,
}

/// Encodes a pixmap as an 8-bit PNG, RGB when every pixel is opaque and RGBA otherwise, with
/// `dpi` recorded in its pHYs chunk (as pixels per metre). The same pixmap always encodes to the
/// same bytes.
pub fn encode_png(
    pixmap: &Pixmap,
    dpi: f32,
    compression: PngCompression,
) -> Result<Vec<u8>, Error> {
    let (deflate, filter) = match compression {
        PngCompression::Fast => (
            png::DeflateCompression::FdeflateUltraFast,
            png::Filter::Adaptive,
        ),
        PngCompression::Balanced => (png::DeflateCompression::Level(3), png::Filter::Paeth),
        PngCompression::Best => (png::DeflateCompression::Level(9), png::Filter::Adaptive),
    };
    encode_png_with(pixmap, dpi, deflate, filter)
}

/// [`encode_png`] with the `png` crate's own settings: for measuring what each level costs
/// (`examples/stage_table.rs`).
pub fn encode_png_with(
    pixmap: &Pixmap,
    dpi: f32,
    deflate: png::DeflateCompression,
    filter: png::Filter,
) -> Result<Vec<u8>, Error> {
    let (width, height) = (pixmap.width(), pixmap.height());
    // Opaque pixels are stored unpremultiplied already (alpha 255 divides by one).
    let opaque = pixmap.pixels().iter().all(|p| p.alpha() == 255);
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(if opaque {
        png::ColorType::Rgb
    } else {
        png::ColorType::Rgba
    });
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_deflate_compression(deflate);
    encoder.set_filter(filter);
    let per_metre = (dpi as f64 / 0.0254).round() as u32;
    encoder.set_pixel_dims(Some(png::PixelDimensions {
        xppu: per_metre,
        yppu: per_metre,
        unit: png::Unit::Meter,
    }));
    let encode_error = |e: png::EncodingError| Error::Encode(e.to_string());
    let mut writer = encoder.write_header().map_err(encode_error)?;
    {
        // Stream row by row, un-premultiplying as we go, so no second full-size copy is made.
        let mut stream = writer.stream_writer().map_err(encode_error)?;
        let channels = if opaque { 3 } else { 4 };
        let mut row = vec![0u8; channels * width as usize];
        for source in pixmap.pixels().chunks_exact(width as usize) {
            if opaque {
                for (out, pixel) in row.chunks_exact_mut(3).zip(source) {
                    out.copy_from_slice(&[pixel.red(), pixel.green(), pixel.blue()]);
                }
            } else {
                for (out, pixel) in row.chunks_exact_mut(4).zip(source) {
                    let c = pixel.demultiply();
                    out.copy_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
                }
            }
            stream
                .write_all(&row)
                .map_err(|e| Error::Encode(e.to_string()))?;
        }
        stream.finish().map_err(encode_error)?;
    }
    writer.finish().map_err(encode_error)?;
    Ok(bytes)
}

/// Checks, before any rendering, that `path` can be written: its directory exists.
pub fn check_writable(path: &Path) -> Result<(), Error> {
    let dir = parent_dir(path);
    if dir.is_dir() {
        Ok(())
    } else {
        Err(Error::Io {
            path: path.to_path_buf(),
            source: std::io::Error::new(
                std::io::ErrorKind::NotFound,
                format!("the output directory '{}' does not exist", dir.display()),
            ),
        })
    }
}

/// Writes `bytes` to `path` atomically: into a temporary file beside it, flushed to disk, then
/// renamed over the target. A failed or interrupted run leaves either the old file or none, never
/// a truncated one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let io_error = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    check_writable(path)?;
    let mut file = tempfile::Builder::new()
        .prefix(".phong-figures-")
        .suffix(".tmp")
        .tempfile_in(parent_dir(path))
        .map_err(io_error)?;
    file.write_all(bytes).map_err(io_error)?;
    // Temporary files are private (0600); a figure gets the permissions of the file it replaces,
    // or the usual 0644 when it is new.
    if let Some(permissions) = target_permissions(path) {
        file.as_file()
            .set_permissions(permissions)
            .map_err(io_error)?;
    }
    file.as_file().sync_all().map_err(io_error)?;
    file.persist(path).map_err(|e| io_error(e.error))?;
    Ok(())
}

fn target_permissions(path: &Path) -> Option<std::fs::Permissions> {
    if let Ok(existing) = std::fs::metadata(path) {
        return Some(existing.permissions());
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        Some(std::fs::Permissions::from_mode(0o644))
    }
    #[cfg(not(unix))]
    None
}

fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_records_the_dpi_and_round_trips() {
        let mut pixmap = Pixmap::new(3, 2).unwrap();
        pixmap.fill(tiny_skia::Color::from_rgba8(10, 20, 30, 128));
        let bytes = encode_png(&pixmap, 300.0, PngCompression::Balanced).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
        let reader = decoder.read_info().unwrap();
        let dims = reader.info().pixel_dims.unwrap();
        assert_eq!(dims.xppu, 11811); // 300 / 0.0254
        assert_eq!(reader.info().color_type, png::ColorType::Rgba);
        let image = image::load_from_memory(&bytes).unwrap().to_rgba8();
        let p = image.get_pixel(2, 1).0;
        assert_eq!(p[3], 128);
        assert!((p[0] as i32 - 10).abs() <= 1 && (p[2] as i32 - 30).abs() <= 1);
    }

    #[test]
    fn an_opaque_pixmap_is_written_as_rgb_with_the_same_pixels_at_every_setting() {
        let mut pixmap = Pixmap::new(37, 5).unwrap();
        for (k, pixel) in pixmap.pixels_mut().iter_mut().enumerate() {
            let v = (k * 37 % 251) as u8;
            *pixel = tiny_skia::PremultipliedColorU8::from_rgba(v, 255 - v, v / 2, 255).unwrap();
        }
        for compression in [
            PngCompression::Fast,
            PngCompression::Balanced,
            PngCompression::Best,
        ] {
            let bytes = encode_png(&pixmap, 96.0, compression).unwrap();
            let reader = png::Decoder::new(std::io::Cursor::new(&bytes))
                .read_info()
                .unwrap();
            assert_eq!(
                reader.info().color_type,
                png::ColorType::Rgb,
                "{compression:?}"
            );
            let image = image::load_from_memory(&bytes).unwrap().to_rgba8();
            for (k, p) in image.pixels().enumerate() {
                let v = (k * 37 % 251) as u8;
                assert_eq!(p.0, [v, 255 - v, v / 2, 255], "{compression:?}, pixel {k}");
            }
        }
        // One transparent pixel: RGBA again.
        pixmap.pixels_mut()[3] = tiny_skia::PremultipliedColorU8::TRANSPARENT;
        let bytes = encode_png(&pixmap, 96.0, PngCompression::Balanced).unwrap();
        let reader = png::Decoder::new(std::io::Cursor::new(&bytes))
            .read_info()
            .unwrap();
        assert_eq!(reader.info().color_type, png::ColorType::Rgba);
    }

    #[test]
    fn atomic_write_replaces_whole_files_and_leaves_no_temporaries() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("figure.png");
        write_atomic(&target, b"first").unwrap();
        write_atomic(&target, b"second").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"second");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&target).unwrap().permissions().mode();
            assert_eq!(mode & 0o777, 0o644, "a new figure is readable by others");
        }
        let missing = dir.path().join("no/such/dir/figure.png");
        assert!(write_atomic(&missing, b"x").is_err());
    }
}
