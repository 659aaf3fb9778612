//! The `minirt` command: turns the command line into library calls, prints
//! what the library returns, and chooses the exit status. All the work is in
//! the `minirt` library.

mod args;
mod check;
mod exit;
mod frame_names;
mod gif_output;
// `load::load_scene` serves only the window: unused without the `view` feature.
#[cfg_attr(not(feature = "view"), allow(dead_code))]
mod load;
mod lsp_cmd;
mod orbit_cmd;
mod output;
mod picture;
mod progress_bar;
mod render_cmd;
mod report;
mod settings;
mod view_cmd;
#[cfg(feature = "view")]
mod view_window;
mod window_support;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;
use window_support::WindowSupport;

fn main() -> ExitCode {
    let words: Vec<_> = std::env::args_os().collect();
    if let Some((typed, command)) = args::misspelt_command(&words) {
        let message = format!("error: unknown command '{typed}'; did you mean '{command}'?");
        return exit::Failure::new(exit::USAGE, message).report();
    }
    let (args, choice) = args::with_default_command(words, WindowSupport::here());
    let cli = Cli::parse_from(args);
    let result = match &cli.command {
        Command::Check(args) => check::run(args),
        Command::Render(args) => {
            // Only worth saying when there is a scene to render: a missing
            // file gets its error alone.
            if let Some(note) = choice.note().filter(|_| !args.quiet && args.scene.scene.is_file()) {
                eprintln!("{note}");
            }
            render_cmd::run(args)
        }
        Command::View(args) => view_cmd::run(args),
        Command::Lsp(_) => lsp_cmd::run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}
