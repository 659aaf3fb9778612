//! The elements the format knows ([`Element`]; each identifier's name,
//! syntax and fields are in the element docs, [`super::elements`]), and the
//! "did you mean" suggestion for an unknown identifier (edit distance,
//! case, and spelled-out words such as `sphere`).

use super::elements::{self, ElementDoc};
use crate::diagnostic::suggest;

/// What an identifier introduces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Element {
    /// `A`
    Ambient,
    /// `C`
    Camera,
    /// `c` (older subject)
    OldCamera,
    /// `L` or `l`
    Light,
    /// `R`
    Resolution,
    /// `PT` (path mode)
    PathMode,
    /// `DOF` (depth of field)
    DepthOfField,
    /// `sp`
    Sphere,
    /// `pl`
    Plane,
    /// `cy`
    Cylinder,
    /// `co`
    Cone,
    /// `tr`
    Triangle,
    /// `sq`
    Square,
    /// `mesh`
    Mesh,
    /// `M`
    Material,
    /// `MA`
    AdvancedMaterial,
    /// `mat` (a physically based material, path mode)
    PhysicalMaterial,
    /// `TF`
    ImageTexture,
    /// `TC`
    CheckerTexture,
    /// `TUC`
    UvCheckerTexture,
    /// `B`
    BumpMap,
}

/// The element whose identifier is spelled exactly `text` (its docs, with
/// its name and fields: [`super::elements`]).
pub fn find(text: &str) -> Option<&'static ElementDoc> {
    elements::find(text)
}

/// Words authors write instead of an identifier.
const WORDS: [(&str, &str); 17] = [
    ("sphere", "sp"),
    ("plane", "pl"),
    ("cylinder", "cy"),
    ("cone", "co"),
    ("triangle", "tr"),
    ("square", "sq"),
    ("model", "mesh"),
    ("obj", "mesh"),
    ("camera", "C"),
    ("light", "L"),
    ("ambient", "A"),
    ("resolution", "R"),
    ("material", "M"),
    ("bump", "B"),
    ("path", "PT"),
    ("pathtracing", "PT"),
    ("mtl", "mat"),
];

/// The known identifier `text` was probably meant to be.
pub fn suggestion(text: &str) -> Option<&'static str> {
    let lower = text.to_lowercase();
    if let Some((_, known)) = WORDS.iter().find(|(word, _)| *word == lower) {
        return Some(known);
    }
    if let Some(known) = elements::all()
        .iter()
        .find(|known| known.identifier.eq_ignore_ascii_case(text))
    {
        return Some(known.identifier);
    }
    let length = text.chars().count();
    if !(2..=8).contains(&length) {
        return None;
    }
    let allowed = if length >= 4 { 2 } else { 1 };
    let candidates = elements::all()
        .iter()
        .map(|known| known.identifier)
        .filter(|known| known.len() >= 2);
    suggest::closest(text, candidates, allowed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions() {
        assert_eq!(suggestion("sph"), Some("sp"));
        assert_eq!(suggestion("cyl"), Some("cy"));
        assert_eq!(suggestion("SP"), Some("sp"));
        assert_eq!(suggestion("Sphere"), Some("sp"));
        assert_eq!(suggestion("tuc"), Some("TUC"));
        assert_eq!(suggestion("pt"), Some("PT"));
        assert_eq!(suggestion("Dof"), Some("DOF"));
        assert_eq!(suggestion("MAT"), Some("mat"));
        assert_eq!(suggestion("xyzzy"), None);
        assert_eq!(suggestion("S"), None);
    }

    #[test]
    fn every_identifier_is_found() {
        for known in elements::all() {
            assert_eq!(find(known.identifier).map(|k| k.identifier), Some(known.identifier));
        }
        assert!(find("sph").is_none());
    }
}
