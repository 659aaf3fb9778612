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
    let cli = Cli::parse_from(args::with_default_command(std::env::args_os().collect()));
    let result = match &cli.command {
        Command::Check(args) => check::run(args),
        Command::Render(args) => render_cmd::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}
