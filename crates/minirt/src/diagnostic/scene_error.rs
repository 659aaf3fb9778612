//! [`SceneError`]: everything wrong with one scene file, as reading it
//! returns it: the file's name and text, the listed diagnostics in file
//! order, and the count of those left out; and its report for people.

use super::render::{self, RenderOptions};
use super::{Counts, Diagnostic};
use std::fmt;
use std::sync::Arc;

/// Everything wrong with one scene file: its name, its text (to show the
/// offending lines) and every diagnostic found, in file order.
#[derive(Debug, Clone)]
pub struct SceneError {
    /// The file name as given by the caller (used in `FILE:LINE:COLUMN`).
    pub file: String,
    /// The scene text (empty when the file could not be read).
    pub source: Arc<str>,
    /// The problems found, errors and warnings, sorted by position: the first
    /// [`MAX_LISTED_DIAGNOSTICS`](super::MAX_LISTED_DIAGNOSTICS) of them.
    pub diagnostics: Vec<Diagnostic>,
    /// The problems found beyond those listed, only counted.
    pub omitted: Counts,
}

impl SceneError {
    /// A `SceneError` listing `diagnostics` of `file` (whose text is `source`).
    pub fn new(file: impl Into<String>, source: Arc<str>, diagnostics: Vec<Diagnostic>) -> Self {
        SceneError {
            file: file.into(),
            source,
            diagnostics,
            omitted: Counts::default(),
        }
    }

    /// The listed error diagnostics only.
    pub fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.diagnostics.iter().filter(|d| d.is_error())
    }

    /// Errors and warnings found, listed or omitted.
    pub fn counts(&self) -> Counts {
        let mut counts = self.omitted;
        for diagnostic in &self.diagnostics {
            counts.add(diagnostic.severity);
        }
        counts
    }

    /// The line that ends a listing whose diagnostics were cut at
    /// [`MAX_LISTED_DIAGNOSTICS`](super::MAX_LISTED_DIAGNOSTICS): `... and 999950 more errors` (and
    /// warnings), or `None` when nothing was omitted.
    pub fn omitted_line(&self) -> Option<String> {
        let Counts { errors, warnings } = self.omitted;
        let plural = |n: usize, one: &str, many: &str| format!("{n} more {}", if n == 1 { one } else { many });
        match (errors, warnings) {
            (0, 0) => None,
            (errors, 0) => Some(format!("... and {}", plural(errors, "error", "errors"))),
            (0, warnings) => Some(format!("... and {}", plural(warnings, "warning", "warnings"))),
            (errors, warnings) => Some(format!(
                "... and {} and {}",
                plural(errors, "error", "errors"),
                plural(warnings, "warning", "warnings")
            )),
        }
    }

    /// The whole report for people: `Error` on its own line, then every
    /// listed diagnostic with its source line and caret (see
    /// [`render`](super::render())), then the count of the omitted ones.
    pub fn render(&self, options: RenderOptions) -> String {
        let mut out = render::error_line(options.color);
        out.push_str(&render::render(&self.file, &self.source, &self.diagnostics, options));
        if let Some(line) = self.omitted_line() {
            out.push_str(&line);
            out.push('\n');
        }
        out
    }
}

impl fmt::Display for SceneError {
    /// Plain text without source lines: each diagnostic's
    /// `FILE:LINE:COLUMN: error: MESSAGE` line, its help and notes, then the
    /// count of the omitted ones. [`SceneError::render`] is for people.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&render::headers_only(&self.file, &self.diagnostics))?;
        if let Some(line) = self.omitted_line() {
            writeln!(f, "{line}")?;
        }
        Ok(())
    }
}

impl std::error::Error for SceneError {}
