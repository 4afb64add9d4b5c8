//! The library's layers, read from its source: the `use crate::…` paths between top-level
//! modules form no cycle, the scene data imports none of the stages, and `lib.rs` is a facade.
//! (docs/design.md draws the layers.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// What the library's top-level modules import from one another: module → (imported module →
/// the files that import it). `crate::Name` of a name `lib.rs` re-exports counts as the module it
/// comes from; a name defined in `lib.rs` itself counts as `crate` (the root).
fn import_graph() -> Graph {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let modules: BTreeSet<String> = files
        .iter()
        .filter_map(|f| top_module(&src, f))
        .filter(|m| m != "crate")
        .collect();
    let lib = strip_comments(&std::fs::read_to_string(src.join("lib.rs")).unwrap());
    let reexports = reexports(&lib);
    let mut graph = Graph::new();
    for file in &files {
        let Some(from) = top_module(&src, file) else {
            continue; // the binary
        };
        let rel = file.strip_prefix(&src).unwrap().display().to_string();
        if rel.ends_with("tests.rs") || rel.starts_with("tests/") {
            // A `#[cfg(test)] #[path = "…_tests.rs"] mod tests;`, or `src/tests/` (the stages'
            // tests, `#[cfg(test)] mod tests;` in lib.rs).
            continue;
        }
        let text = without_tests(&strip_comments(&std::fs::read_to_string(file).unwrap()));
        for name in crate_paths(&text) {
            let to = if modules.contains(&name) {
                name
            } else if let Some(module) = reexports.get(&name) {
                module.clone()
            } else {
                "crate".to_string()
            };
            if to != from {
                let edges = graph.entry(from.clone()).or_default();
                edges.entry(to).or_default().insert(rel.clone());
            }
        }
        graph.entry(from).or_default();
    }
    graph
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The library module a file belongs to (`scene` for `src/scene.rs` and `src/scene/light.rs`,
/// `crate` for `lib.rs`), or `None` for the binary (`main.rs`, `cli/`).
fn top_module(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next()?.as_os_str().to_str()?.to_string();
    match first.as_str() {
        "lib.rs" => Some("crate".into()),
        "main.rs" | "cli" => None,
        name => Some(name.trim_end_matches(".rs").to_string()),
    }
}

/// The source without `//` comments (doc comments and their intra-doc links are no imports) and
/// without the contents of string literals.
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for c in chars.by_ref() {
                    if c == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '"' => {
                out.push('"');
                while let Some(c) = chars.next() {
                    match c {
                        '\\' => {
                            chars.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
                out.push('"');
            }
            // A char literal such as '"' must not open a string; lifetimes pass through.
            '\'' => {
                out.push('\'');
                let rest: String = chars.clone().take(3).collect();
                if rest.starts_with('\\') || rest.chars().nth(1) == Some('\'') {
                    if rest.starts_with('\\') {
                        chars.next();
                        chars.next();
                    }
                    for c in chars.by_ref() {
                        if c == '\'' {
                            break;
                        }
                    }
                    out.push('\'');
                }
            }
            c => out.push(c),
        }
    }
    out
}

/// The source without its `#[cfg(test)] mod … { … }` blocks: unit tests may check a module
/// against a layer above it (the sphere's normals against its sample points); the layers are
/// those of the library that is built.
fn without_tests(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let mut after = rest[at + "#[cfg(test)]".len()..].trim_start();
        while after.starts_with("#[") {
            after = after[after.find(']').unwrap() + 1..].trim_start();
        }
        let item = after.strip_prefix("mod ").map(|m| {
            let end = m.find(['{', ';']).unwrap();
            if m.as_bytes()[end] == b';' {
                return &m[end + 1..];
            }
            let mut depth = 0;
            for (i, c) in m[end..].char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 1 => return &m[end + i + 1..],
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            ""
        });
        match item {
            Some(after_module) => rest = after_module,
            None => {
                // Another test-only item (a `use`, a function): it counts.
                out.push_str("#[cfg(test)]");
                rest = &rest[at + "#[cfg(test)]".len()..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// The first name after every `crate::` (each item of a `crate::{a, b::c}` group).
fn crate_paths(text: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("crate::") {
        let before = rest[..at].chars().next_back();
        rest = &rest[at + "crate::".len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // `$crate::` in a macro, or an identifier ending in "crate"
        }
        if let Some(group) = rest.strip_prefix('{') {
            names.extend(group_items(group));
        } else {
            names.push(identifier(rest));
        }
    }
    names
}

/// The first identifier of each comma-separated item of a `{…}` group (up to its closing brace).
fn group_items(group: &str) -> Vec<String> {
    let mut items = vec![identifier(group.trim_start())];
    let mut depth = 0;
    for (i, c) in group.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => items.push(identifier(group[i + 1..].trim_start())),
            _ => {}
        }
    }
    items.retain(|i| !i.is_empty() && i != "self");
    items
}

fn identifier(text: &str) -> String {
    text.chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect()
}

/// `pub use module::…::Name;` and `pub use module::{A, b::C};` in `lib.rs`: name → module.
fn reexports(lib: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for statement in lib.split(';') {
        let Some(path) = statement.trim().strip_prefix("pub use ") else {
            continue;
        };
        let module = identifier(path);
        let tail = &path[module.len()..];
        let names: Vec<&str> = match tail.find('{') {
            Some(open) => tail[open + 1..].trim_end_matches('}').split(',').collect(),
            None => vec![tail],
        };
        for name in names {
            let name = name.trim();
            let name = match name.split_once(" as ") {
                Some((_, alias)) => alias.trim(),
                None => name.rsplit("::").next().unwrap(),
            };
            if !name.is_empty() {
                map.insert(name.to_string(), module.clone());
            }
        }
    }
    map
}

type Graph = BTreeMap<String, BTreeMap<String, BTreeSet<String>>>;

/// The groups of modules that import each other, directly or around a loop (the strongly
/// connected components with more than one module), each with its edges and the files that make
/// them.
fn loops(graph: &Graph) -> Vec<String> {
    let nodes: Vec<&String> = graph.keys().collect();
    let index = |name: &str| nodes.iter().position(|n| n.as_str() == name);
    let n = nodes.len();
    // reach[i][j]: j can be reached from i (Warshall's transitive closure; a few dozen modules).
    let mut reach = vec![vec![false; n]; n];
    for (i, from) in nodes.iter().enumerate() {
        for to in graph[*from].keys() {
            if let Some(j) = index(to) {
                reach[i][j] = true;
            }
        }
    }
    for k in 0..n {
        let through = reach[k].clone();
        for row in reach.iter_mut().filter(|row| row[k]) {
            for (to, &via) in row.iter_mut().zip(&through) {
                *to |= via;
            }
        }
    }
    let mut seen = vec![false; n];
    let mut groups = Vec::new();
    for i in 0..n {
        if seen[i] || !reach[i][i] {
            continue;
        }
        let members: Vec<usize> = (0..n).filter(|&j| reach[i][j] && reach[j][i]).collect();
        let mut edges = Vec::new();
        for &a in &members {
            seen[a] = true;
            for (to, files) in &graph[nodes[a]] {
                if index(to).is_some_and(|b| members.contains(&b)) {
                    let files: Vec<_> = files.iter().cloned().collect();
                    edges.push(format!("  {} → {to} ({})", nodes[a], files.join(", ")));
                }
            }
        }
        groups.push(edges.join("\n"));
    }
    groups
}

#[test]
fn the_modules_import_each_other_without_a_cycle() {
    let graph = import_graph();
    // The reading itself is checked: these imports exist, so the graph is not empty by accident.
    assert!(graph["raster"].contains_key("scene"), "{graph:#?}");
    assert!(graph["figure"].contains_key("raster"), "{graph:#?}");
    let loops = loops(&graph);
    assert!(
        loops.is_empty(),
        "modules that import each other (around a loop):\n{}",
        loops.join("\n\n")
    );
}

#[test]
fn the_scene_data_imports_no_stage() {
    let graph = import_graph();
    let stages: Vec<_> = graph["scene"]
        .iter()
        .filter(|(module, _)| module.as_str() != "error")
        .map(|(module, files)| {
            format!(
                "{module} ({})",
                files.iter().cloned().collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    assert!(stages.is_empty(), "scene imports {}", stages.join(", "));
}

#[test]
fn lib_rs_is_a_facade_of_modules_and_reexports() {
    let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs");
    let lib = strip_comments(&std::fs::read_to_string(lib).unwrap());
    for word in [
        "fn ", "struct ", "enum ", "impl ", "trait ", "const ", "static ",
    ] {
        assert!(
            !lib.contains(word),
            "lib.rs defines something (`{word}`): it should only declare modules and re-export"
        );
    }
    let graph = import_graph();
    let importers: Vec<_> = graph
        .iter()
        .filter_map(|(module, edges)| {
            edges.get("crate").map(|files| {
                format!(
                    "{module} ({})",
                    files.iter().cloned().collect::<Vec<_>>().join(", ")
                )
            })
        })
        .collect();
    assert!(
        importers.is_empty(),
        "these use items defined in lib.rs rather than in a module: {}",
        importers.join(", ")
    );
}

#[test]
fn the_import_reader_sees_groups_aliases_and_reexports() {
    let text = strip_comments(
        "use crate::{a::B, c, d::{e, f}};\n// crate::commented\nlet s = \"crate::quoted\";\n\
         let c = '\"'; let q = '\\''; x = crate::g::h::<'a>(crate::Error);",
    );
    assert_eq!(crate_paths(&text), ["a", "c", "d", "g", "Error"]);
    let text = "use crate::a;\n#[cfg(test)]\nmod tests {\n    use crate::b;\n    fn f() { crate::c(); }\n}\n\
                #[cfg(test)]\n#[path = \"x.rs\"]\nmod more;\nuse crate::d;\n#[cfg(test)]\nuse crate::e;";
    assert_eq!(crate_paths(&without_tests(text)), ["a", "d", "e"]);
    let lib = "pub use error::Error;\npub use scene::{Camera, view::View as Viewpoint};";
    let map = reexports(lib);
    assert_eq!(map["Error"], "error");
    assert_eq!(map["Camera"], "scene");
    assert_eq!(map["Viewpoint"], "scene");
}
