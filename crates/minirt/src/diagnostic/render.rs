//! Diagnostics as text for people: the one printer of every front end (the
//! CLI's `check` and `render`, the viewer's reloads, which go through the
//! CLI). It returns a `String` and prints nothing. For each diagnostic:
//!
//! ```text
//! scene.rt:4:1: error: unknown identifier `sph`
//! 4 | sph 0,0,0 5 255,0,0
//!   | ^^^
//!   = help: did you mean `sp`?
//! scene.rt:6:4: note: `Check` is defined here
//! 6 | TC Check 0,0,0 255,255,255 1
//!   |    ^^^^^
//! ```
//!
//! The carets go under the field's bytes (its [`Span::byte_range`], or its
//! columns for a span without bytes); the blanks before them copy the
//! line's tabs and count wide characters twice, so they stay aligned in any
//! terminal. Lines over 200 characters show 200 of them, from 40 before
//! the field. The lines shown are found in one pass over the text
//! ([`SourceLines`]). Colors (ANSI) only when asked for.

use super::source_lines::{SourceLine, SourceLines};
use super::{Diagnostic, OtherFile, Severity, Span};
use anstyle::{AnsiColor, Style};
use std::fmt::Write as _;
use unicode_width::UnicodeWidthChar;

/// How [`render`] presents diagnostics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RenderOptions {
    /// ANSI colors, for a terminal.
    pub color: bool,
    /// Warnings said as errors (`--strict`, under which they stop the program).
    pub warnings_as_errors: bool,
}

/// `diagnostics` of the scene `file`, whose text is `source`, each as
/// `FILE:LINE:COLUMN: error: MESSAGE`, its source line and a caret line,
/// its help and its notes; every line ends in `\n`.
pub fn render(file: &str, source: &str, diagnostics: &[Diagnostic], options: RenderOptions) -> String {
    let wanted = diagnostics
        .iter()
        .flat_map(|d| {
            let own = d.span.filter(|_| d.file.is_none());
            own.into_iter().chain(d.notes.iter().filter_map(|n| n.span))
        })
        .map(|span| span.line);
    let lines = SourceLines::new(source, wanted);
    let printer = Printer {
        file,
        lines: Some(&lines),
        palette: Palette::new(options.color),
        warnings_as_errors: options.warnings_as_errors,
    };
    let mut out = String::new();
    for diagnostic in diagnostics {
        printer.diagnostic(&mut out, diagnostic);
    }
    out
}

/// The `Error` line a failure report starts with (docs/format.md, "Errors and warnings").
pub(super) fn error_line(color: bool) -> String {
    let error = Palette::new(color).error;
    format!("{error}Error{error:#}\n")
}

/// [`render`] without source lines and without colors: what
/// `Display for SceneError` shows.
pub(super) fn headers_only(file: &str, diagnostics: &[Diagnostic]) -> String {
    let printer = Printer {
        file,
        lines: None,
        palette: Palette::new(false),
        warnings_as_errors: false,
    };
    let mut out = String::new();
    for diagnostic in diagnostics {
        printer.diagnostic(&mut out, diagnostic);
    }
    out
}

/// The styles of each part (all plain without colors).
struct Palette {
    error: Style,
    warning: Style,
    note: Style,
    help: Style,
    gutter: Style,
    emphasis: Style,
}

impl Palette {
    fn new(color: bool) -> Self {
        if !color {
            let plain = Style::new();
            return Palette {
                error: plain,
                warning: plain,
                note: plain,
                help: plain,
                gutter: plain,
                emphasis: plain,
            };
        }
        let bold = |color: AnsiColor| color.on_default().bold();
        Palette {
            error: bold(AnsiColor::BrightRed),
            warning: bold(AnsiColor::Yellow),
            note: bold(AnsiColor::BrightGreen),
            help: bold(AnsiColor::BrightCyan),
            gutter: bold(AnsiColor::BrightBlue),
            emphasis: Style::new().bold(),
        }
    }
}

/// Renders diagnostics of one file.
struct Printer<'a> {
    file: &'a str,
    /// The lines to show under headers; `None` for headers only.
    lines: Option<&'a SourceLines<'a>>,
    palette: Palette,
    warnings_as_errors: bool,
}

impl Printer<'_> {
    fn diagnostic(&self, out: &mut String, diagnostic: &Diagnostic) {
        let (label, style) = match diagnostic.severity {
            Severity::Warning if !self.warnings_as_errors => ("warning", self.palette.warning),
            _ => ("error", self.palette.error),
        };
        match &diagnostic.file {
            Some(other) => self.elsewhere(out, other, diagnostic.span, label, style, &diagnostic.message),
            None => self.located(out, diagnostic.span, label, style, &diagnostic.message),
        }
        if let Some(help) = &diagnostic.help {
            let (gutter, help_style) = (self.palette.gutter, self.palette.help);
            let _ = writeln!(out, "  {gutter}={gutter:#} {help_style}help{help_style:#}: {help}");
        }
        for note in &diagnostic.notes {
            self.located(out, note.span, "note", self.palette.note, &note.message);
        }
    }

    /// `FILE:LINE:COLUMN: LABEL: MESSAGE` (or `FILE: LABEL: MESSAGE`), then
    /// the excerpt of the span's line.
    fn located(&self, out: &mut String, span: Option<Span>, label: &str, style: Style, message: &str) {
        let emphasis = self.palette.emphasis;
        let file = self.file;
        let _ = match span {
            Some(s) => write!(out, "{emphasis}{file}:{}:{}:{emphasis:#} ", s.line, s.column),
            None => write!(out, "{emphasis}{file}:{emphasis:#} "),
        };
        let _ = writeln!(out, "{style}{label}{style:#}{emphasis}: {message}{emphasis:#}");
        let excerpt = span.and_then(|span| Some((span, self.lines?.get(span.line)?)));
        if let Some((span, line)) = excerpt {
            self.excerpt(out, span, line, style);
        }
    }

    /// [`Printer::located`] for a span in another file, whose line text the
    /// diagnostic carries.
    fn elsewhere(
        &self,
        out: &mut String,
        other: &OtherFile,
        span: Option<Span>,
        label: &str,
        style: Style,
        message: &str,
    ) {
        let emphasis = self.palette.emphasis;
        let name = &other.name;
        let _ = match span {
            Some(s) => write!(out, "{emphasis}{name}:{}:{}:{emphasis:#} ", s.line, s.column),
            None => write!(out, "{emphasis}{name}:{emphasis:#} "),
        };
        let _ = writeln!(out, "{style}{label}{style:#}{emphasis}: {message}{emphasis:#}");
        if let (Some(span), Some(_)) = (span, self.lines) {
            let line = SourceLine {
                offset: 0,
                text: &other.line_text,
            };
            self.excerpt(out, span, line, style);
        }
    }

    /// `N | line` and `  | ^^^` under the field.
    fn excerpt(&self, out: &mut String, span: Span, line: SourceLine<'_>, caret_style: Style) {
        let gutter = self.palette.gutter;
        let number = span.line.to_string();
        let pad = " ".repeat(number.len());
        let (field_start, field_end) = field_bytes(line, span);
        let (shown_start, shown_end) = window(line.text, field_start);
        let shown = &line.text[shown_start..shown_end];
        let before = &line.text[shown_start..field_start.max(shown_start)];
        let field = &line.text[field_start.clamp(shown_start, shown_end)..field_end.clamp(shown_start, shown_end)];
        let mut marker: String = before.chars().flat_map(blanks_under).collect();
        let carets = field.chars().map(width).sum::<usize>().max(1);
        let _ = write!(marker, "{caret_style}{}{caret_style:#}", "^".repeat(carets));
        let _ = writeln!(out, "{gutter}{number} |{gutter:#} {shown}");
        let _ = writeln!(out, "{gutter}{pad} |{gutter:#} {marker}");
    }
}

/// Where `span` is in `line`, in bytes of the line: from its byte range,
/// or from its columns when it has none (or a range outside this line).
fn field_bytes(line: SourceLine<'_>, span: Span) -> (usize, usize) {
    let text = line.text;
    if let Some(range) = span.byte_range() {
        let inside = |at: usize| at.checked_sub(line.offset).filter(|&at| text.is_char_boundary(at));
        if let (Some(start), Some(end)) = (inside(range.start), inside(range.end)) {
            if start <= end {
                return (start, end);
            }
        }
    }
    let byte_of = |from: usize, chars: usize| {
        text[from..]
            .char_indices()
            .nth(chars)
            .map_or(text.len(), |(at, _)| from + at)
    };
    let start = byte_of(0, span.column.saturating_sub(1) as usize);
    (start, byte_of(start, span.len as usize))
}

/// The longest line shown whole, in characters.
const MAX_SHOWN: usize = 200;
/// How many characters before the field a cut line keeps.
const BEFORE_FIELD: usize = 40;

/// The bytes of `text` shown: all of it, or [`MAX_SHOWN`] characters from
/// [`BEFORE_FIELD`] before the field starting at byte `field_start`.
fn window(text: &str, field_start: usize) -> (usize, usize) {
    if text.len() <= MAX_SHOWN || text.chars().count() <= MAX_SHOWN {
        return (0, text.len());
    }
    let field_char = text[..field_start].chars().count();
    let first = field_char.saturating_sub(BEFORE_FIELD);
    let mut starts = text.char_indices().map(|(at, _)| at).skip(first);
    let start = starts.next().unwrap_or(text.len());
    let end = starts.nth(MAX_SHOWN - 1).unwrap_or(text.len());
    (start, end)
}

/// The blanks under one character of the line before the field: its tab,
/// or as many spaces as it is wide.
fn blanks_under(c: char) -> impl Iterator<Item = char> {
    let (blank, count) = if c == '\t' { ('\t', 1) } else { (' ', width(c)) };
    std::iter::repeat(blank).take(count)
}

/// Terminal columns of `c`: 2 for wide characters, 0 for combining marks,
/// 1 for the rest (control characters included, as they are printed).
fn width(c: char) -> usize {
    c.width().unwrap_or(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::DiagnosticKind;

    fn plain(source: &str, diagnostics: &[Diagnostic]) -> String {
        render("s.rt", source, diagnostics, RenderOptions::default())
    }

    fn error_at(span: Span) -> Diagnostic {
        Diagnostic::error(DiagnosticKind::MalformedNumber, Some(span), "bad")
    }

    #[test]
    fn header_excerpt_help_and_note() {
        let source = "A 0.2 255,255,255\nsph 0,0,0 5 255,0,0\nTC Check 0,0,0 255,255,255 1\n";
        let d = Diagnostic::error(
            DiagnosticKind::UnknownIdentifier,
            Some(Span::new(2, 1, 3)),
            "unknown identifier `sph`",
        )
        .with_help("did you mean `sp`?")
        .with_note(Some(Span::new(3, 4, 5)), "`Check` is defined here")
        .with_note(None, "a file-wide remark");
        assert_eq!(
            plain(source, &[d]),
            "s.rt:2:1: error: unknown identifier `sph`\n\
             2 | sph 0,0,0 5 255,0,0\n  | ^^^\n  = help: did you mean `sp`?\n\
             s.rt:3:4: note: `Check` is defined here\n\
             3 | TC Check 0,0,0 255,255,255 1\n  |    ^^^^^\n\
             s.rt: note: a file-wide remark\n"
        );
    }

    #[test]
    fn carets_follow_the_byte_range_when_there_is_one() {
        let source = "A 1\nsp é,0 9\n";
        // `é,0` is column 4, 3 characters, bytes 7..11 of the text.
        let by_columns = plain(source, &[error_at(Span::new(2, 4, 3))]);
        let by_bytes = plain(source, &[error_at(Span::new(2, 4, 3).with_bytes(7..11))]);
        assert_eq!(by_columns, by_bytes);
        assert!(by_bytes.ends_with("2 | sp é,0 9\n  |    ^^^\n"), "{by_bytes}");
        // Bytes outside the line (a text changed since) fall back on the columns.
        let stale = plain(source, &[error_at(Span::new(2, 4, 3).with_bytes(0..2))]);
        assert_eq!(stale, by_columns);
    }

    #[test]
    fn blanks_copy_tabs_and_count_wide_characters_twice() {
        let source = "sph\t0,0,0 5\nM 木目\t0,0 1\n";
        let tab = plain(source, &[error_at(Span::new(1, 5, 5))]);
        assert!(tab.ends_with("1 | sph\t0,0,0 5\n  |    \t^^^^^\n"), "{tab:?}");
        let wide = plain(source, &[error_at(Span::new(2, 3, 2)), error_at(Span::new(2, 6, 3))]);
        assert!(wide.contains("2 | M 木目\t0,0 1\n  |   ^^^^\n"), "{wide:?}");
        assert!(wide.ends_with(&format!("  | {}\t^^^\n", " ".repeat(6))), "{wide:?}");
    }

    #[test]
    fn a_point_gets_one_caret_and_warnings_can_be_errors() {
        let d = Diagnostic::warning(DiagnosticKind::FovClamped, Some(Span::new(1, 8, 0)), "w");
        let text = plain("L 0,5,0", std::slice::from_ref(&d));
        assert_eq!(text, "s.rt:1:8: warning: w\n1 | L 0,5,0\n  |        ^\n");
        let strict = RenderOptions {
            warnings_as_errors: true,
            ..RenderOptions::default()
        };
        assert!(render("s.rt", "L 0,5,0", &[d], strict).starts_with("s.rt:1:8: error: w\n"));
    }

    #[test]
    fn long_lines_show_a_window_around_the_field() {
        let line = format!("{}BAD{}", "x".repeat(300), "y".repeat(300));
        let text = plain(&line, &[error_at(Span::new(1, 301, 3))]);
        let shown = format!("{}BAD{}", "x".repeat(40), "y".repeat(157));
        assert_eq!(
            text,
            format!("s.rt:1:301: error: bad\n1 | {shown}\n  | {}^^^\n", " ".repeat(40))
        );
    }

    #[test]
    fn the_gutter_is_as_wide_as_the_line_number() {
        let source = "\n".repeat(11) + "sp 0,0,0 x 1,1,1";
        let text = plain(&source, &[error_at(Span::new(12, 10, 1))]);
        assert!(text.ends_with("12 | sp 0,0,0 x 1,1,1\n   |          ^\n"), "{text}");
    }

    #[test]
    fn colors_only_when_asked() {
        let d = error_at(Span::new(1, 1, 2)).with_help("h");
        let colored = render(
            "s.rt",
            "sp",
            std::slice::from_ref(&d),
            RenderOptions {
                color: true,
                ..RenderOptions::default()
            },
        );
        assert!(colored.contains("\u{1b}["), "{colored:?}");
        let stripped = strip_ansi(&colored);
        assert_eq!(stripped, plain("sp", &[d]));
        assert!(!plain("sp", &[error_at(Span::new(1, 1, 2))]).contains('\u{1b}'));
    }

    /// `text` without its ANSI escape sequences.
    fn strip_ansi(text: &str) -> String {
        let mut out = String::new();
        let mut chars = text.chars();
        while let Some(c) = chars.next() {
            if c == '\u{1b}' {
                for end in chars.by_ref() {
                    if end == 'm' {
                        break;
                    }
                }
            } else {
                out.push(c);
            }
        }
        out
    }

    #[test]
    fn headers_only_for_display() {
        let d = error_at(Span::new(1, 1, 2)).with_help("h");
        assert_eq!(headers_only("s.rt", &[d]), "s.rt:1:1: error: bad\n  = help: h\n");
    }
}
