//! `GET /params`: every parameter a request may set, read from the clap declarations of
//! `compare` (a superset of `render`'s), so a flag added later shows on the page by itself.
//!
//! Each entry has the flag's name, help, default, allowed words and a `kind` the page picks
//! a control by: `switch` (a checkbox), `choice` (a select, or checkboxes when `list`),
//! `number` (a slider where [`slider`] knows a sensible range, a number box otherwise),
//! or `text`; `list` values are comma-separated, `repeat` ones are given once per value.

use clap::{Arg, CommandFactory};

use super::Limits;
use crate::cli::Cli;

/// The JSON document `/params` serves.
pub fn json(limits: &Limits) -> String {
    let command = Cli::command();
    let render: Vec<&str> = command
        .find_subcommand("render")
        .expect("invariant broken: render is a subcommand")
        .get_arguments()
        .filter_map(Arg::get_long)
        .collect();
    let compare = command
        .find_subcommand("compare")
        .expect("invariant broken: compare is a subcommand");
    let entries: Vec<String> = compare
        .get_arguments()
        .filter(|a| !a.is_hide_set() && a.get_long().is_some())
        .filter(|a| !super::query::refused(a.get_long().unwrap_or_default()))
        .map(|a| {
            entry(
                a,
                render.contains(&a.get_long().unwrap_or_default()),
                limits,
            )
        })
        .collect();
    format!(
        "{{\"max_size\":{},\"max_vertices\":{},\"params\":[\n{}\n]}}\n",
        limits.max_size,
        limits.max_vertices,
        entries.join(",\n")
    )
}

/// One parameter as a JSON object.
fn entry(arg: &Arg, render: bool, limits: &Limits) -> String {
    let name = arg.get_long().unwrap_or_default();
    let help = arg
        .get_help()
        .or(arg.get_long_help())
        .map(|h| h.to_string())
        .unwrap_or_default();
    let default: Vec<String> = arg
        .get_default_values()
        .iter()
        .map(|v| v.to_string_lossy().into_owned())
        .collect();
    // The page opens on one Phong panel, quick to follow while the light is dragged; compare's
    // own default (flat,gouraud,phong) is a tick away.
    let default = if name == "shading" {
        "phong".to_string()
    } else {
        default.join(",")
    };
    let switch = !arg.get_action().takes_values();
    let words: Vec<String> = if switch {
        Vec::new()
    } else {
        arg.get_possible_values()
            .iter()
            .filter(|p| !p.is_hide_set())
            .map(|p| {
                let help = p.get_help().map(|h| h.to_string()).unwrap_or_default();
                format!(
                    "{{\"name\":{},\"help\":{}}}",
                    quote(p.get_name()),
                    quote(&help)
                )
            })
            .collect()
    };
    let list = arg.get_value_delimiter().is_some();
    let repeat = !list && matches!(arg.get_action(), clap::ArgAction::Append);
    let range = slider(name, limits);
    let kind = if switch {
        "switch"
    } else if !words.is_empty() {
        "choice"
    } else if default.parse::<f64>().is_ok() || range.is_some() {
        "number"
    } else {
        "text"
    };
    let range = range.map_or_else(String::new, |(min, max, step, log)| {
        format!(",\"min\":{min},\"max\":{max},\"step\":{step},\"log\":{log}")
    });
    let value_name = arg
        .get_value_names()
        .and_then(|v| v.first())
        .map_or(String::new(), |v| v.to_string());
    format!(
        "{{\"name\":{},\"kind\":\"{kind}\",\"list\":{list},\"repeat\":{repeat},\"render\":{render},\"default\":{},\"value_name\":{},\"help\":{},\"values\":[{}]{range}}}",
        quote(name),
        quote(&default),
        quote(&value_name),
        quote(&help),
        words.join(",")
    )
}

/// The slider range of a number the page shows as a slider: (min, max, step, logarithmic).
/// Only the page's presentation: the allowed values are still checked by the command line.
fn slider(name: &str, limits: &Limits) -> Option<(f64, f64, f64, bool)> {
    Some(match name {
        "size" => (64.0, limits.max_size as f64, 16.0, false),
        "vertices" => (5.0, limits.max_vertices as f64, 1.0, true),
        "ambient" | "diffuse" | "specular" => (0.0, 1.0, 0.01, false),
        "shininess" => (1.0, 1024.0, 1.0, true),
        "dpi" => (72.0, 600.0, 1.0, false),
        "area-samples" => (1.0, 64.0, 1.0, false),
        "sun-azimuth" | "azimuth" => (0.0, 360.0, 1.0, false),
        "sun-altitude" | "elevation" => (1.0, 90.0, 1.0, false),
        "columns" => (0.0, 8.0, 1.0, false),
        "caption-pt" => (4.0, 24.0, 0.5, false),
        "terrain-seed" => (0.0, 100.0, 1.0, false),
        _ => return None,
    })
}

/// `text` as a JSON string.
fn quote(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits() -> Limits {
        Limits {
            max_size: 2048,
            max_vertices: 102_400,
            hosts: Vec::new(),
        }
    }

    #[test]
    fn every_scene_flag_is_listed_and_no_file_flag() {
        let json = json(&limits());
        for name in [
            "shading",
            "shininess",
            "light-dir",
            "wireframe",
            "columns",
            "tone",
        ] {
            assert!(
                json.contains(&format!("\"name\":\"{name}\"")),
                "{name} missing"
            );
        }
        for name in ["scene", "output", "print-scene"] {
            assert!(
                !json.contains(&format!("\"name\":\"{name}\"")),
                "{name} listed"
            );
        }
        assert!(json.contains("\"name\":\"analytic\""));
        // Every flag of compare is there (none is listed by hand), but the refused ones.
        let command = Cli::command();
        let compare = command.find_subcommand("compare").unwrap();
        for arg in compare.get_arguments().filter_map(Arg::get_long) {
            let listed = json.contains(&format!("{{\"name\":\"{arg}\""));
            assert_eq!(listed, !super::super::query::refused(arg), "{arg}");
        }
        assert_eq!(quote("a\"b\\\n"), r#""a\"b\\\n""#);
    }
}
