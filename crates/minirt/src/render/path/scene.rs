//! What path mode adds to a prepared scene: its lights (with the
//! emissive objects and the sky) and the coating tables of rough plastics,
//! built once in prepare beside the classic data.

use super::bsdf::CoatingTables;
use super::lights::PathLights;
use crate::geometry::Shape;
use crate::render::prepared::{Scattering, SurfaceLook};
use crate::scene::{scene_bounds, Scene};
use glam::Vec3;
use std::collections::HashMap;

/// The path mode's share of a prepared scene.
#[derive(Debug, Clone, Default)]
pub struct PathScene {
    /// Every light.
    pub(crate) lights: PathLights,
    /// One table per distinct (α, η) of the rough plastics.
    coatings: Vec<CoatingTables>,
    /// For each object, its coating table.
    coating_of: Vec<Option<u32>>,
}

impl PathScene {
    /// The path data of `scene`, whose objects have `shapes` and `looks`.
    pub fn new(scene: &Scene, shapes: &[Shape], looks: &[SurfaceLook]) -> PathScene {
        let center = scene_bounds(scene).map_or(scene.camera().position, |bounds| bounds.center());
        let lights = scene.lights.iter().map(|light| {
            (
                light.position.as_vec3(),
                light.color.to_unit() * light.intensity as f32,
                light.radius as f32,
            )
        });
        let emitters = looks
            .iter()
            .zip(shapes)
            .enumerate()
            .filter(|(_, (look, _))| look.emission.max_element() > 0.0)
            .map(|(index, (look, shape))| (index, shape.clone(), look.emission));
        let sky = scene.ambient.color.to_unit() * scene.ambient.ratio as f32;
        let lights = PathLights::new(lights, center.as_vec3(), emitters, sky, looks.len());
        let mut coatings = Vec::new();
        let mut known: HashMap<(u32, u32), u32> = HashMap::new();
        let coating_of = looks
            .iter()
            .map(|look| match look.scattering {
                Scattering::Physical {
                    metallic,
                    roughness,
                    ior,
                    transmission,
                } if roughness > 0.0 && metallic < 1.0 && transmission < 1.0 => {
                    let alpha = roughness * roughness;
                    let key = (alpha.to_bits(), ior.to_bits());
                    let index = *known.entry(key).or_insert_with(|| {
                        coatings.push(CoatingTables::new(alpha, ior));
                        (coatings.len() - 1) as u32
                    });
                    Some(index)
                }
                _ => None,
            })
            .collect();
        PathScene {
            lights,
            coatings,
            coating_of,
        }
    }

    /// The coating table of object `object`, if it is a rough plastic.
    pub fn coating(&self, object: usize) -> Option<&CoatingTables> {
        let index = (*self.coating_of.get(object)?)?;
        self.coatings.get(index as usize)
    }

    /// The sky's radiance.
    pub fn sky(&self) -> Vec3 {
        self.lights.sky()
    }
}
