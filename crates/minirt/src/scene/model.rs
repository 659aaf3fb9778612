//! The resolved scene: every name looked up, every default filled in, every
//! direction normalized, every image decoded. This is what `resolve` produces
//! and what `PreparedScene::new` consumes. Positions are f64, as written.

use crate::diagnostic::Span;
use crate::format::Rgb;
use crate::mesh::TriangleMesh;
use glam::DVec3;
use std::sync::Arc;

/// A fully resolved scene, ready to be prepared for rendering.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scene's name (the file name given by the caller).
    pub name: String,
    /// Every camera in file order (`C`, or the older subject's several `c`).
    pub cameras: Vec<Camera>,
    /// Index in `cameras` of the camera to render (0 unless the caller picked another).
    pub active_camera: usize,
    /// The ambient light.
    pub ambient: Ambient,
    /// Point lights, in file order.
    pub lights: Vec<Light>,
    /// The resolution from `R`, if the scene has one.
    pub resolution: Option<Resolution>,
    /// Every object, in file order.
    pub objects: Vec<Object>,
    /// Materials, indexed by [`MaterialId`].
    pub materials: Vec<Material>,
    /// Color textures, indexed by [`TextureId`].
    pub textures: Vec<Texture>,
    /// Bump maps, indexed by [`BumpId`].
    pub bumps: Vec<BumpMap>,
    /// Decoded images, indexed by [`ImageId`]; each file is decoded once.
    pub images: Vec<Image>,
    /// Triangle meshes, indexed by [`MeshId`]: one per run of `tr` lines and
    /// one per `mesh` line (placed; a model file is read once however many
    /// lines use it). Shared with the prepared scene, not copied.
    pub meshes: Vec<Arc<TriangleMesh>>,
}

impl Scene {
    /// The camera to render.
    pub fn camera(&self) -> &Camera {
        &self.cameras[self.active_camera]
    }
}

/// A camera: `C position orientation fov [samples] [bounces] [threads]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    /// Eye position.
    pub position: DVec3,
    /// Unit viewing direction.
    pub direction: DVec3,
    /// Horizontal field of view in degrees, 0 < fov < 180 (180 was clamped to 179.9).
    pub fov_degrees: f64,
    /// Samples per pixel, if the line gave them (1..=4096).
    pub samples: Option<u32>,
    /// Reflection bounces, if the line gave them (0..=64).
    pub bounces: Option<u32>,
    /// Render threads, if the line gave them (1..=32 after clamping).
    pub threads: Option<u32>,
    /// Where the camera line is.
    pub span: Span,
}

/// `A ratio rgb`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ambient {
    /// Brightness in [0, 1].
    pub ratio: f64,
    /// Color.
    pub color: Rgb,
}

/// `L position intensity [rgb]`: a point light with no fall-off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Position.
    pub position: DVec3,
    /// Brightness in [0, 1].
    pub intensity: f64,
    /// Color (white by default).
    pub color: Rgb,
}

/// `R width height`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resolution {
    /// Width in pixels, 1..=16384 (any width ≥ 1 when the caller overrides the size).
    pub width: u32,
    /// Height in pixels, 1..=16384 (any height ≥ 1 when the caller overrides the size).
    pub height: u32,
}

/// Index into [`Scene::materials`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MaterialId(pub u32);
/// Index into [`Scene::textures`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TextureId(pub u32);
/// Index into [`Scene::bumps`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct BumpId(pub u32);
/// Index into [`Scene::meshes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MeshId(pub u32);
/// Index into [`Scene::images`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ImageId(pub u32);

/// One object: a shape and how its surface looks.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Geometry.
    pub shape: Shape,
    /// The object's own color (used when neither texture nor material gives one).
    pub color: Rgb,
    /// Its material, if it names one (otherwise the default parameters, [`Material::DEFAULT_DIFFUSE`] and the like, apply).
    pub material: Option<MaterialId>,
    /// Its color texture (`TF`, `TC`, `TUC`), if any.
    pub texture: Option<TextureId>,
    /// Its bump map (`B`), if any.
    pub bump: Option<BumpId>,
    /// Where the object's line is.
    pub span: Span,
}

/// Geometry as the author wrote it (directions already unit length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// `sp center diameter`.
    Sphere {
        /// Center.
        center: DVec3,
        /// Radius (half the written diameter).
        radius: f64,
    },
    /// `pl point normal`: infinite plane.
    Plane {
        /// A point on the plane.
        point: DVec3,
        /// Unit normal as written (its sign matters for `TC`'s nudge).
        normal: DVec3,
    },
    /// `cy center axis diameter height`: closed cylinder.
    Cylinder {
        /// Midpoint of the axis segment.
        center: DVec3,
        /// Unit axis.
        axis: DVec3,
        /// Radius (half the written diameter).
        radius: f64,
        /// Length of the axis segment.
        height: f64,
    },
    /// `co apex axis radius height`: closed cone, base at `apex + axis * height`.
    Cone {
        /// The tip.
        apex: DVec3,
        /// Unit axis from the apex towards the base.
        axis: DVec3,
        /// Base radius.
        radius: f64,
        /// Apex-to-base distance.
        height: f64,
    },
    /// Triangles in shared storage: a run of consecutive `tr` lines that
    /// look the same (two-sided, vertices in file order, f32), or the model
    /// of a `mesh` line, already placed.
    Mesh {
        /// Which of [`Scene::meshes`].
        mesh: MeshId,
        /// Whether it is `tr` lines (one per triangle) or a `mesh` line's model.
        kind: MeshKind,
    },
    /// `sq center normal side` (older subject): square whose edges follow the
    /// plane's tangent frame.
    Square {
        /// Center.
        center: DVec3,
        /// Unit normal.
        normal: DVec3,
        /// Edge length.
        side: f64,
    },
}

/// Where a [`Shape::Mesh`] comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshKind {
    /// Consecutive `tr` lines, one triangle each.
    Triangles,
    /// The model of one `mesh` line.
    Model,
}

/// How a surface reflects light: `M` and `MA`.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// The material's name.
    pub name: String,
    /// Base color (beats the object's own color).
    pub color: Rgb,
    /// Mirror reflection in [0, 1].
    pub reflection: f64,
    /// Diffuse weight kd in [0, 1].
    pub diffuse: f64,
    /// Specular weight ks in [0, 1].
    pub specular: f64,
    /// Phong exponent n in (0, 10000].
    pub shininess: f64,
}

impl Material {
    /// Reflection of `M` materials and of objects without a material.
    pub const DEFAULT_REFLECTION: f64 = 0.0;
    /// Diffuse weight of `M` materials and of objects without a material.
    pub const DEFAULT_DIFFUSE: f64 = 0.9;
    /// Specular weight of `M` materials and of objects without a material.
    pub const DEFAULT_SPECULAR: f64 = 0.1;
    /// Shininess of `M` materials and of objects without a material.
    pub const DEFAULT_SHININESS: f64 = 5.0;
}

/// A color texture.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    /// The texture's name.
    pub name: String,
    /// What it computes.
    pub kind: TextureKind,
}

/// The three kinds of color texture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TextureKind {
    /// `TF name path [scale]`: an image, `scale` world units per copy on a plane.
    Image {
        /// The decoded image.
        image: ImageId,
        /// World units one copy spans on a plane (> 0, default 10).
        scale: f64,
    },
    /// `TC name rgb rgb scale`: solid (3-D) checkerboard with cube edge `scale`.
    Checker {
        /// Color of even cells.
        even: Rgb,
        /// Color of odd cells.
        odd: Rgb,
        /// Cube edge in world units (> 0).
        scale: f64,
    },
    /// `TUC name rgb rgb scale`: checkerboard in a sphere's (u, v), `scale`
    /// cells each way; the solid checker on other shapes.
    UvChecker {
        /// Color of even cells.
        even: Rgb,
        /// Color of odd cells.
        odd: Rgb,
        /// Number of cells around and from pole to pole (> 0).
        scale: f64,
    },
}

/// `B name path [strength]`: a height image that tilts the shading normal.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpMap {
    /// The bump map's name.
    pub name: String,
    /// The decoded height image (its luminance is the height).
    pub image: ImageId,
    /// Gradient multiplier (> 0, default 1).
    pub strength: f64,
}

/// A decoded image, kept in a form fast to sample: linear RGB in [0, 1]
/// (the file's bytes divided by 255, no gamma), row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Where it came from (the path as resolved).
    pub source: String,
    /// Width in pixels (≥ 1).
    pub width: u32,
    /// Height in pixels (≥ 1).
    pub height: u32,
    /// `width * height` texels, row-major.
    pub texels: Vec<[f32; 3]>,
}
