//! Output formats: the extension decides (or `--format`), SVG and PDF of every figure kind look
//! like its PNG, the PDF page is the figure's physical size, animations have the right frames.

use std::path::{Path, PathBuf};

use crate::support::phong_figures;
use phong_figures::tiny_skia::{Pixmap, Transform};

/// The figure commands, each small and quick, without `-o`.
fn figure_commands() -> Vec<(&'static str, Vec<&'static str>)> {
    vec![
        (
            "render",
            vec!["render", "--size", "128", "--vertices", "60"],
        ),
        (
            "render-flat-overlays",
            vec![
                "render",
                // Wide enough that every overlay line is at least 1 px (the wireframe is 0.6 ×
                // size / 256): poppler, like Acrobat, widens thinner lines to one device pixel,
                // which at 192 px made the PDF's wireframe visibly bolder than the PNG's.
                "--size",
                "448",
                "--vertices",
                "60",
                "--shading",
                "flat",
                "--wireframe",
                "--normals",
                "face",
                "--light-arrow",
            ],
        ),
        (
            "render-cube-flat",
            vec![
                "render",
                "--object",
                "cube",
                "--shading",
                "flat",
                "--size",
                "192",
                "--vertices",
                "200",
            ],
        ),
        (
            "render-cylinder-flat",
            vec![
                "render",
                "--object",
                "cylinder",
                "--shading",
                "flat",
                "--size",
                "192",
                "--vertices",
                "200",
                "--azimuth",
                "200",
            ],
        ),
        // The ellipsoid from the side (the solids' camera): flat as polygons, and the mesh and
        // the light arrow drawn over a Phong raster where the view puts them.
        (
            "render-ellipsoid-side-flat",
            vec![
                "render",
                "--object",
                "ellipsoid",
                "--shading",
                "flat",
                "--size",
                "192",
                "--vertices",
                "200",
                "--elevation",
                "25",
                "--azimuth",
                "150",
            ],
        ),
        (
            "render-ellipsoid-side-overlays",
            vec![
                "render",
                "--object",
                "ellipsoid",
                "--size",
                "448",
                "--vertices",
                "60",
                "--elevation",
                "25",
                "--azimuth",
                "150",
                "--wireframe",
                "--normals",
                "vertex",
                "--light-arrow",
            ],
        ),
        (
            "compare",
            vec!["compare", "--size", "96", "--vertices", "60"],
        ),
        ("terms", vec!["terms", "--size", "96", "--vertices", "60"]),
        (
            "sweep",
            vec![
                "sweep",
                "--size",
                "96",
                "--shininess",
                "4,32",
                "--shading",
                "flat",
                "--vertices",
                "60",
            ],
        ),
        ("diagram", vec!["diagram", "specular", "--size", "160"]),
    ]
}

fn run(args: &[&str], out: &Path) {
    run_with(args, "-o", out);
}

/// Runs `args` writing to `out` after `flag` (`-o`, or tradeoff's `--plot`).
fn run_with(args: &[&str], flag: &str, out: &Path) {
    phong_figures()
        .args(args)
        .arg(flag)
        .arg(out)
        .assert()
        .success();
}

fn load_png(path: &Path) -> Pixmap {
    Pixmap::load_png(path).unwrap()
}

/// SVG text rendered by resvg at `width`×`height`.
fn resvg_render(svg: &str, width: u32, height: u32) -> Pixmap {
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default()).unwrap();
    let mut pixmap = Pixmap::new(width, height).unwrap();
    let (sx, sy) = (
        width as f32 / tree.size().width(),
        height as f32 / tree.size().height(),
    );
    resvg::render(&tree, Transform::from_scale(sx, sy), &mut pixmap.as_mut());
    pixmap
}

/// Whether poppler's `pdftocairo` (the independent PDF renderer, from poppler-utils, beside
/// `pdftoppm`) is installed. Not `pdftoppm` itself: its Splash backend draws an image one pixel
/// wider than its box (measured: a 128 px panel's right edge moves 1 px), cairo draws it exactly.
fn have_pdftoppm() -> bool {
    std::process::Command::new("pdftocairo")
        .arg("-v")
        .output()
        .is_ok()
}

/// A PDF rendered by poppler (cairo) at exactly `width`×`height` pixels, on white.
fn pdftoppm(pdf: &Path, width: u32, height: u32) -> Pixmap {
    let prefix = pdf.with_extension("");
    let status = std::process::Command::new("pdftocairo")
        .args(["-png", "-singlefile", "-scale-to-x"])
        .arg(width.to_string())
        .arg("-scale-to-y")
        .arg(height.to_string())
        .arg(pdf)
        .arg(&prefix)
        .status()
        .unwrap();
    assert!(status.success());
    load_png(&prefix.with_extension("png"))
}

/// `image` composited over white (pdftoppm renders on white paper).
fn over_white(image: &Pixmap) -> Pixmap {
    let mut white = Pixmap::new(image.width(), image.height()).unwrap();
    white.fill(phong_figures::tiny_skia::Color::WHITE);
    white.draw_pixmap(
        0,
        0,
        image.as_ref(),
        &Default::default(),
        Transform::identity(),
        None,
    );
    white
}

/// The fraction of pixels whose largest channel difference is over 16, and the largest
/// difference of any channel's mean over `n`×`n` blocks.
fn difference(a: &Pixmap, b: &Pixmap, n: u32) -> (f64, f32) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let pairs = a.data().chunks_exact(4).zip(b.data().chunks_exact(4));
    let over = pairs
        .filter(|(p, q)| p.iter().zip(*q).any(|(x, y)| x.abs_diff(*y) > 16))
        .count();
    let mean = |p: &Pixmap, bx: u32, by: u32, c: usize| {
        let mut sum = 0.0;
        for y in by * n..(by + 1) * n {
            for x in bx * n..(bx + 1) * n {
                sum += p.data()[4 * (y * p.width() + x) as usize + c] as f32;
            }
        }
        sum / (n * n) as f32
    };
    let mut worst = 0.0f32;
    for by in 0..a.height() / n {
        for bx in 0..a.width() / n {
            for c in 0..4 {
                worst = worst.max((mean(a, bx, by, c) - mean(b, bx, by, c)).abs());
            }
        }
    }
    (over as f64 / (a.width() * a.height()) as f64, worst)
}

#[test]
fn other_extensions_are_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    for (name, args) in figure_commands() {
        for bad in ["x.jpg", "x", "x.png.bak", "x.PDFX"] {
            let out = dir.path().join(bad);
            std::fs::write(&out, b"an older file").unwrap();
            let assert = phong_figures()
                .args(&args)
                .arg("-o")
                .arg(&out)
                .assert()
                .code(2);
            let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
            assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
            assert!(
                stderr.contains("--output")
                    && stderr.contains(bad)
                    && stderr.contains(".png, .svg")
                    && stderr.contains(".pdf"),
                "{name} {bad}: {stderr}"
            );
            assert_eq!(std::fs::read(&out).unwrap(), b"an older file");
        }
        if name != "sweep" {
            // A still figure is not an animation: refused, not written as one frame.
            let out = dir.path().join("still.gif");
            let assert = phong_figures()
                .args(&args)
                .arg("-o")
                .arg(&out)
                .assert()
                .code(2);
            let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
            assert!(stderr.contains("still figure"), "{name}: {stderr}");
            assert!(!out.exists());
        }
    }
    // Nothing left behind but the untouched old files.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 4);
    let plot = dir.path().join("chart.jpg");
    let assert = phong_figures()
        .args(["tradeoff", "--size", "64", "--vertices", "25", "--plot"])
        .arg(&plot)
        .assert()
        .code(2);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(
        stderr.contains("--plot") && stderr.contains(".png, .svg") && stderr.contains(".pdf"),
        "{stderr}"
    );
    assert!(!plot.exists());
}

#[test]
fn format_flag_overrides_the_extension() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figure.dat");
    let args = ["render", "--size", "64", "--vertices", "25", "-o"];
    for (format, magic) in [
        ("png", &b"\x89PNG"[..]),
        ("svg", b"<?xml"),
        ("pdf", b"%PDF"),
    ] {
        phong_figures()
            .args(args)
            .arg(&out)
            .args(["--format", format])
            .assert()
            .success();
        assert!(std::fs::read(&out).unwrap().starts_with(magic), "{format}");
    }
    phong_figures()
        .args(args)
        .arg(&out)
        .args(["--format", "jpeg"])
        .assert()
        .code(2);
}

/// The physical size `width`×`height` pixels at `dpi` has, in millimetres.
fn mm(px: u32, dpi: f32) -> f32 {
    px as f32 / dpi * 25.4
}

/// The numbers after `key` up to the next `]`.
fn numbers_after(text: &str, key: &str) -> Vec<f32> {
    let start = text.find(key).unwrap_or_else(|| panic!("no {key}")) + key.len();
    let end = start + text[start..].find(']').unwrap();
    text[start..end]
        .trim_start_matches('[')
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect()
}

/// The first number in `svg` after `key="`, before `mm"`.
fn svg_mm(svg: &str, key: &str) -> f32 {
    svg.split(&format!(" {key}=\""))
        .nth(1)
        .and_then(|s| s.split("mm\"").next())
        .unwrap_or_else(|| panic!("no {key} in mm"))
        .parse()
        .unwrap()
}

/// Writes the figure of `args` (a 300 dpi command without `-o`) as PNG, SVG and PDF in `dir`
/// and checks that the SVG and PDF pages are the PNG's physical size and, rendered back (resvg;
/// poppler's cairo when `pdf_renderer`), look like the PNG.
fn vector_matches_png(dir: &Path, name: &str, args: &[&str], pdf_renderer: bool) {
    vector_matches_png_with(dir, name, args, ("-o", 300.0), pdf_renderer);
}

/// [`vector_matches_png`] for a command writing after `flag` at `dpi`.
fn vector_matches_png_with(
    dir: &Path,
    name: &str,
    args: &[&str],
    (flag, dpi): (&str, f32),
    pdf_renderer: bool,
) {
    let file = |ext: &str| -> PathBuf { dir.join(format!("{name}.{ext}")) };
    for ext in ["png", "svg", "pdf"] {
        run_with(args, flag, &file(ext));
    }
    let png = load_png(&file("png"));
    let (w, h) = (png.width(), png.height());
    let svg = std::fs::read_to_string(file("svg")).unwrap();
    let (width_mm, height_mm) = (svg_mm(&svg, "width"), svg_mm(&svg, "height"));
    assert!(
        (width_mm - mm(w, dpi)).abs() < 1e-3 && (height_mm - mm(h, dpi)).abs() < 1e-3,
        "{name}: SVG {width_mm}×{height_mm} mm for {w}×{h} px at {dpi} dpi"
    );
    let pdf = std::fs::read(file("pdf")).unwrap();
    let text = String::from_utf8_lossy(&pdf);
    let media = numbers_after(&text, "/MediaBox");
    let points = |px: u32| px as f32 * 72.0 / dpi;
    assert_eq!(media.len(), 4);
    assert!(
        (media[2] - points(w)).abs() < 0.01 && (media[3] - points(h)).abs() < 0.01,
        "{name}: MediaBox {media:?} for {w}×{h} px at {dpi} dpi"
    );
    let back = resvg_render(&svg, w, h);
    let (over, blocks) = difference(&png, &back, 8);
    eprintln!(
        "{name} SVG: {:.3}% of pixels over 16, 8×8 blocks {blocks:.1}",
        100.0 * over
    );
    assert!(over < 0.03 && blocks < 12.0, "{name} SVG: {over} {blocks}");
    if pdf_renderer {
        let back = pdftoppm(&file("pdf"), w, h);
        let (over, blocks) = difference(&over_white(&png), &back, 16);
        eprintln!(
            "{name} PDF: {:.3}% of pixels over 16, 16×16 blocks {blocks:.1}",
            100.0 * over
        );
        // Another rasteriser (cairo): anti-aliasing of edges and strokes differs pixel by pixel,
        // and the PDF's text is set by poppler's font rasteriser (FreeType), not filled as our
        // outlines, while block means agree (measured: at most 7.3 % of pixels over 16, on the
        // 160 px diagram whose small labels are a large share of its pixels; blocks ≤ 8.4).
        assert!(over < 0.08 && blocks < 12.0, "{name} PDF: {over} {blocks}");
    }
}

/// Whether the PDFs can be rendered back; says so when they cannot.
fn pdf_renderer() -> bool {
    let found = have_pdftoppm();
    if !found {
        eprintln!(
            "pdftocairo (poppler-utils) is not installed: the PDFs are checked for size only"
        );
    }
    found
}

#[test]
fn svg_and_pdf_of_every_figure_kind_look_like_its_png_at_its_physical_size() {
    let dir = tempfile::tempdir().unwrap();
    let pdf_renderer = pdf_renderer();
    for (name, args) in figure_commands() {
        vector_matches_png(dir.path(), name, &args, pdf_renderer);
    }
    // Every diagram, not only the one in the list above.
    for kind in ["diffuse", "normals", "lights"] {
        let args = ["diagram", kind, "--size", "160"];
        vector_matches_png(dir.path(), kind, &args, pdf_renderer);
    }
    // The trade-off chart (drawn from rows measured once, so the three files show the same).
    let csv = dir.path().join("rows.csv");
    phong_figures()
        .args([
            "tradeoff",
            "--size",
            "64",
            "--vertices",
            "25,100",
            "--repeats",
            "1",
        ])
        .arg("--csv")
        .arg(&csv)
        .assert()
        .success();
    let args = ["tradeoff", "--from-csv", csv.to_str().unwrap()];
    vector_matches_png_with(dir.path(), "chart", &args, ("--plot", 144.0), pdf_renderer);
    // Its labels are text in the PDF, the rotated axis label too.
    if let Some(text) = pdftotext(&dir.path().join("chart.pdf")) {
        for w in ["RMSE vs analytic", "time per frame", "flat", "phong", "100"] {
            assert!(text.contains(w), "chart: {w:?} not in {text:?}");
        }
    }
}

/// The raster sheet crops a wide shape's panels to the rows it covers and sets a title over
/// the figure ([`phong_figures::figure`]'s fit): the vector sheet has the same geometry.
#[test]
fn svg_and_pdf_keep_the_pngs_cropped_panels_and_title() {
    let dir = tempfile::tempdir().unwrap();
    let pdf_renderer = pdf_renderer();
    let ellipsoid = [
        "compare",
        "--object",
        "ellipsoid",
        "--scale",
        "2,1,0.5",
        "--normal-transform",
        "naive,correct",
        "--size",
        "200",
    ];
    let mut titled = ellipsoid.to_vec();
    titled.extend(["--title", "Normal matrix"]);
    let terms = [
        "terms",
        "--size",
        "96",
        "--vertices",
        "60",
        "--title",
        "Phong terms",
    ];
    for (name, args) in [
        ("ellipsoid", &ellipsoid[..]),
        ("ellipsoid-titled", &titled[..]),
        ("terms-titled", &terms[..]),
    ] {
        vector_matches_png(dir.path(), name, args, pdf_renderer);
    }
    // The crop and the title are there to be matched: a square panel would be 200 px tall.
    let png = |name: &str| load_png(&dir.path().join(format!("{name}.png")));
    let (plain, titled) = (png("ellipsoid"), png("ellipsoid-titled"));
    assert!(plain.height() < 200, "{}", plain.height());
    assert!(titled.height() > plain.height());
    let svg = std::fs::read_to_string(dir.path().join("ellipsoid-titled.svg")).unwrap();
    assert!(svg.contains("Normal matrix"), "the title is in the SVG");
}

#[test]
fn a_flat_renders_svg_keeps_its_overlays_as_vector() {
    let dir = tempfile::tempdir().unwrap();
    let args = figure_commands().remove(1).1;
    let out = dir.path().join("flat.svg");
    run(&args, &out);
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(!svg.contains("<image"), "flat with overlays is all vector");
    // Wireframe, normal arrows and the light arrow are round-capped stroked paths; the light is
    // drawn in its yellow, the "L" label as a filled outline.
    assert!(svg.matches("stroke-linecap=\"round\"").count() > 50);
    assert!(svg.contains("#ffd60a"), "the light arrow's colour");
    let plain: Vec<&str> = args
        .iter()
        .copied()
        .filter(|a| !["--wireframe", "--light-arrow", "--normals", "face"].contains(a))
        .collect();
    let bare = dir.path().join("bare.svg");
    run(&plain, &bare);
    let bare = std::fs::read_to_string(&bare).unwrap();
    assert!(!bare.contains("stroke-linecap=\"round\"") && !bare.contains("#ffd60a"));
}

/// The content streams of a PDF, inflated.
fn content_streams(pdf: &[u8]) -> Vec<String> {
    use std::io::Read;
    let mut streams = Vec::new();
    let mut rest = pdf;
    while let Some(at) = find(rest, b"stream\n") {
        let body = &rest[at + 7..];
        let end = find(body, b"endstream").unwrap();
        let mut text = Vec::new();
        if flate2::read::ZlibDecoder::new(&body[..end])
            .read_to_end(&mut text)
            .is_ok()
        {
            streams.push(String::from_utf8_lossy(&text).into_owned());
        }
        rest = &body[end + 9..];
    }
    streams
}

fn find(haystack: &[u8], needle: &[u8]) -> Option<usize> {
    haystack.windows(needle.len()).position(|w| w == needle)
}

/// The text poppler's `pdftotext` reads from a PDF (`None` when poppler-utils is missing).
fn pdftotext(pdf: &Path) -> Option<String> {
    let out = std::process::Command::new("pdftotext")
        .arg(pdf)
        .arg("-")
        .output()
        .ok()?;
    assert!(
        out.status.success(),
        "pdftotext failed on {}",
        pdf.display()
    );
    Some(String::from_utf8(out.stdout).unwrap())
}

/// Captions, titles, signs and diagram labels are text in the PDF (the embedded bundled font),
/// not outlines: a PDF reader finds and copies them.
#[test]
fn pdf_captions_and_labels_are_selectable_text_in_the_embedded_font() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, Vec<&str>, Vec<&str>); 3] = [
        (
            "compare",
            vec![
                "compare",
                "--size",
                "96",
                "--vertices",
                "60",
                "--title",
                "Three ways",
            ],
            vec![
                "Three ways",
                "Flat shading",
                "Gouraud shading",
                "Phong shading",
            ],
        ),
        (
            "terms",
            vec!["terms", "--size", "96", "--vertices", "60"],
            vec!["+", "="],
        ),
        (
            "diagram",
            vec!["diagram", "specular", "--size", "160"],
            vec!["θ", "N", "R", "V"],
        ),
    ];
    for (name, args, wanted) in cases {
        let out = dir.path().join(format!("{name}.pdf"));
        run(&args, &out);
        let pdf = std::fs::read(&out).unwrap();
        assert!(
            find(&pdf, b"/FontFile2").is_some(),
            "{name}: the font is embedded"
        );
        assert!(
            find(&pdf, b"/ToUnicode").is_some(),
            "{name}: glyphs map to text"
        );
        let Some(text) = pdftotext(&out) else {
            eprintln!("pdftotext (poppler-utils) is not installed: text not read back");
            return;
        };
        for w in wanted {
            assert!(
                text.contains(w),
                "{name}: {w:?} not in the PDF's text {text:?}"
            );
        }
    }
}

#[test]
fn a_flat_renders_pdf_has_one_filled_path_per_triangle_and_no_image() {
    use phong_figures::{Background, Scene, ShadingMode};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("flat.pdf");
    let args = [
        "render",
        "--size",
        "128",
        "--vertices",
        "60",
        "--shading",
        "flat",
        "--background",
        "transparent",
    ];
    run(&args, &out);
    let pdf = std::fs::read(&out).unwrap();
    assert!(find(&pdf, b"/Subtype/Image").is_none(), "no raster image");
    assert!(find(&pdf, b"/Subtype /Image").is_none(), "no raster image");
    let scene = Scene {
        size: 128,
        vertices: 60,
        shading: ShadingMode::Flat,
        background: Background::Transparent,
        ..Scene::default()
    };
    let triangles = phong_figures::render_frame(&scene)
        .unwrap()
        .mesh
        .unwrap()
        .mesh
        .num_triangles();
    let ops: Vec<String> = content_streams(&pdf)
        .iter()
        .flat_map(|s| s.split_whitespace().map(String::from).collect::<Vec<_>>())
        .collect();
    // Each triangle is filled and seam-stroked in one operation (B); nothing else is filled.
    let filled = ops
        .iter()
        .filter(|op| ["f", "F", "f*", "B", "B*", "b", "b*"].contains(&op.as_str()))
        .count();
    assert_eq!(filled, triangles, "one filled path per triangle");
    assert!(!ops.iter().any(|op| op == "Do"), "no XObject drawn");
    // The same command writes the same bytes.
    let again = dir.path().join("again.pdf");
    run(&args, &again);
    assert_eq!(std::fs::read(&again).unwrap(), pdf);
}

#[test]
fn a_flat_cubes_pdf_has_one_filled_path_per_visible_triangle_and_no_image() {
    use phong_figures::{Background, Scene, ShadingMode};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cube.pdf");
    let args = [
        "render",
        "--object",
        "cube",
        "--size",
        "128",
        "--vertices",
        "200",
        "--shading",
        "flat",
        "--background",
        "transparent",
    ];
    run(&args, &out);
    let pdf = std::fs::read(&out).unwrap();
    assert!(find(&pdf, b"/Subtype/Image").is_none(), "no raster image");
    assert!(find(&pdf, b"/Subtype /Image").is_none(), "no raster image");
    let scene = Scene {
        size: 128,
        vertices: 200,
        shading: ShadingMode::Flat,
        object: phong_figures::Object::Cube {
            scale: glam::Vec3::ONE,
        },
        background: Background::Transparent,
        ..Scene::default()
    };
    // The triangles the frame was drawn from (the visible half of the closed mesh,
    // `tests::solids::the_default_view_sees_half_the_closed_cube` in the crate).
    let visible = phong_figures::render_frame(&scene)
        .unwrap()
        .mesh
        .unwrap()
        .mesh
        .num_triangles();
    let ops: Vec<String> = content_streams(&pdf)
        .iter()
        .flat_map(|s| s.split_whitespace().map(String::from).collect::<Vec<_>>())
        .collect();
    let filled = ops
        .iter()
        .filter(|op| ["f", "F", "f*", "B", "B*", "b", "b*"].contains(&op.as_str()))
        .count();
    assert_eq!(filled, visible, "one filled path per visible triangle");
    assert!(!ops.iter().any(|op| op == "Do"), "no XObject drawn");
}

/// The PNG `sweep` writes for one value alone: what frame `value` of an animation must show.
fn single_value_png(dir: &Path, args: &[&str], value: &str) -> Pixmap {
    let out = dir.join(format!("one-{value}.png"));
    phong_figures()
        .args(args)
        .args(["--shininess", value, "-o"])
        .arg(&out)
        .assert()
        .success();
    load_png(&out)
}

const SWEEP: [&str; 5] = ["sweep", "--size", "96", "--vertices", "200"];
const VALUES: [&str; 4] = ["2", "8", "32", "128"];

/// A PNG file's colour type and pixels, as stored (RGB or RGBA, 8 bits).
fn png_pixels(bytes: &[u8]) -> (png::ColorType, Vec<u8>) {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buffer).unwrap();
    buffer.truncate(info.buffer_size());
    (info.color_type, buffer)
}

#[test]
fn apng_frames_are_the_pngs_of_each_value_and_loop() {
    let dir = tempfile::tempdir().unwrap();
    // Opaque frames are stored as RGB, as the PNGs are; transparent ones as RGBA.
    for (background, colour) in [
        ("1,1,1", png::ColorType::Rgb),
        ("transparent", png::ColorType::Rgba),
    ] {
        let args = [&SWEEP[..], &["--background", background]].concat();
        let out = dir.path().join("sweep.apng");
        phong_figures()
            .args(&args)
            .args(["--shininess", "2,8,32,128", "--fps", "10", "-o"])
            .arg(&out)
            .assert()
            .success();
        let file = std::fs::File::open(&out).unwrap();
        let mut reader = png::Decoder::new(std::io::BufReader::new(file))
            .read_info()
            .unwrap();
        let control = reader.info().animation_control().copied().unwrap();
        assert_eq!(control.num_frames, VALUES.len() as u32);
        assert_eq!(control.num_plays, 0, "loops forever");
        let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
        for value in VALUES {
            let info = reader.next_frame(&mut buffer).unwrap();
            let fc = reader.info().frame_control().copied().unwrap();
            assert_eq!((fc.delay_num, fc.delay_den), (1, 10));
            assert_eq!(info.color_type, colour, "{background}");
            let png = dir.path().join(format!("one-{value}.png"));
            phong_figures()
                .args(&args)
                .args(["--shininess", value, "-o"])
                .arg(&png)
                .assert()
                .success();
            let (png_colour, expected) = png_pixels(&std::fs::read(&png).unwrap());
            assert_eq!(png_colour, colour);
            assert!(
                buffer[..info.buffer_size()] == expected[..],
                "frame {value} on {background} is not the PNG of that value"
            );
        }
    }
}

#[test]
fn gif_frames_are_within_the_stated_error_of_the_pngs() {
    use image::AnimationDecoder;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.gif");
    phong_figures()
        .args(SWEEP)
        .args(["--shininess", "2,8,32,128", "--shading", "phong", "-o"])
        .arg(&out)
        .assert()
        .success();
    let bytes = std::fs::read(&out).unwrap();
    // NETSCAPE2.0 application block, loop count 0: loops forever.
    let at = find(&bytes, b"NETSCAPE2.0").expect("a looping animation");
    assert_eq!(&bytes[at + 11..at + 15], &[3, 1, 0, 0]);
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(&bytes)).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), VALUES.len());
    for (frame, value) in frames.iter().zip(VALUES) {
        // 8 fps: GIF counts hundredths of a second, so 12.5 cs rounds to 13.
        let (num, den) = frame.delay().numer_denom_ms();
        assert_eq!(num / den, 130, "{value}");
        let expected = single_value_png(dir.path(), &SWEEP, value);
        let expected = phong_figures::output::straight_rgba(&expected);
        let got = frame.buffer().as_raw();
        assert_eq!(got.len(), expected.len());
        let (mut sum, mut max, mut over8) = (0.0f64, 0u8, 0usize);
        for (a, b) in got.chunks_exact(4).zip(expected.chunks_exact(4)) {
            let mut worst = 0;
            for c in 0..3 {
                let d = a[c].abs_diff(b[c]);
                sum += f64::from(d) * f64::from(d);
                worst = worst.max(d);
            }
            max = max.max(worst);
            over8 += usize::from(worst > 8);
        }
        let pixels = got.len() / 4;
        let rmse = (sum / (3 * pixels) as f64).sqrt();
        let over8 = over8 as f64 / pixels as f64;
        eprintln!(
            "GIF frame shininess {value}: RMSE {rmse:.2}, max {max} levels, {:.2}% of pixels over 8",
            100.0 * over8
        );
        // The README's numbers: RMSE 1.35 to 1.39 levels on these small frames, 0.9 % of pixels
        // over 8; the largest errors (33) on a few anti-aliased silhouette pixels, whose rare
        // colours get no palette entry of their own.
        assert!(
            rmse < 2.0 && max <= 48 && over8 < 0.02,
            "{value}: RMSE {rmse}, max {max}, over 8: {over8}"
        );
    }
}

/// The bytes `sweep` writes to `name` for the four VALUES with `args` added.
fn sweep_file(dir: &Path, args: &[&str], name: &str) -> Vec<u8> {
    let all = [&SWEEP[..], &["--shininess", "2,8,32,128"], args].concat();
    crate::support::written_by(&all, dir, name)
}

#[test]
fn a_gif_is_the_same_bytes_on_any_number_of_threads() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = |threads: &str| {
        sweep_file(
            dir.path(),
            &["--threads", threads],
            &format!("t{threads}.gif"),
        )
    };
    let one = bytes("1");
    assert_eq!(bytes("2"), one);
    assert_eq!(bytes("3"), one);
}

/// The PNG files embedded in an SVG, decoded from their base64 data URIs, in document order.
fn embedded_pngs(svg: &str) -> Vec<Vec<u8>> {
    use base64::Engine;
    svg.split("data:image/png;base64,")
        .skip(1)
        .map(|rest| {
            let data = &rest[..rest.find('"').unwrap()];
            base64::engine::general_purpose::STANDARD
                .decode(data)
                .unwrap()
        })
        .collect()
}

#[test]
fn an_svgs_embedded_panels_follow_the_png_setting_and_are_the_same_on_any_number_of_threads() {
    let dir = tempfile::tempdir().unwrap();
    let svg = |png: &str, threads: &str| {
        let args = ["--threads", threads, "--png", png];
        String::from_utf8(sweep_file(
            dir.path(),
            &args,
            &format!("{png}-{threads}.svg"),
        ))
        .unwrap()
    };
    let balanced = svg("balanced", "2");
    assert_eq!(svg("balanced", "1"), balanced, "one thread, two threads");
    let (fast, best) = (svg("fast", "2"), svg("best", "2"));
    let [fast, balanced, best] = [&fast, &balanced, &best].map(|s| embedded_pngs(s));
    assert_eq!(balanced.len(), VALUES.len(), "one image a panel");
    let total = |pngs: &[Vec<u8>]| pngs.iter().map(Vec::len).sum::<usize>();
    assert!(
        total(&best) < total(&balanced) && total(&balanced) < total(&fast),
        "best {} < balanced {} < fast {} bytes",
        total(&best),
        total(&balanced),
        total(&fast)
    );
    // Lossless at every setting: the same pixels, panel by panel (that they are the PNG's
    // panels is `svg_and_pdf_of_every_figure_kind_look_like_its_png_at_its_physical_size`).
    for k in 0..VALUES.len() {
        let pixels = |png: &[u8]| Pixmap::decode_png(png).unwrap();
        let expected = pixels(&balanced[k]);
        assert!(pixels(&fast[k]) == expected && pixels(&best[k]) == expected);
    }
}

#[test]
fn an_apng_follows_the_png_setting() {
    let dir = tempfile::tempdir().unwrap();
    let apng = |png: &str| sweep_file(dir.path(), &["--png", png], &format!("{png}.apng"));
    let frames = |bytes: &[u8]| {
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
        (0..VALUES.len())
            .map(|_| {
                let info = reader.next_frame(&mut buffer).unwrap();
                buffer[..info.buffer_size()].to_vec()
            })
            .collect::<Vec<_>>()
    };
    let (fast, balanced, best) = (apng("fast"), apng("balanced"), apng("best"));
    assert!(best.len() < balanced.len() && balanced.len() < fast.len());
    let expected = frames(&balanced);
    assert!(frames(&fast) == expected && frames(&best) == expected);
    // The frames are compressed in parallel: the same bytes on one thread.
    let one_thread = sweep_file(dir.path(), &["--threads", "1"], "one-thread.apng");
    assert_eq!(one_thread, balanced);
}

#[test]
fn bad_fps_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.gif");
    for fps in ["0", "51"] {
        let assert = phong_figures()
            .args(SWEEP)
            .args(["--fps", fps, "-o"])
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(stderr.contains("--fps"), "{stderr}");
        assert!(!out.exists());
    }
}

#[test]
fn a_sphere_seen_from_the_other_side_is_lit_from_the_other_side() {
    // Half a turn of the camera around the vertical (azimuth 180 → 360) with the light fixed in
    // the world is the same picture as the light turned half a turn the other way: the default
    // light travels along (1, −1, −1), so from azimuth 360 it travels along (−1, 1, −1).
    let dir = tempfile::tempdir().unwrap();
    let each = crate::support::sweep_frames(
        dir.path(),
        &["--size", "96", "--sweep", "azimuth=180,360"],
        "orbit.apng",
    );
    for (azimuth, light) in [("180", "1,-1,-1"), ("360", "-1,1,-1")] {
        let frame = load_png(&each.join(format!("azimuth-{azimuth}.png")));
        let out = dir.path().join(format!("render-{azimuth}.png"));
        phong_figures()
            .args(["render", "--size", "96", "--light-dir", light, "-o"])
            .arg(&out)
            .assert()
            .success();
        let render = load_png(&out);
        let worst = crate::support::max_difference(frame.data(), render.data());
        assert!(
            worst <= 1,
            "azimuth {azimuth}: {worst} levels from --light-dir {light}"
        );
    }
}

#[test]
fn a_sun_sweep_frame_is_the_render_with_that_sun() {
    // The default light travels along (1, −1, −1): a sun at azimuth 315°. Sweeping its altitude
    // keeps the azimuth, so the 60° panel is `render --sun-azimuth 315 --sun-altitude 60`.
    let dir = tempfile::tempdir().unwrap();
    let each = crate::support::sweep_frames(
        dir.path(),
        &["--size", "96", "--sweep", "sun-altitude=20,60"],
        "sun.gif",
    );
    let out = dir.path().join("render.png");
    phong_figures()
        .args([
            "render",
            "--size",
            "96",
            "--sun-azimuth",
            "315",
            "--sun-altitude",
            "60",
        ])
        .arg("-o")
        .arg(&out)
        .assert()
        .success();
    let (frame, render) = (load_png(&each.join("sun-altitude-60.png")), load_png(&out));
    let worst = crate::support::max_difference(frame.data(), render.data());
    assert!(worst <= 1, "{worst} levels from the render with that sun");
    let low = load_png(&each.join("sun-altitude-20.png"));
    assert_ne!(
        low.data(),
        frame.data(),
        "the sun's altitude changes the picture"
    );
}
