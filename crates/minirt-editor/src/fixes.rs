//! Quick fixes: the replacement a diagnostic's help proposes — "did you
//! mean `sp`?" for an unknown identifier or an undefined name, "remove the
//! blanks after the commas: `0,0,1`" for a split vector or color — as an
//! edit of the diagnostic's bytes.

use minirt::Diagnostic;
use std::ops::Range;

/// One fix: replace `range` by `replacement`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fix {
    /// What the editor's menu says.
    pub title: String,
    /// The bytes replaced.
    pub range: Range<usize>,
    /// Their new text.
    pub replacement: String,
}

/// The text in backticks right after `marker` in `help`.
fn quoted_after<'h>(help: &'h str, marker: &str) -> Option<&'h str> {
    let rest = &help[help.find(marker)? + marker.len()..];
    let rest = rest.strip_prefix('`')?;
    let end = rest.find('`')?;
    Some(&rest[..end]).filter(|text| !text.is_empty())
}

/// The fix that `diagnostic` of `text` proposes, if its help has one.
pub fn fix(text: &str, diagnostic: &Diagnostic) -> Option<Fix> {
    if diagnostic.file.is_some() {
        return None;
    }
    let help = diagnostic.help.as_deref()?;
    let range = diagnostic.span?.byte_range()?;
    let written = text.get(range.clone())?;
    let replacement = quoted_after(help, "did you mean ").or_else(|| quoted_after(help, "after the commas: "))?;
    if replacement == written {
        return None;
    }
    Some(Fix {
        title: format!("Replace `{written}` with `{replacement}`"),
        range,
        replacement: replacement.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::check;
    use minirt::NoAssets;

    fn fixes(text: &str) -> Vec<Fix> {
        check(text, None, &NoAssets)
            .diagnostics
            .iter()
            .filter_map(|d| fix(text, d))
            .collect()
    }

    #[test]
    fn did_you_mean_becomes_a_replacement() {
        let text =
            "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nsph 0,0,0 1 9,9,9\nsp 0,0,0 1 9,9,9 shinny\nM shiny 1,1,1 0\n";
        let found = fixes(text);
        assert_eq!(found.len(), 2, "{found:?}");
        assert_eq!(
            (&text[found[0].range.clone()], found[0].replacement.as_str()),
            ("sph", "sp")
        );
        assert_eq!(found[0].title, "Replace `sph` with `sp`");
        assert_eq!(
            (&text[found[1].range.clone()], found[1].replacement.as_str()),
            ("shinny", "shiny")
        );
    }

    #[test]
    fn blanks_after_commas_are_removed() {
        let text = "A 0.2 255,255,255\nC 0,0,-5 0, 0, 1 70\nsp 0,0,0 1 9,9,9\n";
        let found = fixes(text);
        assert_eq!(found.len(), 1, "{found:?}");
        assert_eq!(
            (&text[found[0].range.clone()], found[0].replacement.as_str()),
            ("0, 0, 1", "0,0,1")
        );
    }
}
