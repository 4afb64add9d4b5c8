//! `--scene FILE.toml` and `--print-scene`: every flag as a TOML key of the same name.
//!
//! Unknown keys are errors (a typo is never silently ignored), and every error names the file,
//! the line and the key. Numbers are written in Rust's shortest round-trip form, so a printed
//! scene reads back to exactly the same values and renders the same bytes.

use std::path::Path;

use phong_figures::Error;

pub use super::params::{OneOrMany, SceneFile, TripleOr};

/// A scene file as read: its keys and its text (for locating keys in later errors).
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The file's path as given.
    pub path: String,
    /// The file's text.
    pub text: String,
    /// Its keys.
    pub keys: SceneFile,
}

impl Loaded {
    /// Reads and parses a scene file.
    pub fn read(path: &Path) -> Result<Loaded, Error> {
        let text = read_small_regular_file(path)?;
        let path = path.display().to_string();
        match toml::from_str::<SceneFile>(&text) {
            Ok(keys) => Ok(Loaded { path, text, keys }),
            Err(e) => {
                let start = e.span().map_or(0, |s| s.start);
                let line = text[..start.min(text.len())].matches('\n').count() + 1;
                let key = text
                    .lines()
                    .nth(line - 1)
                    .map_or("", |l| key_of(l))
                    .to_string();
                let message = e.message().lines().next().unwrap_or("").to_string();
                Err(file_error(&path, line, &key, &message))
            }
        }
    }

    /// An error about `key`'s value in this file, at the line that sets it.
    pub fn error(&self, key: &str, message: &str) -> Error {
        let line = self
            .text
            .lines()
            .position(|l| key_of(l) == key)
            .map_or(0, |n| n + 1);
        file_error(&self.path, line, key, message)
    }
}

/// The largest scene file read: far beyond any scene (a full `--print-scene` is about 1 KB).
pub const MAX_SCENE_BYTES: u64 = 1 << 20;

/// A scene file's text, refused before reading unless it is a regular file of at most
/// [`MAX_SCENE_BYTES`]: `/dev/zero` would fill the memory, a FIFO would block for ever.
fn read_small_regular_file(path: &Path) -> Result<String, Error> {
    use std::io::Read;
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let refuse = |what: String| Error::invalid("scene", path.display(), what);
    let check = |meta: &std::fs::Metadata| {
        if !meta.is_file() {
            Err(refuse(
                "is not a regular file (a device, FIFO or directory); give a TOML file".into(),
            ))
        } else if meta.len() > MAX_SCENE_BYTES {
            Err(refuse(format!(
                "is {} bytes; a scene file may be at most 1 MiB",
                meta.len()
            )))
        } else {
            Ok(())
        }
    };
    // The type and size first, without opening (opening a FIFO blocks); then opened without
    // blocking and checked again, in case the path changed in between.
    check(&std::fs::metadata(path).map_err(io)?)?;
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32);
    }
    let file = options.open(path).map_err(io)?;
    check(&file.metadata().map_err(io)?)?;
    let mut bytes = Vec::new();
    file.take(MAX_SCENE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_SCENE_BYTES {
        return Err(refuse("grew beyond 1 MiB while being read".into()));
    }
    String::from_utf8(bytes).map_err(|_| refuse("is not UTF-8 text".into()))
}

/// The key a `key = value` line sets (empty for other lines).
fn key_of(line: &str) -> &str {
    line.split_once('=')
        .map_or("", |(k, _)| k.trim().trim_matches('"'))
}

fn file_error(path: &str, line: usize, key: &str, message: &str) -> Error {
    Error::invalid(
        "scene",
        path,
        format!("line {line}, key '{key}': {message}"),
    )
}

/// An `f32` as the `f64` with the same shortest decimal form, so TOML shows `0.1`, not
/// `0.10000000149011612`, and reading it back as `f32` gives the same number.
pub fn widen(v: f32) -> f64 {
    v.to_string()
        .parse()
        .expect("a float's Display form parses")
}

/// The triple as written in a file.
pub fn widen3(v: glam::Vec3) -> [f64; 3] {
    v.to_array().map(widen)
}

/// A `[f64; 3]` read from a file as a `Vec3`.
pub fn narrow3(v: [f64; 3]) -> glam::Vec3 {
    glam::Vec3::from_array(v.map(|c| c as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Loaded, String> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.toml");
        std::fs::write(&path, text).unwrap();
        Loaded::read(&path).map_err(|e| e.to_string())
    }

    #[test]
    fn errors_name_file_line_and_key() {
        let err = parse("size = 64\nshinyness = 8\n").unwrap_err();
        assert!(
            err.contains("s.toml") && err.contains("line 2") && err.contains("'shinyness'"),
            "{err}"
        );
        let err = parse("size = 64\n\nambient = \"lots\"\n").unwrap_err();
        assert!(err.contains("line 3") && err.contains("'ambient'"), "{err}");
        let ok = parse("shading = [\"flat\", \"phong\"]\nbackground = \"transparent\"\n").unwrap();
        assert_eq!(ok.keys.shading.clone().unwrap().to_vec(), ["flat", "phong"]);
        assert!(ok.error("background", "x").to_string().contains("line 2"));
    }

    #[test]
    fn floats_print_short_and_read_back_exactly() {
        let one = SceneFile {
            ambient: Some(widen(0.1)),
            ..Default::default()
        };
        assert_eq!(toml::to_string(&one).unwrap().trim(), "ambient = 0.1");
        for v in [0.1f32, 0.31, 32.0, 1e-7, 1024.5, f32::MAX] {
            let file = SceneFile {
                ambient: Some(widen(v)),
                ..Default::default()
            };
            let back: SceneFile = toml::from_str(&toml::to_string(&file).unwrap()).unwrap();
            assert_eq!(back.ambient.unwrap() as f32, v);
        }
    }
}
