//! Metal: Mitsuba 3's `conductor` (smooth, a perfect mirror) and
//! `roughconductor` (GGX microfacets, visible-normal sampling), both with
//! `material none`: the Fresnel term is 1 and the color is the
//! `specular_reflectance` c, so f = c·D·G / (4 cos θₒ cos θᵢ).

use super::microfacet::Ggx;
use super::LobeSample;
use glam::Vec3;

/// A smooth mirror of reflectance `reflectance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conductor {
    /// The reflected fraction, per channel.
    pub reflectance: Vec3,
}

impl Conductor {
    /// The mirror direction (a delta: it has no density elsewhere).
    pub fn sample(&self, wo: Vec3) -> Option<LobeSample> {
        if wo.z <= 0.0 {
            return None;
        }
        Some(LobeSample {
            wi: Vec3::new(-wo.x, -wo.y, wo.z),
            weight: self.reflectance,
            pdf: 1.0,
            delta: true,
            eta: 1.0,
        })
    }
}

/// A rough metal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughConductor {
    /// The reflected fraction, per channel.
    pub reflectance: Vec3,
    /// The microfacets.
    pub distribution: Ggx,
}

impl RoughConductor {
    /// f · cos θᵢ.
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        self.eval_pdf(wo, wi).0
    }

    /// f · cos θᵢ and the density of [`RoughConductor::sample`], sharing D and G1(wₒ).
    pub fn eval_pdf(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        let m = (wo + wi).normalize();
        let d = self.distribution.eval(m);
        let g1_o = self.distribution.smith_g1(wo, m);
        let g = g1_o * self.distribution.smith_g1(wi, m);
        let scale = d / (4.0 * wo.z);
        (self.reflectance * (g * scale), g1_o * scale)
    }

    /// The density of [`RoughConductor::sample`]: D_wo(m) / (4 wᵢ·m).
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let m = (wo + wi).normalize();
        self.distribution.eval(m) * self.distribution.smith_g1(wo, m) / (4.0 * wo.z)
    }

    /// A visible normal, and the mirror of `wo` about it.
    pub fn sample(&self, wo: Vec3, u: (f32, f32)) -> Option<LobeSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let m = self.distribution.sample_visible(wo, u);
        let wi = 2.0 * wo.dot(m) * m - wo;
        if wi.z <= 0.0 {
            return None;
        }
        let pdf = self.pdf(wo, wi);
        if pdf <= 0.0 {
            return None;
        }
        Some(LobeSample {
            wi,
            weight: self.reflectance * self.distribution.smith_g1(wi, m),
            pdf,
            delta: false,
            eta: 1.0,
        })
    }
}
