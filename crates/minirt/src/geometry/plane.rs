//! Infinite plane (`pl point normal`), one-sided only in its normal: the
//! normal is kept exactly as written (never flipped), and both sides are hit.
//!
//! Mapping ([`UvMapping::Planar`]): with `(tangent, bitangent)` from
//! [`tangent_frame`] of the written normal, `u = (P − point)·tangent` and
//! `v = (P − point)·bitangent`, in world units, origin at the written point
//! (a floor, normal +Y, has u along +X and v along −Z).

use super::frame::tangent_frame;
use super::{Hit, Ray, SurfacePoint, UvMapping, PACKET_SIZE};
use glam::{Vec2, Vec3, Vec4};

/// An infinite plane in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// A point on the plane (the uv origin).
    pub point: Vec3,
    /// Unit normal as written in the scene.
    pub normal: Vec3,
}

impl Plane {
    /// The plane through `point` with unit `normal`.
    pub fn new(point: Vec3, normal: Vec3) -> Plane {
        Plane { point, normal }
    }

    /// Hit distance in `(t_min, t_max)`; rays parallel to the plane miss.
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        plane_distance(self.point, self.normal, ray).filter(|&t| t > t_min && t < t_max)
    }

    /// Surface information at `hit`; the point is projected back onto the plane.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        planar_surface(ray.at(hit.t), self.point, self.normal)
    }

    /// The point and normal of [`Plane::surface`], without the rest.
    #[inline]
    pub fn point_and_normal(&self, ray: &Ray, hit: &Hit) -> (Vec3, Vec3) {
        (project_onto_plane(ray.at(hit.t), self.point, self.normal), self.normal)
    }
}

/// Distance along `ray` to the plane through `point` with unit `normal`
/// (any sign), `None` for a parallel ray.
#[inline]
pub(crate) fn plane_distance(point: Vec3, normal: Vec3, ray: &Ray) -> Option<f32> {
    let facing = normal.dot(ray.direction);
    if facing == 0.0 {
        return None;
    }
    let t = (point - ray.origin).dot(normal) / facing;
    t.is_finite().then_some(t)
}

/// [`Plane::intersect`] for four rays at once, one SIMD lane each, with
/// the operations of [`plane_distance`] in the same order (so each lane's
/// answer is the single ray's, bit for bit; a parallel ray's distance is
/// not finite, as there): lane `i` holds ray `i`'s distance when it is in
/// `(t_min, t_max[i])`, and the mask of those lanes is returned with them.
#[inline]
pub(crate) fn plane_distances(plane: &Plane, rays: &[Ray; PACKET_SIZE], t_min: f32, t_max: Vec4) -> (u32, Vec4) {
    let lanes = |value: &dyn Fn(&Ray) -> f32| Vec4::from_array(rays.each_ref().map(value));
    let [nx, ny, nz] = plane.normal.to_array().map(Vec4::splat);
    let [px, py, pz] = plane.point.to_array().map(Vec4::splat);
    let facing =
        nx * lanes(&|ray| ray.direction.x) + ny * lanes(&|ray| ray.direction.y) + nz * lanes(&|ray| ray.direction.z);
    let (dx, dy, dz) = (
        px - lanes(&|ray| ray.origin.x),
        py - lanes(&|ray| ray.origin.y),
        pz - lanes(&|ray| ray.origin.z),
    );
    let t = (dx * nx + dy * ny + dz * nz) / facing;
    let hit = t.abs().cmplt(Vec4::INFINITY) & t.cmpgt(Vec4::splat(t_min)) & t.cmplt(t_max);
    (hit.bitmask(), t)
}

/// The surface point at `raw` (a hit on or next to the plane through
/// `origin` with unit `normal`): projected onto the plane, planar (u, v) in
/// world units from `origin` along the plane's tangent frame. Shared by
/// planes, squares and the caps of cylinders and cones.
pub(crate) fn planar_surface(raw: Vec3, origin: Vec3, normal: Vec3) -> SurfacePoint {
    let point = project_onto_plane(raw, origin, normal);
    let (tangent, bitangent) = tangent_frame(normal);
    let local = point - origin;
    SurfacePoint {
        point,
        normal,
        uv: Vec2::new(local.dot(tangent), local.dot(bitangent)),
        tangent,
        bitangent,
        mapping: UvMapping::Planar,
    }
}

/// `position` moved along `normal` onto the plane through `point`.
#[inline]
pub(crate) fn project_onto_plane(position: Vec3, point: Vec3, normal: Vec3) -> Vec3 {
    position - normal * (position - point).dot(normal)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::{assert_close, assert_near, numbers, ray};

    fn floor() -> Plane {
        Plane::new(Vec3::new(0.0, -1.0, 0.0), Vec3::Y)
    }

    fn surface(plane: &Plane, origin: [f32; 3], direction: [f32; 3]) -> SurfacePoint {
        let r = ray(origin, direction);
        let t = plane.intersect(&r, 0.0, f32::INFINITY).expect("hit");
        plane.surface(
            &r,
            &Hit {
                t,
                shape: 0,
                primitive: 0,
                part: 0,
                extra: Vec2::ZERO,
            },
        )
    }

    #[test]
    fn hit_from_either_side_keeps_the_written_normal() {
        let above = surface(&floor(), [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]);
        assert_near(above.point, Vec3::new(0.0, -1.0, 0.0), 1e-6);
        assert_near(above.normal, Vec3::Y, 0.0);
        let below = surface(&floor(), [0.0, -3.0, 0.0], [0.0, 1.0, 0.0]);
        assert_near(below.normal, Vec3::Y, 0.0);
        let flipped = Plane::new(Vec3::ZERO, Vec3::NEG_Y);
        assert_near(
            surface(&flipped, [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]).normal,
            Vec3::NEG_Y,
            0.0,
        );
    }

    #[test]
    fn four_lanes_give_each_ray_its_single_ray_distance() {
        let plane = Plane::new(Vec3::new(0.3, -1.0, 0.2), Vec3::new(0.1, 1.0, -0.2).normalize());
        let mut next = numbers(0x853C_49E6_748F_EA9Bu64);
        let mut hits = 0;
        for round in 0..20_000 {
            let rays: [Ray; PACKET_SIZE] = std::array::from_fn(|lane| {
                let direction = if round % 9 == 0 && lane == 1 {
                    // Parallel to the plane.
                    plane.normal.any_orthonormal_vector()
                } else {
                    Vec3::new(next(), next(), next()).normalize()
                };
                Ray {
                    origin: Vec3::new(next(), next(), next()) * 4.0,
                    direction,
                }
            });
            let t_max = Vec4::new(f32::INFINITY, 3.0, 1.0, 8.0);
            let (mask, distances) = plane_distances(&plane, &rays, 1e-4, t_max);
            for lane in 0..PACKET_SIZE {
                let single = plane.intersect(&rays[lane], 1e-4, t_max[lane]);
                let packet = (mask & (1 << lane) != 0).then(|| distances[lane]);
                assert_eq!(
                    packet.map(f32::to_bits),
                    single.map(f32::to_bits),
                    "round {round}, lane {lane}"
                );
                hits += usize::from(single.is_some());
            }
        }
        assert!(hits > 10_000, "{hits}");
    }

    #[test]
    fn parallel_behind_and_beyond_t_max_miss() {
        let p = floor();
        assert!(p
            .intersect(&ray([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(p
            .intersect(&ray([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(p.intersect(&ray([0.0, 0.0, 0.0], [0.0, -1.0, 0.0]), 0.0, 1.0).is_none());
        // Grazing but not parallel: hits far away.
        let t = p.intersect(&ray([0.0, 0.0, 0.0], [1.0, -1e-3, 0.0]), 0.0, f32::INFINITY);
        assert_close(t.unwrap(), 1000.0, 1.0);
    }

    #[test]
    fn uv_are_world_distances_along_the_tangent_frame() {
        let s = surface(&floor(), [2.0, 5.0, -3.0], [0.0, -1.0, 0.0]);
        assert_near(s.tangent, Vec3::X, 1e-6);
        assert_near(s.bitangent, Vec3::NEG_Z, 1e-6);
        assert_close(s.uv.x, 2.0, 1e-5);
        assert_close(s.uv.y, 3.0, 1e-5);
        assert_eq!(s.mapping, UvMapping::Planar);
    }

    #[test]
    fn far_plane_at_large_coordinates() {
        let p = Plane::new(Vec3::new(1.0e4, 0.0, 0.0), Vec3::new(-1.0, 0.0, 0.0));
        let s = surface(&p, [0.0, 3.0, 2.0], [1.0, 0.2, 0.1]);
        assert_close(s.point.x, 1.0e4, 1e-3);
    }
}
