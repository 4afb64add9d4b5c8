//! The README's gallery commands work as written: each row's `phong-figures …` command is run in
//! an empty directory (as a shell would run it, quotes and all), and where the row says "same"
//! the file it writes equals the picture in `output/` byte for byte.

use std::path::Path;

/// One gallery row's command and what the row promises of it.
#[derive(Debug)]
struct Row {
    command: String,
    /// "same": the command's output file equals `output/<name>` byte for byte.
    same: bool,
    /// "measures": the command times the machine (tradeoff), so its output is not comparable and
    /// it is too slow for a test; it is only parsed.
    measures: bool,
}

/// The gallery table's rows whose command cell starts with a `phong-figures` command.
fn gallery_rows(readme: &str) -> Vec<Row> {
    let gallery = readme
        .split("## Gallery")
        .nth(1)
        .expect("the README has a Gallery section");
    let gallery = gallery.split("\n## ").next().unwrap();
    gallery
        .lines()
        .filter(|line| line.starts_with("| "))
        .filter_map(|line| {
            // The last cell: the command in backticks, then a note in parentheses.
            let cell = line.trim_end_matches('|').rsplit(" | ").next()?.trim();
            let rest = cell.strip_prefix("`phong-figures ")?;
            let (command, note) = rest.split_once('`')?;
            Some(Row {
                // A `|` inside a table cell is written `\|`.
                command: format!("phong-figures {}", command.replace("\\|", "|")),
                same: note.trim_start().starts_with("(same"),
                measures: note.trim_start().starts_with("(measures"),
            })
        })
        .collect()
}

/// The `-o` path a command writes, if it names one.
fn output_of(command: &str) -> Option<&str> {
    let mut words = command.split_whitespace();
    while let Some(word) = words.next() {
        if word == "-o" {
            return words.next();
        }
    }
    None
}

#[test]
fn every_gallery_command_runs_and_the_same_ones_write_the_pictures_in_output() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let rows = gallery_rows(&readme);
    assert!(
        rows.len() >= 20,
        "found only {} gallery commands: has the table's format changed?",
        rows.len()
    );
    let binary = assert_cmd::cargo::cargo_bin("phong-figures");
    let path = format!(
        "{}:{}",
        binary.parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut failures = Vec::new();
    let mut compared = 0;
    for row in rows.iter().filter(|row| !row.measures) {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("output")).unwrap();
        let done = std::process::Command::new("sh")
            .arg("-c")
            .arg(&row.command)
            .current_dir(dir.path())
            .env("PATH", &path)
            .output()
            .unwrap();
        if !done.status.success() {
            failures.push(format!(
                "{}\n  failed: {}",
                row.command,
                String::from_utf8_lossy(&done.stderr).trim()
            ));
            continue;
        }
        if row.same {
            let Some(out) = output_of(&row.command) else {
                failures.push(format!("{}\n  says \"same\" but names no -o", row.command));
                continue;
            };
            let written = std::fs::read(dir.path().join(out)).unwrap();
            let shown = std::fs::read(root.join(out)).unwrap();
            compared += 1;
            if written != shown {
                failures.push(format!(
                    "{}\n  writes other bytes than {out} (regenerate it, or fix the command)",
                    row.command
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        compared >= 15,
        "only {compared} rows compared byte for byte"
    );
}

#[test]
fn the_gallery_parser_reads_a_row_with_quotes_pipes_and_its_note() {
    let readme = "## Gallery\n\n| a | b | c |\n| --- | --- | --- |\n\
        | ![](output/x.png) | x | `phong-figures compare --shading flat\\|phong --panel 'caption=A; b=c' -o output/x.png` (same; `x`) |\n\
        | ![](output/y.png) | y | `phong-figures tradeoff --plot output/y.png` (measures) |\n\
        | ![](output/z.png) | z | the command above with `--title \"Z\"` |\n\n## Next\n| ![](q) | q | `phong-figures render` |\n";
    let rows = gallery_rows(readme);
    assert_eq!(rows.len(), 2, "{rows:?}");
    assert_eq!(
        rows[0].command,
        "phong-figures compare --shading flat|phong --panel 'caption=A; b=c' -o output/x.png"
    );
    assert!(rows[0].same && !rows[0].measures);
    assert!(rows[1].measures && !rows[1].same);
    assert_eq!(output_of(&rows[0].command), Some("output/x.png"));
}
