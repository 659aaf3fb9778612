//! The element tables of `docs/format.md`, made from the element docs:
//! one Markdown table per group (scene-wide elements, objects, materials,
//! textures), each row an identifier's line, what it is and its fields
//! with their kinds, rules and defaults. The docs hold them between
//! [`begin_marker`] and [`END_MARKER`] lines; a test keeps them current.

use crate::markdown::field_kind;
use minirt::format::elements::{self, ElementDoc, Group};

/// The line that ends a generated table in the docs.
pub const END_MARKER: &str = "<!-- end of the generated table -->";

/// The word naming `group` in its marker.
fn group_word(group: Group) -> &'static str {
    match group {
        Group::SceneWide => "scene-wide",
        Group::Object => "objects",
        Group::Material => "materials",
        Group::Texture => "textures",
    }
}

/// The line that starts the generated table of `group`.
pub fn begin_marker(group: Group) -> String {
    format!(
        "<!-- generated table: {} (from the element docs, crates/minirt/src/format/element_table.rs; \
         UPDATE_DOCS=1 cargo test -p minirt-editor --test format_docs rewrites it) -->",
        group_word(group)
    )
}

/// Every group, in the order of the docs.
pub const GROUPS: [Group; 4] = [Group::SceneWide, Group::Object, Group::Material, Group::Texture];

/// `text` safe in a table cell.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The fields of `doc` a table lists: for an object, its own (the color
/// and names every object ends with are said once above the table).
fn own_fields(doc: &ElementDoc) -> &'static [minirt::format::elements::FieldDoc] {
    if doc.group == Group::Object {
        &doc.fields[..doc.fields.len().saturating_sub(4)]
    } else {
        doc.fields
    }
}

/// One table row.
fn row(doc: &ElementDoc) -> String {
    let mut fields = Vec::new();
    for field in own_fields(doc) {
        let mut text = format!("`{}`: {}", field.syntax_word(), field_kind(field));
        if let Some(rule) = field.rule() {
            text.push_str(&format!(", {rule}"));
        }
        text.push_str(&format!(" — {}", field.about));
        fields.push(cell(&text));
    }
    let mut what = format!("**{}**: {}", doc.name, doc.about);
    if !doc.rules.is_empty() {
        what.push_str(&format!(" Rules: {}.", doc.rules));
    }
    let syntax = if doc.group == Group::Object {
        let own: Vec<String> = own_fields(doc).iter().map(|f| f.syntax_word()).collect();
        format!("{} {} rgb …", doc.identifier, own.join(" "))
    } else {
        doc.syntax()
    };
    format!(
        "| `{}` | {} | {} | `{}` |",
        cell(&syntax),
        cell(&what),
        fields.join("<br>"),
        cell(doc.example)
    )
}

/// The table of `group`, without its markers.
pub fn table(group: Group) -> String {
    let mut text = String::from("| line | what | fields | example |\n|---|---|---|---|\n");
    for doc in elements::all().iter().filter(|doc| doc.group == group) {
        text.push_str(&row(doc));
        text.push('\n');
    }
    text
}

/// `docs` with every generated table replaced by the current one; `Err`
/// names a group whose markers are missing.
pub fn updated(docs: &str) -> Result<String, String> {
    let mut out = docs.to_string();
    for group in GROUPS {
        let begin = begin_marker(group);
        let start = out.find(&begin).ok_or_else(|| format!("no `{begin}` line"))? + begin.len();
        let end = out[start..]
            .find(END_MARKER)
            .map(|at| start + at)
            .ok_or_else(|| format!("no `{END_MARKER}` after the {} table", group_word(group)))?;
        out.replace_range(start..end, &format!("\n{}", table(group)));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_has_the_syntax_fields_and_example() {
        let table = table(Group::Object);
        let sphere = table.lines().find(|l| l.starts_with("| `sp ")).unwrap_or("");
        assert!(
            sphere.starts_with("| `sp center diameter rgb …` | **sphere**: A sphere. |"),
            "{sphere}"
        );
        assert!(sphere.contains("`diameter`: Number, world units, must be > 0 — its diameter"));
        assert!(sphere.ends_with("| `sp 0,1,0 2 230,60,60 shiny` |"));
    }

    #[test]
    fn tables_are_replaced_between_their_markers() {
        let mut docs = String::from("# Docs\n");
        for group in GROUPS {
            docs.push_str(&format!("{}\nstale\n{END_MARKER}\ntext\n", begin_marker(group)));
        }
        let new = updated(&docs).expect("markers");
        assert!(!new.contains("stale"));
        assert_eq!(updated(&new), Ok(new.clone()));
        assert!(updated("# nothing").is_err());
    }
}
