//! Resolving named things: materials (`M`, `MA`), color textures (`TF`,
//! `TC`, `TUC`) and bump maps (`B`), and an object's name slots
//! `rgb [material] [texture] [texture]`: the first is always the material,
//! then at most one color texture and at most one bump map, in either order.
//! Names may be used above the line that defines them.

use super::checks::{self, Rule};
use super::images::{self, ImageCache};
use super::model::{BumpId, BumpMap, Material, MaterialId, PhysicalMaterial, Texture, TextureId, TextureKind};
use crate::diagnostic::{suggest, Diagnostic, DiagnosticKind, Diagnostics, Span, Spanned};
use crate::format::desc::{
    MaterialDesc, MaterialDescKind, PhysicalMaterialDesc, SceneDesc, TextureDesc, TextureDescKind,
};
use crate::format::identifiers::Element;
use std::collections::HashMap;

/// Default `TF` scale: world units one copy of the image spans on a plane.
pub const DEFAULT_IMAGE_SCALE: f64 = 10.0;
/// Default `B` strength.
pub const DEFAULT_BUMP_STRENGTH: f64 = 1.0;
/// The most defined names listed in a help message.
const LISTED_NAMES: usize = 12;

/// The two namespaces of names an object's slots look up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Namespace {
    /// `M` and `MA` names: an object's first slot.
    Material,
    /// `TF`, `TC`, `TUC` and `B` names: the slots after it.
    Texture,
}

impl Namespace {
    /// The namespace of the names `element` defines, if it defines one.
    fn of(element: Element) -> Option<Namespace> {
        match element {
            Element::Material | Element::AdvancedMaterial | Element::PhysicalMaterial => Some(Namespace::Material),
            Element::ImageTexture | Element::CheckerTexture | Element::UvCheckerTexture | Element::BumpMap => {
                Some(Namespace::Texture)
            }
            _ => None,
        }
    }

    /// Its word in messages.
    fn word(self) -> &'static str {
        match self {
            Namespace::Material => "material",
            Namespace::Texture => "texture",
        }
    }
}

/// What a texture-namespace name refers to.
#[derive(Debug, Clone, Copy)]
enum TextureRef {
    Color(Option<TextureId>),
    Bump(Option<BumpId>),
}

/// Every name the scene defines, with what it resolved to (`None` when its line had errors).
pub struct Names<'a> {
    materials: HashMap<&'a str, Option<MaterialId>>,
    material_order: Vec<&'a str>,
    textures: HashMap<&'a str, TextureRef>,
    texture_order: Vec<&'a str>,
    /// Where each material name is defined (its first definition).
    material_spans: HashMap<&'a str, Span>,
    /// Where each texture or bump-map name is defined (its first definition).
    texture_spans: HashMap<&'a str, Span>,
    /// Names of lines that could not be read, with their namespace and
    /// line: using them reports nothing more, and a misspelt name close to
    /// one is told that its definition has errors.
    unreadable: Vec<(Namespace, &'a str, u32)>,
    /// The resolved materials.
    pub resolved_materials: Vec<Material>,
    /// The resolved color textures.
    pub resolved_textures: Vec<Texture>,
    /// The resolved bump maps.
    pub resolved_bumps: Vec<BumpMap>,
}

/// A `DuplicateName` error.
fn duplicate_name(what: &str, name: Spanned<&str>, first_line: u32) -> Diagnostic {
    Diagnostic::error(
        DiagnosticKind::DuplicateName,
        Some(name.span),
        format!("{what} name `{}` is already defined", name.value),
    )
    .with_help(format!(
        "the first definition is on line {first_line}; give this one another name"
    ))
}

impl<'a> Names<'a> {
    /// Resolves every material and texture line of `desc`, loading images through `images`.
    pub fn resolve(desc: &SceneDesc<'a>, images: &mut ImageCache<'_>, diagnostics: &mut Diagnostics) -> Self {
        let mut names = Names {
            materials: HashMap::new(),
            material_order: Vec::new(),
            textures: HashMap::new(),
            texture_order: Vec::new(),
            material_spans: HashMap::new(),
            texture_spans: HashMap::new(),
            unreadable: desc
                .unreadable
                .iter()
                .filter_map(|u| Some((Namespace::of(u.element)?, u.name?, u.line)))
                .collect(),
            resolved_materials: Vec::new(),
            resolved_textures: Vec::new(),
            resolved_bumps: Vec::new(),
        };
        for material in &desc.materials {
            if let Some(first) = names.material_spans.get(material.name.value) {
                diagnostics.push(duplicate_name("material", material.name, first.line));
                continue;
            }
            names.material_spans.insert(material.name.value, material.name.span);
            let id = resolve_material(material, diagnostics).and_then(|m| {
                let id = MaterialId(u32::try_from(names.resolved_materials.len()).ok()?);
                names.resolved_materials.push(m);
                Some(id)
            });
            names.materials.insert(material.name.value, id);
            names.material_order.push(material.name.value);
        }
        for texture in &desc.textures {
            if let Some(first) = names.texture_spans.get(texture.name.value) {
                diagnostics.push(duplicate_name(
                    texture_kind_word(&texture.kind),
                    texture.name,
                    first.line,
                ));
                continue;
            }
            names.texture_spans.insert(texture.name.value, texture.name.span);
            let reference = names.resolve_texture(texture, images, diagnostics);
            names.textures.insert(texture.name.value, reference);
            names.texture_order.push(texture.name.value);
        }
        names
    }

    /// Resolves one texture line into the texture or bump lists.
    fn resolve_texture(
        &mut self,
        texture: &TextureDesc<'a>,
        images: &mut ImageCache<'_>,
        diagnostics: &mut Diagnostics,
    ) -> TextureRef {
        let element = texture.kind.element();
        let name = texture.name.value.to_string();
        let mut image_at = |path: Spanned<&str>, diagnostics: &mut Diagnostics| match images.get(path.value) {
            Ok(id) => Some(id),
            Err(why) => {
                diagnostics.push(Diagnostic::error(
                    DiagnosticKind::Asset,
                    Some(path.span),
                    format!(
                        "{element} `{}`: image `{}` cannot be used: {why}",
                        texture.name.value, path.value
                    ),
                ));
                None
            }
        };
        match texture.kind {
            TextureDescKind::Image { path, scale } => {
                let image = image_at(path, diagnostics);
                let scale = match scale {
                    Some(scale) => checks::number(diagnostics, element, "scale", scale, Rule::Positive),
                    None => Some(DEFAULT_IMAGE_SCALE),
                };
                let kind = match (image, scale) {
                    (Some(image), Some(scale)) => Some(TextureKind::Image { image, scale }),
                    _ => None,
                };
                TextureRef::Color(kind.and_then(|kind| self.push_texture(name, kind)))
            }
            TextureDescKind::Checker { even, odd, scale } => {
                let kind = checks::number(diagnostics, element, "scale", scale, Rule::Positive).map(|scale| {
                    TextureKind::Checker {
                        even: even.value,
                        odd: odd.value,
                        scale,
                    }
                });
                TextureRef::Color(kind.and_then(|kind| self.push_texture(name, kind)))
            }
            TextureDescKind::UvChecker { even, odd, scale } => {
                let kind = checks::number(diagnostics, element, "scale", scale, Rule::Positive).map(|scale| {
                    TextureKind::UvChecker {
                        even: even.value,
                        odd: odd.value,
                        scale,
                    }
                });
                TextureRef::Color(kind.and_then(|kind| self.push_texture(name, kind)))
            }
            TextureDescKind::Bump { path, strength } => {
                let image = image_at(path, diagnostics);
                let strength = match strength {
                    Some(strength) => checks::number(diagnostics, element, "strength", strength, Rule::Positive),
                    None => Some(DEFAULT_BUMP_STRENGTH),
                };
                let (Some(image), Some(strength)) = (image, strength) else {
                    return TextureRef::Bump(None);
                };
                if images.images.get(image.0 as usize).is_some_and(images::is_flat) {
                    diagnostics.push(
                        Diagnostic::warning(
                            DiagnosticKind::IneffectiveTexture,
                            Some(path.span),
                            format!("bump map `{name}` has no effect: its image `{}` is flat", path.value),
                        )
                        .with_help("a bump map needs an image whose brightness varies"),
                    );
                }
                let Ok(index) = u32::try_from(self.resolved_bumps.len()) else {
                    return TextureRef::Bump(None);
                };
                self.resolved_bumps.push(BumpMap { name, image, strength });
                TextureRef::Bump(Some(BumpId(index)))
            }
        }
    }

    fn push_texture(&mut self, name: String, kind: TextureKind) -> Option<TextureId> {
        let id = TextureId(u32::try_from(self.resolved_textures.len()).ok()?);
        self.resolved_textures.push(Texture { name, kind });
        Some(id)
    }

    /// Resolves an object's names. `Err(())` after reporting a problem.
    pub fn slots(&self, element: &str, names: &[Spanned<&'a str>], diagnostics: &mut Diagnostics) -> Result<Slots, ()> {
        let mut slots = Slots::default();
        let mut ok = true;
        let Some((material, textures)) = names.split_first() else {
            return Ok(slots);
        };
        match self.materials.get(material.value) {
            Some(Some(id)) => slots.material = Some(*id),
            Some(None) => ok = false,
            None => {
                ok = false;
                if let Some(kind) = self.textures.get(material.value) {
                    diagnostics.push(
                        Diagnostic::error(
                            DiagnosticKind::WrongNameKind,
                            Some(material.span),
                            format!("`{}` is a {}, not a material", material.value, kind.word()),
                        )
                        .with_help(format!(
                            "the first name after the color is the material; {}",
                            self.material_list("put one before it")
                        ))
                        .with_note(
                            self.texture_spans.get(material.value).copied(),
                            format!("`{}` is defined here", material.value),
                        ),
                    );
                } else if !self.is_unreadable(material.value) {
                    diagnostics.push(self.undefined(element, Namespace::Material, *material));
                }
            }
        }
        let mut color_at: Option<Span> = None;
        let mut bump_at: Option<Span> = None;
        for texture in textures {
            match self.textures.get(texture.value) {
                Some(reference) => {
                    let (taken, word) = match reference {
                        TextureRef::Color(_) => (&mut color_at, "color texture"),
                        TextureRef::Bump(_) => (&mut bump_at, "bump map"),
                    };
                    if let Some(previous) = taken {
                        ok = false;
                        diagnostics.push(
                            Diagnostic::error(
                                DiagnosticKind::DuplicateTexture,
                                Some(texture.span),
                                format!("{element} is given a second {word} `{}`", texture.value),
                            )
                            .with_help(format!(
                                "an object takes at most one color texture (TF, TC, TUC) and one bump map (B); \
                                 the first is at column {}",
                                previous.column
                            )),
                        );
                        continue;
                    }
                    *taken = Some(texture.span);
                    match *reference {
                        TextureRef::Color(Some(id)) => slots.texture = Some((id, texture.span)),
                        TextureRef::Bump(Some(id)) => slots.bump = Some(id),
                        _ => ok = false,
                    }
                }
                None => {
                    ok = false;
                    if self.materials.contains_key(texture.value) {
                        diagnostics.push(
                            Diagnostic::error(
                                DiagnosticKind::WrongNameKind,
                                Some(texture.span),
                                format!("`{}` is a material, not a texture", texture.value),
                            )
                            .with_help("an object takes one material, right after its color, then its textures")
                            .with_note(
                                self.material_spans.get(texture.value).copied(),
                                format!("`{}` is defined here", texture.value),
                            ),
                        );
                    } else if !self.is_unreadable(texture.value) {
                        diagnostics.push(self.undefined(element, Namespace::Texture, *texture));
                    }
                }
            }
        }
        if ok {
            Ok(slots)
        } else {
            Err(())
        }
    }

    /// The reflection of material `id`.
    pub fn reflection(&self, id: MaterialId) -> f64 {
        self.resolved_materials
            .get(id.0 as usize)
            .map_or(Material::DEFAULT_REFLECTION, |m| m.reflection)
    }

    /// The name of material `id`.
    pub fn material_name(&self, id: MaterialId) -> &str {
        self.resolved_materials.get(id.0 as usize).map_or("", |m| &m.name)
    }

    /// "defined materials: `a`, `b`" (or what to do when there are none).
    fn material_list(&self, otherwise: &str) -> String {
        if self.material_order.is_empty() {
            format!("no material is defined: add a line such as `M shiny 255,255,255 0.5` and {otherwise}")
        } else {
            format!("defined materials: {}", listed(&self.material_order))
        }
    }

    /// True when `name` is defined by a line that could not be read.
    fn is_unreadable(&self, name: &str) -> bool {
        self.unreadable.iter().any(|&(_, broken, _)| broken == name)
    }

    /// The line of a definition of `name` in `namespace` that has errors:
    /// an unreadable line, or a readable one whose values were refused.
    fn broken_line(&self, namespace: Namespace, name: &str) -> Option<u32> {
        let refused = match namespace {
            Namespace::Material => matches!(self.materials.get(name), Some(None)),
            Namespace::Texture => matches!(
                self.textures.get(name),
                Some(TextureRef::Color(None) | TextureRef::Bump(None))
            ),
        };
        let spans = match namespace {
            Namespace::Material => &self.material_spans,
            Namespace::Texture => &self.texture_spans,
        };
        match spans.get(name) {
            Some(span) if refused => Some(span.line),
            Some(_) => None,
            None => self
                .unreadable
                .iter()
                .find(|&&(kind, broken, _)| kind == namespace && broken == name)
                .map(|&(_, _, line)| line),
        }
    }

    /// An `UndefinedName` error with the defined names of that kind (and the
    /// closest one, saying so when its own line has errors).
    fn undefined(&self, element: &str, namespace: Namespace, name: Spanned<&str>) -> Diagnostic {
        let what = namespace.word();
        let defined = match namespace {
            Namespace::Material => &self.material_order,
            Namespace::Texture => &self.texture_order,
        };
        let broken = self.unreadable.iter().filter(|&&(kind, _, _)| kind == namespace);
        let candidates = defined.iter().copied().chain(broken.map(|&(_, broken, _)| broken));
        let diagnostic = Diagnostic::error(
            DiagnosticKind::UndefinedName,
            Some(name.span),
            format!("{element} {what} `{}` is not defined", name.value),
        );
        let closest = suggest::closest(name.value, candidates, 2);
        let help = match (closest, defined.is_empty()) {
            (Some(known), _) => match self.broken_line(namespace, known) {
                Some(line) => format!("did you mean `{known}`, defined on line {line}, which has errors?"),
                None => format!("did you mean `{known}`? defined {what}s: {}", listed(defined)),
            },
            (None, false) => format!("defined {what}s: {}", listed(defined)),
            (None, true) if self.unreadable.iter().any(|&(kind, _, _)| kind == namespace) => {
                let lines: Vec<String> = self
                    .unreadable
                    .iter()
                    .filter(|&&(kind, _, _)| kind == namespace)
                    .map(|&(_, broken, line)| format!("`{broken}` on line {line}"))
                    .take(LISTED_NAMES)
                    .collect();
                format!("every {what} line has errors: {}", lines.join(", "))
            }
            (None, true) => match namespace {
                Namespace::Material => format!(
                    "no material is defined; add a line such as `M {} 255,255,255 0`",
                    name.value
                ),
                Namespace::Texture => format!(
                    "no texture is defined; add a line such as `TC {} 255,255,255 0,0,0 1`",
                    name.value
                ),
            },
        };
        diagnostic.with_help(help)
    }
}

impl TextureRef {
    fn word(&self) -> &'static str {
        match self {
            TextureRef::Color(_) => "texture",
            TextureRef::Bump(_) => "bump map",
        }
    }
}

/// `a`, `b`, `c` (and N more).
fn listed(names: &[&str]) -> String {
    let mut text: Vec<String> = names.iter().take(LISTED_NAMES).map(|n| format!("`{n}`")).collect();
    if names.len() > LISTED_NAMES {
        text.push(format!("and {} more", names.len() - LISTED_NAMES));
    }
    text.join(", ")
}

/// "texture" or "bump map", for duplicate-name messages.
fn texture_kind_word(kind: &TextureDescKind<'_>) -> &'static str {
    if kind.is_bump() {
        "bump map"
    } else {
        "texture"
    }
}

/// What an object's names resolved to.
#[derive(Debug, Clone, Copy, Default)]
pub struct Slots {
    /// Its material.
    pub material: Option<MaterialId>,
    /// Its color texture and where the object names it.
    pub texture: Option<(TextureId, Span)>,
    /// Its bump map.
    pub bump: Option<BumpId>,
}

/// One material line: ranges and defaults.
fn resolve_material(material: &MaterialDesc<'_>, diagnostics: &mut Diagnostics) -> Option<Material> {
    let (reflection, advanced) = match material.kind {
        MaterialDescKind::Classic { reflection, advanced } => (reflection, advanced),
        MaterialDescKind::Physical(physical) => return resolve_physical_material(material, &physical, diagnostics),
    };
    let d = diagnostics;
    let reflection = checks::number(d, "material", "reflection", reflection, Rule::Unit);
    let (diffuse, specular, shininess) = match advanced {
        Some(advanced) => (
            checks::number(d, "material", "diffuse", advanced.diffuse, Rule::Unit),
            checks::number(d, "material", "specular", advanced.specular, Rule::Unit),
            checks::number(d, "material", "shininess", advanced.shininess, Rule::UpTo(10000.0)),
        ),
        None => (
            Some(Material::DEFAULT_DIFFUSE),
            Some(Material::DEFAULT_SPECULAR),
            Some(Material::DEFAULT_SHININESS),
        ),
    };
    Some(Material {
        name: material.name.value.to_string(),
        color: material.color.value,
        reflection: reflection?,
        diffuse: diffuse?,
        specular: specular?,
        shininess: shininess?,
        physical: None,
    })
}

/// The largest emission strength of a `mat`.
pub const MAX_EMISSION_STRENGTH: f64 = 1e6;

/// The highest index of refraction of a `mat`.
pub const MAX_IOR: f64 = 3.0;

/// One `mat` line: ranges, and its classic look.
fn resolve_physical_material(
    material: &MaterialDesc<'_>,
    fields: &PhysicalMaterialDesc,
    diagnostics: &mut Diagnostics,
) -> Option<Material> {
    let d = diagnostics;
    let metallic = checks::number(d, "material", "metallic", fields.metallic, Rule::Unit);
    let roughness = checks::number(d, "material", "roughness", fields.roughness, Rule::Unit);
    let ior = checks::number(d, "material", "ior", fields.ior, Rule::Within(1.0, MAX_IOR));
    let transmission = checks::number(d, "material", "transmission", fields.transmission, Rule::Unit);
    let emission_strength = checks::number(
        d,
        "material",
        "emission strength",
        fields.emission_strength,
        Rule::Within(0.0, MAX_EMISSION_STRENGTH),
    );
    let physical = PhysicalMaterial {
        metallic: metallic?,
        roughness: roughness?,
        ior: ior?,
        transmission: transmission?,
        emission_strength: emission_strength?,
        emission_color: fields.emission_color.value,
    };
    let look = physical.classic_look();
    Some(Material {
        name: material.name.value.to_string(),
        color: material.color.value,
        reflection: look.reflection,
        diffuse: look.diffuse,
        specular: look.specular,
        shininess: look.shininess,
        physical: Some(physical),
    })
}
