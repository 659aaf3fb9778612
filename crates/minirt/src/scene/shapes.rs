//! Resolving object geometry: sizes must be positive, directions are
//! checked and normalized, triangles must have an area.

use super::checks::{self, Rule};
use super::model::Shape;
use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics};
use crate::format::desc::ShapeDesc;
use glam::DVec3;

/// Below this sine of the angle between two edges a triangle counts as flat.
const FLAT_TRIANGLE_SINE: f64 = 1e-12;

/// The shape of an object line, or `None` after reporting its errors.
pub fn shape(desc: &ShapeDesc, diagnostics: &mut Diagnostics) -> Option<Shape> {
    let element = desc.element();
    let d = diagnostics;
    match *desc {
        ShapeDesc::Sphere { center, diameter } => {
            let diameter = checks::number(d, element, "diameter", diameter, Rule::Positive)?;
            Some(Shape::Sphere {
                center: DVec3::from_array(center.value),
                radius: diameter / 2.0,
            })
        }
        ShapeDesc::Plane { point, normal } => Some(Shape::Plane {
            point: DVec3::from_array(point.value),
            normal: checks::direction(d, element, "normal", normal)?,
        }),
        ShapeDesc::Cylinder {
            center,
            axis,
            diameter,
            height,
        } => {
            let axis = checks::direction(d, element, "axis", axis);
            let diameter = checks::number(d, element, "diameter", diameter, Rule::Positive);
            let height = checks::number(d, element, "height", height, Rule::Positive);
            Some(Shape::Cylinder {
                center: DVec3::from_array(center.value),
                axis: axis?,
                radius: diameter? / 2.0,
                height: height?,
            })
        }
        ShapeDesc::Cone {
            apex,
            axis,
            radius,
            height,
        } => {
            let axis = checks::direction(d, element, "axis", axis);
            let radius = checks::number(d, element, "radius", radius, Rule::Positive);
            let height = checks::number(d, element, "height", height, Rule::Positive);
            Some(Shape::Cone {
                apex: DVec3::from_array(apex.value),
                axis: axis?,
                radius: radius?,
                height: height?,
            })
        }
        ShapeDesc::Triangle { vertices, vertex_spans } => {
            let vertices = vertices.map(DVec3::from_array);
            if is_flat(vertices) {
                let first = vertex_spans[0];
                let last = vertex_spans[2];
                let covering = first.to(last);
                d.push(
                    Diagnostic::error(
                        DiagnosticKind::DegenerateTriangle,
                        Some(covering),
                        "triangle has zero area: its three vertices are on one line",
                    )
                    .with_help("move one vertex off the line through the other two"),
                );
                return None;
            }
            Some(Shape::Triangle { vertices })
        }
        ShapeDesc::Square { center, normal, side } => {
            let normal = checks::direction(d, element, "normal", normal);
            let side = checks::number(d, element, "side", side, Rule::Positive);
            Some(Shape::Square {
                center: DVec3::from_array(center.value),
                normal: normal?,
                side: side?,
            })
        }
    }
}

/// True when the triangle has (numerically) no area.
fn is_flat([a, b, c]: [DVec3; 3]) -> bool {
    let first = b - a;
    let second = c - a;
    let scale = first.length() * second.length();
    let area = first.cross(second).length();
    !(scale > 0.0 && area.is_finite() && area > FLAT_TRIANGLE_SINE * scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_triangles() {
        let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
        assert!(!is_flat([v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)]));
        assert!(is_flat([v(0., 0., 0.), v(1., 1., 1.), v(2., 2., 2.)]));
        assert!(is_flat([v(1., 2., 3.), v(1., 2., 3.), v(0., 1., 0.)]));
        assert!(!is_flat([v(0., 0., 0.), v(1e-3, 0., 0.), v(0., 1e-3, 0.)]));
    }
}
