//! Problems found in a scene: where they are ([`Span`]), how bad ([`Severity`]),
//! what kind ([`DiagnosticKind`]) and what to tell the author ([`Diagnostic`]).
//!
//! The library only builds these values; front ends render them (the CLI turns
//! them into `FILE:LINE:COLUMN: error: MESSAGE` plus the source line and a caret).

use std::fmt;
use std::sync::Arc;

/// A place in the scene text: 1-based line, 1-based column (in characters) and
/// length in characters of the field it covers. A length of 0 means "the end
/// of the line" (used for missing fields).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// 1-based line number.
    pub line: u32,
    /// 1-based column, counted in characters.
    pub column: u32,
    /// Length in characters (0 for a point, e.g. where a missing field should be).
    pub len: u32,
}

impl Span {
    /// A span at `line`, `column` covering `len` characters.
    pub fn new(line: u32, column: u32, len: u32) -> Self {
        Span { line, column, len }
    }
}

/// How serious a [`Diagnostic`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Severity {
    /// The scene cannot be rendered.
    Error,
    /// The scene renders, but probably not as its author meant (`--strict` makes it an error).
    Warning,
}

/// What went wrong, as a value tests and front ends can match on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DiagnosticKind {
    /// The file could not be read: missing, a directory, unreadable, or not UTF-8.
    Io,
    /// The file is empty or holds only blanks and comments.
    EmptyFile,
    /// A line starts with an identifier the format does not know (`sph`).
    UnknownIdentifier,
    /// A line stops before a required field.
    MissingField,
    /// A line has more fields than its element takes.
    ExtraField,
    /// A field that should be a number is not one (or is `nan`/`inf`/hex).
    MalformedNumber,
    /// A field that should be an integer has a fraction or exponent.
    NotAnInteger,
    /// A field that should be `x,y,z` is not (wrong count, blanks after commas, bad number).
    MalformedVector,
    /// A field that should be `r,g,b` is not (wrong count, fraction, out of 0..=255).
    MalformedColor,
    /// A number is outside the range its field allows.
    OutOfRange,
    /// A direction is all zeros or has a component outside [−1, 1].
    BadDirection,
    /// A triangle whose three vertices are on one line (zero area).
    DegenerateTriangle,
    /// A scene-wide element that may appear once appears again (`C`, `A`, `R`, or `C` with `c`).
    DuplicateElement,
    /// A required scene-wide element is absent (`C`/`c` or `A`).
    MissingElement,
    /// Two materials, or two textures/bump maps, share a name.
    DuplicateName,
    /// A material or texture name that nothing defines.
    UndefinedName,
    /// A defined name used in a slot of the wrong kind (a texture where a material goes).
    WrongNameKind,
    /// A name or path longer than 50 characters, or otherwise not a valid name.
    BadName,
    /// An object given two color textures or two bump maps.
    DuplicateTexture,
    /// A texture or bump image that is missing or cannot be decoded.
    Asset,
    /// `--camera N` names a camera the scene does not have.
    NoSuchCamera,
    /// Warning: FOV of 180 degrees, rendered as 179.9.
    FovClamped,
    /// Warning: more than 32 threads requested; clamped to 32.
    ThreadsClamped,
    /// Warning: the scene file's name does not end in `.rt`.
    FileExtension,
    /// Warning: a texture that has no effect on the object it is given to.
    IneffectiveTexture,
}

/// One problem in a scene, with where it is and what to do about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// The kind of problem.
    pub kind: DiagnosticKind,
    /// Where it is; `None` for problems of the whole file (missing `C`, I/O).
    pub span: Option<Span>,
    /// What is wrong, naming the element, the field and the value found.
    pub message: String,
    /// A likely fix (`did you mean `sp`?`), when there is one.
    pub help: Option<String>,
}

impl Diagnostic {
    /// An error of `kind` at `span`.
    pub fn error(kind: DiagnosticKind, span: Option<Span>, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            kind,
            span,
            message: message.into(),
            help: None,
        }
    }

    /// A warning of `kind` at `span`.
    pub fn warning(kind: DiagnosticKind, span: Option<Span>, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            kind,
            span,
            message: message.into(),
            help: None,
        }
    }

    /// The same diagnostic with a suggested fix.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Everything wrong with one scene file: its name, its text (to show the
/// offending lines) and every diagnostic found, in file order.
#[derive(Debug, Clone)]
pub struct SceneError {
    /// The file name as given by the caller (used in `FILE:LINE:COLUMN`).
    pub file: String,
    /// The scene text (empty when the file could not be read).
    pub source: Arc<str>,
    /// All problems found, errors and warnings, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
}

impl SceneError {
    /// The error diagnostics only.
    pub fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.diagnostics.iter().filter(|d| d.is_error())
    }

    /// The text of 1-based `line` of the source, without its line ending.
    pub fn source_line(&self, line: u32) -> Option<&str> {
        source_line(&self.source, line)
    }
}

/// The text of 1-based `line` of `source`, without its line ending.
pub fn source_line(source: &str, line: u32) -> Option<&str> {
    let index = usize::try_from(line).ok()?.checked_sub(1)?;
    source.split('\n').nth(index).map(|l| l.strip_suffix('\r').unwrap_or(l))
}

impl fmt::Display for SceneError {
    /// Plain text: one `FILE:LINE:COLUMN: error: MESSAGE` line per diagnostic.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for d in &self.diagnostics {
            let level = match d.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
            };
            match d.span {
                Some(s) => writeln!(f, "{}:{}:{}: {}: {}", self.file, s.line, s.column, level, d.message)?,
                None => writeln!(f, "{}: {}: {}", self.file, level, d.message)?,
            }
            if let Some(help) = &d.help {
                writeln!(f, "  help: {help}")?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for SceneError {}
