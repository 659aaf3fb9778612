//! Hover: what the thing under the cursor is. On an identifier, the
//! element's docs (syntax, fields, example); on a field, which field it is
//! and its rule; on a material or texture name, its definition line (or
//! that it has none, with the nearest defined name).

use crate::analysis::{Analysis, Role};
use crate::markdown;
use minirt::diagnostic::suggest;
use minirt::format::elements::{FieldKind, Namespace};
use minirt::format::identifiers;
use std::ops::Range;

/// What to show for a place in the text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Hover {
    /// The bytes it is about (the word under the cursor).
    pub range: Range<usize>,
    /// What to show, in Markdown.
    pub markdown: String,
}

/// "material" or "texture".
pub fn namespace_word(namespace: Namespace) -> &'static str {
    match namespace {
        Namespace::Material => "material",
        Namespace::Texture => "texture",
    }
}

/// The hover at byte `offset` of the analysed text, if anything is there.
pub fn hover(analysis: &Analysis, offset: usize) -> Option<Hover> {
    let (line, token) = analysis.token_at(offset)?;
    let range = token.range.clone();
    let markdown = match (token.role, line.doc) {
        (Role::Identifier, Some(doc)) => markdown::element(doc),
        (Role::Identifier, None) => {
            let written = analysis.slice(&range);
            match identifiers::suggestion(written) {
                Some(known) => format!("Unknown identifier `{written}`: did you mean `{known}`?"),
                None => format!("Unknown identifier `{written}`."),
            }
        }
        (Role::Field { index, doc: field }, Some(doc)) => match field.kind {
            FieldKind::Defines(namespace) | FieldKind::Uses(namespace) => {
                name(analysis, namespace, &range, &markdown::field_title(doc, field))
            }
            _ => markdown::field(doc, index, field),
        },
        (_, Some(doc)) => format!(
            "Extra field: `{}` takes {} fields.\n\n`{}`",
            doc.identifier,
            doc.fields.len(),
            doc.syntax()
        ),
        (_, None) => return None,
    };
    Some(Hover { range, markdown })
}

/// The hover of a name: where it is defined and how often it is used.
fn name(analysis: &Analysis, namespace: Namespace, range: &Range<usize>, title: &str) -> String {
    let written = analysis.slice(range);
    let word = namespace_word(namespace);
    let uses = analysis
        .sites_of(namespace, written)
        .filter(|site| !site.defines)
        .count();
    let used = match uses {
        0 => "not used by any object".to_string(),
        1 => "used by 1 object".to_string(),
        n => format!("used by {n} objects"),
    };
    match analysis.definition(namespace, written) {
        Some(definition) => {
            let line = &analysis.lines()[definition.line];
            format!(
                "**{word} `{written}`** — defined on line {}, {used}\n\n```\n{}\n```\n\n{title}",
                line.number,
                analysis.slice(&line.range).trim()
            )
        }
        None => {
            let defined = analysis.defined(namespace);
            let nearest = suggest::closest(written, defined.iter().map(|(name, _)| *name), 2);
            let hint = match nearest {
                Some(known) => format!(": did you mean `{known}`?"),
                None => ".".to_string(),
            };
            format!("**{word} `{written}`** — not defined in this file{hint}\n\n{title}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "A 0.2 255,255,255\nsp 0,0,0 2 255,0,0 shiny\nsp 1,0,0 2 255,0,0 shiny\nMA shiny 230,60,60 0.3 0.9 0.5 40\npl 0,0,0 0,1,0 9,9,9 shinny\nsph 1\n";

    fn at(needle: &str, nth: usize) -> usize {
        SCENE.match_indices(needle).nth(nth).map_or(usize::MAX, |(at, _)| at)
    }

    fn shown(offset: usize) -> String {
        hover(&Analysis::new(SCENE), offset)
            .map(|h| h.markdown)
            .unwrap_or_default()
    }

    #[test]
    fn an_identifier_shows_its_element() {
        let text = shown(at("sp ", 0));
        assert!(text.starts_with("**`sp`** — sphere"), "{text}");
        assert!(shown(at("sph", 0)).contains("did you mean `sp`?"));
    }

    #[test]
    fn a_field_shows_which_it_is() {
        let hover = hover(&Analysis::new(SCENE), at(" 2 ", 0) + 1).expect("a hover");
        assert_eq!(&SCENE[hover.range.clone()], "2");
        assert!(
            hover.markdown.starts_with("**sphere diameter — must be > 0**"),
            "{}",
            hover.markdown
        );
        assert!(shown(at("0.9", 0)).starts_with("**material diffuse — must be in [0, 1]**"));
    }

    #[test]
    fn a_name_shows_its_definition() {
        let text = shown(at("shiny", 0) + 2);
        assert!(
            text.starts_with("**material `shiny`** — defined on line 4, used by 2 objects"),
            "{text}"
        );
        assert!(text.contains("```\nMA shiny 230,60,60 0.3 0.9 0.5 40\n```"));
        let undefined = shown(at("shinny", 0));
        assert!(
            undefined.contains("not defined in this file: did you mean `shiny`?"),
            "{undefined}"
        );
    }

    #[test]
    fn blanks_and_comments_show_nothing() {
        assert_eq!(hover(&Analysis::new("# comment\n\nA 1"), 3), None);
        assert_eq!(hover(&Analysis::new(""), 0), None);
    }
}
