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
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum TripleOr {
    /// x, y, z or r, g, b.
    Triple([f64; 3]),
    /// A keyword.
    Word(String),
}

/// A triple as read: exactly three numbers (serde's arrays would drop a fourth).
fn exactly_three<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<[f64; 3]>, D::Error> {
    d.deserialize_seq(TripleVisitor).map(|t| match t {
        TripleOr::Triple(t) => Some(t),
        TripleOr::Word(_) => None,
    })
}

impl<'de> Deserialize<'de> for TripleOr {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(TripleVisitor)
    }
}

struct TripleVisitor;

impl<'de> serde::de::Visitor<'de> for TripleVisitor {
    type Value = TripleOr;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("exactly three numbers, as [x, y, z]")
    }

    fn visit_str<E: serde::de::Error>(self, word: &str) -> Result<TripleOr, E> {
        Ok(TripleOr::Word(word.to_string()))
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<TripleOr, A::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Item {
            Number(f64),
            Other(serde::de::IgnoredAny),
        }
        let (mut numbers, mut count) = ([0.0; 3], 0);
        while let Some(item) = seq.next_element::<Item>()? {
            match item {
                Item::Number(v) if count < 3 => numbers[count] = v,
                Item::Number(_) => {}
                Item::Other(_) => {
                    return Err(serde::de::Error::custom(
                        "expected exactly three numbers, found something else in the list",
                    ));
                }
            }
            count += 1;
        }
        if count != 3 {
            return Err(serde::de::Error::custom(format!(
                "expected exactly three numbers, found {count}"
            )));
        }
        Ok(TripleOr::Triple(numbers))
    }
}

/// Every key a scene file may hold; each is the flag of the same name.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct SceneFile {
    pub shading: Option<OneOrMany<String>>,
    pub size: Option<u32>,
    pub vertices: Option<u32>,
    #[serde(default, deserialize_with = "exactly_three")]
    pub light_dir: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "exactly_three")]
    pub light_colour: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "exactly_three")]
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
    #[serde(default, deserialize_with = "exactly_three")]
    pub scale: Option<[f64; 3]>,
    pub normal_transform: Option<OneOrMany<String>>,
    pub terrain: Option<String>,
    pub terrain_seed: Option<u64>,
    pub sun_azimuth: Option<f64>,
    pub sun_altitude: Option<f64>,
    pub mesh: Option<String>,
    pub elevation: Option<f64>,
    pub azimuth: Option<f64>,
    pub title: Option<String>,
    pub caption: Option<String>,
    /// `[[panel]]` tables: each panel's own keys over the figure's (`compare`).
    pub panel: Option<Vec<SceneFile>>,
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
