//! Material and texture names across a file: go to definition, find
//! references, and rename (checked: a valid name, not one already defined).

use crate::analysis::Analysis;
use crate::hover::namespace_word;
use minirt::format::fields;
use std::fmt;
use std::ops::Range;

/// Why a rename cannot be done.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RenameError {
    /// The cursor is not on a material or texture name.
    NotAName,
    /// The new text is not a valid name (the reason, as the parser says it).
    Invalid(String),
    /// The new name is already defined in the same namespace.
    Taken(String),
}

impl fmt::Display for RenameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenameError::NotAName => f.write_str("only material and texture names can be renamed"),
            RenameError::Invalid(why) => write!(f, "not a valid name: {why}"),
            RenameError::Taken(name) => write!(f, "`{name}` is already defined"),
        }
    }
}

impl std::error::Error for RenameError {}

/// Where the name at byte `offset` is defined (its first definition).
pub fn definition(analysis: &Analysis, offset: usize) -> Option<Range<usize>> {
    let site = analysis.name_at(offset)?;
    let name = analysis.slice(&site.range);
    analysis.definition(site.namespace, name).map(|d| d.range.clone())
}

/// Every place the name at byte `offset` is written; its definitions too
/// when `with_definitions`.
pub fn references(analysis: &Analysis, offset: usize, with_definitions: bool) -> Vec<Range<usize>> {
    let Some(site) = analysis.name_at(offset) else {
        return Vec::new();
    };
    let name = analysis.slice(&site.range);
    analysis
        .sites_of(site.namespace, name)
        .filter(|other| with_definitions || !other.defines)
        .map(|other| other.range.clone())
        .collect()
}

/// The name at byte `offset`, if it can be renamed.
pub fn prepare_rename(analysis: &Analysis, offset: usize) -> Option<Range<usize>> {
    analysis.name_at(offset).map(|site| site.range.clone())
}

/// The edits that rename the name at byte `offset` to `new_name` everywhere.
pub fn rename(analysis: &Analysis, offset: usize, new_name: &str) -> Result<Vec<(Range<usize>, String)>, RenameError> {
    let site = analysis.name_at(offset).ok_or(RenameError::NotAName)?;
    if new_name.is_empty() || new_name.contains(|c: char| c.is_whitespace()) || new_name.starts_with('#') {
        return Err(RenameError::Invalid(
            "a name is one word, without blanks, not starting with `#`".to_string(),
        ));
    }
    fields::name(new_name).map_err(|problem| RenameError::Invalid(format!("it {}", problem.detail)))?;
    let old = analysis.slice(&site.range);
    if new_name != old && analysis.definition(site.namespace, new_name).is_some() {
        return Err(RenameError::Taken(format!(
            "{} {new_name}",
            namespace_word(site.namespace)
        )));
    }
    Ok(analysis
        .sites_of(site.namespace, old)
        .map(|other| (other.range.clone(), new_name.to_string()))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "sp 0,0,0 1 9,9,9 glass wood\nM glass 9,9,9 0\nTF wood wood.png\npl 0,0,0 0,1,0 9,9,9 glass\nTC glass 0,0,0 1,1,1 1\n";

    fn at(needle: &str, nth: usize) -> usize {
        SCENE.match_indices(needle).nth(nth).map_or(usize::MAX, |(at, _)| at)
    }

    #[test]
    fn definitions_and_references_keep_to_their_namespace() {
        let analysis = Analysis::new(SCENE);
        assert_eq!(
            definition(&analysis, at("glass", 0)),
            Some(at("glass", 1)..at("glass", 1) + 5)
        );
        assert_eq!(
            definition(&analysis, at("wood", 0)),
            Some(at("wood", 1)..at("wood", 1) + 4)
        );
        assert_eq!(definition(&analysis, at("9,9,9", 0)), None);
        let uses = references(&analysis, at("glass", 1), false);
        assert_eq!(
            uses,
            [at("glass", 0)..at("glass", 0) + 5, at("glass", 2)..at("glass", 2) + 5]
        );
        assert_eq!(
            references(&analysis, at("glass", 0), true).len(),
            3,
            "not the texture `glass`"
        );
        assert_eq!(
            references(&analysis, at("wood.png", 0), true),
            Vec::<Range<usize>>::new()
        );
    }

    #[test]
    fn a_rename_changes_every_site_of_the_name() {
        let analysis = Analysis::new(SCENE);
        let edits = rename(&analysis, at("glass", 2), "crystal").expect("renamed");
        assert_eq!(edits.len(), 3);
        assert!(edits
            .iter()
            .all(|(range, text)| &SCENE[range.clone()] == "glass" && text == "crystal"));
        assert_eq!(prepare_rename(&analysis, at("M ", 0)), None);
    }

    #[test]
    fn a_rename_refuses_bad_and_taken_names() {
        let analysis = Analysis::new(SCENE);
        assert!(matches!(
            rename(&analysis, at("glass", 0), "2x"),
            Err(RenameError::Invalid(_))
        ));
        assert!(matches!(
            rename(&analysis, at("glass", 0), "a b"),
            Err(RenameError::Invalid(_))
        ));
        assert_eq!(
            rename(&analysis, at("wood", 0), "glass"),
            Err(RenameError::Taken("texture glass".to_string()))
        );
        assert_eq!(rename(&analysis, at("sp", 0), "x"), Err(RenameError::NotAName));
    }
}
