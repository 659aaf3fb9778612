//! Hover and completion for the page's editor, from the same editor crate
//! as `minirt lsp` (`minirt-editor`, the element docs): the answers as
//! JSON with UTF-16 offsets (CodeMirror's), the hover in the Markdown the
//! language server sends, completions of identifiers (plain lines with
//! their required fields), names, and the files the page holds.

use minirt_editor::completion::{self, CompletionKind};
use minirt_editor::{hover, Analysis, NameList};
use serde::Serialize;

/// A hover, placed in the text.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct HoverAnswer {
    /// Start of the word it is about, in UTF-16 code units.
    pub from: usize,
    /// Its end.
    pub to: usize,
    /// What to show, in Markdown.
    pub markdown: String,
}

/// One completion, placed in the text.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct CompletionAnswer {
    /// What the list shows.
    pub label: String,
    /// `"keyword"`, `"variable"`, `"file"` or `"folder"` (CodeMirror's icon names).
    pub kind: &'static str,
    /// One line beside it.
    pub detail: String,
    /// Longer docs, in Markdown.
    pub info: Option<String>,
    /// Start of the text it replaces, in UTF-16 code units.
    pub from: usize,
    /// Its end.
    pub to: usize,
    /// The text inserted.
    pub apply: String,
}

/// The byte offset of UTF-16 offset `units` in `text` (clamped, at a character's start).
pub fn byte_of(text: &str, units: usize) -> usize {
    let mut counted = 0;
    for (at, c) in text.char_indices() {
        if counted >= units || counted + c.len_utf16() > units {
            return at;
        }
        counted += c.len_utf16();
    }
    text.len()
}

/// The UTF-16 offset of byte `byte` of `text`.
fn units_of(text: &str, byte: usize) -> usize {
    let mut end = byte.min(text.len());
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    text[..end].encode_utf16().count()
}

/// The hover at UTF-16 offset `at` of `text`.
pub fn hover_at(text: &str, at: usize) -> Option<HoverAnswer> {
    let found = hover::hover(&Analysis::new(text), byte_of(text, at))?;
    Some(HoverAnswer {
        from: units_of(text, found.range.start),
        to: units_of(text, found.range.end),
        markdown: found.markdown,
    })
}

/// The completions at UTF-16 offset `at` of `text`, paths among `files`.
pub fn complete_at<'f>(text: &str, at: usize, files: impl IntoIterator<Item = &'f str>) -> Vec<CompletionAnswer> {
    let names = NameList::new(files);
    completion::complete(&Analysis::new(text), byte_of(text, at), &names)
        .into_iter()
        .map(|item| CompletionAnswer {
            kind: match item.kind {
                CompletionKind::Element => "keyword",
                CompletionKind::Material | CompletionKind::Texture => "variable",
                CompletionKind::File => "file",
                CompletionKind::Folder => "folder",
            },
            from: units_of(text, item.replace.start),
            to: units_of(text, item.replace.end),
            label: item.label,
            detail: item.detail,
            info: item.documentation,
            apply: item.plain,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hover_is_placed_in_utf16_units() {
        let text = "# 😀\nsp 0,0,0 2 255,0,0\n";
        let at = text.encode_utf16().count() - 10;
        let found = hover_at(text, at).expect("the diameter");
        assert!(found.markdown.starts_with("**sphere diameter — must be > 0**"));
        let units: Vec<u16> = text.encode_utf16().collect();
        assert_eq!(String::from_utf16_lossy(&units[found.from..found.to]), "2");
        assert_eq!(hover_at(text, 9999), None);
    }

    #[test]
    fn completions_offer_lines_names_and_files() {
        let found = complete_at("s", 1, []);
        let sphere = found.iter().find(|c| c.label == "sp").expect("sp");
        assert_eq!(
            (sphere.apply.as_str(), sphere.from, sphere.to),
            ("sp 0,0,0 1 255,255,255", 0, 1)
        );
        let files = complete_at("TF earth ", 9, ["earth.png", "bunny.obj"]);
        assert_eq!(
            files.iter().map(|c| c.label.as_str()).collect::<Vec<_>>(),
            ["earth.png"]
        );
        assert_eq!(byte_of("é😀x", 3), 6, "after the pair");
        assert_eq!(byte_of("é😀x", 2), 2, "inside the pair: its start");
    }
}
