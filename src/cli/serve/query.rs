//! A query (`shading=flat,phong&shininess=64`) as the argv of the command that draws it.
//!
//! Each key is a flag's long name (which is also its scene-file key); the value goes after `=`
//! in one argv item (`--shininess=64`), so no value can become a flag. Keys that name files or
//! change what the process does (`scene`, `output`, `print-scene`, `threads`, `help`) are
//! refused: a request can only describe a scene.

use clap::CommandFactory;

use crate::cli::Cli;

/// Flags a request may not give: they read or write files, or are not about the scene.
const REFUSED: [&str; 7] = [
    "scene",
    "output",
    "print-scene",
    "threads",
    "help",
    "version",
    "sweep",
];

/// Whether a request may not give `--key`.
pub fn refused(key: &str) -> bool {
    REFUSED.contains(&key)
}

/// Keys whose value, when it holds a comma, makes the figure a comparison.
const LISTS: [&str; 3] = ["shading", "specular-model", "normal-transform"];

/// The figure a query asks for: the subcommand and its flags.
#[derive(Clone, Debug, PartialEq)]
pub struct Invocation {
    /// `render` or `compare`.
    pub subcommand: &'static str,
    /// The flags, `--key=value` or `--flag`, in the query's order.
    pub flags: Vec<String>,
}

impl Invocation {
    /// The argv clap parses (program name first).
    pub fn argv(&self) -> Vec<String> {
        let mut argv = vec!["phong-figures".to_string(), self.subcommand.to_string()];
        argv.extend(self.flags.iter().cloned());
        argv
    }

    /// The command line that writes the same bytes to `output`, quoted for a POSIX shell.
    pub fn command_line(&self, output: &str) -> String {
        let mut words = vec!["phong-figures".to_string(), self.subcommand.to_string()];
        words.extend(self.flags.iter().map(|f| shell_quote(f)));
        words.push("-o".into());
        words.push(shell_quote(output));
        words.join(" ")
    }
}

/// Reads a query string into the invocation that draws it, or the one-line refusal.
pub fn parse(query: &str) -> Result<Invocation, String> {
    let pairs = pairs(query)?;
    let command = Cli::command();
    let longs = |name: &str| -> Vec<String> {
        let sub = command
            .find_subcommand(name)
            .expect("invariant broken: render and compare are subcommands");
        sub.get_arguments()
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect()
    };
    let (render, compare) = (longs("render"), longs("compare"));
    let mut flags = Vec::new();
    let mut needs_compare = false;
    for (key, value) in pairs {
        let plain = !key.is_empty()
            && key
                .bytes()
                .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-');
        if !plain || REFUSED.contains(&key.as_str()) {
            return Err(format!(
                "error: parameter '{key}' is not accepted here (no files, no process flags); see /params"
            ));
        }
        if !compare.contains(&key) {
            return Err(format!(
                "error: unknown parameter '{key}'; the parameters are listed at /params"
            ));
        }
        needs_compare |=
            !render.contains(&key) || (LISTS.contains(&key.as_str()) && value.contains(','));
        if is_switch(&key) {
            match value.as_str() {
                "true" | "1" | "on" | "" => flags.push(format!("--{key}")),
                "false" | "0" | "off" => {}
                other => {
                    return Err(format!(
                        "error: invalid value '{other}' for --{key}: true or false"
                    ));
                }
            }
        } else {
            flags.push(format!("--{key}={value}"));
        }
    }
    Ok(Invocation {
        subcommand: if needs_compare { "compare" } else { "render" },
        flags,
    })
}

/// Whether `--key` takes no value (`--wireframe`).
fn is_switch(key: &str) -> bool {
    let command = Cli::command();
    command
        .find_subcommand("compare")
        .and_then(|sub| sub.get_arguments().find(|a| a.get_long() == Some(key)))
        .is_some_and(|a| !a.get_action().takes_values())
}

/// The decoded `key=value` pairs of a query, in order.
fn pairs(query: &str) -> Result<Vec<(String, String)>, String> {
    query
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|pair| {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            Ok((decode(key)?, decode(value)?))
        })
        .collect()
}

/// Percent-decoding, `+` as a space; refuses what is not UTF-8.
fn decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex = bytes
                    .get(i + 1..i + 3)
                    .and_then(|h| std::str::from_utf8(h).ok())
                    .and_then(|h| u8::from_str_radix(h, 16).ok())
                    .ok_or_else(|| format!("error: bad percent-escape in '{text}'"))?;
                out.push(hex);
                i += 2;
            }
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8(out).map_err(|_| format!("error: '{text}' is not UTF-8"))
}

/// `word` as a POSIX shell word: bare if it is only safe characters, else in single quotes.
fn shell_quote(word: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_=.,:/+@%".contains(c);
    if !word.is_empty() && word.chars().all(safe) {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_become_flags_and_lists_make_a_comparison() {
        let one = parse("shading=flat&shininess=64&wireframe=true&linear=false").unwrap();
        assert_eq!(one.subcommand, "render");
        assert_eq!(
            one.flags,
            ["--shading=flat", "--shininess=64", "--wireframe"]
        );
        let many = parse("shading=flat%2Cphong&light-dir=-1,-1,-1").unwrap();
        assert_eq!(many.subcommand, "compare");
        assert_eq!(many.flags, ["--shading=flat,phong", "--light-dir=-1,-1,-1"]);
        assert_eq!(parse("columns=2").unwrap().subcommand, "compare");
        assert_eq!(
            many.command_line("figure.png"),
            "phong-figures compare --shading=flat,phong --light-dir=-1,-1,-1 -o figure.png"
        );
    }

    #[test]
    fn files_process_flags_and_odd_keys_are_refused() {
        for bad in [
            "scene=/etc/passwd",
            "output=x.png",
            "print-scene=true",
            "threads=1",
            "help=",
            "scene%3D%2Fetc%2Fpasswd=1",
            "Size=64",
            "o=x.png",
        ] {
            let err = parse(bad).unwrap_err();
            assert!(err.starts_with("error: "), "{bad}: {err}");
        }
        assert!(
            parse("wireframe=maybe")
                .unwrap_err()
                .contains("--wireframe")
        );
        assert!(parse("size=%ZZ").is_err());
    }

    #[test]
    fn shell_words_are_quoted_only_when_needed() {
        assert_eq!(shell_quote("--size=64"), "--size=64");
        assert_eq!(
            shell_quote("--light=point:pos=1,2,3"),
            "--light=point:pos=1,2,3"
        );
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert_eq!(shell_quote("a b"), "'a b'");
    }
}
