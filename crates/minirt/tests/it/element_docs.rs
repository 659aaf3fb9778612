//! The element docs (`format::elements`) say what the parser and the
//! resolver do: every example line is a valid element, every field is
//! named in messages as the docs name it, and every documented range is
//! the one enforced (a value just outside it is an error at that field
//! saying the documented rule, a value at its edge is accepted).

use minirt::format::elements::{self, Bounds, ElementDoc, FieldKind};
use minirt::{DiagnosticKind, LoadOptions, MemoryLoader, Scene, SceneError};

/// The files the examples name.
fn files() -> MemoryLoader {
    let image = image::RgbImage::from_fn(8, 8, |x, y| image::Rgb([(x * 30) as u8, (y * 30) as u8, 90]));
    let mut png = std::io::Cursor::new(Vec::new());
    image::DynamicImage::ImageRgb8(image)
        .write_to(&mut png, image::ImageFormat::Png)
        .expect("a PNG in memory");
    let png = png.into_inner();
    let model = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".to_vec();
    [("texture.png", png.clone()), ("bump.png", png), ("model.obj", model)]
        .into_iter()
        .collect()
}

/// The examples of every element but those in `left_out`, one a line.
fn examples_without(left_out: &[&str]) -> String {
    let mut text = String::new();
    for doc in elements::all() {
        if !left_out.contains(&doc.identifier) {
            text.push_str(doc.example);
            text.push('\n');
        }
    }
    text
}

/// Reads `text` with the examples' files.
fn read(text: &str) -> Result<minirt::LoadedScene, SceneError> {
    let loader = files();
    let options = LoadOptions {
        loader: &loader,
        ..LoadOptions::default()
    };
    Scene::from_str_with(text, "docs.rt", options)
}

/// A scene around one line of `doc`: every other example (one camera).
fn scene_with(doc: &ElementDoc, line: &str) -> String {
    let left_out: &[&str] = match doc.identifier {
        "C" | "c" => &["C", "c"],
        other => &["c", other],
    };
    format!("{}{line}\n", examples_without(left_out))
}

/// The example's fields, completed with placeholders up to field `index`.
fn fields_up_to(doc: &ElementDoc, index: usize) -> Vec<String> {
    let mut fields: Vec<String> = doc.example.split_whitespace().skip(1).map(str::to_string).collect();
    for field in doc
        .fields
        .iter()
        .skip(fields.len())
        .take((index + 1).saturating_sub(fields.len()))
    {
        fields.push(field.placeholder.to_string());
    }
    fields
}

/// `doc`'s line with field `index` written as `text`, and the column it starts at.
fn line_with(doc: &ElementDoc, index: usize, text: &str) -> (String, u32) {
    let mut fields = fields_up_to(doc, index);
    fields[index] = text.to_string();
    let before: usize = doc.identifier.len() + fields[..index].iter().map(|f| f.len() + 1).sum::<usize>();
    (format!("{} {}", doc.identifier, fields.join(" ")), before as u32 + 2)
}

#[test]
fn the_examples_are_valid_lines() {
    let all = read(&examples_without(&["c"])).map_err(|e| e.to_string());
    assert!(all.as_ref().is_ok_and(|loaded| loaded.warnings.is_empty()), "{all:?}");
    let old_camera = read(&examples_without(&["C"])).map_err(|e| e.to_string());
    assert!(old_camera.is_ok(), "{old_camera:?}");
}

#[test]
fn the_snippet_placeholders_make_valid_lines() {
    for doc in elements::all() {
        let fields: Vec<&str> = doc.fields.iter().map(|f| f.placeholder).collect();
        let line = format!("{} {}", doc.identifier, fields.join(" "));
        let mut text = String::new();
        for (identifier, around) in [
            ("A", "A 0.2 255,255,255"),
            ("C", "C 0,0,-10 0,0,1 70"),
            ("M", "M shiny 255,255,255 0"),
            ("TC", "TC checks 0,0,0 255,255,255 1"),
            ("B", "B bumps bump.png"),
        ] {
            let defines_it = doc.fields.first().map(|f| f.placeholder) == around.split(' ').nth(1);
            let same = identifier == doc.identifier || (identifier == "C" && doc.identifier == "c");
            if !same && !defines_it {
                text.push_str(around);
                text.push('\n');
            }
        }
        text.push_str(&line);
        let read = read(&text).map_err(|e| e.to_string());
        assert!(read.is_ok(), "{line}: {read:?}");
    }
}

/// Text that no field of `kind` accepts.
fn malformed(kind: FieldKind) -> &'static str {
    match kind {
        FieldKind::Number | FieldKind::Integer => "x",
        FieldKind::Point | FieldKind::Direction | FieldKind::Color => "1,2",
        FieldKind::Defines(_) | FieldKind::Uses(_) => "9lives",
        FieldKind::Path(_) => "a-path-that-is-much-longer-than-fifty-characters.png",
    }
}

#[test]
fn messages_name_fields_as_the_docs_do() {
    for doc in elements::all() {
        for (index, field) in doc.fields.iter().enumerate() {
            let (line, column) = line_with(doc, index, malformed(field.kind));
            let error = read(&scene_with(doc, &line)).expect_err(&line);
            let line_number = scene_with(doc, &line).lines().count() as u32;
            let prefix = format!("{} {} ", doc.name, field.label);
            let found = error.diagnostics.iter().find(|d| {
                d.span.is_some_and(|s| s.line == line_number && s.column == column) && d.message.starts_with(&prefix)
            });
            assert!(
                found.is_some(),
                "`{line}`: no error at column {column} starting `{prefix}`: {error}"
            );
        }
    }
}

/// A value just outside `bounds`, and one at its edge.
fn outside_and_edge(bounds: Bounds) -> Option<(f64, f64)> {
    match bounds {
        Bounds::Any => None,
        Bounds::Positive => Some((0.0, 0.001)),
        Bounds::Unit => Some((1.5, 1.0)),
        Bounds::UpTo(max) => Some((max + 1.0, max)),
        Bounds::AtLeast(min) => Some((min - 1.0, min)),
        Bounds::Between(min, max) => Some((max + 1.0, min)),
    }
}

#[test]
fn documented_ranges_are_the_enforced_ones() {
    let mut checked = 0;
    for doc in elements::all() {
        for (index, field) in doc.fields.iter().enumerate() {
            let Some((outside, edge)) = outside_and_edge(field.bounds) else {
                continue;
            };
            let rule = field.bounds.text(field.kind).expect("a rule");
            let (line, _) = line_with(doc, index, &outside.to_string());
            let text = scene_with(doc, &line);
            let error = read(&text).expect_err(&line);
            let prefix = format!("{} {} must be", doc.name, field.label);
            let found = error
                .diagnostics
                .iter()
                .find(|d| d.kind == DiagnosticKind::OutOfRange && d.message.starts_with(&prefix));
            assert!(
                found.is_some_and(|d| d.message.contains(&rule)),
                "`{line}`: no error `{prefix} … {rule}`: {error}"
            );
            let (line, _) = line_with(doc, index, &edge.to_string());
            let accepted = read(&scene_with(doc, &line)).map_err(|e| e.to_string());
            assert!(accepted.is_ok(), "`{line}` should be accepted: {accepted:?}");
            checked += 1;
        }
    }
    assert!(checked >= 25, "only {checked} ranges checked");
}

#[test]
fn the_parser_knows_exactly_the_documented_identifiers() {
    for doc in elements::all() {
        assert_eq!(
            minirt::format::identifiers::find(doc.identifier).map(|d| d.element),
            Some(doc.element)
        );
    }
    let mut diagnostics = minirt::diagnostic::Diagnostics::new();
    minirt::format::parse("xx 1\n", &mut diagnostics);
    assert_eq!(diagnostics.as_slice()[0].kind, DiagnosticKind::UnknownIdentifier);
}
