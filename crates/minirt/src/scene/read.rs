//! Reading a scene: the file (missing, directory, unreadable, not UTF-8,
//! wrong extension), then parse and resolve, then the outcome: a [`Scene`]
//! with its warnings ([`LoadedScene`]), or a [`SceneError`] with every
//! diagnostic sorted by position.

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
pub fn from_file(path: &Path, options: LoadOptions<'_>) -> Result<LoadedScene, SceneError> {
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
    early.extend(extension_warning(path));
    from_text(&text, &file, options, early)
}

/// The warning for a scene file whose name does not end in `.rt` (the
/// first that reading the file at `path` gives), or `None` for a `.rt` file.
pub fn extension_warning(path: &Path) -> Option<Diagnostic> {
    if path.extension() == Some(std::ffi::OsStr::new("rt")) {
        return None;
    }
    let file = path.display();
    Some(
        Diagnostic::warning(
            DiagnosticKind::FileExtension,
            None,
            format!("`{file}` does not end in `.rt`; reading it as a scene anyway"),
        )
        .with_help("scene files are named `something.rt`"),
    )
}

/// Parses and resolves `text` (named `name`), with `diagnostics` found before.
pub fn from_text(
    text: &str,
    name: &str,
    options: LoadOptions<'_>,
    mut diagnostics: Diagnostics,
) -> Result<LoadedScene, SceneError> {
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
        Some(scene) if !failed => Ok(LoadedScene {
            scene,
            warnings: listed,
            omitted_warnings: omitted.warnings,
            file: name.to_string(),
            source: Arc::from(text),
        }),
        _ => Err(SceneError {
            omitted,
            ..SceneError::new(name, Arc::from(text), listed)
        }),
    }
}

/// A scene read without errors, with the warnings found on the way and the
/// text they point into.
#[derive(Debug, Clone)]
pub struct LoadedScene {
    /// The scene, ready to prepare.
    pub scene: Scene,
    /// The warnings, sorted by position (the first
    /// [`MAX_LISTED_DIAGNOSTICS`](crate::diagnostic::MAX_LISTED_DIAGNOSTICS));
    /// the scene renders, `--strict` makes them errors.
    pub warnings: Vec<Diagnostic>,
    /// Warnings found beyond those listed, only counted.
    pub omitted_warnings: usize,
    /// The scene's name in messages (the file name given by the caller).
    pub file: String,
    /// The scene text, for showing the warnings' lines.
    pub source: Arc<str>,
}

impl LoadedScene {
    /// The warnings as a [`SceneError`] (for `--strict`, under which they
    /// stop the program).
    pub fn warnings_as_error(&self) -> SceneError {
        SceneError {
            omitted: crate::diagnostic::Counts {
                errors: 0,
                warnings: self.omitted_warnings,
            },
            ..SceneError::new(self.file.clone(), self.source.clone(), self.warnings.clone())
        }
    }
}
