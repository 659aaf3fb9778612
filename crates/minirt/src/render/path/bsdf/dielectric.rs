//! Smooth glass: Mitsuba 3's `dielectric` — Fresnel reflection and Snell
//! refraction at an interface of relative index η (inside over outside),
//! each chosen with its Fresnel probability. The transmitted part is
//! colored by `specular_transmittance` c and, as radiance crosses the
//! interface, scaled by (ηᵢ/ηₜ)² (radiance is compressed entering glass).

use super::fresnel::fresnel;
use super::LobeSample;
use glam::Vec3;

/// A smooth dielectric interface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dielectric {
    /// η = interior index / exterior index (the exterior is 1).
    pub eta: f32,
    /// The transmitted fraction's color c.
    pub transmittance: Vec3,
}

impl Dielectric {
    /// Reflection or refraction of `wo`, whose `cos_incident` is its cosine
    /// with the outward normal (positive outside, negative inside; the
    /// caller tells the side by the geometric normal).
    pub fn sample(&self, wo: Vec3, cos_incident: f32, u: f32) -> Option<LobeSample> {
        let interface = fresnel(cos_incident, self.eta);
        if u < interface.reflectance {
            return Some(LobeSample {
                wi: Vec3::new(-wo.x, -wo.y, wo.z),
                weight: Vec3::ONE,
                pdf: interface.reflectance,
                delta: true,
                eta: 1.0,
            });
        }
        let eta_ti = interface.eta_ti;
        Some(LobeSample {
            wi: Vec3::new(-eta_ti * wo.x, -eta_ti * wo.y, interface.cos_transmitted),
            weight: self.transmittance * (eta_ti * eta_ti),
            pdf: 1.0 - interface.reflectance,
            delta: true,
            eta: interface.eta_it,
        })
    }
}
