//! Rough plastic: Mitsuba 3's `roughplastic` with `nonlinear` false — a
//! diffuse base under a rough dielectric coating (GGX, α). The coating
//! reflects as a rough dielectric's reflection lobe,
//! F(wₒ·m) D G / (4 cos θₒ); what it lets through, scatters in the base and
//! leaves is
//!
//! ```text
//! R / (1 − R_int) · T(θₒ) T(θᵢ) / η² · cos θᵢ / π
//! ```
//!
//! with T(θ) the coating's directional transmittance and R_int its
//! internal diffuse reflectance, both integrated once per (α, η) into the
//! same 64-entry table Mitsuba builds ([`CoatingTables`]).

use super::fresnel::fresnel;
use super::microfacet::Ggx;
use super::LobeSample;
use crate::geometry::warp;
use glam::Vec3;

/// Entries of the transmittance table over cos θ ∈ [0, 1].
const TABLE_SIZE: usize = 64;

/// Quadrature points per axis of the visible-normal sample space.
const QUADRATURE: usize = 64;

/// The coating's transmittance by angle and its internal reflectance.
#[derive(Debug, Clone, PartialEq)]
pub struct CoatingTables {
    /// T(μ) at μ = k / 63 (the first at 10⁻⁶).
    transmittance: [f32; TABLE_SIZE],
    /// R_int: 2 · mean over the table's μ of μ · R(μ) seen from inside.
    internal_reflectance: f32,
}

impl CoatingTables {
    /// The tables of a coating of roughness `alpha` and index `eta`.
    pub fn new(alpha: f32, eta: f32) -> CoatingTables {
        let distribution = Ggx::new(alpha);
        let mut transmittance = [0.0; TABLE_SIZE];
        let mut internal = 0.0;
        for (k, entry) in transmittance.iter_mut().enumerate() {
            let mu = (k as f32 / (TABLE_SIZE - 1) as f32).max(1e-6);
            let wo = Vec3::new((1.0 - mu * mu).max(0.0).sqrt(), 0.0, mu);
            let (_, transmitted) = interface_albedo(&distribution, wo, eta);
            *entry = transmitted;
            let (reflected, _) = interface_albedo(&distribution, wo, 1.0 / eta);
            internal += reflected * mu;
        }
        CoatingTables {
            transmittance,
            internal_reflectance: 2.0 * internal / TABLE_SIZE as f32,
        }
    }

    /// T(μ), linearly interpolated.
    fn transmittance(&self, mu: f32) -> f32 {
        let x = mu.clamp(0.0, 1.0) * (TABLE_SIZE - 1) as f32;
        let index = (x as usize).min(TABLE_SIZE - 2);
        let t = x - index as f32;
        self.transmittance[index] * (1.0 - t) + self.transmittance[index + 1] * t
    }
}

/// The fractions of light arriving along `wo` that a rough interface of
/// relative index `eta` reflects and transmits without being masked
/// (single scattering), integrated over the visible normals' sample space
/// by the midpoint rule: E[F · G1(wᵣ)] and E[(1 − F) · G1(wₜ)].
fn interface_albedo(distribution: &Ggx, wo: Vec3, eta: f32) -> (f32, f32) {
    let (mut reflected, mut transmitted) = (0.0f64, 0.0f64);
    for i in 0..QUADRATURE {
        for j in 0..QUADRATURE {
            let u = (
                (i as f32 + 0.5) / QUADRATURE as f32,
                (j as f32 + 0.5) / QUADRATURE as f32,
            );
            let m = distribution.sample_visible(wo, u);
            let interface = fresnel(wo.dot(m), eta);
            let wr = 2.0 * wo.dot(m) * m - wo;
            reflected += f64::from(interface.reflectance * distribution.smith_g1(wr, m));
            if interface.reflectance < 1.0 {
                let wt = m * (wo.dot(m) * interface.eta_ti + interface.cos_transmitted) - wo * interface.eta_ti;
                transmitted += f64::from((1.0 - interface.reflectance) * distribution.smith_g1(wt, m));
            }
        }
    }
    let count = (QUADRATURE * QUADRATURE) as f64;
    ((reflected / count) as f32, (transmitted / count) as f32)
}

/// A rough plastic.
#[derive(Debug, Clone, Copy)]
pub struct RoughPlastic<'t> {
    /// The diffuse base's reflectance R.
    pub diffuse: Vec3,
    /// The coating's index η.
    pub eta: f32,
    /// The coating's microfacets.
    pub distribution: Ggx,
    /// The coating's tables (for this α and η).
    pub tables: &'t CoatingTables,
}

impl RoughPlastic<'_> {
    /// The probabilities of sampling the coating and the base from `wo`.
    fn probabilities(&self, cos_o: f32) -> (f32, f32) {
        let t_o = self.tables.transmittance(cos_o);
        let mean = (self.diffuse.x + self.diffuse.y + self.diffuse.z) / 3.0;
        let weight = 1.0 / (mean + 1.0);
        let coating = (1.0 - t_o) * weight;
        let base = t_o * (1.0 - weight);
        let coating = coating / (coating + base);
        (coating, 1.0 - coating)
    }

    /// f · cos θᵢ.
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Vec3::ZERO;
        }
        let m = (wo + wi).normalize();
        let d = self.distribution.eval(m);
        let g = self.distribution.smith_g(wo, wi, m);
        let f = fresnel(wo.dot(m), self.eta).reflectance;
        let coating = f * d * g / (4.0 * wo.z);
        let (t_o, t_i) = (self.tables.transmittance(wo.z), self.tables.transmittance(wi.z));
        let base = self.diffuse / (1.0 - self.tables.internal_reflectance)
            * (t_o * t_i / (self.eta * self.eta) * warp::cosine_hemisphere_pdf(wi));
        base + Vec3::splat(coating)
    }

    /// The density of [`RoughPlastic::sample`].
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let m = (wo + wi).normalize();
        let (coating, base) = self.probabilities(wo.z);
        let coating_pdf = self.distribution.eval(m) * self.distribution.smith_g1(wo, m) / (4.0 * wo.z);
        coating * coating_pdf + base * warp::cosine_hemisphere_pdf(wi)
    }

    /// The coating's reflection or the base's diffuse scattering.
    pub fn sample(&self, wo: Vec3, u: f32, u2: (f32, f32)) -> Option<LobeSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let (coating, _) = self.probabilities(wo.z);
        let wi = if u < coating {
            let m = self.distribution.sample_visible(wo, u2);
            2.0 * wo.dot(m) * m - wo
        } else {
            warp::cosine_hemisphere(u2)
        };
        if wi.z <= 0.0 {
            return None;
        }
        let pdf = self.pdf(wo, wi);
        if pdf <= 0.0 {
            return None;
        }
        Some(LobeSample {
            wi,
            weight: self.eval(wo, wi) / pdf,
            pdf,
            delta: false,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_nearly_smooth_coating_transmits_what_fresnel_does_not_reflect() {
        let tables = CoatingTables::new(0.001, 1.5);
        for mu in [0.2f32, 0.5, 0.9, 1.0] {
            let expected = 1.0 - fresnel(mu, 1.5).reflectance;
            assert!(
                (tables.transmittance(mu) - expected).abs() < 0.01,
                "{mu}: {}",
                tables.transmittance(mu)
            );
        }
        // Seen from inside the coating reflects the smooth interface's internal diffuse reflectance.
        let smooth = super::super::fresnel::diffuse_reflectance(1.0 / 1.5);
        assert!(
            (tables.internal_reflectance - smooth).abs() < 0.03,
            "{}",
            tables.internal_reflectance
        );
    }

    #[test]
    fn rougher_coatings_transmit_less_at_grazing_angles() {
        let rough = CoatingTables::new(0.8, 1.5);
        let smooth = CoatingTables::new(0.05, 1.5);
        assert!(rough.transmittance(0.1) < smooth.transmittance(0.1) + 0.05);
        assert!(rough.transmittance(1.0) > 0.5);
    }
}
