//! The lexical layer of `.rt` files (docs/format.md, "Lexical rules"): splits the text into
//! lines (`\n` or `\r\n`), each line into blank-separated fields (spaces and
//! tabs), drops comments (a line starting with `#`, or a `#` after a blank),
//! and gives every field its [`Span`]: line and columns in characters, and
//! its byte range in the whole text. Nothing here allocates.

use crate::diagnostic::Span;

/// One field of a line: its text and where it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field<'a> {
    /// The field's text (never empty, never contains a blank).
    pub text: &'a str,
    /// Where it is (line, 1-based character column, length in characters,
    /// bytes in the scene text).
    pub span: Span,
}

/// One non-empty, non-comment line of the scene.
#[derive(Debug, Clone, Copy)]
pub struct Line<'a> {
    /// 1-based line number.
    pub number: u32,
    /// The line's text without its line ending.
    pub text: &'a str,
    /// Byte offset of the line's start in the scene text.
    pub offset: usize,
}

impl<'a> Line<'a> {
    /// The line's fields, comments excluded.
    pub fn fields(&self) -> Fields<'a> {
        Fields {
            text: self.text,
            position: 0,
            line: self.number,
            line_offset: self.offset,
            ascii: self.text.is_ascii(),
            counted_bytes: 0,
            counted_chars: 0,
        }
    }
}

/// The lines of a scene text that hold at least one field.
#[derive(Debug, Clone)]
pub struct Lines<'a> {
    rest: &'a str,
    number: u32,
    /// Byte offset of `rest` in the text.
    offset: usize,
}

/// The element-bearing lines of `text`, in order.
pub fn lines(text: &str) -> Lines<'_> {
    Lines {
        rest: text,
        number: 0,
        offset: 0,
    }
}

/// The element-bearing lines of `chunk`, a part of a scene text that
/// starts at a line's start, `lines_before` lines and `offset` bytes into
/// the text: numbered and placed as [`lines`] of the whole text numbers and
/// places them (the chunked reader's lines).
pub fn lines_after(chunk: &str, lines_before: u32, offset: usize) -> Lines<'_> {
    Lines {
        rest: chunk,
        number: lines_before,
        offset,
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = Line<'a>;

    fn next(&mut self) -> Option<Line<'a>> {
        while !self.rest.is_empty() {
            self.number = self.number.saturating_add(1);
            let (raw, rest) = match self.rest.as_bytes().iter().position(|&b| b == b'\n') {
                Some(end) => (&self.rest[..end], &self.rest[end + 1..]),
                None => (self.rest, ""),
            };
            let offset = self.offset;
            self.offset += self.rest.len() - rest.len();
            self.rest = rest;
            let text = raw.strip_suffix('\r').unwrap_or(raw);
            let line = Line {
                number: self.number,
                text,
                offset,
            };
            if line.fields().next().is_some() {
                return Some(line);
            }
        }
        None
    }
}

/// True for the two blank characters that separate fields.
fn is_blank(byte: u8) -> bool {
    byte == b' ' || byte == b'\t'
}

/// Iterator over the fields of one line. `Clone` gives a cheap look-ahead.
#[derive(Debug, Clone)]
pub struct Fields<'a> {
    text: &'a str,
    position: usize,
    line: u32,
    /// Byte offset of the line in the scene text.
    line_offset: usize,
    ascii: bool,
    /// For non-ASCII lines: characters counted in the first `counted_bytes`
    /// bytes (fields are visited left to right, so counting stays linear).
    counted_bytes: usize,
    counted_chars: usize,
}

impl<'a> Fields<'a> {
    /// The 1-based character column of byte offset `byte` in the line.
    fn column(&mut self, byte: usize) -> u32 {
        let chars = if self.ascii {
            byte
        } else {
            if byte < self.counted_bytes {
                self.counted_bytes = 0;
                self.counted_chars = 0;
            }
            self.counted_chars += self.text[self.counted_bytes..byte].chars().count();
            self.counted_bytes = byte;
            self.counted_chars
        };
        u32::try_from(chars).unwrap_or(u32::MAX).saturating_add(1)
    }

    /// A span covering bytes `start..end` of the line.
    fn span_of(&mut self, start: usize, end: usize) -> Span {
        let column = self.column(start);
        let len = if self.ascii {
            end - start
        } else {
            self.text[start..end].chars().count()
        };
        Span::new(self.line, column, u32::try_from(len).unwrap_or(u32::MAX))
            .with_bytes(self.line_offset + start..self.line_offset + end)
    }

    /// A zero-length span just after `after`, the last field read so far
    /// (where a missing field would go), or at the line's start.
    pub fn end_span(&self, after: Option<Span>) -> Span {
        match after {
            Some(span) => span.end(),
            None => Span::new(self.line, 1, 0).with_bytes(self.line_offset..self.line_offset),
        }
    }

    /// The byte offset in the line just after `field` (a field of this line).
    fn offset_after(&self, field: &Field<'a>) -> usize {
        field.text.as_ptr() as usize - self.text.as_ptr() as usize + field.text.len()
    }

    /// The text from the start of `first` to the end of `last` (both fields of this line).
    pub fn joined(&self, first: &Field<'a>, last: &Field<'a>) -> Field<'a> {
        let start = first.text.as_ptr() as usize - self.text.as_ptr() as usize;
        let end = self.offset_after(last);
        Field {
            text: &self.text[start..end],
            span: first.span.to(last.span),
        }
    }
}

impl<'a> Iterator for Fields<'a> {
    type Item = Field<'a>;

    fn next(&mut self) -> Option<Field<'a>> {
        let bytes = self.text.as_bytes();
        let mut start = self.position;
        while start < bytes.len() && is_blank(bytes[start]) {
            start += 1;
        }
        // `#` at the start of the line or after a blank begins a comment.
        if start >= bytes.len() || bytes[start] == b'#' {
            self.position = bytes.len();
            return None;
        }
        let mut end = start + 1;
        while end < bytes.len() && !is_blank(bytes[end]) {
            end += 1;
        }
        self.position = end;
        Some(Field {
            text: &self.text[start..end],
            span: self.span_of(start, end),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(line: &str) -> Vec<&str> {
        Line {
            number: 1,
            text: line,
            offset: 0,
        }
        .fields()
        .map(|f| f.text)
        .collect()
    }

    #[test]
    fn fields_are_split_on_spaces_and_tabs() {
        assert_eq!(texts("sp\t0,0,0   5 \t255,0,0\t"), ["sp", "0,0,0", "5", "255,0,0"]);
    }

    #[test]
    fn trailing_comment_after_a_blank_is_dropped() {
        assert_eq!(texts("sp 0,0,0 5 #red one"), ["sp", "0,0,0", "5"]);
        assert_eq!(texts("M a#b 1,2,3 0"), ["M", "a#b", "1,2,3", "0"]);
        assert!(texts("   # only a comment").is_empty());
    }

    #[test]
    fn columns_are_characters_not_bytes() {
        let fields: Vec<Field> = Line {
            number: 3,
            text: "é\tsp ü",
            offset: 0,
        }
        .fields()
        .collect();
        assert_eq!(fields[0].span, Span::new(3, 1, 1));
        assert_eq!(fields[1].span, Span::new(3, 3, 2));
        assert_eq!(fields[2].span, Span::new(3, 6, 1));
    }

    #[test]
    fn byte_ranges_slice_the_whole_text() {
        let text = "A 1\r\n# c\n  é\tsp ü\n\nC 2,\t3 ";
        let mut count = 0;
        for line in lines(text) {
            let fields = line.fields();
            let mut last = None;
            for field in fields.clone() {
                let range = field.span.byte_range().expect("the lexer knows the bytes");
                assert_eq!(&text[range], field.text, "{:?}", field.span);
                last = Some(field);
                count += 1;
            }
            let end = fields.end_span(last.map(|f| f.span)).byte_range();
            let last = last.expect("a line has a field");
            let after = last.span.byte_range().map(|r| r.end..r.end);
            assert_eq!(end, after, "a missing field goes just after the last one");
        }
        assert_eq!(count, 8);
        let line = lines(text).last().expect("the `C` line");
        let all: Vec<Field> = line.fields().collect();
        let joined = line.fields().joined(&all[1], &all[2]);
        assert_eq!(joined.span.byte_range().map(|r| &text[r]), Some("2,\t3"));
    }

    #[test]
    fn lines_skip_blanks_and_comments_and_strip_cr() {
        let found: Vec<(u32, &str)> = lines("A 1\r\n\n  \t\n# c\nC 2\r\nL")
            .map(|l| (l.number, l.text))
            .collect();
        assert_eq!(found, [(1, "A 1"), (5, "C 2"), (6, "L")]);
    }

    #[test]
    fn joined_field_covers_both_ends() {
        let line = Line {
            number: 1,
            text: "sp 0, 0, 1 5",
            offset: 0,
        };
        let fields: Vec<Field> = line.fields().collect();
        let joined = line.fields().joined(&fields[1], &fields[3]);
        assert_eq!(joined.text, "0, 0, 1");
        assert_eq!(joined.span, Span::new(1, 4, 7));
    }
}
