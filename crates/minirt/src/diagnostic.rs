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
    /// Warning: a color component with a fraction (`127.5`) was rounded
    /// (said once per file).
    RoundedColor,
    /// Warning: the scene has no object; the picture will be black.
    NothingToRender,
}

/// A remark attached to a [`Diagnostic`] that points somewhere else in the
/// scene (`FILE:LINE:COL: note: MESSAGE`), e.g. where a name is defined.
#[derive(Debug, Clone, PartialEq)]
pub struct Note {
    /// Where it points; `None` for a remark about the whole file.
    pub span: Option<Span>,
    /// What it says.
    pub message: String,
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
    /// Remarks pointing at other places (where a name is defined, …).
    pub notes: Vec<Note>,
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
            notes: Vec::new(),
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
            notes: Vec::new(),
        }
    }

    /// The same diagnostic with a suggested fix.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// The same diagnostic with a note pointing at `span`.
    pub fn with_note(mut self, span: Option<Span>, message: impl Into<String>) -> Self {
        self.notes.push(Note {
            span,
            message: message.into(),
        });
        self
    }

    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// How many diagnostics a [`SceneError`] lists; the rest are only counted,
/// so a wrong file (a binary, a 1M-line typo) cannot flood the terminal.
pub const MAX_LISTED_DIAGNOSTICS: usize = 50;

/// How many diagnostics the stages keep while reading a scene (more than
/// are listed, so that sorting by position still finds the first ones of a
/// file whose problems were found out of order); the rest are only counted,
/// so memory stays bounded whatever the file.
pub const MAX_KEPT_DIAGNOSTICS: usize = 2000;

/// The problems found while reading a scene: the first
/// [`MAX_KEPT_DIAGNOSTICS`] kept, the others counted by severity.
#[derive(Debug, Clone, Default)]
pub struct Diagnostics {
    kept: Vec<Diagnostic>,
    dropped: Counts,
}

/// Numbers of errors and warnings.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Errors.
    pub errors: usize,
    /// Warnings.
    pub warnings: usize,
}

impl Counts {
    fn add(&mut self, severity: Severity) {
        match severity {
            Severity::Error => self.errors += 1,
            Severity::Warning => self.warnings += 1,
        }
    }

    /// Errors and warnings together.
    pub fn total(&self) -> usize {
        self.errors + self.warnings
    }
}

impl Diagnostics {
    /// No problem found yet.
    pub fn new() -> Self {
        Diagnostics::default()
    }

    /// Records `diagnostic` (kept, or only counted once enough are kept).
    pub fn push(&mut self, diagnostic: Diagnostic) {
        if self.kept.len() < MAX_KEPT_DIAGNOSTICS {
            self.kept.push(diagnostic);
        } else {
            self.dropped.add(diagnostic.severity);
        }
    }

    /// Errors and warnings found so far, kept or not.
    pub fn counts(&self) -> Counts {
        let mut counts = self.dropped;
        for diagnostic in &self.kept {
            counts.add(diagnostic.severity);
        }
        counts
    }

    /// Errors found so far, kept or not.
    pub fn error_count(&self) -> usize {
        self.counts().errors
    }

    /// True when no problem was found.
    pub fn is_empty(&self) -> bool {
        self.kept.is_empty() && self.dropped.total() == 0
    }

    /// How many problems were found, kept or not.
    pub fn len(&self) -> usize {
        self.kept.len() + self.dropped.total()
    }

    /// The kept diagnostics, in the order they were found.
    pub fn as_slice(&self) -> &[Diagnostic] {
        &self.kept
    }

    /// The kept diagnostics.
    pub fn iter(&self) -> std::slice::Iter<'_, Diagnostic> {
        self.kept.iter()
    }

    /// The first [`MAX_LISTED_DIAGNOSTICS`] by position (file-wide ones
    /// first), and the counts of all the others.
    pub fn into_listed(mut self) -> (Vec<Diagnostic>, Counts) {
        self.kept.sort_by_key(|d| d.span.map(|s| (s.line, s.column)));
        let mut omitted = self.dropped;
        if self.kept.len() > MAX_LISTED_DIAGNOSTICS {
            for diagnostic in self.kept.drain(MAX_LISTED_DIAGNOSTICS..) {
                omitted.add(diagnostic.severity);
            }
        }
        (self.kept, omitted)
    }
}

impl Extend<Diagnostic> for Diagnostics {
    fn extend<I: IntoIterator<Item = Diagnostic>>(&mut self, diagnostics: I) {
        for diagnostic in diagnostics {
            self.push(diagnostic);
        }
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
    /// The problems found, errors and warnings, sorted by position: the first
    /// [`MAX_LISTED_DIAGNOSTICS`] of them.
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
    /// [`MAX_LISTED_DIAGNOSTICS`]: `... and 999950 more errors` (and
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
            for note in &d.notes {
                match note.span {
                    Some(s) => writeln!(f, "{}:{}:{}: note: {}", self.file, s.line, s.column, note.message)?,
                    None => writeln!(f, "{}: note: {}", self.file, note.message)?,
                }
            }
        }
        if let Some(line) = self.omitted_line() {
            writeln!(f, "{line}")?;
        }
        Ok(())
    }
}

impl std::error::Error for SceneError {}
