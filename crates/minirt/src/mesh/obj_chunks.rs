//! The OBJ reader's fast path: a well-formed model read in chunks of whole
//! lines on all threads. Each chunk's lines are parsed on their own (the
//! numbers, the corners as written); then, chunk after chunk in file order,
//! their vertices are appended and their faces' indices resolved against
//! what was read above them, with the line reader's own rules
//! ([`resolved_index`], [`add_face`]), so the model is the one the line
//! reader makes. At the first thing that is not well formed the fast path
//! gives up (`None`) and [`read_obj`](super::read_obj) reads the file again
//! line by line, which says where and what: the fast path never has to
//! describe a fault.
//!
//! A 1,000,000-triangle model (73 MB of text) took 0.37 s to read line by
//! line and takes 0.26–0.30 s this way on two threads (`docs/benchmarks.md`,
//! session 6).

use super::obj::{
    add_face, corner_pieces, fields, is_usable_normal, line_text, numbers, resolved_index, uv_of, Corner, CornerForm,
    Limits, ObjModel, IGNORED_STATEMENTS, NORMAL_NUMBERS, UV_NUMBERS, VERTEX_NUMBERS,
};
use super::NO_INDEX;
use crate::chunks::chunk_ranges;
use glam::{DVec3, Vec2};
use std::io::Read;
use std::ops::Range;

/// Bytes per chunk, about (each ends at a line end).
const CHUNK_BYTES: usize = 1 << 20;
/// Chunks parsed side by side before they are added to the model: bounds
/// the memory held by parsed lines not yet added (two groups at a time,
/// about 8 MB of records for 4 MB of text each). The text is read a group
/// at a time too, so a model of any size holds two groups of its text.
const CHUNKS_AT_ONCE: usize = 4;

/// The model `reader` gives when it is well formed and within `limits`;
/// `None` otherwise, or when it cannot be read to its end (the line reader
/// then says why).
pub(super) fn read_well_formed(reader: impl Read + Send, limits: Limits) -> Option<ObjModel> {
    read_in_chunks(reader, limits, CHUNK_BYTES)
}

/// [`read_well_formed`] with chunks of about `chunk_bytes` (small ones in tests).
fn read_in_chunks(reader: impl Read + Send, limits: Limits, chunk_bytes: usize) -> Option<ObjModel> {
    let chunk_bytes = chunk_bytes.max(1);
    let mut groups = LineGroups::new(reader, CHUNKS_AT_ONCE * chunk_bytes);
    let parse_group = |text: &[u8]| parse_chunks(text, &chunk_ranges(text, chunk_bytes));
    let mut model = ObjModel::default();
    let mut lines_before = 0u32;
    let mut corners = Vec::new();
    let Some(first) = groups.next_group().ok()? else {
        return Some(model);
    };
    let mut parsed = parse_group(&first)?;
    drop(first);
    // Each group is added to the model while the next one is read and parsed.
    loop {
        let (next, added) = both(
            || groups.next_group().map(|text| text.map(|text| parse_group(&text))),
            || {
                parsed.iter().try_fold(lines_before, |lines, chunk| {
                    add_chunk(&mut model, chunk, lines, limits, &mut corners)?;
                    Some(lines.saturating_add(chunk.lines))
                })
            },
        );
        lines_before = added?;
        match next.ok()? {
            Some(next) => parsed = next?,
            None => return Some(model),
        }
    }
}

/// A model's text in groups of whole lines, read as they are asked for.
struct LineGroups<R> {
    reader: R,
    /// Bytes per group, about (a group ends at the last line end in what was read).
    group_bytes: usize,
    /// Bytes read after the last group's final line end.
    rest: Vec<u8>,
    /// Set once the reader has given its last byte.
    finished: bool,
}

impl<R: Read> LineGroups<R> {
    fn new(reader: R, group_bytes: usize) -> Self {
        LineGroups {
            reader,
            group_bytes,
            rest: Vec::new(),
            finished: false,
        }
    }

    /// The next group: the text up to the last line end once at least
    /// `group_bytes` bytes are read (more when a line is longer), or the rest
    /// of the text at its end; `None` after the last.
    fn next_group(&mut self) -> std::io::Result<Option<Vec<u8>>> {
        let mut text = std::mem::take(&mut self.rest);
        let mut searched = 0;
        loop {
            if let Some(end) = text[searched..].iter().rposition(|&byte| byte == b'\n') {
                if text.len() >= self.group_bytes {
                    self.rest = text.split_off(searched + end + 1);
                    return Ok(Some(text));
                }
            }
            if self.finished {
                return Ok((!text.is_empty()).then_some(text));
            }
            searched = text.len();
            let wanted = self.group_bytes as u64;
            let read = (&mut self.reader).take(wanted).read_to_end(&mut text)?;
            self.finished = (read as u64) < wanted;
        }
    }
}

/// `(left(), right())`, side by side with the `parallel` feature.
fn both<A: Send, B: Send>(left: impl FnOnce() -> A + Send, right: impl FnOnce() -> B + Send) -> (A, B) {
    #[cfg(feature = "parallel")]
    {
        rayon::join(left, right)
    }
    #[cfg(not(feature = "parallel"))]
    {
        (left(), right())
    }
}

/// Parses each of `ranges` of `bytes`, side by side on rayon's threads with
/// the `parallel` feature; `None` when one is not well formed.
fn parse_chunks(bytes: &[u8], ranges: &[Range<usize>]) -> Option<Vec<ParsedChunk>> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        ranges
            .par_iter()
            .with_max_len(1)
            .map(|range| parse_chunk(&bytes[range.clone()]))
            .collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        ranges.iter().map(|range| parse_chunk(&bytes[range.clone()])).collect()
    }
}

/// A chunk's lines as written, before the model is known.
#[derive(Default)]
struct ParsedChunk {
    positions: Vec<DVec3>,
    normals: Vec<DVec3>,
    uvs: Vec<Vec2>,
    faces: Vec<ParsedFace>,
    /// Every face's corners as written: vertex, (u, v) and normal index
    /// (0 where the corner has none: 0 is no index a well-formed file writes;
    /// one beyond `i32` is out of range in any model within the limits).
    corners: Vec<[i32; 3]>,
    /// Lines in the chunk.
    lines: u32,
}

/// A face as written.
struct ParsedFace {
    /// Its line, 0-based within the chunk.
    line: u32,
    /// Where its corners end in [`ParsedChunk::corners`] (they start where the previous face's end).
    corners_end: u32,
    form: CornerForm,
    /// How many `v`, `vt` and `vn` the chunk had read before it.
    before: [u32; 3],
}

/// The lines of one chunk; `None` at the first one that is not well formed.
fn parse_chunk(bytes: &[u8]) -> Option<ParsedChunk> {
    let mut chunk = ParsedChunk::default();
    let body = bytes.strip_suffix(b"\n").unwrap_or(bytes);
    for raw in body.split(|&byte| byte == b'\n') {
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        if let Some(text) = line_text(raw).ok()? {
            parse_line(&mut chunk, text)?;
        }
        chunk.lines += 1;
    }
    Some(chunk)
}

/// One line into `chunk`; `None` when it is not well formed.
fn parse_line(chunk: &mut ParsedChunk, text: &str) -> Option<()> {
    let mut fields = fields(text);
    let Some(keyword) = fields.next() else {
        return Some(());
    };
    match keyword.text {
        "v" => {
            let values = numbers(keyword, fields, VERTEX_NUMBERS).ok()?;
            chunk.positions.push(DVec3::new(values[0], values[1], values[2]));
        }
        "vn" => {
            let values = numbers(keyword, fields, NORMAL_NUMBERS).ok()?;
            let normal = DVec3::new(values[0], values[1], values[2]);
            is_usable_normal(normal).then_some(())?;
            chunk.normals.push(normal);
        }
        "vt" => {
            let values = numbers(keyword, fields, UV_NUMBERS).ok()?;
            chunk.uvs.push(uv_of(&values));
        }
        "f" => {
            let first_corner = chunk.corners.len();
            let mut form = None;
            for field in fields {
                let (position, uv, normal) = corner_pieces(field.text)?;
                let written = |piece: Option<&str>| match piece {
                    None => Some(0),
                    Some(piece) => piece.parse::<i32>().ok().filter(|&index| index != 0),
                };
                let corner = [written(Some(position))?, written(uv)?, written(normal)?];
                let corner_form = CornerForm {
                    uv: uv.is_some(),
                    normal: normal.is_some(),
                };
                (*form.get_or_insert(corner_form) == corner_form).then_some(())?;
                chunk.corners.push(corner);
            }
            (chunk.corners.len() - first_corner >= 3).then_some(())?;
            let count = |items: usize| u32::try_from(items).ok();
            chunk.faces.push(ParsedFace {
                line: chunk.lines,
                corners_end: count(chunk.corners.len())?,
                form: form?,
                before: [
                    count(chunk.positions.len())?,
                    count(chunk.uvs.len())?,
                    count(chunk.normals.len())?,
                ],
            });
        }
        ignored if IGNORED_STATEMENTS.contains(&ignored) => {}
        _ => return None,
    }
    Some(())
}

/// Appends a parsed chunk (after `lines_before` lines) to `model`;
/// `None` when an index does not resolve or a limit is passed.
fn add_chunk(
    model: &mut ObjModel,
    chunk: &ParsedChunk,
    lines_before: u32,
    limits: Limits,
    corners: &mut Vec<Corner>,
) -> Option<()> {
    let before = [model.positions.len(), model.uvs.len(), model.normals.len()];
    let within = |count: usize, added: usize| count + added <= limits.vertices;
    (within(before[0], chunk.positions.len())
        && within(before[1], chunk.uvs.len())
        && within(before[2], chunk.normals.len()))
    .then_some(())?;
    model.positions.extend_from_slice(&chunk.positions);
    model.uvs.extend_from_slice(&chunk.uvs);
    model.normals.extend_from_slice(&chunk.normals);
    let mut start = 0;
    for face in &chunk.faces {
        let counts = [0, 1, 2].map(|kind| before[kind] + face.before[kind] as usize);
        let end = face.corners_end as usize;
        corners.clear();
        for &[position, uv, normal] in &chunk.corners[start..end] {
            let attribute = |present: bool, written: i32, count: usize| {
                if present {
                    resolved_index(written.into(), count)
                } else {
                    Some(NO_INDEX)
                }
            };
            corners.push(Corner {
                position: resolved_index(position.into(), counts[0])?,
                uv: attribute(face.form.uv, uv, counts[1])?,
                normal: attribute(face.form.normal, normal, counts[2])?,
            });
        }
        start = end;
        let line = lines_before.saturating_add(face.line).saturating_add(1);
        add_face(model, corners, face.form, line, limits).ok()?;
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::super::obj::read_obj_within;
    use super::*;
    use std::fmt::Write as _;

    /// A grid model of `side × side` vertices with every corner form,
    /// negative and positive indices, flat faces, comments, CRLF lines and
    /// ignored statements: what the line reader and the chunks must agree on.
    fn grid(side: usize) -> String {
        let mut text = String::from("# grid\r\nmtllib grid.mtl\no grid\n");
        for y in 0..side {
            for x in 0..side {
                let height = ((x * 7 + y * 3) % 5) as f64 * 0.1;
                writeln!(text, "v {x} {height} {y}").unwrap();
                writeln!(text, "vt {} {}", x as f64 / side as f64, y as f64 / side as f64).unwrap();
                if (x + y) % 2 == 0 {
                    writeln!(text, "vn 0 1 {}", x as f64 * 0.01).unwrap();
                }
            }
        }
        let index = |x: usize, y: usize| y * side + x + 1;
        for y in 0..side - 1 {
            for x in 0..side - 1 {
                let (a, b, c, d) = (index(x, y), index(x + 1, y), index(x + 1, y + 1), index(x, y + 1));
                match (x + 2 * y) % 4 {
                    0 => writeln!(text, "f {a}/{a} {b}/{b} {c}/{c} {d}/{d}").unwrap(),
                    1 => writeln!(text, "f {a}//1 {b}//2 {c}//1").unwrap(),
                    2 => writeln!(text, "f {a}/{a}/1 {c}/{c}/2 {d}/{d}/1 # a comment").unwrap(),
                    _ => writeln!(text, "f -1 -2 -3\ns off\nf {a} {b} {d}").unwrap(),
                }
            }
        }
        // A face without area (three vertices on a line).
        text.push_str("v 0 0 0\nv 1 0 0\nv 2 0 0\nf -1 -2 -3\n");
        text
    }

    #[test]
    fn chunks_read_the_model_the_line_reader_reads() {
        let limits = Limits::default();
        for side in [2, 7, 40] {
            let text = grid(side);
            let lines = read_obj_within(text.as_bytes(), limits).expect("a well-formed grid");
            assert!(lines.degenerate >= 1);
            for chunk_bytes in [1, 17, 256, 4096, CHUNK_BYTES] {
                let chunks = read_in_chunks(text.as_bytes(), limits, chunk_bytes);
                assert!(
                    chunks.as_ref() == Some(&lines),
                    "side {side}, chunks of {chunk_bytes} bytes"
                );
            }
        }
        let no_final_newline = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3";
        assert_eq!(
            read_in_chunks(no_final_newline.as_bytes(), limits, 9),
            Some(read_obj_within(no_final_newline.as_bytes(), limits).unwrap())
        );
        assert_eq!(read_in_chunks(&b""[..], limits, 9), Some(ObjModel::default()));
    }

    /// A reader giving at most `piece` bytes per call, failing after `fail_after` bytes if set.
    struct Trickle<'a> {
        text: &'a [u8],
        piece: usize,
        fail_after: Option<usize>,
        given: usize,
    }

    impl Read for Trickle<'_> {
        fn read(&mut self, buffer: &mut [u8]) -> std::io::Result<usize> {
            if self.fail_after.is_some_and(|limit| self.given >= limit) {
                return Err(std::io::Error::other("the disk went away"));
            }
            let count = self.piece.min(buffer.len()).min(self.text.len());
            buffer[..count].copy_from_slice(&self.text[..count]);
            self.text = &self.text[count..];
            self.given += count;
            Ok(count)
        }
    }

    #[test]
    fn a_model_read_in_pieces_of_any_size_is_the_same_model() {
        let limits = Limits::default();
        let text = grid(40).replace("\n", "\r\n") + "# no newline at the end";
        let whole = read_obj_within(text.as_bytes(), limits).expect("a well-formed grid");
        for piece in [1, 2, 5, 64, 1000] {
            for chunk_bytes in [1, 9, 300, 5000] {
                let reader = Trickle {
                    text: text.as_bytes(),
                    piece,
                    fail_after: None,
                    given: 0,
                };
                let model = read_in_chunks(reader, limits, chunk_bytes);
                assert!(
                    model.as_ref() == Some(&whole),
                    "pieces of {piece} bytes, chunks of {chunk_bytes}"
                );
            }
        }
        let failing = Trickle {
            text: text.as_bytes(),
            piece: 100,
            fail_after: Some(text.len() / 2),
            given: 0,
        };
        assert_eq!(
            read_in_chunks(failing, limits, 64),
            None,
            "a read error leaves it to the line reader"
        );
    }

    #[test]
    fn groups_end_at_line_ends_and_hold_the_whole_text() {
        let text = b"v 1 2 3\nv 4 5 6\n\nf 1 2 3\nvery long line without an end";
        for group_bytes in [1, 3, 8, 100] {
            let mut groups = LineGroups::new(&text[..], group_bytes);
            let mut joined = Vec::new();
            while let Some(group) = groups.next_group().expect("reading a slice") {
                assert!(!group.is_empty());
                let at_end = joined.len() + group.len() == text.len();
                assert!(at_end || group.ends_with(b"\n"), "{group_bytes}: {group:?}");
                joined.extend_from_slice(&group);
            }
            assert_eq!(joined, text);
        }
        assert_eq!(LineGroups::new(&b""[..], 4).next_group().expect("empty"), None);
    }

    #[test]
    fn anything_not_well_formed_is_left_to_the_line_reader() {
        let limits = Limits::default();
        let good = grid(7);
        for fault in [
            "v 0 x 0\n",
            "vn 0 0 0\n",
            "f 1 2\n",
            "f 1//1 2 3\n",
            "f 0 1 2\n",
            "f 1 2 99999\n",
            "f -99999 1 2\n",
            "curv 0 1\n",
            "f 1/ 1/1/1/1 1\n",
        ] {
            let text = format!("{good}{fault}{good}");
            assert_eq!(read_in_chunks(text.as_bytes(), limits, 64), None, "{fault:?}");
            assert!(read_obj_within(text.as_bytes(), limits).is_err(), "{fault:?}");
        }
        let mut garbage = good.into_bytes();
        garbage.extend_from_slice(&[0x80, 0xff, b'\n']);
        assert_eq!(read_in_chunks(garbage.as_slice(), limits, 64), None);
        let small = Limits {
            vertices: 3,
            triangles: 1,
        };
        assert_eq!(
            read_in_chunks(&b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"[..], small, 4),
            None
        );
        assert_eq!(
            read_in_chunks(&b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\n"[..], small, 4),
            None
        );
    }
}
