//! Reading a scene: the file (missing, directory, unreadable, not UTF-8,
//! wrong extension), then parse and resolve, then the outcome: a [`Scene`]
//! with its warnings, or a [`SceneError`] with every diagnostic sorted by position.

use super::model::Scene;
use super::{resolve, LoadOptions};
use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics, SceneError};
use crate::format;
use std::path::Path;
use std::sync::Arc;

/// A `SceneError` of one file-wide diagnostic.
fn file_error(file: &str, kind: DiagnosticKind, message: String) -> SceneError {
    SceneError::new(file, Arc::from(""), vec![Diagnostic::error(kind, None, message)])
}

/// Reads and resolves the scene file at `path`.
pub fn from_file(path: &Path, options: LoadOptions<'_>) -> Result<Scene, SceneError> {
    let file = path.display().to_string();
    if path.is_dir() {
        return Err(file_error(
            &file,
            DiagnosticKind::Io,
            format!("`{file}` is a directory, not a scene file"),
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| {
        let why = match e.kind() {
            std::io::ErrorKind::NotFound => "no such file".to_string(),
            std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
            _ => e.to_string(),
        };
        file_error(&file, DiagnosticKind::Io, format!("cannot read `{file}`: {why}"))
    })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
        file_error(
            &file,
            DiagnosticKind::Io,
            format!("`{file}` is not UTF-8 text (invalid bytes on line {line})"),
        )
    })?;
    let mut early = Diagnostics::new();
    if path.extension() != Some(std::ffi::OsStr::new("rt")) {
        early.push(
            Diagnostic::warning(
                DiagnosticKind::FileExtension,
                None,
                format!("`{file}` does not end in `.rt`; reading it as a scene anyway"),
            )
            .with_help("scene files are named `something.rt`"),
        );
    }
    from_text(&text, &file, options, early)
}

/// Parses and resolves `text` (named `name`), with `diagnostics` found before.
pub fn from_text(
    text: &str,
    name: &str,
    options: LoadOptions<'_>,
    mut diagnostics: Diagnostics,
) -> Result<Scene, SceneError> {
    let desc = format::parse(text, &mut diagnostics);
    let scene = if desc.element_lines == 0 {
        diagnostics.push(
            Diagnostic::error(
                DiagnosticKind::EmptyFile,
                None,
                "the scene is empty: it has no element lines",
            )
            .with_help("a scene needs at least `A`, `C` and usually a light and objects"),
        );
        None
    } else {
        resolve::resolve(&desc, name, options, &mut diagnostics)
    };
    drop(desc);
    let failed = diagnostics.error_count() > 0;
    let (listed, omitted) = diagnostics.into_listed();
    match scene {
        Some(mut scene) if !failed => {
            scene.warnings = listed;
            Ok(scene)
        }
        _ => Err(SceneError {
            omitted,
            ..SceneError::new(name, Arc::from(text), listed)
        }),
    }
}
