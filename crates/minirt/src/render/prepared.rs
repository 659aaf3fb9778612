//! The prepare stage: `Scene` (f64, as written) → [`PreparedScene`] (f32,
//! read-only, shared by every render thread): the accelerator over every
//! object's shape, per-object shading parameters, lights, ambient term,
//! camera frame and textures.

use crate::geometry::{Accelerator, Cone, Cylinder, Mesh, Plane, Shape, Sphere, Square};
use crate::mesh::TriangleMesh;
use crate::render::camera::CameraBasis;
use crate::render::light::{Light, PointLight, SphereLight};
use crate::render::material::{Material, Phong};
use crate::render::path::PathScene;
use crate::render::texturing::Texturing;
use crate::scene::{self, BumpId, DepthOfField, Object, Scene, TextureId};
use glam::{DVec3, Vec3};
use std::sync::Arc;

/// How one object's surface is shaded (docs/format.md, "Lighting"), in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceLook {
    /// Base color K when there is no color texture: the material's RGB, else the object's.
    pub color: Vec3,
    /// How the surface reflects each light.
    pub material: Material,
    /// Mirror reflection r in [0, 1].
    pub reflection: f32,
    /// Color texture, which beats `color`.
    pub texture: Option<TextureId>,
    /// Bump map tilting the shading normal.
    pub bump: Option<BumpId>,
    /// A `mat`'s transmission t and ior (classic mode adds a refracted
    /// ray of weight t); t = 0 for `M`, `MA` and no material.
    pub transmission: f32,
    /// The index of refraction of the transmitted part.
    pub ior: f32,
    /// A `mat`'s emitted radiance e · rgb / 255 (classic mode adds it unlit).
    pub emission: Vec3,
    /// How path mode scatters light here.
    pub scattering: Scattering,
}

impl SurfaceLook {
    /// The look of `object`: its material's parameters, or the defaults
    /// (reflection 0, kd 0.9, ks 0.1, n 5) when it has none.
    pub fn of(object: &Object, materials: &[scene::Material]) -> SurfaceLook {
        let material = object.material.and_then(|id| materials.get(id.0 as usize));
        let (color, reflection, diffuse, specular, shininess) = match material {
            Some(material) => (
                material.color,
                material.reflection,
                material.diffuse,
                material.specular,
                material.shininess,
            ),
            None => (
                object.color,
                scene::Material::DEFAULT_REFLECTION,
                scene::Material::DEFAULT_DIFFUSE,
                scene::Material::DEFAULT_SPECULAR,
                scene::Material::DEFAULT_SHININESS,
            ),
        };
        let physical = material.and_then(|material| material.physical);
        let (transmission, ior, emission) = match physical {
            Some(physical) => (
                physical.transmission as f32,
                physical.ior as f32,
                physical.emission_color.to_unit() * physical.emission_strength as f32,
            ),
            None => (0.0, 1.0, Vec3::ZERO),
        };
        let scattering = match physical {
            Some(physical) => Scattering::Physical {
                metallic: physical.metallic as f32,
                roughness: physical.roughness as f32,
                ior: physical.ior as f32,
                transmission: physical.transmission as f32,
            },
            None => Scattering::Classic {
                reflection: reflection as f32,
                diffuse: diffuse as f32,
                specular: specular as f32,
                alpha: (2.0 / (shininess + 2.0)).sqrt() as f32,
            },
        };
        SurfaceLook {
            color: color.to_unit(),
            material: Material::Phong(Phong {
                diffuse: diffuse as f32,
                specular: specular as f32,
                shininess: shininess as f32,
            }),
            reflection: reflection as f32,
            texture: object.texture,
            bump: object.bump,
            transmission,
            ior,
            emission,
            scattering,
        }
    }
}

/// How a surface scatters light in path mode (docs/format.md, "Path mode"): the
/// parameters its blend of lobes is built from at each hit
/// (`render::path::bsdf`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scattering {
    /// A classic material (`M`, `MA`, none): a white mirror of weight r, a
    /// white glossy metal of weight (1 − r)·ks and roughness α, diffuse of
    /// weight (1 − r)·(1 − ks) and reflectance kd·K.
    Classic {
        /// r.
        reflection: f32,
        /// kd.
        diffuse: f32,
        /// ks.
        specular: f32,
        /// √(2 / (n + 2)), the GGX roughness matching Phong's exponent n.
        alpha: f32,
    },
    /// A `mat`: glass (t), metal ((1 − t)·m), plastic ((1 − t)·(1 − m)).
    Physical {
        /// m.
        metallic: f32,
        /// ρ (α = ρ²; smooth at 0).
        roughness: f32,
        /// η.
        ior: f32,
        /// t.
        transmission: f32,
    },
}

/// The classic render light of a scene light: position in f32, intensity
/// folded into its color; a sphere light when it has a radius.
fn light_of(light: &scene::Light) -> Light {
    let radiance = light.color.to_unit() * light.intensity as f32;
    if light.radius > 0.0 {
        return Light::Sphere(SphereLight {
            center: light.position.as_vec3(),
            radius: light.radius as f32,
            radiance,
        });
    }
    Light::Point(PointLight {
        position: light.position.as_vec3(),
        radiance,
    })
}

/// The render shape (f32, with its derived constants) of a scene shape (f64,
/// as written): the one place the model's analytic shapes become the render
/// path's. Derived constants are worked out in f64 before rounding (the
/// cone's slope). A mesh (already f32: see [`crate::mesh`]) gets its BVH
/// here and shares `meshes`' vertex storage.
pub fn shape_of(shape: &scene::Shape, meshes: &[Arc<TriangleMesh>]) -> Shape {
    let single = |v: DVec3| v.as_vec3();
    match *shape {
        scene::Shape::Sphere { center, radius } => Shape::Sphere(Sphere::new(single(center), radius as f32)),
        scene::Shape::Plane { point, normal } => Shape::Plane(Plane::new(single(point), single(normal))),
        scene::Shape::Cylinder {
            center,
            axis,
            radius,
            height,
        } => Shape::Cylinder(Cylinder::new(
            single(center),
            single(axis),
            radius as f32,
            height as f32,
        )),
        scene::Shape::Cone {
            apex,
            axis,
            radius,
            height,
        } => Shape::Cone(Cone {
            apex: single(apex),
            axis: single(axis),
            radius: radius as f32,
            height: height as f32,
            slope: (radius / height) as f32,
        }),
        scene::Shape::Mesh { mesh, .. } => {
            let data = meshes.get(mesh.0 as usize).cloned().unwrap_or_default();
            Shape::Mesh(Arc::new(Mesh::new(data)))
        }
        scene::Shape::Square { center, normal, side } => {
            Shape::Square(Square::new(single(center), single(normal), side as f32))
        }
    }
}

/// A scene ready to render: built once, read-only while rendering.
#[derive(Debug)]
pub struct PreparedScene {
    /// Every object's shape, indexed like `Scene::objects`.
    pub(crate) accelerator: Accelerator,
    /// Every object's shading parameters, indexed like `Scene::objects`.
    pub(crate) looks: Vec<SurfaceLook>,
    /// Lights in file order.
    pub(crate) lights: Vec<Light>,
    /// `ambient_rgb · ambient_ratio`.
    pub(crate) ambient: Vec3,
    /// The active camera's frame.
    pub(crate) camera: CameraBasis,
    /// Color textures and bump maps.
    pub(crate) texturing: Texturing,
    /// The thin lens the camera frame is seen through.
    depth_of_field: Option<DepthOfField>,
    /// Path mode's lights and tables.
    pub(crate) path: PathScene,
}

impl PreparedScene {
    /// Prepares `scene` for rendering with its active camera.
    pub fn new(scene: &Scene) -> PreparedScene {
        let shapes: Vec<Shape> = scene
            .objects
            .iter()
            .map(|object| shape_of(&object.shape, &scene.meshes))
            .collect();
        let looks: Vec<SurfaceLook> = scene
            .objects
            .iter()
            .map(|object| SurfaceLook::of(object, &scene.materials))
            .collect();
        let lights = scene.lights.iter().map(light_of).collect();
        let path = PathScene::new(scene, &shapes, &looks);
        PreparedScene {
            accelerator: Accelerator::new(shapes),
            looks,
            lights,
            ambient: scene.ambient.color.to_unit() * scene.ambient.ratio as f32,
            camera: CameraBasis::with_lens(scene.camera(), scene.depth_of_field),
            texturing: Texturing::new(scene),
            depth_of_field: scene.depth_of_field,
            path,
        }
    }

    /// The ray queries over every object's shape (indexed like `Scene::objects`).
    pub fn accelerator(&self) -> &Accelerator {
        &self.accelerator
    }

    /// The camera frame used for primary rays.
    pub fn camera(&self) -> &CameraBasis {
        &self.camera
    }

    /// Replaces the camera frame (for the viewer's moves): the same as
    /// preparing the scene again with `camera` active, without rebuilding the rest.
    pub fn set_camera(&mut self, camera: &crate::scene::Camera) {
        self.camera = CameraBasis::with_lens(camera, self.depth_of_field);
    }

    /// The number of objects.
    pub fn object_count(&self) -> usize {
        self.looks.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_scene_shape_kind_is_converted() {
        let corners = [Vec3::X, Vec3::new(3.0, 0.0, 0.0), Vec3::new(1.0, 2.0, 0.0)];
        let meshes = [Arc::new(TriangleMesh::from_triangles([corners]))];
        let mesh = shape_of(
            &scene::Shape::Mesh {
                mesh: scene::MeshId(0),
                kind: scene::MeshKind::Model,
            },
            &meshes,
        );
        assert!(
            matches!(&mesh, Shape::Mesh(m) if Arc::ptr_eq(m.data(), &meshes[0])),
            "shared, not copied"
        );
        assert_eq!(mesh.bounds().map(|b| b.max.x >= 3.0), Some(true));
        let cone = shape_of(
            &scene::Shape::Cone {
                apex: DVec3::ZERO,
                axis: DVec3::NEG_Y,
                radius: 1.0,
                height: 4.0,
            },
            &[],
        );
        assert_eq!(cone, Shape::Cone(Cone::new(Vec3::ZERO, Vec3::NEG_Y, 1.0, 4.0)));
        let cylinder = shape_of(
            &scene::Shape::Cylinder {
                center: DVec3::ONE,
                axis: DVec3::Z,
                radius: 0.5,
                height: 2.0,
            },
            &[],
        );
        assert_eq!(cylinder, Shape::Cylinder(Cylinder::new(Vec3::ONE, Vec3::Z, 0.5, 2.0)));
        let plane = shape_of(
            &scene::Shape::Plane {
                point: DVec3::ZERO,
                normal: DVec3::NEG_Y,
            },
            &[],
        );
        assert!(plane.bounds().is_none() && !plane.is_sphere());
        let sphere = shape_of(
            &scene::Shape::Sphere {
                center: DVec3::ZERO,
                radius: 2.0,
            },
            &[],
        );
        assert!(sphere.is_sphere());
        assert_eq!(sphere.bounds().map(|b| b.max.x > 2.0 && b.max.x < 2.001), Some(true));
        let square = shape_of(
            &scene::Shape::Square {
                center: DVec3::ZERO,
                normal: DVec3::Y,
                side: 2.0,
            },
            &[],
        );
        assert_eq!(square, Shape::Square(Square::new(Vec3::ZERO, Vec3::Y, 2.0)));
    }
}
