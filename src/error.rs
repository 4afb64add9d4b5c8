//! The library's one error type.
//!
//! Every error a user can cause names the parameter (as its command-line flag), the value given
//! and what is allowed, so the binary can print it as one line and exit with status 2.

use std::fmt;
use std::path::PathBuf;

/// Everything that can go wrong between a [`Scene`](crate::Scene) and a PNG file.
#[derive(Debug)]
pub enum Error {
    /// A scene parameter is outside what can be rendered.
    InvalidParameter {
        /// The parameter, spelled as its command-line flag without the dashes (`light-dir`).
        name: &'static str,
        /// The value that was given, as the user would type it.
        value: String,
        /// What is allowed instead.
        allowed: String,
    },
    /// Reading or writing a file failed.
    Io {
        /// The file or directory concerned.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The PNG encoder refused the image (a broken invariant rather than bad input).
    Encode(String),
    /// An image (or its mask) of this many pixels could not be allocated.
    OutOfMemory {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// The effective scene could not be written as TOML (a broken invariant, not bad input).
    SceneText(String),
    /// One panel of a figure (`--panel`, `[[panel]]`) cannot be drawn as given.
    Panel {
        /// The panel's number, from 1.
        number: usize,
        /// Its caption (empty if it has none).
        caption: String,
        /// The key that is wrong, if one is.
        key: Option<String>,
        /// What is wrong and what is allowed.
        message: String,
    },
}

impl Error {
    /// Shorthand for [`Error::OutOfMemory`], for a failed `Pixmap::new` or `Mask::new`.
    pub fn out_of_memory(width: u32, height: u32) -> Self {
        Error::OutOfMemory { width, height }
    }

    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(
        name: &'static str,
        value: impl fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        Error::InvalidParameter {
            name,
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter {
                name,
                value,
                allowed,
            } => write!(f, "invalid value '{value}' for --{name}: {allowed}"),
            Error::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Error::Encode(message) => write!(f, "PNG encoding failed: {message}"),
            Error::OutOfMemory { width, height } => {
                write!(f, "not enough memory for a {width}×{height} image")
            }
            Error::SceneText(message) => write!(f, "writing the scene as TOML failed: {message}"),
            Error::Panel {
                number,
                caption,
                key,
                message,
            } => {
                write!(f, "panel {number}")?;
                if !caption.is_empty() {
                    write!(f, " (\"{caption}\")")?;
                }
                match key {
                    Some(key) => write!(f, ", key '{key}': {message}"),
                    None => write!(f, ": {message}"),
                }
            }
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
