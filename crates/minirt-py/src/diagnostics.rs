//! `minirt.Diagnostic` (one problem in a scene) and `minirt.SceneError`
//! (the exception a scene that cannot be loaded raises).

use minirt::{Diagnostic, DiagnosticKind, RenderOptions, Severity};
use pyo3::prelude::*;
use pyo3::types::PyString;

pyo3::create_exception!(
    minirt,
    SceneError,
    pyo3::exceptions::PyException,
    "A scene that cannot be loaded: a missing or unreadable file, or errors in it.\n\n\
     `str(error)` is the report the `minirt` command prints; `error.diagnostics`\n\
     lists every problem (errors and warnings, by position) as `minirt.Diagnostic`s;\n\
     `error.file` is the scene's name."
);

/// The text of a `SceneError`: the report the `minirt` command prints for
/// the scene (`Error`, then each problem as `FILE:LINE:COLUMN: error:
/// MESSAGE` with its source line, a caret under the field, its help and
/// notes), through the library's one printer, without colors; `strict`
/// prints warnings as errors, as `--strict` does.
pub fn error_text(error: &minirt::SceneError, strict: bool) -> String {
    let options = RenderOptions {
        warnings_as_errors: strict,
        ..RenderOptions::default()
    };
    error.render(options).trim_end().to_string()
}

/// The Python exception for a scene that failed to load; `strict` (a load
/// with `strict=True`) reports its warnings as errors, in the text and in
/// the diagnostics' `severity`, as `--strict` prints them.
pub fn scene_error(py: Python<'_>, error: &minirt::SceneError, strict: bool) -> PyErr {
    let exception = SceneError::new_err(error_text(error, strict));
    let diagnostics: Vec<PyDiagnostic> = error
        .diagnostics
        .iter()
        .map(|diagnostic| {
            let found = PyDiagnostic::new(&error.file, diagnostic);
            if strict {
                found.into_error()
            } else {
                found
            }
        })
        .collect();
    let value = exception.value(py);
    // Setting attributes on a fresh exception instance cannot fail short of
    // running out of memory; the exception is raised either way.
    let _ = value.setattr("diagnostics", diagnostics);
    let _ = value.setattr("file", error.file.as_str());
    exception
}

/// One problem found in a scene: an error (the scene cannot be rendered) or
/// a warning (it renders, maybe not as meant).
///
/// `line` and `column` are 1-based (the column counts characters) and are
/// `None` for problems of the whole file (a missing camera, an unreadable
/// file). `str(d)` is `FILE:LINE:COLUMN: SEVERITY: MESSAGE`.
#[pyclass(name = "Diagnostic", module = "minirt", frozen, get_all, eq)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyDiagnostic {
    /// `"error"` or `"warning"`.
    severity: &'static str,
    /// What kind of problem, in snake case (`"unknown_identifier"`, `"out_of_range"`, …).
    kind: String,
    /// The scene's name: the path given to `load`, or the `name` given to `loads`.
    file: String,
    /// 1-based line, or `None` for a problem of the whole file.
    line: Option<u32>,
    /// 1-based column in characters, or `None` for a problem of the whole file.
    column: Option<u32>,
    /// Length in characters of the field it points at (0: the end of the line), or `None`.
    length: Option<u32>,
    /// What is wrong, naming the element, the field and the value found.
    message: String,
    /// A likely fix (`"did you mean `sp`?"`), or `None`.
    help: Option<String>,
    /// Remarks pointing elsewhere (where a name is defined), each as `FILE:LINE:COLUMN: note: TEXT`.
    notes: Vec<String>,
}

impl PyDiagnostic {
    /// The Python value of `diagnostic`, found in `file`.
    pub fn new(file: &str, diagnostic: &Diagnostic) -> PyDiagnostic {
        let notes = diagnostic
            .notes
            .iter()
            .map(|note| match note.span {
                Some(span) => format!("{file}:{}:{}: note: {}", span.line, span.column, note.message),
                None => format!("{file}: note: {}", note.message),
            })
            .collect();
        PyDiagnostic {
            severity: match diagnostic.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
            },
            kind: kind_name(diagnostic.kind),
            // A model's error points into the model file (its note, at the `mesh` line).
            file: diagnostic
                .file
                .as_ref()
                .map_or(file, |other| other.name.as_str())
                .to_string(),
            line: diagnostic.span.map(|span| span.line),
            column: diagnostic.span.map(|span| span.column),
            length: diagnostic.span.map(|span| span.len),
            message: diagnostic.message.clone(),
            help: diagnostic.help.clone(),
            notes,
        }
    }

    /// The same problem reported as an error (a warning under `strict=True`).
    pub fn into_error(self) -> PyDiagnostic {
        PyDiagnostic {
            severity: "error",
            ..self
        }
    }
}

#[pymethods]
impl PyDiagnostic {
    fn __str__(&self) -> String {
        match (self.line, self.column) {
            (Some(line), Some(column)) => {
                format!("{}:{line}:{column}: {}: {}", self.file, self.severity, self.message)
            }
            _ => format!("{}: {}: {}", self.file, self.severity, self.message),
        }
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let text = |value: &str| -> PyResult<String> { Ok(PyString::new(py, value).repr()?.to_string()) };
        let number = |value: Option<u32>| value.map_or("None".to_string(), |v| v.to_string());
        Ok(format!(
            "minirt.Diagnostic(severity={}, kind={}, file={}, line={}, column={}, message={})",
            text(self.severity)?,
            text(&self.kind)?,
            text(&self.file)?,
            number(self.line),
            number(self.column),
            text(&self.message)?
        ))
    }
}

/// `UnknownIdentifier` → `"unknown_identifier"`.
fn kind_name(kind: DiagnosticKind) -> String {
    let mut name = String::new();
    for (index, character) in format!("{kind:?}").chars().enumerate() {
        if character.is_uppercase() {
            if index > 0 {
                name.push('_');
            }
            name.extend(character.to_lowercase());
        } else {
            name.push(character);
        }
    }
    name
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_are_snake_case() {
        assert_eq!(kind_name(DiagnosticKind::UnknownIdentifier), "unknown_identifier");
        assert_eq!(kind_name(DiagnosticKind::Io), "io");
    }
}
