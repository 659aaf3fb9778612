//! How the command presents the library's diagnostics: through the
//! library's one printer ([`SceneError::render`], [`minirt::diagnostic::render`]),
//! with colors only when stderr is a terminal (and `NO_COLOR` is not set),
//! so pipes, files and tests get plain text.

use minirt::diagnostic::{self, RenderOptions};
use minirt::{Diagnostic, SceneError};
use std::io::IsTerminal as _;

/// The options for text written to stderr; `strict` says warnings as errors.
fn options(strict: bool) -> RenderOptions {
    RenderOptions {
        color: colors_on_stderr(),
        warnings_as_errors: strict,
    }
}

/// True when stderr is a terminal and `NO_COLOR` (<https://no-color.org>) is unset or empty.
fn colors_on_stderr() -> bool {
    let refused = std::env::var_os("NO_COLOR").is_some_and(|value| !value.is_empty());
    !refused && std::io::stderr().is_terminal()
}

/// The whole report for a scene that failed: `Error` on its own line, then
/// every problem; `strict` prints its warnings as errors.
pub fn failure(error: &SceneError, strict: bool) -> String {
    error.render(options(strict))
}

/// The warnings of a scene that loaded, `file` being its name and `source`
/// its text; `strict` prints them as errors.
pub fn warnings(file: &str, source: &str, warnings: &[Diagnostic], strict: bool) -> String {
    diagnostic::render(file, source, warnings, options(strict))
}
