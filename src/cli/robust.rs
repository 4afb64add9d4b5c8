//! What the fuzz targets (`fuzz/`) assert for any input, shared with their smoke test here (a
//! normal `cargo test` that feeds the seed corpus and a fixed-seed set of mutations of it):
//! never a panic; every error is one line; a scene file that is accepted validates, and its
//! `--print-scene` reads back to the same scene.

use clap::{CommandFactory, FromArgMatches};
use phong_figures::Error;
use phong_figures::Light;
use phong_figures::figure::sweep::{self, MAX_VALUES};

use super::config::{Config, Flags, parse_sweep};
use super::{Cli, Command};

/// The subcommands that read scene files.
const SUBCOMMANDS: [&str; 4] = ["render", "compare", "terms", "sweep"];

/// Panics unless `e`, as printed, is one line and a user's error (not an encoder's).
fn one_line(e: &Error, input: &dyn std::fmt::Debug) {
    let text = e.to_string();
    assert!(
        !text.contains('\n') && !text.contains('\r'),
        "not one line for {input:?}: {text:?}"
    );
    assert!(
        !matches!(e, Error::Encode(_) | Error::SceneText(_)),
        "{input:?}: {text}"
    );
}

/// The scene `path` gives subcommand `sub`, as `Config::build` makes it.
fn build(sub: &str, path: &std::path::Path) -> Result<Config, Error> {
    let argv = [
        "phong-figures".as_ref(),
        sub.as_ref(),
        "--scene".as_ref(),
        path.as_os_str(),
    ];
    let matches = Cli::command()
        .try_get_matches_from(argv)
        .expect("the flags themselves parse");
    let cli = Cli::from_arg_matches(&matches).expect("matches convert");
    let sub = matches.subcommand().expect("a subcommand").1;
    match &cli.command {
        Command::Render(a) => Config::build(Flags {
            scene: &a.scene,
            overlays: &a.overlays,
            layout: None,
            run: &a.run,
            sweep: None,
            matches: sub,
        }),
        Command::Compare(a) => Config::build(a.figure.flags(None, sub)),
        Command::Terms(a) => Config::build(a.figure.flags(None, sub)),
        Command::Sweep(a) => Config::build(a.figure.flags(a.sweep.as_deref(), sub)),
        _ => unreachable!("only figure subcommands read scene files"),
    }
}

/// A scene file's bytes, read by every figure subcommand.
pub fn scene_file(bytes: &[u8]) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, bytes).expect("written");
    for sub in SUBCOMMANDS {
        match build(sub, &path) {
            Err(e) => one_line(&e, &String::from_utf8_lossy(bytes)),
            Ok(config) => {
                let input = String::from_utf8_lossy(bytes);
                assert!(
                    config.scene.validate().is_ok(),
                    "{sub} accepted a scene that does not validate: {input:?}"
                );
                let printed = toml::to_string(&config.to_file()).expect("prints");
                let again = dir.path().join("printed.toml");
                std::fs::write(&again, &printed).expect("written");
                let back = build(sub, &again).unwrap_or_else(|e| {
                    panic!("{sub}: the printed scene of {input:?} is refused: {e}\n{printed}")
                });
                assert_eq!(
                    toml::to_string(&back.to_file()).expect("prints"),
                    printed,
                    "{sub}: the printed scene of {input:?} does not read back the same"
                );
            }
        }
    }
}

/// A `--light` value.
pub fn light(text: &str) {
    let refused = |m: String| one_line(&Error::invalid("light", text, m), &text);
    match text.parse::<Light>() {
        Err(m) => refused(m),
        Ok(light) => match light.validate() {
            Err(m) => refused(m),
            Ok(()) => {
                let shown = light.to_string();
                let back: Light = shown.parse().unwrap_or_else(|m| {
                    panic!("{text:?} shows as {shown:?}, which is refused: {m}")
                });
                assert!(back.validate().is_ok(), "{shown:?} reads back invalid");
            }
        },
    }
}

/// A sweep's value list (`--shininess`) and `--sweep PARAM=VALUES`.
pub fn sweep_values(text: &str) {
    let bounded = |values: &[f32]| {
        assert!(
            (1..=MAX_VALUES).contains(&values.len()) && values.iter().all(|v| v.is_finite()),
            "{text:?} gave {} values: {values:?}",
            values.len()
        );
    };
    match sweep::parse_values(text) {
        Ok(values) => bounded(&values),
        Err(m) => one_line(&Error::invalid("shininess", text, m), &text),
    }
    match parse_sweep(text) {
        Ok((_, values)) => bounded(&values),
        Err(m) => one_line(&Error::invalid("sweep", text, m), &text),
    }
}

/// A `--panel` value, over the default `compare` figure: refused in one line, or a panel whose
/// scene validates or is refused in one line before any work (as `compare` checks it).
pub fn panel(text: &str) {
    let matches = Cli::command()
        .try_get_matches_from(["phong-figures", "compare"])
        .expect("the flags themselves parse");
    let cli = Cli::from_arg_matches(&matches).expect("matches convert");
    let sub = matches.subcommand().expect("a subcommand").1;
    let Command::Compare(args) = &cli.command else {
        unreachable!("invariant broken: parsed as compare")
    };
    match super::compare::parse_panel(text) {
        Err(e) => one_line(&e, &text),
        Ok(keys) => match Config::build_over(args.figure.flags(None, sub), Some(&keys)) {
            Err(e) => one_line(&e, &text),
            Ok(own) => {
                for checked in [
                    own.scene.validate(),
                    phong_figures::figure::check_truthful(&own.scene),
                ] {
                    if let Err(e) = checked {
                        one_line(&e, &text);
                    }
                }
            }
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The seed corpus of one fuzz target (`fuzz/corpus/NAME/`).
    fn corpus(name: &str) -> Vec<Vec<u8>> {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fuzz/corpus")
            .join(name);
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        files.iter().map(|p| std::fs::read(p).unwrap()).collect()
    }

    /// A fixed-seed set of mutations of `seeds`: bytes flipped, inserted from the syntax's
    /// alphabet, deleted, lines repeated; the same inputs on every run.
    fn mutations(seeds: &[Vec<u8>], per_seed: usize) -> Vec<Vec<u8>> {
        const ALPHABET: &[u8] = b"[]{},=:.\"'-+0123456789eE \n\r\t#xnaiNfy\x0b\xff";
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut out = Vec::new();
        for seed in seeds {
            for _ in 0..per_seed {
                let mut v = seed.clone();
                for _ in 0..1 + next() % 4 {
                    let at = if v.is_empty() {
                        0
                    } else {
                        (next() % v.len() as u64) as usize
                    };
                    match next() % 5 {
                        0 if !v.is_empty() => {
                            v[at] = ALPHABET[(next() % ALPHABET.len() as u64) as usize]
                        }
                        1 => v.insert(at, ALPHABET[(next() % ALPHABET.len() as u64) as usize]),
                        2 if !v.is_empty() => {
                            let end = (at + 1 + (next() % 8) as usize).min(v.len());
                            v.drain(at..end);
                        }
                        3 => {
                            let line: Vec<u8> = v[at..]
                                .iter()
                                .take_while(|&&b| b != b'\n')
                                .copied()
                                .collect();
                            v.splice(at..at, line.into_iter().chain([b'\n']));
                        }
                        _ => v.extend_from_slice(&ALPHABET[..(next() % 12) as usize]),
                    }
                }
                out.push(v);
            }
        }
        out
    }

    #[test]
    fn scene_files_from_the_corpus_and_mutations_hold_the_properties() {
        let seeds = corpus("scene_file");
        assert!(
            seeds.len() >= 10,
            "the corpus has only {} scenes",
            seeds.len()
        );
        for input in seeds.iter().chain(&mutations(&seeds, 12)) {
            scene_file(input);
        }
    }

    #[test]
    fn lights_from_the_corpus_and_mutations_hold_the_properties() {
        let seeds = corpus("light");
        for input in seeds.iter().chain(&mutations(&seeds, 200)) {
            light(&String::from_utf8_lossy(input));
        }
    }

    #[test]
    fn panels_from_the_corpus_and_mutations_hold_the_properties() {
        let seeds = corpus("panel");
        assert!(
            seeds.len() >= 5,
            "the corpus has only {} panels",
            seeds.len()
        );
        for input in seeds.iter().chain(&mutations(&seeds, 100)) {
            panel(&String::from_utf8_lossy(input));
        }
    }

    #[test]
    fn sweeps_from_the_corpus_and_mutations_hold_the_properties() {
        let seeds = corpus("sweep");
        for input in seeds.iter().chain(&mutations(&seeds, 200)) {
            sweep_values(&String::from_utf8_lossy(input));
        }
    }
}
