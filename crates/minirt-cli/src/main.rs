//! The `minirt` command: turns the command line into library calls, prints
//! what the library returns, and chooses the exit status. All the work is in
//! the `minirt` library.

mod args;
mod check;
mod exit;
mod load;
mod output;
mod progress_bar;
mod render_cmd;
mod report;
mod view_cmd;

use args::{Cli, Command, DefaultCommand};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let words: Vec<_> = std::env::args_os().collect();
    if let Some((typed, command)) = args::misspelt_command(&words) {
        let message = format!("error: unknown command '{typed}'; did you mean '{command}'?");
        return exit::Failure::new(exit::USAGE, message).report();
    }
    let (args, choice) = args::with_default_command(words, minirt_view::display_available());
    let cli = Cli::parse_from(args);
    let result = match &cli.command {
        Command::Check(args) => check::run(args),
        Command::Render(args) => {
            // Only worth saying when there is a scene to render: a missing
            // file gets its error alone.
            if choice == DefaultCommand::RenderWithoutDisplay && !args.quiet && args.scene.scene.is_file() {
                eprintln!("note: no display (DISPLAY and WAYLAND_DISPLAY unset): rendering to a file instead of opening a window");
            }
            render_cmd::run(args)
        }
        Command::View(args) => view_cmd::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}
