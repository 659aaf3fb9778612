//! Element functions for the objects: `sp`, `pl`, `cy`, `co`, `tr`, `sq`.
//! Every object ends with `rgb [material] [texture] [texture]`.

use super::desc::{ObjectDesc, SceneDesc, ShapeDesc};
use super::reader::LineReader;
use super::ElementResult;
use crate::diagnostic::Span;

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
    let center = r.vector("center");
    let diameter = r.number("diameter");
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
    let point = r.vector("point");
    let normal = r.vector("normal");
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
    let center = r.vector("center");
    let axis = r.vector("axis");
    let diameter = r.number("diameter");
    let height = r.number("height");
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
    let apex = r.vector("apex");
    let axis = r.vector("axis");
    let radius = r.number("radius");
    let height = r.number("height");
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
/// - vertices: three V3, not on one line (non-zero area)
pub fn triangle<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let a = r.vector("first vertex");
    let b = r.vector("second vertex");
    let c = r.vector("third vertex");
    let shape = match (a, b, c) {
        (Some(a), Some(b), Some(c)) => Some(ShapeDesc::Triangle {
            vertices: [a.value, b.value, c.value],
            vertex_spans: [a.span, b.span, c.span],
        }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}

/// `sq center normal side rgb [material] [texture] [texture]` — square
/// (older subject) whose edges follow the plane's tangent frame.
///
/// - center: V3
/// - normal: V3, each component in [−1, 1], not zero (normalized)
/// - side: Number > 0
pub fn square<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let center = r.vector("center");
    let normal = r.vector("normal");
    let side = r.number("side");
    let shape = match (center, normal, side) {
        (Some(center), Some(normal), Some(side)) => Some(ShapeDesc::Square { center, normal, side }),
        _ => None,
    };
    finish_object(r, span, desc, shape)
}
