//! The lights of path mode (docs/format.md, "Path mode"), built once in prepare: every
//! point light, sphere light and emissive object, and the sky. Each
//! answers `sample` — from a point, a direction towards it, the radiance
//! arriving and the density of having chosen that direction (solid angle,
//! the light's selection included) — and its density can be asked again
//! for a direction a BSDF sampled ([`PathLights::sphere_pdf`],
//! [`PathLights::surface_pdf`], [`PathLights::sky_pdf`]), which multiple
//! importance sampling needs. Lights are chosen uniformly (Mitsuba's rule).
//!
//! - Point light: radiant intensity I = π · ratio · rgb · D², D the
//!   distance to the centre of the scene's bounds; radiance I / d² at d.
//! - Sphere light: uniform radiance I / (π r²) from its outside, sampled
//!   by the cone it fills seen from outside (uniform by area from inside).
//!   The spheres are not in the scene's accelerator (classic mode does not
//!   see them): [`PathLights::nearest_sphere`] finds them for path rays.
//! - Emissive object (a `mat` with emission): e · rgb from the side its
//!   outward normal faces; spheres sampled by their cone, other bounded
//!   shapes by area ([`AreaSampler`]); planes are found by BSDF rays only.
//! - Sky: the ambient line's ratio · rgb from every direction, sampled
//!   uniformly over the sphere.

use crate::geometry::{warp, AreaSampler, Ray, Shape, Sphere};
use glam::Vec3;
use std::f32::consts::PI;

/// One light of path mode.
#[derive(Debug, Clone)]
enum PathLight {
    /// A point light of radiant intensity `intensity`.
    Point { position: Vec3, intensity: Vec3 },
    /// A sphere light (`is_light`) or an emissive sphere object.
    Sphere {
        sphere: Sphere,
        radiance: Vec3,
        is_light: bool,
    },
    /// Any other emissive bounded object.
    Surface { sampler: AreaSampler, radiance: Vec3 },
    /// The sky.
    Sky { radiance: Vec3 },
}

/// A direction towards a light, from a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    /// Unit direction towards the light.
    pub direction: Vec3,
    /// The point of the light the direction reaches (where a shadow ray ends;
    /// far along `direction` for the sky).
    pub point: Vec3,
    /// Distance to `point` (infinite for the sky).
    pub distance: f32,
    /// Radiance arriving when nothing is in between (for a point light,
    /// the irradiance it gives facing it: I / d²).
    pub radiance: Vec3,
    /// The density of this direction, the light's selection included (for
    /// a point light, the selection probability alone).
    pub pdf: f32,
    /// True for a point light (no density: only light sampling finds it).
    pub delta: bool,
    /// The sphere light sampled, which shadow rays must not count as a blocker.
    pub sphere_light: Option<usize>,
}

/// Where a path ray meets a sphere light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereLightHit {
    /// The point met.
    pub point: Vec3,
    /// The sphere's outward normal there.
    pub normal: Vec3,
    /// The light's radiance.
    pub radiance: Vec3,
    /// The light's index (for [`PathLights::sphere_pdf`]).
    pub index: usize,
}

/// Every light of a prepared scene, for path mode.
#[derive(Debug, Clone, Default)]
pub struct PathLights {
    lights: Vec<PathLight>,
    /// The sphere lights (not emissive spheres): geometry, radiance and
    /// their index in `lights`.
    spheres: Vec<(Sphere, Vec3, usize)>,
    /// For each object, its index in `lights` when it is emissive and sampled.
    object_light: Vec<Option<usize>>,
    /// The sky's radiance.
    sky: Vec3,
}

/// A light's radiant intensity from its `L` line's intensity × color
/// (`power`) and its distance `d` to the centre of the scene: π · power · d².
pub fn intensity(power: Vec3, d: f32) -> Vec3 {
    let d = if d < 1e-6 { 1.0 } else { d };
    power * (PI * d * d)
}

impl PathLights {
    /// The lights: `lights` as (position, intensity × color, radius) of the
    /// `L` lines, `center` the centre of the scene's bounds, `emitters` as
    /// (object index, its shape, its emitted radiance) of the emissive
    /// objects, `sky` the ambient radiance, and `objects` the number of objects.
    pub fn new(
        lights: impl IntoIterator<Item = (Vec3, Vec3, f32)>,
        center: Vec3,
        emitters: impl IntoIterator<Item = (usize, Shape, Vec3)>,
        sky: Vec3,
        objects: usize,
    ) -> PathLights {
        let mut all = PathLights {
            object_light: vec![None; objects],
            sky,
            ..PathLights::default()
        };
        for (position, power, radius) in lights {
            let intensity = intensity(power, (position - center).length());
            if radius > 0.0 {
                let radiance = intensity / (PI * radius * radius);
                let sphere = Sphere::new(position, radius);
                all.spheres.push((sphere, radiance, all.lights.len()));
                all.lights.push(PathLight::Sphere {
                    sphere,
                    radiance,
                    is_light: true,
                });
            } else {
                all.lights.push(PathLight::Point { position, intensity });
            }
        }
        for (object, shape, radiance) in emitters {
            let light = match &shape {
                Shape::Sphere(sphere) => Some(PathLight::Sphere {
                    sphere: *sphere,
                    radiance,
                    is_light: false,
                }),
                other => AreaSampler::new(other).map(|sampler| PathLight::Surface { sampler, radiance }),
            };
            if let (Some(light), Some(slot)) = (light, all.object_light.get_mut(object)) {
                *slot = Some(all.lights.len());
                all.lights.push(light);
            }
        }
        if sky.max_element() > 0.0 {
            all.lights.push(PathLight::Sky { radiance: sky });
        }
        all
    }

    /// True when there is nothing to sample.
    pub fn is_empty(&self) -> bool {
        self.lights.is_empty()
    }

    /// The radiance of the sky.
    pub fn sky(&self) -> Vec3 {
        self.sky
    }

    /// The probability of choosing any one light.
    fn selection(&self) -> f32 {
        1.0 / self.lights.len().max(1) as f32
    }

    /// A light chosen by `pick`, and a direction towards it from
    /// `reference` chosen by `u`; `None` when the chosen light sends
    /// nothing there (behind an emitter, inside a sphere light).
    pub fn sample(&self, reference: Vec3, pick: f32, u: (f32, f32)) -> Option<LightSample> {
        let scaled = pick * self.lights.len() as f32;
        let index = (scaled as usize).min(self.lights.len().checked_sub(1)?);
        // What is left of `pick` once the light is chosen is uniform again.
        let rest = (scaled - index as f32).clamp(0.0, 1.0 - f32::EPSILON);
        let selection = self.selection();
        let sample = match &self.lights[index] {
            PathLight::Point { position, intensity } => {
                let to_light = *position - reference;
                let distance_squared = to_light.length_squared();
                if distance_squared <= 0.0 {
                    return None;
                }
                let distance = distance_squared.sqrt();
                LightSample {
                    direction: to_light / distance,
                    point: *position,
                    distance,
                    radiance: *intensity / distance_squared,
                    pdf: selection,
                    delta: true,
                    sphere_light: None,
                }
            }
            PathLight::Sphere {
                sphere,
                radiance,
                is_light,
            } => {
                let (direction, point, pdf) = sample_sphere(sphere, reference, u)?;
                LightSample {
                    direction,
                    point,
                    distance: (point - reference).length(),
                    radiance: *radiance,
                    pdf: pdf * selection,
                    delta: false,
                    sphere_light: is_light.then_some(index),
                }
            }
            PathLight::Surface { sampler, radiance } => {
                let area = sampler.sample(rest, u);
                let to_light = area.point - reference;
                let distance_squared = to_light.length_squared();
                let distance = distance_squared.sqrt();
                if distance <= 0.0 {
                    return None;
                }
                let direction = to_light / distance;
                let cosine = -area.normal.dot(direction);
                if cosine <= 0.0 {
                    return None;
                }
                LightSample {
                    direction,
                    point: area.point,
                    distance,
                    radiance: *radiance,
                    pdf: distance_squared / (cosine * sampler.area()) * selection,
                    delta: false,
                    sphere_light: None,
                }
            }
            PathLight::Sky { radiance } => {
                let direction = warp::uniform_sphere(u);
                LightSample {
                    direction,
                    point: reference + direction * 1e30,
                    distance: f32::INFINITY,
                    radiance: *radiance,
                    pdf: warp::UNIFORM_SPHERE_PDF * selection,
                    delta: false,
                    sphere_light: None,
                }
            }
        };
        (sample.pdf > 0.0 && sample.pdf.is_finite()).then_some(sample)
    }

    /// The nearest sphere light `ray` meets before `t_max`.
    pub fn nearest_sphere(&self, ray: &Ray, t_max: f32) -> Option<SphereLightHit> {
        let mut nearest: Option<(f32, &(Sphere, Vec3, usize))> = None;
        for light in &self.spheres {
            let limit = nearest.map_or(t_max, |(t, _)| t);
            if let Some(t) = light.0.intersect(ray, 0.0, limit) {
                nearest = Some((t, light));
            }
        }
        let (t, &(sphere, radiance, index)) = nearest?;
        let point = ray.at(t);
        Some(SphereLightHit {
            point,
            normal: (point - sphere.center) / sphere.radius,
            radiance,
            index,
        })
    }

    /// True when a sphere light other than `except` lies on `ray` before `t_max`.
    pub fn sphere_blocks(&self, ray: &Ray, t_max: f32, except: Option<usize>) -> bool {
        self.spheres
            .iter()
            .any(|&(sphere, _, index)| Some(index) != except && sphere.intersect(ray, 0.0, t_max).is_some())
    }

    /// The density (solid angle, selection included) with which sampling
    /// light `index`, a sphere, from `reference` gives a direction that
    /// reaches it at `point`.
    pub fn sphere_pdf(&self, index: usize, reference: Vec3, point: Vec3) -> f32 {
        match self.lights.get(index) {
            Some(PathLight::Sphere { sphere, .. }) => sphere_pdf(sphere, reference, point) * self.selection(),
            _ => 0.0,
        }
    }

    /// The density with which light sampling from `reference` gives the
    /// direction that reaches object `object` at `point` (outward normal
    /// `normal`); 0 for an object that is not sampled.
    pub fn surface_pdf(&self, object: usize, reference: Vec3, point: Vec3, normal: Vec3) -> f32 {
        let Some(Some(index)) = self.object_light.get(object) else {
            return 0.0;
        };
        match &self.lights[*index] {
            PathLight::Sphere { sphere, .. } => sphere_pdf(sphere, reference, point) * self.selection(),
            PathLight::Surface { sampler, .. } => {
                let to_light = point - reference;
                let distance_squared = to_light.length_squared();
                let cosine = normal.dot(to_light).abs() / distance_squared.sqrt();
                if cosine <= 0.0 {
                    return 0.0;
                }
                distance_squared / (cosine * sampler.area()) * self.selection()
            }
            _ => 0.0,
        }
    }

    /// The density with which light sampling gives a direction to the sky.
    pub fn sky_pdf(&self) -> f32 {
        if self.sky.max_element() > 0.0 {
            warp::UNIFORM_SPHERE_PDF * self.selection()
        } else {
            0.0
        }
    }
}

/// A direction from `reference` to `sphere` (uniform in the cone it fills
/// seen from outside; uniform by area seen from inside), the point it
/// reaches, and the density in solid angle.
fn sample_sphere(sphere: &Sphere, reference: Vec3, u: (f32, f32)) -> Option<(Vec3, Vec3, f32)> {
    let to_center = sphere.center - reference;
    let distance_squared = to_center.length_squared();
    let radius_squared = sphere.radius * sphere.radius;
    if distance_squared <= radius_squared * 1.000_01 {
        // Inside (or on): a point uniform on the sphere, seen from inside.
        let normal = warp::uniform_sphere(u);
        let point = sphere.center + normal * sphere.radius;
        let to_point = point - reference;
        let distance_squared = to_point.length_squared();
        let distance = distance_squared.sqrt();
        if distance <= 0.0 {
            return None;
        }
        let direction = to_point / distance;
        let cosine = normal.dot(direction).abs();
        if cosine <= 0.0 {
            return None;
        }
        let area = 4.0 * PI * radius_squared;
        return Some((direction, point, distance_squared / (cosine * area)));
    }
    let distance = distance_squared.sqrt();
    let axis = to_center / distance;
    let cos_max = (1.0 - radius_squared / distance_squared).max(0.0).sqrt();
    let local = warp::uniform_cone(u, cos_max);
    let (tangent, bitangent) = crate::geometry::tangent_frame(axis);
    let direction = (tangent * local.x + bitangent * local.y + axis * local.z).normalize();
    let along = direction.dot(to_center);
    let across_squared = (distance_squared - along * along).max(0.0);
    let t = along - (radius_squared - across_squared).max(0.0).sqrt();
    Some((
        direction,
        reference + direction * t.max(0.0),
        warp::uniform_cone_pdf(cos_max),
    ))
}

/// The density of [`sample_sphere`] for the direction reaching `point`.
fn sphere_pdf(sphere: &Sphere, reference: Vec3, point: Vec3) -> f32 {
    let to_center = sphere.center - reference;
    let distance_squared = to_center.length_squared();
    let radius_squared = sphere.radius * sphere.radius;
    if distance_squared <= radius_squared * 1.000_01 {
        let to_point = point - reference;
        let d2 = to_point.length_squared();
        let normal = (point - sphere.center) / sphere.radius;
        let cosine = normal.dot(to_point).abs() / d2.sqrt();
        if cosine <= 0.0 {
            return 0.0;
        }
        return d2 / (cosine * 4.0 * PI * radius_squared);
    }
    let cos_max = (1.0 - radius_squared / distance_squared).max(0.0).sqrt();
    warp::uniform_cone_pdf(cos_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_light_at_the_scene_s_centre_distance_keeps_the_classic_exposure() {
        // I = π · power · D²: at distance D, facing, the irradiance is π · power,
        // so a white diffuse surface (ρ/π) reflects power, as classic mode shows.
        let lights = PathLights::new(
            [(Vec3::new(0.0, 4.0, 0.0), Vec3::splat(0.6), 0.0)],
            Vec3::ZERO,
            [],
            Vec3::ZERO,
            0,
        );
        let sample = lights.sample(Vec3::ZERO, 0.3, (0.5, 0.5)).expect("a point light");
        assert!(sample.delta);
        assert!((sample.radiance - Vec3::splat(PI * 0.6)).abs().max_element() < 1e-5);
        assert_eq!(sample.direction, Vec3::Y);
    }

    #[test]
    fn sphere_light_samples_reach_the_sphere_with_the_density_they_report() {
        let lights = PathLights::new(
            [(Vec3::new(0.0, 5.0, 0.0), Vec3::ONE, 1.0)],
            Vec3::ZERO,
            [],
            Vec3::ZERO,
            0,
        );
        for i in 0..50 {
            let u = ((i % 7) as f32 / 7.0 + 0.05, (i / 7) as f32 / 8.0 + 0.02);
            let sample = lights.sample(Vec3::ZERO, 0.5, u).expect("visible");
            assert!(((sample.point - Vec3::new(0.0, 5.0, 0.0)).length() - 1.0).abs() < 1e-3);
            assert!((lights.sphere_pdf(0, Vec3::ZERO, sample.point) - sample.pdf).abs() < 1e-4);
            assert_eq!(sample.sphere_light, Some(0));
        }
        // The cone's density: 1 / (2π (1 − cos θmax)), cos θmax = √(1 − 1/25).
        let cos_max = (1.0f32 - 1.0 / 25.0).sqrt();
        let expected = 1.0 / (2.0 * PI * (1.0 - cos_max));
        assert!((lights.sphere_pdf(0, Vec3::ZERO, Vec3::new(0.0, 4.0, 0.0)) - expected).abs() < 1e-2);
    }

    #[test]
    fn emitters_only_shine_from_their_front() {
        let square = Shape::Square(crate::geometry::Square::new(Vec3::new(0.0, 2.0, 0.0), Vec3::NEG_Y, 1.0));
        let lights = PathLights::new([], Vec3::ZERO, [(0, square, Vec3::ONE)], Vec3::ZERO, 1);
        assert!(
            lights.sample(Vec3::ZERO, 0.2, (0.3, 0.6)).is_some(),
            "below, facing the light"
        );
        assert!(
            lights.sample(Vec3::new(0.0, 4.0, 0.0), 0.2, (0.3, 0.6)).is_none(),
            "above, behind it"
        );
        let sample = lights.sample(Vec3::ZERO, 0.2, (0.3, 0.6)).unwrap();
        let pdf = lights.surface_pdf(0, Vec3::ZERO, sample.point, Vec3::NEG_Y);
        assert!((pdf - sample.pdf).abs() < 1e-4 * pdf, "{pdf} vs {}", sample.pdf);
    }

    #[test]
    fn lights_are_chosen_uniformly() {
        let lights = PathLights::new(
            [(Vec3::Y * 3.0, Vec3::ONE, 0.0), (Vec3::X * 3.0, Vec3::ONE, 0.0)],
            Vec3::ZERO,
            [],
            Vec3::splat(0.2),
            0,
        );
        assert_eq!(lights.sample(Vec3::ZERO, 0.1, (0.5, 0.5)).unwrap().direction, Vec3::Y);
        assert_eq!(lights.sample(Vec3::ZERO, 0.5, (0.5, 0.5)).unwrap().direction, Vec3::X);
        let sky = lights.sample(Vec3::ZERO, 0.9, (0.5, 0.5)).unwrap();
        assert!(sky.distance.is_infinite());
        assert!((sky.pdf - lights.sky_pdf()).abs() < 1e-9);
        assert!((lights.sky_pdf() - 1.0 / (4.0 * PI) / 3.0).abs() < 1e-7);
    }
}
