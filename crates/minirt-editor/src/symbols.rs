//! The outline of a scene: the scene-wide elements (camera, lights, ambient
//! light, resolution) in file order, then the objects in one group per
//! kind, then the materials and the textures by name.

use crate::analysis::{Analysis, ElementLine, Role};
use minirt::format::elements::{FieldKind, Group};
use std::ops::Range;

/// What a symbol stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SymbolKind {
    /// `C` or `c`.
    Camera,
    /// `L` or `l`.
    Light,
    /// `A`, `R` and other scene-wide settings.
    Setting,
    /// The objects of one kind.
    ObjectGroup,
    /// One object line.
    Object,
    /// A material.
    Material,
    /// A texture or bump map.
    Texture,
}

/// One entry of the outline.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Symbol {
    /// What the outline shows.
    pub name: String,
    /// More, beside it (the line's fields).
    pub detail: String,
    /// What it is.
    pub kind: SymbolKind,
    /// All of it (its line, or a group's lines from first to last).
    pub range: Range<usize>,
    /// The part to select (the identifier, or the name defined).
    pub selection: Range<usize>,
    /// A group's members.
    pub children: Vec<Symbol>,
}

/// The most objects listed in one group (a scene of a million triangles
/// has a short outline; the group's detail gives the count).
pub const MAX_GROUP_MEMBERS: usize = 2000;

/// The plural of an element's name ("spheres", "meshes").
fn plural(name: &str) -> String {
    if name.ends_with('h') {
        format!("{name}es")
    } else {
        format!("{name}s")
    }
}

/// The symbol of one line named `name`, selecting `selection`.
fn line_symbol(analysis: &Analysis, line: &ElementLine, name: String, kind: SymbolKind) -> Symbol {
    let selection = line.identifier().range.clone();
    let detail = match line.fields() {
        [first, .., last] => analysis.slice(&(first.range.start..last.range.end)).to_string(),
        [only] => analysis.slice(&only.range).to_string(),
        [] => String::new(),
    };
    Symbol {
        name,
        detail,
        kind,
        range: line.range.clone(),
        selection,
        children: Vec::new(),
    }
}

/// The outline of the analysed text.
pub fn outline(analysis: &Analysis) -> Vec<Symbol> {
    let mut scene_wide = Vec::new();
    let mut groups: Vec<(&'static str, Vec<Symbol>, usize)> = Vec::new();
    let mut named = Vec::new();
    for line in analysis.lines() {
        let Some(doc) = line.doc else { continue };
        match doc.group {
            Group::SceneWide => {
                let kind = match doc.name {
                    "camera" => SymbolKind::Camera,
                    "light" => SymbolKind::Light,
                    _ => SymbolKind::Setting,
                };
                scene_wide.push(line_symbol(analysis, line, doc.name.to_string(), kind));
            }
            Group::Object => {
                let index = match groups.iter().position(|(name, _, _)| *name == doc.name) {
                    Some(index) => index,
                    None => {
                        groups.push((doc.name, Vec::new(), 0));
                        groups.len() - 1
                    }
                };
                let (_, members, count) = &mut groups[index];
                *count += 1;
                if members.len() < MAX_GROUP_MEMBERS {
                    members.push(line_symbol(analysis, line, doc.name.to_string(), SymbolKind::Object));
                }
            }
            Group::Material | Group::Texture => {
                let kind = if doc.group == Group::Material {
                    SymbolKind::Material
                } else {
                    SymbolKind::Texture
                };
                let defined = line.fields().iter().find(
                    |token| matches!(token.role, Role::Field { doc, .. } if matches!(doc.kind, FieldKind::Defines(_))),
                );
                let name = defined.map_or(String::new(), |token| analysis.slice(&token.range).to_string());
                let mut symbol = line_symbol(analysis, line, format!("{} {name}", doc.name), kind);
                if let Some(token) = defined {
                    symbol.selection = token.range.clone();
                }
                named.push(symbol);
            }
        }
    }
    let mut symbols = scene_wide;
    for (name, members, count) in groups {
        let (Some(first), Some(last)) = (members.first(), members.last()) else {
            continue;
        };
        let range = first.range.start..last.range.end;
        let detail = if count > members.len() {
            format!("{count} lines, the first {} listed", members.len())
        } else if count == 1 {
            "1 line".to_string()
        } else {
            format!("{count} lines")
        };
        symbols.push(Symbol {
            name: plural(name),
            detail,
            kind: SymbolKind::ObjectGroup,
            selection: first.selection.clone(),
            range,
            children: members,
        });
    }
    symbols.extend(named);
    symbols
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_outline_groups_objects_by_kind() {
        let text = "sp 0,0,0 1 9,9,9\nC 0,0,-5 0,0,1 70\nsp 1,0,0 1 9,9,9\nmesh m.obj 0,0,0 0,1,0 1 9,9,9\nM shiny 1,1,1 0\nTC checks 0,0,0 1,1,1 1\nxx 1\n";
        let outline = outline(&Analysis::new(text));
        let names: Vec<&str> = outline.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "camera",
                "spheres",
                "meshes",
                "material shiny",
                "checker texture checks"
            ]
        );
        let spheres = &outline[1];
        assert_eq!((spheres.children.len(), spheres.detail.as_str()), (2, "2 lines"));
        assert_eq!(spheres.children[1].detail, "1,0,0 1 9,9,9");
        assert_eq!(&text[outline[3].selection.clone()], "shiny");
        assert_eq!(&text[outline[0].range.clone()], "C 0,0,-5 0,0,1 70");
    }

    #[test]
    fn huge_groups_are_cut() {
        let text = "tr 0,0,0 1,0,0 0,1,0 9,9,9\n".repeat(MAX_GROUP_MEMBERS + 5);
        let outline = outline(&Analysis::new(text));
        assert_eq!(outline[0].children.len(), MAX_GROUP_MEMBERS);
        assert_eq!(
            outline[0].detail,
            format!("{} lines, the first 2000 listed", MAX_GROUP_MEMBERS + 5)
        );
    }
}
