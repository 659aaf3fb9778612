//! The prepare stage: `Scene` (f64, as written) → [`PreparedScene`] (f32,
//! read-only, shared by every render thread): the accelerator over every
//! object's shape, per-object shading parameters, lights, ambient term,
//! camera frame and textures.

use crate::geometry::{Accelerator, Shape};
use crate::render::camera::CameraBasis;
use crate::render::texturing::Texturing;
use crate::scene::{BumpId, Material, Object, Scene, TextureId};
use glam::Vec3;

/// How one object's surface is shaded (FORMAT.md section 4), in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceLook {
    /// Base color K when there is no color texture: the material's RGB, else the object's.
    pub color: Vec3,
    /// Diffuse weight kd.
    pub diffuse: f32,
    /// Specular weight ks.
    pub specular: f32,
    /// Phong exponent n.
    pub shininess: f32,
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
    pub fn of(object: &Object, materials: &[Material]) -> SurfaceLook {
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
                Material::DEFAULT_REFLECTION,
                Material::DEFAULT_DIFFUSE,
                Material::DEFAULT_SPECULAR,
                Material::DEFAULT_SHININESS,
            ),
        };
        SurfaceLook {
            color: color.to_unit(),
            diffuse: diffuse as f32,
            specular: specular as f32,
            shininess: shininess as f32,
            reflection: reflection as f32,
            texture: object.texture,
            bump: object.bump,
        }
    }
}

/// A point light in f32 with its intensity folded into its color.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedLight {
    /// Position.
    pub position: Vec3,
    /// `intensity · rgb / 255`.
    pub radiance: Vec3,
}

/// A scene ready to render: built once, read-only while rendering.
#[derive(Debug)]
pub struct PreparedScene {
    /// Every object's shape, indexed like `Scene::objects`.
    pub(crate) accelerator: Accelerator,
    /// Every object's shading parameters, indexed like `Scene::objects`.
    pub(crate) looks: Vec<SurfaceLook>,
    /// Point lights in file order.
    pub(crate) lights: Vec<PreparedLight>,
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
            .map(|object| Shape::from_scene(&object.shape))
            .collect();
        let looks = scene
            .objects
            .iter()
            .map(|object| SurfaceLook::of(object, &scene.materials))
            .collect();
        let lights = scene
            .lights
            .iter()
            .map(|light| PreparedLight {
                position: light.position.as_vec3(),
                radiance: light.color.to_unit() * light.intensity as f32,
            })
            .collect();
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
