//! Triangle (`tr a b c`), two-sided, intersected with Möller–Trumbore.
//!
//! Mapping ([`UvMapping::Unit`]): `u` is the barycentric weight of vertex 2
//! (`b`), `v` that of vertex 3 (`c`), so `P = a + u·(b − a) + v·(c − a)`.
//! The outward normal is `normalize((b − a) × (c − a))`; the tangent is the
//! direction of `b − a` (dP/du) and the bitangent that of `c − a` (dP/dv),
//! which are in the plane but not orthogonal in general.

use super::{Aabb, Hit, Ray, SurfacePoint, UvMapping};
use glam::{Vec2, Vec3};

/// A triangle in f32: a vertex and the two edges leaving it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    /// Vertex `a`.
    pub origin: Vec3,
    /// `b − a`.
    pub edge_b: Vec3,
    /// `c − a`.
    pub edge_c: Vec3,
}

impl Triangle {
    /// The triangle `a b c` (edges computed in f32; [`super::Shape::from_scene`]
    /// computes them in f64 instead).
    pub fn new(a: Vec3, b: Vec3, c: Vec3) -> Triangle {
        Triangle {
            origin: a,
            edge_b: b - a,
            edge_c: c - a,
        }
    }

    /// Hit distance in `(t_min, t_max)` and the barycentric weights of `b`
    /// and `c` at the hit.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, Vec2)> {
        let p = ray.direction.cross(self.edge_c);
        let determinant = self.edge_b.dot(p);
        if determinant == 0.0 {
            return None;
        }
        let inverse = 1.0 / determinant;
        let to_origin = ray.origin - self.origin;
        let u = to_origin.dot(p) * inverse;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let q = to_origin.cross(self.edge_b);
        let v = ray.direction.dot(q) * inverse;
        if v < 0.0 || u + v > 1.0 {
            return None;
        }
        let t = self.edge_c.dot(q) * inverse;
        (t > t_min && t < t_max).then_some((t, Vec2::new(u, v)))
    }

    /// Surface information at `hit` (whose `extra` holds the barycentrics).
    pub fn surface(&self, hit: &Hit) -> SurfacePoint {
        let (u, v) = (hit.extra.x, hit.extra.y);
        SurfacePoint {
            point: self.origin + self.edge_b * u + self.edge_c * v,
            normal: self.normal(),
            uv: hit.extra,
            tangent: self.edge_b.normalize(),
            bitangent: self.edge_c.normalize(),
            mapping: UvMapping::Unit,
        }
    }

    /// Unit normal `(b − a) × (c − a)`.
    pub fn normal(&self) -> Vec3 {
        self.edge_b.cross(self.edge_c).normalize()
    }

    /// Bounding box.
    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(&[self.origin, self.origin + self.edge_b, self.origin + self.edge_c]).padded()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::{assert_close, assert_near, ray};

    fn sample() -> Triangle {
        Triangle::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
        )
    }

    fn hit_of(t: (f32, Vec2)) -> Hit {
        Hit {
            t: t.0,
            shape: 0,
            part: 0,
            extra: t.1,
        }
    }

    #[test]
    fn hit_from_both_sides_with_the_same_normal() {
        let tri = sample();
        let front = tri
            .intersect(&ray([0.5, 0.5, 3.0], [0.0, 0.0, -1.0]), 0.0, f32::INFINITY)
            .unwrap();
        assert_close(front.0, 3.0, 1e-6);
        let back = tri
            .intersect(&ray([0.5, 0.5, -3.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .unwrap();
        assert_near(tri.surface(&hit_of(front)).normal, Vec3::Z, 1e-6);
        assert_near(tri.surface(&hit_of(back)).normal, Vec3::Z, 1e-6);
    }

    #[test]
    fn misses_outside_edges_behind_parallel_and_beyond_t_max() {
        let tri = sample();
        let down = [0.0, 0.0, -1.0];
        assert!(tri.intersect(&ray([1.5, 1.5, 3.0], down), 0.0, f32::INFINITY).is_none());
        assert!(tri
            .intersect(&ray([-0.1, 0.5, 3.0], down), 0.0, f32::INFINITY)
            .is_none());
        assert!(tri
            .intersect(&ray([0.5, 0.5, -3.0], down), 0.0, f32::INFINITY)
            .is_none());
        assert!(tri
            .intersect(&ray([-1.0, 0.5, 0.0], [1.0, 0.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(tri.intersect(&ray([0.5, 0.5, 3.0], down), 0.0, 2.5).is_none());
    }

    #[test]
    fn grazing_the_hypotenuse() {
        let tri = sample();
        let down = [0.0, 0.0, -1.0];
        assert!(tri
            .intersect(&ray([0.999, 0.999, 1.0], down), 0.0, f32::INFINITY)
            .is_some());
        assert!(tri
            .intersect(&ray([1.001, 1.001, 1.0], down), 0.0, f32::INFINITY)
            .is_none());
    }

    #[test]
    fn barycentrics_give_uv_and_point() {
        let tri = sample();
        let hit = tri
            .intersect(&ray([0.5, 1.0, 3.0], [0.0, 0.0, -1.0]), 0.0, f32::INFINITY)
            .unwrap();
        let s = tri.surface(&hit_of(hit));
        assert_close(s.uv.x, 0.25, 1e-6);
        assert_close(s.uv.y, 0.5, 1e-6);
        assert_near(s.point, Vec3::new(0.5, 1.0, 0.0), 1e-6);
        assert_near(s.tangent, Vec3::X, 1e-6);
        assert_near(s.bitangent, Vec3::Y, 1e-6);
        assert_eq!(s.mapping, UvMapping::Unit);
        assert!(tri.bounds().contains(s.point));
    }

    #[test]
    fn normal_follows_vertex_order() {
        let reversed = Triangle::new(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), Vec3::new(2.0, 0.0, 0.0));
        assert_near(reversed.normal(), Vec3::NEG_Z, 1e-6);
    }

    #[test]
    fn far_triangle_at_large_coordinates() {
        let base = Vec3::new(1.0e4, 1.0e4, -1.0e4);
        let tri = Triangle::new(base, base + Vec3::new(4.0, 0.0, 0.0), base + Vec3::new(0.0, 4.0, 0.0));
        let target = base + Vec3::new(1.0, 1.0, 0.0);
        let r = ray([0.0, 0.0, 0.0], target.to_array());
        let hit = tri.intersect(&r, 0.0, f32::INFINITY).unwrap();
        assert_near(tri.surface(&hit_of(hit)).point, target, 2e-2);
    }
}
