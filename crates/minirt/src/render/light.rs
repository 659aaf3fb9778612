//! Light sources of classic mode, behind one seam: a closed [`Light`]
//! enum whose variants each answer [`Light::target`] — the point of the
//! light a shadow ray from a surface point aims at — and
//! [`Light::radiance`]. Shading (single rays and packets
//! alike) loops over lights through these and knows no light's geometry:
//! a new kind of light is a variant with its own `target`.
//!
//! - `L position intensity [rgb]`: a point light, always aimed at itself,
//!   no fall-off (docs/format.md, "Lighting").
//! - `L … radius` (radius > 0): a sphere light. Classic mode aims each
//!   sample's shadow ray at a different point of the part of the sphere
//!   seen from the surface (uniform in solid angle), so shadows turn soft
//!   as samples add up (docs/format.md, "The path mode's elements in classic mode");
//!   its radiance is the point light's. The numbers come from
//!   [`classic_light_numbers`], a hash of the surface point: every sample
//!   of a pixel hits its own point, so its numbers are its own, and the
//!   picture stays a pure function of the pixel and the sample.

use crate::geometry::warp;
use glam::Vec3;

/// A light of the prepared scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Light {
    /// `L`: a point light.
    Point(PointLight),
    /// `L … radius`: a sphere light.
    Sphere(SphereLight),
}

/// A point light in f32 with its intensity folded into its color.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    /// Position.
    pub position: Vec3,
    /// `intensity · rgb / 255`.
    pub radiance: Vec3,
}

/// A sphere light in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereLight {
    /// Center.
    pub center: Vec3,
    /// Radius (> 0).
    pub radius: f32,
    /// `intensity · rgb / 255`, as a point light of the same line.
    pub radiance: Vec3,
}

/// What a light looks like from one point, towards one of its points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    /// Unit direction from the point towards the light.
    pub direction: Vec3,
    /// Distance from the point to the light.
    pub distance: f32,
    /// Where on the light the sample lies (where a shadow ray ends).
    pub position: Vec3,
    /// Radiance arriving at the point when nothing is in between.
    pub radiance: Vec3,
}

impl Light {
    /// The point of the light a shadow ray from `point` aims at; the light
    /// is the scene's light number `light_index` (a sphere light draws its
    /// point with [`classic_light_numbers`]).
    #[inline]
    pub fn target(&self, point: Vec3, light_index: usize) -> Vec3 {
        match self {
            Light::Point(light) => light.position,
            Light::Sphere(light) => light.visible_point(point, classic_light_numbers(point, light_index)),
        }
    }

    /// The radiance it sends to a lit point.
    #[inline]
    pub fn radiance(&self) -> Vec3 {
        match self {
            Light::Point(light) => light.radiance,
            Light::Sphere(light) => light.radiance,
        }
    }

    /// The light seen from `point` towards `target` (one of its points),
    /// or `None` when `point` is the target itself (no direction to it).
    #[inline]
    pub fn sample(&self, point: Vec3, target: Vec3) -> Option<LightSample> {
        let to_light = target - point;
        let distance = to_light.length();
        if distance <= 0.0 {
            return None;
        }
        Some(LightSample {
            direction: to_light / distance,
            distance,
            position: target,
            radiance: self.radiance(),
        })
    }
}

impl SphereLight {
    /// A point of the sphere's cap seen from `point`, uniform in solid
    /// angle; the center from inside the sphere.
    pub fn visible_point(&self, point: Vec3, u: (f32, f32)) -> Vec3 {
        let to_center = self.center - point;
        let distance_squared = to_center.length_squared();
        let radius_squared = self.radius * self.radius;
        if distance_squared <= radius_squared {
            return self.center;
        }
        let distance = distance_squared.sqrt();
        let axis = to_center / distance;
        let sin_max_squared = radius_squared / distance_squared;
        let cos_max = (1.0 - sin_max_squared).max(0.0).sqrt();
        let local = warp::uniform_cone(u, cos_max);
        let (tangent, bitangent) = crate::geometry::tangent_frame(axis);
        let direction = tangent * local.x + bitangent * local.y + axis * local.z;
        // The nearer intersection of the ray point + t·direction with the sphere.
        let along = direction.dot(to_center);
        let across_squared = (distance_squared - along * along).max(0.0);
        let t = along - (radius_squared - across_squared).max(0.0).sqrt();
        point + direction * t
    }
}

/// Two uniform numbers for aiming classic shadow rays at light
/// `light_index` from `point`: a hash of the point's bits and the index.
pub fn classic_light_numbers(point: Vec3, light_index: usize) -> (f32, f32) {
    let [x, y, z] = point.to_array().map(f32::to_bits);
    let mut state = u64::from(x) | (u64::from(y) << 32);
    state = mix(state ^ (u64::from(z) << 17) ^ (light_index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let bits = mix(state);
    (
        ((bits >> 40) as f32) * (1.0 / (1u64 << 24) as f32),
        (((bits >> 8) & 0xFF_FFFF) as f32) * (1.0 / (1u64 << 24) as f32),
    )
}

/// The SplitMix64 output function.
fn mix(value: u64) -> u64 {
    let mut z = value.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_light_is_seen_along_the_line_to_it() {
        let light = Light::Point(PointLight {
            position: Vec3::new(0.0, 3.0, 4.0),
            radiance: Vec3::splat(0.5),
        });
        let target = light.target(Vec3::ZERO, 3);
        assert_eq!(target, Vec3::new(0.0, 3.0, 4.0));
        let sample = light.sample(Vec3::ZERO, target).expect("away from the light");
        assert_eq!(sample.distance, 5.0);
        assert!((sample.direction - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
        assert_eq!(sample.radiance, Vec3::splat(0.5));
        assert!(light.sample(target, target).is_none());
    }

    #[test]
    fn a_sphere_light_is_aimed_at_points_of_its_visible_cap() {
        let light = Light::Sphere(SphereLight {
            center: Vec3::new(0.0, 10.0, 0.0),
            radius: 2.0,
            radiance: Vec3::ONE,
        });
        let mut spread = 0.0f32;
        for i in 0..100 {
            let target = light.target(Vec3::new(0.01 * i as f32, 0.0, 0.0), 0);
            assert!(
                ((target - Vec3::new(0.0, 10.0, 0.0)).length() - 2.0).abs() < 1e-4,
                "{target}"
            );
            assert!(target.y < 10.0, "on the side facing the point: {target}");
            spread = spread.max(target.x.abs());
        }
        assert!(spread > 1.0, "the targets cover the cap: {spread}");
    }

    #[test]
    fn light_numbers_differ_by_point_and_light() {
        let a = classic_light_numbers(Vec3::new(1.0, 2.0, 3.0), 0);
        assert_eq!(a, classic_light_numbers(Vec3::new(1.0, 2.0, 3.0), 0));
        assert_ne!(a, classic_light_numbers(Vec3::new(1.0, 2.0, 3.0), 1));
        assert_ne!(a, classic_light_numbers(Vec3::new(1.0, 2.0, 3.000_001), 0));
        assert!((0.0..1.0).contains(&a.0) && (0.0..1.0).contains(&a.1));
    }
}
