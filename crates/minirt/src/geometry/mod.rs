//! Ray–shape geometry in f32: the [`Shape`] enum (one file per shape), rays,
//! hits, surface points with (u, v) and tangent frames, bounding boxes, the
//! BVH, and the one rule for offsetting secondary rays.
//!
//! Dispatch over shapes happens here and only here.
//!
//! Typical use: build [`Shape`]s (the prepare stage converts the scene's
//! with `render::prepared::shape_of`), hand them to
//! [`Accelerator::new`], find hits with [`Accelerator::nearest`] /
//! [`Accelerator::occluded`], then ask the hit shape for its
//! [`Shape::surface`]; start secondary rays at [`offset_origin`].

mod aabb;
mod accelerator;
mod area;
mod bvh;
pub mod cone;
pub mod cylinder;
mod frame;
mod mesh;
mod offset;
mod plane;
mod quadratic;
mod sphere;
mod square;
#[cfg(test)]
mod testing;
mod triangle;
mod triangle_packet;
pub mod warp;

pub use aabb::{safe_inverse, Aabb};
pub use accelerator::{lane_mask, Accelerator, NO_HINT};
pub use area::{AreaSample, AreaSampler};
pub use bvh::{with_layout as with_bvh_layout, Layout as BvhLayout, PACKET_SIZE};
pub use cone::Cone;
pub use cylinder::Cylinder;
pub use frame::{tangent_frame, turn_fraction};
pub use mesh::Mesh;
pub use offset::{offset_distance, offset_origin, shadow_ray_limit, ABSOLUTE_OFFSET, MIN_DISTANCE, RELATIVE_OFFSET};
pub use plane::Plane;
pub use sphere::Sphere;
pub use square::Square;
pub use triangle::{Triangle, TriangleRay};

use glam::{Vec2, Vec3, Vec4};
use std::sync::Arc;

/// A ray `origin + t * direction`; `direction` is unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Start point.
    pub origin: Vec3,
    /// Unit direction.
    pub direction: Vec3,
}

impl Ray {
    /// The point at distance `t` along the ray.
    #[inline]
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + self.direction * t
    }
}

/// The nearest hit found by [`Accelerator::nearest`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance along the ray.
    pub t: f32,
    /// Index of the shape hit (the index in the `Vec` given to [`Accelerator::new`]).
    pub shape: u32,
    /// Which triangle of a mesh was hit (0 for other shapes).
    pub primitive: u32,
    /// Which part of the shape (side, cap, base…), meaning defined per shape.
    pub part: u8,
    /// Shape-specific values found while intersecting (e.g. barycentrics).
    pub extra: Vec2,
}

/// Everything shading needs to know about a hit point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The hit point.
    pub point: Vec3,
    /// Unit geometric normal, pointing outward (for planes, squares and
    /// triangles: the normal as written / `(b − a) × (c − a)`); not flipped
    /// towards the ray.
    pub normal: Vec3,
    /// Texture coordinates as docs/textures.md prescribes.
    pub uv: Vec2,
    /// Unit tangent: the direction of increasing u on the surface.
    pub tangent: Vec3,
    /// Unit bitangent: the direction of increasing v on the surface.
    pub bitangent: Vec3,
    /// What kind of (u, v) these are, which decides how textures use them.
    pub mapping: UvMapping,
}

/// The meaning of a surface point's (u, v).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UvMapping {
    /// A sphere's longitude/latitude in [0, 1] (`TUC` uses its own checker here).
    Sphere,
    /// Coordinates in [0, 1] that wrap once around the shape (cylinder and
    /// cone sides), image row 0 at v = 0.
    Unit,
    /// Coordinates in [0, 1] that span the shape (triangles, mesh faces,
    /// squares), v growing up the image: row 0 at v = 1, so an image reads
    /// upright on a triangle whose third vertex is above the first (and an
    /// OBJ model's `vt` as modelling tools write them).
    UnitUp,
    /// World-unit distances in a tangent plane (planes, squares, cylinder and
    /// cone caps): image textures tile every `scale` units.
    Planar,
}

/// A shape in f32 with its precomputed constants: what the render path
/// intersects. One variant per `.rt` shape, and meshes (the `tr` lines of a
/// scene and its `mesh` models); all dispatch is in this `impl`.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// `sp`.
    Sphere(Sphere),
    /// `pl` (unbounded).
    Plane(Plane),
    /// `cy`.
    Cylinder(Cylinder),
    /// `co`.
    Cone(Cone),
    /// `tr`.
    Triangle(Triangle),
    /// `sq`.
    Square(Square),
    /// Triangles over shared vertices (runs of `tr` lines, `mesh` models),
    /// with a BVH of their own.
    Mesh(Arc<Mesh>),
}

impl Shape {
    /// Nearest hit with `t` in `(t_min, t_max)`: `(t, part, extra)`, where
    /// `part` says which piece was hit (see [`cylinder`] and [`cone`]; 0 for
    /// one-piece shapes) and `extra` holds the barycentrics of `b` and `c` for
    /// triangles (zero otherwise).
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, u8, Vec2)> {
        self.intersect_with(ray, &TriangleRay::new(ray.direction), t_min, t_max)
    }

    /// [`Shape::intersect`] with the ray's triangle frame computed once
    /// beforehand (`frame` must be `TriangleRay::new(ray.direction)` when
    /// `self` has triangles; other shapes ignore it).
    #[inline(always)]
    pub fn intersect_with(&self, ray: &Ray, frame: &TriangleRay, t_min: f32, t_max: f32) -> Option<(f32, u8, Vec2)> {
        self.intersect_primitive(ray, frame, t_min, t_max)
            .map(|(t, part, extra, _)| (t, part, extra))
    }

    /// [`Shape::intersect_with`], also naming the triangle of a mesh that
    /// was hit (0 for other shapes): `(t, part, extra, primitive)`.
    #[inline(always)]
    pub fn intersect_primitive(
        &self,
        ray: &Ray,
        frame: &TriangleRay,
        t_min: f32,
        t_max: f32,
    ) -> Option<(f32, u8, Vec2, u32)> {
        let whole = |(t, part, extra): (f32, u8, Vec2)| (t, part, extra, 0);
        match self {
            Shape::Sphere(sphere) => sphere.intersect(ray, t_min, t_max).map(|t| (t, 0, Vec2::ZERO, 0)),
            Shape::Plane(plane) => plane.intersect(ray, t_min, t_max).map(|t| (t, 0, Vec2::ZERO, 0)),
            Shape::Cylinder(cylinder) => cylinder
                .intersect(ray, t_min, t_max)
                .map(|(t, part)| whole((t, part, Vec2::ZERO))),
            Shape::Cone(cone) => cone
                .intersect(ray, t_min, t_max)
                .map(|(t, part)| whole((t, part, Vec2::ZERO))),
            Shape::Triangle(triangle) => triangle
                .intersect_with(ray, frame, t_min, t_max)
                .map(|(t, barycentrics)| (t, 0, barycentrics, 0)),
            Shape::Square(square) => square.intersect(ray, t_min, t_max).map(|t| (t, 0, Vec2::ZERO, 0)),
            Shape::Mesh(mesh) => mesh
                .intersect(ray, frame, t_min, t_max)
                .map(|(t, triangle, barycentrics)| (t, 0, barycentrics, triangle)),
        }
    }

    /// For the shapes with a four-lane test (spheres, planes): the mask of
    /// `rays` that hit in `(t_min, t_max[i])` and their distances, each
    /// lane exactly [`Shape::intersect_primitive`]'s distance for that ray
    /// (these shapes hit with part 0, no extra and primitive 0); `None` for
    /// the other shapes, which are tested ray by ray.
    #[inline]
    pub fn distances_packet(&self, rays: &[Ray; PACKET_SIZE], t_min: f32, t_max: Vec4) -> Option<(u32, Vec4)> {
        match self {
            Shape::Sphere(sphere) => Some(sphere.intersect_packet(rays, t_min, t_max)),
            Shape::Plane(plane) => Some(plane::plane_distances(plane, rays, t_min, t_max)),
            _ => None,
        }
    }

    /// True when the shape is hit with `t` in `(t_min, t_max)` (shadow
    /// rays: a mesh stops at the first triangle found).
    #[inline(always)]
    pub fn blocks(&self, ray: &Ray, frame: &TriangleRay, t_min: f32, t_max: f32) -> bool {
        match self {
            Shape::Mesh(mesh) => mesh.occludes(ray, frame, t_min, t_max),
            other => other.intersect_with(ray, frame, t_min, t_max).is_some(),
        }
    }

    /// The normal to shade with at `hit`, whose outward geometric normal is
    /// `geometric`: the blend of a mesh face's vertex normals where it has
    /// them, `geometric` everywhere else.
    #[inline]
    pub fn shading_normal(&self, hit: &Hit, geometric: Vec3) -> Vec3 {
        match self {
            Shape::Mesh(mesh) => mesh.shading_normal(hit, geometric),
            _ => geometric,
        }
    }

    /// Where rays towards lights (and path-mode bounces) leave a hit at
    /// `point` on the side of `side`: the point on the smooth surface a
    /// mesh face's vertex normals imply ([`Mesh::smooth_point`]), `point`
    /// itself on every other shape and on flat faces.
    #[inline]
    pub fn smooth_point(&self, hit: &Hit, point: Vec3, side: Vec3) -> Vec3 {
        match self {
            Shape::Mesh(mesh) => mesh.smooth_point(hit, point, side),
            _ => point,
        }
    }

    /// Full surface information for a hit of `ray` on this shape found by
    /// [`Shape::intersect`] or [`Accelerator::nearest`]. The point is
    /// projected back onto the surface; the normal is the outward geometric
    /// normal (never flipped towards the ray).
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        match self {
            Shape::Sphere(sphere) => sphere.surface(ray, hit),
            Shape::Plane(plane) => plane.surface(ray, hit),
            Shape::Cylinder(cylinder) => cylinder.surface(ray, hit),
            Shape::Cone(cone) => cone.surface(ray, hit),
            Shape::Triangle(triangle) => triangle.surface(hit),
            Shape::Square(square) => square.surface(ray, hit),
            Shape::Mesh(mesh) => mesh.surface(hit),
        }
    }

    /// The point and outward normal of [`Shape::surface`] alone, bit for bit
    /// the same, for shading that needs no (u, v) or tangents.
    #[inline]
    pub fn point_and_normal(&self, ray: &Ray, hit: &Hit) -> (Vec3, Vec3) {
        match self {
            Shape::Sphere(sphere) => sphere.point_and_normal(ray, hit),
            Shape::Plane(plane) => plane.point_and_normal(ray, hit),
            Shape::Cylinder(cylinder) => cylinder.point_and_normal(ray, hit),
            Shape::Cone(cone) => cone.point_and_normal(ray, hit),
            Shape::Triangle(triangle) => triangle.point_and_normal(hit),
            Shape::Square(square) => square.point_and_normal(ray, hit),
            Shape::Mesh(mesh) => mesh.point_and_normal(hit),
        }
    }

    /// Bounding box, `None` for unbounded shapes (planes).
    pub fn bounds(&self) -> Option<Aabb> {
        match self {
            Shape::Sphere(sphere) => Some(sphere.bounds()),
            Shape::Plane(_) => None,
            Shape::Cylinder(cylinder) => Some(cylinder.bounds()),
            Shape::Cone(cone) => Some(cone.bounds()),
            Shape::Triangle(triangle) => Some(triangle.bounds()),
            Shape::Square(square) => Some(square.bounds()),
            Shape::Mesh(mesh) => mesh.bounds(),
        }
    }

    /// True for meshes, whose rays need a [`TriangleRay`] like triangles'.
    pub fn has_triangles(&self) -> bool {
        matches!(self, Shape::Triangle(_) | Shape::Mesh(_))
    }

    /// True for spheres (the only shape `TUC` checks in (u, v)).
    pub fn is_sphere(&self) -> bool {
        matches!(self, Shape::Sphere(_))
    }
}

/// The smallest f32 above the positive finite `t` (`t` itself for ∞): the
/// search limit after a hit at `t` that still sees hits at exactly `t`
/// (for the lower-index rule on ties).
#[inline]
pub(crate) fn next_above(t: f32) -> f32 {
    if t.is_finite() && t >= 0.0 {
        f32::from_bits(t.to_bits() + 1)
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dispatch_reports_parts_and_barycentrics() {
        let ray = Ray {
            origin: Vec3::new(0.25, 0.25, 5.0),
            direction: Vec3::NEG_Z,
        };
        let triangle = Shape::Triangle(Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y));
        let (t, part, extra) = triangle.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        assert_eq!((t, part), (5.0, 0));
        assert!((extra - Vec2::new(0.25, 0.25)).length() < 1e-6);
        let cylinder = Shape::Cylinder(Cylinder::new(Vec3::ZERO, Vec3::Z, 1.0, 2.0));
        let (t, part, _) = cylinder.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        assert_eq!((t, part), (4.0, cylinder::TOP_CAP));
        let hit = Hit {
            t,
            shape: 0,
            primitive: 0,
            part,
            extra: Vec2::ZERO,
        };
        assert!((cylinder.surface(&ray, &hit).normal - Vec3::Z).length() < 1e-6);
    }

    #[test]
    fn point_and_normal_equal_the_full_surface_bit_for_bit() {
        let shapes = [
            Shape::Sphere(Sphere::new(Vec3::new(0.1, 0.2, 0.3), 1.3)),
            Shape::Plane(Plane::new(
                Vec3::new(0.0, -1.0, 0.0),
                Vec3::new(0.1, 1.0, 0.2).normalize(),
            )),
            Shape::Cylinder(Cylinder::new(
                Vec3::ZERO,
                Vec3::new(0.3, 1.0, 0.1).normalize(),
                0.8,
                2.0,
            )),
            Shape::Cone(Cone::new(
                Vec3::new(0.0, 1.0, 0.0),
                Vec3::new(0.1, -1.0, 0.2).normalize(),
                1.0,
                2.0,
            )),
            Shape::Triangle(Triangle::new(
                Vec3::new(-1.0, -1.0, 0.2),
                Vec3::new(1.5, -0.5, 0.0),
                Vec3::new(0.0, 1.2, -0.3),
            )),
            Shape::Square(Square::new(Vec3::ZERO, Vec3::new(0.2, 0.3, 1.0).normalize(), 2.0)),
        ];
        let mut parts_seen = std::collections::HashSet::new();
        for shape in &shapes {
            // Rays from a ring of origins towards points around the shape, so every part is hit.
            for step in 0..400 {
                let angle = step as f32 * 0.173;
                let origin = Vec3::new(4.0 * angle.cos(), 3.0 * (angle * 0.37).sin(), 4.0 * angle.sin());
                let target = Vec3::new((angle * 1.3).sin(), (angle * 0.7).cos(), (angle * 2.1).sin()) * 0.7;
                let ray = Ray {
                    origin,
                    direction: (target - origin).normalize(),
                };
                let Some(found) = shape.intersect(&ray, 0.0, f32::INFINITY) else {
                    continue;
                };
                let hit = testing::hit_from(found);
                let surface = shape.surface(&ray, &hit);
                let (point, normal) = shape.point_and_normal(&ray, &hit);
                assert_eq!(
                    (point, normal),
                    (surface.point, surface.normal),
                    "{shape:?} part {}",
                    hit.part
                );
                parts_seen.insert((std::mem::discriminant(shape), hit.part));
            }
        }
        // Every shape, and both caps of the cylinder and the cone's base, were hit.
        assert_eq!(parts_seen.len(), 6 + 2 + 1, "{parts_seen:?}");
    }
}
