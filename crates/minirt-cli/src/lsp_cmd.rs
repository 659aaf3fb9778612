//! `minirt lsp`: the language server on stdin and stdout (crate
//! `minirt-lsp`), and its exit status: 0 after the client's `shutdown`
//! and `exit`, 1 when it exited without `shutdown` or went away.

use crate::exit::{Failure, UNCLEAN_EXIT};
use minirt_lsp::Outcome;

/// Runs `minirt lsp` until the client exits.
pub fn run() -> Result<(), Failure> {
    match minirt_lsp::run_stdio() {
        Ok(outcome) if outcome.is_clean() => Ok(()),
        Ok(Outcome::Exited { .. }) => Err(Failure::new(UNCLEAN_EXIT, "")),
        Ok(Outcome::Disconnected) => Err(Failure::new(
            UNCLEAN_EXIT,
            "minirt lsp: the client closed the connection without `exit`",
        )),
        Err(error) => Err(Failure::new(UNCLEAN_EXIT, format!("minirt lsp: {error}"))),
    }
}
