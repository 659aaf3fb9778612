//! Closed cone (`co apex axis radius height`): the side plus the base disc.
//! The axis points from the apex to the base, whose center is
//! `apex + axis·height` and whose radius is `radius`.
//!
//! Parts: [`SIDE`] and [`BASE`] (normal `+axis`, pointing away from the apex).
//!
//! Mapping: the side is [`UvMapping::Unit`], laid as on a cylinder whose
//! top is the apex (the cone's "up" is `−axis`, since the axis points from
//! the apex down to the base): `u` = the angle around `−axis` as a fraction
//! of a turn ([`turn_fraction`]: 0 along the tangent of
//! `tangent_frame(−axis)`), `v` = 0 at the apex, 1 at the base, so an image
//! reads upright and unmirrored on a standing cone; tangent =
//! `−axis × radial` (increasing u), bitangent = along the side away from the
//! apex (increasing v). The base is [`UvMapping::Planar`]: world-unit
//! coordinates centered on the base center in its [`tangent_frame`].

use super::frame::{tangent_frame, turn_fraction};
use super::plane::{planar_surface, project_onto_plane};
use super::quadratic::{first_root_in, quadratic_roots};
use super::{Aabb, Hit, Ray, SurfacePoint, UvMapping};
use crate::extent;
use glam::{Vec2, Vec3};

/// Part number of the slanted side.
pub const SIDE: u8 = 0;
/// Part number of the base disc.
pub const BASE: u8 = 1;

/// A closed cone in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    /// The tip.
    pub apex: Vec3,
    /// Unit axis from the apex towards the base.
    pub axis: Vec3,
    /// Base radius.
    pub radius: f32,
    /// Apex-to-base distance.
    pub height: f32,
    /// `radius / height`: how fast the radius grows per unit along the axis.
    pub slope: f32,
}

impl Cone {
    /// The cone with tip `apex`, unit `axis` towards the base, base `radius` and `height`.
    pub fn new(apex: Vec3, axis: Vec3, radius: f32, height: f32) -> Cone {
        Cone {
            apex,
            axis,
            radius,
            height,
            slope: radius / height,
        }
    }

    /// Nearest hit in `(t_min, t_max)`: distance and part. The ray is
    /// recentered on the apex and split along and across the axis; the side
    /// is the part of the double cone `|X⊥| = slope·(X·axis)` with
    /// `0 ≤ X·axis ≤ height`.
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, u8)> {
        let offset = ray.origin - self.apex;
        let offset_along = offset.dot(self.axis);
        let direction_along = ray.direction.dot(self.axis);
        let offset_across = offset - self.axis * offset_along;
        let direction_across = ray.direction - self.axis * direction_along;
        let slope_squared = self.slope * self.slope;
        let mut nearest = None;
        let mut limit = t_max;

        let a = direction_across.length_squared() - slope_squared * direction_along * direction_along;
        let half_b = offset_across.dot(direction_across) - slope_squared * offset_along * direction_along;
        let c = offset_across.length_squared() - slope_squared * offset_along * offset_along;
        let discriminant = half_b * half_b - a * c;
        if let Some(roots) = quadratic_roots(a, half_b, c, discriminant) {
            let on_this_nappe = |t: f32| {
                let along = offset_along + t * direction_along;
                (0.0..=self.height).contains(&along)
            };
            if let Some(t) = first_root_in(roots, t_min, limit, on_this_nappe) {
                nearest = Some((t, SIDE));
                limit = t;
            }
        }
        if direction_along != 0.0 {
            let t = (self.height - offset_along) / direction_along;
            if t > t_min
                && t < limit
                && (offset_across + direction_across * t).length_squared() <= self.radius * self.radius
            {
                nearest = Some((t, BASE));
            }
        }
        nearest
    }

    /// Surface information at `hit`; the point is projected back onto the part hit.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        let raw = ray.at(hit.t);
        if hit.part == BASE {
            return planar_surface(raw, self.apex + self.axis * self.height, self.axis);
        }
        let (point, normal, radial, projected_along) = self.side_point(raw);
        SurfacePoint {
            point,
            normal,
            uv: Vec2::new(turn_fraction(-self.axis, radial), projected_along / self.height),
            tangent: (-self.axis).cross(radial).normalize(),
            bitangent: (self.axis + radial * self.slope).normalize(),
            mapping: UvMapping::Unit,
        }
    }

    /// The point and outward normal of [`Cone::surface`], without the rest.
    #[inline]
    pub fn point_and_normal(&self, ray: &Ray, hit: &Hit) -> (Vec3, Vec3) {
        let raw = ray.at(hit.t);
        if hit.part == BASE {
            return (
                project_onto_plane(raw, self.apex + self.axis * self.height, self.axis),
                self.axis,
            );
        }
        let (point, normal, ..) = self.side_point(raw);
        (point, normal)
    }

    /// The side point nearest `raw`: the point, its outward normal, the unit
    /// direction from the axis to it, and its distance along the axis from the apex.
    #[inline]
    fn side_point(&self, raw: Vec3) -> (Vec3, Vec3, Vec3, f32) {
        let local = raw - self.apex;
        let along = local.dot(self.axis);
        let across = local - self.axis * along;
        let radial = across.try_normalize().unwrap_or_else(|| tangent_frame(self.axis).0);
        // Closest point on the side's generating line through `radial`.
        let projected_along =
            ((along + self.slope * across.length()) / (1.0 + self.slope * self.slope)).clamp(0.0, self.height);
        let point = self.apex + self.axis * projected_along + radial * (self.slope * projected_along);
        let normal = (radial - self.axis * self.slope).normalize();
        (point, normal, radial, projected_along)
    }

    /// Bounding box: the apex and the base disc.
    pub fn bounds(&self) -> Aabb {
        Aabb::enclosing(extent::cone(
            self.apex.as_dvec3(),
            self.axis.as_dvec3(),
            f64::from(self.radius),
            f64::from(self.height),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::{assert_close, assert_near, assert_unit_frame, hit_from, ray};

    /// Apex at y = 2 pointing up, base of radius 1 at y = 0.
    fn standing() -> Cone {
        Cone::new(Vec3::new(0.0, 2.0, 0.0), Vec3::NEG_Y, 1.0, 2.0)
    }

    fn surface(cone: &Cone, origin: [f32; 3], direction: [f32; 3]) -> (u8, SurfacePoint) {
        let r = ray(origin, direction);
        let (t, part) = cone.intersect(&r, 0.0, f32::INFINITY).expect("hit");
        (part, cone.surface(&r, &hit_from((t, part, Vec2::ZERO))))
    }

    #[test]
    fn side_hit_narrows_towards_the_apex() {
        let cone = standing();
        // At y = 1.5 the radius is 0.25 (apex at the top, base at the bottom).
        let (t, part) = cone
            .intersect(&ray([-5.0, 1.5, 0.0], [1.0, 0.0, 0.0]), 0.0, f32::INFINITY)
            .unwrap();
        assert_eq!(part, SIDE);
        assert_close(t, 4.75, 1e-5);
        // At y = 0.5 it is 0.75.
        let (t, _) = cone
            .intersect(&ray([-5.0, 0.5, 0.0], [1.0, 0.0, 0.0]), 0.0, f32::INFINITY)
            .unwrap();
        assert_close(t, 4.25, 1e-5);
        // Above the apex there is nothing (the other nappe is not part of the cone).
        assert!(cone
            .intersect(&ray([-5.0, 2.5, 0.0], [1.0, 0.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
    }

    #[test]
    fn side_normal_is_unit_outward_and_tilted_away_from_the_base() {
        let cone = standing();
        let (_, s) = surface(&cone, [-5.0, 1.0, 0.0], [1.0, 0.0, 0.0]);
        assert_near(s.point, Vec3::new(-0.5, 1.0, 0.0), 1e-5);
        // Slope 1/2: normal ∝ (−1, 0.5, 0) (outward and up, towards the apex side).
        assert_near(s.normal, Vec3::new(-1.0, 0.5, 0.0).normalize(), 1e-5);
        assert_unit_frame(&s);
        assert!(cone.bounds().contains(s.point));
        assert!(s.bitangent.y < 0.0, "bitangent must point away from the apex");
        assert_close(s.uv.y, 0.5, 1e-5);
    }

    #[test]
    fn base_hit_from_below_with_outward_normal() {
        let cone = standing();
        let (part, s) = surface(&cone, [0.2, -5.0, 0.3], [0.0, 1.0, 0.0]);
        assert_eq!(part, BASE);
        assert_near(s.point, Vec3::new(0.2, 0.0, 0.3), 1e-6);
        assert_near(s.normal, Vec3::NEG_Y, 1e-6);
        assert_eq!(s.mapping, UvMapping::Planar);
        assert!(cone
            .intersect(&ray([1.2, -5.0, 0.0], [0.0, 1.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
    }

    #[test]
    fn ray_from_inside_hits_the_side_or_the_base() {
        let cone = standing();
        let (part, s) = surface(&cone, [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]);
        assert_eq!(part, SIDE);
        assert_near(s.point, Vec3::new(0.5, 1.0, 0.0), 1e-5);
        let (part, _) = surface(&cone, [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]);
        assert_eq!(part, BASE);
        // Straight up from inside: leaves through the apex.
        let (part, s) = surface(&cone, [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
        assert_eq!(part, SIDE);
        assert_near(s.point, Vec3::new(0.0, 2.0, 0.0), 1e-3);
        assert_close(s.uv.y, 0.0, 1e-3);
    }

    #[test]
    fn grazing_misses_behind_and_t_max() {
        let cone = standing();
        // The side line from (−1, 0, 0) to the apex; a ray parallel to it just outside misses.
        let along_side = [1.0, 2.0, 0.0];
        assert!(cone
            .intersect(&ray([-1.02, 0.01, 0.0], along_side), 0.0, f32::INFINITY)
            .is_none());
        assert!(cone
            .intersect(&ray([-1.0, 0.5, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(cone
            .intersect(&ray([-0.74, 0.5, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_some());
        assert!(cone
            .intersect(&ray([0.0, 1.0, 5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(cone
            .intersect(&ray([-5.0, 1.0, 0.0], [1.0, 0.0, 0.0]), 0.0, 4.0)
            .is_none());
    }

    #[test]
    fn side_uv_angle_and_tangent() {
        // Standing (apex up, axis −Y): laid like an upright cylinder, angle 0
        // along +X, a quarter turn along −Z, u growing to the right seen from outside.
        let cone = standing();
        let (_, east) = surface(&cone, [5.0, 1.0, 0.0], [-1.0, 0.0, 0.0]);
        assert_close(east.uv.x, 0.0, 1e-6);
        assert_near(east.tangent, Vec3::NEG_Z, 1e-6);
        let (_, north) = surface(&cone, [0.0, 1.0, -5.0], [0.0, 0.0, 1.0]);
        assert_close(north.uv.x, 0.25, 1e-6);
        assert_close(north.uv.y, 0.5, 1e-5);
        // Upside down (axis +Y, apex at the bottom): v still 0 at the apex.
        let inverted = Cone::new(Vec3::ZERO, Vec3::Y, 1.0, 1.0);
        let (_, low) = surface(&inverted, [5.0, 0.25, 0.0], [-1.0, 0.0, 0.0]);
        assert_close(low.uv.y, 0.25, 1e-5);
    }

    #[test]
    fn tilted_cone_at_large_coordinates() {
        let axis = Vec3::new(0.0, -1.0, 1.0).normalize();
        let cone = Cone::new(Vec3::new(-1.0e4, 1.0e4, 1.0e4), axis, 3.0, 6.0);
        let middle = cone.apex + axis * 3.0;
        let r = ray(
            [-1.0e4 - 50.0, 1.0e4, 1.0e4],
            (middle - Vec3::new(-1.0e4 - 50.0, 1.0e4, 1.0e4)).to_array(),
        );
        let (t, part) = cone.intersect(&r, 0.0, f32::INFINITY).unwrap();
        assert_eq!(part, SIDE);
        let s = cone.surface(&r, &hit_from((t, part, Vec2::ZERO)));
        let local = s.point - cone.apex;
        let along = local.dot(axis);
        let across = (local - axis * along).length();
        assert!((0.0..=6.0).contains(&along));
        assert_close(across, 0.5 * along, 2e-2);
        assert!(s.point.x < middle.x, "hit on the side facing the ray");
        assert!(cone.bounds().contains(s.point));
    }
}
