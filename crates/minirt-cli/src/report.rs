//! Printing the library's diagnostics for people: `Error`, then each problem
//! as `FILE:LINE:COLUMN: error: MESSAGE`, the source line, a caret under the
//! field, and the suggested fix.

use minirt::{Diagnostic, SceneError, Severity};
use std::fmt::Write as _;

/// Every diagnostic of `error`, formatted; `as_errors` prints warnings as
/// errors (for `--strict`).
pub fn format_diagnostics(file: &str, source: &str, diagnostics: &[Diagnostic], as_errors: bool) -> String {
    let mut out = String::new();
    for diagnostic in diagnostics {
        format_one(&mut out, file, source, diagnostic, as_errors);
    }
    out
}

/// The whole report for a scene that failed: `Error` on its own line, then
/// every problem; `as_errors` prints its warnings as errors (for `--strict`).
pub fn format_failure(error: &SceneError, as_errors: bool) -> String {
    let mut out = String::from("Error\n");
    out.push_str(&format_diagnostics(
        &error.file,
        &error.source,
        &error.diagnostics,
        as_errors,
    ));
    if let Some(line) = error.omitted_line() {
        let _ = writeln!(out, "{line}");
    }
    out
}

fn format_one(out: &mut String, file: &str, source: &str, diagnostic: &Diagnostic, as_error: bool) {
    let level = match diagnostic.severity {
        Severity::Warning if !as_error => "warning",
        _ => "error",
    };
    match diagnostic.span {
        Some(span) => {
            let _ = writeln!(
                out,
                "{file}:{}:{}: {level}: {}",
                span.line, span.column, diagnostic.message
            );
            if let Some(line) = minirt::diagnostic::source_line(source, span.line) {
                write_source_excerpt(out, line, span.line, span.column, span.len);
            }
        }
        None => {
            let _ = writeln!(out, "{file}: {level}: {}", diagnostic.message);
        }
    }
    if let Some(help) = &diagnostic.help {
        let _ = writeln!(out, "  = help: {help}");
    }
    for note in &diagnostic.notes {
        match note.span {
            Some(span) => {
                let _ = writeln!(out, "{file}:{}:{}: note: {}", span.line, span.column, note.message);
                if let Some(line) = minirt::diagnostic::source_line(source, span.line) {
                    write_source_excerpt(out, line, span.line, span.column, span.len);
                }
            }
            None => {
                let _ = writeln!(out, "{file}: note: {}", note.message);
            }
        }
    }
}

/// The line, then a caret line whose blanks copy the line's tabs so the carets
/// sit under the field whatever the tab width.
fn write_source_excerpt(out: &mut String, line: &str, line_number: u32, column: u32, len: u32) {
    const MAX_SHOWN: usize = 200;
    let gutter = line_number.to_string();
    let pad = " ".repeat(gutter.len());
    let chars: Vec<char> = line.chars().collect();
    let start = (column.max(1) - 1) as usize;
    let (shown, offset) = if chars.len() > MAX_SHOWN {
        // Long lines: show a window around the field.
        let from = start.saturating_sub(40).min(chars.len());
        let to = (from + MAX_SHOWN).min(chars.len());
        (chars[from..to].iter().collect::<String>(), from)
    } else {
        (line.to_string(), 0)
    };
    let _ = writeln!(out, "{gutter} | {shown}");
    let mut marker = String::new();
    for c in chars.iter().skip(offset).take(start.saturating_sub(offset)) {
        marker.push(if *c == '\t' { '\t' } else { ' ' });
    }
    let width = if len == 0 { 1 } else { (len as usize).min(MAX_SHOWN) };
    marker.push_str(&"^".repeat(width));
    let _ = writeln!(out, "{pad} | {marker}");
}

#[cfg(test)]
mod tests {
    use super::*;
    use minirt::{DiagnosticKind, Span};

    #[test]
    fn caret_sits_under_the_field_and_copies_tabs() {
        let source = "A 0.2 255,255,255\nsph\t0,0,0 5 255,0,0\n";
        let d = Diagnostic::error(
            DiagnosticKind::UnknownIdentifier,
            Some(Span::new(2, 1, 3)),
            "unknown identifier `sph`",
        )
        .with_help("did you mean `sp`?");
        let text = format_diagnostics("s.rt", source, &[d], false);
        assert_eq!(
            text,
            "s.rt:2:1: error: unknown identifier `sph`\n2 | sph\t0,0,0 5 255,0,0\n  | ^^^\n  = help: did you mean `sp`?\n"
        );
        let d = Diagnostic::error(DiagnosticKind::MalformedNumber, Some(Span::new(2, 5, 5)), "bad");
        let text = format_diagnostics("s.rt", source, &[d], false);
        assert!(text.ends_with("\n  |    \t^^^^^\n"), "{text:?}");
    }

    #[test]
    fn strict_prints_warnings_as_errors() {
        let d = Diagnostic::warning(DiagnosticKind::FovClamped, Some(Span::new(1, 15, 3)), "fov 180");
        assert!(
            format_diagnostics("s.rt", "C 0,0,0 0,0,1 180", std::slice::from_ref(&d), false).contains(": warning: ")
        );
        assert!(format_diagnostics("s.rt", "C 0,0,0 0,0,1 180", &[d], true).contains(": error: "));
    }
}
