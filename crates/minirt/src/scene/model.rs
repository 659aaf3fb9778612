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
    /// Lights, in file order.
    pub lights: Vec<Light>,
    /// How the scene asks to be rendered: path mode with a `PT` line,
    /// classic otherwise (a caller may choose the other).
    pub mode: RenderMode,
    /// The thin lens of a `DOF` line (`None`: a pinhole camera).
    pub depth_of_field: Option<DepthOfField>,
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

/// The image's (right, up) for a unit viewing direction: up is world +Y made
/// perpendicular to the direction, or world +Z when the direction is parallel
/// to ±Y; right = direction × up.
pub fn right_and_up(forward: DVec3) -> (DVec3, DVec3) {
    let world_up = if forward.cross(DVec3::Y).length_squared() < 1e-12 {
        DVec3::Z
    } else {
        DVec3::Y
    };
    let up = (world_up - forward * world_up.dot(forward)).normalize();
    let right = forward.cross(up);
    (right, up)
}

/// `A ratio rgb`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ambient {
    /// Brightness in [0, 1].
    pub ratio: f64,
    /// Color.
    pub color: Rgb,
}

/// `L position intensity [rgb] [radius]`: a point light (radius 0) or a
/// sphere light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Position (a sphere light's center).
    pub position: DVec3,
    /// Brightness in [0, 1].
    pub intensity: f64,
    /// Color (white by default).
    pub color: Rgb,
    /// Radius of a sphere light; 0 for a point light.
    pub radius: f64,
}

/// The two ways a scene renders (docs/format.md, "Path mode"): the classic Whitted/Phong
/// look of miniRT, or a physically based path tracer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum RenderMode {
    /// Phong shading, hard shadows from point lights, mirrors (docs/format.md, "Lighting").
    #[default]
    Classic,
    /// Path tracing: light bouncing between surfaces, glass, metal,
    /// emission, soft shadows (docs/format.md, "Path mode").
    Path,
}

impl RenderMode {
    /// `classic` or `path`, as the command line and the front ends write it.
    pub fn name(self) -> &'static str {
        match self {
            RenderMode::Classic => "classic",
            RenderMode::Path => "path",
        }
    }

    /// The mode called `name` (`classic` or `path`).
    pub fn from_name(name: &str) -> Option<RenderMode> {
        match name {
            "classic" => Some(RenderMode::Classic),
            "path" => Some(RenderMode::Path),
            _ => None,
        }
    }
}

/// `DOF aperture_radius focus_distance`: a thin lens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthOfField {
    /// Radius of the lens disc around the camera position (≥ 0; 0 is a pinhole).
    pub aperture_radius: f64,
    /// Distance along the view direction at which the picture is sharp (> 0).
    pub focus_distance: f64,
}

/// The picture's size when the scene has no `R` line: 1200 × 800.
pub const DEFAULT_RESOLUTION: Resolution = Resolution {
    width: 1200,
    height: 800,
};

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

/// How a surface reflects light: `M`, `MA` and `mat`. The Phong fields are
/// the classic look (of a `mat`, the nearest classic material,
/// [`PhysicalMaterial::classic_look`]); `physical` is a `mat`'s own.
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
    /// A `mat` line's parameters; `None` for `M` and `MA`.
    pub physical: Option<PhysicalMaterial>,
}

/// `mat name rgb metallic roughness ior transmission emission_strength
/// emission_rgb` (docs/format.md, "Path mode"): a blend of glass (weight t), metal
/// ((1 − t)·m) and plastic ((1 − t)·(1 − m)), each smooth or rough, and
/// emission.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalMaterial {
    /// Metallic m in [0, 1].
    pub metallic: f64,
    /// Roughness ρ in [0, 1] (microfacet α = ρ²).
    pub roughness: f64,
    /// Index of refraction η in [1, 3].
    pub ior: f64,
    /// Transmission t in [0, 1].
    pub transmission: f64,
    /// Emission strength e in [0, 10⁶].
    pub emission_strength: f64,
    /// Emission color.
    pub emission_color: Rgb,
}

/// The Phong parameters of a classic look: reflection, diffuse, specular, shininess.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassicLook {
    /// Mirror reflection r.
    pub reflection: f64,
    /// Diffuse weight kd.
    pub diffuse: f64,
    /// Specular weight ks.
    pub specular: f64,
    /// Phong exponent n.
    pub shininess: f64,
}

impl PhysicalMaterial {
    /// The nearest classic material (how classic mode shades a `mat`,
    /// `docs/format.md`): smooth metal is a mirror, r = m·(1 − ρ); the
    /// diffuse weight is the default 0.9; the highlight grows as the
    /// surface gets smoother, ks = 0.1 + 0.4·(1 − ρ); its exponent is the
    /// inverse of the path mode's Phong-to-GGX match α = √(2 / (n + 2))
    /// at α = ρ²: n = 2/ρ⁴ − 2, within [1, 10000]. Transmission and
    /// emission are added by classic shading itself.
    pub fn classic_look(&self) -> ClassicLook {
        let rough = self.roughness;
        let shininess = if rough > 0.0 {
            2.0 / (rough * rough * rough * rough) - 2.0
        } else {
            10000.0
        };
        ClassicLook {
            reflection: self.metallic * (1.0 - rough),
            diffuse: Material::DEFAULT_DIFFUSE,
            specular: Material::DEFAULT_SPECULAR + 0.4 * (1.0 - rough),
            shininess: shininess.clamp(1.0, 10000.0),
        }
    }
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
