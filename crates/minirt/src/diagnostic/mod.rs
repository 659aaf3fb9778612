//! Problems found in a scene: where they are ([`Span`]), how bad ([`Severity`]),
//! what kind ([`DiagnosticKind`]) and what to tell the author ([`Diagnostic`]).
//! Every stage reports through these types, so this module imports nothing
//! else of the crate: it is the leaf the stages share.
//!
//! - [`span`](Span): [`Span`] and [`Spanned`], places in the scene text.
//!   A span holds both the line and columns people read (`FILE:4:12`) and
//!   the byte range programs slice with ([`Span::byte_range`]); the lexer
//!   fills both. Spans compare equal by line and columns alone, so
//!   `Span::new(4, 12, 12)` (no bytes) equals the lexer's span of that
//!   field: within one text the columns decide the bytes.
//! - [`suggest`]: the edit distance behind "did you mean …?".
//! - `list`: [`Diagnostics`], the bounded collection the stages fill.
//! - `scene_error`: [`SceneError`], what reading a scene returns on failure.
//! - [`render`](render()): the one printer: diagnostics as text for people
//!   (`FILE:LINE:COLUMN: error: MESSAGE`, the source line, a caret under
//!   the field, the help, the notes), returned as a `String`, never
//!   printed; `source_lines`: the lines it shows, found in one pass.

mod list;
mod render;
mod scene_error;
mod source_lines;
mod span;
pub mod suggest;

pub use list::{Counts, Diagnostics, MAX_KEPT_DIAGNOSTICS, MAX_LISTED_DIAGNOSTICS};
pub use render::{render, RenderOptions};
pub use scene_error::SceneError;
pub use span::{Span, Spanned};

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
    /// Warning: the scene has no object; the picture will be black.
    NothingToRender,
    /// Warning: no object is in the camera's field of view.
    NothingInView,
    /// Warning: the camera lies in a plane, which it then sees edge-on.
    CameraInPlane,
    /// An element line written in another miniRT project's syntax (their `mesh` lines).
    ForeignSyntax,
    /// A model file (OBJ) that cannot be read: the diagnostic points into it ([`Diagnostic::file`]).
    MalformedModel,
    /// Warning: a model's faces without area were left out (said once per `mesh` line).
    DegenerateFaces,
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

/// A file other than the scene that a diagnostic points into (the OBJ
/// model of a `mesh` line), with the text of the line it points at.
#[derive(Debug, Clone, PartialEq)]
pub struct OtherFile {
    /// The file's name as found (`models/bunny.obj`).
    pub name: String,
    /// The text of the line the span is on.
    pub line_text: String,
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
    /// When the span points into another file than the scene (a model), that
    /// file; the notes still point into the scene (the `mesh` line).
    pub file: Option<Box<OtherFile>>,
}

impl Diagnostic {
    /// A diagnostic of `severity` and `kind` at `span`, without help or notes.
    fn new(severity: Severity, kind: DiagnosticKind, span: Option<Span>, message: String) -> Self {
        Diagnostic {
            severity,
            kind,
            span,
            message,
            help: None,
            notes: Vec::new(),
            file: None,
        }
    }

    /// An error of `kind` at `span`.
    pub fn error(kind: DiagnosticKind, span: Option<Span>, message: impl Into<String>) -> Self {
        Diagnostic::new(Severity::Error, kind, span, message.into())
    }

    /// A warning of `kind` at `span`.
    pub fn warning(kind: DiagnosticKind, span: Option<Span>, message: impl Into<String>) -> Self {
        Diagnostic::new(Severity::Warning, kind, span, message.into())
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

    /// The same diagnostic, its span pointing into `file` instead of the scene.
    pub fn in_file(mut self, file: OtherFile) -> Self {
        self.file = Some(Box::new(file));
        self
    }

    /// Where the diagnostic is in the scene, for sorting: its span, or for
    /// one in another file the first note's (the line that reads that file).
    pub fn scene_position(&self) -> Option<(u32, u32)> {
        let span = match self.file {
            Some(_) => self.notes.first().and_then(|note| note.span),
            None => self.span,
        };
        span.map(|s| (s.line, s.column))
    }

    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}
