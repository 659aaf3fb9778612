//! Square (`sq center normal side`, from the older subject): the part of a
//! plane within `side / 2` of `center` along both directions of its
//! [`tangent_frame`]. Two-sided; the normal is kept as written.
//!
//! Mapping ([`UvMapping::UnitUp`]): `u = ½ + (P − center)·tangent / side`,
//! `v = ½ + (P − center)·bitangent / side`, both in `[0, 1]` across the
//! square, so an image covers it once, row 0 at its `+bitangent` edge.

use super::frame::tangent_frame;
use super::plane::{planar_surface, plane_distance, project_onto_plane};
use super::{Aabb, Hit, Ray, SurfacePoint, UvMapping};
use crate::extent;
use glam::{Vec2, Vec3};

/// A square in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Square {
    /// Center.
    pub center: Vec3,
    /// Unit normal as written.
    pub normal: Vec3,
    /// Half the edge length.
    pub half_side: f32,
    /// Its edges' directions, [`tangent_frame`] of the normal (worked out once).
    pub edges: (Vec3, Vec3),
}

impl Square {
    /// The square around `center` with unit `normal` and edge length `side`.
    pub fn new(center: Vec3, normal: Vec3, side: f32) -> Square {
        Square {
            center,
            normal,
            half_side: side * 0.5,
            edges: tangent_frame(normal),
        }
    }

    /// Hit distance in `(t_min, t_max)`.
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let t = plane_distance(self.center, self.normal, ray).filter(|&t| t > t_min && t < t_max)?;
        let local = ray.at(t) - self.center;
        let (tangent, bitangent) = self.edges;
        let inside = local.dot(tangent).abs() <= self.half_side && local.dot(bitangent).abs() <= self.half_side;
        inside.then_some(t)
    }

    /// Surface information at `hit`.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        let mut surface = planar_surface(ray.at(hit.t), self.center, self.normal);
        let side = 2.0 * self.half_side;
        surface.uv = surface.uv / side + Vec2::splat(0.5);
        surface.mapping = UvMapping::UnitUp;
        surface
    }

    /// The point and normal of [`Square::surface`], without the rest.
    #[inline]
    pub fn point_and_normal(&self, ray: &Ray, hit: &Hit) -> (Vec3, Vec3) {
        (project_onto_plane(ray.at(hit.t), self.center, self.normal), self.normal)
    }

    /// Bounding box.
    pub fn bounds(&self) -> Aabb {
        Aabb::enclosing(extent::square(
            self.center.as_dvec3(),
            self.normal.as_dvec3(),
            2.0 * f64::from(self.half_side),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::{assert_close, assert_near, ray};
    use glam::Vec2;

    fn floor_tile() -> Square {
        Square::new(Vec3::new(1.0, 0.0, 1.0), Vec3::Y, 2.0)
    }

    #[test]
    fn hit_inside_miss_outside_edges_follow_the_tangent_frame() {
        let s = floor_tile();
        let down = [0.0, -1.0, 0.0];
        assert_close(
            s.intersect(&ray([1.5, 3.0, 1.5], down), 0.0, f32::INFINITY).unwrap(),
            3.0,
            1e-6,
        );
        assert!(s.intersect(&ray([2.1, 3.0, 1.0], down), 0.0, f32::INFINITY).is_none());
        assert!(s.intersect(&ray([1.0, 3.0, -0.1], down), 0.0, f32::INFINITY).is_none());
        assert!(s
            .intersect(&ray([1.0, 3.0, 1.0], [0.0, 1.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
        // From below (two-sided), normal still as written.
        let r = ray([1.2, -2.0, 0.5], [0.0, 1.0, 0.0]);
        let t = s.intersect(&r, 0.0, f32::INFINITY).unwrap();
        let surface = s.surface(
            &r,
            &Hit {
                t,
                shape: 0,
                primitive: 0,
                part: 0,
                extra: Vec2::ZERO,
            },
        );
        assert_near(surface.normal, Vec3::Y, 0.0);
        // 0.2 along T = +X and 0.5 along B = −Z from the center, on a side of 2.
        assert_close(surface.uv.x, 0.6, 1e-5);
        assert_close(surface.uv.y, 0.75, 1e-5);
        assert_eq!(surface.mapping, UvMapping::UnitUp);
        assert!(s.bounds().contains(surface.point));
    }

    #[test]
    fn uv_span_zero_to_one_across_the_square() {
        let s = floor_tile();
        let (tangent, bitangent) = tangent_frame(s.normal);
        for (x, y) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0), (0.0, 0.0)] {
            let target = s.center + (tangent * x + bitangent * y) * 0.999;
            let r = ray((target + Vec3::Y).to_array(), [0.0, -1.0, 0.0]);
            let t = s.intersect(&r, 0.0, f32::INFINITY).expect("inside");
            let hit = Hit {
                t,
                shape: 0,
                primitive: 0,
                part: 0,
                extra: Vec2::ZERO,
            };
            let uv = s.surface(&r, &hit).uv;
            assert_close(uv.x, 0.5 + 0.4995 * x, 1e-4);
            assert_close(uv.y, 0.5 + 0.4995 * y, 1e-4);
        }
    }

    #[test]
    fn tilted_square_bounds_contain_its_corners() {
        let normal = Vec3::new(1.0, 1.0, 0.5).normalize();
        let s = Square::new(Vec3::new(-3.0, 2.0, 4.0), normal, 3.0);
        let (t, b) = tangent_frame(normal);
        for (x, y) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)] {
            assert!(s.bounds().contains(s.center + (t * x + b * y) * 1.5));
        }
    }
}
