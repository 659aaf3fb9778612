//! Element functions for materials and textures: `M`, `MA`, `mat`, `TF`,
//! `TC`, `TUC`, `B`. Each defines a name objects refer to (forward
//! references are allowed; the resolver looks names up).

use super::desc::{
    AdvancedMaterialDesc, MaterialDesc, MaterialDescKind, PhysicalMaterialDesc, SceneDesc, TextureDesc, TextureDescKind,
};
use super::reader::LineReader;
use super::ElementResult;
use crate::diagnostic::{Span, Spanned};

/// `M name rgb reflection` — a material with default diffuse 0.9, specular
/// 0.1, shininess 5.
///
/// - name: Name, unique among materials
/// - rgb: RGB (beats the object's own color)
/// - reflection: Number in [0, 1]
pub fn material<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let color = r.color();
    let reflection = r.number();
    match (r.finish(), name, color, reflection) {
        (true, Some(name), Some(color), Some(reflection)) => {
            desc.materials.push(MaterialDesc {
                span,
                name,
                color,
                kind: MaterialDescKind::Classic {
                    reflection,
                    advanced: None,
                },
            });
            Ok(())
        }
        _ => Err(name.map(|n| n.value)),
    }
}

/// `MA name rgb reflection diffuse specular shininess` — a material with
/// every Phong parameter.
///
/// - name: Name, unique among materials
/// - rgb: RGB
/// - reflection, diffuse, specular: Number in [0, 1]
/// - shininess: Number in (0, 10000]
pub fn advanced_material<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let color = r.color();
    let reflection = r.number();
    let diffuse = r.number();
    let specular = r.number();
    let shininess = r.number();
    match (r.finish(), name, color, reflection, diffuse, specular, shininess) {
        (true, Some(name), Some(color), Some(reflection), Some(diffuse), Some(specular), Some(shininess)) => {
            desc.materials.push(MaterialDesc {
                span,
                name,
                color,
                kind: MaterialDescKind::Classic {
                    reflection,
                    advanced: Some(AdvancedMaterialDesc {
                        diffuse,
                        specular,
                        shininess,
                    }),
                },
            });
            Ok(())
        }
        _ => Err(name.map(|n| n.value)),
    }
}

/// `mat name rgb metallic roughness ior transmission emission_strength
/// emission_rgb` — a physically based material (path mode; the field order
/// of the path-tracing miniRT projects). In classic mode it is shaded as
/// the nearest classic material.
///
/// - name: Name, unique among materials (`M`, `MA` and `mat` share names)
/// - rgb: RGB, the color of its glass, metal and plastic
/// - metallic, roughness, transmission: Number in [0, 1]
/// - ior: Number in [1, 3]
/// - emission_strength: Number in [0, 10⁶]
/// - emission_rgb: RGB
pub fn physical_material<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let color = r.color();
    let metallic = r.number();
    let roughness = r.number();
    let ior = r.number();
    let transmission = r.number();
    let emission_strength = r.number();
    let emission_color = r.color();
    let fields = match (
        metallic,
        roughness,
        ior,
        transmission,
        emission_strength,
        emission_color,
    ) {
        (
            Some(metallic),
            Some(roughness),
            Some(ior),
            Some(transmission),
            Some(emission_strength),
            Some(emission_color),
        ) => Some(PhysicalMaterialDesc {
            metallic,
            roughness,
            ior,
            transmission,
            emission_strength,
            emission_color,
        }),
        _ => None,
    };
    match (r.finish(), name, color, fields) {
        (true, Some(name), Some(color), Some(fields)) => {
            desc.materials.push(MaterialDesc {
                span,
                name,
                color,
                kind: MaterialDescKind::Physical(fields),
            });
            Ok(())
        }
        _ => Err(name.map(|n| n.value)),
    }
}

/// Stores a texture line, or reports its name as unreadable.
fn push_texture<'a>(
    valid: bool,
    span: Span,
    name: Option<Spanned<&'a str>>,
    kind: Option<TextureDescKind<'a>>,
    desc: &mut SceneDesc<'a>,
) -> ElementResult<'a> {
    match (valid, name, kind) {
        (true, Some(name), Some(kind)) => {
            desc.textures.push(TextureDesc { span, name, kind });
            Ok(())
        }
        _ => Err(name.map(|n| n.value)),
    }
}

/// `TF name path [scale]` — image texture (PNG, JPEG, BMP, …).
///
/// - name: Name, unique among textures and bump maps
/// - path: Path (relative: the scene's folder, then the working directory)
/// - scale: Number > 0, world units one copy spans on a plane (default 10)
pub fn image_texture<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let path = r.path();
    let scale = r.optional_number();
    let kind = path.map(|path| TextureDescKind::Image { path, scale });
    push_texture(r.finish(), span, name, kind, desc)
}

/// `TC name rgb rgb scale` — solid checkerboard.
///
/// - name: Name, unique among textures and bump maps
/// - rgb, rgb: even and odd cells
/// - scale: Number > 0, cube edge in world units
pub fn checker_texture<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let even = r.color();
    let odd = r.color();
    let scale = r.number();
    let kind = match (even, odd, scale) {
        (Some(even), Some(odd), Some(scale)) => Some(TextureDescKind::Checker { even, odd, scale }),
        _ => None,
    };
    push_texture(r.finish(), span, name, kind, desc)
}

/// `TUC name rgb rgb scale` — checkerboard in a sphere's (u, v); the solid
/// checker on other shapes.
///
/// - name: Name, unique among textures and bump maps
/// - rgb, rgb: even and odd cells
/// - scale: Number > 0, cells around the sphere and from pole to pole
pub fn uv_checker_texture<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let even = r.color();
    let odd = r.color();
    let scale = r.number();
    let kind = match (even, odd, scale) {
        (Some(even), Some(odd), Some(scale)) => Some(TextureDescKind::UvChecker { even, odd, scale }),
        _ => None,
    };
    push_texture(r.finish(), span, name, kind, desc)
}

/// `B name path [strength]` — bump map (the image's luminance is the height).
///
/// - name: Name, unique among textures and bump maps
/// - path: Path
/// - strength: Number > 0 (default 1)
pub fn bump_map<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let name = r.name();
    let path = r.path();
    let strength = r.optional_number();
    let kind = path.map(|path| TextureDescKind::Bump { path, strength });
    push_texture(r.finish(), span, name, kind, desc)
}
