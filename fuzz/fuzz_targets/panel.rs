//! Fuzz target: the properties of `src/cli/robust.rs` (no panic, one-line errors, accepted
//! means valid or refused before any work) for any `--panel` value.
#![no_main]

#[allow(dead_code, unused_imports)]
#[path = "../../src/cli/mod.rs"]
mod cli;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    cli::robust::panel(&String::from_utf8_lossy(data));
});
