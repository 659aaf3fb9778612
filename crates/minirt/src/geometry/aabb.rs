//! Axis-aligned bounding boxes: what the BVH is built from and what rays are
//! culled against.

use super::Ray;
use glam::{Vec3, Vec3A};

/// An axis-aligned box from `min` to `max` (inclusive). The empty box has
/// `min = +∞` and `max = −∞`, so that growing it by anything gives that thing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub min: Vec3,
    /// Largest corner.
    pub max: Vec3,
}

impl Aabb {
    /// The empty box (contains nothing; the identity of [`Aabb::union`]).
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::splat(f32::INFINITY),
        max: Vec3::splat(f32::NEG_INFINITY),
    };

    /// The box spanned by two corners given in any order.
    pub fn from_corners(a: Vec3, b: Vec3) -> Aabb {
        Aabb {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// The smallest box containing every point of `points`.
    pub fn from_points(points: &[Vec3]) -> Aabb {
        points.iter().fold(Aabb::EMPTY, |bounds, &point| bounds.grown(point))
    }

    /// The smallest box containing `self` and `point`.
    pub fn grown(self, point: Vec3) -> Aabb {
        Aabb {
            min: self.min.min(point),
            max: self.max.max(point),
        }
    }

    /// The smallest box containing both boxes.
    pub fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// True when the box contains no point.
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    /// The f32 box holding the f64 `bounds`: its corners rounded to f32
    /// and padded outward ([`Aabb::padded`] covers the rounding).
    pub fn enclosing(bounds: crate::extent::Bounds) -> Aabb {
        Aabb::from_corners(bounds.min.as_vec3(), bounds.max.as_vec3()).padded()
    }

    /// The box widened on every side by a few f32 rounding steps of its
    /// largest coordinate, so that points computed in f32 on the shape's
    /// surface still fall inside it.
    pub fn padded(self) -> Aabb {
        let magnitude = self.min.abs().max(self.max.abs()).max_element();
        let pad = Vec3::splat(magnitude * 1e-6 + f32::MIN_POSITIVE);
        Aabb {
            min: self.min - pad,
            max: self.max + pad,
        }
    }

    /// Center point.
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// Edge lengths (negative for the empty box).
    pub fn extent(&self) -> Vec3 {
        self.max - self.min
    }

    /// Half the surface area (the SAH only compares areas, so the factor 2 is dropped); 0 when empty.
    pub fn half_area(&self) -> f32 {
        if self.is_empty() {
            return 0.0;
        }
        let e = self.extent();
        e.x * e.y + e.y * e.z + e.z * e.x
    }

    /// Index (0, 1, 2) of the longest axis.
    pub fn longest_axis(&self) -> usize {
        let e = self.extent();
        if e.x >= e.y && e.x >= e.z {
            0
        } else if e.y >= e.z {
            1
        } else {
            2
        }
    }

    /// True when `point` is inside or on the box.
    pub fn contains(&self, point: Vec3) -> bool {
        point.cmpge(self.min).all() && point.cmple(self.max).all()
    }

    /// Slab test: does `ray` cross the box somewhere in `[t_min, t_max]`?
    /// Convenience form of [`Aabb::hit_distance`] that computes the inverse direction.
    pub fn hit_by(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        self.hit_distance(ray.origin.into(), safe_inverse(ray.direction).into(), t_min, t_max)
            .is_some()
    }

    /// Branch-free slab test with a precomputed [`safe_inverse`] direction
    /// (both as SIMD vectors): the entry distance when the ray crosses the box
    /// within `[t_min, t_max]`. The exit distance is enlarged by a few
    /// rounding steps so that flat boxes (axis-aligned triangles) and grazing
    /// rays are never culled wrongly.
    #[inline]
    pub fn hit_distance(&self, origin: Vec3A, inverse_direction: Vec3A, t_min: f32, t_max: f32) -> Option<f32> {
        let t0 = (Vec3A::from(self.min) - origin) * inverse_direction;
        let t1 = (Vec3A::from(self.max) - origin) * inverse_direction;
        let near = t0.min(t1).max_element().max(t_min);
        let far = (t0.max(t1).min_element() * ROUNDING_GUARD).min(t_max);
        if near <= far {
            Some(near)
        } else {
            None
        }
    }
}

/// Factor on slab exit distances covering the rounding of the slab test
/// (1 + 2·γ₃ in the sense of Ize, "Robust BVH ray traversal", rounded up).
pub(super) const ROUNDING_GUARD: f32 = 1.0 + 5e-7;

/// `1 / direction` per component, with zero (and denormal) components mapped
/// to ±`f32::MAX` instead of ±∞, so that the slab test never computes `0 · ∞`.
#[inline]
pub fn safe_inverse(direction: Vec3) -> Vec3 {
    let inverse = Vec3::ONE / direction;
    let huge = Vec3::splat(f32::MAX).copysign(direction);
    Vec3::select(inverse.is_finite_mask(), inverse, huge)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Aabb {
        Aabb::from_corners(Vec3::ZERO, Vec3::ONE)
    }

    #[test]
    fn ray_through_the_box_hits_it() {
        let ray = Ray {
            origin: Vec3::new(0.5, 0.5, -2.0),
            direction: Vec3::Z,
        };
        assert!(unit_box().hit_by(&ray, 0.0, f32::INFINITY));
        assert_eq!(
            unit_box().hit_distance(ray.origin.into(), safe_inverse(ray.direction).into(), 0.0, 10.0),
            Some(2.0)
        );
    }

    #[test]
    fn ray_beside_or_short_of_the_box_misses() {
        let beside = Ray {
            origin: Vec3::new(1.5, 0.5, -2.0),
            direction: Vec3::Z,
        };
        assert!(!unit_box().hit_by(&beside, 0.0, f32::INFINITY));
        let short = Ray {
            origin: Vec3::new(0.5, 0.5, -2.0),
            direction: Vec3::Z,
        };
        assert!(!unit_box().hit_by(&short, 0.0, 1.5));
        let behind = Ray {
            origin: Vec3::new(0.5, 0.5, 2.0),
            direction: Vec3::Z,
        };
        assert!(!unit_box().hit_by(&behind, 0.0, f32::INFINITY));
    }

    #[test]
    fn axis_parallel_ray_on_a_face_still_hits() {
        // Origin exactly on the x = 0 face with a zero x direction: 0 · ∞ must not poison the test.
        let ray = Ray {
            origin: Vec3::new(0.0, 0.5, -1.0),
            direction: Vec3::Z,
        };
        assert!(unit_box().hit_by(&ray, 0.0, f32::INFINITY));
        let flat = Aabb::from_corners(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 1.0));
        let down = Ray {
            origin: Vec3::new(0.3, 5.0, 0.3),
            direction: Vec3::NEG_Y,
        };
        assert!(flat.hit_by(&down, 0.0, f32::INFINITY));
    }

    #[test]
    fn union_grow_area_and_axis() {
        let b = Aabb::EMPTY
            .grown(Vec3::new(1.0, 2.0, 3.0))
            .union(Aabb::from_corners(Vec3::ZERO, Vec3::new(4.0, 1.0, 1.0)));
        assert_eq!(b.min, Vec3::ZERO);
        assert_eq!(b.max, Vec3::new(4.0, 2.0, 3.0));
        assert_eq!(b.half_area(), 4.0 * 2.0 + 2.0 * 3.0 + 3.0 * 4.0);
        assert_eq!(b.longest_axis(), 0);
        assert!(Aabb::EMPTY.is_empty());
        assert_eq!(Aabb::EMPTY.half_area(), 0.0);
        assert!(b.contains(Vec3::new(4.0, 2.0, 3.0)));
        assert!(!b.contains(Vec3::new(4.1, 2.0, 3.0)));
        assert!(b.padded().contains(Vec3::new(4.0 + 1e-6, 2.0, 3.0)));
    }
}
