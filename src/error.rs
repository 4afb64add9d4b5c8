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
    /// An image buffer could not be allocated: the machine (or the process's limits) has not
    /// enough memory for it.
    OutOfMemory {
        /// What the image is (`panel`, `figure`, `chart`).
        what: &'static str,
        /// Its width in pixels.
        width: u32,
        /// Its height in pixels.
        height: u32,
    },
    /// The effective scene could not be written as TOML (`--print-scene`; a broken invariant).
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
    /// Shorthand for [`Error::OutOfMemory`]: a `width`×`height` image of `what` (`panel`,
    /// `figure`, `mask`, `chart`) could not be allocated.
    pub fn out_of_memory(what: &'static str, width: u32, height: u32) -> Self {
        Error::OutOfMemory {
            what,
            width,
            height,
        }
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
    /// One line: control characters in user text (a newline in a flag's value, a carriage
    /// return in a scene-file key) are shown escaped, as `\n` and `\u{b}`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let text = self.unescaped();
        for c in text.chars() {
            if c.is_control() {
                write!(f, "{}", c.escape_default())?;
            } else {
                write!(f, "{c}")?;
            }
        }
        Ok(())
    }
}

impl Error {
    fn unescaped(&self) -> String {
        match self {
            Error::InvalidParameter {
                name,
                value,
                allowed,
            } => format!("invalid value '{value}' for --{name}: {allowed}"),
            Error::Io { path, source } => format!("{}: {source}", path.display()),
            Error::Encode(message) => format!("PNG encoding failed: {message}"),
            Error::OutOfMemory {
                what,
                width,
                height,
            } => format!("not enough memory for a {width}×{height} {what} image"),
            Error::SceneText(message) => {
                format!("the scene could not be written as TOML: {message}")
            }
            Error::Panel {
                number,
                caption,
                key,
                message,
            } => {
                let mut text = format!("panel {number}");
                if !caption.is_empty() {
                    text += &format!(" (\"{caption}\")");
                }
                match key {
                    Some(key) => text + &format!(", key '{key}': {message}"),
                    None => text + &format!(": {message}"),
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
