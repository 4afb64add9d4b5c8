//! Issue 16: every input bounded, every file safe. One test per numbered finding; each ran
//! against the code before the fix and failed there.
//!
//! `PHONG_FIGURES_BIN` runs these against another build of the binary (to see them fail on an
//! older one).

use std::path::Path;
use std::time::Duration;

use assert_cmd::Command;

fn bin() -> Command {
    match std::env::var_os("PHONG_FIGURES_BIN") {
        Some(path) => Command::new(path),
        None => super::support::phong_figures(),
    }
}

fn bin_path() -> std::path::PathBuf {
    std::env::var_os("PHONG_FIGURES_BIN")
        .map(Into::into)
        .unwrap_or_else(|| assert_cmd::cargo::cargo_bin("phong-figures"))
}

/// Runs `args` (a time limit of 20 s, so a hang fails rather than blocks) and returns
/// (exit code, stderr); panics unless the error is one line.
fn refused_with(args: &[&str]) -> String {
    let out = bin()
        .args(args)
        .timeout(Duration::from_secs(20))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let shown = &args[..args.len().min(8)];
    assert_eq!(out.status.code(), Some(2), "{shown:?}: {stderr}");
    // The error itself is the first line; a usage error keeps clap's whole message after it
    // (issue 11): blank lines, the usage line, "tip:" and the pointer to --help, nothing else.
    let mut lines = stderr.trim_end().lines();
    let first = lines.next().unwrap_or_default();
    assert!(first.starts_with("error: "), "{shown:?}: {stderr:?}");
    for line in lines {
        let clap_footer = line.is_empty()
            || ["Usage:", "  ", "tip:", "For more information"]
                .iter()
                .any(|p| line.starts_with(p));
        assert!(clap_footer, "{shown:?}: not one line: {stderr:?}");
    }
    first.to_string()
}

fn scene_file(dir: &Path, text: &str) -> String {
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// Item 1.
#[test]
fn threads_beyond_the_bound_are_refused_at_once() {
    let err = refused_with(&["render", "--size", "32", "--threads", "4294967295"]);
    assert!(err.contains("--threads") && err.contains("1024"), "{err}");
}

/// Item 2.
#[test]
fn a_scene_file_that_is_not_a_small_regular_file_is_refused_before_reading() {
    let dir = tempfile::tempdir().unwrap();
    for device in ["/dev/zero", "/dev/urandom", "/dev/full"] {
        let err = refused_with(&["render", "--scene", device, "--print-scene"]);
        assert!(
            err.contains("regular file") && err.contains(device),
            "{err}"
        );
    }
    let fifo = dir.path().join("fifo.toml");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if made {
        // Nobody writes to it: opening it to read would block for ever.
        let err = refused_with(&["render", "--scene", fifo.to_str().unwrap(), "--print-scene"]);
        assert!(err.contains("regular file"), "{err}");
    } else {
        eprintln!("skipped the FIFO case: mkfifo is not available");
    }
    let big = dir.path().join("big.toml");
    std::fs::write(&big, format!("# {}\nsize = 64\n", "x".repeat(1 << 20))).unwrap();
    let err = refused_with(&["render", "--scene", big.to_str().unwrap(), "--print-scene"]);
    assert!(err.contains("--scene") && err.contains("1 MiB"), "{err}");
}

/// Item 3: each refused at once (not after minutes and gigabytes), naming the memory needed.
#[test]
fn figures_that_do_not_fit_in_memory_are_refused_before_rendering() {
    let cases: [&[&str]; 5] = [
        &["terms", "--size", "32768"],
        &[
            "tradeoff",
            "--size",
            "32768",
            "--repeats",
            "1",
            "--vertices",
            "25",
            "--csv",
        ],
        &["compare", "--size", "32768"],
        &["sweep", "--shininess", "1..32", "--size", "16384"],
        &[
            "compare",
            "--shading",
            "phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong,phong",
            "--size",
            "8192",
        ],
    ];
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.png");
    for args in cases {
        let mut args = args.to_vec();
        if args[0] != "tradeoff" {
            args.push("-o");
        }
        args.push(out.to_str().unwrap());
        let err = refused_with(&args);
        assert!(
            err.contains("memory") && err.contains("GiB"),
            "{args:?}: {err}"
        );
        assert!(!out.exists());
    }
}

/// Item 4: under an address-space limit a big image is a one-line refusal, not an abort.
#[test]
fn under_an_address_space_limit_big_images_are_refused_not_aborted() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.png");
    for size in ["16384", "12000"] {
        let script = format!(
            "ulimit -v 1000000 && exec '{}' render --size {size} -o '{}'",
            bin_path().display(),
            out.display()
        );
        let run = std::process::Command::new("sh")
            .args(["-c", &script])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "--size {size}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains("memory"), "{stderr}");
        assert!(!out.exists());
    }
}

/// Item 5: the same bounds for flags and files, refused rather than cut short.
#[test]
fn lights_panels_and_sweep_values_are_bounded_alike_for_flags_and_files() {
    let dir = tempfile::tempdir().unwrap();
    let many: Vec<String> = (0..300).map(|_| "directional:dir=1,-1,-1".into()).collect();
    let mut args = vec!["render", "--print-scene"];
    for light in &many {
        args.extend(["--light", light]);
    }
    let err = refused_with(&args);
    assert!(err.contains("--light") && err.contains("256"), "{err}");
    let list = many
        .iter()
        .map(|l| format!("\"{l}\""))
        .collect::<Vec<_>>()
        .join(", ");
    let file = scene_file(dir.path(), &format!("light = [{list}]\n"));
    let err = refused_with(&["render", "--scene", &file, "--print-scene"]);
    assert!(err.contains("'light'") && err.contains("256"), "{err}");

    // A doubling range past 64 values is refused, not silently stopped at 64.
    let err = refused_with(&["sweep", "--shininess", "1..1e38", "--print-scene"]);
    assert!(err.contains("--shininess") && err.contains("64"), "{err}");
    let long: String = (1..=2000)
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(",");
    let err = refused_with(&["sweep", "--shininess", &long, "--print-scene"]);
    assert!(err.contains("--shininess") && err.contains("64"), "{err}");
    let file = scene_file(dir.path(), &format!("shininess = [{long}]\n"));
    let err = refused_with(&["sweep", "--scene", &file, "--print-scene"]);
    assert!(err.contains("'shininess'") && err.contains("64"), "{err}");
    let err = refused_with(&["sweep", "--sweep", "ambient=0..1:100000", "--print-scene"]);
    assert!(err.contains("--sweep") && err.contains("64"), "{err}");
    let modes = vec!["phong"; 200].join(",");
    let err = refused_with(&["compare", "--shading", &modes, "--print-scene"]);
    assert!(err.contains("--shading") && err.contains("64"), "{err}");
}

fn render_rgba(args: &[&str]) -> Vec<u8> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.png");
    bin()
        .args(["render", "--size", "64"])
        .args(args)
        .arg("-o")
        .arg(&out)
        .assert()
        .success();
    image::open(&out).unwrap().to_rgba8().into_raw()
}

use super::support::max_difference;

/// Item 6.
#[test]
fn huge_directions_are_normalised_without_overflow() {
    let unit = render_rgba(&["--light-dir", "-1,-1,-1"]);
    for huge in ["-1e20,-1e20,-1e20", "-3e38,-3e38,-3e38"] {
        let big = render_rgba(&["--light-dir", huge]);
        assert_eq!(max_difference(&unit, &big), 0, "--light-dir {huge}");
    }
    let point = render_rgba(&["--light", "directional:dir=-1,-1,-1"]);
    let point_huge = render_rgba(&["--light", "directional:dir=-1e20,-1e20,-1e20"]);
    assert_eq!(max_difference(&point, &point_huge), 0);
    // A viewer very far away is the viewer at infinity, highlight and all.
    let infinity = render_rgba(&[]);
    let far = render_rgba(&["--viewer", "0,0,1e20"]);
    assert!(max_difference(&infinity, &far) <= 1);
}

/// Item 7.
#[test]
fn scene_file_triples_take_exactly_three_numbers() {
    let dir = tempfile::tempdir().unwrap();
    for (key, value) in [
        ("light-dir", "[1.0, -1.0, -1.0, 5.0]"),
        ("colour", "[1, 0.5, 0.3, 1]"),
        ("light-colour", "[1, 1, 1, 1]"),
        ("scale", "[2, 1, 0.5, 9]"),
        ("light-dir", "[1, 2, 3, \"x\"]"),
        ("light-dir", "[1, 2]"),
        ("viewer", "[0, 0, 5, 1]"),
        ("background", "[1, 1, 1, 0]"),
    ] {
        let file = scene_file(dir.path(), &format!("{key} = {value}\n"));
        let err = refused_with(&["render", "--scene", &file, "--print-scene"]);
        assert!(
            err.contains(&format!("'{key}'")) && err.contains("three"),
            "{key} = {value}: {err}"
        );
    }
}

/// Item 8.
#[test]
fn every_given_value_is_checked_even_where_unused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.png");
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &str); 6] = [
        (
            &["render", "--size", "16", "--scale", "nan,0,0", "-o", o],
            "--scale",
        ),
        (
            &[
                "tradeoff",
                "--size",
                "16",
                "--repeats",
                "1",
                "--sun-altitude",
                "nan",
            ],
            "--sun-altitude",
        ),
        (
            &["diagram", "normals", "--angle", "nan", "-o", o],
            "--angle",
        ),
        (&["diagram", "lights", "--angle", "200", "-o", o], "--angle"),
        (
            &["diagram", "normals", "--view-angle", "500", "-o", o],
            "--view-angle",
        ),
        (
            &["diagram", "lights", "--shininess", "-1", "-o", o],
            "--shininess",
        ),
    ];
    for (args, flag) in cases {
        let err = refused_with(args);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(!out.exists());
    }
    for (text, key) in [
        ("width-cm = nan\n", "width-cm"),
        ("sweep = \"ambient=-1..1:3\"\n", "sweep"),
        ("columns = 100000\n", "columns"),
    ] {
        let file = scene_file(dir.path(), text);
        let err = refused_with(&["render", "--size", "16", "--scene", &file, "-o", o]);
        assert!(err.contains(&format!("'{key}'")), "{text}: {err}");
        assert!(!out.exists());
    }
}

/// Item 9.
#[test]
fn dpi_outside_a_sane_range_is_refused() {
    for dpi in ["0.01", "1e-45", "9", "100001"] {
        let err = refused_with(&["render", "--size", "16", "--dpi", dpi, "--print-scene"]);
        assert!(
            err.contains("--dpi") && err.contains("10000"),
            "{dpi}: {err}"
        );
        let err = refused_with(&["diagram", "diffuse", "--dpi", dpi, "-o", "unused.png"]);
        assert!(err.contains("--dpi"), "{dpi}: {err}");
    }
    for dpi in ["10", "72", "1200", "10000"] {
        bin()
            .args(["render", "--size", "16", "--dpi", dpi, "--print-scene"])
            .assert()
            .success();
    }
}

/// Item 10: the message names the flag or key the user gave, not one derived from it.
#[test]
fn messages_name_what_the_user_gave() {
    let dir = tempfile::tempdir().unwrap();
    let o = dir.path().join("f.png");
    let o = o.to_str().unwrap();
    let cases: [(&[&str], &str, &str); 5] = [
        (
            &["compare", "--width-cm", "99999999999999999999", "-o", o],
            "--width-cm",
            "--size",
        ),
        (
            &["compare", "--width-cm", "1000", "--dpi", "1200", "-o", o],
            "--width-cm",
            "--size",
        ),
        (
            &[
                "render",
                "--object",
                "ellipsoid",
                "--azimuth",
                "0",
                "--viewer",
                "0,0,5",
                "-o",
                o,
            ],
            "--viewer",
            "--elevation",
        ),
        (
            &["sweep", "--sweep", "ambient=-1..1:3", "-o", o],
            "--sweep",
            "--ambient",
        ),
        (
            &[
                "render",
                "--object",
                "terrain",
                "--sun-altitude",
                "0",
                "-o",
                o,
            ],
            "--sun-altitude",
            "--sun-azimuth",
        ),
    ];
    for (args, right, wrong) in cases {
        let err = refused_with(args);
        assert!(
            err.contains(right) && !err.contains(wrong),
            "{args:?}: should name {right}, not {wrong}: {err}"
        );
    }
    // Several specular models without --shading are drawn in one mode, not refused as a
    // --shading list nobody gave.
    bin()
        .args([
            "compare",
            "--size",
            "32",
            "--specular-model",
            "phong,blinn,phong,blinn",
            "-o",
            o,
        ])
        .assert()
        .success();
    let file = scene_file(dir.path(), "light-dir = [1, -1, -1]\nsun-altitude = 0\n");
    let err = refused_with(&["render", "--scene", &file, "-o", o]);
    assert!(err.contains("key 'sun-altitude'"), "{err}");
}

/// Item 11.
#[test]
fn errors_are_one_line_with_user_text_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let err = refused_with(&["render", "--colour", "1,1,1\n2", "--print-scene"]);
    assert!(err.contains("\\n"), "{err}");
    for text in [
        "tone = '''multi\nline'''\n",
        "\"sha\rding\" = \"flat\"\n",
        "\"sha\u{b}ding\" = \"flat\"\n",
    ] {
        let file = scene_file(dir.path(), text);
        refused_with(&["render", "--scene", &file, "--print-scene"]);
    }
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let bad = std::ffi::OsStr::from_bytes(b"1,\xff,1");
        let out = bin()
            .args(["render", "--colour"])
            .arg(bad)
            .arg("--print-scene")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2));
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(
            stderr.contains("--colour") && stderr.contains("UTF-8"),
            "{stderr}"
        );
    }
}

/// Item 12: a FIFO, a device or a directory is never replaced; `-o -` is standard output.
#[test]
fn non_regular_outputs_are_refused_and_dash_is_standard_output() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo.png");
    if std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        let err = refused_with(&["render", "--size", "16", "-o", fifo.to_str().unwrap()]);
        assert!(err.contains("regular file"), "{err}");
        assert!(
            std::fs::symlink_metadata(&fifo)
                .unwrap()
                .file_type()
                .is_fifo()
        );
    } else {
        eprintln!("skipped the FIFO case: mkfifo is not available");
    }
    // A character device (a copy of /dev/full) needs root to make.
    let full = dir.path().join("full.png");
    let made = std::process::Command::new("mknod")
        .arg(&full)
        .args(["c", "1", "7"])
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if made {
        let err = refused_with(&["render", "--size", "16", "-o", full.to_str().unwrap()]);
        assert!(err.contains("regular file"), "{err}");
        let kind = std::fs::symlink_metadata(&full).unwrap().file_type();
        assert!(kind.is_char_device(), "the device node was replaced");
    } else {
        eprintln!("skipped the device-node case: mknod needs root");
    }
    let folder = dir.path().join("folder.png");
    std::fs::create_dir(&folder).unwrap();
    let err = refused_with(&["render", "--size", "16", "-o", folder.to_str().unwrap()]);
    assert!(err.contains("directory"), "{err}");
    // Standard output is a pipe here: /dev/stdout is refused, not replaced.
    if Path::new("/dev/stdout").exists() {
        let err = refused_with(&[
            "render",
            "--size",
            "16",
            "--format",
            "png",
            "-o",
            "/dev/stdout",
        ]);
        assert!(err.contains("regular file"), "{err}");
    }
    // Standard output.
    let out = bin()
        .current_dir(dir.path())
        .args(["render", "--size", "16", "-o", "-"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(&out.stdout[..8], b"\x89PNG\r\n\x1a\n");
    image::load_from_memory(&out.stdout).unwrap();
    assert!(!dir.path().join("-").exists(), "wrote a file named '-'");
}

/// Item 13: check every target, render everything, then write them all; a failure changes
/// nothing.
#[test]
fn a_failing_multi_output_run_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("t.csv");
    std::fs::write(&csv, "OLD\n").unwrap();
    let plot = format!("{}/adir/", dir.path().display());
    refused_with(&[
        "tradeoff",
        "--size",
        "32",
        "--repeats",
        "1",
        "--vertices",
        "25",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        &plot,
    ]);
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "OLD\n");

    let panels = dir.path().join("panels");
    std::fs::create_dir(&panels).unwrap();
    std::fs::create_dir(panels.join("shininess-4.png")).unwrap();
    let sheet = dir.path().join("sheet.png");
    refused_with(&[
        "sweep",
        "--size",
        "32",
        "--shininess",
        "1..8",
        "--each",
        panels.to_str().unwrap(),
        "-o",
        sheet.to_str().unwrap(),
    ]);
    let names: Vec<_> = std::fs::read_dir(&panels)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        names,
        ["shininess-4.png"],
        "panels written before the failure"
    );
    assert!(!sheet.exists());
    // Every file is written when all targets are good.
    std::fs::remove_dir(panels.join("shininess-4.png")).unwrap();
    bin()
        .args(["sweep", "--size", "32", "--shininess", "1..8", "--each"])
        .arg(&panels)
        .arg("-o")
        .arg(&sheet)
        .assert()
        .success();
    assert_eq!(std::fs::read_dir(&panels).unwrap().count(), 4);
    assert!(sheet.exists());
}

/// Item 14: SIGTERM or SIGINT while the temporaries exist removes them; the target is intact.
#[test]
fn a_signal_during_the_write_removes_the_temporaries() {
    for signal in [libc::SIGTERM, libc::SIGINT] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("f.png");
        std::fs::write(&out, b"old figure").unwrap();
        let mut child = std::process::Command::new(bin_path())
            .args(["render", "--size", "64", "-o"])
            .arg(&out)
            .env("PHONG_FIGURES_TEST_HOLD_MS", "20000")
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let temporary = || {
            std::fs::read_dir(dir.path())
                .unwrap()
                .any(|e| e.unwrap().file_name().to_string_lossy().ends_with(".tmp"))
        };
        let start = std::time::Instant::now();
        while !temporary() {
            assert!(
                start.elapsed() < Duration::from_secs(15),
                "no temporary appeared"
            );
            std::thread::sleep(Duration::from_millis(10));
        }
        let pid = child.id() as libc::pid_t;
        // SAFETY: kill(2) with the pid of a child we spawned and have not waited for.
        assert_eq!(unsafe { libc::kill(pid, signal) }, 0);
        let status = child.wait().unwrap();
        assert!(!status.success());
        assert!(!temporary(), "signal {signal}: a temporary was left behind");
        assert_eq!(std::fs::read(&out).unwrap(), b"old figure");
    }
}

/// Item 15: a symbolic link is written through to its target (as cp does) and stays a link.
#[test]
fn a_symlinked_target_is_written_through() {
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real.png");
    std::fs::write(&real, b"old").unwrap();
    let link = dir.path().join("link.png");
    std::os::unix::fs::symlink("real.png", &link).unwrap();
    bin()
        .args(["render", "--size", "16", "-o"])
        .arg(&link)
        .assert()
        .success();
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    image::open(&real).unwrap();
    // A dangling link creates its target.
    let dangling = dir.path().join("dangling.png");
    std::os::unix::fs::symlink("new.png", &dangling).unwrap();
    bin()
        .args(["render", "--size", "16", "-o"])
        .arg(&dangling)
        .assert()
        .success();
    assert!(
        std::fs::symlink_metadata(&dangling)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    image::open(dir.path().join("new.png")).unwrap();
}

/// A huge `--width-cm` is echoed as the user wrote it (`1e30`, not thirty-one digits), with the
/// widths that are allowed in centimetres at that dpi.
#[test]
fn a_huge_width_is_shown_as_written_with_the_allowed_centimetres() {
    let assert = bin()
        .args([
            "render",
            "--width-cm",
            "1e30",
            "--dpi",
            "300",
            "-o",
            "never.png",
        ])
        .assert()
        .code(2);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.contains("'1e30' for --width-cm"), "{stderr}");
    assert!(
        stderr.contains("(0.14 to 277.4 cm at this dpi)"),
        "{stderr}"
    );
    assert!(!stderr.contains("000000000000"), "{stderr}");
}
