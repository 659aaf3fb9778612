//! Text cut into chunks of whole lines, on the ground floor of the crate:
//! the OBJ reader (`mesh/obj_chunks.rs`) and the `.rt` reader
//! (`format/chunked.rs`) both parse a large file's chunks side by side on
//! the threads of `threads.rs` and put the results together in file
//! order. A chunk always ends just after a `\n` (or at the end of the
//! text), so no line, and no `\r\n`, is ever split, and each chunk of a
//! `str` is a `str` too (a `\n` byte is never inside a UTF-8 character).

use std::ops::Range;

/// `bytes` cut into ranges of about `chunk_bytes` (at least one byte),
/// each ending just after a line end (the last one at the end of the
/// file); together they cover `bytes` in order. No range for empty `bytes`.
pub(crate) fn chunk_ranges(bytes: &[u8], chunk_bytes: usize) -> Vec<Range<usize>> {
    let mut ranges = Vec::new();
    let mut start = 0;
    while start < bytes.len() {
        let cut = (start + chunk_bytes.max(1)).min(bytes.len());
        let end = bytes[cut..]
            .iter()
            .position(|&byte| byte == b'\n')
            .map_or(bytes.len(), |offset| cut + offset + 1);
        ranges.push(start..end);
        start = end;
    }
    ranges
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_end_at_line_ends_and_cover_the_file() {
        let text = b"v 1 2 3\nv 4 5 6\n\nf 1 2 3";
        for size in [0, 1, 3, 8, 100] {
            let ranges = chunk_ranges(text, size);
            assert_eq!(ranges.first().map(|r| r.start), Some(0));
            assert_eq!(ranges.last().map(|r| r.end), Some(text.len()));
            for pair in ranges.windows(2) {
                assert_eq!(pair[0].end, pair[1].start);
                assert_eq!(text[pair[0].end - 1], b'\n');
            }
        }
        assert!(chunk_ranges(b"", 4).is_empty());
        assert_eq!(chunk_ranges(b"\n\n\n", 1), [0..2, 2..3]);
    }
}
