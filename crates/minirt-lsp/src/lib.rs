//! # minirt-lsp
//!
//! `minirt lsp`: a Language Server Protocol server for `.rt` scenes, over
//! the `lsp-server` and `lsp-types` crates (no async runtime). What it
//! answers comes from `minirt-editor`; this crate speaks the protocol:
//!
//! - [`server`]: the handshake and the loop, until `exit` or the client's end.
//! - [`capabilities`]: what is offered and what the client asked for
//!   (UTF-8 positions when offered, else UTF-16; snippets; the debounce).
//! - [`documents`]: open documents under incremental edits.
//! - [`encoding`]: protocol positions and byte offsets, clamped.
//! - [`checker`]: the debounced check (`minirt check`'s diagnostics) on
//!   its own thread.
//! - [`diagnostics`]: diagnostics in the protocol's terms.
//! - [`requests`]: hover, completion, definition, references, rename,
//!   symbols, colors, quick fixes, formatting.
//! - [`transport`]: stdin and stdout as a connection.
//! - [`uri`]: `file:` URIs and paths.
//!
//! The library prints nothing: [`run_stdio`] returns how the session
//! ended, and the `minirt` command chooses its exit status (0 after
//! `shutdown` then `exit`).

pub mod capabilities;
pub mod checker;
pub mod diagnostics;
pub mod documents;
pub mod encoding;
pub mod requests;
pub mod server;
pub mod transport;
pub mod uri;

pub use lsp_server::Connection;
pub use server::serve;
use std::fmt;

/// How a session ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// The client sent `exit`; `after_shutdown` is true when it asked for
    /// `shutdown` first (the protocol's exit status 0, else 1).
    Exited {
        /// True when `shutdown` came before `exit`.
        after_shutdown: bool,
    },
    /// The client closed the connection (or its stream was malformed) without `exit`.
    Disconnected,
}

impl Outcome {
    /// True for an orderly end: `shutdown`, then `exit`.
    pub fn is_clean(self) -> bool {
        self == Outcome::Exited { after_shutdown: true }
    }
}

/// Why the server could not run.
#[derive(Debug)]
pub enum ServeError {
    /// A thread (the checker, a reader or writer of the standard streams) could not be started.
    Thread(std::io::Error),
    /// Reading or writing the standard streams failed (a malformed message, a closed pipe).
    Io(std::io::Error),
}

impl fmt::Display for ServeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ServeError::Thread(error) => write!(f, "cannot start a thread: {error}"),
            ServeError::Io(error) => write!(f, "the connection to the client failed: {error}"),
        }
    }
}

impl std::error::Error for ServeError {}

/// Serves one client on standard input and output until it exits or goes away.
pub fn run_stdio() -> Result<Outcome, ServeError> {
    let (connection, threads) = transport::stdio().map_err(ServeError::Thread)?;
    let outcome = serve(&connection);
    drop(connection);
    let joined = threads.join();
    let outcome = outcome?;
    // A stream that ended badly matters only when the client did not exit properly.
    match (joined, outcome) {
        (Err(error), Outcome::Disconnected) => Err(ServeError::Io(error)),
        _ => Ok(outcome),
    }
}
