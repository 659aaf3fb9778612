//! The identifiers the format knows, each with its element name and syntax,
//! and the "did you mean" suggestion for an unknown one (edit distance, case,
//! and spelled-out words such as `sphere`).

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
    /// `TF`
    ImageTexture,
    /// `TC`
    CheckerTexture,
    /// `TUC`
    UvCheckerTexture,
    /// `B`
    BumpMap,
}

/// One known identifier.
pub struct Identifier {
    /// As written in the file.
    pub text: &'static str,
    /// What it introduces.
    pub element: Element,
    /// Its name in messages.
    pub name: &'static str,
    /// Its line, shown as help.
    pub syntax: &'static str,
}

const fn id(text: &'static str, element: Element, name: &'static str, syntax: &'static str) -> Identifier {
    Identifier {
        text,
        element,
        name,
        syntax,
    }
}

/// Every identifier, most frequent first.
pub const IDENTIFIERS: [Identifier; 19] = [
    id(
        "tr",
        Element::Triangle,
        "triangle",
        "tr vertex vertex vertex rgb [material] [texture] [texture]",
    ),
    id(
        "sp",
        Element::Sphere,
        "sphere",
        "sp center diameter rgb [material] [texture] [texture]",
    ),
    id(
        "pl",
        Element::Plane,
        "plane",
        "pl point normal rgb [material] [texture] [texture]",
    ),
    id(
        "cy",
        Element::Cylinder,
        "cylinder",
        "cy center axis diameter height rgb [material] [texture] [texture]",
    ),
    id(
        "co",
        Element::Cone,
        "cone",
        "co apex axis radius height rgb [material] [texture] [texture]",
    ),
    id(
        "sq",
        Element::Square,
        "square",
        "sq center normal side rgb [material] [texture] [texture]",
    ),
    id(
        "mesh",
        Element::Mesh,
        "mesh",
        "mesh model.obj position orientation scale rgb [material] [texture] [texture]",
    ),
    id("A", Element::Ambient, "ambient light", "A ratio rgb"),
    id(
        "C",
        Element::Camera,
        "camera",
        "C position orientation fov [samples] [bounces] [threads]",
    ),
    id(
        "c",
        Element::OldCamera,
        "camera",
        "c position orientation fov [samples] [bounces] [threads]",
    ),
    id("L", Element::Light, "light", "L position intensity [rgb]"),
    id("l", Element::Light, "light", "l position intensity [rgb]"),
    id("R", Element::Resolution, "resolution", "R width height"),
    id("M", Element::Material, "material", "M name rgb reflection"),
    id(
        "MA",
        Element::AdvancedMaterial,
        "material",
        "MA name rgb reflection diffuse specular shininess",
    ),
    id("TF", Element::ImageTexture, "image texture", "TF name path [scale]"),
    id(
        "TC",
        Element::CheckerTexture,
        "checker texture",
        "TC name rgb rgb scale",
    ),
    id(
        "TUC",
        Element::UvCheckerTexture,
        "uv checker texture",
        "TUC name rgb rgb scale",
    ),
    id("B", Element::BumpMap, "bump map", "B name path [strength]"),
];

/// The identifier spelled exactly `text`.
pub fn find(text: &str) -> Option<&'static Identifier> {
    IDENTIFIERS.iter().find(|known| known.text == text)
}

/// Words authors write instead of an identifier.
const WORDS: [(&str, &str); 14] = [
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
];

/// The known identifier `text` was probably meant to be.
pub fn suggestion(text: &str) -> Option<&'static str> {
    let lower = text.to_lowercase();
    if let Some((_, known)) = WORDS.iter().find(|(word, _)| *word == lower) {
        return Some(known);
    }
    if let Some(known) = IDENTIFIERS.iter().find(|known| known.text.eq_ignore_ascii_case(text)) {
        return Some(known.text);
    }
    let length = text.chars().count();
    if !(2..=8).contains(&length) {
        return None;
    }
    let allowed = if length >= 4 { 2 } else { 1 };
    let candidates = IDENTIFIERS
        .iter()
        .map(|known| known.text)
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
        assert_eq!(suggestion("xyzzy"), None);
        assert_eq!(suggestion("S"), None);
    }

    #[test]
    fn every_identifier_is_found() {
        for known in &IDENTIFIERS {
            assert_eq!(find(known.text).map(|k| k.text), Some(known.text));
        }
        assert!(find("sph").is_none());
    }
}
