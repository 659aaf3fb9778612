//! Where things are in a scene text: [`Span`] (a field's line and columns,
//! and its byte range) and [`Spanned`] (a value with the span it was read
//! from). Every stage uses them, so they import nothing else of the crate.
//!
//! A span says where a field is twice: as people count (line, column and
//! length in characters, for `FILE:LINE:COLUMN`) and as programs do (the
//! byte range in the whole text, for slicing the text or placing a marker
//! in an editor). The lexer knows both and fills both. Spans are compared
//! by the first alone: within one text the line and columns decide the
//! bytes, so `Span::new(4, 12, 12)` — written by a test, or by anyone who
//! has only a line and a column — equals the lexer's span of that field.

use std::hash::{Hash, Hasher};
use std::ops::Range;

/// A place in the scene text: 1-based line, 1-based column (in characters),
/// length in characters of the field it covers, and (when known) its byte
/// range in the text. A length of 0 means a point (where a missing field
/// should be).
///
/// Equality and hashing look at `line`, `column` and `len` only (see the
/// module's documentation).
#[derive(Debug, Clone, Copy)]
pub struct Span {
    /// 1-based line number.
    pub line: u32,
    /// 1-based column, counted in characters.
    pub column: u32,
    /// Length in characters (0 for a point, e.g. where a missing field should be).
    pub len: u32,
    /// Byte offset of the start in the text, or [`UNKNOWN`].
    offset: u32,
    /// Length in bytes (0 when the offset is unknown).
    bytes: u32,
}

/// The offset of a span whose bytes are not known.
const UNKNOWN: u32 = u32::MAX;

impl Span {
    /// A span at `line`, `column` covering `len` characters, with no byte
    /// range (see [`Span::with_bytes`]).
    pub fn new(line: u32, column: u32, len: u32) -> Self {
        Span {
            line,
            column,
            len,
            offset: UNKNOWN,
            bytes: 0,
        }
    }

    /// The same span, covering bytes `range` of the scene text. A range
    /// beyond 4 GiB is not kept (the span then has no byte range).
    pub fn with_bytes(self, range: Range<usize>) -> Self {
        match (u32::try_from(range.start), u32::try_from(range.len())) {
            (Ok(offset), Ok(bytes)) if offset != UNKNOWN && offset.checked_add(bytes).is_some() => {
                Span { offset, bytes, ..self }
            }
            _ => Span::new(self.line, self.column, self.len),
        }
    }

    /// The bytes of the scene text the span covers (`start..start` for a
    /// point), or `None` for a span made from a line and column alone.
    pub fn byte_range(&self) -> Option<Range<usize>> {
        if self.offset == UNKNOWN {
            return None;
        }
        let start = self.offset as usize;
        Some(start..start + self.bytes as usize)
    }

    /// The span from the start of `self` to the end of `last`, a later
    /// span on the same line (a vector written as `0, 0, 1`).
    pub fn to(self, last: Span) -> Span {
        let len = (last.column + last.len).saturating_sub(self.column);
        let covering = Span::new(self.line, self.column, len);
        match (self.byte_range(), last.byte_range()) {
            (Some(first), Some(last)) => covering.with_bytes(first.start..last.end.max(first.start)),
            _ => covering,
        }
    }

    /// The point just after the end of `self` (where a missing field goes).
    pub fn end(self) -> Span {
        let point = Span::new(self.line, self.column.saturating_add(self.len), 0);
        match self.byte_range() {
            Some(bytes) => point.with_bytes(bytes.end..bytes.end),
            None => point,
        }
    }

    /// The line, column and length: what equality compares.
    fn place(&self) -> (u32, u32, u32) {
        (self.line, self.column, self.len)
    }
}

impl Default for Span {
    /// Line 0, column 0, no bytes: a placeholder, never the place of a field.
    fn default() -> Self {
        Span::new(0, 0, 0)
    }
}

impl PartialEq for Span {
    fn eq(&self, other: &Span) -> bool {
        self.place() == other.place()
    }
}

impl Eq for Span {}

impl Hash for Span {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.place().hash(state);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_span_knows_its_bytes_once_given() {
        let span = Span::new(2, 3, 2);
        assert_eq!(span.byte_range(), None);
        assert_eq!(span.with_bytes(10..13).byte_range(), Some(10..13));
        assert_eq!(span.with_bytes(7..7).byte_range(), Some(7..7));
    }

    #[test]
    fn spans_compare_by_line_and_columns() {
        let from_lexer = Span::new(4, 12, 12).with_bytes(40..52);
        assert_eq!(from_lexer, Span::new(4, 12, 12));
        assert_ne!(from_lexer, Span::new(4, 12, 11));
        let set: std::collections::HashSet<Span> = [from_lexer, Span::new(4, 12, 12)].into();
        assert_eq!(set.len(), 1);
    }

    #[test]
    fn ranges_beyond_four_gibibytes_are_not_kept() {
        let far = 1usize << 33;
        assert_eq!(Span::new(1, 1, 1).with_bytes(far..far + 1).byte_range(), None);
        let edge = u32::MAX as usize;
        assert_eq!(
            Span::new(1, 1, 1).with_bytes(edge - 1..edge).byte_range(),
            Some(edge - 1..edge)
        );
        assert_eq!(Span::new(1, 1, 0).with_bytes(edge..edge).byte_range(), None);
    }

    #[test]
    fn covering_and_end_spans_keep_their_bytes() {
        // "sp 0, 0, 1": `0,` at column 4 (bytes 3..5), `1` at column 10 (bytes 9..10).
        let first = Span::new(1, 4, 2).with_bytes(3..5);
        let last = Span::new(1, 10, 1).with_bytes(9..10);
        let covering = first.to(last);
        assert_eq!(covering, Span::new(1, 4, 7));
        assert_eq!(covering.byte_range(), Some(3..10));
        let end = last.end();
        assert_eq!(end, Span::new(1, 11, 0));
        assert_eq!(end.byte_range(), Some(10..10));
        assert_eq!(Span::new(1, 4, 2).to(last).byte_range(), None);
    }
}
