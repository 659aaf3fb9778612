//! The isotropic GGX (Trowbridge–Reitz) microfacet distribution of every
//! rough lobe, with Smith's separable masking and sampling of the visible
//! normals, as Mitsuba 3's `MicrofacetDistribution` (type `ggx`,
//! `sample_visible` true) defines it. Directions are in the local frame
//! (+z the macro-normal).

use crate::maths;
use glam::Vec3;
use std::f32::consts::{PI, TAU};

/// The smallest α used (Mitsuba clamps likewise): smaller ones make the
/// distribution a spike f32 cannot evaluate.
const MIN_ALPHA: f32 = 1e-4;

/// A GGX distribution of roughness α.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ggx {
    alpha: f32,
}

impl Ggx {
    /// The distribution of width `alpha` (at least [`MIN_ALPHA`]).
    pub fn new(alpha: f32) -> Ggx {
        Ggx {
            alpha: alpha.max(MIN_ALPHA),
        }
    }

    /// The density D(m) of normals `m` (m.z > 0), per unit projected area.
    pub fn eval(&self, m: Vec3) -> f32 {
        let cos2 = m.z * m.z;
        if m.z <= 0.0 {
            return 0.0;
        }
        let a2 = self.alpha * self.alpha;
        let tan2 = (m.x * m.x + m.y * m.y) / cos2;
        let denominator = PI * a2 * cos2 * cos2 * (1.0 + tan2 / a2) * (1.0 + tan2 / a2);
        let value = 1.0 / denominator;
        if value * m.z > 1e-20 {
            value
        } else {
            0.0
        }
    }

    /// Smith's masking G1(v, m) of direction `v` by normal `m`: 0 when `v`
    /// sees the back of `m` or comes from below the macro-surface.
    pub fn smith_g1(&self, v: Vec3, m: Vec3) -> f32 {
        if v.dot(m) * v.z <= 0.0 {
            return 0.0;
        }
        let xy_alpha_2 = self.alpha * self.alpha * (v.x * v.x + v.y * v.y);
        if xy_alpha_2 == 0.0 {
            return 1.0;
        }
        let tan_theta_alpha_2 = xy_alpha_2 / (v.z * v.z);
        2.0 / (1.0 + (1.0 + tan_theta_alpha_2).sqrt())
    }

    /// Masking and shadowing of the pair (`wo`, `wi`) by `m`.
    pub fn smith_g(&self, wo: Vec3, wi: Vec3, m: Vec3) -> f32 {
        self.smith_g1(wo, m) * self.smith_g1(wi, m)
    }

    /// A normal visible from `wo` (wo.z > 0), with density [`Ggx::visible_pdf`]
    /// (Heitz, "Sampling the GGX distribution of visible normals", JCGT 2018).
    pub fn sample_visible(&self, wo: Vec3, u: (f32, f32)) -> Vec3 {
        let stretched = Vec3::new(self.alpha * wo.x, self.alpha * wo.y, wo.z).normalize();
        let length_squared = stretched.x * stretched.x + stretched.y * stretched.y;
        let t1 = if length_squared > 0.0 {
            Vec3::new(-stretched.y, stretched.x, 0.0) / length_squared.sqrt()
        } else {
            Vec3::X
        };
        let t2 = stretched.cross(t1);
        let radius = u.0.sqrt();
        let (sin, cos) = maths::sin_cos(TAU * u.1);
        let p1 = radius * cos;
        let s = 0.5 * (1.0 + stretched.z);
        let p2 = (1.0 - s) * (1.0 - p1 * p1).max(0.0).sqrt() + s * radius * sin;
        let normal = p1 * t1 + p2 * t2 + (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt() * stretched;
        Vec3::new(self.alpha * normal.x, self.alpha * normal.y, normal.z.max(0.0)).normalize()
    }

    /// The density of [`Ggx::sample_visible`]: G1(wo, m) · max(0, wo·m) · D(m) / wo.z.
    pub fn visible_pdf(&self, wo: Vec3, m: Vec3) -> f32 {
        if wo.z <= 0.0 {
            return 0.0;
        }
        self.smith_g1(wo, m) * wo.dot(m).max(0.0) * self.eval(m) / wo.z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn normals(n: u32) -> impl Iterator<Item = (Vec3, f32)> {
        // Midpoints of a (θ, φ) grid over the upper hemisphere with their solid angles.
        (0..n).flat_map(move |i| {
            let theta = (i as f32 + 0.5) / n as f32 * PI / 2.0;
            let d_theta = PI / 2.0 / n as f32;
            (0..4 * n).map(move |j| {
                let phi = (j as f32 + 0.5) / (4 * n) as f32 * TAU;
                let d_phi = TAU / (4 * n) as f32;
                let (sin, cos) = (theta.sin(), theta.cos());
                let m = Vec3::new(sin * phi.cos(), sin * phi.sin(), cos);
                (m, theta.sin() * d_theta * d_phi)
            })
        })
    }

    #[test]
    fn projected_normals_cover_the_unit_disc() {
        // ∫ D(m) cos θ dω = 1.
        for alpha in [0.05f32, 0.3, 1.0] {
            let ggx = Ggx::new(alpha);
            let total: f32 = normals(400).map(|(m, d)| ggx.eval(m) * m.z * d).sum();
            assert!((total - 1.0).abs() < 0.02, "α {alpha}: {total}");
        }
    }

    #[test]
    fn visible_normals_integrate_to_one() {
        let ggx = Ggx::new(0.4);
        let wo = Vec3::new(0.6, 0.1, 0.79).normalize();
        let total: f32 = normals(300).map(|(m, d)| ggx.visible_pdf(wo, m) * d).sum();
        assert!((total - 1.0).abs() < 0.02, "{total}");
    }

    #[test]
    fn sampled_visible_normals_follow_their_density() {
        // The mean of m.z over samples equals ∫ m.z · pdf(m) dω.
        let ggx = Ggx::new(0.5);
        let wo = Vec3::new(-0.3, 0.5, 0.81).normalize();
        let n = 200u32;
        let mut sampled = 0.0;
        for i in 0..n {
            for j in 0..n {
                let m = ggx.sample_visible(wo, ((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32));
                assert!((m.length() - 1.0).abs() < 1e-4 && m.z >= 0.0);
                sampled += m.z;
            }
        }
        sampled /= (n * n) as f32;
        let expected: f32 = normals(300).map(|(m, d)| m.z * ggx.visible_pdf(wo, m) * d).sum();
        assert!((sampled - expected).abs() < 5e-3, "{sampled} vs {expected}");
    }

    #[test]
    fn masking_is_one_head_on_and_falls_at_grazing_angles() {
        let ggx = Ggx::new(0.5);
        assert_eq!(ggx.smith_g1(Vec3::Z, Vec3::Z), 1.0);
        let grazing = Vec3::new(0.99, 0.0, 0.141).normalize();
        assert!(ggx.smith_g1(grazing, Vec3::Z) < 0.6);
        // A direction seeing the back of the facet is masked.
        assert_eq!(
            ggx.smith_g1(Vec3::new(0.9, 0.0, 0.1).normalize(), Vec3::new(-0.8, 0.0, 0.6)),
            0.0
        );
    }
}
