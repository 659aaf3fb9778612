//! Completion: what may be typed at the cursor. At the start of a line,
//! every identifier, with a snippet of its required fields (placeholders
//! from the element docs); in a material or texture slot, the names the
//! file defines; in a `TF`, `B` or `mesh` path, the files beside the scene
//! ([`FileNames`]).

use crate::analysis::Analysis;
use crate::files::{FileName, FileNames};
use crate::markdown;
use minirt::format::elements::{self, ElementDoc, FieldDoc, FieldKind, Namespace, PathKind};
use std::ops::Range;

/// What a completion inserts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompletionKind {
    /// An identifier starting an element line.
    Element,
    /// A material name.
    Material,
    /// A texture or bump-map name.
    Texture,
    /// A file.
    File,
    /// A folder (its name ends in `/`).
    Folder,
}

/// One proposal.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Completion {
    /// What the list shows, and what is matched against the typed text.
    pub label: String,
    /// What it is.
    pub kind: CompletionKind,
    /// One line beside the label (an element's syntax, a name's definition).
    pub detail: String,
    /// Longer docs, in Markdown, if any.
    pub documentation: Option<String>,
    /// The bytes it replaces (the word typed so far).
    pub replace: Range<usize>,
    /// The text inserted, with `${1:…}` tab stops, for editors that take snippets.
    pub snippet: String,
    /// The text inserted by editors that do not.
    pub plain: String,
}

/// Blanks that separate fields.
fn is_blank(c: char) -> bool {
    c == ' ' || c == '\t'
}

/// The proposals at byte `offset`.
pub fn complete(analysis: &Analysis, offset: usize, files: &dyn FileNames) -> Vec<Completion> {
    let text = analysis.text();
    let Some(before) = text.get(..offset) else {
        return Vec::new();
    };
    let line_start = before.rfind('\n').map_or(0, |at| at + 1);
    let typed = &before[line_start..];
    let line_end = text[offset..].find('\n').map_or(text.len(), |at| offset + at);
    let after = text[offset..line_end].trim_end_matches('\r');
    let word_start = typed.rfind(is_blank).map_or(0, |at| at + 1);
    let word = &typed[word_start..];
    let replace = line_start + word_start..offset;
    let words: Vec<&str> = typed[..word_start].split(is_blank).filter(|w| !w.is_empty()).collect();
    if word.starts_with('#') || words.iter().any(|w| w.starts_with('#')) {
        return Vec::new();
    }
    let Some(identifier) = words.first() else {
        let bare = after.chars().all(is_blank);
        return identifier_completions(replace, bare);
    };
    let Some(doc) = elements::find(identifier) else {
        return Vec::new();
    };
    match doc.field(words.len() - 1).map(|field| field.kind) {
        Some(FieldKind::Uses(namespace)) => name_completions(analysis, namespace, replace),
        Some(FieldKind::Path(kind)) => path_completions(files, kind, word, replace),
        _ => Vec::new(),
    }
}

/// `text` safe inside a snippet placeholder.
fn escaped(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '$' | '}' | '\\') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// The snippet and plain text of a whole line of `doc`: its required fields
/// as tab stops.
fn line_snippet(doc: &ElementDoc) -> (String, String) {
    let required: Vec<&FieldDoc> = doc.required().collect();
    let mut snippet = doc.identifier.to_string();
    let mut plain = doc.identifier.to_string();
    for (stop, field) in required.iter().enumerate() {
        snippet.push_str(&format!(" ${{{}:{}}}", stop + 1, escaped(field.placeholder)));
        plain.push(' ');
        plain.push_str(field.placeholder);
    }
    if required.is_empty() {
        snippet.push_str("$0");
    }
    (snippet, plain)
}

/// Every identifier: whole lines on a `bare` line, else the word alone.
fn identifier_completions(replace: Range<usize>, bare: bool) -> Vec<Completion> {
    elements::all()
        .iter()
        .map(|doc| {
            let (snippet, plain) = if bare {
                line_snippet(doc)
            } else {
                (doc.identifier.to_string(), doc.identifier.to_string())
            };
            Completion {
                label: doc.identifier.to_string(),
                kind: CompletionKind::Element,
                detail: format!("{} — {}", doc.name, doc.syntax()),
                documentation: Some(markdown::element(doc)),
                replace: replace.clone(),
                snippet,
                plain,
            }
        })
        .collect()
}

/// The names `namespace` defines, each with its definition line.
fn name_completions(analysis: &Analysis, namespace: Namespace, replace: Range<usize>) -> Vec<Completion> {
    let kind = match namespace {
        Namespace::Material => CompletionKind::Material,
        Namespace::Texture => CompletionKind::Texture,
    };
    analysis
        .defined(namespace)
        .into_iter()
        .map(|(name, site)| {
            let line = &analysis.lines()[site.line];
            Completion {
                label: name.to_string(),
                kind,
                detail: analysis.slice(&line.range).trim().to_string(),
                documentation: None,
                replace: replace.clone(),
                snippet: escaped(name),
                plain: name.to_string(),
            }
        })
        .collect()
}

/// True when `name` is a file `kind` may name.
fn fits(name: &str, kind: PathKind) -> bool {
    let lower = name.to_ascii_lowercase();
    kind.extensions()
        .iter()
        .any(|extension| lower.rsplit_once('.').is_some_and(|(_, ending)| ending == *extension))
}

/// The files and folders in the folder `word` has typed so far.
fn path_completions(files: &dyn FileNames, kind: PathKind, word: &str, replace: Range<usize>) -> Vec<Completion> {
    let (folder, stem) = match word.rfind('/') {
        Some(at) => (&word[..=at], &word[at + 1..]),
        None => ("", word),
    };
    let replace = replace.start + folder.len()..replace.end;
    let show_hidden = stem.starts_with('.');
    let mut found: Vec<Completion> = files
        .list(folder)
        .into_iter()
        .filter(|entry| show_hidden || !entry.name.starts_with('.'))
        .filter(|entry| entry.is_dir || fits(&entry.name, kind))
        .map(|FileName { name, is_dir }| {
            let (label, kind) = if is_dir {
                (format!("{name}/"), CompletionKind::Folder)
            } else {
                (name, CompletionKind::File)
            };
            Completion {
                detail: format!("{folder}{label}"),
                snippet: escaped(&label),
                plain: label.clone(),
                label,
                kind,
                documentation: None,
                replace: replace.clone(),
            }
        })
        .collect();
    found.sort_by(|a, b| a.label.cmp(&b.label));
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::files::NameList;

    fn labels(text: &str, offset: usize, files: &dyn FileNames) -> Vec<String> {
        complete(&Analysis::new(text), offset, files)
            .into_iter()
            .map(|c| c.label)
            .collect()
    }

    #[test]
    fn a_line_start_offers_every_identifier_with_a_snippet() {
        let text = "A 0.2 255,255,255\ns";
        let found = complete(&Analysis::new(text), text.len(), &NameList::default());
        assert_eq!(found.len(), elements::all().len());
        let sphere = found.iter().find(|c| c.label == "sp").expect("sp");
        assert_eq!(sphere.snippet, "sp ${1:0,0,0} ${2:1} ${3:255,255,255}");
        assert_eq!(sphere.plain, "sp 0,0,0 1 255,255,255");
        assert_eq!(sphere.replace, text.len() - 1..text.len());
        assert!(sphere.detail.starts_with("sphere — sp center diameter"));
        let editing = complete(&Analysis::new("s 0,0,0 1 9,9,9\n"), 1, &NameList::default());
        assert!(
            editing.iter().all(|c| c.snippet == c.label),
            "an identifier before fields is replaced alone"
        );
    }

    #[test]
    fn slots_offer_the_names_defined() {
        let text = "M shiny 1,1,1 0\nMA matte 1,1,1 0 1 0 1\nTC checks 0,0,0 9,9,9 1\nsp 0,0,0 1 9,9,9 ";
        let at_material = text.len();
        assert_eq!(labels(text, at_material, &NameList::default()), ["shiny", "matte"]);
        let text = format!("{text}shiny ch");
        let found = complete(&Analysis::new(text.as_str()), text.len(), &NameList::default());
        assert_eq!(found.iter().map(|c| c.label.as_str()).collect::<Vec<_>>(), ["checks"]);
        assert_eq!(&text[found[0].replace.clone()], "ch");
        assert!(
            labels("sp 0,0,0 1 ", 11, &NameList::default()).is_empty(),
            "a color is not completed"
        );
        assert!(labels("# sp 0,0,0 1 9,9,9 ", 19, &NameList::default()).is_empty());
    }

    #[test]
    fn paths_offer_files_of_the_right_kind() {
        let files = NameList::new(["earth.png", "models/bunny.obj", "models/skin.jpg", "notes.txt"]);
        assert_eq!(labels("TF e ", 5, &files), ["earth.png", "models/"]);
        assert_eq!(labels("mesh models/b", 13, &files), ["bunny.obj"]);
        let found = complete(&Analysis::new("B bumps models/s"), 16, &files);
        assert_eq!(found.iter().map(|c| c.label.as_str()).collect::<Vec<_>>(), ["skin.jpg"]);
        assert_eq!(found[0].replace, 15..16);
    }
}
