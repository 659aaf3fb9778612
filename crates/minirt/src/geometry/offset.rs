//! The one home of ray epsilons. Secondary rays (shadow and mirror rays)
//! start a small distance off the surface, on the side they leave towards;
//! the distance grows with the magnitude of the hit point's coordinates,
//! because f32 positions near ±10⁴ are only known to about 10⁻³.
//!
//! Intersection routines themselves use `t_min = 0` ([`MIN_DISTANCE`]): with
//! the origin offset, no extra "skip the first ε" rule is needed (such rules
//! leak light through thin gaps and still fail at large coordinates).

use glam::Vec3;

/// Offset for points near the world origin (world units).
pub const ABSOLUTE_OFFSET: f32 = 1e-4;

/// Offset per unit of the largest coordinate of the point: about 32 f32
/// rounding steps (2⁻¹⁸ ≈ 3.8·10⁻⁶), e.g. 0.038 at coordinates 10⁴.
pub const RELATIVE_OFFSET: f32 = 1.0 / 262_144.0;

/// The exclusive lower bound on hit distances for rays started with
/// [`offset_origin`] (and for primary rays).
pub const MIN_DISTANCE: f32 = 0.0;

/// How far [`offset_origin`] moves a point with the given coordinates.
pub fn offset_distance(point: Vec3) -> f32 {
    ABSOLUTE_OFFSET + RELATIVE_OFFSET * point.abs().max_element()
}

/// How far a shadow ray from a surface towards a point light at `light`,
/// `distance` away, looks for occluders: it stops short of the light by the
/// offset a surface point there would get ([`offset_distance`] of the light),
/// the same care at the light's end as [`offset_origin`] takes at the
/// surface's. Only occluders strictly between the point and the light count,
/// so a light lying exactly on a plane, a sphere, a cap or a triangle does
/// not shadow through the surface it sits on. Never negative.
pub fn shadow_ray_limit(distance: f32, light: Vec3) -> f32 {
    (distance - offset_distance(light)).max(0.0)
}

/// Start point for a secondary ray leaving `point` (on a surface) on the side
/// of `normal`: the unit geometric normal, already flipped to the side the new
/// ray goes to. The ray then neither re-hits its own surface at t ≈ 0 ("acne")
/// nor starts behind a nearby surface (light leaking).
///
/// ```
/// use glam::Vec3;
/// use minirt::geometry::{offset_origin, Accelerator, Ray, Shape, Sphere};
///
/// let scene = Accelerator::new(vec![Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0))]);
/// let ray = Ray { origin: Vec3::new(0.0, 0.0, 5.0), direction: Vec3::NEG_Z };
/// let hit = scene.nearest(&ray, f32::INFINITY).unwrap();
/// let surface = scene.shapes()[hit.shape as usize].surface(&ray, &hit);
/// // The geometric normal flipped to the side the ray came from (the side mirror and shadow rays leave on).
/// let facing = if surface.normal.dot(ray.direction) < 0.0 { surface.normal } else { -surface.normal };
/// let mirror = Ray {
///     origin: offset_origin(surface.point, facing),
///     direction: ray.direction - facing * (2.0 * ray.direction.dot(facing)),
/// };
/// assert!(scene.nearest(&mirror, f32::INFINITY).is_none());
/// let light = Vec3::new(0.0, 3.0, 3.0);
/// let shadow_origin = offset_origin(surface.point, facing);
/// let to_light = light - shadow_origin;
/// let shadow = Ray { origin: shadow_origin, direction: to_light.normalize() };
/// assert!(!scene.occluded(&shadow, to_light.length()));
/// ```
pub fn offset_origin(point: Vec3, normal: Vec3) -> Vec3 {
    point + normal * offset_distance(point)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offset_moves_along_the_normal_by_the_documented_distance() {
        let moved = offset_origin(Vec3::new(1.0, 0.0, 0.0), Vec3::Y);
        assert_eq!(moved.x, 1.0);
        assert!((moved.y - (ABSOLUTE_OFFSET + RELATIVE_OFFSET)).abs() < 1e-9);
        assert_eq!(moved.z, 0.0);
    }

    #[test]
    fn shadow_rays_stop_short_of_the_light_by_its_offset() {
        let light = Vec3::new(-40.0, 0.0, 30.0);
        let limit = shadow_ray_limit(10.0, light);
        assert!((10.0 - limit - offset_distance(light)).abs() < 1e-6, "{limit}");
        assert_eq!(shadow_ray_limit(1e-6, light), 0.0);
    }

    #[test]
    fn offset_grows_with_coordinates_but_stays_small() {
        let far = Vec3::new(-1.0e4, 3.0, 2.0);
        let moved = offset_origin(far, Vec3::NEG_X);
        let distance = far.x - moved.x;
        // At least 16 ulps of 1e4 (~1e-3 each), at most 0.1 world units.
        assert!(distance > 16.0 * 1e-3 && distance < 0.1, "{distance}");
        assert!(offset_distance(Vec3::ZERO) > 0.0);
    }
}
