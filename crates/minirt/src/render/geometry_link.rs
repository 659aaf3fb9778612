//! TEMPORARY stand-in for the geometry API (branch `geom`) so the render
//! stage compiles and can be tested before that branch is merged: spheres
//! and planes only, linear search. Once `geom` is merged this file becomes
//! `pub use crate::geometry::{offset_origin, Accelerator, Shape};`.

use crate::geometry::{Hit, Ray, SurfacePoint, UvMapping};
use glam::{Vec2, Vec3};

/// Stand-in shape: spheres and planes; anything else is never hit.
#[derive(Debug, Clone, Copy)]
pub enum Shape {
    /// Center and radius.
    Sphere(Vec3, f32),
    /// Point and unit normal.
    Plane(Vec3, Vec3),
    /// A shape the stand-in does not know.
    Unsupported,
}

impl Shape {
    /// f32 shape from the resolved scene shape.
    pub fn from_scene(shape: &crate::scene::Shape) -> Shape {
        match *shape {
            crate::scene::Shape::Sphere { center, radius } => Shape::Sphere(center.as_vec3(), radius as f32),
            crate::scene::Shape::Plane { point, normal } => Shape::Plane(point.as_vec3(), normal.as_vec3()),
            _ => Shape::Unsupported,
        }
    }

    /// Nearest hit with t in (t_min, t_max).
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, u8, Vec2)> {
        let t = match *self {
            Shape::Sphere(center, radius) => {
                let offset = ray.origin - center;
                let half_b = offset.dot(ray.direction);
                let c = offset.length_squared() - radius * radius;
                let discriminant = half_b * half_b - c;
                if discriminant < 0.0 {
                    return None;
                }
                let root = discriminant.sqrt();
                [-half_b - root, -half_b + root]
                    .into_iter()
                    .find(|&t| t > t_min && t < t_max)?
            }
            Shape::Plane(point, normal) => {
                let denominator = normal.dot(ray.direction);
                if denominator.abs() < 1e-12 {
                    return None;
                }
                (point - ray.origin).dot(normal) / denominator
            }
            Shape::Unsupported => return None,
        };
        (t > t_min && t < t_max).then_some((t, 0, Vec2::ZERO))
    }

    /// Surface information at a hit.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        let point = ray.origin + ray.direction * hit.t;
        let normal = match *self {
            Shape::Sphere(center, _) => (point - center).normalize(),
            Shape::Plane(_, normal) => normal,
            Shape::Unsupported => Vec3::Y,
        };
        SurfacePoint {
            point,
            normal,
            uv: Vec2::ZERO,
            tangent: normal.any_orthonormal_vector(),
            bitangent: normal.cross(normal.any_orthonormal_vector()),
            mapping: UvMapping::Unit,
        }
    }
}

/// Stand-in accelerator: a linear list.
#[derive(Debug)]
pub struct Accelerator {
    shapes: Vec<Shape>,
}

impl Accelerator {
    /// Stores the shapes.
    pub fn new(shapes: Vec<Shape>) -> Accelerator {
        Accelerator { shapes }
    }

    /// The shapes in the order given.
    pub fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// Nearest hit before `t_max`.
    pub fn nearest(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for (index, shape) in self.shapes.iter().enumerate() {
            let limit = best.map_or(t_max, |hit| hit.t);
            if let Some((t, part, extra)) = shape.intersect(ray, 0.0, limit) {
                best = Some(Hit {
                    t,
                    shape: index as u32,
                    part,
                    extra,
                });
            }
        }
        best
    }

    /// Whether anything is hit before `t_max`.
    pub fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        self.shapes
            .iter()
            .any(|shape| shape.intersect(ray, 0.0, t_max).is_some())
    }
}

/// Start point for a secondary ray leaving `point` on the side of `normal`.
pub fn offset_origin(point: Vec3, normal: Vec3) -> Vec3 {
    point + normal * (1e-4 * (1.0 + point.abs().max_element()))
}
