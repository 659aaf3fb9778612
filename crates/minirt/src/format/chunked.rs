//! The `.rt` reader for large texts: the text cut into chunks of whole
//! lines ([`crate::chunks`]), each chunk read on its own on
//! [`crate::threads`] by the line reader ([`read_lines`](super::read_lines),
//! its lines numbered and placed in the whole text) into a [`SceneDesc`]
//! and a [`Diagnostics`] of its own, then the chunks added in file order
//! ([`SceneDesc::append`], [`Diagnostics::append`]) exactly as one reader
//! going on line by line would have made them: the same elements, spans,
//! `tr` runs (across chunk ends too), diagnostics in the same order, the
//! same kept and counted ones. A text below [`CHUNKED_FROM`] bytes (every
//! hand-written scene) is read line by line, with no thread to start; so
//! is one beyond `u32::MAX` bytes, whose indices could not be moved on.
//! Without the `parallel` feature (the browser) the chunks are read one
//! after the other on the calling thread, with the same result.
//!
//! Chunks are read [`CHUNKS_AT_ONCE`] at a time and added before the next
//! ones are read: the descs and diagnostics held apart stay bounded (at
//! most [`MAX_KEPT_DIAGNOSTICS`](crate::diagnostic::MAX_KEPT_DIAGNOSTICS)
//! diagnostics a chunk).

use super::desc::SceneDesc;
use super::lexer;
use crate::chunks::chunk_ranges;
use crate::diagnostic::Diagnostics;
use crate::threads::{map_blocks, Threads};
use std::ops::Range;

/// Bytes per chunk, about (each ends at a line end).
const CHUNK_BYTES: usize = 1 << 20;
/// Texts shorter than this are read line by line on the calling thread.
const CHUNKED_FROM: usize = 256 << 10;
/// Chunks read side by side before they are added.
const CHUNKS_AT_ONCE: usize = 16;

/// [`super::parse`]: `text` in chunks on all threads when it is large,
/// else line by line.
pub(super) fn parse<'a>(text: &'a str, diagnostics: &mut Diagnostics) -> SceneDesc<'a> {
    if text.len() < CHUNKED_FROM || u32::try_from(text.len()).is_err() {
        return super::parse_lines(text, diagnostics);
    }
    parse_in_chunks(text, diagnostics, CHUNK_BYTES)
}

/// One chunk: its bytes in the text and the lines above it.
struct Chunk {
    bytes: Range<usize>,
    lines_before: u32,
}

/// `text` read in chunks of about `chunk_bytes` (small ones in tests).
fn parse_in_chunks<'a>(text: &'a str, diagnostics: &mut Diagnostics, chunk_bytes: usize) -> SceneDesc<'a> {
    let ranges = chunk_ranges(text.as_bytes(), chunk_bytes);
    let line_ends = map_blocks(
        Threads::Current,
        &ranges,
        || (),
        |_, range| {
            text.as_bytes()[range.clone()]
                .iter()
                .filter(|&&byte| byte == b'\n')
                .count()
        },
    );
    // The line reader numbers lines with a saturating count; so does this.
    let mut lines_before = 0u32;
    let chunks: Vec<Chunk> = ranges
        .into_iter()
        .zip(line_ends)
        .map(|(bytes, ends)| {
            let chunk = Chunk { bytes, lines_before };
            lines_before = lines_before.saturating_add(u32::try_from(ends).unwrap_or(u32::MAX));
            chunk
        })
        .collect();
    let mut desc = SceneDesc::default();
    for group in chunks.chunks(CHUNKS_AT_ONCE) {
        let read = map_blocks(Threads::Current, group, || (), |_, chunk| read_chunk(text, chunk));
        for (chunk_desc, found) in read {
            desc.append(chunk_desc);
            diagnostics.append(found);
        }
    }
    desc
}

/// The elements and problems of one chunk's lines.
fn read_chunk<'a>(text: &'a str, chunk: &Chunk) -> (SceneDesc<'a>, Diagnostics) {
    let mut desc = SceneDesc::default();
    let mut diagnostics = Diagnostics::new();
    let lines = lexer::lines_after(
        text.get(chunk.bytes.clone()).unwrap_or(""),
        chunk.lines_before,
        chunk.bytes.start,
    );
    super::read_lines(lines, &mut desc, &mut diagnostics);
    (desc, diagnostics)
}

#[cfg(test)]
mod tests;
