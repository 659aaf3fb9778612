//! Element functions for the objects: `sp`, `pl`, `cy`, `co`, `tr`, `sq`,
//! `mesh`. Every object ends with `rgb [material] [texture] [texture]`.

use super::desc::{ObjectDesc, SceneDesc, ShapeDesc};
use super::fields;
use super::reader::LineReader;
use super::ElementResult;
use crate::diagnostic::{Diagnostic, DiagnosticKind, Span};
use crate::mesh::is_flat;

/// Reads the common tail and stores the object when the whole line was valid.
fn finish_object<'a>(
    mut r: LineReader<'a, '_>,
    span: Span,
    desc: &mut SceneDesc<'a>,
    shape: Option<ShapeDesc>,
) -> ElementResult<'a> {
    let appearance = r.appearance(desc);
    let valid = r.finish();
    match (valid, shape, appearance) {
        (true, Some(shape), Some((color, names))) => {
            desc.objects.push(ObjectDesc {
                span,
                shape,
                color,
                names,
            });
            Ok(())
        }
        (_, shape, appearance) => {
            if let Some((_, names)) = appearance {
                desc.object_names.truncate(names.start as usize);
            }
            if let Some(shape) = shape {
                desc.partial_shapes.push(shape);
            }
            Err(None)
        }
    }
}

/// `sp center diameter rgb [material] [texture] [texture]` — sphere.
///
/// - center: V3
/// - diameter: Number > 0
pub fn sphere<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let center = r.vector();
    let diameter = r.number();
    let shape = match (center, diameter) {
        (Some(center), Some(diameter)) => Some(ShapeDesc::Sphere { center, diameter }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// `pl point normal rgb [material] [texture] [texture]` — infinite plane.
///
/// - point: V3
/// - normal: V3, each component in [−1, 1], not zero (normalized)
pub fn plane<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let point = r.vector();
    let normal = r.vector();
    let shape = match (point, normal) {
        (Some(point), Some(normal)) => Some(ShapeDesc::Plane { point, normal }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// `cy center axis diameter height rgb [material] [texture] [texture]` —
/// closed cylinder; `center` is the midpoint of its axis segment.
///
/// - center: V3
/// - axis: V3, each component in [−1, 1], not zero (normalized)
/// - diameter: Number > 0
/// - height: Number > 0
pub fn cylinder<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let center = r.vector();
    let axis = r.vector();
    let diameter = r.number();
    let height = r.number();
    let shape = match (center, axis, diameter, height) {
        (Some(center), Some(axis), Some(diameter), Some(height)) => Some(ShapeDesc::Cylinder {
            center,
            axis,
            diameter,
            height,
        }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// `co apex axis radius height rgb [material] [texture] [texture]` — closed
/// cone; the axis points from the apex to the base disc.
///
/// - apex: V3
/// - axis: V3, each component in [−1, 1], not zero (normalized)
/// - radius: Number > 0 (base radius)
/// - height: Number > 0
pub fn cone<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let apex = r.vector();
    let axis = r.vector();
    let radius = r.number();
    let height = r.number();
    let shape = match (apex, axis, radius, height) {
        (Some(apex), Some(axis), Some(radius), Some(height)) => Some(ShapeDesc::Cone {
            apex,
            axis,
            radius,
            height,
        }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// `tr vertex vertex vertex rgb [material] [texture] [texture]` — two-sided triangle.
///
/// - vertices: three V3, not on one line (non-zero area; checked here, on
///   the written values, because the triangle is stored rounded to f32)
///
/// Consecutive lines with the same color and names become one run
/// ([`SceneDesc::push_triangle`]).
pub fn triangle<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let a = r.vector();
    let b = r.vector();
    let c = r.vector();
    let vertices = match (a, b, c) {
        (Some(a), Some(b), Some(c)) => {
            let vertices = [a.value, b.value, c.value];
            if is_flat(vertices.map(glam::DVec3::from_array)) {
                r.error(
                    Diagnostic::error(
                        DiagnosticKind::DegenerateTriangle,
                        Some(a.span.to(c.span)),
                        "triangle has zero area: its three vertices are on one line",
                    )
                    .with_help("move one vertex off the line through the other two"),
                );
                None
            } else {
                Some(vertices)
            }
        }
        _ => None,
    };
    let appearance = r.appearance(desc);
    let valid = r.finish();
    match (valid, vertices, appearance) {
        (true, Some(vertices), Some((color, names))) => {
            desc.push_triangle(span, vertices, color, names);
            Ok(())
        }
        (_, _, appearance) => {
            if let Some((_, names)) = appearance {
                desc.object_names.truncate(names.start as usize);
            }
            Err(None)
        }
    }
}

/// `sq center normal side rgb [material] [texture] [texture]` — square
/// (older subject) whose edges follow the plane's tangent frame.
///
/// - center: V3
/// - normal: V3, each component in [−1, 1], not zero (normalized)
/// - side: Number > 0
pub fn square<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let center = r.vector();
    let normal = r.vector();
    let side = r.number();
    let shape = match (center, normal, side) {
        (Some(center), Some(normal), Some(side)) => Some(ShapeDesc::Square { center, normal, side }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// `mesh model.obj position orientation scale rgb [material] [texture] [texture]`
/// — an OBJ model placed in the scene.
///
/// - model.obj: Path (found like a texture's)
/// - position: V3
/// - orientation: V3, each component in [−1, 1], not zero (normalized): where the model's +Y turns
/// - scale: Number > 0
///
/// Other miniRT projects' `mesh` lines (the path after the vectors, or a
/// vector for a scale) are refused with this syntax in the help.
pub fn mesh<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    if refused_foreign_syntax(&mut r) {
        return Err(None);
    }
    let path = r.path();
    let position = r.vector();
    let orientation = r.vector();
    let scale = r.number();
    let shape = match (path, position, orientation, scale) {
        (Some(path), Some(position), Some(orientation), Some(scale)) => {
            let index = u32::try_from(desc.mesh_paths.len()).ok();
            desc.mesh_paths.push(path);
            index.map(|path| ShapeDesc::Mesh {
                path,
                position,
                orientation,
                scale,
            })
        }
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// Refuses the `mesh` lines of other projects: a vector where the model
/// file goes (`mesh 79.1,0.6,18.0 0,350,0 0.5,0.5,0.5 81,81,81 "x.obj"`), or
/// where the scale goes (`mesh x.obj 30,-35,-42 0.5,-0.5,0 0,0,1 300 1`).
fn refused_foreign_syntax(r: &mut LineReader<'_, '_>) -> bool {
    let is_vector = |text: &str| text.contains(',') && fields::vector(text).is_ok();
    let (field, message) = match (r.peek(0), r.peek(3)) {
        (Some(first), _) if is_vector(first.text) => (
            first,
            format!(
                "mesh model file must come first, found the vector `{}`",
                fields::shown(first.text)
            ),
        ),
        (_, Some(scale)) if is_vector(scale.text) => (
            scale,
            format!(
                "mesh scale must be one number, found the vector `{}`",
                fields::shown(scale.text)
            ),
        ),
        _ => return false,
    };
    let help = format!(
        "this format's line is `{}` (other miniRT projects write `mesh` lines in another order)",
        r.syntax()
    );
    r.refuse(Diagnostic::error(DiagnosticKind::ForeignSyntax, Some(field.span), message).with_help(help));
    true
}
