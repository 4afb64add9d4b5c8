//! `phong-figures`: parse the flags, run the subcommand, report errors. Nothing else.

mod cli;

use std::process::ExitCode;

use clap::error::{ContextKind, ContextValue};
use clap::{CommandFactory, FromArgMatches};

fn main() -> ExitCode {
    // SIGINT, SIGTERM, SIGHUP: delete the temporaries of a write in progress (targets keep
    // their old content), then exit as interrupted.
    // A long-running subcommand (`serve`) registers its own stop instead of the exit.
    let _ = ctrlc::set_handler(|| {
        phong_figures::output::remove_temporaries();
        match cli::ON_INTERRUPT.get() {
            Some(stop) => stop(),
            None => std::process::exit(130),
        }
    });
    let parsed = cli::Cli::command()
        .try_get_matches()
        .and_then(|m| cli::Cli::from_arg_matches(&m).map(|args| (args, m)));
    let (args, matches) = match parsed {
        Ok(parsed) => parsed,
        Err(e) if !e.use_stderr() => e.exit(), // --help and --version
        Err(e) if e.kind() == clap::error::ErrorKind::InvalidUtf8 => {
            eprintln!("error: {}", non_utf8_message());
            return ExitCode::from(2);
        }
        Err(e) => {
            // clap's whole message: the error, the usage line, the possible values or "a similar
            // argument exists", and the pointer to --help. Usage errors exit with status 2.
            let mut rendered = e.render().to_string();
            // A value with a newline in it would break the error line: show it escaped.
            if let Some(ContextValue::String(value)) = e.get(ContextKind::InvalidValue)
                && value.chars().any(char::is_control)
            {
                rendered = rendered.replace(value.as_str(), &value.escape_debug().to_string());
            }
            eprint!("{rendered}");
            return ExitCode::from(2);
        }
    };
    match cli::run(args, &matches) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// Names the flag whose value is not UTF-8 (clap's own message names none).
fn non_utf8_message() -> String {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let Some(k) = args.iter().position(|a| a.to_str().is_none()) else {
        return "an argument is not valid UTF-8".to_string();
    };
    let lossy = args[k].to_string_lossy();
    let flag = match lossy.split_once('=') {
        Some((flag, _)) if lossy.starts_with("--") => flag.to_string(),
        _ => args
            .get(k.wrapping_sub(1))
            .and_then(|a| a.to_str())
            .filter(|a| a.starts_with('-'))
            .unwrap_or("an argument")
            .to_string(),
    };
    format!(
        "invalid value '{}' for {flag}: not valid UTF-8 text",
        lossy.escape_debug()
    )
}
