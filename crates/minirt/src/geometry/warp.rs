//! Mapping uniform random numbers onto the domains the path mode samples:
//! discs, cosine-weighted hemispheres, spheres and cones of directions,
//! triangles. Each comes with its density.

use crate::maths;
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, FRAC_PI_4, PI, TAU};

/// A point of the unit disc, uniform in area, from `u` ∈ [0, 1)² by
/// Shirley and Chiu's concentric map (neighbouring `u` stay neighbours).
pub fn concentric_disc(u: (f32, f32)) -> Vec2 {
    let (a, b) = (2.0 * u.0 - 1.0, 2.0 * u.1 - 1.0);
    if a == 0.0 && b == 0.0 {
        return Vec2::ZERO;
    }
    let (radius, angle) = if a.abs() > b.abs() {
        (a, FRAC_PI_4 * (b / a))
    } else {
        (b, std::f32::consts::FRAC_PI_2 - FRAC_PI_4 * (a / b))
    };
    let (sin, cos) = maths::sin_cos(angle);
    Vec2::new(radius * cos, radius * sin)
}

/// A direction of the upper (+z) hemisphere with density cos θ / π.
pub fn cosine_hemisphere(u: (f32, f32)) -> Vec3 {
    let p = concentric_disc(u);
    let z = (1.0 - p.length_squared()).max(0.0).sqrt();
    Vec3::new(p.x, p.y, z)
}

/// The density of [`cosine_hemisphere`] at `direction` (0 below the horizon).
pub fn cosine_hemisphere_pdf(direction: Vec3) -> f32 {
    direction.z.max(0.0) * FRAC_1_PI
}

/// A direction of the unit sphere, uniform (density 1 / 4π).
pub fn uniform_sphere(u: (f32, f32)) -> Vec3 {
    let z = 1.0 - 2.0 * u.0;
    let radius = (1.0 - z * z).max(0.0).sqrt();
    let (sin, cos) = maths::sin_cos(TAU * u.1);
    Vec3::new(radius * cos, radius * sin, z)
}

/// The density of [`uniform_sphere`].
pub const UNIFORM_SPHERE_PDF: f32 = 1.0 / (4.0 * PI);

/// A direction within angle acos(`cos_max`) of +z, uniform in solid angle
/// (density [`uniform_cone_pdf`]).
pub fn uniform_cone(u: (f32, f32), cos_max: f32) -> Vec3 {
    let z = 1.0 - u.0 * (1.0 - cos_max);
    let radius = (1.0 - z * z).max(0.0).sqrt();
    let (sin, cos) = maths::sin_cos(TAU * u.1);
    Vec3::new(radius * cos, radius * sin, z)
}

/// The density of [`uniform_cone`]: 1 / (2π (1 − cos_max)).
pub fn uniform_cone_pdf(cos_max: f32) -> f32 {
    1.0 / (TAU * (1.0 - cos_max))
}

/// Barycentric weights (of the second and third corner) of a point uniform
/// in area on a triangle.
pub fn uniform_triangle(u: (f32, f32)) -> (f32, f32) {
    let root = u.0.sqrt();
    (1.0 - root, u.1 * root)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(n: u32) -> impl Iterator<Item = (f32, f32)> {
        (0..n).flat_map(move |i| (0..n).map(move |j| ((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32)))
    }

    #[test]
    fn the_concentric_disc_stays_in_the_disc_and_fills_it_evenly() {
        let mut inner = 0;
        let count = 128 * 128;
        for u in grid(128) {
            let p = concentric_disc(u);
            assert!(p.length() <= 1.0 + 1e-6);
            if p.length() < std::f32::consts::FRAC_1_SQRT_2 {
                inner += 1;
            }
        }
        // Half the area lies within 1/√2.
        assert!((inner as f32 / count as f32 - 0.5).abs() < 0.01, "{inner}");
    }

    #[test]
    fn the_cosine_hemisphere_has_the_mean_cosine_of_its_density() {
        // E[cos θ] under cos θ / π is 2/3.
        let mean: f32 = grid(128).map(|u| cosine_hemisphere(u).z).sum::<f32>() / (128.0 * 128.0);
        assert!((mean - 2.0 / 3.0).abs() < 2e-3, "{mean}");
        for u in grid(16) {
            assert!((cosine_hemisphere(u).length() - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn the_cone_stays_inside_its_angle_and_the_sphere_is_even() {
        for u in grid(32) {
            assert!(uniform_cone(u, 0.8).z >= 0.8 - 1e-6);
        }
        let mean = grid(64).map(uniform_sphere).fold(Vec3::ZERO, |a, b| a + b) / 4096.0;
        assert!(mean.length() < 0.01, "{mean}");
        assert!((uniform_cone_pdf(-1.0) - UNIFORM_SPHERE_PDF).abs() < 1e-9);
    }

    #[test]
    fn the_triangle_map_stays_inside() {
        for u in grid(32) {
            let (b, c) = uniform_triangle(u);
            assert!(b >= 0.0 && c >= 0.0 && b + c <= 1.0 + 1e-6);
        }
    }
}
