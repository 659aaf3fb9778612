//! Surface reflection models, behind one seam: a closed [`Material`] enum
//! whose variants each answer [`Material::light`] — what one unshadowed
//! light adds at a surface point. Today's only model is Phong (docs/format.md,
//! "Lighting": `M`/`MA` and the defaults); another model would be a new
//! variant with its own `light`. Mirror reflection is not part of it: it is
//! the same mix for every model (`SurfaceLook::reflection`).

use crate::maths;
use glam::Vec3;

/// How a surface reflects the light of the scene's lights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Material {
    /// Phong's diffuse + specular highlight.
    Phong(Phong),
}

/// The Phong parameters of docs/textures.md.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phong {
    /// Diffuse weight kd.
    pub diffuse: f32,
    /// Specular weight ks.
    pub specular: f32,
    /// Phong exponent n.
    pub shininess: f32,
}

impl Material {
    /// What one unshadowed light adds at a point of base color
    /// `base_color` with unit shading `normal`, unit `view` direction (towards
    /// the eye) and unit `light_direction` (towards the light), `radiance`
    /// arriving.
    #[inline]
    pub fn light(&self, base_color: Vec3, normal: Vec3, view: Vec3, light_direction: Vec3, radiance: Vec3) -> Vec3 {
        match self {
            Material::Phong(phong) => phong.light(base_color, normal, view, light_direction, radiance),
        }
    }
}

impl Phong {
    /// `radiance ⊙ (kd · K · max(0, N·Ld) + ks · max(0, Rl·V)^n)` with
    /// `Rl = reflect(−Ld, N)`; zero when N·Ld ≤ 0 (light behind the surface,
    /// so no highlight on the unlit side either).
    #[inline]
    pub fn light(&self, base_color: Vec3, normal: Vec3, view: Vec3, light_direction: Vec3, radiance: Vec3) -> Vec3 {
        let lambert = normal.dot(light_direction);
        if lambert <= 0.0 {
            return Vec3::ZERO;
        }
        let diffuse = self.diffuse * lambert * base_color;
        let mirrored_light = reflect(-light_direction, normal);
        let highlight = mirrored_light.dot(view).max(0.0);
        let specular = if self.specular > 0.0 && highlight > 0.0 {
            self.specular * maths::powf(highlight, self.shininess)
        } else {
            0.0
        };
        radiance * (diffuse + Vec3::splat(specular))
    }
}

/// `direction` mirrored about the plane with unit normal `normal`.
pub fn reflect(direction: Vec3, normal: Vec3) -> Vec3 {
    direction - 2.0 * direction.dot(normal) * normal
}

#[cfg(test)]
mod tests {
    use super::*;

    fn phong(diffuse: f32, specular: f32, shininess: f32) -> Material {
        Material::Phong(Phong {
            diffuse,
            specular,
            shininess,
        })
    }

    #[test]
    fn phong_at_a_known_point() {
        // Floor point, normal +Y, light up and to the right at 45°, viewer straight above.
        let light_direction = Vec3::new(1.0, 1.0, 0.0).normalize();
        let base = Vec3::new(1.0, 0.5, 0.0);
        let radiance = Vec3::new(0.8, 0.8, 0.4);
        let color = phong(0.9, 0.1, 5.0).light(base, Vec3::Y, Vec3::Y, light_direction, radiance);
        // By hand: N·Ld = 1/√2 ≈ 0.70711. Rl = reflect(−Ld, N) = (−1, 1, 0)/√2, Rl·V = 0.70711,
        // 0.70711^5 = 0.17678; specular = 0.1 · 0.17678 = 0.017678.
        // diffuse = 0.9 · 0.70711 · K = 0.63640 · K.
        // red   = 0.8 · (0.63640 · 1.0 + 0.017678) = 0.52326
        // green = 0.8 · (0.63640 · 0.5 + 0.017678) = 0.26870
        // blue  = 0.4 · (0.63640 · 0.0 + 0.017678) = 0.0070711
        let expected = Vec3::new(0.52326, 0.26870, 0.0070711);
        assert!((color - expected).abs().max_element() < 1e-4, "{color:?}");
    }

    #[test]
    fn highlight_peaks_on_the_mirror_direction() {
        let light_direction = Vec3::new(-1.0, 1.0, 0.0).normalize();
        let view = Vec3::new(1.0, 1.0, 0.0).normalize();
        let color = phong(0.0, 0.5, 50.0).light(Vec3::ZERO, Vec3::Y, view, light_direction, Vec3::ONE);
        assert!((color - Vec3::splat(0.5)).abs().max_element() < 1e-5, "{color:?}");
    }

    #[test]
    fn light_behind_the_surface_gives_nothing() {
        let behind = Vec3::new(0.3, -1.0, 0.0).normalize();
        let color = phong(0.9, 1.0, 1.0).light(Vec3::ONE, Vec3::Y, Vec3::Y, behind, Vec3::ONE);
        assert_eq!(color, Vec3::ZERO);
    }

    #[test]
    fn reflect_mirrors_about_the_normal() {
        assert_eq!(reflect(Vec3::new(1.0, -1.0, 0.0), Vec3::Y), Vec3::new(1.0, 1.0, 0.0));
    }
}
