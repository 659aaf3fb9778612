//! [`Analysis`]: a scene text cut into what an editor points at — each
//! element line's identifier and fields, each field matched with its entry
//! in the element docs, and the material and texture names defined and
//! used — with byte ranges into the text. Built with the parse stage's own
//! lexer, so fields and comments are exactly those the parser sees; it
//! tolerates any text (an unknown identifier, a line too long or too short).

use minirt::format::elements::{self, ElementDoc, FieldDoc, FieldKind, Namespace};
use minirt::format::lexer::{self, Field};
use std::collections::HashMap;
use std::ops::Range;
use std::sync::Arc;

/// What a field of a line is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// The identifier that starts the line.
    Identifier,
    /// The `index`-th field of its element (0 after the identifier).
    Field {
        /// Its index in the element's fields.
        index: usize,
        /// Its docs.
        doc: &'static FieldDoc,
    },
    /// A field after the last one the element takes, or on a line whose
    /// identifier is unknown.
    Extra,
}

/// One blank-separated field (or a vector or color split at its commas by
/// blanks, taken as one, as the parser does).
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    /// Its bytes in the text.
    pub range: Range<usize>,
    /// What it is.
    pub role: Role,
}

/// One line holding an element (comments and blank lines have none).
#[derive(Debug, Clone, PartialEq)]
pub struct ElementLine {
    /// 1-based line number.
    pub number: u32,
    /// The bytes of the line without its line ending.
    pub range: Range<usize>,
    /// The element's docs, when the identifier is known.
    pub doc: Option<&'static ElementDoc>,
    /// The identifier first, then the fields.
    pub tokens: Vec<Token>,
    /// Where a trailing comment starts (its `#`), if the line has one.
    pub comment: Option<usize>,
}

impl ElementLine {
    /// The identifier's token.
    pub fn identifier(&self) -> &Token {
        &self.tokens[0]
    }

    /// The field tokens after the identifier.
    pub fn fields(&self) -> &[Token] {
        &self.tokens[1..]
    }
}

/// A material or texture name as written somewhere.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NameSite {
    /// Materials or textures.
    pub namespace: Namespace,
    /// The bytes of the name.
    pub range: Range<usize>,
    /// True where the line defines it, false where an object uses it.
    pub defines: bool,
    /// The index in [`Analysis::lines`] of its line.
    pub line: usize,
}

/// A scene text, analysed for an editor.
#[derive(Debug, Clone)]
pub struct Analysis {
    text: Arc<str>,
    lines: Vec<ElementLine>,
    names: Vec<NameSite>,
    /// The first definition of each name, as an index into `names`.
    definitions: HashMap<(Namespace, String), usize>,
}

impl Analysis {
    /// Analyses `text`.
    pub fn new(text: impl Into<Arc<str>>) -> Analysis {
        let text: Arc<str> = text.into();
        let mut lines = Vec::new();
        for line in lexer::lines(&text) {
            lines.push(element_line(&line));
        }
        let mut names = Vec::new();
        let mut definitions = HashMap::new();
        for (index, line) in lines.iter().enumerate() {
            for token in line.fields() {
                let Role::Field { doc, .. } = token.role else { continue };
                let (namespace, defines) = match doc.kind {
                    FieldKind::Defines(namespace) => (namespace, true),
                    FieldKind::Uses(namespace) => (namespace, false),
                    _ => continue,
                };
                if defines {
                    let name = text[token.range.clone()].to_string();
                    definitions.entry((namespace, name)).or_insert(names.len());
                }
                names.push(NameSite {
                    namespace,
                    range: token.range.clone(),
                    defines,
                    line: index,
                });
            }
        }
        Analysis {
            text,
            lines,
            names,
            definitions,
        }
    }

    /// The text analysed.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The text analysed, shared.
    pub fn shared_text(&self) -> Arc<str> {
        self.text.clone()
    }

    /// The element lines, in order.
    pub fn lines(&self) -> &[ElementLine] {
        &self.lines
    }

    /// The text of `range`, or "" for a range that is not in the text.
    pub fn slice(&self, range: &Range<usize>) -> &str {
        self.text.get(range.clone()).unwrap_or("")
    }

    /// The element line that holds byte `offset` (its end included), as an index into [`Analysis::lines`].
    pub fn line_at(&self, offset: usize) -> Option<usize> {
        let after = self.lines.partition_point(|line| line.range.start <= offset);
        let index = after.checked_sub(1)?;
        (offset <= self.lines[index].range.end).then_some(index)
    }

    /// The line and token at byte `offset`: the token that contains it, or
    /// that ends exactly there (a cursor just after a word).
    pub fn token_at(&self, offset: usize) -> Option<(&ElementLine, &Token)> {
        let line = &self.lines[self.line_at(offset)?];
        let token = line
            .tokens
            .iter()
            .find(|token| token.range.start <= offset && offset < token.range.end)
            .or_else(|| line.tokens.iter().find(|token| token.range.end == offset))?;
        Some((line, token))
    }

    /// Every name written in the file, in order.
    pub fn names(&self) -> &[NameSite] {
        &self.names
    }

    /// The name site at byte `offset`, if a name is there.
    pub fn name_at(&self, offset: usize) -> Option<&NameSite> {
        let (_, token) = self.token_at(offset)?;
        self.names.iter().find(|site| site.range == token.range)
    }

    /// The first definition of `name` among `namespace`'s names.
    pub fn definition(&self, namespace: Namespace, name: &str) -> Option<&NameSite> {
        let index = *self.definitions.get(&(namespace, name.to_string()))?;
        self.names.get(index)
    }

    /// The names defined in `namespace`, each once, in file order, with their definitions.
    pub fn defined(&self, namespace: Namespace) -> Vec<(&str, &NameSite)> {
        let mut found: Vec<(&str, &NameSite)> = self
            .definitions
            .iter()
            .filter(|((space, _), _)| *space == namespace)
            .filter_map(|((_, name), index)| Some((name.as_str(), self.names.get(*index)?)))
            .collect();
        found.sort_by_key(|(_, site)| site.range.start);
        found
    }

    /// Every site of the name `name` in `namespace`: its definitions and uses.
    pub fn sites_of<'s>(&'s self, namespace: Namespace, name: &'s str) -> impl Iterator<Item = &'s NameSite> + 's {
        self.names
            .iter()
            .filter(move |site| site.namespace == namespace && self.slice(&site.range) == name)
    }
}

/// The line's tokens, each matched with its field's docs.
fn element_line(line: &lexer::Line<'_>) -> ElementLine {
    let start = line.offset;
    let range = start..start + line.text.len();
    let pieces: Vec<Field<'_>> = line.fields().collect();
    let bytes = |field: &Field<'_>| field.span.byte_range().unwrap_or(0..0);
    let comment = trailing_comment(line.text, pieces.last().map(|last| bytes(last).end - start));
    let doc = pieces.first().and_then(|first| elements::find(first.text));
    let mut tokens = Vec::with_capacity(pieces.len());
    let mut rest = pieces.iter().peekable();
    if let Some(first) = rest.next() {
        tokens.push(Token {
            range: bytes(first),
            role: Role::Identifier,
        });
    }
    let mut index = 0;
    while let Some(piece) = rest.next() {
        let field = doc.and_then(|doc| doc.field(index));
        let mut range = bytes(piece);
        let mut text = piece.text;
        if field.is_some_and(|f| matches!(f.kind, FieldKind::Point | FieldKind::Direction | FieldKind::Color)) {
            // `0, 0, 1`: one field for the parser (an error it reports as one).
            while let Some(next) = rest.peek() {
                if !(text.ends_with(',') || next.text.starts_with(',')) {
                    break;
                }
                range.end = bytes(next).end;
                text = next.text;
                rest.next();
            }
        }
        let role = match field {
            Some(doc) => Role::Field { index, doc },
            None => Role::Extra,
        };
        tokens.push(Token { range, role });
        index += 1;
    }
    ElementLine {
        number: line.number,
        range,
        doc,
        tokens,
        comment: comment.map(|at| start + at),
    }
}

/// Where the trailing comment of a line starts: the first `#` after the
/// last field (the lexer ends a line's fields at a `#` that follows a blank).
fn trailing_comment(text: &str, after_fields: Option<usize>) -> Option<usize> {
    let from = after_fields?;
    text.get(from..)?.find('#').map(|at| from + at)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_matched_with_their_docs() {
        let analysis = Analysis::new("# scene\nsp 0,0,0 2 255,0,0 shiny # red\n\nM shiny 1,2,3 0\n");
        let lines = analysis.lines();
        assert_eq!(lines.len(), 2);
        let sphere = &lines[0];
        assert_eq!((sphere.number, sphere.doc.map(|d| d.identifier)), (2, Some("sp")));
        let labels: Vec<&str> = sphere
            .fields()
            .iter()
            .map(|t| match t.role {
                Role::Field { doc, .. } => doc.label,
                _ => "?",
            })
            .collect();
        assert_eq!(labels, ["center", "diameter", "color", "material"]);
        assert_eq!(analysis.slice(&sphere.fields()[1].range), "2");
        assert_eq!(sphere.comment.map(|at| &analysis.text()[at..at + 5]), Some("# red"));
        let definition = analysis.definition(Namespace::Material, "shiny").expect("defined");
        assert!(definition.defines);
        assert_eq!(analysis.sites_of(Namespace::Material, "shiny").count(), 2);
    }

    #[test]
    fn vectors_split_by_blanks_are_one_field_and_extras_are_extra() {
        let analysis = Analysis::new("L 0, 0, 1 0.5 255,255,255 9 9\nxyz 1 2\n");
        let light = &analysis.lines()[0];
        assert_eq!(analysis.slice(&light.fields()[0].range), "0, 0, 1");
        assert_eq!(light.fields().len(), 5);
        assert!(matches!(light.fields()[3].role, Role::Field { doc, .. } if doc.label == "radius"));
        assert_eq!(light.fields()[4].role, Role::Extra);
        let unknown = &analysis.lines()[1];
        assert_eq!(unknown.doc, None);
        assert!(unknown.fields().iter().all(|t| t.role == Role::Extra));
    }

    #[test]
    fn positions_find_lines_and_tokens() {
        let text = "A 0.2 255,255,255\n\nsp 0,0,0 1 9,9,9\n";
        let analysis = Analysis::new(text);
        let at = text.find("1 9").expect("diameter");
        let (line, token) = analysis.token_at(at).expect("a token");
        assert_eq!((line.number, analysis.slice(&token.range)), (3, "1"));
        assert_eq!(
            analysis.token_at(at + 1).map(|(_, t)| analysis.slice(&t.range)),
            Some("1")
        );
        assert!(analysis.token_at(text.find("\n\n").unwrap_or(0) + 1).is_none());
        assert!(analysis.token_at(text.len() + 10).is_none());
    }
}
