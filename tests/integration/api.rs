//! The public API is the curated list in docs/design.md ("The public API"): `lib.rs` declares
//! exactly those public modules and re-exports exactly those names, every other module is
//! private, and the `bench` feature opens only the documented stage modules. A module made
//! `pub` again, or a new `pub use`, fails here until the design's list says so on purpose.

use std::collections::BTreeSet;
use std::path::Path;

/// What `lib.rs` makes public: its public modules, the names it re-exports, what only the
/// `bench` feature makes public, and its private modules.
#[derive(Debug, Default)]
struct Api {
    modules: BTreeSet<String>,
    names: BTreeSet<String>,
    bench: BTreeSet<String>,
    private: BTreeSet<String>,
}

fn lib_api() -> Api {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = std::fs::read_to_string(root.join("src/lib.rs")).unwrap();
    // Items, one per statement, each with the attributes before it.
    let code: String = lib
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n");
    let mut api = Api::default();
    let mut attrs: Vec<String> = Vec::new();
    let mut rest = code.as_str();
    loop {
        rest = rest.trim_start();
        if rest.is_empty() {
            break;
        }
        if let Some(inner) = rest.strip_prefix("#![") {
            rest = &inner[inner.find(']').unwrap() + 1..];
            continue;
        }
        if let Some(attr) = rest.strip_prefix("#[") {
            let end = attr.find(']').unwrap();
            attrs.push(attr[..end].replace(' ', ""));
            rest = &attr[end + 1..];
            continue;
        }
        let end = rest
            .find(';')
            .expect("lib.rs holds only `mod` and `use` items");
        let item = rest[..end].split_whitespace().collect::<Vec<_>>().join(" ");
        rest = &rest[end + 1..];
        let cfg = std::mem::take(&mut attrs);
        let (test_only, bench_only) = (
            cfg.iter().any(|a| a == "cfg(test)"),
            cfg.iter().any(|a| a == "cfg(feature=\"bench\")"),
        );
        if test_only {
            continue;
        }
        if let Some(name) = item.strip_prefix("pub mod ") {
            if bench_only {
                api.bench.insert(name.to_string());
            } else {
                api.modules.insert(name.to_string());
            }
        } else if let Some(name) = item.strip_prefix("mod ") {
            // With `cfg(not(feature = "bench"))` too: private unless the bench feature is on.
            api.private.insert(name.to_string());
        } else if let Some(path) = item.strip_prefix("pub use ") {
            let set = if bench_only {
                &mut api.bench
            } else {
                &mut api.names
            };
            for name in reexported_names(path) {
                set.insert(name);
            }
        } else {
            panic!("lib.rs holds something other than `mod` and `use`: {item}");
        }
    }
    api
}

/// The names a `use` path brings in: `a::{b, c as d, e::f}` → b, d, f.
fn reexported_names(path: &str) -> Vec<String> {
    let last = |p: &str| match p.split_once(" as ") {
        Some((_, alias)) => alias.trim().to_string(),
        None => p.rsplit("::").next().unwrap().trim().to_string(),
    };
    match path.split_once('{') {
        Some((_, list)) => list
            .trim_end_matches('}')
            .split(',')
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .map(last)
            .collect(),
        None => vec![last(path)],
    }
}

/// The lists in docs/design.md's "The public API" section: its first `text` block, lines
/// `modules: …`, `names: …`, `bench: …`.
fn documented() -> (BTreeSet<String>, BTreeSet<String>, BTreeSet<String>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let design = std::fs::read_to_string(root.join("docs/design.md")).unwrap();
    let section = &design[design.find("## The public API").expect("the section")..];
    let block = &section[section.find("```text").unwrap() + 7..];
    let block = &block[..block.find("```").unwrap()];
    let mut lists: [BTreeSet<String>; 3] = Default::default();
    let mut current = None;
    for line in block.lines() {
        let words = match line.split_once(':') {
            Some((key, words)) if !key.starts_with(' ') => {
                current = ["modules", "names", "bench"]
                    .iter()
                    .position(|k| *k == key.trim());
                words
            }
            _ => line,
        };
        if let Some(k) = current {
            lists[k].extend(words.split_whitespace().map(String::from));
        }
    }
    let [modules, names, bench] = lists;
    (modules, names, bench)
}

#[test]
fn the_public_api_is_the_documented_one() {
    let api = lib_api();
    let (modules, names, bench) = documented();
    assert_eq!(
        api.modules, modules,
        "public modules (lib.rs vs docs/design.md)"
    );
    assert_eq!(
        api.names, names,
        "re-exported names (lib.rs vs docs/design.md)"
    );
    assert_eq!(
        api.bench, bench,
        "the bench feature's (lib.rs vs docs/design.md)"
    );
}

#[test]
fn every_other_module_of_the_library_is_private() {
    let api = lib_api();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    // Every top-level module of the library (files and folders of src/, less the binary's).
    let mut all = BTreeSet::new();
    for entry in std::fs::read_dir(&src).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        let name = name.trim_end_matches(".rs").to_string();
        if !["lib", "main", "cli", "tests"].contains(&name.as_str()) {
            all.insert(name);
        }
    }
    let declared: BTreeSet<String> = api.modules.union(&api.private).cloned().collect();
    assert_eq!(declared, all, "lib.rs declares every module once");
    for stage in [
        "raster", "oblique", "pipeline", "shading", "object", "solid", "geometry",
    ] {
        assert!(api.private.contains(stage), "{stage} is private");
    }
    assert!(api.modules.is_disjoint(&api.private));
}
