//! The prepare stage: `Scene` (f64, as written) → [`PreparedScene`] (f32,
//! read-only, shared by every render thread): the accelerator over every
//! object's shape, per-object shading parameters, lights, ambient term,
//! camera frame and textures.

use crate::geometry::{Accelerator, Cone, Cylinder, Mesh, Plane, Shape, Sphere, Square};
use crate::mesh::TriangleMesh;
use crate::render::camera::CameraBasis;
use crate::render::light::{Light, PointLight};
use crate::render::material::{Material, Phong};
use crate::render::texturing::Texturing;
use crate::scene::{self, BumpId, Object, Scene, TextureId};
use glam::{DVec3, Vec3};
use std::sync::Arc;

/// How one object's surface is shaded (FORMAT.md section 4), in f32.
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
        }
    }
}

/// The render light of a scene light: position in f32, intensity folded into its color.
fn light_of(light: &scene::Light) -> Light {
    Light::Point(PointLight {
        position: light.position.as_vec3(),
        radiance: light.color.to_unit() * light.intensity as f32,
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
}

impl PreparedScene {
    /// Prepares `scene` for rendering with its active camera.
    pub fn new(scene: &Scene) -> PreparedScene {
        let shapes: Vec<Shape> = scene
            .objects
            .iter()
            .map(|object| shape_of(&object.shape, &scene.meshes))
            .collect();
        let looks = scene
            .objects
            .iter()
            .map(|object| SurfaceLook::of(object, &scene.materials))
            .collect();
        let lights = scene.lights.iter().map(light_of).collect();
        PreparedScene {
            accelerator: Accelerator::new(shapes),
            looks,
            lights,
            ambient: scene.ambient.color.to_unit() * scene.ambient.ratio as f32,
            camera: CameraBasis::new(scene.camera()),
            texturing: Texturing::new(scene),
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
        self.camera = CameraBasis::new(camera);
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
