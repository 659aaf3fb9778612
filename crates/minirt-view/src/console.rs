//! The viewer's lines on stdout (`converged: …`, `saved …`, `reloaded …`, the
//! camera's `C` line). Each is flushed at once: scripts such as
//! `scripts/viewer-e2e.sh` wait for them while the window is open.

use std::fmt::Display;
use std::io::Write as _;

/// Prints `line` on stdout and flushes it.
pub fn say(line: impl Display) {
    println!("{line}");
    let _ = std::io::stdout().flush();
}
