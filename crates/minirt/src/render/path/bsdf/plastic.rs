//! Smooth plastic: Mitsuba 3's `plastic` with `nonlinear` false — a
//! diffuse base under a smooth dielectric coating of index η. Light is
//! either reflected by the coating (Fresnel F, a mirror of white
//! `specular_reflectance` 1) or enters, scatters diffusely, and leaves:
//!
//! ```text
//! f_diffuse · cos θᵢ = (1 − F(θₒ)) (1 − F(θᵢ)) / η² · R / (1 − F_dr,int) · cos θᵢ / π
//! ```
//!
//! where F_dr,int is the coating's diffuse reflectance seen from inside
//! (its inner reflections, linearised). The mirror part is chosen with a
//! probability that grows with F and with how bright the coating is next
//! to the base (Mitsuba's `specular_sampling_weight`).

use super::fresnel::{diffuse_reflectance, fresnel};
use super::LobeSample;
use crate::geometry::warp;
use glam::Vec3;

/// A smooth plastic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plastic {
    /// The diffuse base's reflectance R.
    pub diffuse: Vec3,
    /// The coating's index η.
    pub eta: f32,
}

impl Plastic {
    /// The probability of choosing the mirror for `wo` of cosine `cos_o`.
    fn mirror_probability(&self, cos_o: f32) -> (f32, f32) {
        let f = fresnel(cos_o, self.eta).reflectance;
        let mean = (self.diffuse.x + self.diffuse.y + self.diffuse.z) / 3.0;
        let weight = 1.0 / (mean + 1.0);
        let mirror = f * weight;
        let diffuse = (1.0 - f) * (1.0 - weight);
        (f, mirror / (mirror + diffuse))
    }

    /// R / (1 − F_dr,int) / η²: what the diffuse term scales (1 − F)(1 − F) by.
    fn diffuse_scale(&self) -> Vec3 {
        let internal = diffuse_reflectance(1.0 / self.eta);
        self.diffuse / (1.0 - internal) / (self.eta * self.eta)
    }

    /// f · cos θᵢ of the diffuse part (the mirror is a delta).
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Vec3::ZERO;
        }
        let f_o = fresnel(wo.z, self.eta).reflectance;
        let f_i = fresnel(wi.z, self.eta).reflectance;
        self.diffuse_scale() * ((1.0 - f_o) * (1.0 - f_i) * warp::cosine_hemisphere_pdf(wi))
    }

    /// The density of sampling `wi` diffusely.
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let (_, mirror) = self.mirror_probability(wo.z);
        (1.0 - mirror) * warp::cosine_hemisphere_pdf(wi)
    }

    /// The coating's mirror or the diffuse base.
    pub fn sample(&self, wo: Vec3, u: f32, u2: (f32, f32)) -> Option<LobeSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let (f_o, mirror) = self.mirror_probability(wo.z);
        if u < mirror {
            return Some(LobeSample {
                wi: Vec3::new(-wo.x, -wo.y, wo.z),
                weight: Vec3::splat(f_o / mirror),
                pdf: mirror,
                delta: true,
                eta: 1.0,
            });
        }
        let wi = warp::cosine_hemisphere(u2);
        if wi.z <= 0.0 {
            return None;
        }
        let f_i = fresnel(wi.z, self.eta).reflectance;
        let chosen = 1.0 - mirror;
        Some(LobeSample {
            wi,
            weight: self.diffuse_scale() * ((1.0 - f_o) * (1.0 - f_i) / chosen),
            pdf: chosen * warp::cosine_hemisphere_pdf(wi),
            delta: false,
            eta: 1.0,
        })
    }
}
