//! Ray–shape geometry in f32: the [`Shape`] enum (one file per shape), rays,
//! hits, surface points with (u, v) and tangent frames, bounding boxes, the
//! BVH, and the one rule for offsetting secondary rays.
//!
//! Dispatch over shapes happens here and only here.

use glam::{Vec2, Vec3};

/// A ray `origin + t * direction`; `direction` is unit length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Start point.
    pub origin: Vec3,
    /// Unit direction.
    pub direction: Vec3,
}

/// The nearest hit found by [`Accelerator::nearest`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance along the ray.
    pub t: f32,
    /// Index of the shape hit (the index in the `Vec` given to [`Accelerator::new`]).
    pub shape: u32,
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
    /// Texture coordinates as FORMAT.md section 4 prescribes.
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
    /// Coordinates in [0, 1] that wrap once around the shape or span it
    /// (cylinder and cone sides, triangles).
    Unit,
    /// World-unit distances in a tangent plane (planes, squares, cylinder and
    /// cone caps): image textures tile every `scale` units.
    Planar,
}
