//! The documents the client has open: their text as the client last sent
//! it (whole or as incremental edits), its version, its line index, and
//! its analysis, made when first asked for after a change.

use crate::encoding::{Encoding, LineIndex};
use lsp_types::TextDocumentContentChangeEvent;
use minirt_editor::Analysis;
use std::cell::OnceCell;
use std::path::PathBuf;
use std::sync::Arc;

/// One open document.
#[derive(Debug)]
pub struct Document {
    /// Its URI, as the client wrote it.
    pub uri: String,
    /// Its file, for a `file:` URI.
    pub path: Option<PathBuf>,
    /// Its text.
    text: Arc<str>,
    /// The client's version of it.
    pub version: i32,
    /// Where its lines start.
    index: LineIndex,
    /// Its analysis, once asked for.
    analysis: OnceCell<Arc<Analysis>>,
}

impl Document {
    /// The document `uri` with `text` at `version`.
    pub fn new(uri: String, text: &str, version: i32) -> Document {
        Document {
            path: crate::uri::to_path(&uri),
            uri,
            index: LineIndex::new(text),
            text: Arc::from(text),
            version,
            analysis: OnceCell::new(),
        }
    }

    /// Its text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Its text, shared (for the checker thread).
    pub fn shared_text(&self) -> Arc<str> {
        self.text.clone()
    }

    /// Its line index.
    pub fn index(&self) -> &LineIndex {
        &self.index
    }

    /// Its analysis (made now if the text changed since the last one).
    pub fn analysis(&self) -> Arc<Analysis> {
        self.analysis
            .get_or_init(|| Arc::new(Analysis::new(self.text.clone())))
            .clone()
    }

    /// Applies the client's `changes`, in order, and takes `version`.
    /// A change without a range replaces the whole text; a range is clamped
    /// into the text as it is at that change.
    pub fn apply(&mut self, changes: Vec<TextDocumentContentChangeEvent>, version: i32, encoding: Encoding) {
        let mut text = String::from(&*self.text);
        let mut index = self.index.clone();
        for change in changes {
            match change.range {
                Some(range) => {
                    let bytes = index.bytes(&text, range, encoding);
                    text.replace_range(bytes, &change.text);
                }
                None => text = change.text,
            }
            index = LineIndex::new(&text);
        }
        self.text = Arc::from(text);
        self.index = index;
        self.version = version;
        self.analysis = OnceCell::new();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lsp_types::{Position, Range};

    fn change(range: Option<((u32, u32), (u32, u32))>, text: &str) -> TextDocumentContentChangeEvent {
        TextDocumentContentChangeEvent {
            range: range.map(|((l1, c1), (l2, c2))| Range::new(Position::new(l1, c1), Position::new(l2, c2))),
            range_length: None,
            text: text.to_string(),
        }
    }

    #[test]
    fn incremental_changes_apply_in_order() {
        let mut document = Document::new("file:///a.rt".into(), "sph 1\nA 0.2 9,9,9\n", 1);
        document.apply(
            vec![
                change(Some(((0, 2), (0, 3))), ""),
                change(Some(((1, 2), (1, 5))), "0.3"),
            ],
            2,
            Encoding::Utf16,
        );
        assert_eq!(document.text(), "sp 1\nA 0.3 9,9,9\n");
        assert_eq!(document.version, 2);
        assert_eq!(document.analysis().lines().len(), 2);
        document.apply(vec![change(None, "C 0,0,0 0,0,1 70")], 3, Encoding::Utf16);
        assert_eq!(document.analysis().lines()[0].doc.map(|d| d.identifier), Some("C"));
        assert_eq!(document.path, Some(PathBuf::from("/a.rt")));
    }

    #[test]
    fn ranges_outside_the_text_or_reversed_are_clamped() {
        let mut document = Document::new("untitled:1".into(), "é𝄞\n", 1);
        document.apply(
            vec![
                change(Some(((9, 9), (12, 0))), "end"),
                change(Some(((0, 2), (0, 1))), "-"),
            ],
            2,
            Encoding::Utf16,
        );
        assert_eq!(document.text(), "é-𝄞\nend");
        assert_eq!(document.path, None);
    }
}
