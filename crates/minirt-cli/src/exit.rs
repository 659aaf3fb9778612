//! Exit statuses and the one error type commands return to `main`.

use std::process::ExitCode;

/// The scene has errors (or warnings, with `--strict`).
pub const SCENE_ERRORS: u8 = 1;
/// Bad command line (clap uses the same status for its own usage errors).
pub const USAGE: u8 = 2;
/// The output file could not be written.
pub const OUTPUT_ERROR: u8 = 3;
/// `minirt lsp`: the client exited without asking for `shutdown` first, or went away.
pub const UNCLEAN_EXIT: u8 = 1;
/// Stopped by Ctrl-C.
pub const INTERRUPTED: u8 = 130;

/// Why a command stopped early: the exit status and what to print on stderr.
#[derive(Debug)]
pub struct Failure {
    /// Exit status.
    pub status: u8,
    /// Text for stderr (may be empty).
    pub message: String,
}

impl Failure {
    /// A failure with `status` and `message`.
    pub fn new(status: u8, message: impl Into<String>) -> Self {
        Failure {
            status,
            message: message.into(),
        }
    }

    /// Prints the message and turns the failure into an exit code.
    pub fn report(self) -> ExitCode {
        if !self.message.is_empty() {
            eprint!("{}", self.message);
            if !self.message.ends_with('\n') {
                eprintln!();
            }
        }
        ExitCode::from(self.status)
    }
}
