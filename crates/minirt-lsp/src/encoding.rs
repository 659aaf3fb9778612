//! Positions: the protocol's (line, character), where a character is a
//! UTF-16 code unit unless the client and server agreed on UTF-8
//! (`positionEncoding`), and byte offsets into the text, which the editor
//! crate answers in. [`LineIndex`] converts both ways; any position the
//! client sends is clamped into the text (a line past the end is the end,
//! a character past a line's end is that end, one inside a character is
//! its start), so no position can make the server fail.

use lsp_types::{Position, PositionEncodingKind, Range};

/// How characters of a position are counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    /// UTF-16 code units, the protocol's default.
    Utf16,
    /// Bytes of UTF-8.
    Utf8,
}

impl Encoding {
    /// The encoding to use for a client offering `offered` (UTF-8 when it is among them).
    pub fn negotiate(offered: Option<&[PositionEncodingKind]>) -> Encoding {
        match offered {
            Some(kinds) if kinds.contains(&PositionEncodingKind::UTF8) => Encoding::Utf8,
            _ => Encoding::Utf16,
        }
    }

    /// Its name in the protocol.
    pub fn kind(self) -> PositionEncodingKind {
        match self {
            Encoding::Utf16 => PositionEncodingKind::UTF16,
            Encoding::Utf8 => PositionEncodingKind::UTF8,
        }
    }

    /// How many units `c` counts for.
    fn units(self, c: char) -> usize {
        match self {
            Encoding::Utf16 => c.len_utf16(),
            Encoding::Utf8 => c.len_utf8(),
        }
    }
}

/// Where the lines of a text start.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LineIndex {
    /// The byte offset of each line's start; the first is 0.
    starts: Vec<usize>,
    /// The text's length in bytes.
    len: usize,
}

impl LineIndex {
    /// The index of `text`'s lines (split at `\n`).
    pub fn new(text: &str) -> LineIndex {
        let mut starts = vec![0];
        starts.extend(
            text.bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(at, _)| at + 1),
        );
        LineIndex {
            starts,
            len: text.len(),
        }
    }

    /// The bytes of line `line` (0-based) without its `\n` (nor a `\r` before it).
    fn line_bytes(&self, text: &str, line: usize) -> (usize, usize) {
        let start = self.starts.get(line).copied().unwrap_or(self.len).min(text.len());
        let mut end = self
            .starts
            .get(line + 1)
            .map_or(text.len(), |next| next - 1)
            .min(text.len());
        if end > start && text.as_bytes().get(end - 1) == Some(&b'\r') {
            end -= 1;
        }
        (start, end.max(start))
    }

    /// The byte offset of `position` in `text` (the text this index was made of), clamped into it.
    pub fn offset(&self, text: &str, position: Position, encoding: Encoding) -> usize {
        let line = position.line as usize;
        if line >= self.starts.len() {
            return text.len();
        }
        let (start, end) = self.line_bytes(text, line);
        let wanted = position.character as usize;
        let mut units = 0;
        for (at, c) in text.get(start..end).unwrap_or("").char_indices() {
            if units >= wanted {
                return start + at;
            }
            units += encoding.units(c);
            if units > wanted {
                // Inside a character (half a surrogate pair, a byte of UTF-8): its start.
                return start + at;
            }
        }
        end
    }

    /// The position of byte `offset` in `text` (clamped to its end, moved back to a character's start).
    pub fn position(&self, text: &str, offset: usize, encoding: Encoding) -> Position {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.starts.partition_point(|start| *start <= offset).saturating_sub(1);
        let start = self.starts.get(line).copied().unwrap_or(0).min(offset);
        let character: usize = text[start..offset].chars().map(|c| encoding.units(c)).sum();
        Position::new(to_u32(line), to_u32(character))
    }

    /// The protocol range of bytes `range` of `text`.
    pub fn range(&self, text: &str, range: std::ops::Range<usize>, encoding: Encoding) -> Range {
        Range::new(
            self.position(text, range.start, encoding),
            self.position(text, range.end.max(range.start), encoding),
        )
    }

    /// The bytes of a protocol range (its ends ordered).
    pub fn bytes(&self, text: &str, range: Range, encoding: Encoding) -> std::ops::Range<usize> {
        let start = self.offset(text, range.start, encoding);
        let end = self.offset(text, range.end, encoding);
        start.min(end)..start.max(end)
    }
}

/// `value` as a protocol number (saturating: no text has 4 Gi lines).
fn to_u32(value: usize) -> u32 {
    u32::try_from(value).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "é𝄞x\r\nab\n\nz";

    #[test]
    fn utf16_counts_surrogate_pairs_twice() {
        let index = LineIndex::new(TEXT);
        let x = TEXT.find('x').unwrap_or(0);
        assert_eq!(index.position(TEXT, x, Encoding::Utf16), Position::new(0, 3));
        assert_eq!(index.position(TEXT, x, Encoding::Utf8), Position::new(0, 6));
        assert_eq!(index.offset(TEXT, Position::new(0, 3), Encoding::Utf16), x);
        assert_eq!(index.offset(TEXT, Position::new(0, 6), Encoding::Utf8), x);
        let b = TEXT.find('b').unwrap_or(0);
        assert_eq!(index.position(TEXT, b, Encoding::Utf16), Position::new(1, 1));
        assert_eq!(index.offset(TEXT, Position::new(3, 1), Encoding::Utf16), TEXT.len());
    }

    #[test]
    fn any_position_is_clamped_into_the_text() {
        let index = LineIndex::new(TEXT);
        let clef = TEXT.find('𝄞').unwrap_or(0);
        assert_eq!(
            index.offset(TEXT, Position::new(0, 2), Encoding::Utf16),
            clef,
            "half a pair"
        );
        assert_eq!(index.offset(TEXT, Position::new(0, 1), Encoding::Utf8), 0, "inside é");
        let line_end = TEXT.find('\r').unwrap_or(0);
        assert_eq!(index.offset(TEXT, Position::new(0, 99), Encoding::Utf16), line_end);
        assert_eq!(index.offset(TEXT, Position::new(99, 0), Encoding::Utf16), TEXT.len());
        assert_eq!(
            index.offset(TEXT, Position::new(u32::MAX, u32::MAX), Encoding::Utf8),
            TEXT.len()
        );
        assert_eq!(
            index.position(TEXT, 1, Encoding::Utf16),
            Position::new(0, 0),
            "inside é"
        );
        assert_eq!(index.position(TEXT, 999, Encoding::Utf16), Position::new(3, 1));
        let empty = LineIndex::new("");
        assert_eq!(empty.offset("", Position::new(5, 5), Encoding::Utf16), 0);
        assert_eq!(empty.position("", 0, Encoding::Utf16), Position::new(0, 0));
    }

    #[test]
    fn utf8_is_chosen_when_offered() {
        let both = [PositionEncodingKind::UTF16, PositionEncodingKind::UTF8];
        assert_eq!(Encoding::negotiate(Some(&both)), Encoding::Utf8);
        assert_eq!(Encoding::negotiate(Some(&both[..1])), Encoding::Utf16);
        assert_eq!(Encoding::negotiate(None), Encoding::Utf16);
    }
}
