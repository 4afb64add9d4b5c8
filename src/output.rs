//! Output formats (chosen by the file's extension), PNG encoding (8-bit RGB or RGBA with the
//! resolution in a pHYs chunk) and atomic file writes.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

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
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum PngCompression {
    /// fdeflate, the png crate's `Fast`: quick to write, larger files, for drafts.
    #[cfg_attr(feature = "cli", value(help = "Quick to write, larger file"))]
    Fast,
    /// zlib level 3 with the Paeth filter on every row: about a third of the time of level 3 with
    /// the adaptive filter, for files within 5 % of its size. Filtered and deflated in strips of
    /// 64 rows on every thread (the bytes are the same on any number of threads).
    #[default]
    #[cfg_attr(feature = "cli", value(help = "The default"))]
    Balanced,
    /// zlib level 9 with the adaptive per-row filter: smallest files, slowest.
    #[cfg_attr(feature = "cli", value(help = "Smallest file, slowest"))]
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
    match crate_setting(compression) {
        Some((deflate, filter)) => encode_png_with(pixmap, dpi, deflate, filter),
        None => {
            let opaque = is_opaque(pixmap);
            let zlib = zlib_in_strips(pixmap, opaque, BALANCED_LEVEL)?;
            let mut bytes = Vec::new();
            let encoder = png_encoder(&mut bytes, pixmap, opaque, dpi);
            let mut writer = encoder.write_header().map_err(png_error)?;
            write_data_chunks(&mut writer, png::chunk::IDAT, None, &zlib)?;
            writer.finish().map_err(png_error)?;
            Ok(bytes)
        }
    }
}

/// The png crate's deflate and filter for `fast` and `best`; `None` for `balanced`, which is
/// [`zlib_in_strips`] at [`BALANCED_LEVEL`].
fn crate_setting(compression: PngCompression) -> Option<(png::DeflateCompression, png::Filter)> {
    match compression {
        PngCompression::Fast => Some((
            png::DeflateCompression::FdeflateUltraFast,
            png::Filter::Adaptive,
        )),
        PngCompression::Balanced => None,
        PngCompression::Best => Some((png::DeflateCompression::Level(9), png::Filter::Adaptive)),
    }
}

/// `balanced`'s zlib level.
const BALANCED_LEVEL: u32 = 3;

fn png_error(e: png::EncodingError) -> Error {
    Error::Encode(e.to_string())
}

/// Whether every pixel is opaque, on every core (AND of the alphas, which vectorises).
fn is_opaque(pixmap: &Pixmap) -> bool {
    use rayon::prelude::*;
    pixmap
        .pixels()
        .par_chunks(1 << 16)
        .all(|chunk| chunk.iter().fold(255, |all, p| all & p.alpha()) == 255)
}

/// Writes a zlib stream as chunks of type `kind` of at most 2³¹ − 1 bytes (the PNG limit; one
/// chunk for any figure we draw). An APNG's `fdAT` chunks (`sequence` given) begin with their
/// sequence number, counted on from `sequence`.
fn write_data_chunks<W: std::io::Write>(
    writer: &mut png::Writer<W>,
    kind: png::chunk::ChunkType,
    mut sequence: Option<&mut u32>,
    zlib: &[u8],
) -> Result<(), Error> {
    for part in zlib.chunks(i32::MAX as usize - 4) {
        match sequence.as_deref_mut() {
            Some(number) => {
                let mut data = Vec::with_capacity(4 + part.len());
                data.extend_from_slice(&number.to_be_bytes());
                data.extend_from_slice(part);
                *number += 1;
                writer.write_chunk(kind, &data).map_err(png_error)?;
            }
            None => writer.write_chunk(kind, part).map_err(png_error)?,
        }
    }
    Ok(())
}

/// Rows per independently compressed strip of [`zlib_in_strips`]: fixed, so the bytes do
/// not depend on how many threads compress them.
const STRIP_ROWS: usize = 64;

/// One row of `pixmap` as a PNG stores it: RGB as is when `opaque` (opaque pixels are
/// unpremultiplied already: alpha 255 divides by one), else RGBA unpremultiplied.
#[inline(always)]
fn unpack_row(pixmap: &Pixmap, y: usize, opaque: bool, out: &mut [u8]) {
    let width = pixmap.width() as usize;
    let source = &pixmap.pixels()[y * width..(y + 1) * width];
    if opaque {
        for (out, pixel) in out.chunks_exact_mut(3).zip(source) {
            out.copy_from_slice(&[pixel.red(), pixel.green(), pixel.blue()]);
        }
    } else {
        for (out, pixel) in out.chunks_exact_mut(4).zip(source) {
            let c = pixel.demultiply();
            out.copy_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
        }
    }
}

/// A PNG encoder for `pixmap`: 8-bit RGB when `opaque`, else RGBA, `dpi` in its pHYs chunk.
fn png_encoder<'w>(
    bytes: &'w mut Vec<u8>,
    pixmap: &Pixmap,
    opaque: bool,
    dpi: f32,
) -> png::Encoder<'w, &'w mut Vec<u8>> {
    let mut encoder = png::Encoder::new(bytes, pixmap.width(), pixmap.height());
    encoder.set_color(if opaque {
        png::ColorType::Rgb
    } else {
        png::ColorType::Rgba
    });
    encoder.set_depth(png::BitDepth::Eight);
    let per_metre = (dpi as f64 / 0.0254).round() as u32;
    encoder.set_pixel_dims(Some(png::PixelDimensions {
        xppu: per_metre,
        yppu: per_metre,
        unit: png::Unit::Meter,
    }));
    encoder
}

/// The balanced encoding's image data: the zlib stream of `pixmap`'s rows (RGB when `opaque`,
/// else RGBA) with the Paeth filter on every row, deflated by zlib-rs at `level`, the image cut
/// into strips of [`STRIP_ROWS`] rows that are filtered and deflated in parallel.
///
/// A PNG's image data is one zlib stream, but a deflate stream may be any sequence of blocks, so
/// each strip is compressed on its own (a fresh window) and ended with a sync flush (an empty
/// stored block that byte-aligns it), the last one with the final block; the strips' bytes then
/// concatenate into one valid stream, framed by the zlib header and the Adler-32 of all the
/// filtered rows, combined from the strips' own. Each strip loses the window of the one before,
/// a few hundred bytes an image.
fn zlib_in_strips(pixmap: &Pixmap, opaque: bool, level: u32) -> Result<Vec<u8>, Error> {
    use rayon::prelude::*;

    let (width, height) = (pixmap.width() as usize, pixmap.height() as usize);
    let channels = if opaque { 3 } else { 4 };
    let row_bytes = channels * width;
    let strips = height.div_ceil(STRIP_ROWS);
    /// A strip deflated, the Adler-32 of its filtered bytes and their count.
    struct Strip {
        deflated: Vec<u8>,
        adler: u32,
        length: usize,
    }
    let compressed: Vec<Result<Strip, Error>> = (0..strips)
        .into_par_iter()
        .with_max_len(1)
        .map(|strip| -> Result<Strip, Error> {
            let rows = strip * STRIP_ROWS..((strip + 1) * STRIP_ROWS).min(height);
            let mut filtered = Vec::new();
            filtered
                .try_reserve_exact(rows.len() * (row_bytes + 1))
                .map_err(|_| Error::out_of_memory("PNG strip", width as u32, STRIP_ROWS as u32))?;
            let (mut previous, mut current) = (vec![0u8; row_bytes], vec![0u8; row_bytes]);
            if rows.start > 0 {
                unpack_row(pixmap, rows.start - 1, opaque, &mut previous);
            }
            // Compiled for the machine's widest instruction set (pulp's dispatch, chosen by
            // `lanes::arch`), where the unpacking and the filter vectorise; the bytes are the
            // same on any CPU.
            crate::shading::lanes::integer_arch().dispatch(
                #[inline(always)]
                || {
                    for y in rows {
                        unpack_row(pixmap, y, opaque, &mut current);
                        filtered.push(4); // Paeth
                        paeth_filter(&current, &previous, channels, &mut filtered);
                        std::mem::swap(&mut previous, &mut current);
                    }
                },
            );
            let adler = adler32(&filtered);
            let last = strip + 1 == strips;
            Ok(Strip {
                deflated: deflate_strip(&filtered, level, last)?,
                adler,
                length: filtered.len(),
            })
        })
        .collect();
    // zlib's header for deflate with a 32 KiB window at a fast level (RFC 1950: CMF·256 + FLG is
    // a multiple of 31).
    let mut zlib = vec![0x78, 0x5e];
    let mut adler = 1u32;
    for strip in compressed {
        let strip = strip?;
        zlib.extend_from_slice(&strip.deflated);
        adler = adler32_combine(adler, strip.adler, strip.length);
    }
    zlib.extend_from_slice(&adler.to_be_bytes());
    Ok(zlib)
}

/// PNG filter type 4 (Paeth) of one row against the row above, appended to `out`: each byte
/// minus whichever of its left (a), upper (b) and upper-left (c) neighbours is nearest to
/// a + b − c (ties to a, then b). Written over zipped slices without branches, so the compiler
/// vectorises it.
#[inline(always)]
fn paeth_filter(row: &[u8], above: &[u8], channels: usize, out: &mut Vec<u8>) {
    // Written by `for` loops into the row's place, not by `extend`, whose loop the compiler kept
    // out of line: compiled for the baseline instruction set (SSE2), not the dispatch's AVX2 or AVX-512.
    let start = out.len();
    out.resize(start + row.len(), 0);
    let (first, rest) = out[start..].split_at_mut(channels);
    // The first pixel has no left neighbours: a = c = 0, so the predictor is b.
    for ((out, &x), &b) in first.iter_mut().zip(row).zip(above) {
        *out = x.wrapping_sub(b);
    }
    let n = row.len() - channels;
    let left = row[channels..].iter().zip(&row[..n]);
    let up = above[channels..].iter().zip(&above[..n]);
    for ((out, (&x, &a)), (&b, &c)) in rest.iter_mut().zip(left).zip(up) {
        let (a16, b16, c16) = (a as i16, b as i16, c as i16);
        let pa = (b16 - c16).abs(); // |p − a| with p = a + b − c
        let pb = (a16 - c16).abs(); // |p − b|
        let pc = (a16 + b16 - 2 * c16).abs(); // |p − c|
        let predictor = if pa <= pb && pa <= pc {
            a
        } else if pb <= pc {
            b
        } else {
            c
        };
        *out = x.wrapping_sub(predictor);
    }
}

/// One strip as raw deflate blocks: ended by a sync flush (byte-aligned, not final) or, for the
/// last strip, the final block.
///
/// Each thread keeps its compressor from strip to strip and resets it: a reset stream writes the
/// same bytes as a new one, without allocating and clearing zlib's window and tables again (a new
/// compressor per strip was 7 M of the 128 M instructions of a 1024 px encode).
fn deflate_strip(data: &[u8], level: u32, last: bool) -> Result<Vec<u8>, Error> {
    use flate2::{Compress, Compression};
    thread_local! {
        static COMPRESSOR: std::cell::RefCell<Option<(u32, Compress)>> = const { std::cell::RefCell::new(None) };
    }
    COMPRESSOR.with_borrow_mut(|kept| {
        let compress = match kept {
            Some((kept_level, compress)) if *kept_level == level => {
                compress.reset();
                compress
            }
            _ => {
                &mut kept
                    .insert((level, Compress::new(Compression::new(level), false)))
                    .1
            }
        };
        deflate_with(compress, data, last)
    })
}

fn deflate_with(
    compress: &mut flate2::Compress,
    data: &[u8],
    last: bool,
) -> Result<Vec<u8>, Error> {
    use flate2::{FlushCompress, Status};
    let flush = if last {
        FlushCompress::Finish
    } else {
        FlushCompress::Sync
    };
    let mut out = Vec::with_capacity(data.len() / 4 + 64);
    loop {
        if out.len() == out.capacity() {
            out.reserve(out.capacity().max(4096));
        }
        let read = compress.total_in() as usize;
        let status = compress
            .compress_vec(&data[read..], &mut out, flush)
            .map_err(|e| Error::Encode(e.to_string()))?;
        let all_read = compress.total_in() as usize == data.len();
        // Finished: the final block written, or the sync flush done with output space to spare.
        if (last && status == Status::StreamEnd)
            || (!last && all_read && out.len() < out.capacity())
        {
            return Ok(out);
        }
    }
}

/// Adler-32 (RFC 1950) of `data` (simd-adler32: exact integer sums, the same on every CPU).
fn adler32(data: &[u8]) -> u32 {
    let mut adler = simd_adler32::Adler32::new();
    adler.write(data);
    adler.finish()
}

/// The Adler-32 of two byte strings one after the other, from each one's Adler-32 and the second
/// one's length (zlib's `adler32_combine`).
fn adler32_combine(first: u32, second: u32, second_length: usize) -> u32 {
    const BASE: u64 = 65521;
    let rem = second_length as u64 % BASE;
    let (a1, b1) = ((first & 0xffff) as u64, (first >> 16) as u64);
    let (a2, b2) = ((second & 0xffff) as u64, (second >> 16) as u64);
    let a = (a1 + a2 + BASE - 1) % BASE;
    let b = (b1 + b2 + rem * a1 + BASE - rem) % BASE;
    ((b as u32) << 16) | a as u32
}

/// [`encode_png`] with the `png` crate's own settings: for measuring what each level costs
/// (`examples/stage_table.rs`).
pub fn encode_png_with(
    pixmap: &Pixmap,
    dpi: f32,
    deflate: png::DeflateCompression,
    filter: png::Filter,
) -> Result<Vec<u8>, Error> {
    encode_png_as(pixmap, is_opaque(pixmap), dpi, deflate, filter)
}

/// [`encode_png_with`] as RGB when `opaque` (every pixel must be), else RGBA.
fn encode_png_as(
    pixmap: &Pixmap,
    opaque: bool,
    dpi: f32,
    deflate: png::DeflateCompression,
    filter: png::Filter,
) -> Result<Vec<u8>, Error> {
    let mut bytes = Vec::new();
    let mut encoder = png_encoder(&mut bytes, pixmap, opaque, dpi);
    encoder.set_deflate_compression(deflate);
    encoder.set_filter(filter);
    let encode_error = |e: png::EncodingError| Error::Encode(e.to_string());
    let mut writer = encoder.write_header().map_err(encode_error)?;
    {
        // Stream row by row, un-premultiplying as we go, so no second full-size copy is made.
        let mut stream = writer.stream_writer().map_err(encode_error)?;
        let channels = if opaque { 3 } else { 4 };
        let mut row = vec![0u8; channels * pixmap.width() as usize];
        for y in 0..pixmap.height() as usize {
            unpack_row(pixmap, y, opaque, &mut row);
            stream
                .write_all(&row)
                .map_err(|e| Error::Encode(e.to_string()))?;
        }
        stream.finish().map_err(encode_error)?;
    }
    writer.finish().map_err(encode_error)?;
    Ok(bytes)
}

/// A file format a figure can be written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// 8-bit RGBA PNG, the resolution in its pHYs chunk.
    Png,
    /// SVG: vector shapes, per-pixel panels as embedded PNG rasters.
    Svg,
    /// PDF of the figure's physical size: the SVG's shapes as PDF paths.
    Pdf,
    /// Animated GIF (a sweep, one frame per value).
    Gif,
    /// Animated PNG (a sweep, one frame per value, lossless).
    Apng,
}

impl Format {
    /// Every format, in the order error messages list them.
    pub const ALL: [Format; 5] = [
        Format::Png,
        Format::Svg,
        Format::Pdf,
        Format::Gif,
        Format::Apng,
    ];

    /// The extension and `--format` name: `png`, `svg`, `pdf`, `gif`, `apng`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Png => "png",
            Format::Svg => "svg",
            Format::Pdf => "pdf",
            Format::Gif => "gif",
            Format::Apng => "apng",
        }
    }

    /// The format called `name` (any case), if any.
    pub fn from_name(name: &str) -> Option<Format> {
        Format::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(name))
    }

    /// Whether the format holds a sequence of frames.
    pub fn is_animation(self) -> bool {
        matches!(self, Format::Gif | Format::Apng)
    }

    /// The names of `formats` as a list for messages: `.png, .svg or .pdf`.
    pub fn list(formats: &[Format]) -> String {
        let names: Vec<String> = formats.iter().map(|f| format!(".{}", f.name())).collect();
        match names.split_last() {
            Some((last, [])) => last.clone(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        }
    }

    /// The format to write `path` in: `given` (`--format`) if any, else the one its extension
    /// names. Refused, naming `--output` (or `flag`), unless the result is one of `allowed`:
    /// bytes of one format are never written under another format's name.
    pub fn for_path(
        flag: &'static str,
        path: &Path,
        given: Option<Format>,
        allowed: &[Format],
    ) -> Result<Format, Error> {
        // `-` (standard output) has no extension: PNG unless --format says otherwise.
        let by_extension = if path == Path::new("-") {
            Some(Format::Png)
        } else {
            path.extension()
                .and_then(|e| e.to_str())
                .and_then(Format::from_name)
        };
        let list = Format::list(allowed);
        match given.or(by_extension) {
            Some(format) if allowed.contains(&format) => Ok(format),
            Some(format) if format.is_animation() => Err(Error::invalid(
                flag,
                path.display(),
                format!(
                    "a still figure cannot be written as .{} (animations are made by sweep); use {list}",
                    format.name()
                ),
            )),
            Some(format) => Err(Error::invalid(
                flag,
                path.display(),
                format!(
                    "this figure cannot be written as .{}; use {list}",
                    format.name()
                ),
            )),
            None => Err(Error::invalid(
                flag,
                path.display(),
                format!("the extension names the format: {list} (or give --format)"),
            )),
        }
    }
}

/// The still formats every figure writes.
pub const STILL: [Format; 3] = [Format::Png, Format::Svg, Format::Pdf];

/// The straight-alpha RGBA bytes of a pixmap (tiny-skia stores premultiplied).
pub fn straight_rgba(pixmap: &Pixmap) -> Vec<u8> {
    let mut rgba = Vec::with_capacity(pixmap.data().len());
    for p in pixmap.pixels() {
        let c = p.demultiply();
        rgba.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    rgba
}

/// Checks that an animation has frames, all of one size; returns that size.
fn frame_size(frames: &[Pixmap], fps: u16) -> Result<(u32, u32), Error> {
    let first = frames
        .first()
        .ok_or_else(|| Error::Encode("an animation needs at least one frame".into()))?;
    let size = (first.width(), first.height());
    if frames.iter().any(|f| (f.width(), f.height()) != size) {
        return Err(Error::Encode("animation frames differ in size".into()));
    }
    if fps == 0 {
        return Err(Error::invalid("fps", 0, "must be at least 1"));
    }
    Ok(size)
}

/// The GIF encoder's NeuQuant sampling factor (1 best … 30 fastest), the `gif` crate's own
/// default: NeuQuant learns from every `GIF_SPEED`-th pixel of its sample.
pub const GIF_SPEED: i32 = 10;

/// At most this many pixels (taken evenly from every frame) train the animation's one palette.
pub const GIF_SAMPLE: usize = 1 << 20;

/// A pixel as a palette key: `0x00RRGGBB` when it has any alpha (GIF has no partial
/// transparency: straight colour, opaque), [`TRANSPARENT`] when it has none.
fn gif_key(p: tiny_skia::PremultipliedColorU8) -> u32 {
    if p.alpha() == 0 {
        return TRANSPARENT;
    }
    let c = p.demultiply();
    u32::from(c.red()) << 16 | u32::from(c.green()) << 8 | u32::from(c.blue())
}

/// The key of a fully transparent pixel (no RGB colour has it).
const TRANSPARENT: u32 = u32::MAX;

/// Encodes frames as a looping animated GIF at `fps` frames per second.
///
/// The animation gets one 256-colour palette from its frames' own colours (the frames show one
/// object in one material, so they share their colours): every distinct colour of every frame is
/// listed; if there are at most 256 (255 with transparency) the palette is exactly those and the
/// GIF is lossless, else NeuQuant learns the palette from an even sample of at most
/// [`GIF_SAMPLE`] pixels of all frames, and each distinct colour is mapped once to its nearest
/// palette entry (shading has far fewer distinct colours than pixels). Frames are mapped and
/// LZW-compressed in parallel and written in order; every step is a pure function of the
/// pixels, so the bytes do not depend on the thread count. GIF counts delays in hundredths of a
/// second: 8 fps is 13 cs a frame. Fully transparent pixels stay transparent.
pub fn encode_gif(frames: &[Pixmap], fps: u16) -> Result<Vec<u8>, Error> {
    encode_gif_with(frames, fps, GIF_SPEED)
}

/// [`encode_gif`] at another NeuQuant `speed`, for measuring the trade.
pub fn encode_gif_with(frames: &[Pixmap], fps: u16, speed: i32) -> Result<Vec<u8>, Error> {
    use rayon::prelude::*;
    let (width, height) = frame_size(frames, fps)?;
    let (w, h) = match (u16::try_from(width), u16::try_from(height)) {
        (Ok(w), Ok(h)) => (w, h),
        _ => {
            return Err(Error::Encode(format!(
                "GIF: a {width}×{height} frame is larger than GIF's 65535 px"
            )));
        }
    };
    let delay = ((100.0 / f64::from(fps)).round() as u16).max(1);
    let keys: Vec<Vec<u32>> = frames
        .par_iter()
        .map(|f| f.pixels().iter().map(|&p| gif_key(p)).collect())
        .collect();
    // Every distinct colour, sorted: a run of one colour (background, a flat face) is listed once.
    let mut distinct: Vec<u32> = keys
        .par_iter()
        .map(|k| {
            let mut set = rustc_hash::FxHashSet::default();
            let mut last = None;
            for &key in k {
                if last != Some(key) {
                    set.insert(key);
                    last = Some(key);
                }
            }
            set.into_iter().collect::<Vec<u32>>()
        })
        .flatten()
        .collect();
    distinct.par_sort_unstable();
    distinct.dedup();
    let transparent = distinct.last() == Some(&TRANSPARENT);
    if transparent {
        distinct.pop();
    }
    let rgb = |key: u32| [(key >> 16) as u8, (key >> 8) as u8, key as u8];
    let colours = 256 - usize::from(transparent);
    let (mut palette, index): (Vec<u8>, Vec<u8>) = if distinct.len() <= colours {
        (
            distinct.iter().flat_map(|&k| rgb(k)).collect(),
            (0..distinct.len()).map(|i| i as u8).collect(),
        )
    } else {
        let total: usize = keys.iter().map(Vec::len).sum();
        let stride = total.div_ceil(GIF_SAMPLE).max(1);
        let sample: Vec<u8> = keys
            .iter()
            .flat_map(|k| k.iter().step_by(stride))
            .filter(|&&k| k != TRANSPARENT)
            .flat_map(|&k| {
                let [r, g, b] = rgb(k);
                [r, g, b, 255]
            })
            .collect();
        let nq = color_quant::NeuQuant::new(speed.clamp(1, 30), colours, &sample);
        let index = distinct
            .par_iter()
            .map(|&k| {
                let [r, g, b] = rgb(k);
                nq.index_of(&[r, g, b, 255]) as u8
            })
            .collect();
        (nq.color_map_rgb(), index)
    };
    let transparent_index = transparent.then(|| {
        palette.extend_from_slice(&[0, 0, 0]);
        (palette.len() / 3 - 1) as u8
    });
    let index_of = |key: u32| match distinct.binary_search(&key) {
        Ok(i) => index[i],
        Err(_) => transparent_index.unwrap_or(0),
    };
    let encoded: Vec<gif::Frame<'static>> = keys
        .par_iter()
        .map(|k| {
            let mut last = (TRANSPARENT, index_of(TRANSPARENT));
            let pixels: Vec<u8> = k
                .iter()
                .map(|&key| {
                    if key != last.0 {
                        last = (key, index_of(key));
                    }
                    last.1
                })
                .collect();
            let mut frame = gif::Frame::from_indexed_pixels(w, h, pixels, transparent_index);
            frame.delay = delay;
            frame.make_lzw_pre_encoded();
            frame
        })
        .collect();
    let error = |e: gif::EncodingError| Error::Encode(format!("GIF: {e}"));
    let mut bytes = Vec::new();
    {
        let mut encoder = gif::Encoder::new(&mut bytes, w, h, &palette).map_err(error)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(error)?;
        for frame in &encoded {
            encoder.write_lzw_pre_encoded_frame(frame).map_err(error)?;
        }
    }
    Ok(bytes)
}

/// Encodes frames as a looping animated PNG at `fps` frames per second, `dpi` in its pHYs chunk,
/// RGB when every frame is opaque, else RGBA. Each frame's image data is the zlib stream
/// [`encode_png`] writes for it at `compression`, made for all frames in parallel (the png
/// crate's animated writer compresses one frame after another); the frames are then framed by
/// hand as the APNG specification says (`acTL`, then per frame an `fcTL` and its data: `IDAT`
/// for the first, sequence-numbered `fdAT` after), since the crate takes no compressed frame.
/// Frames are lossless: each decodes to the pixels `encode_png` would write for it; the bytes do
/// not depend on the number of threads.
pub fn encode_apng(
    frames: &[Pixmap],
    dpi: f32,
    fps: u16,
    compression: PngCompression,
) -> Result<Vec<u8>, Error> {
    use rayon::prelude::*;

    let (width, height) = frame_size(frames, fps)?;
    let opaque = frames.par_iter().all(is_opaque);
    let setting = crate_setting(compression);
    let data: Vec<Vec<u8>> = frames
        .par_iter()
        .map(|frame| match setting {
            None => zlib_in_strips(frame, opaque, BALANCED_LEVEL),
            Some((deflate, filter)) => {
                encode_png_as(frame, opaque, dpi, deflate, filter).map(|png| idat_data(&png))
            }
        })
        .collect::<Result<_, _>>()?;
    let frames_count = u32::try_from(frames.len())
        .map_err(|_| Error::Encode(format!("APNG: {} frames", frames.len())))?;
    let mut bytes = Vec::new();
    let encoder = png_encoder(&mut bytes, &frames[0], opaque, dpi);
    let mut writer = encoder.write_header().map_err(png_error)?;
    // acTL: the number of frames, and 0 plays: loop forever.
    let mut control = frames_count.to_be_bytes().to_vec();
    control.extend_from_slice(&0u32.to_be_bytes());
    writer
        .write_chunk(png::chunk::acTL, &control)
        .map_err(png_error)?;
    let mut sequence = 0u32;
    for (k, zlib) in data.iter().enumerate() {
        // fcTL: sequence number, the whole canvas at (0, 0), the delay 1/fps s, no disposal,
        // the frame replacing the canvas (APNG_DISPOSE_OP_NONE, APNG_BLEND_OP_SOURCE).
        let mut fctl = Vec::with_capacity(26);
        for word in [sequence, width, height, 0, 0] {
            fctl.extend_from_slice(&word.to_be_bytes());
        }
        fctl.extend_from_slice(&1u16.to_be_bytes());
        fctl.extend_from_slice(&fps.to_be_bytes());
        fctl.extend_from_slice(&[0, 0]);
        sequence += 1;
        writer
            .write_chunk(png::chunk::fcTL, &fctl)
            .map_err(png_error)?;
        if k == 0 {
            write_data_chunks(&mut writer, png::chunk::IDAT, None, zlib)?;
        } else {
            write_data_chunks(&mut writer, png::chunk::fdAT, Some(&mut sequence), zlib)?;
        }
    }
    writer.finish().map_err(png_error)?;
    Ok(bytes)
}

/// The image data of a PNG the png crate wrote: its IDAT chunks' contents, in order.
fn idat_data(png: &[u8]) -> Vec<u8> {
    let mut data = Vec::new();
    let mut at = 8; // after the signature: chunks of length, type, contents and CRC
    while let Some(header) = png.get(at..at + 8) {
        let length = u32::from_be_bytes([header[0], header[1], header[2], header[3]]) as usize;
        let contents = &png[at + 8..at + 8 + length];
        if &header[4..] == b"IDAT" {
            data.extend_from_slice(contents);
        }
        at += 12 + length;
    }
    data
}

/// Checks, before any rendering, that `path` can be written: `-` (standard output), or a path
/// that does not end in `/`, whose directory exists, and that is (after following symbolic
/// links) a regular file or nothing yet. A directory, device, FIFO or socket is refused, never
/// replaced; the check opens nothing, so a FIFO cannot block it.
pub fn check_writable(path: &Path) -> Result<(), Error> {
    if is_stdout(path) {
        return Ok(());
    }
    let refuse = |reason: String| Error::Io {
        path: path.to_path_buf(),
        source: std::io::Error::new(std::io::ErrorKind::InvalidInput, reason),
    };
    if path.as_os_str().as_encoded_bytes().last() == Some(&b'/') {
        return Err(refuse("names a directory; give a file name".into()));
    }
    let target = resolve_symlinks(path)?;
    // The kernel's view first: it also follows /proc's links (`/dev/stdout` to a pipe), which
    // read_link cannot name.
    let kernel = std::fs::metadata(path);
    let existing = if kernel.is_ok() {
        kernel
    } else {
        std::fs::metadata(&target)
    };
    match existing {
        Ok(m) if m.is_file() => {}
        Ok(m) if m.is_dir() => return Err(refuse("is a directory; give a file name".into())),
        Ok(_) => {
            return Err(refuse(
                "is not a regular file (a device, FIFO or socket); figures are written to regular files, or to standard output with -o -".into(),
            ));
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(source) => {
            return Err(Error::Io {
                path: path.to_path_buf(),
                source,
            });
        }
    }
    let dir = parent_dir(&target);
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

/// Whether `path` is `-`, the usual name for standard output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// The file a path finally names, following symbolic links (also dangling ones, so a new figure
/// is created where the link points, as `cp` does).
fn resolve_symlinks(path: &Path) -> Result<PathBuf, Error> {
    let mut current = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let next = std::fs::read_link(&current).map_err(|source| Error::Io {
                    path: path.to_path_buf(),
                    source,
                })?;
                current = if next.is_absolute() {
                    next
                } else {
                    parent_dir(&current).join(next)
                };
            }
            _ => return Ok(current),
        }
    }
    Err(Error::Io {
        path: path.to_path_buf(),
        source: std::io::Error::other("too many levels of symbolic links"),
    })
}

/// Writes `bytes` to `path` atomically: into a temporary file beside it, flushed to disk, then
/// renamed over the target. A failed or interrupted run leaves either the old file or none, never
/// a truncated one. `-` writes to standard output; a symbolic link is written through.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let mut outputs = Outputs::default();
    outputs.add(path, bytes)?;
    outputs.commit()
}

/// Every file of one command, written together: each [`add`](Outputs::add) checks its target
/// and writes a synced temporary file beside it; [`commit`](Outputs::commit) renames them all
/// over their targets at the end. A failure before the commit (a bad target, a full disk)
/// leaves every target as it was: dropping `Outputs` deletes its temporaries.
#[derive(Default)]
pub struct Outputs {
    staged: Vec<Staged>,
}

enum Staged {
    File {
        path: PathBuf,
        target: PathBuf,
        temp: Option<tempfile::NamedTempFile>,
    },
    Stdout(Vec<u8>),
}

/// Temporaries that exist now, so an interrupted run can delete them
/// ([`remove_temporaries`]).
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Set once the temporaries were removed on a signal: no new ones are made after that.
static ABANDONED: AtomicBool = AtomicBool::new(false);

fn temporaries() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    TEMPORARIES.lock().unwrap_or_else(|e| e.into_inner())
}

/// Deletes every temporary file of a write in progress, and refuses new ones: for the binary's
/// SIGINT/SIGTERM handler, which then exits. Targets keep their old content.
pub fn remove_temporaries() {
    let mut list = temporaries();
    ABANDONED.store(true, Ordering::SeqCst);
    for path in list.drain(..) {
        let _ = std::fs::remove_file(path);
    }
}

impl Outputs {
    /// Checks `path` ([`check_writable`]) and writes `bytes` into a temporary file beside its
    /// target, flushed to disk; nothing visible changes until [`commit`](Outputs::commit).
    pub fn add(&mut self, path: &Path, bytes: &[u8]) -> Result<(), Error> {
        check_writable(path)?;
        if is_stdout(path) {
            self.staged.push(Staged::Stdout(bytes.to_vec()));
            return Ok(());
        }
        let io_error = |source| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        let target = resolve_symlinks(path)?;
        let file = {
            let mut list = temporaries();
            if ABANDONED.load(Ordering::SeqCst) {
                return Err(io_error(std::io::Error::from(
                    std::io::ErrorKind::Interrupted,
                )));
            }
            let file = tempfile::Builder::new()
                .prefix(".phong-figures-")
                .suffix(".tmp")
                .tempfile_in(parent_dir(&target))
                .map_err(io_error)?;
            list.push(file.path().to_path_buf());
            file
        };
        self.staged.push(Staged::File {
            path: path.to_path_buf(),
            target: target.clone(),
            temp: Some(file),
        });
        let Some(Staged::File {
            temp: Some(file), ..
        }) = self.staged.last_mut()
        else {
            unreachable!("just pushed")
        };
        file.write_all(bytes).map_err(io_error)?;
        // Temporary files are private (0600); a figure gets the permissions of the file it
        // replaces, or the usual 0644 when it is new.
        if let Some(permissions) = target_permissions(&target) {
            file.as_file()
                .set_permissions(permissions)
                .map_err(io_error)?;
        }
        file.as_file().sync_all().map_err(io_error)?;
        Ok(())
    }

    /// Renames every temporary over its target (and writes standard output), in the order
    /// added.
    pub fn commit(mut self) -> Result<(), Error> {
        // A test hook: hold the temporaries for a while, so a test can signal the process
        // while they exist (tests/integration/safety.rs).
        if let Some(ms) = std::env::var("PHONG_FIGURES_TEST_HOLD_MS")
            .ok()
            .and_then(|v| v.parse::<u64>().ok())
        {
            std::thread::sleep(std::time::Duration::from_millis(ms));
        }
        for staged in &mut self.staged {
            match staged {
                Staged::Stdout(bytes) => {
                    let mut out = std::io::stdout().lock();
                    out.write_all(bytes)
                        .and_then(|()| out.flush())
                        .map_err(|source| Error::Io {
                            path: PathBuf::from("-"),
                            source,
                        })?;
                }
                Staged::File { path, target, temp } => {
                    let mut list = temporaries();
                    let file = temp.take().expect("each temporary is committed once");
                    let name = file.path().to_path_buf();
                    let result = file.persist(&*target);
                    list.retain(|p| *p != name);
                    result.map_err(|e| Error::Io {
                        path: path.clone(),
                        source: e.error,
                    })?;
                }
            }
        }
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        // An uncommitted temporary is deleted (NamedTempFile's drop) under the lock, so a
        // signal handler never sees it half gone.
        if let Staged::File { temp, .. } = self
            && let Some(file) = temp.take()
        {
            let mut list = temporaries();
            let name = file.path().to_path_buf();
            drop(file);
            list.retain(|p| *p != name);
        }
    }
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
    fn adler32_of_strips_combines_to_the_whole() {
        let data: Vec<u8> = (0..40_000u32).map(|i| (i * 7919 % 251) as u8).collect();
        // Known value: Adler-32 of "Wikipedia" is 0x11E60398 (RFC 1950's example in the wild).
        assert_eq!(adler32(b"Wikipedia"), 0x11E6_0398);
        let whole = adler32(&data);
        for cut in [0, 1, 5552, 5553, 20_000, 39_999, 40_000] {
            let (head, tail) = data.split_at(cut);
            assert_eq!(
                adler32_combine(adler32(head), adler32(tail), tail.len()),
                whole,
                "cut at {cut}"
            );
        }
    }

    /// A pixmap of smooth gradients and a transparent corner, `size` px.
    fn gradient(size: u32, transparent: bool) -> Pixmap {
        let mut p = Pixmap::new(size, size).unwrap();
        for (i, px) in p.pixels_mut().iter_mut().enumerate() {
            let (x, y) = (i as u32 % size, i as u32 / size);
            let alpha = if transparent && x < 10 { 0 } else { 255 };
            *px = tiny_skia::ColorU8::from_rgba((x * 255 / size) as u8, (y % 256) as u8, 90, alpha)
                .premultiply();
        }
        p
    }

    /// The zlib stream of a PNG's IDAT chunks, and its decoded pixels (straight RGBA).
    fn idat_and_pixels(png_bytes: &[u8]) -> (Vec<u8>, Vec<u8>) {
        let mut zlib = Vec::new();
        let mut at = 8;
        while at < png_bytes.len() {
            let length = u32::from_be_bytes(png_bytes[at..at + 4].try_into().unwrap()) as usize;
            if &png_bytes[at + 4..at + 8] == b"IDAT" {
                zlib.extend_from_slice(&png_bytes[at + 8..at + 8 + length]);
            }
            at += 12 + length;
        }
        let image = image::load_from_memory(png_bytes).expect("our PNG decodes");
        (zlib, image.to_rgba8().into_raw())
    }

    #[test]
    fn the_balanced_png_is_one_valid_zlib_stream_of_the_exact_pixels() {
        for (size, transparent) in [
            (1, false),
            (63, false),
            (64, true),
            (65, false),
            (300, true),
        ] {
            let pixmap = gradient(size, transparent);
            let bytes = encode_png(&pixmap, 300.0, PngCompression::Balanced).unwrap();
            let (zlib, pixels) = idat_and_pixels(&bytes);
            // zlib-rs' decoder checks the Adler-32 at the end of the stream.
            let mut inflated = Vec::new();
            std::io::Read::read_to_end(
                &mut flate2::read::ZlibDecoder::new(&zlib[..]),
                &mut inflated,
            )
            .expect("the strips make one valid zlib stream, checksum included");
            let channels = if transparent { 4 } else { 3 };
            assert_eq!(inflated.len(), (size * (size * channels + 1)) as usize);
            let expected: Vec<u8> = pixmap
                .pixels()
                .iter()
                .flat_map(|p| {
                    let c = p.demultiply();
                    [c.red(), c.green(), c.blue(), c.alpha()]
                })
                .collect();
            assert_eq!(pixels, expected, "{size} px");
        }
    }

    #[test]
    fn the_balanced_png_is_the_same_bytes_on_any_number_of_threads() {
        let pixmap = gradient(300, false);
        let on = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| encode_png(&pixmap, 300.0, PngCompression::Balanced).unwrap())
        };
        let one = on(1);
        assert_eq!(one, on(2));
        assert_eq!(one, on(3));
    }

    /// The frames of a GIF, decoded to straight RGBA.
    fn gif_frames(bytes: &[u8]) -> Vec<Vec<u8>> {
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(bytes).expect("our GIF decodes");
        let mut frames = Vec::new();
        while let Some(frame) = decoder.read_next_frame().expect("a frame decodes") {
            frames.push(frame.buffer.to_vec());
        }
        frames
    }

    #[test]
    fn a_gif_of_few_colours_is_lossless_and_keeps_transparency() {
        // Three frames sharing four colours and a transparent corner: one exact palette.
        let colours = [[200, 90, 40], [20, 10, 5], [255, 255, 255], [90, 180, 250]];
        let frames: Vec<Pixmap> = (0..3)
            .map(|k| {
                let mut p = Pixmap::new(16, 8).unwrap();
                for (i, px) in p.pixels_mut().iter_mut().enumerate() {
                    let [r, g, b] = colours[(i + k) % 4];
                    *px = if i < 5 {
                        tiny_skia::PremultipliedColorU8::TRANSPARENT
                    } else {
                        tiny_skia::ColorU8::from_rgba(r, g, b, 255).premultiply()
                    };
                }
                p
            })
            .collect();
        let bytes = encode_gif(&frames, 8).unwrap();
        let decoded = gif_frames(&bytes);
        assert_eq!(decoded.len(), 3);
        for (got, want) in decoded.iter().zip(&frames) {
            assert_eq!(got, &straight_rgba(want));
        }
    }

    #[test]
    fn a_gif_of_many_colours_shares_one_palette_and_stays_close() {
        // A smooth ramp in every frame (far more than 256 colours): one global palette, no
        // local ones, and every pixel within a few levels.
        let frames: Vec<Pixmap> = (0..4)
            .map(|k| {
                let mut p = Pixmap::new(96, 64).unwrap();
                for (i, px) in p.pixels_mut().iter_mut().enumerate() {
                    let (x, y) = ((i % 96) as u32, (i / 96) as u32);
                    let r = (x * 255 / 95) as u8;
                    let g = ((y * 4 + k * 10) % 256) as u8;
                    *px = tiny_skia::ColorU8::from_rgba(r, g, 128, 255).premultiply();
                }
                p
            })
            .collect();
        let bytes = encode_gif(&frames, 8).unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::Indexed);
        let mut decoder = options.read_info(bytes.as_slice()).unwrap();
        assert!(decoder.global_palette().is_some());
        while let Some(frame) = decoder.read_next_frame().unwrap() {
            assert!(frame.palette.is_none(), "no palette of its own");
        }
        let (mut sum, mut n) = (0.0f64, 0usize);
        for (got, want) in gif_frames(&bytes).iter().zip(&frames) {
            for (a, b) in got.iter().zip(straight_rgba(want)) {
                sum += f64::from(a.abs_diff(b)).powi(2);
                n += 1;
            }
        }
        let rmse = (sum / n as f64).sqrt();
        assert!(rmse < 6.0, "RMSE {rmse}");
    }

    #[test]
    fn formats_follow_the_extension_unless_given() {
        let p = |s: &str| Path::new(s).to_path_buf();
        let all = Format::ALL;
        assert_eq!(
            Format::for_path("output", &p("a.PDF"), None, &all).unwrap(),
            Format::Pdf
        );
        assert_eq!(
            Format::for_path("output", &p("a.jpg"), Some(Format::Svg), &all).unwrap(),
            Format::Svg
        );
        for bad in ["a.jpg", "a", "a.png.bak", "a.gif"] {
            let err = Format::for_path("output", &p(bad), None, &STILL).unwrap_err();
            let text = err.to_string();
            assert!(text.contains("--output") && text.contains(bad), "{text}");
            assert!(text.contains(".png, .svg or .pdf"), "{text}");
        }
    }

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
