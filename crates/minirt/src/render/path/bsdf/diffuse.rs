//! Lambertian reflection: Mitsuba 3's `diffuse` (reflectance R, f = R/π),
//! sampled by the cosine-weighted hemisphere.

use super::LobeSample;
use crate::geometry::warp;
use glam::Vec3;
use std::f32::consts::FRAC_1_PI;

/// An ideal diffuse reflector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diffuse {
    /// The fraction reflected, per channel.
    pub reflectance: Vec3,
}

impl Diffuse {
    /// f · cos θᵢ for `wo`, `wi` both above the surface.
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Vec3::ZERO;
        }
        self.reflectance * (FRAC_1_PI * wi.z)
    }

    /// The density of [`Diffuse::sample`].
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 {
            return 0.0;
        }
        warp::cosine_hemisphere_pdf(wi)
    }

    /// A cosine-weighted direction; its weight is the reflectance.
    pub fn sample(&self, wo: Vec3, u: (f32, f32)) -> Option<LobeSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let wi = warp::cosine_hemisphere(u);
        let pdf = warp::cosine_hemisphere_pdf(wi);
        (pdf > 0.0).then_some(LobeSample {
            wi,
            weight: self.reflectance,
            pdf,
            delta: false,
            eta: 1.0,
        })
    }
}
