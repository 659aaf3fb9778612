//! Formatting that only changes blanks: the fields of the lines of one
//! identifier are aligned in columns, one space after the widest of each
//! column, no blanks before the identifier or at the end of a line, one
//! space before a trailing comment. No field's text changes and no line
//! moves, so the formatted scene parses to the same elements, line for
//! line, and renders the same picture. Line endings (`\n`, `\r\n`) stay.

use minirt::format::elements;
use minirt::format::lexer::Line;
use std::collections::HashMap;
use std::ops::Range;

/// One line of the text as the formatter sees it.
struct Cut<'t> {
    /// The bytes of the line without its ending.
    range: Range<usize>,
    /// Its fields (the lexer's, split at blanks).
    fields: Vec<&'t str>,
    /// Its comment from the `#`, blanks at its end removed.
    comment: Option<&'t str>,
}

/// The lines of `text`, each cut into fields and comment.
fn cut(text: &str) -> Vec<Cut<'_>> {
    let mut lines = Vec::new();
    let mut start = 0;
    for (number, raw) in (1u32..).zip(text.split('\n')) {
        let content = raw.strip_suffix('\r').unwrap_or(raw);
        let line = Line {
            number,
            text: content,
            offset: start,
        };
        let fields: Vec<&str> = line.fields().map(|field| field.text).collect();
        let after = match fields.last() {
            Some(last) => last.as_ptr() as usize - content.as_ptr() as usize + last.len(),
            None => 0,
        };
        let comment = content[after..]
            .find('#')
            .map(|at| content[after + at..].trim_end_matches([' ', '\t']));
        lines.push(Cut {
            range: start..start + content.len(),
            fields,
            comment,
        });
        start += raw.len() + 1;
    }
    lines
}

/// The formatted text of every line of `text` (without line endings).
fn formatted_lines(text: &str) -> Vec<(Range<usize>, String)> {
    let lines = cut(text);
    let mut widths: HashMap<&str, Vec<usize>> = HashMap::new();
    for line in &lines {
        let Some(first) = line.fields.first() else { continue };
        if elements::find(first).is_none() {
            continue;
        }
        let columns = widths.entry(first).or_default();
        for (index, field) in line.fields.iter().enumerate() {
            let width = field.chars().count();
            match columns.get_mut(index) {
                Some(column) => *column = (*column).max(width),
                None => columns.push(width),
            }
        }
    }
    lines
        .into_iter()
        .map(|line| {
            let columns = line.fields.first().and_then(|first| widths.get(first));
            let mut out = String::new();
            let last = line.fields.len().saturating_sub(1);
            for (index, field) in line.fields.iter().enumerate() {
                out.push_str(field);
                if index < last {
                    let width = columns.and_then(|c| c.get(index)).copied().unwrap_or(0);
                    let padding = width.saturating_sub(field.chars().count());
                    out.push_str(&" ".repeat(padding + 1));
                }
            }
            if let Some(comment) = line.comment {
                if !out.is_empty() {
                    out.push(' ');
                }
                out.push_str(comment);
            }
            (line.range, out)
        })
        .collect()
}

/// `text` formatted.
pub fn format(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut written = 0;
    for (range, line) in formatted_lines(text) {
        out.push_str(&text[written..range.start]);
        out.push_str(&line);
        written = range.end;
    }
    out.push_str(&text[written..]);
    out
}

/// The edits that format `text`: one per line that changes, replacing the
/// line without its ending.
pub fn edits(text: &str) -> Vec<(Range<usize>, String)> {
    formatted_lines(text)
        .into_iter()
        .filter(|(range, line)| text.get(range.clone()) != Some(line.as_str()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_of_one_identifier_are_aligned() {
        let text =
            "  sp\t0,0,0  2 255,0,0   \nsp 10,0,0 12.5 9,9,9 shiny\n#  note  \n\nMA  shiny 1,1,1 0 0.9 0.1 5 # red\r\n";
        let formatted = format(text);
        assert_eq!(
            formatted,
            "sp 0,0,0  2    255,0,0\nsp 10,0,0 12.5 9,9,9   shiny\n#  note\n\nMA shiny 1,1,1 0 0.9 0.1 5 # red\r\n"
        );
        assert_eq!(format(&formatted), formatted, "formatting twice changes nothing more");
        assert_eq!(edits(&formatted), Vec::new());
    }

    #[test]
    fn unknown_lines_get_single_blanks_and_fields_keep_their_text() {
        let text = "xyz   a\t\tb\nsp 0, 0, 1 1.50 1,2,3";
        assert_eq!(format(text), "xyz a b\nsp 0, 0, 1 1.50 1,2,3");
    }

    #[test]
    fn edits_replace_the_changed_lines_only() {
        let text = "A 0.2 255,255,255\nA  0.2 255,255,255\n";
        assert_eq!(edits(text), [(18..36, "A 0.2 255,255,255".to_string())]);
    }
}
