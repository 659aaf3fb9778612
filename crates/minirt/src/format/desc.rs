//! `SceneDesc`: the scene as written, element by element, every field with
//! its [`Span`]. Purely syntactic: numbers are parsed but no range is
//! checked and no name is looked up (that is the resolve stage's job).
//! Kept compact (1,000,000 triangles must fit comfortably in memory): names
//! borrow the scene text, an object's optional names live in one shared list.

use super::elements;
use super::identifiers::Element;
use super::Rgb;
use crate::diagnostic::{Span, Spanned};

/// Every element of a scene file, grouped by kind, each group in file order.
#[derive(Debug, Clone, Default)]
pub struct SceneDesc<'a> {
    /// `A` lines.
    pub ambients: Vec<AmbientDesc>,
    /// `C` and `c` lines.
    pub cameras: Vec<CameraDesc>,
    /// `L` and `l` lines.
    pub lights: Vec<LightDesc>,
    /// `R` lines.
    pub resolutions: Vec<ResolutionDesc>,
    /// `PT` lines (their identifiers' spans).
    pub path_modes: Vec<Span>,
    /// `DOF` lines.
    pub depths_of_field: Vec<DepthOfFieldDesc>,
    /// Object lines (`sp pl cy co sq mesh`, and runs of `tr` lines).
    pub objects: Vec<ObjectDesc>,
    /// The vertices of every readable `tr` line, in file order, rounded to
    /// f32 (the precision they render in) once the zero-area check has
    /// passed on the written f64 values; a [`ShapeDesc::Triangles`] run owns
    /// a range of them. 36 bytes a triangle, so a million of them fit.
    pub triangles: Vec<[[f32; 3]; 3]>,
    /// The model paths of `mesh` lines ([`ShapeDesc::Mesh`] indexes them).
    pub mesh_paths: Vec<Spanned<&'a str>>,
    /// The names written after objects' colors; each object owns a [`NameRange`] of it.
    pub object_names: Vec<Spanned<&'a str>>,
    /// `M`, `MA` and `mat` lines.
    pub materials: Vec<MaterialDesc<'a>>,
    /// `TF`, `TC`, `TUC` and `B` lines.
    pub textures: Vec<TextureDesc<'a>>,
    /// Lines that were recognized but could not be read; the resolver uses
    /// them to avoid follow-up errors (a missing `C` when the `C` line is malformed).
    pub unreadable: Vec<Unreadable<'a>>,
    /// Shapes whose own fields were readable on an object line with other
    /// errors (a bad color): the resolver still checks their ranges, so that
    /// every problem of the line is reported at once.
    pub partial_shapes: Vec<ShapeDesc>,
    /// Number of lines holding an element (readable or not); 0 means an empty scene.
    pub element_lines: usize,
}

impl SceneDesc<'_> {
    /// Stores one valid `tr` line: its vertices, and either a longer run
    /// (when the last object is a run of `tr` lines just before it with the
    /// same color and names, whose copy of the names is then dropped) or a
    /// new run of one.
    pub fn push_triangle(&mut self, span: Span, vertices: [[f64; 3]; 3], color: Spanned<Rgb>, names: NameRange) {
        let Ok(index) = u32::try_from(self.triangles.len()) else {
            return;
        };
        self.triangles.push(vertices.map(|v| v.map(|c| c as f32)));
        if let Some(last) = self.objects.last() {
            if let ShapeDesc::Triangles { first, count } = last.shape {
                let same_names = || {
                    let texts = |range: NameRange| range.of(self).iter().map(|name| name.value).collect::<Vec<_>>();
                    texts(last.names) == texts(names)
                };
                if first + count == index && last.color.value == color.value && same_names() {
                    self.object_names.truncate(names.start as usize);
                    if let Some(last) = self.objects.last_mut() {
                        last.shape = ShapeDesc::Triangles {
                            first,
                            count: count + 1,
                        };
                    }
                    return;
                }
            }
        }
        self.objects.push(ObjectDesc {
            span,
            shape: ShapeDesc::Triangles { first: index, count: 1 },
            color,
            names,
        });
    }
}

/// A recognized line with errors in it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unreadable<'a> {
    /// What its identifier introduces (`C` and `c` are told apart).
    pub element: Element,
    /// The name it defines, when it is a material or texture line and the name was readable.
    pub name: Option<&'a str>,
    /// Its line number.
    pub line: u32,
}

/// `A ratio rgb`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AmbientDesc {
    /// The identifier's span.
    pub span: Span,
    /// Brightness.
    pub ratio: Spanned<f64>,
    /// Color.
    pub color: Spanned<Rgb>,
}

/// `C`/`c position orientation fov [samples] [bounces] [threads]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraDesc {
    /// The identifier's span.
    pub span: Span,
    /// True for the older subject's `c` (may repeat), false for `C`.
    pub lowercase: bool,
    /// Eye position.
    pub position: Spanned<[f64; 3]>,
    /// Viewing direction as written.
    pub orientation: Spanned<[f64; 3]>,
    /// Horizontal field of view, degrees.
    pub fov: Spanned<f64>,
    /// Samples per pixel.
    pub samples: Option<Spanned<i64>>,
    /// Reflection bounces.
    pub bounces: Option<Spanned<i64>>,
    /// Render threads.
    pub threads: Option<Spanned<i64>>,
}

/// `L`/`l position intensity [rgb] [radius]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightDesc {
    /// The identifier's span.
    pub span: Span,
    /// Position.
    pub position: Spanned<[f64; 3]>,
    /// Brightness.
    pub intensity: Spanned<f64>,
    /// Color, if written.
    pub color: Option<Spanned<Rgb>>,
    /// Radius of a sphere light, if written.
    pub radius: Option<Spanned<f64>>,
}

/// `DOF aperture_radius focus_distance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthOfFieldDesc {
    /// The identifier's span.
    pub span: Span,
    /// Radius of the lens disc.
    pub aperture: Spanned<f64>,
    /// Distance along the view direction that is in focus.
    pub focus: Spanned<f64>,
}

/// `R width height`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResolutionDesc {
    /// The identifier's span.
    pub span: Span,
    /// Width in pixels.
    pub width: Spanned<i64>,
    /// Height in pixels.
    pub height: Spanned<i64>,
}

/// Which entries of [`SceneDesc::object_names`] belong to an object (at most 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NameRange {
    /// Index of the first name.
    pub start: u32,
    /// How many names (0..=3).
    pub count: u8,
}

impl NameRange {
    /// The names of this range in `desc`.
    pub fn of<'d, 'a>(self, desc: &'d SceneDesc<'a>) -> &'d [Spanned<&'a str>] {
        let start = self.start as usize;
        desc.object_names
            .get(start..start + usize::from(self.count))
            .unwrap_or(&[])
    }
}

/// An object line: shape fields, then `rgb [material] [texture] [texture]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectDesc {
    /// The identifier's span.
    pub span: Span,
    /// The shape's own fields.
    pub shape: ShapeDesc,
    /// The object's color.
    pub color: Spanned<Rgb>,
    /// Its material and texture names.
    pub names: NameRange,
}

/// The fields of each shape as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShapeDesc {
    /// `sp center diameter`.
    Sphere {
        /// Center.
        center: Spanned<[f64; 3]>,
        /// Diameter.
        diameter: Spanned<f64>,
    },
    /// `pl point normal`.
    Plane {
        /// A point of the plane.
        point: Spanned<[f64; 3]>,
        /// Normal as written.
        normal: Spanned<[f64; 3]>,
    },
    /// `cy center axis diameter height`.
    Cylinder {
        /// Midpoint of the axis.
        center: Spanned<[f64; 3]>,
        /// Axis as written.
        axis: Spanned<[f64; 3]>,
        /// Diameter.
        diameter: Spanned<f64>,
        /// Height.
        height: Spanned<f64>,
    },
    /// `co apex axis radius height`.
    Cone {
        /// Apex.
        apex: Spanned<[f64; 3]>,
        /// Axis (apex to base) as written.
        axis: Spanned<[f64; 3]>,
        /// Base radius.
        radius: Spanned<f64>,
        /// Height.
        height: Spanned<f64>,
    },
    /// Consecutive `tr` lines with the same color and names, as one object
    /// (its span and color span are the first line's): the triangles
    /// `first .. first + count` of [`SceneDesc::triangles`].
    Triangles {
        /// Index of the run's first triangle.
        first: u32,
        /// Number of triangles (at least 1).
        count: u32,
    },
    /// `sq center normal side`.
    Square {
        /// Center.
        center: Spanned<[f64; 3]>,
        /// Normal as written.
        normal: Spanned<[f64; 3]>,
        /// Edge length.
        side: Spanned<f64>,
    },
    /// `mesh path position orientation scale`.
    Mesh {
        /// Index of the model's path in [`SceneDesc::mesh_paths`].
        path: u32,
        /// Where the model's origin goes.
        position: Spanned<[f64; 3]>,
        /// The direction the model's +Y is turned to, as written.
        orientation: Spanned<[f64; 3]>,
        /// Uniform scale.
        scale: Spanned<f64>,
    },
}

impl ShapeDesc {
    /// What its line's identifier introduces.
    pub fn kind(&self) -> Element {
        match self {
            ShapeDesc::Sphere { .. } => Element::Sphere,
            ShapeDesc::Plane { .. } => Element::Plane,
            ShapeDesc::Cylinder { .. } => Element::Cylinder,
            ShapeDesc::Cone { .. } => Element::Cone,
            ShapeDesc::Triangles { .. } => Element::Triangle,
            ShapeDesc::Square { .. } => Element::Square,
            ShapeDesc::Mesh { .. } => Element::Mesh,
        }
    }

    /// The element's name in messages ("sphere"), from the element docs.
    pub fn element(&self) -> &'static str {
        elements::name(self.kind())
    }
}

/// `M name rgb reflection`, `MA name rgb reflection diffuse specular
/// shininess` or `mat name rgb metallic roughness ior transmission
/// emission_strength emission_rgb`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaterialDesc<'a> {
    /// The identifier's span.
    pub span: Span,
    /// The name.
    pub name: Spanned<&'a str>,
    /// Base color.
    pub color: Spanned<Rgb>,
    /// The fields after the color.
    pub kind: MaterialDescKind,
}

/// The fields of each material kind after its color.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MaterialDescKind {
    /// `M` (no `advanced`) and `MA`.
    Classic {
        /// Mirror reflection.
        reflection: Spanned<f64>,
        /// `MA` only: diffuse, specular, shininess.
        advanced: Option<AdvancedMaterialDesc>,
    },
    /// `mat`.
    Physical(PhysicalMaterialDesc),
}

/// The fields of `mat` after its color.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalMaterialDesc {
    /// How much of the opaque part is metal.
    pub metallic: Spanned<f64>,
    /// Microfacet roughness.
    pub roughness: Spanned<f64>,
    /// Index of refraction.
    pub ior: Spanned<f64>,
    /// How much of the surface is glass.
    pub transmission: Spanned<f64>,
    /// Emitted radiance scale.
    pub emission_strength: Spanned<f64>,
    /// Emitted color.
    pub emission_color: Spanned<Rgb>,
}

/// The three extra fields of `MA`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdvancedMaterialDesc {
    /// Diffuse weight.
    pub diffuse: Spanned<f64>,
    /// Specular weight.
    pub specular: Spanned<f64>,
    /// Phong exponent.
    pub shininess: Spanned<f64>,
}

/// A texture or bump map line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextureDesc<'a> {
    /// The identifier's span.
    pub span: Span,
    /// The name.
    pub name: Spanned<&'a str>,
    /// The kind-specific fields.
    pub kind: TextureDescKind<'a>,
}

/// The fields of each texture kind as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TextureDescKind<'a> {
    /// `TF name path [scale]`.
    Image {
        /// Image path as written.
        path: Spanned<&'a str>,
        /// Scale, if written.
        scale: Option<Spanned<f64>>,
    },
    /// `TC name rgb rgb scale`.
    Checker {
        /// Even cells.
        even: Spanned<Rgb>,
        /// Odd cells.
        odd: Spanned<Rgb>,
        /// Cube edge.
        scale: Spanned<f64>,
    },
    /// `TUC name rgb rgb scale`.
    UvChecker {
        /// Even cells.
        even: Spanned<Rgb>,
        /// Odd cells.
        odd: Spanned<Rgb>,
        /// Cells each way.
        scale: Spanned<f64>,
    },
    /// `B name path [strength]`.
    Bump {
        /// Image path as written.
        path: Spanned<&'a str>,
        /// Strength, if written.
        strength: Option<Spanned<f64>>,
    },
}

impl TextureDescKind<'_> {
    /// What its line's identifier introduces.
    pub fn kind(&self) -> Element {
        match self {
            TextureDescKind::Image { .. } => Element::ImageTexture,
            TextureDescKind::Checker { .. } => Element::CheckerTexture,
            TextureDescKind::UvChecker { .. } => Element::UvCheckerTexture,
            TextureDescKind::Bump { .. } => Element::BumpMap,
        }
    }

    /// The element's name in messages, from the element docs.
    pub fn element(&self) -> &'static str {
        elements::name(self.kind())
    }

    /// True for bump maps (`B`), false for color textures.
    pub fn is_bump(&self) -> bool {
        matches!(self, TextureDescKind::Bump { .. })
    }
}
