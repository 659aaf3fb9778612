//! The library's diagnostics as the protocol's: the range of the field
//! (UTF-16 or UTF-8 columns), the severity, the kind as the code, the help
//! after the message, the notes as related information. A problem inside
//! a model file (a malformed OBJ line) is placed at the `mesh` line that
//! reads it, with the OBJ line as related information, and is also
//! published for the model file itself, with the `mesh` line as related
//! information. Problems beyond those listed end with one line saying how
//! many more there are, as `minirt check` ends.

use crate::encoding::{Encoding, LineIndex};
use crate::uri;
use lsp_types::{DiagnosticRelatedInformation, DiagnosticSeverity, Location, NumberOrString, Position, Range, Uri};
use minirt::diagnostic::{OtherFile, SceneError, Span};
use minirt::{Diagnostic, Severity};
use minirt_editor::check::Check;
use std::collections::BTreeMap;
use std::str::FromStr;

/// The scene a diagnostic is placed in.
pub struct Place<'a> {
    /// The scene's URI.
    pub uri: &'a str,
    /// Its text.
    pub text: &'a str,
    /// Its line index.
    pub index: &'a LineIndex,
    /// The client's encoding.
    pub encoding: Encoding,
}

impl Place<'_> {
    /// The protocol range of `span` in the scene.
    pub fn range(&self, span: Span) -> Range {
        let bytes = match span.byte_range() {
            Some(bytes) => bytes,
            None => {
                let start = self
                    .index
                    .offset(self.text, Position::new(span.line.saturating_sub(1), 0), Encoding::Utf8);
                let line = &self.text[start..];
                let from = char_offset(line, span.column.saturating_sub(1));
                let to = from + char_offset(&line[from..], span.len);
                start + from..start + to
            }
        };
        self.index.range(self.text, bytes, self.encoding)
    }
}

/// The byte offset of character `count` of `text` (its end when shorter).
fn char_offset(text: &str, count: u32) -> usize {
    text.char_indices().nth(count as usize).map_or(text.len(), |(at, _)| at)
}

/// The range of `span` in a file of another name whose line it points at is `line_text`.
fn range_in(other: &OtherFile, span: Span, encoding: Encoding) -> Range {
    let units = |text: &str| -> u32 {
        let count: usize = match encoding {
            Encoding::Utf16 => text.encode_utf16().count(),
            Encoding::Utf8 => text.len(),
        };
        u32::try_from(count).unwrap_or(u32::MAX)
    };
    let line = &other.line_text;
    let from = char_offset(line, span.column.saturating_sub(1));
    let to = from + char_offset(&line[from..], span.len);
    let number = span.line.saturating_sub(1);
    Range::new(
        Position::new(number, units(&line[..from])),
        Position::new(number, units(&line[..to])),
    )
}

/// A URI the protocol types accept (a placeholder for text that is not one).
pub fn parse_uri(text: &str) -> Uri {
    Uri::from_str(text)
        .or_else(|_| Uri::from_str("untitled:unnamed"))
        .unwrap_or_else(|_| unreachable!("a constant URI parses"))
}

/// The protocol's severity of `severity`.
fn severity(severity: Severity) -> DiagnosticSeverity {
    match severity {
        Severity::Error => DiagnosticSeverity::ERROR,
        Severity::Warning => DiagnosticSeverity::WARNING,
    }
}

/// The message with the help after it.
fn message(diagnostic: &Diagnostic) -> String {
    match &diagnostic.help {
        Some(help) => format!("{}\nhelp: {help}", diagnostic.message),
        None => diagnostic.message.clone(),
    }
}

/// One protocol diagnostic.
fn protocol(
    range: Range,
    of: &Diagnostic,
    message: String,
    related: Vec<DiagnosticRelatedInformation>,
) -> lsp_types::Diagnostic {
    lsp_types::Diagnostic {
        range,
        severity: Some(severity(of.severity)),
        code: Some(NumberOrString::String(format!("{:?}", of.kind))),
        source: Some("minirt".to_string()),
        message,
        related_information: (!related.is_empty()).then_some(related),
        ..lsp_types::Diagnostic::default()
    }
}

/// The diagnostics to publish: those of the scene, and those of the other
/// files (models) its problems point into, by URI.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Published {
    /// The scene's.
    pub scene: Vec<lsp_types::Diagnostic>,
    /// Each model file's, by URI.
    pub others: BTreeMap<String, Vec<lsp_types::Diagnostic>>,
}

/// `check`'s diagnostics of the scene at `place`.
pub fn convert(check: &Check, place: &Place<'_>) -> Published {
    let mut published = Published::default();
    let scene_uri = parse_uri(place.uri);
    let start = Range::new(Position::new(0, 0), Position::new(0, 0));
    for diagnostic in &check.diagnostics {
        let mut related = Vec::new();
        let mut text = message(diagnostic);
        for note in &diagnostic.notes {
            match note.span {
                Some(span) if diagnostic.file.is_none() => related.push(DiagnosticRelatedInformation {
                    location: Location::new(scene_uri.clone(), place.range(span)),
                    message: note.message.clone(),
                }),
                Some(_) => {}
                None => text.push_str(&format!("\nnote: {}", note.message)),
            }
        }
        match (&diagnostic.file, diagnostic.span) {
            (Some(other), Some(span)) => {
                let model_uri = uri::from_path(std::path::Path::new(&other.name));
                let model_range = range_in(other, span, place.encoding);
                let at_line = diagnostic.notes.first().and_then(|note| note.span);
                let scene_range = at_line.map_or(start, |span| place.range(span));
                let headline = format!("{}:{}:{}: {}", other.name, span.line, span.column, text);
                related.push(DiagnosticRelatedInformation {
                    location: Location::new(parse_uri(&model_uri), model_range),
                    message: diagnostic.message.clone(),
                });
                published
                    .scene
                    .push(protocol(scene_range, diagnostic, headline, related));
                let back = vec![DiagnosticRelatedInformation {
                    location: Location::new(scene_uri.clone(), scene_range),
                    message: "the `mesh` line that reads this model".to_string(),
                }];
                published
                    .others
                    .entry(model_uri)
                    .or_default()
                    .push(protocol(model_range, diagnostic, text, back));
            }
            (_, span) => {
                let range = span.map_or(start, |span| place.range(span));
                published.scene.push(protocol(range, diagnostic, text, related));
            }
        }
    }
    let omitted = SceneError {
        omitted: check.omitted,
        ..SceneError::new("", std::sync::Arc::from(""), Vec::new())
    };
    if let Some(line) = omitted.omitted_line() {
        published.scene.push(lsp_types::Diagnostic {
            range: start,
            severity: Some(DiagnosticSeverity::INFORMATION),
            source: Some("minirt".to_string()),
            message: line,
            ..lsp_types::Diagnostic::default()
        });
    }
    published
}

#[cfg(test)]
mod tests {
    use super::*;
    use minirt::{MemoryLoader, NoAssets};
    use minirt_editor::check::check;

    fn place<'a>(text: &'a str, index: &'a LineIndex, encoding: Encoding) -> Place<'a> {
        Place {
            uri: "file:///s/scene.rt",
            text,
            index,
            encoding,
        }
    }

    #[test]
    fn columns_count_utf16_units_and_help_follows_the_message() {
        let text = "A 0.2 255,255,255 # 𝄞é\nC 0,0,-5 0,0,1 70\n# 𝄞𝄞\n𝄞 1\nsph 0,0,0 1 9,9,9\nsp 0,0,0 1 9,9,9\n";
        let index = LineIndex::new(text);
        let found = check(text, None, &NoAssets);
        let published = convert(&found, &place(text, &index, Encoding::Utf16));
        let unknown = &published.scene[0];
        assert_eq!(
            unknown.range,
            Range::new(Position::new(3, 0), Position::new(3, 2)),
            "𝄞 is 2 units"
        );
        assert_eq!(unknown.code, Some(NumberOrString::String("UnknownIdentifier".into())));
        assert_eq!(unknown.severity, Some(DiagnosticSeverity::ERROR));
        let utf8 = convert(&found, &place(text, &index, Encoding::Utf8));
        assert_eq!(utf8.scene[0].range.end, Position::new(3, 4), "𝄞 is 4 bytes");
        let sph = &published.scene[1];
        assert_eq!(sph.range.start.line, 4);
        assert!(sph.message.ends_with("\nhelp: did you mean `sp`?"), "{}", sph.message);
    }

    #[test]
    fn notes_become_related_information() {
        let text = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nTC box 0,0,0 9,9,9 1\nsp 0,0,0 1 9,9,9 box\n";
        let index = LineIndex::new(text);
        let found = check(text, None, &NoAssets);
        let published = convert(&found, &place(text, &index, Encoding::Utf16));
        let related = published.scene[0].related_information.clone().unwrap_or_default();
        assert_eq!(related.len(), 1);
        assert_eq!(related[0].location.range.start, Position::new(2, 3));
        assert_eq!(related[0].message, "`box` is defined here");
    }

    #[test]
    fn a_broken_model_is_said_at_the_mesh_line_and_in_the_model() {
        let text = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nmesh m.obj 0,0,0 0,1,0 1 9,9,9\n";
        let loader: MemoryLoader = [("m.obj", b"v 0 0 0\nv 1 x 0\n".to_vec())].into_iter().collect();
        let index = LineIndex::new(text);
        let found = check(text, None, &loader);
        let published = convert(&found, &place(text, &index, Encoding::Utf16));
        let at_mesh = &published.scene[0];
        assert_eq!(at_mesh.range.start.line, 2);
        assert!(at_mesh.message.starts_with("m.obj:2:"), "{}", at_mesh.message);
        let related = at_mesh.related_information.clone().unwrap_or_default();
        assert!(related[0].location.uri.as_str().ends_with("/m.obj"));
        assert_eq!(related[0].location.range.start.line, 1);
        let (model, in_model) = published.others.iter().next().expect("the model's own");
        assert!(model.ends_with("/m.obj"));
        assert_eq!(in_model[0].range.start.line, 1);
    }

    #[test]
    fn problems_beyond_those_listed_are_counted() {
        let text = "sph 1\n".repeat(70);
        let index = LineIndex::new(&text);
        let found = check(&text, None, &NoAssets);
        let published = convert(&found, &place(&text, &index, Encoding::Utf16));
        let last = published.scene.last().map(|d| d.message.clone()).unwrap_or_default();
        assert_eq!(published.scene.len(), 51);
        assert_eq!(last, "... and 22 more errors");
    }
}
