//! Triangle (`tr a b c`), two-sided, intersected with the watertight test
//! of Woop, Benthin and Wald (JCGT 2013): the vertices are moved into a
//! ray-aligned frame and the hit decided by the signs of three edge
//! functions, so a ray through a shared edge or vertex of a mesh hits at
//! least one of the triangles (no cracks).
//!
//! Mapping ([`UvMapping::UnitUp`]): `u` is the barycentric weight of vertex 2
//! (`b`), `v` that of vertex 3 (`c`), so `P = a + u·(b − a) + v·(c − a)`;
//! image row 0 is at `v = 1`, the third vertex.
//! The outward normal is `normalize((b − a) × (c − a))`; the tangent is the
//! direction of `b − a` (dP/du) and the bitangent that of `c − a` (dP/dv),
//! which are in the plane but not orthogonal in general.

use super::{Aabb, Hit, Ray, SurfacePoint, UvMapping};
use glam::{Vec2, Vec3};

/// The per-ray part of the watertight test: which axis the ray's direction
/// is largest along (`z`), the other two in winding order, and the shear
/// that maps the direction onto that axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriangleRay {
    x: usize,
    y: usize,
    z: usize,
    shear_x: f32,
    shear_y: f32,
    shear_z: f32,
}

impl TriangleRay {
    /// A frame for rays that meet no triangle (shapes other than triangles
    /// ignore the frame).
    pub const UNUSED: TriangleRay = TriangleRay {
        x: 0,
        y: 1,
        z: 2,
        shear_x: 0.0,
        shear_y: 0.0,
        shear_z: 1.0,
    };

    /// The frame for a ray with unit `direction`: z along the largest
    /// direction component, x and y swapped when it is negative to keep the winding.
    #[inline]
    pub fn new(direction: Vec3) -> TriangleRay {
        let magnitude = direction.abs();
        let z = if magnitude.x >= magnitude.y && magnitude.x >= magnitude.z {
            0
        } else if magnitude.y >= magnitude.z {
            1
        } else {
            2
        };
        let (mut x, mut y) = ((z + 1) % 3, (z + 2) % 3);
        let components = direction.to_array();
        if components[z] < 0.0 {
            std::mem::swap(&mut x, &mut y);
        }
        let shear_z = 1.0 / components[z];
        TriangleRay {
            x,
            y,
            z,
            shear_x: components[x] * shear_z,
            shear_y: components[y] * shear_z,
            shear_z,
        }
    }
}

impl TriangleRay {
    /// The frame's axes: the two across the ray in winding order, then the one along it.
    #[inline]
    pub(super) fn axes(&self) -> [usize; 3] {
        [self.x, self.y, self.z]
    }

    /// The shear along the frame's three axes.
    #[inline]
    pub(super) fn shear(&self) -> [f32; 3] {
        [self.shear_x, self.shear_y, self.shear_z]
    }
}

/// A triangle in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    /// The vertices `a`, `b`, `c` in file order.
    pub vertices: [Vec3; 3],
}

impl Triangle {
    /// The triangle `a b c`.
    pub fn new(a: Vec3, b: Vec3, c: Vec3) -> Triangle {
        Triangle { vertices: [a, b, c] }
    }

    /// Hit distance in `(t_min, t_max)` and the barycentric weights of `b`
    /// and `c` at the hit.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, Vec2)> {
        self.intersect_with(ray, &TriangleRay::new(ray.direction), t_min, t_max)
    }

    /// [`Triangle::intersect`] with the ray's frame computed beforehand
    /// (`frame` must be `TriangleRay::new(ray.direction)`), so that a ray
    /// meeting many triangles pays for it once. Same answers, bit for bit.
    #[inline]
    pub fn intersect_with(&self, ray: &Ray, frame: &TriangleRay, t_min: f32, t_max: f32) -> Option<(f32, Vec2)> {
        let TriangleRay {
            x,
            y,
            z,
            shear_x,
            shear_y,
            shear_z,
        } = *frame;
        let origin = ray.origin.to_array();
        // The vertices relative to the origin, permuted into the ray frame.
        let relative = |vertex: Vec3| {
            let vertex = vertex.to_array();
            Vec3::new(vertex[x] - origin[x], vertex[y] - origin[y], vertex[z] - origin[z])
        };
        let [a, b, c] = self.vertices.map(relative);
        let sheared = |p: Vec3| (p.x - shear_x * p.z, p.y - shear_y * p.z);
        let (ax, ay) = sheared(a);
        let (bx, by) = sheared(b);
        let (cx, cy) = sheared(c);
        let mut weight_a = cx * by - cy * bx;
        let mut weight_b = ax * cy - ay * cx;
        let mut weight_c = bx * ay - by * ax;
        if weight_a == 0.0 || weight_b == 0.0 || weight_c == 0.0 {
            // Exactly on an edge in f32: decide in f64, where the products are exact.
            let edge = |px: f32, py: f32, qx: f32, qy: f32| (px as f64 * qy as f64 - py as f64 * qx as f64) as f32;
            weight_a = edge(cx, cy, bx, by);
            weight_b = edge(ax, ay, cx, cy);
            weight_c = edge(bx, by, ax, ay);
        }
        let any_negative = weight_a < 0.0 || weight_b < 0.0 || weight_c < 0.0;
        let any_positive = weight_a > 0.0 || weight_b > 0.0 || weight_c > 0.0;
        if any_negative && any_positive {
            return None;
        }
        let determinant = weight_a + weight_b + weight_c;
        if determinant == 0.0 {
            return None;
        }
        let scaled_t = (weight_a * a.z + weight_b * b.z + weight_c * c.z) * shear_z;
        let t = scaled_t / determinant;
        if !(t > t_min && t < t_max) {
            return None;
        }
        Some((t, Vec2::new(weight_b / determinant, weight_c / determinant)))
    }

    /// Surface information at `hit` (whose `extra` holds the barycentrics).
    pub fn surface(&self, hit: &Hit) -> SurfacePoint {
        let [a, b, c] = self.vertices;
        let (point, normal) = self.point_and_normal(hit);
        SurfacePoint {
            point,
            normal,
            uv: hit.extra,
            tangent: (b - a).normalize(),
            bitangent: (c - a).normalize(),
            mapping: UvMapping::UnitUp,
        }
    }

    /// The point and normal of [`Triangle::surface`], without the rest.
    #[inline]
    pub fn point_and_normal(&self, hit: &Hit) -> (Vec3, Vec3) {
        let [a, b, c] = self.vertices;
        let (u, v) = (hit.extra.x, hit.extra.y);
        (a * (1.0 - u - v) + b * u + c * v, self.normal())
    }

    /// Unit normal `(b − a) × (c − a)`.
    pub fn normal(&self) -> Vec3 {
        let [a, b, c] = self.vertices;
        (b - a).cross(c - a).normalize()
    }

    /// Bounding box.
    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(&self.vertices).padded()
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
            primitive: 0,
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
        assert_eq!(s.mapping, UvMapping::UnitUp);
        assert!(tri.bounds().contains(s.point));
    }

    #[test]
    fn normal_follows_vertex_order() {
        let reversed = Triangle::new(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), Vec3::new(2.0, 0.0, 0.0));
        assert_near(reversed.normal(), Vec3::NEG_Z, 1e-6);
    }

    #[test]
    fn rays_through_a_shared_edge_hit_one_of_the_two_triangles() {
        // Two triangles sharing the diagonal of a square; rays exactly through the diagonal.
        let (p, q, r, s) = (
            Vec3::new(0.1, 0.3, 0.0),
            Vec3::new(1.7, 0.2, 0.0),
            Vec3::new(1.9, 1.3, 0.0),
            Vec3::new(0.2, 1.1, 0.0),
        );
        let first = Triangle::new(p, q, r);
        let second = Triangle::new(p, r, s);
        for step in 1..200 {
            let f = step as f32 / 200.0;
            let on_edge = p + (r - p) * f;
            let origin = on_edge + Vec3::new(0.01 * f, -0.02, 3.0);
            let through_edge = Ray {
                origin,
                direction: (on_edge - origin).normalize(),
            };
            let hit_first = first.intersect(&through_edge, 0.0, f32::INFINITY).is_some();
            let hit_second = second.intersect(&through_edge, 0.0, f32::INFINITY).is_some();
            assert!(hit_first || hit_second, "ray {step} slipped through the shared edge");
        }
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
