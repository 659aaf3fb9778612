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

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match (&cli.command, &cli.render) {
        (Some(Command::Check(args)), _) => check::run(args),
        (Some(Command::Render(args)), _) => render_cmd::run(args),
        (None, Some(args)) => render_cmd::run(args),
        (None, None) => {
            use clap::CommandFactory;
            let _ = Cli::command().print_help();
            return ExitCode::from(exit::USAGE);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}
