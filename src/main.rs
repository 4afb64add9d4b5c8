//! `phong-figures`: parse the flags, build the scene, render, write the PNG. Nothing else.

mod cli;

use std::process::ExitCode;

use clap::Parser;
use cli::{Cli, Command};
use phong_figures::{Error, output};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help and --version
        Err(e) => {
            // clap's first line names the flag, the value and what is allowed.
            let rendered = e.render().to_string();
            eprintln!(
                "{}",
                rendered
                    .lines()
                    .next()
                    .unwrap_or("error: invalid arguments")
            );
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn run(cli: Cli) -> Result<(), Error> {
    match cli.command {
        Command::Render(args) => {
            let scene = args.scene.to_scene();
            scene.validate()?;
            output::check_writable(&args.output)?;
            let pixmap = phong_figures::render(&scene)?;
            let png = output::encode_png(&pixmap, scene.dpi, args.scene.png.into())?;
            output::write_atomic(&args.output, &png)
        }
    }
}
