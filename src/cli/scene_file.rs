//! `--scene FILE.toml` and `--print-scene`: every flag as a TOML key of the same name.
//!
//! Unknown keys are errors (a typo is never silently ignored), and every error names the file,
//! the line and the key. Numbers are written in Rust's shortest round-trip form, so a printed
//! scene reads back to exactly the same values and renders the same bytes.

use std::path::Path;

use phong_figures::Error;
use serde::{Deserialize, Serialize};

/// A string or a list of strings (`shading = "phong"`, `shading = ["flat", "phong"]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum OneOrMany<T> {
    /// One value.
    One(T),
    /// Several values.
    Many(Vec<T>),
}

impl<T: Clone> OneOrMany<T> {
    /// The values as a list.
    pub fn to_vec(&self) -> Vec<T> {
        match self {
            OneOrMany::One(v) => vec![v.clone()],
            OneOrMany::Many(v) => v.clone(),
        }
    }

    /// One value as `One`, several as `Many`.
    pub fn from_vec(mut v: Vec<T>) -> Self {
        if v.len() == 1 {
            OneOrMany::One(v.remove(0))
        } else {
            OneOrMany::Many(v)
        }
    }
}

/// A triple, or a word (`"transparent"` for the background, `"infinity"` for the viewer).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TripleOr {
    /// x, y, z or r, g, b.
    Triple([f64; 3]),
    /// A keyword.
    Word(String),
}

/// Every key a scene file may hold; each is the flag of the same name.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct SceneFile {
    pub shading: Option<OneOrMany<String>>,
    pub size: Option<u32>,
    pub vertices: Option<u32>,
    pub light_dir: Option<[f64; 3]>,
    pub light_colour: Option<[f64; 3]>,
    pub colour: Option<[f64; 3]>,
    pub ambient: Option<f64>,
    pub diffuse: Option<f64>,
    pub specular: Option<f64>,
    pub shininess: Option<OneOrMany<f64>>,
    pub viewer: Option<TripleOr>,
    pub background: Option<TripleOr>,
    pub dpi: Option<f64>,
    pub linear: Option<bool>,
    pub tone: Option<String>,
    pub png: Option<String>,
    pub wireframe: Option<bool>,
    pub normals: Option<String>,
    pub light_arrow: Option<bool>,
    pub width_cm: Option<f64>,
    pub columns: Option<u32>,
    pub caption_pt: Option<f64>,
    pub sweep: Option<String>,
    pub light: Option<OneOrMany<String>>,
    pub area_samples: Option<u32>,
    pub specular_model: Option<OneOrMany<String>>,
    pub object: Option<String>,
    pub scale: Option<[f64; 3]>,
    pub normal_transform: Option<OneOrMany<String>>,
    pub terrain: Option<String>,
    pub terrain_seed: Option<u64>,
    pub sun_azimuth: Option<f64>,
    pub sun_altitude: Option<f64>,
    pub mesh: Option<String>,
    pub elevation: Option<f64>,
    pub azimuth: Option<f64>,
    pub crease: Option<f64>,
}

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
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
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
