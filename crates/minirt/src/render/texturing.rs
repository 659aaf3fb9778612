//! Surface appearance from textures: the base color of a point (`TF`, `TC`,
//! `TUC`) and the bump-mapped shading normal (`B`). Built once from the
//! scene's textures and images; read-only while rendering.
//!
//! How each kind uses a [`SurfacePoint`] (docs/textures.md; `docs/textures.md`):
//! - `TC`: solid checker of the world point nudged along the outward normal.
//! - `TUC`: (u, v) checker wherever (u, v) lie in [0, 1] ([`UvMapping::Sphere`],
//!   [`UvMapping::Unit`] and [`UvMapping::UnitUp`]: spheres, cylinder and
//!   cone sides, triangles, squares); `TC` on world-unit coordinates
//!   ([`UvMapping::Planar`]: planes, caps).
//! - `TF`: bilinear image lookup. [`UvMapping::Sphere`], [`UvMapping::Unit`]
//!   and [`UvMapping::UnitUp`] use (u, v) ∈ [0, 1], wrapping u and clamping
//!   v; [`UvMapping::Planar`] (world units) tiles the image every `scale`
//!   units, wrapping both. Image columns grow with u; rows grow with v, row
//!   0 at v = 0 (the north pole on spheres, the top of an upright cylinder),
//!   except on [`UvMapping::UnitUp`] (triangles, mesh faces, squares), where
//!   row 0 is at v = 1, as docs/format.md prescribes. Colors are used as they are.
//! - `B`: luminance gradient, see [`bump`]; on planar mappings the height
//!   image tiles every [`PLANAR_BUMP_SPAN`] world units.

mod bump;
mod checker;
mod image_map;

pub use bump::RELIEF;
pub use checker::SOLID_NUDGE;
pub use image_map::{ColorMap, HeightMap, VerticalEdge, LUMINANCE_WEIGHTS};

use crate::geometry::{SurfacePoint, UvMapping};
use crate::scene::{BumpId, ImageId, Scene, TextureKind};
use glam::{Vec2, Vec3};

/// World units one copy of a bump image spans on planes, squares and caps
/// (the same as a `TF` texture's default scale, so the two line up by default).
pub const PLANAR_BUMP_SPAN: f32 = 10.0;

/// The color returned for a texture id the scene does not have (never
/// produced by the resolver; shown instead of panicking).
const MISSING_TEXTURE_COLOR: Vec3 = Vec3::new(1.0, 0.0, 1.0);

/// The textures and bump maps of a scene, ready to sample.
#[derive(Debug, Clone, Default)]
pub struct Texturing {
    textures: Vec<PreparedTexture>,
    bumps: Vec<PreparedBump>,
    color_maps: Vec<ColorMap>,
    height_maps: Vec<HeightMap>,
}

/// One color texture with its parameters in f32.
#[derive(Debug, Clone, Copy)]
enum PreparedTexture {
    /// `TF`: index into `color_maps`, world units per copy on planar mappings.
    Image { map: usize, scale: f32 },
    /// `TC`: cube edge `scale`.
    Checker { even: Vec3, odd: Vec3, scale: f32 },
    /// `TUC`: `scale` cells around a sphere and pole to pole.
    UvChecker { even: Vec3, odd: Vec3, scale: f32 },
    /// A texture naming an image the scene does not have.
    Missing,
}

/// One bump map: index into `height_maps` and its strength.
#[derive(Debug, Clone, Copy)]
struct PreparedBump {
    map: Option<usize>,
    strength: f32,
}

impl Texturing {
    /// Prepares every texture and bump map of `scene`: each image used as a
    /// color texture is converted once, each used as a bump map has its
    /// luminance computed once.
    pub fn new(scene: &Scene) -> Self {
        let mut texturing = Texturing::default();
        let mut color_map_of_image: Vec<Option<usize>> = vec![None; scene.images.len()];
        let mut height_map_of_image: Vec<Option<usize>> = vec![None; scene.images.len()];
        for texture in &scene.textures {
            let prepared = match texture.kind {
                TextureKind::Image { image, scale } => {
                    let map = cached_map(
                        &mut color_map_of_image,
                        &mut texturing.color_maps,
                        scene,
                        image,
                        ColorMap::colors,
                    );
                    match map {
                        Some(map) => PreparedTexture::Image {
                            map,
                            scale: scale as f32,
                        },
                        None => PreparedTexture::Missing,
                    }
                }
                TextureKind::Checker { even, odd, scale } => PreparedTexture::Checker {
                    even: even.to_unit(),
                    odd: odd.to_unit(),
                    scale: scale as f32,
                },
                TextureKind::UvChecker { even, odd, scale } => PreparedTexture::UvChecker {
                    even: even.to_unit(),
                    odd: odd.to_unit(),
                    scale: scale as f32,
                },
            };
            texturing.textures.push(prepared);
        }
        for bump in &scene.bumps {
            let map = cached_map(
                &mut height_map_of_image,
                &mut texturing.height_maps,
                scene,
                bump.image,
                HeightMap::luminance,
            );
            texturing.bumps.push(PreparedBump {
                map,
                strength: bump.strength as f32,
            });
        }
        texturing
    }

    /// The color of `texture` at `surface` (its `mapping` decides how (u, v)
    /// are used: `TUC` checks (u, v) on spheres only, `TF` tiles planar ones).
    pub fn color(&self, texture: crate::scene::TextureId, surface: &SurfacePoint) -> Vec3 {
        let Some(prepared) = self.textures.get(texture.0 as usize) else {
            return MISSING_TEXTURE_COLOR;
        };
        match *prepared {
            PreparedTexture::Checker { even, odd, scale } => {
                pick(checker::solid_is_odd(surface.point, surface.normal, scale), even, odd)
            }
            PreparedTexture::UvChecker { even, odd, scale } => {
                let odd_cell = match surface.mapping {
                    UvMapping::Sphere | UvMapping::Unit | UvMapping::UnitUp => checker::uv_is_odd(surface.uv, scale),
                    UvMapping::Planar => checker::solid_is_odd(surface.point, surface.normal, scale),
                };
                pick(odd_cell, even, odd)
            }
            PreparedTexture::Image { map, scale } => {
                let placement = place(surface, scale);
                self.color_maps[map].sample(placement.at.x, placement.at.y, placement.edge)
            }
            PreparedTexture::Missing => MISSING_TEXTURE_COLOR,
        }
    }

    /// The shading normal at `surface` tilted by `bump`; `normal` is the
    /// normal before bumping (unit, facing the viewer). Returns a unit vector.
    /// A flat bump image returns `normal` unchanged, bit for bit.
    pub fn bump(&self, bump: BumpId, surface: &SurfacePoint, normal: Vec3) -> Vec3 {
        let Some(PreparedBump {
            map: Some(map),
            strength,
        }) = self.bumps.get(bump.0 as usize).copied()
        else {
            return normal;
        };
        let placement = place(surface, PLANAR_BUMP_SPAN);
        let (along_columns, along_rows) =
            self.height_maps[map].gradient(placement.at.x, placement.at.y, placement.edge);
        // Image columns grow with u; rows grow with v, or against it where
        // row 0 is at v = 1.
        let gradient = match surface.mapping {
            UvMapping::UnitUp => (along_columns, -along_rows),
            _ => (along_columns, along_rows),
        };
        bump::tilt_normal(
            normal,
            surface.normal,
            surface.tangent,
            surface.bitangent,
            gradient,
            strength,
        )
    }
}

/// Where on one copy of an image a surface point falls: (x, y) with x along
/// the image's columns and y down its rows, both spanning [0, 1] per copy.
#[derive(Debug, Clone, Copy)]
struct ImagePlacement {
    /// Image coordinates.
    at: Vec2,
    /// Whether rows wrap (tiling) or clamp.
    edge: VerticalEdge,
}

/// The image placement of `surface`; `planar_span` is the world size of one
/// copy on planar mappings.
fn place(surface: &SurfacePoint, planar_span: f32) -> ImagePlacement {
    let uv = surface.uv;
    match surface.mapping {
        UvMapping::Sphere | UvMapping::Unit => ImagePlacement {
            at: uv,
            edge: VerticalEdge::Clamp,
        },
        UvMapping::UnitUp => ImagePlacement {
            at: Vec2::new(uv.x, 1.0 - uv.y),
            edge: VerticalEdge::Clamp,
        },
        UvMapping::Planar => ImagePlacement {
            at: uv / planar_span,
            edge: VerticalEdge::Wrap,
        },
    }
}

/// The odd color for odd cells, the even one otherwise.
fn pick(odd_cell: bool, even: Vec3, odd: Vec3) -> Vec3 {
    if odd_cell {
        odd
    } else {
        even
    }
}

/// The index in `maps` of `image` converted with `convert`, converting it on
/// first use; `None` if the scene has no such image.
fn cached_map<T>(
    cache: &mut [Option<usize>],
    maps: &mut Vec<T>,
    scene: &Scene,
    image: ImageId,
    convert: impl Fn(&crate::scene::Image) -> T,
) -> Option<usize> {
    let index = image.0 as usize;
    let source = scene.images.get(index)?;
    if let Some(existing) = cache[index] {
        return Some(existing);
    }
    maps.push(convert(source));
    cache[index] = Some(maps.len() - 1);
    cache[index]
}

#[cfg(test)]
mod tests;
