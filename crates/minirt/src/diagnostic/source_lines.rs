//! The lines of a scene text a report shows, found in one pass over the
//! text (however many diagnostics point into it), each with its byte
//! offset so a span's byte range can be placed in it.

use std::collections::{BTreeMap, BTreeSet};

/// One line of the text, without its line ending.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct SourceLine<'s> {
    /// Byte offset of the line's start in the text.
    pub offset: usize,
    /// The line's text, without `\n` or `\r\n`.
    pub text: &'s str,
}

/// The wanted lines of one text, by 1-based number.
#[derive(Debug, Default)]
pub(super) struct SourceLines<'s> {
    lines: BTreeMap<u32, SourceLine<'s>>,
}

impl<'s> SourceLines<'s> {
    /// Finds the lines numbered `wanted` in `source`, reading it once and
    /// no further than the last of them.
    pub fn new(source: &'s str, wanted: impl IntoIterator<Item = u32>) -> Self {
        let wanted: BTreeSet<u32> = wanted.into_iter().collect();
        let mut lines = BTreeMap::new();
        let Some(&last) = wanted.last() else {
            return SourceLines { lines };
        };
        let mut offset = 0;
        for (number, raw) in (1u32..).zip(source.split('\n')) {
            if wanted.contains(&number) {
                let text = raw.strip_suffix('\r').unwrap_or(raw);
                lines.insert(number, SourceLine { offset, text });
            }
            if number >= last {
                break;
            }
            offset += raw.len() + 1;
        }
        SourceLines { lines }
    }

    /// Line `number`, if the text has it and it was wanted.
    pub fn get(&self, number: u32) -> Option<SourceLine<'s>> {
        self.lines.get(&number).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_wanted_lines_with_their_offsets() {
        let source = "A 1\r\nC 2\n\nsp 3\nL 4";
        let lines = SourceLines::new(source, [4, 2, 4, 9]);
        assert_eq!(lines.get(2), Some(SourceLine { offset: 5, text: "C 2" }));
        assert_eq!(
            lines.get(4),
            Some(SourceLine {
                offset: 10,
                text: "sp 3"
            })
        );
        assert_eq!(lines.get(1), None, "not wanted");
        assert_eq!(lines.get(9), None, "beyond the text");
        assert_eq!(&source[10..14], "sp 3");
    }

    #[test]
    fn nothing_wanted_reads_nothing() {
        assert_eq!(SourceLines::new("A 1\n", []).get(1), None);
    }
}
