//! The BSDF of a hit in path mode: a weighted blend of at most three
//! lobes (docs/format.md, "Path mode"), each one of Mitsuba 3's plugins in a small file
//! of its own, in a local shading frame.
//!
//! - A `mat` of color c, metallic m, roughness ρ, ior η, transmission t
//!   blends glass (weight t: [`Dielectric`] or [`RoughDielectric`]), metal
//!   ((1 − t)·m: [`Conductor`] or [`RoughConductor`]) and plastic
//!   ((1 − t)·(1 − m): [`Plastic`] or [`RoughPlastic`]); rough when ρ > 0,
//!   with α = ρ².
//! - A classic material (`M`, `MA`, none) of color K, reflection r,
//!   diffuse kd, specular ks, shininess n blends a white mirror (r), a
//!   white glossy metal ((1 − r)·ks, α = √(2 / (n + 2))) and diffuse
//!   ((1 − r)·(1 − ks), reflectance kd·K).
//!
//! Every lobe answers `eval` (f · |cos θᵢ|), `pdf` and `sample`, in the
//! pbrt convention: `wo` points to the viewer, `wi` to the light. Opaque
//! lobes reflect on whichever side `wo` arrives (Mitsuba's `twosided`: the
//! frame is mirrored below the surface); glass tells entering from leaving
//! by the geometric normal. The blend is sampled by picking a lobe in
//! proportion to its weight; a non-delta direction then carries the value
//! and density of the whole blend, so multiple importance sampling sees
//! the blend's true density.

mod conductor;
mod dielectric;
mod diffuse;
pub mod fresnel;
pub mod microfacet;
mod plastic;
mod rough_dielectric;
mod rough_plastic;

pub use conductor::{Conductor, RoughConductor};
pub use dielectric::Dielectric;
pub use diffuse::Diffuse;
pub use plastic::Plastic;
pub use rough_dielectric::RoughDielectric;
pub use rough_plastic::{CoatingTables, RoughPlastic};

use crate::geometry::tangent_frame;
use glam::Vec3;

/// The most lobes a blend holds.
pub const MAX_LOBES: usize = 3;

/// A direction a lobe sampled, in its local frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LobeSample {
    /// The sampled direction (towards the light).
    pub wi: Vec3,
    /// f · |cos θᵢ| / pdf.
    pub weight: Vec3,
    /// Its density (solid angle; for a delta, the probability of choosing it).
    pub pdf: f32,
    /// True for a mirror or smooth refraction (no density anywhere else).
    pub delta: bool,
    /// The relative index crossed (ηₜ/ηᵢ; 1 for a reflection).
    pub eta: f32,
}

/// One scattering model of a blend.
#[derive(Debug, Clone, Copy)]
pub enum Lobe<'t> {
    /// Lambertian.
    Diffuse(Diffuse),
    /// A smooth mirror.
    Conductor(Conductor),
    /// Rough metal.
    RoughConductor(RoughConductor),
    /// Smooth glass.
    Dielectric(Dielectric),
    /// Rough glass.
    RoughDielectric(RoughDielectric),
    /// Smooth plastic.
    Plastic(Plastic),
    /// Rough plastic.
    RoughPlastic(RoughPlastic<'t>),
}

impl Lobe<'_> {
    /// Glass: it transmits and tells the sides apart.
    fn is_glass(&self) -> bool {
        matches!(self, Lobe::Dielectric(_) | Lobe::RoughDielectric(_))
    }

    /// True when the lobe never gives a non-delta direction.
    fn is_delta(&self) -> bool {
        matches!(self, Lobe::Conductor(_) | Lobe::Dielectric(_))
    }

    /// f · |cos θᵢ| and the density of sampling `wi`, of the non-delta part.
    fn eval_pdf(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        match self {
            Lobe::Diffuse(lobe) => (lobe.eval(wo, wi), lobe.pdf(wo, wi)),
            Lobe::RoughConductor(lobe) => lobe.eval_pdf(wo, wi),
            Lobe::RoughDielectric(lobe) => (lobe.eval(wo, wi), lobe.pdf(wo, wi)),
            Lobe::Plastic(lobe) => (lobe.eval(wo, wi), lobe.pdf(wo, wi)),
            Lobe::RoughPlastic(lobe) => (lobe.eval(wo, wi), lobe.pdf(wo, wi)),
            Lobe::Conductor(_) | Lobe::Dielectric(_) => (Vec3::ZERO, 0.0),
        }
    }

    fn sample(&self, wo: Vec3, u: f32, u2: (f32, f32)) -> Option<LobeSample> {
        match self {
            Lobe::Diffuse(lobe) => lobe.sample(wo, u2),
            Lobe::Conductor(lobe) => lobe.sample(wo),
            Lobe::RoughConductor(lobe) => lobe.sample(wo, u2),
            Lobe::Dielectric(lobe) => lobe.sample(wo, wo.z, u),
            Lobe::RoughDielectric(lobe) => lobe.sample(wo, u, u2),
            Lobe::Plastic(lobe) => lobe.sample(wo, u, u2),
            Lobe::RoughPlastic(lobe) => lobe.sample(wo, u, u2),
        }
    }
}

/// A direction the blend sampled, in world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BsdfSample {
    /// The new direction (unit, towards where the light comes from).
    pub wi: Vec3,
    /// f · |cos θᵢ| / pdf of the blend (for a delta, of its lobe).
    pub weight: Vec3,
    /// The blend's density in that direction (for a delta, the lobe's choice).
    pub pdf: f32,
    /// True for a mirror or smooth refraction.
    pub delta: bool,
    /// The relative index crossed.
    pub eta: f32,
}

/// The blend at one hit, with its frame.
#[derive(Debug, Clone)]
pub struct Bsdf<'t> {
    /// The shading frame: tangent, bitangent, normal (the shading normal
    /// turned to the side of the outward geometric normal).
    frame: [Vec3; 3],
    /// True when the viewer is on the side the outward geometric normal points to.
    outside: bool,
    lobes: [Option<(f32, Lobe<'t>)>; MAX_LOBES],
    /// The sum of the weights.
    total: f32,
}

impl<'t> Bsdf<'t> {
    /// The blend of `lobes` (weight, lobe; zero weights are dropped) around
    /// `normal` (unit, on the outward side), seen from the outside when `outside`.
    pub fn new(normal: Vec3, outside: bool, lobes: [Option<(f32, Lobe<'t>)>; MAX_LOBES]) -> Bsdf<'t> {
        let (tangent, bitangent) = tangent_frame(normal);
        let lobes = lobes.map(|lobe| lobe.filter(|(weight, _)| *weight > 0.0));
        let total = lobes.iter().flatten().map(|(weight, _)| weight).sum();
        Bsdf {
            frame: [tangent, bitangent, normal],
            outside,
            lobes,
            total,
        }
    }

    fn to_local(&self, v: Vec3) -> Vec3 {
        Vec3::new(v.dot(self.frame[0]), v.dot(self.frame[1]), v.dot(self.frame[2]))
    }

    fn to_world(&self, v: Vec3) -> Vec3 {
        self.frame[0] * v.x + self.frame[1] * v.y + self.frame[2] * v.z
    }

    /// `wo` in the local frame as `lobe` sees it: opaque lobes mirrored to
    /// the upper side, glass on the side the geometric normal says; and
    /// whether it was mirrored.
    fn seen_by(&self, lobe: &Lobe, wo: Vec3) -> (Vec3, bool) {
        let below = if lobe.is_glass() { !self.outside } else { wo.z < 0.0 };
        let z = if lobe.is_glass() {
            if self.outside {
                wo.z.abs()
            } else {
                -wo.z.abs()
            }
        } else {
            wo.z.abs()
        };
        (Vec3::new(wo.x, wo.y, z), below && !lobe.is_glass())
    }

    /// True when some lobe has a density (light sampling can help).
    pub fn has_density(&self) -> bool {
        self.lobes.iter().flatten().any(|(_, lobe)| !lobe.is_delta())
    }

    /// f · |cos θᵢ| of the blend for world directions `wo`, `wi` (its non-delta parts).
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        self.eval_pdf(wo, wi).0
    }

    /// The density of [`Bsdf::sample`] giving world direction `wi`.
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        self.eval_pdf(wo, wi).1
    }

    /// [`Bsdf::eval`] and [`Bsdf::pdf`] together, in one pass over the lobes.
    pub fn eval_pdf(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        if self.total <= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        let (wo, wi) = (self.to_local(wo), self.to_local(wi));
        let mut value = Vec3::ZERO;
        let mut density = 0.0;
        for (weight, lobe) in self.lobes.iter().flatten() {
            let (wo, mirrored) = self.seen_by(lobe, wo);
            let wi = if mirrored { Vec3::new(wi.x, wi.y, -wi.z) } else { wi };
            let (lobe_value, lobe_pdf) = lobe.eval_pdf(wo, wi);
            value += lobe_value * *weight;
            density += lobe_pdf * *weight;
        }
        (value, density / self.total)
    }

    /// A direction for world `wo`: `pick` chooses the lobe, `u` and `u2`
    /// are the lobe's numbers.
    pub fn sample(&self, wo_world: Vec3, pick: f32, u: f32, u2: (f32, f32)) -> Option<BsdfSample> {
        if self.total <= 0.0 {
            return None;
        }
        let mut target = pick * self.total;
        let mut chosen = None;
        for (weight, lobe) in self.lobes.iter().flatten() {
            chosen = Some((*weight, lobe));
            if target < *weight {
                break;
            }
            target -= weight;
        }
        let (weight, lobe) = chosen?;
        let wo = self.to_local(wo_world);
        let (seen, mirrored) = self.seen_by(lobe, wo);
        let sample = lobe.sample(seen, u, u2)?;
        let local = if mirrored {
            Vec3::new(sample.wi.x, sample.wi.y, -sample.wi.z)
        } else {
            sample.wi
        };
        let wi = self.to_world(local).normalize();
        if sample.delta {
            // weight / (weight / total) of the chosen lobe.
            return Some(BsdfSample {
                wi,
                weight: sample.weight * self.total,
                pdf: sample.pdf * weight / self.total,
                delta: true,
                eta: sample.eta,
            });
        }
        if self.lobes.iter().flatten().nth(1).is_none() {
            // One lobe: its own weight and density are the blend's.
            return Some(BsdfSample {
                wi,
                weight: sample.weight * (self.total / weight),
                pdf: sample.pdf * weight / self.total,
                delta: false,
                eta: sample.eta,
            });
        }
        let (value, pdf) = self.eval_pdf(wo_world, wi);
        if pdf <= 0.0 || !pdf.is_finite() {
            return None;
        }
        Some(BsdfSample {
            wi,
            weight: value / pdf,
            pdf,
            delta: false,
            eta: sample.eta,
        })
    }
}

#[cfg(test)]
mod tests;
