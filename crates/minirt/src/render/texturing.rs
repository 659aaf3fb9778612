//! Surface appearance from textures: the base color of a point (`TF`, `TC`,
//! `TUC`) and the bump-mapped shading normal (`B`). Built once from the
//! scene's textures and images; read-only while rendering.

use crate::geometry::SurfacePoint;
use crate::scene::{BumpId, Scene, TextureId};
use glam::Vec3;

/// The textures and bump maps of a scene, ready to sample.
#[derive(Debug, Clone, Default)]
pub struct Texturing {}

impl Texturing {
    /// Prepares every texture and bump map of `scene`.
    pub fn new(scene: &Scene) -> Self {
        let _ = scene;
        Texturing {}
    }

    /// The color of `texture` at `surface` (its `mapping` decides how (u, v)
    /// are used: `TUC` checks (u, v) on spheres only, `TF` tiles planar ones).
    pub fn color(&self, texture: TextureId, surface: &SurfacePoint) -> Vec3 {
        let _ = (texture, surface);
        Vec3::splat(0.5)
    }

    /// The shading normal at `surface` tilted by `bump`; `normal` is the
    /// normal before bumping (unit, facing the viewer). Returns a unit vector.
    pub fn bump(&self, bump: BumpId, surface: &SurfacePoint, normal: Vec3) -> Vec3 {
        let _ = (bump, surface);
        normal
    }
}
