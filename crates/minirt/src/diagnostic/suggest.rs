//! "Did you mean …?": the edit distance between two words and the closest
//! of a list of known words. Used for unknown identifiers (the parse stage),
//! undefined material and texture names (the resolve stage) and misspelt
//! commands (the CLI).

/// Levenshtein distance between two short strings, in characters
/// (insertions, deletions and substitutions each count 1).
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        current[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous[j] + usize::from(ca != *cb);
            current[j + 1] = substitution.min(previous[j + 1] + 1).min(current[j] + 1);
        }
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

/// The word of `known` nearest to `typed`, if it is at most `max_distance`
/// edits away (the first of equally near ones).
pub fn closest<'k>(typed: &str, known: impl IntoIterator<Item = &'k str>, max_distance: usize) -> Option<&'k str> {
    known
        .into_iter()
        .map(|word| (edit_distance(typed, word), word))
        .filter(|(distance, _)| *distance <= max_distance)
        .min_by_key(|(distance, _)| *distance)
        .map(|(_, word)| word)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance() {
        assert_eq!(edit_distance("sph", "sp"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "ab"), 2);
        assert_eq!(edit_distance("é", "e"), 1);
    }

    #[test]
    fn closest_is_the_nearest_within_the_limit() {
        let known = ["shiny", "matte", "mirror"];
        assert_eq!(closest("shiny2", known, 2), Some("shiny"));
        assert_eq!(closest("glass", known, 2), None);
        assert_eq!(closest("x", [], 2), None);
        assert_eq!(
            closest("ab", ["ac", "ad"], 1),
            Some("ac"),
            "the first of equally near words"
        );
    }
}
