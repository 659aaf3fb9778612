//! Closed cylinder (`cy center axis diameter height`): the side plus two cap
//! discs; `center` is the midpoint of the axis segment.
//!
//! Parts: [`SIDE`], [`BOTTOM_CAP`] (at `center − axis·height/2`, normal
//! `−axis`), [`TOP_CAP`] (at `center + axis·height/2`, normal `+axis`).
//!
//! Mapping: the side is [`UvMapping::Unit`]: `u` = the angle around the axis
//! as a fraction of a turn ([`turn_fraction`]: 0 along the tangent of
//! `tangent_frame(axis)`), `v` = 0 at the top cap's end (the end the axis
//! points to), 1 at the bottom's, so image row 0 is at the top of an
//! upright cylinder; tangent = `axis × normal` (increasing u), bitangent =
//! `−axis` (increasing v). Caps are
//! [`UvMapping::Planar`]: world-unit coordinates centered on the cap center
//! in the cap's own [`tangent_frame`] (of its outward normal).

use super::frame::{tangent_frame, turn_fraction};
use super::plane::{planar_surface, project_onto_plane};
use super::quadratic::{first_root_in, quadratic_roots};
use super::{Aabb, Hit, Ray, SurfacePoint, UvMapping};
use crate::extent;
use glam::{Vec2, Vec3};

/// Part number of the curved side.
pub const SIDE: u8 = 0;
/// Part number of the cap disc at the end opposite the axis direction.
pub const BOTTOM_CAP: u8 = 1;
/// Part number of the cap disc at the end the axis points to.
pub const TOP_CAP: u8 = 2;

/// A closed cylinder in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Midpoint of the axis segment.
    pub center: Vec3,
    /// Unit axis.
    pub axis: Vec3,
    /// Radius.
    pub radius: f32,
    /// Half the height.
    pub half_height: f32,
}

impl Cylinder {
    /// The cylinder around `center` along unit `axis`, of `radius` and total `height`.
    pub fn new(center: Vec3, axis: Vec3, radius: f32, height: f32) -> Cylinder {
        Cylinder {
            center,
            axis,
            radius,
            half_height: height * 0.5,
        }
    }

    /// Nearest hit in `(t_min, t_max)`: distance and part. The ray is
    /// recentered on the cylinder and split into parts along and across the
    /// axis; the side's discriminant is `a·r² − |O⊥ × D⊥|²` (no cancellation).
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(f32, u8)> {
        let offset = ray.origin - self.center;
        let offset_along = offset.dot(self.axis);
        let direction_along = ray.direction.dot(self.axis);
        let offset_across = offset - self.axis * offset_along;
        let direction_across = ray.direction - self.axis * direction_along;
        let radius_squared = self.radius * self.radius;
        let mut nearest = None;
        let mut limit = t_max;

        let a = direction_across.length_squared();
        if a > 0.0 {
            let half_b = offset_across.dot(direction_across);
            let c = offset_across.length_squared() - radius_squared;
            let discriminant = a * radius_squared - offset_across.cross(direction_across).length_squared();
            if let Some(roots) = quadratic_roots(a, half_b, c, discriminant) {
                let within_height = |t: f32| (offset_along + t * direction_along).abs() <= self.half_height;
                if let Some(t) = first_root_in(roots, t_min, limit, within_height) {
                    nearest = Some((t, SIDE));
                    limit = t;
                }
            }
        }
        if direction_along != 0.0 {
            for (part, level) in [(BOTTOM_CAP, -self.half_height), (TOP_CAP, self.half_height)] {
                let t = (level - offset_along) / direction_along;
                if t > t_min && t < limit && (offset_across + direction_across * t).length_squared() <= radius_squared {
                    nearest = Some((t, part));
                    limit = t;
                }
            }
        }
        nearest
    }

    /// Surface information at `hit`; the point is projected back onto the part hit.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfacePoint {
        let raw = ray.at(hit.t);
        if hit.part == SIDE {
            let (point, normal, along) = self.side_point(raw);
            SurfacePoint {
                point,
                normal,
                uv: Vec2::new(
                    turn_fraction(self.axis, normal),
                    (self.half_height - along) / (2.0 * self.half_height),
                ),
                tangent: self.axis.cross(normal).normalize(),
                bitangent: -self.axis,
                mapping: UvMapping::Unit,
            }
        } else {
            let (cap_center, normal) = self.cap(hit.part);
            planar_surface(raw, cap_center, normal)
        }
    }

    /// The point and outward normal of [`Cylinder::surface`], without the rest.
    #[inline]
    pub fn point_and_normal(&self, ray: &Ray, hit: &Hit) -> (Vec3, Vec3) {
        let raw = ray.at(hit.t);
        if hit.part == SIDE {
            let (point, normal, _) = self.side_point(raw);
            (point, normal)
        } else {
            let (cap_center, normal) = self.cap(hit.part);
            (project_onto_plane(raw, cap_center, normal), normal)
        }
    }

    /// The side point nearest `raw`: the point, its outward normal and its
    /// signed distance along the axis from the center.
    #[inline]
    fn side_point(&self, raw: Vec3) -> (Vec3, Vec3, f32) {
        let local = raw - self.center;
        let along = local.dot(self.axis).clamp(-self.half_height, self.half_height);
        let normal = (local - self.axis * local.dot(self.axis))
            .try_normalize()
            .unwrap_or_else(|| tangent_frame(self.axis).0);
        (self.center + self.axis * along + normal * self.radius, normal, along)
    }

    /// Center and outward normal of the cap `part` ([`TOP_CAP`] or [`BOTTOM_CAP`]).
    #[inline]
    fn cap(&self, part: u8) -> (Vec3, Vec3) {
        let normal = if part == TOP_CAP { self.axis } else { -self.axis };
        (self.center + normal * self.half_height, normal)
    }

    /// Bounding box: the union of the two cap discs' boxes.
    pub fn bounds(&self) -> Aabb {
        Aabb::enclosing(extent::cylinder(
            self.center.as_dvec3(),
            self.axis.as_dvec3(),
            f64::from(self.radius),
            2.0 * f64::from(self.half_height),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::{assert_close, assert_near, assert_unit_frame, hit_from, ray};

    /// Radius 1, from y = −1 to y = 1.
    fn upright() -> Cylinder {
        Cylinder::new(Vec3::ZERO, Vec3::Y, 1.0, 2.0)
    }

    fn surface(cylinder: &Cylinder, origin: [f32; 3], direction: [f32; 3]) -> (u8, SurfacePoint) {
        let r = ray(origin, direction);
        let (t, part) = cylinder.intersect(&r, 0.0, f32::INFINITY).expect("hit");
        (part, cylinder.surface(&r, &hit_from((t, part, Vec2::ZERO))))
    }

    #[test]
    fn side_hit_from_outside() {
        let c = upright();
        let (t, part) = c
            .intersect(&ray([0.0, 0.5, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .unwrap();
        assert_close(t, 4.0, 1e-6);
        assert_eq!(part, SIDE);
        let (_, s) = surface(&c, [0.0, 0.5, -5.0], [0.0, 0.0, 1.0]);
        assert_near(s.normal, Vec3::NEG_Z, 1e-6);
        assert_unit_frame(&s);
        assert!(c.bounds().contains(s.point));
    }

    #[test]
    fn caps_hit_from_both_ends_with_outward_normals() {
        let c = upright();
        let (part, top) = surface(&c, [0.3, 5.0, 0.2], [0.0, -1.0, 0.0]);
        assert_eq!(part, TOP_CAP);
        assert_near(top.point, Vec3::new(0.3, 1.0, 0.2), 1e-6);
        assert_near(top.normal, Vec3::Y, 1e-6);
        assert_eq!(top.mapping, UvMapping::Planar);
        assert_close(top.uv.x, 0.3, 1e-6);
        assert_close(top.uv.y, -0.2, 1e-6);
        let (part, bottom) = surface(&c, [0.3, -5.0, 0.2], [0.0, 1.0, 0.0]);
        assert_eq!(part, BOTTOM_CAP);
        assert_near(bottom.normal, Vec3::NEG_Y, 1e-6);
        // Oblique ray through the top cap into the side's interior.
        let (part, _) = surface(&c, [0.0, 3.0, 0.0], [0.2, -1.0, 0.0]);
        assert_eq!(part, TOP_CAP);
    }

    #[test]
    fn misses_above_beside_behind_and_parallel_outside() {
        let c = upright();
        assert!(c
            .intersect(&ray([0.0, 1.5, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(c
            .intersect(&ray([1.5, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(c
            .intersect(&ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(c
            .intersect(&ray([1.5, 5.0, 0.0], [0.0, -1.0, 0.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(c.intersect(&ray([0.0, 0.5, -5.0], [0.0, 0.0, 1.0]), 0.0, 3.9).is_none());
    }

    #[test]
    fn grazing_rays() {
        let c = upright();
        assert!(c
            .intersect(&ray([0.999, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_some());
        assert!(c
            .intersect(&ray([1.001, 0.0, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        // Skimming just above the top cap misses; just below hits the side.
        assert!(c
            .intersect(&ray([0.0, 1.001, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_none());
        assert!(c
            .intersect(&ray([0.0, 0.999, -5.0], [0.0, 0.0, 1.0]), 0.0, f32::INFINITY)
            .is_some());
    }

    #[test]
    fn ray_from_inside_hits_the_side_and_the_caps() {
        let c = upright();
        let (part, s) = surface(&c, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        assert_eq!(part, SIDE);
        assert_near(s.point, Vec3::X, 1e-6);
        assert_near(s.normal, Vec3::X, 1e-6);
        let (part, s) = surface(&c, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        assert_eq!(part, TOP_CAP);
        assert_near(s.normal, Vec3::Y, 1e-6);
    }

    #[test]
    fn side_uv_and_frame() {
        let c = upright();
        let (_, east) = surface(&c, [5.0, -1.0 + 1e-4, 0.0], [-1.0, 0.0, 0.0]);
        // Near the bottom end: v close to 1 (image row 0 is at the top).
        assert_close(east.uv.x, 0.0, 1e-6);
        assert_close(east.uv.y, 1.0, 1e-3);
        assert_near(east.tangent, Vec3::NEG_Z, 1e-6);
        assert_near(east.bitangent, Vec3::NEG_Y, 1e-6);
        let (_, north) = surface(&c, [0.0, 0.5, -5.0], [0.0, 0.0, 1.0]);
        assert_close(north.uv.x, 0.25, 1e-6);
        assert_close(north.uv.y, 0.25, 1e-6);
        // Flipping the axis swaps which end has v = 0.
        let flipped = Cylinder::new(Vec3::ZERO, Vec3::NEG_Y, 1.0, 2.0);
        let (_, s) = surface(&flipped, [0.0, 0.5, -5.0], [0.0, 0.0, 1.0]);
        assert_close(s.uv.y, 0.75, 1e-6);
    }

    #[test]
    fn tilted_cylinder_at_large_coordinates() {
        let axis = Vec3::new(1.0, 1.0, 0.0).normalize();
        let c = Cylinder::new(Vec3::new(1.0e4, -1.0e4, 1.0e4), axis, 2.0, 10.0);
        let target = c.center + Vec3::Z * 2.0;
        let r = ray(
            [1.0e4, -1.0e4, 2.0e4],
            (target - Vec3::new(1.0e4, -1.0e4, 2.0e4)).to_array(),
        );
        let (t, part) = c.intersect(&r, 0.0, f32::INFINITY).unwrap();
        assert_eq!(part, SIDE);
        let s = c.surface(&r, &hit_from((t, part, Vec2::ZERO)));
        assert_near(s.point, target, 2e-2);
        assert_near(s.normal, Vec3::Z, 1e-3);
        assert!(c.bounds().contains(s.point));
    }
}
