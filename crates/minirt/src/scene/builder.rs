//! [`SceneBuilder`]: a [`Scene`] built in code, for tests and examples. They
//! say only what matters to them, and keep compiling when the model gains
//! a field (a `Scene { .. }` literal breaks each time). A scene from text
//! goes through [`Scene::from_str`] instead, with every check.

use super::model::{
    Ambient, BumpId, BumpMap, Camera, DepthOfField, Image, ImageId, Light, Material, MaterialId, MeshId, MeshKind,
    Object, RenderMode, Resolution, Scene, Shape, Texture, TextureId, TextureKind,
};
use crate::diagnostic::Span;
use crate::format::Rgb;
use crate::mesh::TriangleMesh;
use glam::DVec3;
use std::sync::Arc;

/// Builds a [`Scene`] step by step, for tests and examples; nothing is
/// checked (a resolved scene from text is). Materials, textures, bump maps
/// and images get their ids in the order they are added, from 0.
///
/// ```
/// use glam::DVec3;
/// use minirt::scene::{Rgb, SceneBuilder};
///
/// let scene = SceneBuilder::new()
///     .camera(DVec3::new(0.0, 0.0, 5.0), DVec3::NEG_Z, 60.0)
///     .light(DVec3::new(2.0, 4.0, 6.0), 0.8, Rgb::WHITE)
///     .sphere(DVec3::ZERO, 1.0, Rgb([255, 0, 0]))
///     .build();
/// assert_eq!(scene.objects.len(), 1);
/// ```
#[derive(Debug, Clone)]
pub struct SceneBuilder {
    scene: Scene,
}

impl Default for SceneBuilder {
    fn default() -> Self {
        SceneBuilder::new()
    }
}

impl SceneBuilder {
    /// A scene named `built`: a camera at the origin looking along −Z with a
    /// field of view of 60°, an ambient light of ratio 0.2, white, and
    /// nothing else.
    pub fn new() -> Self {
        SceneBuilder {
            scene: Scene {
                name: "built".into(),
                cameras: vec![Camera {
                    position: DVec3::ZERO,
                    direction: DVec3::NEG_Z,
                    fov_degrees: 60.0,
                    samples: None,
                    bounces: None,
                    threads: None,
                    span: Span::default(),
                }],
                active_camera: 0,
                ambient: Ambient {
                    ratio: 0.2,
                    color: Rgb::WHITE,
                },
                lights: Vec::new(),
                mode: RenderMode::Classic,
                depth_of_field: None,
                resolution: None,
                objects: Vec::new(),
                materials: Vec::new(),
                textures: Vec::new(),
                bumps: Vec::new(),
                images: Vec::new(),
                meshes: Vec::new(),
            },
        }
    }

    /// The scene's name.
    pub fn name(mut self, name: impl Into<String>) -> Self {
        self.scene.name = name.into();
        self
    }

    /// The camera at `position`, looking along `direction` (not zero;
    /// normalized here), with a horizontal field of view of `fov_degrees`.
    /// Its samples, bounces and threads stay as they were.
    pub fn camera(mut self, position: DVec3, direction: DVec3, fov_degrees: f64) -> Self {
        let camera = &mut self.scene.cameras[0];
        camera.position = position;
        camera.direction = direction.normalize();
        camera.fov_degrees = fov_degrees;
        self
    }

    /// The camera's samples per pixel.
    pub fn samples(mut self, samples: u32) -> Self {
        self.scene.cameras[0].samples = Some(samples);
        self
    }

    /// The camera's reflection bounces.
    pub fn bounces(mut self, bounces: u32) -> Self {
        self.scene.cameras[0].bounces = Some(bounces);
        self
    }

    /// The camera's render threads.
    pub fn threads(mut self, threads: u32) -> Self {
        self.scene.cameras[0].threads = Some(threads);
        self
    }

    /// The ambient light.
    pub fn ambient(mut self, ratio: f64, color: Rgb) -> Self {
        self.scene.ambient = Ambient { ratio, color };
        self
    }

    /// One more point light.
    pub fn light(self, position: DVec3, intensity: f64, color: Rgb) -> Self {
        self.sphere_light(position, intensity, color, 0.0)
    }

    /// One more sphere light of `radius` (0: a point light).
    pub fn sphere_light(mut self, position: DVec3, intensity: f64, color: Rgb, radius: f64) -> Self {
        self.scene.lights.push(Light {
            position,
            intensity,
            color,
            radius,
        });
        self
    }

    /// The mode the scene asks for (a `PT` line: [`RenderMode::Path`]).
    pub fn mode(mut self, mode: RenderMode) -> Self {
        self.scene.mode = mode;
        self
    }

    /// A thin lens (a `DOF` line).
    pub fn depth_of_field(mut self, aperture_radius: f64, focus_distance: f64) -> Self {
        self.scene.depth_of_field = Some(DepthOfField {
            aperture_radius,
            focus_distance,
        });
        self
    }

    /// The `R` resolution.
    pub fn resolution(mut self, width: u32, height: u32) -> Self {
        self.scene.resolution = Some(Resolution { width, height });
        self
    }

    /// One more object of `shape` and `color`, with no material, texture or
    /// bump map (see [`SceneBuilder::with_material`] and the like).
    pub fn object(mut self, shape: Shape, color: Rgb) -> Self {
        self.scene.objects.push(Object {
            shape,
            color,
            material: None,
            texture: None,
            bump: None,
            span: Span::default(),
        });
        self
    }

    /// One more sphere.
    pub fn sphere(self, center: DVec3, radius: f64, color: Rgb) -> Self {
        self.object(Shape::Sphere { center, radius }, color)
    }

    /// One more plane through `point`, its `normal` (not zero) normalized here.
    pub fn plane(self, point: DVec3, normal: DVec3, color: Rgb) -> Self {
        let normal = normal.normalize();
        self.object(Shape::Plane { point, normal }, color)
    }

    /// One more object made of `mesh`'s triangles, as a `mesh` line gives it.
    pub fn mesh(self, mesh: TriangleMesh, color: Rgb) -> Self {
        self.mesh_of(mesh, MeshKind::Model, color)
    }

    /// One more triangle `a b c`, as a `tr` line gives it (vertices rounded to f32).
    pub fn triangle(self, [a, b, c]: [DVec3; 3], color: Rgb) -> Self {
        let mesh = TriangleMesh::from_triangles([[a, b, c].map(|v| v.as_vec3())]);
        self.mesh_of(mesh, MeshKind::Triangles, color)
    }

    fn mesh_of(mut self, mesh: TriangleMesh, kind: MeshKind, color: Rgb) -> Self {
        let id = MeshId(self.scene.meshes.len() as u32);
        self.scene.meshes.push(Arc::new(mesh));
        self.object(Shape::Mesh { mesh: id, kind }, color)
    }

    /// Gives the object added last `material` (nothing before the first object).
    pub fn with_material(mut self, material: MaterialId) -> Self {
        if let Some(object) = self.scene.objects.last_mut() {
            object.material = Some(material);
        }
        self
    }

    /// Gives the object added last the color texture `texture` (nothing
    /// before the first object).
    pub fn with_texture(mut self, texture: TextureId) -> Self {
        if let Some(object) = self.scene.objects.last_mut() {
            object.texture = Some(texture);
        }
        self
    }

    /// Gives the object added last the bump map `bump` (nothing before the
    /// first object).
    pub fn with_bump(mut self, bump: BumpId) -> Self {
        if let Some(object) = self.scene.objects.last_mut() {
            object.bump = Some(bump);
        }
        self
    }

    /// One more material (the next [`MaterialId`]).
    pub fn material(mut self, material: Material) -> Self {
        self.scene.materials.push(material);
        self
    }

    /// One more color texture called `name` (the next [`TextureId`]).
    pub fn texture(mut self, name: impl Into<String>, kind: TextureKind) -> Self {
        self.scene.textures.push(Texture {
            name: name.into(),
            kind,
        });
        self
    }

    /// One more bump map called `name`, of `image` (the next [`BumpId`]).
    pub fn bump(mut self, name: impl Into<String>, image: ImageId, strength: f64) -> Self {
        self.scene.bumps.push(BumpMap {
            name: name.into(),
            image,
            strength,
        });
        self
    }

    /// One more decoded image (the next [`ImageId`]).
    pub fn image(mut self, image: Image) -> Self {
        self.scene.images.push(image);
        self
    }

    /// The scene.
    pub fn build(self) -> Scene {
        self.scene
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_built_scene_equals_the_same_scene_read_from_text() {
        let text = "A 0.3 10,20,30\nC 0,1,5 0,0,-0.5 70 4 2 1\nL 1,2,3 0.5 255,0,0\nR 64 48\n\
                    sp 0,0,0 2 255,0,255 shiny\npl 0,-1,0 0,0.5,0 9,9,9\nM shiny 255,255,255 0.5\n";
        let read = Scene::from_str(text, "same.rt").expect("a valid scene");
        let shiny = read.materials[0].clone();
        let built = SceneBuilder::new()
            .name("same.rt")
            .camera(DVec3::new(0.0, 1.0, 5.0), DVec3::new(0.0, 0.0, -0.5), 70.0)
            .samples(4)
            .bounces(2)
            .threads(1)
            .ambient(0.3, Rgb([10, 20, 30]))
            .light(DVec3::new(1.0, 2.0, 3.0), 0.5, Rgb([255, 0, 0]))
            .resolution(64, 48)
            .material(shiny)
            .sphere(DVec3::ZERO, 1.0, Rgb([255, 0, 255]))
            .with_material(MaterialId(0))
            .plane(DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, 0.5, 0.0), Rgb([9, 9, 9]))
            .build();
        assert_eq!(built.name, read.name);
        let without_span = |camera: &Camera| Camera {
            span: Span::default(),
            ..camera.clone()
        };
        assert_eq!(without_span(built.camera()), without_span(read.camera()));
        assert_eq!(built.ambient, read.ambient);
        assert_eq!(built.lights, read.lights);
        assert_eq!(built.resolution, read.resolution);
        assert_eq!(built.materials, read.materials);
        let looks = |o: &Object| (o.shape, o.color, o.material, o.texture, o.bump);
        let built_objects: Vec<_> = built.objects.iter().map(looks).collect();
        let read_objects: Vec<_> = read.objects.iter().map(looks).collect();
        assert_eq!(built_objects, read_objects);
    }

    #[test]
    fn ids_follow_the_order_of_addition_and_modifiers_touch_the_last_object() {
        let image = Image {
            source: "flat".into(),
            width: 1,
            height: 1,
            texels: vec![[0.5; 3]],
        };
        let checker = TextureKind::Checker {
            even: Rgb::WHITE,
            odd: Rgb([0, 0, 0]),
            scale: 1.0,
        };
        let scene = SceneBuilder::new()
            .with_material(MaterialId(7))
            .image(image)
            .texture("check", checker)
            .bump("bumpy", ImageId(0), 2.0)
            .sphere(DVec3::ZERO, 1.0, Rgb::WHITE)
            .sphere(DVec3::X, 1.0, Rgb::WHITE)
            .with_texture(TextureId(0))
            .with_bump(BumpId(0))
            .build();
        assert_eq!((scene.objects[0].texture, scene.objects[0].bump), (None, None));
        assert_eq!(scene.objects[1].texture, Some(TextureId(0)));
        assert_eq!(scene.objects[1].bump, Some(BumpId(0)));
        assert!(scene.objects.iter().all(|o| o.material.is_none()));
        assert_eq!(scene.textures[0].name, "check");
        assert_eq!(scene.bumps[0].image, ImageId(0));
    }
}
