//! What several test modules share: the binary, and the check that bad input is refused.

use assert_cmd::Command;

/// The `phong-figures` binary built for the tests.
pub fn phong_figures() -> Command {
    Command::cargo_bin("phong-figures").unwrap()
}

/// The bytes the command `args` writes with `-o dir/name` (it must succeed).
pub fn written_by(args: &[&str], dir: &std::path::Path, name: &str) -> Vec<u8> {
    let out = dir.join(name);
    phong_figures()
        .args(args)
        .arg("-o")
        .arg(&out)
        .assert()
        .success();
    std::fs::read(&out).unwrap()
}

/// The line that must name the flag: the whole message of a refusal by the program, or the
/// first line of clap's usage error (clap goes on with the possible values or a tip, then its
/// pointer to `--help`, as users know it).
pub fn one_line(stderr: &str) -> &str {
    let stderr = stderr.trim_end();
    if stderr.ends_with("For more information, try '--help'.") {
        stderr.lines().next().unwrap_or_default()
    } else {
        stderr
    }
}

/// `render ARGS -o FILE` over an existing file exits 2 with one line naming `flag`, and leaves
/// the file as it was and no temporary beside it.
pub fn refused(args: &[&str], flag: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figure.png");
    std::fs::write(&out, b"an older, good figure").unwrap();
    let assert = phong_figures()
        .arg("render")
        .args(args)
        .arg("-o")
        .arg(&out)
        .assert()
        .code(2);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert_eq!(
        one_line(&stderr).lines().count(),
        1,
        "{args:?}: not one line: {stderr}"
    );
    assert!(
        stderr.contains(flag),
        "{args:?}: message does not name {flag}: {stderr}"
    );
    // Nothing written, nothing clobbered, no temporary left behind.
    assert_eq!(std::fs::read(&out).unwrap(), b"an older, good figure");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// The largest difference between two images' bytes, channel by channel, in 8-bit levels.
pub fn max_difference(a: &[u8], b: &[u8]) -> u8 {
    assert_eq!(a.len(), b.len(), "the images differ in size");
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

/// Runs `phong-figures sweep ARGS --each DIR/frames -o DIR/OUTPUT`, which must succeed, and
/// returns the frames' directory, where each panel is a PNG named after its value.
pub fn sweep_frames(dir: &std::path::Path, args: &[&str], output: &str) -> std::path::PathBuf {
    let each = dir.join("frames");
    std::fs::create_dir_all(&each).unwrap();
    phong_figures()
        .arg("sweep")
        .args(args)
        .arg("--each")
        .arg(&each)
        .arg("-o")
        .arg(dir.join(output))
        .assert()
        .success();
    each
}
