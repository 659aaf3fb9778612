//! The chunked reader against the line reader: the same desc (its Debug
//! text: every element, span, run and index) and the same diagnostics
//! (list and counts) on every scene of the repository and on generated
//! ones, with chunks from 1 byte up.

use super::*;
use crate::diagnostic::{Diagnostic, DiagnosticKind, MAX_KEPT_DIAGNOSTICS};
use std::fmt::Write as _;
use std::path::Path;

/// Chunk sizes tried on every text.
const SIZES: [usize; 9] = [1, 2, 3, 7, 64, 333, 4096, 65536, CHUNK_BYTES];

/// A collector holding `count` diagnostics found before the parse (the
/// CLI's file-name warning), so that the cap is reached at other places.
fn found_before(count: usize) -> Diagnostics {
    let mut diagnostics = Diagnostics::new();
    for _ in 0..count {
        diagnostics.push(Diagnostic::warning(DiagnosticKind::FileExtension, None, "before"));
    }
    diagnostics
}

/// Asserts that chunks of every size in `sizes` read `text` as the line
/// reader does, after `before` diagnostics.
fn assert_same_in(text: &str, what: &str, before: usize, sizes: &[usize]) {
    let mut one = found_before(before);
    let lines = format!("{:?}", super::super::parse_lines(text, &mut one));
    let one = format!("{one:?}");
    for &size in sizes {
        let mut many = found_before(before);
        let chunks = format!("{:?}", parse_in_chunks(text, &mut many, size));
        assert!(chunks == lines, "{what}: chunks of {size} bytes make another desc");
        assert!(
            format!("{many:?}") == one,
            "{what}: chunks of {size} bytes make other diagnostics"
        );
    }
}

/// [`assert_same_in`] with every size, after 0 and 1 diagnostics.
fn assert_same(text: &str, what: &str) {
    assert_same_in(text, what, 0, &SIZES);
    assert_same_in(text, what, 1, &SIZES[..4]);
}

/// Every `.rt` file under `dir`, skipping build output.
fn scene_files(dir: &Path, found: &mut Vec<std::path::PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if path.is_dir() {
            if !name.starts_with('.') && name != "target" && name != "node_modules" {
                scene_files(&path, found);
            }
        } else if name.ends_with(".rt") {
            found.push(path);
        }
    }
}

#[test]
fn every_scene_of_the_repository_reads_the_same_in_chunks() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = Vec::new();
    scene_files(&root, &mut files);
    assert!(files.len() >= 30, "the repository's scenes: {files:?}");
    for file in files {
        let text = std::fs::read_to_string(&file).expect("a scene of the repository");
        assert_same(&text, &file.display().to_string());
        // Its lines again with CRLF ends and without the last line end.
        let crlf = text.replace("\r\n", "\n").replace('\n', "\r\n");
        assert_same(&crlf, "with CRLF");
        assert_same(text.trim_end(), "without the last line end");
    }
}

/// A small deterministic generator (xorshift).
struct Random(u64);

impl Random {
    fn below(&mut self, n: u64) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0 % n
    }
}

/// `count` lines, mostly `tr` lines in runs of alike ones that colors,
/// names, other objects, comments, blank lines, error lines and
/// degenerate triangles break or interrupt, with every line end.
fn generated(count: usize, seed: u64) -> String {
    let mut random = Random(seed);
    let mut text = String::new();
    let mut color = 0;
    let mut names = 0;
    let colors = ["255,0,0", "0,255,0", "255,0,0 ", "10 , 20,30"];
    let name_sets = ["", " shiny", " shiny checks", " dull", " shiny checks bumps", " é"];
    for line in 0..count {
        if random.below(8) == 0 {
            color = random.below(colors.len() as u64) as usize;
        }
        if random.below(10) == 0 {
            names = random.below(name_sets.len() as u64) as usize;
        }
        let (x, y) = (line % 97, line / 97);
        match random.below(40) {
            0 => text.push_str("# a comment, tr 0,0,0 1,0,0 0,1,0 1,2,3"),
            1 => {}
            2 => text.push_str("   \t"),
            3 => write!(text, "tr {x},0,0 {x},1 0,0,1 {}", colors[color]).unwrap(),
            4 => write!(text, "tr 0,0,0 1,1,1 2,2,2 {}", colors[color]).unwrap(),
            5 => write!(text, "sp {x},{y},0 1 {}{}", colors[color], name_sets[names]).unwrap(),
            6 => text.push_str("A 0.2 255,255,255"),
            7 => write!(text, "L {x},10,0 0.5 # light {y}").unwrap(),
            8 => text.push_str("mesh model.obj 0,0,0 0,1,0 1 bad"),
            9 => write!(text, "mesh model{y}.obj 0,0,0 0,1,0 2 255,255,255{}", name_sets[names]).unwrap(),
            10 => text.push_str("mesh 79.1,0.6,18.0 0,350,0 0.5,0.5,0.5 81,81,81 x.obj"),
            11 => text.push_str("sph 0,0,0 1 255,0,0"),
            12 => write!(text, "tr {x},0,0 {x},1,0 0,0,{y} 300,0,0{}", name_sets[names]).unwrap(),
            13 => write!(text, "tr {x},0,0 {x},1,0 0,0,{y} {} a b c d", colors[color]).unwrap(),
            14 => text.push_str("C 0,0,-10 0,0,1 70 # é"),
            15 => text.push_str("M shiny 255,255,255 0.5"),
            16 => text.push_str("PT"),
            17 => text.push_str("DOF 0.1"),
            _ => write!(
                text,
                "tr {x},{y},0 {},{y},0 {x},{},0.5 {}{}",
                x + 1,
                y + 1,
                colors[color],
                name_sets[names]
            )
            .unwrap(),
        }
        text.push_str(match random.below(6) {
            0 => "\r\n",
            1 if line % 5 == 0 => " \t\n",
            _ => "\n",
        });
    }
    text
}

#[test]
fn generated_runs_and_errors_read_the_same_in_chunks() {
    for seed in 1..=6 {
        let text = generated(600, seed);
        assert_same(&text, &format!("generated, seed {seed}"));
        assert_same(text.trim_end(), &format!("generated, seed {seed}, no last line end"));
    }
}

#[test]
fn a_run_across_every_chunk_end_is_one_run() {
    let mut text = String::from("A 0.2 255,255,255\n");
    for line in 0..300 {
        writeln!(text, "tr {line},0,0 {line},1,0 0,0,1 200,100,0 shiny").unwrap();
    }
    let mut diagnostics = Diagnostics::new();
    let desc = parse_in_chunks(&text, &mut diagnostics, 1);
    assert_eq!(desc.objects.len(), 1);
    assert_eq!(desc.object_names.len(), 1);
    assert_eq!(
        desc.objects[0].shape,
        super::super::desc::ShapeDesc::Triangles { first: 0, count: 300 }
    );
    assert_same(&text, "one run");
    // Broken by a sphere, a color, names; interrupted by others that keep it.
    for between in [
        "sp 0,0,0 1 255,0,0\n",
        "tr 0,0,0 1,0,0 0,1,0 1,2,3 shiny\n",
        "tr 0,0,0 1,0,0 0,1,0 200,100,0\n",
        "tr 0,0,0 1,0,0 0,1,0 200,100,0 shiny other\n",
        "# a comment\n",
        "\n",
        "tr 0,0,0 1,0,0 0,1,0 200,100,0 shiny extra field\n",
        "tr 0,0,0 1,1,1 2,2,2 200,100,0 shiny\n",
        "L 0,10,0 0.5\n",
    ] {
        let mut broken = text.clone();
        for at in [40, 41, 150, 299] {
            let line_start = broken.match_indices('\n').nth(at).map_or(0, |(index, _)| index + 1);
            broken.insert_str(line_start, between);
        }
        assert_same(&broken, between);
    }
}

#[test]
fn beyond_the_kept_diagnostics_the_count_is_the_same() {
    let mut text = String::new();
    for line in 0..(MAX_KEPT_DIAGNOSTICS + 1200) {
        match line % 4 {
            0 => writeln!(text, "tr 0,0,0 1,{line},0 x 255,0,0").unwrap(),
            1 => writeln!(text, "sph {line}").unwrap(),
            2 => writeln!(text, "tr 0,0,0 1,0,0 {line},0,0 255,0,0").unwrap(),
            _ => writeln!(text, "C 0,0,0 0,0,1 70 1 2 3 4 5").unwrap(),
        }
    }
    let mut diagnostics = Diagnostics::new();
    parse_in_chunks(&text, &mut diagnostics, 7);
    assert!(diagnostics.len() > MAX_KEPT_DIAGNOSTICS + 400);
    assert_eq!(diagnostics.as_slice().len(), MAX_KEPT_DIAGNOSTICS);
    for before in [
        0,
        1,
        MAX_KEPT_DIAGNOSTICS - 1,
        MAX_KEPT_DIAGNOSTICS,
        MAX_KEPT_DIAGNOSTICS + 3,
    ] {
        assert_same_in(&text, "errors beyond the cap", before, &[1, 7, 4096, CHUNK_BYTES]);
    }
}

#[test]
fn edge_texts_read_the_same_in_chunks() {
    for (text, what) in [
        ("", "empty"),
        ("\n", "one line end"),
        ("\r\n\r\n", "CRLF line ends"),
        ("# only\n#comments\n   # here\n", "only comments"),
        ("# only comments, no line end", "a comment without a line end"),
        ("tr 0,0,0 1,0,0 0,1,0 1,2,3", "one tr without a line end"),
        (
            "tr 0,0,0 1,0,0 0,1,0 1,2,3\r\ntr 0,0,0 1,0,0 0,1,1 1,2,3\r",
            "CRLF and a last CR",
        ),
        ("\u{feff}A 0.2 255,255,255\n", "a byte-order mark"),
        ("é\u{1F600} tr\n\ttr 0,0,0 1,0,0 0,1,0 1,2,3 é\n", "non-ASCII columns"),
    ] {
        assert_same(text, what);
    }
}

#[test]
fn large_texts_are_read_in_chunks_and_small_ones_line_by_line() {
    let text = generated(60_000, 9);
    assert!(text.len() > CHUNK_BYTES.max(CHUNKED_FROM));
    let mut one = Diagnostics::new();
    let lines = format!("{:?}", super::super::parse_lines(&text, &mut one));
    let mut many = Diagnostics::new();
    assert!(format!("{:?}", super::super::parse(&text, &mut many)) == lines);
    assert_eq!(format!("{many:?}"), format!("{one:?}"));
    assert!(chunk_ranges(text.as_bytes(), CHUNK_BYTES).len() >= 2);
}
