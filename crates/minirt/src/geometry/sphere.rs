//! Sphere (`sp center diameter`).
//!
//! Mapping ([`UvMapping::Sphere`]): with `n` the unit outward normal,
//! `u = 0.5 − atan2(n_z, n_x) / 2π` (longitude, 0..1) and `v = acos(n_y) / π`
//! (0 at the +Y pole, 1 at the −Y pole). The tangent is the direction of
//! increasing u, `normalize(n_z, 0, −n_x)`, and the bitangent (increasing v,
//! i.e. southwards) is `tangent × n`; at the poles the tangent is +X.

use super::quadratic::{first_root_in, quadratic_roots};
use super::{Aabb, Hit, Ray, SurfacePoint, UvMapping, PACKET_SIZE};
use crate::extent;
use crate::maths;
use glam::{Vec2, Vec3, Vec4};
use std::f32::consts::PI;

/// A sphere in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Center.
    pub center: Vec3,
    /// Radius (> 0).
    pub radius: f32,
}

impl Sphere {
    /// A sphere of `radius` around `center`.
    pub fn new(center: Vec3, radius: f32) -> Sphere {
        Sphere { center, radius }
    }

    /// Nearest hit distance in `(t_min, t_max)`. The ray is recentered on the
    /// sphere and the discriminant computed as `r² − |O − (O·D)D|²`, which
    /// stays accurate for distant spheres and large coordinates.
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        let offset = ray.origin - self.center;
        let a = ray.direction.length_squared();
        let half_b = offset.dot(ray.direction);
        let c = offset.length_squared() - self.radius * self.radius;
        let closest = offset - ray.direction * (half_b / a);
        let discriminant = a * (self.radius * self.radius - closest.length_squared());
        let roots = quadratic_roots(a, half_b, c, discriminant)?;
        first_root_in(roots, t_min, t_max, |_| true)
    }

    /// [`Sphere::intersect`] for four rays at once, one SIMD lane each, with
    /// its operations (and [`quadratic_roots`]') in the same order, so each
    /// lane's answer is the single ray's, bit for bit: lane `i` holds ray
    /// `i`'s distance when it hits in `(t_min, t_max[i])`, and the mask of
    /// those lanes is returned with them.
    #[inline]
    pub fn intersect_packet(&self, rays: &[Ray; PACKET_SIZE], t_min: f32, t_max: Vec4) -> (u32, Vec4) {
        let lanes = |value: &dyn Fn(&Ray) -> f32| Vec4::from_array(rays.each_ref().map(value));
        let [cx, cy, cz] = self.center.to_array().map(Vec4::splat);
        let (ox, oy, oz) = (
            lanes(&|ray| ray.origin.x) - cx,
            lanes(&|ray| ray.origin.y) - cy,
            lanes(&|ray| ray.origin.z) - cz,
        );
        let (dx, dy, dz) = (
            lanes(&|ray| ray.direction.x),
            lanes(&|ray| ray.direction.y),
            lanes(&|ray| ray.direction.z),
        );
        let radius_squared = Vec4::splat(self.radius * self.radius);
        let a = dx * dx + dy * dy + dz * dz;
        let half_b = ox * dx + oy * dy + oz * dz;
        let c = (ox * ox + oy * oy + oz * oz) - radius_squared;
        let along = half_b / a;
        let (px, py, pz) = (ox - dx * along, oy - dy * along, oz - dz * along);
        let discriminant = a * (radius_squared - (px * px + py * py + pz * pz));
        let real = discriminant.cmpge(Vec4::ZERO) & discriminant.abs().cmplt(Vec4::INFINITY);
        // Lane by lane: the square root is exact in every form.
        let root = Vec4::from_array(discriminant.to_array().map(f32::sqrt));
        let q = -(half_b + root.copysign(half_b));
        let double_zero = q.cmpeq(Vec4::ZERO);
        let (first, second) = (c / q, q / a);
        let ordered = first.cmple(second);
        let low = Vec4::select(double_zero, Vec4::ZERO, Vec4::select(ordered, first, second));
        let high = Vec4::select(double_zero, Vec4::ZERO, Vec4::select(ordered, second, first));
        let within = |t: Vec4| real & t.cmpgt(Vec4::splat(t_min)) & t.cmplt(t_max);
        let (low_in, high_in) = (within(low), within(high));
        ((low_in | high_in).bitmask(), Vec4::select(low_in, low, high))
    }

    /// Surface information at `hit`; the point is projected back onto the sphere.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        let (point, normal) = self.point_and_normal(ray, hit);
        let u = 0.5 - maths::atan2(normal.z, normal.x) / (2.0 * PI);
        let v = maths::acos(normal.y.clamp(-1.0, 1.0)) / PI;
        let tangent = Vec3::new(normal.z, 0.0, -normal.x).try_normalize().unwrap_or(Vec3::X);
        let bitangent = tangent.cross(normal).normalize();
        SurfacePoint {
            point,
            normal,
            uv: Vec2::new(u, v),
            tangent,
            bitangent,
            mapping: UvMapping::Sphere,
        }
    }

    /// The point and outward normal of [`Sphere::surface`], without the rest.
    #[inline]
    pub fn point_and_normal(&self, ray: &Ray, hit: &Hit) -> (Vec3, Vec3) {
        let raw = ray.at(hit.t);
        let normal = (raw - self.center).try_normalize().unwrap_or(Vec3::Y);
        (self.center + normal * self.radius, normal)
    }

    /// Bounding box.
    pub fn bounds(&self) -> Aabb {
        Aabb::enclosing(extent::sphere(self.center.as_dvec3(), f64::from(self.radius)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::{assert_close, assert_near, assert_unit_frame, numbers, ray};

    fn unit_sphere() -> Sphere {
        Sphere::new(Vec3::ZERO, 1.0)
    }

    #[test]
    fn four_lanes_give_each_ray_its_single_ray_distance() {
        let sphere = Sphere::new(Vec3::new(0.5, -0.25, 3.0), 1.5);
        let mut next = numbers(0xDA94_2042_E4DD_58B5u64);
        let mut hits = [0; 2];
        for round in 0..20_000 {
            let rays: [Ray; PACKET_SIZE] = std::array::from_fn(|lane| {
                // Inside, outside, grazing and away from the sphere.
                let origin = match (round + lane) % 3 {
                    0 => sphere.center + Vec3::new(next(), next(), next()) * 0.5,
                    _ => Vec3::new(next(), next(), next()) * 6.0,
                };
                let target = sphere.center + Vec3::new(next(), next(), next()) * 2.0;
                Ray {
                    origin,
                    direction: (target - origin).normalize(),
                }
            });
            let t_max = Vec4::new(f32::INFINITY, 4.0, 2.0, 9.0);
            let (mask, distances) = sphere.intersect_packet(&rays, 1e-4, t_max);
            for lane in 0..PACKET_SIZE {
                let single = sphere.intersect(&rays[lane], 1e-4, t_max[lane]);
                let packet = (mask & (1 << lane) != 0).then(|| distances[lane]);
                assert_eq!(
                    packet.map(f32::to_bits),
                    single.map(f32::to_bits),
                    "round {round}, lane {lane}"
                );
                hits[usize::from(single.is_some())] += 1;
            }
        }
        assert!(hits[0] > 5_000 && hits[1] > 5_000, "{hits:?}");
    }

    fn surface_towards(sphere: &Sphere, origin: [f32; 3], direction: [f32; 3]) -> SurfacePoint {
        let r = ray(origin, direction);
        let t = sphere.intersect(&r, 0.0, f32::INFINITY).expect("hit");
        sphere.surface(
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
    fn hit_from_outside_is_the_near_side() {
        let t = unit_sphere().intersect(&ray([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY);
        assert_close(t.unwrap(), 4.0, 1e-6);
    }

    #[test]
    fn miss_behind_and_beyond_t_max() {
        let s = unit_sphere();
        assert!(s
            .intersect(&ray([0.0, 2.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(s
            .intersect(&ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(s.intersect(&ray([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, 4.0).is_none());
    }

    #[test]
    fn grazing_rays_hit_just_inside_and_miss_just_outside() {
        let s = unit_sphere();
        assert!(s
            .intersect(&ray([0.999, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_some());
        assert!(s
            .intersect(&ray([1.001, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        if let Some(t) = s.intersect(&ray([1.0, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY) {
            assert_close(t, 5.0, 1e-2);
        }
    }

    #[test]
    fn ray_from_inside_hits_the_far_side_with_outward_normal() {
        let s = unit_sphere();
        let surface = surface_towards(&s, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        assert_near(surface.point, Vec3::Y, 1e-6);
        assert_near(surface.normal, Vec3::Y, 1e-6);
    }

    #[test]
    fn normal_is_unit_outward_and_point_in_bounds() {
        let s = Sphere::new(Vec3::new(3.0, -2.0, 7.0), 2.5);
        let surface = surface_towards(&s, [0.0, 0.0, 0.0], [3.5, -1.0, 7.0]);
        assert_unit_frame(&surface);
        assert!(surface.normal.dot(surface.point - s.center) > 0.0);
        assert_close((surface.point - s.center).length(), 2.5, 1e-5);
        assert!(s.bounds().contains(surface.point));
    }

    #[test]
    fn uv_at_known_points() {
        let s = unit_sphere();
        // Facing −Z: n = (0, 0, −1), u = 0.5 − atan2(−1, 0)/2π = 0.75, on the equator.
        let front = surface_towards(&s, [0.0, 0.0, -5.0], [0.0, 0.0, 1.0]);
        assert_close(front.uv.x, 0.75, 1e-6);
        assert_close(front.uv.y, 0.5, 1e-6);
        // n = +X: u = 0.5.
        assert_close(surface_towards(&s, [5.0, 0.0, 0.0], [-1.0, 0.0, 0.0]).uv.x, 0.5, 1e-6);
        // n = +Z: u = 0.25, tangent +X (u grows to the right of a camera looking along −Z), bitangent −Y.
        let back = surface_towards(&s, [0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_close(back.uv.x, 0.25, 1e-6);
        assert_near(back.tangent, Vec3::X, 1e-6);
        assert_near(back.bitangent, Vec3::NEG_Y, 1e-6);
        // Poles.
        let north = surface_towards(&s, [0.0, 5.0, 0.0], [0.0, -1.0, 0.0]);
        assert_close(north.uv.y, 0.0, 1e-6);
        assert_unit_frame(&north);
        assert_close(surface_towards(&s, [0.0, -5.0, 0.0], [0.0, 1.0, 0.0]).uv.y, 1.0, 1e-6);
    }

    #[test]
    fn tangent_points_towards_increasing_u() {
        let s = unit_sphere();
        let here = surface_towards(&s, [4.0, 1.0, -3.0], [-4.0, -1.0, 3.0]);
        let moved_normal = (here.point + here.tangent * 1e-3).normalize();
        let moved_u = 0.5 - moved_normal.z.atan2(moved_normal.x) / (2.0 * PI);
        assert!(moved_u > here.uv.x);
        let moved_normal = (here.point + here.bitangent * 1e-3).normalize();
        assert!(moved_normal.y.acos() / PI > here.uv.y);
    }

    #[test]
    fn distant_sphere_at_large_coordinates() {
        let s = Sphere::new(Vec3::new(1.0e4, -1.0e4, 5.0e3), 3.0);
        let origin = [0.0, 0.0, 0.0];
        let direction = (s.center - Vec3::new(0.0, 0.0, 0.0)).to_array();
        let surface = surface_towards(&s, origin, direction);
        assert_close((surface.point - s.center).length(), 3.0, 1e-2);
    }
}
