//! The element docs as Markdown, for hovers and completion details: an
//! element (syntax, every field with its kind, unit, rule and default, an
//! example), one field ("sphere diameter — must be > 0"), and their plain
//! one-line summaries. Only a small subset of Markdown is written (bold,
//! code spans, one fenced block, a list), which every editor shows and
//! the playground renders itself.

use minirt::format::elements::{ElementDoc, FieldDoc, Presence};

/// The kind, unit and default of `field`: "Number, world units" or
/// "RGB, optional (default 255,255,255)".
pub fn field_kind(field: &FieldDoc) -> String {
    let mut text = field.kind.word().to_string();
    if let Some(unit) = field.unit {
        text.push_str(", ");
        text.push_str(unit);
    }
    if let Presence::Optional(default) = field.presence {
        text.push_str(&format!(", optional (default {default})"));
    }
    text
}

/// One list item for `field`: "`diameter` — Number, world units, must be > 0: its diameter".
fn field_item(field: &FieldDoc) -> String {
    let mut text = format!("- `{}` — {}", field.syntax_word(), field_kind(field));
    if let Some(rule) = field.rule() {
        text.push_str(", ");
        text.push_str(&rule);
    }
    text.push_str(": ");
    text.push_str(field.about);
    text
}

/// The whole docs of an element: what it is, its syntax, its fields, its
/// rules and an example.
pub fn element(doc: &ElementDoc) -> String {
    let mut text = format!(
        "**`{}`** — {}\n\n{}\n\n```\n{}\n```\n",
        doc.identifier,
        doc.name,
        doc.about,
        doc.syntax()
    );
    for field in doc.fields {
        text.push('\n');
        text.push_str(&field_item(field));
    }
    if !doc.fields.is_empty() {
        text.push('\n');
    }
    if !doc.rules.is_empty() {
        text.push_str(&format!("\nRules: {}.\n", doc.rules));
    }
    text.push_str(&format!("\nExample: `{}`", doc.example));
    text
}

/// The heading of a field: "sphere diameter — must be > 0" (or its kind
/// when it has no rule).
pub fn field_title(doc: &ElementDoc, field: &FieldDoc) -> String {
    let rule = field.rule().unwrap_or_else(|| field.kind.word().to_string());
    format!("{} {} — {}", doc.name, field.label, rule)
}

/// The docs of field `index` of `doc`: its heading, kind, meaning, and the
/// line's syntax.
pub fn field(doc: &ElementDoc, index: usize, field: &FieldDoc) -> String {
    format!(
        "**{}**\n\n{}: {}.\n\nField {} of `{}`",
        field_title(doc, field),
        field_kind(field),
        field.about,
        index + 1,
        doc.syntax()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use minirt::format::elements;

    #[test]
    fn an_element_shows_its_syntax_fields_and_example() {
        let sphere = elements::find("sp").expect("sp");
        let text = element(sphere);
        assert!(text.starts_with("**`sp`** — sphere"), "{text}");
        assert!(text.contains("\nsp center diameter rgb [material] [texture] [texture]\n"));
        assert!(text.contains("- `diameter` — Number, world units, must be > 0: its diameter"));
        assert!(text.contains("- `[material]` — Name, optional (default none"));
        assert!(text.ends_with("Example: `sp 0,1,0 2 230,60,60 shiny`"));
    }

    #[test]
    fn a_field_says_which_it_is_and_its_rule() {
        let sphere = elements::find("sp").expect("sp");
        let diameter = sphere.field(1).expect("diameter");
        assert_eq!(field_title(sphere, diameter), "sphere diameter — must be > 0");
        let text = field(sphere, 1, diameter);
        assert!(text.contains("Number, world units: its diameter."), "{text}");
        let camera = elements::find("C").expect("C");
        let samples = camera.field(3).expect("samples");
        assert_eq!(field_kind(samples), "integer, optional (default 100)");
    }
}
