//! Rough glass: Mitsuba 3's `roughdielectric` (Walter et al. 2007) with
//! GGX microfacets and visible-normal sampling. A visible microfacet
//! normal m is sampled, then reflection or refraction through it with its
//! Fresnel probability. Refraction is colored by c and carries the
//! radiance scaling (ηᵢ/ηₜ)², which cancels the η² of the half-vector
//! Jacobian. Directions are in the local frame of the outward normal;
//! `wo.z` is negative inside.

use super::fresnel::fresnel;
use super::microfacet::Ggx;
use super::LobeSample;
use glam::Vec3;

/// A rough dielectric interface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughDielectric {
    /// η = interior index / exterior index.
    pub eta: f32,
    /// The transmitted fraction's color c.
    pub transmittance: Vec3,
    /// The microfacets.
    pub distribution: Ggx,
}

/// `v` with the sign of its z turned to that of `sign`.
fn with_z_sign(v: Vec3, sign: f32) -> Vec3 {
    if sign < 0.0 {
        -v
    } else {
        v
    }
}

impl RoughDielectric {
    /// The relative index in the direction of travel from the side of `wo`.
    fn eta_from(&self, wo: Vec3) -> f32 {
        if wo.z > 0.0 {
            self.eta
        } else {
            1.0 / self.eta
        }
    }

    /// The microfacet normal (m.z > 0) that takes `wo` to `wi`, and
    /// whether that is a reflection; `None` for a degenerate pair.
    fn half_vector(&self, wo: Vec3, wi: Vec3) -> Option<(Vec3, bool, f32)> {
        if wo.z == 0.0 || wi.z == 0.0 {
            return None;
        }
        let reflect = wo.z * wi.z > 0.0;
        let eta = self.eta_from(wo);
        let m = (wo + wi * if reflect { 1.0 } else { eta }).try_normalize()?;
        let m = with_z_sign(m, m.z);
        // Both directions on the sides of m their hemispheres say.
        if wo.dot(m) * wo.z <= 0.0 || wi.dot(m) * wi.z <= 0.0 {
            return None;
        }
        Some((m, reflect, eta))
    }

    /// f · |cos θᵢ|.
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        let Some((m, reflect, eta)) = self.half_vector(wo, wi) else {
            return Vec3::ZERO;
        };
        let d = self.distribution.eval(m);
        let g = self.distribution.smith_g(wo, wi, m);
        let f = fresnel(wo.dot(m), self.eta).reflectance;
        if reflect {
            return Vec3::splat(f * d * g / (4.0 * wo.z.abs()));
        }
        let (o_m, i_m) = (wo.dot(m), wi.dot(m));
        let denominator = o_m + eta * i_m;
        // The (1/η)² radiance scaling cancels the η² of the Jacobian.
        let value = ((1.0 - f) * d * g * o_m * i_m / (wo.z * denominator * denominator)).abs();
        self.transmittance * value
    }

    /// The density of [`RoughDielectric::sample`].
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        let Some((m, reflect, eta)) = self.half_vector(wo, wi) else {
            return 0.0;
        };
        let i_m = wi.dot(m);
        let jacobian = if reflect {
            1.0 / (4.0 * i_m)
        } else {
            let denominator = wo.dot(m) + eta * i_m;
            eta * eta * i_m / (denominator * denominator)
        };
        let f = fresnel(wo.dot(m), self.eta).reflectance;
        let chosen = if reflect { f } else { 1.0 - f };
        (self.distribution.visible_pdf(with_z_sign(wo, wo.z), m) * chosen * jacobian).abs()
    }

    /// A visible normal, then reflection or refraction through it.
    pub fn sample(&self, wo: Vec3, u: f32, u2: (f32, f32)) -> Option<LobeSample> {
        if wo.z == 0.0 {
            return None;
        }
        let m = self.distribution.sample_visible(with_z_sign(wo, wo.z), u2);
        let interface = fresnel(wo.dot(m), self.eta);
        let (wi, weight, eta) = if u < interface.reflectance {
            let wi = 2.0 * wo.dot(m) * m - wo;
            if wi.z * wo.z <= 0.0 {
                return None;
            }
            (wi, Vec3::ONE, 1.0)
        } else {
            let eta_ti = interface.eta_ti;
            let wi = m * (wo.dot(m) * eta_ti + interface.cos_transmitted) - wo * eta_ti;
            if wi.z * wo.z >= 0.0 {
                return None;
            }
            (wi, self.transmittance * (eta_ti * eta_ti), interface.eta_it)
        };
        let pdf = self.pdf(wo, wi);
        if pdf <= 0.0 || !pdf.is_finite() {
            return None;
        }
        Some(LobeSample {
            wi,
            weight: weight * self.distribution.smith_g1(wi, m),
            pdf,
            delta: false,
            eta,
        })
    }
}
