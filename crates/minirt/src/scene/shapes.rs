//! Resolving object geometry: sizes must be positive, directions are
//! checked and normalized. (A `tr` line's zero-area check happens as it is
//! read, on the written values; a model's faces are checked as it is read.)

use super::checks::{self, Rule};
use super::model::Shape;
use crate::diagnostic::Diagnostics;
use crate::format::desc::ShapeDesc;
use crate::mesh::Placement;
use glam::DVec3;

/// The checked geometry of an object line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    /// A shape complete in itself.
    Shape(Shape),
    /// A run of `tr` lines: triangles `first .. first + count` of the desc.
    Triangles {
        /// First triangle of the run.
        first: u32,
        /// How many.
        count: u32,
    },
    /// A `mesh` line: its model path (index into the desc's paths) and placement.
    Model {
        /// Index of the path in the desc's `mesh_paths`.
        path: u32,
        /// Where the model goes.
        placement: Placement,
    },
}

/// The geometry of an object line, or `None` after reporting its errors.
pub fn geometry(desc: &ShapeDesc, diagnostics: &mut Diagnostics) -> Option<Geometry> {
    let element = desc.element();
    let d = diagnostics;
    let shape = match *desc {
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
        ShapeDesc::Triangles { first, count } => return Some(Geometry::Triangles { first, count }),
        ShapeDesc::Mesh {
            path,
            position,
            orientation,
            scale,
        } => {
            let orientation = checks::direction(d, element, "orientation", orientation);
            let scale = checks::number(d, element, "scale", scale, Rule::Positive);
            return Some(Geometry::Model {
                path,
                placement: Placement {
                    position: DVec3::from_array(position.value),
                    orientation: orientation?,
                    scale: scale?,
                },
            });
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
    };
    shape.map(Geometry::Shape)
}
