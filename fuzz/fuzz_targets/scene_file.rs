//! Fuzz target: the properties of `src/cli/robust.rs` (no panic, one-line errors, accepted
//! means valid) for any input.
#![no_main]

#[allow(dead_code, unused_imports)]
#[path = "../../src/cli/mod.rs"]
mod cli;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    cli::robust::scene_file(data);
});
