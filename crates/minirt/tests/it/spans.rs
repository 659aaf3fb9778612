//! Every span a diagnostic carries knows its bytes, and they agree with its
//! line and columns: slicing the scene text with the byte range gives the
//! characters the line and columns name, whatever the stage that reported
//! it and whatever the line holds (tabs, `\r\n`, letters beyond ASCII).

use minirt::diagnostic::Span;
use minirt::{Diagnostic, Scene};

/// The characters `span` names by line and columns.
fn by_columns(text: &str, span: Span) -> String {
    let line = text.split('\n').nth(span.line as usize - 1).expect("the span's line");
    let line = line.strip_suffix('\r').unwrap_or(line);
    line.chars()
        .skip(span.column as usize - 1)
        .take(span.len as usize)
        .collect()
}

/// Every span of `diagnostic`, its notes' included.
fn spans(diagnostic: &Diagnostic) -> Vec<Span> {
    let notes = diagnostic.notes.iter().filter_map(|note| note.span);
    diagnostic.span.into_iter().chain(notes).collect()
}

#[test]
fn byte_ranges_agree_with_lines_and_columns_at_every_stage() {
    let text = "A 1.5 255,255,255\r\n\
                C 0,0,0 0,0,0 70\r\n\
                sph\t0,0,0 1 255,0,0\n\
                sp 0,0,0 -2 255,0,0 rouge_é\n\
                sp 0,0,0 2 255,0,0 damier\n\
                TC damier 0,0,0 255,255,255 1\n\
                cy 0,0,0 0, 1, 0 2 2 255,0,0 extra\n\
                tr 0,0,0 1,1,1 2,2,2 255,0,0\n\
                pl 0,0,0 0,1,0\n\
                M mat 255,255,255 0.5\n\
                M mat 255,255,255 0.5\n";
    let error = Scene::from_str(text, "spans.rt").expect_err("the scene is full of errors");
    let mut checked = 0;
    for diagnostic in &error.diagnostics {
        for span in spans(diagnostic) {
            let range = span.byte_range().unwrap_or_else(|| panic!("no bytes: {diagnostic:#?}"));
            assert_eq!(text[range].to_string(), by_columns(text, span), "{diagnostic:#?}");
            checked += 1;
        }
    }
    // Lines 1 to 9 and 11, line 4 twice (diameter, then `rouge_é`), the
    // note on line 6 at `damier`'s definition.
    assert_eq!(checked, 11, "{error}");
}

#[test]
fn a_missing_field_is_a_point_just_after_the_last_field() {
    let text = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nL 0,5,0\n";
    let error = Scene::from_str(text, "point.rt").expect_err("the light has no intensity");
    let span = error.diagnostics[0].span.expect("the missing field's place");
    assert_eq!(span, Span::new(3, 8, 0));
    let end_of_position = text.find("0,5,0").map(|at| at + 5);
    assert_eq!(span.byte_range(), end_of_position.map(|end| end..end));
}
