//! Path mode (docs/format.md, "Path mode"): a physically based path tracer beside the
//! classic renderer, pbrt-v4's `PathIntegrator` in shape — next-event
//! estimation with multiple importance sampling of lights and BSDFs
//! (power heuristic), Russian roulette after three bounces — over the
//! same prepared scene, kernel and schedulers as classic mode.
//!
//! - [`sampler`]: the random numbers, a pure function of (pixel, sample, dimension).
//! - [`bsdf`]: the scattering models of every material, one file per lobe.
//! - [`lights`]: point and sphere lights, emissive objects and the sky.
//! - [`surface`]: a hit with both normals, its color, emission and BSDF.
//! - [`integrator`]: the random walk, pixel sample by pixel sample.

pub mod bsdf;
pub mod integrator;
pub mod lights;
pub mod sampler;
mod scene;
pub mod surface;

pub use scene::PathScene;
