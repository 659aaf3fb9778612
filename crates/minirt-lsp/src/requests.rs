//! The answers to the client's requests about one open document, each the
//! editor crate's answer (in bytes) turned into the protocol's types (in
//! the session's positions). None of them can fail on any text: a request
//! about nothing gives an empty answer.

use crate::capabilities::Session;
use crate::diagnostics::{convert, parse_uri, Place};
use crate::documents::Document;
use lsp_types::{
    CodeAction, CodeActionKind, CodeActionOrCommand, Color, ColorInformation, ColorPresentation, CompletionItem,
    CompletionItemKind, CompletionTextEdit, DocumentSymbol, Documentation, Hover, HoverContents, InsertTextFormat,
    Location, MarkupContent, MarkupKind, Position, PrepareRenameResponse, Range, SymbolKind, TextEdit, WorkspaceEdit,
};
use minirt_editor::check::Check;
use minirt_editor::completion::{Completion, CompletionKind};
use minirt_editor::names::RenameError;
use minirt_editor::symbols::{self, Symbol};
use minirt_editor::{colors, completion, fixes, format, hover, names, DiskFiles};
use std::collections::HashMap;

/// A document and the session, for answering about it.
pub struct Context<'a> {
    /// The document.
    pub document: &'a Document,
    /// The session.
    pub session: &'a Session,
}

impl Context<'_> {
    /// The byte offset of `position`.
    fn offset(&self, position: Position) -> usize {
        let document = self.document;
        document
            .index()
            .offset(document.text(), position, self.session.encoding)
    }

    /// The protocol range of `bytes`.
    fn range(&self, bytes: std::ops::Range<usize>) -> Range {
        let document = self.document;
        document.index().range(document.text(), bytes, self.session.encoding)
    }

    /// A location in this document.
    fn location(&self, bytes: std::ops::Range<usize>) -> Location {
        Location::new(parse_uri(&self.document.uri), self.range(bytes))
    }

    /// A workspace edit of this document. (The protocol type keys its map
    /// by `Uri`, which clippy sees as mutable; it is not changed here.)
    #[allow(clippy::mutable_key_type)]
    fn edit(&self, edits: Vec<TextEdit>) -> WorkspaceEdit {
        let mut changes = HashMap::new();
        changes.insert(parse_uri(&self.document.uri), edits);
        WorkspaceEdit {
            changes: Some(changes),
            ..WorkspaceEdit::default()
        }
    }

    /// The hover at `position`.
    pub fn hover(&self, position: Position) -> Option<Hover> {
        let found = hover::hover(&self.document.analysis(), self.offset(position))?;
        Some(Hover {
            contents: HoverContents::Markup(MarkupContent {
                kind: MarkupKind::Markdown,
                value: found.markdown,
            }),
            range: Some(self.range(found.range)),
        })
    }

    /// The completions at `position`.
    pub fn completion(&self, position: Position) -> Vec<CompletionItem> {
        let files = DiskFiles {
            base: self
                .document
                .path
                .as_ref()
                .and_then(|path| path.parent())
                .map(|dir| dir.to_path_buf()),
        };
        let found = completion::complete(&self.document.analysis(), self.offset(position), &files);
        found
            .into_iter()
            .enumerate()
            .map(|(order, item)| self.completion_item(order, item))
            .collect()
    }

    /// One completion as the protocol's.
    fn completion_item(&self, order: usize, item: Completion) -> CompletionItem {
        let kind = match item.kind {
            CompletionKind::Element => CompletionItemKind::KEYWORD,
            CompletionKind::Material | CompletionKind::Texture => CompletionItemKind::VALUE,
            CompletionKind::File => CompletionItemKind::FILE,
            CompletionKind::Folder => CompletionItemKind::FOLDER,
        };
        let (text, format) = if self.session.snippets {
            (item.snippet, InsertTextFormat::SNIPPET)
        } else {
            (item.plain, InsertTextFormat::PLAIN_TEXT)
        };
        CompletionItem {
            label: item.label,
            kind: Some(kind),
            detail: Some(item.detail),
            documentation: item.documentation.map(|value| {
                Documentation::MarkupContent(MarkupContent {
                    kind: MarkupKind::Markdown,
                    value,
                })
            }),
            sort_text: Some(format!("{order:05}")),
            insert_text_format: Some(format),
            text_edit: Some(CompletionTextEdit::Edit(TextEdit::new(self.range(item.replace), text))),
            ..CompletionItem::default()
        }
    }

    /// Where the name at `position` is defined.
    pub fn definition(&self, position: Position) -> Option<Location> {
        names::definition(&self.document.analysis(), self.offset(position)).map(|bytes| self.location(bytes))
    }

    /// Where the name at `position` is written.
    pub fn references(&self, position: Position, with_definitions: bool) -> Vec<Location> {
        names::references(&self.document.analysis(), self.offset(position), with_definitions)
            .into_iter()
            .map(|bytes| self.location(bytes))
            .collect()
    }

    /// The name at `position`, if it can be renamed.
    pub fn prepare_rename(&self, position: Position) -> Option<PrepareRenameResponse> {
        names::prepare_rename(&self.document.analysis(), self.offset(position))
            .map(|bytes| PrepareRenameResponse::Range(self.range(bytes)))
    }

    /// The edit renaming the name at `position` to `new_name`.
    pub fn rename(&self, position: Position, new_name: &str) -> Result<WorkspaceEdit, RenameError> {
        let edits = names::rename(&self.document.analysis(), self.offset(position), new_name)?;
        let edits = edits
            .into_iter()
            .map(|(bytes, text)| TextEdit::new(self.range(bytes), text))
            .collect();
        Ok(self.edit(edits))
    }

    /// The outline.
    pub fn symbols(&self) -> Vec<DocumentSymbol> {
        symbols::outline(&self.document.analysis())
            .into_iter()
            .map(|symbol| self.symbol(symbol))
            .collect()
    }

    /// One symbol as the protocol's.
    #[allow(deprecated)] // `DocumentSymbol::deprecated` must be written, as `None`.
    fn symbol(&self, symbol: Symbol) -> DocumentSymbol {
        let kind = match symbol.kind {
            symbols::SymbolKind::Camera => SymbolKind::OBJECT,
            symbols::SymbolKind::Light => SymbolKind::EVENT,
            symbols::SymbolKind::Setting => SymbolKind::PROPERTY,
            symbols::SymbolKind::ObjectGroup => SymbolKind::ARRAY,
            symbols::SymbolKind::Object => SymbolKind::STRUCT,
            symbols::SymbolKind::Material => SymbolKind::CONSTANT,
            symbols::SymbolKind::Texture => SymbolKind::ENUM_MEMBER,
        };
        let children: Vec<DocumentSymbol> = symbol.children.into_iter().map(|child| self.symbol(child)).collect();
        DocumentSymbol {
            name: symbol.name,
            detail: Some(symbol.detail),
            kind,
            tags: None,
            deprecated: None,
            range: self.range(symbol.range),
            selection_range: self.range(symbol.selection),
            children: (!children.is_empty()).then_some(children),
        }
    }

    /// Every color field.
    pub fn colors(&self) -> Vec<ColorInformation> {
        colors::colors(&self.document.analysis())
            .into_iter()
            .map(|site| {
                let [r, g, b] = site.rgb.map(|c| f32::from(c) / 255.0);
                ColorInformation {
                    range: self.range(site.range),
                    color: Color {
                        red: r,
                        green: g,
                        blue: b,
                        alpha: 1.0,
                    },
                }
            })
            .collect()
    }

    /// What a color picker's `color` writes at `range`.
    pub fn color_presentation(color: Color, range: Range) -> Vec<ColorPresentation> {
        let label = colors::presentation(f64::from(color.red), f64::from(color.green), f64::from(color.blue));
        vec![ColorPresentation {
            text_edit: Some(TextEdit::new(range, label.clone())),
            label,
            additional_text_edits: None,
        }]
    }

    /// The quick fixes of `check`'s diagnostics that touch `range`.
    pub fn code_actions(&self, range: Range, check: &Check) -> Vec<CodeActionOrCommand> {
        let document = self.document;
        let wanted = document.index().bytes(document.text(), range, self.session.encoding);
        let place = Place {
            uri: &document.uri,
            text: document.text(),
            index: document.index(),
            encoding: self.session.encoding,
        };
        let mut actions = Vec::new();
        for diagnostic in &check.diagnostics {
            let Some(fix) = fixes::fix(document.text(), diagnostic) else {
                continue;
            };
            if fix.range.end < wanted.start || fix.range.start > wanted.end {
                continue;
            }
            let one = Check {
                diagnostics: vec![diagnostic.clone()],
                omitted: Default::default(),
            };
            let edit = TextEdit::new(self.range(fix.range), fix.replacement);
            actions.push(CodeActionOrCommand::CodeAction(CodeAction {
                title: fix.title,
                kind: Some(CodeActionKind::QUICKFIX),
                diagnostics: Some(convert(&one, &place).scene),
                edit: Some(self.edit(vec![edit])),
                is_preferred: Some(true),
                ..CodeAction::default()
            }));
        }
        actions
    }

    /// The edits that format the document.
    pub fn formatting(&self) -> Vec<TextEdit> {
        format::edits(self.document.text())
            .into_iter()
            .map(|(bytes, text)| TextEdit::new(self.range(bytes), text))
            .collect()
    }
}
