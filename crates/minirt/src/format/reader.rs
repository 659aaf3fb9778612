//! `LineReader`: reads the fields of one element line in order, turning each
//! into a typed value with [`fields`](super::fields) and reporting every
//! problem (malformed field, missing field, extra field) as a diagnostic.
//! An element function asks for its fields one by one, in the order of its
//! element docs ([`ElementDoc::fields`]), which name them in messages, and
//! keeps the element only when all of them were readable.

use super::desc::{NameRange, SceneDesc};
use super::elements::ElementDoc;
use super::fields::{self, shown, Problem, BLANKS_AFTER_COMMAS};
use super::lexer::{Field, Fields};
use super::Rgb;
use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics, Span, Spanned};

/// Cursor over the fields after an element's identifier.
pub struct LineReader<'a, 'd> {
    fields: Fields<'a>,
    /// The element's docs: its name in messages ("sphere"), its fields' names and its syntax.
    doc: &'static ElementDoc,
    /// The element's name in messages ("sphere").
    element: &'static str,
    /// How many fields have been asked for (the next one's index in `doc.fields`).
    asked: usize,
    /// The last field read (for the position of a missing field).
    last: Span,
    /// Set when any field could not be read.
    failed: bool,
    /// Set once a missing field has been reported (only the first is).
    missing: bool,
    diagnostics: &'d mut Diagnostics,
}

impl<'a, 'd> LineReader<'a, 'd> {
    /// A reader for the fields after the identifier (at `identifier`) of the element `doc`.
    pub fn new(
        fields: Fields<'a>,
        identifier: Span,
        doc: &'static ElementDoc,
        diagnostics: &'d mut Diagnostics,
    ) -> Self {
        LineReader {
            fields,
            doc,
            element: doc.name,
            asked: 0,
            last: identifier,
            failed: false,
            missing: false,
            diagnostics,
        }
    }

    /// True when every field read so far was valid and present.
    pub fn ok(&self) -> bool {
        !self.failed
    }

    /// The field `ahead` places after the next one (0 for the next), without reading it.
    pub fn peek(&self, ahead: usize) -> Option<Field<'a>> {
        self.fields.clone().nth(ahead)
    }

    /// Reports `diagnostic` as this line's error and skips the rest of the
    /// line (for a line written in another project's syntax).
    pub fn refuse(&mut self, diagnostic: Diagnostic) {
        self.failed = true;
        self.diagnostics.push(diagnostic);
        while self.next().is_some() {}
    }

    /// Reports `diagnostic` as an error of this line and reads on.
    pub fn error(&mut self, diagnostic: Diagnostic) {
        self.failed = true;
        self.diagnostics.push(diagnostic);
    }

    /// The element's syntax (shown in help).
    pub fn syntax(&self) -> String {
        self.doc.syntax()
    }

    /// The name in messages of the next field asked for (from the element
    /// docs, in order).
    fn label(&mut self) -> &'static str {
        let label = self.doc.field(self.asked).map_or("field", |field| field.label);
        self.asked += 1;
        label
    }

    /// Reports `problem` with field `field` at `span`.
    fn report(&mut self, field: &str, span: Span, problem: Problem) {
        self.failed = true;
        let mut diagnostic = Diagnostic::error(
            problem.kind,
            Some(span),
            format!("{} {} {}", self.element, field, problem.detail),
        );
        diagnostic.help = problem.help;
        self.diagnostics.push(diagnostic);
    }

    /// The next field, if the line has one.
    fn next(&mut self) -> Option<Field<'a>> {
        let field = self.fields.next()?;
        self.last = field.span;
        Some(field)
    }

    /// The next field, or a `MissingField` error naming `field`.
    fn required(&mut self, field: &str) -> Option<Field<'a>> {
        if let Some(found) = self.next() {
            return Some(found);
        }
        self.failed = true;
        if !self.missing {
            self.missing = true;
            let at = self.fields.end_span(Some(self.last));
            self.diagnostics.push(
                Diagnostic::error(
                    DiagnosticKind::MissingField,
                    Some(at),
                    format!("{} {} is missing", self.element, field),
                )
                .with_help(format!("the line reads `{}`", self.syntax())),
            );
        }
        None
    }

    /// True when the field after the next one starts with a comma (so
    /// [`LineReader::joined`] would take it into the next field).
    fn continues_after_next(&self) -> bool {
        let mut look = self.fields.clone();
        look.next();
        look.next().is_some_and(|field| field.text.starts_with(','))
    }

    /// True when another field follows.
    fn has_more(&self) -> bool {
        self.fields.clone().next().is_some()
    }

    /// Extends a comma-joined field that blanks split in several fields
    /// (`0, 0, 1`): absorbs following fields while the text ends with a comma
    /// or the next field starts with one.
    fn joined(&mut self, first: Field<'a>) -> Field<'a> {
        self.joined_pieces(first).0
    }

    /// [`LineReader::joined`], also saying whether blanks split the field
    /// (it took more than one).
    fn joined_pieces(&mut self, first: Field<'a>) -> (Field<'a>, Split) {
        let mut last = first;
        let mut commas = fields::comma_count(first.text);
        while commas < 2 || last.text.ends_with(',') {
            let mut look = self.fields.clone();
            let Some(next) = look.next() else { break };
            if !(last.text.ends_with(',') || next.text.starts_with(',')) {
                break;
            }
            commas += fields::comma_count(next.text);
            self.fields = look;
            self.last = next.span;
            last = next;
        }
        if last.span == first.span {
            (first, Split::Whole)
        } else {
            (self.fields.joined(&first, &last), Split::AtCommas)
        }
    }

    /// The next field, a required number.
    pub fn number(&mut self) -> Option<Spanned<f64>> {
        let field = self.label();
        let found = self.required(field)?;
        self.typed(field, found, fields::number)
    }

    /// The next field, an optional number: `None` when the line has ended (or the field is malformed).
    pub fn optional_number(&mut self) -> Option<Spanned<f64>> {
        let field = self.label();
        let found = self.next()?;
        self.typed(field, found, fields::number)
    }

    /// The next field, an optional integer.
    pub fn optional_integer(&mut self) -> Option<Spanned<i64>> {
        let field = self.label();
        let found = self.next()?;
        self.typed(field, found, fields::integer)
    }

    /// The next field, a required integer.
    pub fn integer(&mut self) -> Option<Spanned<i64>> {
        let field = self.label();
        let found = self.required(field)?;
        self.typed(field, found, fields::integer)
    }

    /// The next field, a required V3 (blank-split vectors are reported once, as one field).
    pub fn vector(&mut self) -> Option<Spanned<[f64; 3]>> {
        let field = self.label();
        let found = self.required(field)?;
        let found = self.joined(found);
        self.typed(field, found, fields::vector)
    }

    /// The next field, a required RGB.
    pub fn color(&mut self) -> Option<Spanned<Rgb>> {
        let field = self.label();
        self.color_labelled(field)
    }

    /// A required RGB named `field` in messages.
    fn color_labelled(&mut self, field: &str) -> Option<Spanned<Rgb>> {
        let found = self.required(field)?;
        self.color_from(field, found)
    }

    /// An optional RGB that an optional number `after` follows (`L … [rgb]
    /// [radius]`): a lone number in its place is reported as a color
    /// written out of order, with the help to write the color first.
    pub fn optional_color_before_number(&mut self) -> Option<Spanned<Rgb>> {
        let field = self.label();
        let after = self.doc.field(self.asked).map_or("field", |next| next.label);
        let next = self.peek(0)?;
        if fields::comma_count(next.text) == 0 && fields::number(next.text).is_ok() {
            self.next();
            self.failed = true;
            self.diagnostics.push(
                Diagnostic::error(
                    DiagnosticKind::MalformedColor,
                    Some(next.span),
                    format!(
                        "{} {field} must be `r,g,b`, found the number `{}`",
                        self.element,
                        shown(next.text)
                    ),
                )
                .with_help(format!(
                    "the {after} comes after the color: the line reads `{}` (e.g. `255,255,255 {}`)",
                    self.syntax(),
                    shown(next.text)
                )),
            );
            return None;
        }
        let found = self.next()?;
        self.color_from(field, found)
    }

    /// The RGB starting at `found`.
    fn color_from(&mut self, field: &str, found: Field<'a>) -> Option<Spanned<Rgb>> {
        let found = self.joined(found);
        self.typed(field, found, fields::color)
    }

    /// The next field, a required Name.
    pub fn name(&mut self) -> Option<Spanned<&'a str>> {
        let field = self.label();
        let found = self.required(field)?;
        self.typed(field, found, fields::name)
    }

    /// The next field, a required Path.
    pub fn path(&mut self) -> Option<Spanned<&'a str>> {
        let field = self.label();
        let found = self.required(field)?;
        self.typed(field, found, fields::path)
    }

    /// Applies `read` to `found`, reporting its problem.
    fn typed<T>(
        &mut self,
        field: &str,
        found: Field<'a>,
        read: impl FnOnce(&'a str) -> Result<T, Problem>,
    ) -> Option<Spanned<T>> {
        match read(found.text) {
            Ok(value) => Some(Spanned::new(value, found.span)),
            Err(problem) => {
                self.report(field, found.span, problem);
                None
            }
        }
    }

    /// When the next field, `first`, is not a color but a later one on the line is
    /// (`pl 0,0,0 0,1,0 32 0.7 0 38,18,83`, another project's bonus syntax
    /// with numbers before the color), reports that once — the fields before
    /// the color and what the line should look like — skips the rest of the
    /// line and returns true.
    fn misplaced_color(&mut self, first: Field<'a>) -> bool {
        let mut look = self.fields.clone();
        look.next();
        let mut before = vec![first];
        let color = loop {
            let Some(next) = look.next() else { return false };
            if fields::comma_count(next.text) == 2 && fields::color(next.text).is_ok() {
                break next;
            }
            before.push(next);
        };
        let last = before[before.len() - 1];
        let span = first.span.to(last.span);
        let texts: Vec<&str> = before.iter().map(|field| field.text).collect();
        let count = before.len();
        self.failed = true;
        self.diagnostics.push(
            Diagnostic::error(
                DiagnosticKind::ExtraField,
                Some(span),
                format!(
                    "{} has {count} unexpected field{} (`{}`) before its color `{}`",
                    self.element,
                    if count == 1 { "" } else { "s" },
                    shown(&texts.join(" ")),
                    shown(color.text)
                ),
            )
            .with_help(format!(
                "the line reads `{}`; reflection, shininess and the like go into a material \
                 (`M name rgb reflection` or `MA name rgb reflection diffuse specular shininess`) whose name follows the color",
                self.syntax()
            )),
        );
        while self.next().is_some() {}
        true
    }

    /// An object's `rgb [material] [texture] [texture]`: the color, and the
    /// names appended to `desc.object_names`.
    pub fn appearance(&mut self, desc: &mut SceneDesc<'a>) -> Option<(Spanned<Rgb>, NameRange)> {
        // The color field is read once when it is a color on its own (the
        // usual line); only a field that is not one is looked at again.
        let label = self.label();
        let color = match self.fields.clone().next() {
            Some(first) => match fields::color(first.text) {
                Ok(read) if !self.continues_after_next() => {
                    self.next();
                    Some(Spanned::new(read, first.span))
                }
                Ok(_) => self.color_labelled(label),
                Err(_) if self.misplaced_color(first) => return None,
                Err(_) => self.color_labelled(label),
            },
            None => self.color_labelled(label),
        };
        let start = desc.object_names.len();
        let mut count = 0u8;
        while count < 3 && self.has_more() {
            let field = self.label();
            if let Some(name) = self.next().and_then(|found| self.typed(field, found, fields::name)) {
                desc.object_names.push(name);
            }
            count += 1;
        }
        if !self.ok() {
            desc.object_names.truncate(start);
            return None;
        }
        let start = u32::try_from(start).ok()?;
        Some((color?, NameRange { start, count }))
    }

    /// Ends the line: any field left is an `ExtraField` error (reported once).
    /// Returns true when the whole line was valid.
    pub fn finish(mut self) -> bool {
        if let Some(extra) = self.next() {
            let (extra, split) = self.joined_pieces(extra);
            let remaining = self.fields.clone().count();
            let more = match remaining {
                0 => String::new(),
                1 => " (and 1 more field)".to_string(),
                n => format!(" (and {n} more fields)"),
            };
            self.failed = true;
            self.diagnostics.push(
                Diagnostic::error(
                    DiagnosticKind::ExtraField,
                    Some(extra.span),
                    format!("{} has an extra field `{}`{more}", self.element, shown(extra.text)),
                )
                .with_help(extra_help(&self.syntax(), extra.text, split)),
            );
        }
        !self.failed
    }
}

/// Whether blanks split a comma-joined field into several.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Split {
    /// One field as written.
    Whole,
    /// Several fields around commas (`0, 0, 1`), read as one.
    AtCommas,
}

/// Help for an extra field: the syntax, or the blank-after-comma hint when
/// blanks split it, or it starts with a comma (the blank came before it).
fn extra_help(syntax: &str, extra: &str, split: Split) -> String {
    if split == Split::AtCommas || extra.starts_with(',') {
        BLANKS_AFTER_COMMAS.to_string()
    } else {
        format!("the line reads `{syntax}`")
    }
}
