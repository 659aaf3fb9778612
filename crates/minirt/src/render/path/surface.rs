//! A hit as path mode sees it: where it is, both of its normals (the
//! outward geometric one, which tells inside from outside, and the
//! shading one — blended vertex normals, bump maps — turned to the same
//! side), its color, what it emits, and its BSDF; and where new rays
//! leave it, on the side they go to, from the point on the smooth surface
//! a mesh's vertex normals imply (the shadow terminator, for every light
//! and bounce).

use super::bsdf::microfacet::Ggx;
use super::bsdf::{Bsdf, Conductor, Dielectric, Diffuse, Lobe, Plastic, RoughConductor, RoughDielectric, RoughPlastic};
use super::PathScene;
use crate::geometry::{offset_origin, Hit, Ray};
use crate::render::prepared::{PreparedScene, Scattering, SurfaceLook};
use crate::render::shade::face_towards;
use glam::Vec3;

/// A surface point hit by a path.
#[derive(Debug, Clone)]
pub struct PathSurface<'a> {
    /// The hit point.
    pub point: Vec3,
    /// The unit outward geometric normal.
    pub normal: Vec3,
    /// True when the ray arrived from the side `normal` points to.
    pub outside: bool,
    /// The unit shading normal, on the side of `normal`.
    pub shading_normal: Vec3,
    /// The base color (texture, material or object color).
    pub color: Vec3,
    /// The index of the object hit.
    pub object: usize,
    /// Where rays leave from before the offset: `point`, or on a smooth
    /// mesh face the point on its smooth surface (per side).
    lifted: [Vec3; 2],
    look: &'a SurfaceLook,
}

impl<'a> PathSurface<'a> {
    /// The surface `ray` meets at `hit`.
    pub fn new(scene: &'a PreparedScene, ray: &Ray, hit: Hit) -> Option<PathSurface<'a>> {
        let shape = scene.accelerator.shapes().get(hit.shape as usize)?;
        let look = scene.looks.get(hit.shape as usize)?;
        let textured = look.texture.is_some() || look.bump.is_some();
        let (point, normal, surface) = if textured {
            let surface = shape.surface(ray, &hit);
            (surface.point, surface.normal, Some(surface))
        } else {
            let (point, normal) = shape.point_and_normal(ray, &hit);
            (point, normal, None)
        };
        let outside = normal.dot(ray.direction) < 0.0;
        let smooth = face_towards(shape.shading_normal(&hit, normal), normal);
        let shading_normal = match (look.bump, &surface) {
            (Some(bump), Some(surface)) => {
                // The bump helper tilts a normal facing the viewer; turn it back outward after.
                let facing = if outside { smooth } else { -smooth };
                let tilted = scene.texturing.bump(bump, surface, facing);
                if outside {
                    tilted
                } else {
                    -tilted
                }
            }
            _ => smooth,
        };
        let color = match (look.texture, &surface) {
            (Some(texture), Some(surface)) => scene.texturing.color(texture, surface),
            _ => look.color,
        };
        let lifted = [
            shape.smooth_point(&hit, point, normal),
            shape.smooth_point(&hit, point, -normal),
        ];
        Some(PathSurface {
            point,
            normal,
            outside,
            shading_normal,
            color,
            object: hit.shape as usize,
            lifted,
            look,
        })
    }

    /// The radiance it emits towards the viewer of `ray` (from its front only).
    pub fn emitted(&self) -> Option<Vec3> {
        (self.outside && self.look.emission.max_element() > 0.0).then_some(self.look.emission)
    }

    /// Where a ray in `direction` leaves the surface: offset to the side it goes to.
    pub fn spawn(&self, direction: Vec3) -> Vec3 {
        let (lifted, side) = if direction.dot(self.normal) >= 0.0 {
            (self.lifted[0], self.normal)
        } else {
            (self.lifted[1], -self.normal)
        };
        offset_origin(lifted, side)
    }

    /// The blend of lobes that scatters light here (docs/format.md, "Path mode").
    pub fn bsdf(&self, path: &'a PathScene) -> Bsdf<'a> {
        let color = self.color;
        let lobes = match self.look.scattering {
            Scattering::Classic {
                reflection,
                diffuse,
                specular,
                alpha,
            } => [
                Some((reflection, Lobe::Conductor(Conductor { reflectance: Vec3::ONE }))),
                Some((
                    (1.0 - reflection) * specular,
                    Lobe::RoughConductor(RoughConductor {
                        reflectance: Vec3::ONE,
                        distribution: Ggx::new(alpha),
                    }),
                )),
                Some((
                    (1.0 - reflection) * (1.0 - specular),
                    Lobe::Diffuse(Diffuse {
                        reflectance: color * diffuse,
                    }),
                )),
            ],
            Scattering::Physical {
                metallic,
                roughness,
                ior,
                transmission,
            } => {
                let alpha = roughness * roughness;
                // At ior 1 every microfacet lets light straight through:
                // rough glass is then the smooth interface (and has no
                // half vector for a straight refraction).
                let glass = if roughness > 0.0 && ior > 1.0 {
                    Lobe::RoughDielectric(RoughDielectric {
                        eta: ior,
                        transmittance: color,
                        distribution: Ggx::new(alpha),
                    })
                } else {
                    Lobe::Dielectric(Dielectric {
                        eta: ior,
                        transmittance: color,
                    })
                };
                let metal = if roughness > 0.0 {
                    Lobe::RoughConductor(RoughConductor {
                        reflectance: color,
                        distribution: Ggx::new(alpha),
                    })
                } else {
                    Lobe::Conductor(Conductor { reflectance: color })
                };
                let plastic = match path.coating(self.object) {
                    Some(tables) if roughness > 0.0 => Lobe::RoughPlastic(RoughPlastic {
                        diffuse: color,
                        eta: ior,
                        distribution: Ggx::new(alpha),
                        tables,
                    }),
                    _ => Lobe::Plastic(Plastic {
                        diffuse: color,
                        eta: ior,
                    }),
                };
                [
                    Some((transmission, glass)),
                    Some(((1.0 - transmission) * metallic, metal)),
                    Some(((1.0 - transmission) * (1.0 - metallic), plastic)),
                ]
            }
        };
        Bsdf::new(self.shading_normal, self.outside, lobes)
    }
}
