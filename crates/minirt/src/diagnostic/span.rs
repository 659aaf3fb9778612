//! Where things are in a scene text: [`Span`] (a field's line and columns)
//! and [`Spanned`] (a value with the span it was read from). Every stage
//! uses them, so they import nothing else of the crate.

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

/// A value and where it was written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spanned<T> {
    /// The value.
    pub value: T,
    /// The field it came from.
    pub span: Span,
}

impl<T> Spanned<T> {
    /// `value` written at `span`.
    pub fn new(value: T, span: Span) -> Self {
        Spanned { value, span }
    }
}
