//! The path integrator: the radiance arriving along a camera ray, by a
//! random walk through the scene (pbrt-v4's `PathIntegrator`, Mitsuba 3's
//! `path` in expectation).
//!
//! At every surface the path meets it adds the light the surface emits
//! (weighted by multiple importance sampling against light sampling when
//! the previous bounce could have found it by light sampling), then, while
//! bounces remain, the light of one light sample (next-event estimation,
//! weighted against BSDF sampling; power heuristic), then continues in a
//! direction its BSDF samples. A path that leaves the scene sees the sky.
//! `bounces` counts the scattering events after the first hit: 0 is direct
//! light only (Mitsuba's `max_depth` = bounces + 2). After three bounces
//! Russian roulette ends paths whose throughput has become small (it
//! changes noise, not the expected picture). A sample whose value is not
//! finite counts as black.

use super::sampler::PathSampler;
use super::surface::PathSurface;
use crate::geometry::{shadow_ray_limit, Ray};
use crate::render::camera::CameraBasis;
use crate::render::context::TraceContext;
use crate::render::prepared::PreparedScene;
use crate::render::settings::RenderSettings;
use glam::Vec3;

/// Bounces after which Russian roulette may end a path.
const ROULETTE_AFTER: u32 = 3;

/// The lowest survival probability Russian roulette uses.
const MIN_SURVIVAL: f32 = 0.05;

/// The power heuristic's weight of a strategy of density `chosen` against
/// one of density `other`.
fn power_heuristic(chosen: f32, other: f32) -> f32 {
    let (a, b) = (chosen * chosen, other * other);
    if a + b <= 0.0 || !a.is_finite() {
        return if a.is_finite() { 0.0 } else { 1.0 };
    }
    a / (a + b)
}

/// The radiance of sample `index` of pixel (`x`, `y`): the camera ray
/// through a uniform point of the pixel (and of the lens), then the path.
pub fn pixel_sample(
    scene: &PreparedScene,
    settings: &RenderSettings,
    x: u32,
    y: u32,
    index: u32,
    context: &mut TraceContext,
) -> Vec3 {
    let mut sampler = PathSampler::new(x, y, index);
    let (dx, dy) = sampler.get_2d();
    let lens = sampler.get_2d();
    let ray = camera_ray(&scene.camera, settings, x as f32 + dx, y as f32 + dy, lens);
    let value = radiance(scene, ray, settings.bounces, &mut sampler, context);
    if value.is_finite() {
        value
    } else {
        Vec3::ZERO
    }
}

/// The camera ray through image point (`px`, `py`), through the lens at `lens`.
fn camera_ray(camera: &CameraBasis, settings: &RenderSettings, px: f32, py: f32, lens: (f32, f32)) -> Ray {
    camera.ray_through_lens(px, py, settings.width, settings.height, lens)
}

/// What the previous bounce knows for weighting what the path finds next.
struct Bounce {
    /// Where the path left from.
    point: Vec3,
    /// The BSDF's density of the direction taken.
    pdf: f32,
}

/// The radiance arriving along `ray`.
pub fn radiance(
    scene: &PreparedScene,
    mut ray: Ray,
    bounces: u32,
    sampler: &mut PathSampler,
    context: &mut TraceContext,
) -> Vec3 {
    let path = &scene.path;
    let lights = &path.lights;
    let mut total = Vec3::ZERO;
    let mut throughput = Vec3::ONE;
    let mut eta_scale = 1.0f32;
    // None after the camera and after a mirror or smooth refraction: what
    // the path finds then can only be found by it, so it counts whole.
    let mut previous: Option<Bounce> = None;
    for depth in 0..=bounces + 1 {
        let hit = scene.accelerator.nearest(&ray, f32::INFINITY);
        let scene_distance = hit.map_or(f32::INFINITY, |hit| hit.t);
        if let Some(light) = lights.nearest_sphere(&ray, scene_distance) {
            // A sphere light: it emits from its outside and reflects nothing.
            if light.normal.dot(ray.direction) < 0.0 {
                let weight = previous.as_ref().map_or(1.0, |bounce| {
                    power_heuristic(bounce.pdf, lights.sphere_pdf(light.index, bounce.point, light.point))
                });
                total += throughput * light.radiance * weight;
            }
            break;
        }
        let Some(hit) = hit else {
            let sky = path.sky();
            if sky.max_element() > 0.0 {
                let weight = previous
                    .as_ref()
                    .map_or(1.0, |bounce| power_heuristic(bounce.pdf, lights.sky_pdf()));
                total += throughput * sky * weight;
            }
            break;
        };
        let Some(surface) = PathSurface::new(scene, &ray, hit) else {
            break;
        };
        if let Some(emitted) = surface.emitted() {
            let weight = previous.as_ref().map_or(1.0, |bounce| {
                let light_pdf = lights.surface_pdf(surface.object, bounce.point, surface.point, surface.normal);
                power_heuristic(bounce.pdf, light_pdf)
            });
            total += throughput * emitted * weight;
        }
        if depth > bounces {
            break;
        }
        let bsdf = surface.bsdf(path);
        let wo = -ray.direction;
        // Next-event estimation: one light, one direction towards it.
        let (pick, u) = (sampler.get_1d(), sampler.get_2d());
        if bsdf.has_density() && !lights.is_empty() {
            if let Some(light) = lights.sample(surface.point, pick, u) {
                let (value, bsdf_pdf) = bsdf.eval_pdf(wo, light.direction);
                if value.max_element() > 0.0 {
                    let origin = surface.spawn(light.direction);
                    let to_light = light.point - origin;
                    let distance = if light.distance.is_finite() {
                        shadow_ray_limit(to_light.length(), light.point)
                    } else {
                        f32::INFINITY
                    };
                    let shadow = Ray {
                        origin,
                        direction: if light.distance.is_finite() {
                            to_light.normalize_or(light.direction)
                        } else {
                            light.direction
                        },
                    };
                    context.stats.shadow_rays += 1;
                    let blocked = scene.accelerator.occluded(&shadow, distance)
                        || lights.sphere_blocks(&shadow, distance, light.sphere_light);
                    if !blocked {
                        let weight = if light.delta {
                            1.0
                        } else {
                            power_heuristic(light.pdf, bsdf_pdf)
                        };
                        total += throughput * value * light.radiance * (weight / light.pdf);
                    }
                }
            }
        }
        // Continue the path.
        let (pick, u, u2) = (sampler.get_1d(), sampler.get_1d(), sampler.get_2d());
        let Some(sample) = bsdf.sample(wo, pick, u, u2) else {
            break;
        };
        throughput *= sample.weight;
        if throughput.max_element() <= 0.0 {
            break;
        }
        if sample.wi.dot(surface.normal) * wo.dot(surface.normal) < 0.0 {
            eta_scale *= sample.eta * sample.eta;
        }
        previous = (!sample.delta).then_some(Bounce {
            point: surface.point,
            pdf: sample.pdf,
        });
        if depth >= ROULETTE_AFTER {
            let roulette = sampler.get_1d();
            let survival = (throughput * eta_scale).max_element();
            if survival < 1.0 {
                let survival = survival.max(MIN_SURVIVAL);
                if roulette >= survival {
                    break;
                }
                throughput /= survival;
            }
        }
        context.stats.reflection_rays += 1;
        ray = Ray {
            origin: surface.spawn(sample.wi),
            direction: sample.wi,
        };
    }
    total
}
