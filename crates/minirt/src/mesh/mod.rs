//! Triangle meshes: the shared storage of every triangle in a scene, the
//! OBJ reader that fills it from a model file, and the placement that puts
//! a model into the scene.
//!
//! A mesh holds flat arrays — positions, optional normals, optional (u, v)
//! — and one index triple per triangle into each (pbrt-v4's layout): a
//! triangle is `(mesh, index)`, never three vertices copied inline. The
//! scene's own `tr` lines are stored the same way (each run of consecutive
//! `tr` lines that look the same is one mesh), so a million triangles cost
//! 48 bytes each instead of an object each.
//!
//! Positions and normals are f32, the render precision: the reader keeps
//! what it reads in f64, [`Placement::place`] transforms in f64 and rounds
//! once, exactly as a `tr` vertex is rounded.
//!
//! This module imports nothing else of the crate: the resolve stage
//! (`scene`) fills meshes, the geometry builds a BVH over them, and both
//! share one [`TriangleMesh`] through an `Arc`.

mod corner_indices;
pub mod obj;
mod obj_chunks;
mod obj_read;
mod placement;

pub use corner_indices::CornerIndices;
pub use obj::{ObjError, ObjModel, MAX_OBJ_TRIANGLES, MAX_OBJ_VERTICES};
pub use obj_read::{read_obj, read_well_formed_obj};
pub use placement::Placement;

use glam::{DVec3, Vec2, Vec3};

/// An index entry meaning "this corner has no normal / no (u, v)".
pub const NO_INDEX: u32 = u32::MAX;

/// Below this sine of the angle between two edges a triangle counts as flat.
const FLAT_TRIANGLE_SINE: f64 = 1e-12;

/// True when the triangle `a b c` has (numerically) no area: the rule for
/// both `tr` lines (an error) and model faces (skipped with a warning).
pub fn is_flat([a, b, c]: [DVec3; 3]) -> bool {
    let first = b - a;
    let second = c - a;
    let scale = first.length() * second.length();
    let area = first.cross(second).length();
    !(scale > 0.0 && area.is_finite() && area > FLAT_TRIANGLE_SINE * scale)
}

/// Triangles over shared vertex arrays. Every index is in range (the
/// constructors' callers guarantee it: the OBJ reader checks each one).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions, in scene coordinates.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals, in scene coordinates (empty when no face has any).
    pub normals: Vec<Vec3>,
    /// Vertex texture coordinates (empty when no face has any).
    pub uvs: Vec<Vec2>,
    /// For each triangle, its three corners' indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Which entries of `normals` each triangle's corners use (a face
    /// without normals is shaded flat).
    pub normal_indices: CornerIndices,
    /// Which entries of `uvs` each triangle's corners use (a face without
    /// (u, v) gets a `tr`'s barycentric ones).
    pub uv_indices: CornerIndices,
}

impl TriangleMesh {
    /// Unconnected triangles (the scene's `tr` lines): three positions each.
    pub fn from_triangles(triangles: impl IntoIterator<Item = [Vec3; 3]>) -> TriangleMesh {
        let mut mesh = TriangleMesh::default();
        for corners in triangles {
            let first = mesh.positions.len() as u32;
            mesh.positions.extend(corners);
            mesh.triangles.push([first, first + 1, first + 2]);
        }
        mesh
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The corners of triangle `k`.
    #[inline]
    pub fn corners(&self, k: usize) -> [Vec3; 3] {
        self.triangles[k].map(|index| self.positions[index as usize])
    }

    /// The vertex normals of triangle `k`, when its face has them.
    #[inline]
    pub fn corner_normals(&self, k: usize) -> Option<[Vec3; 3]> {
        let indices = self.normal_indices.of_triangle(k, self.triangles[k])?;
        Some(indices.map(|index| self.normals[index as usize]))
    }

    /// The (u, v) of triangle `k`'s corners, when its face has them.
    #[inline]
    pub fn corner_uvs(&self, k: usize) -> Option<[Vec2; 3]> {
        let indices = self.uv_indices.of_triangle(k, self.triangles[k])?;
        Some(indices.map(|index| self.uvs[index as usize]))
    }

    /// The smallest and largest coordinates of the vertices the triangles
    /// use; `None` for a mesh without triangles.
    pub fn extent(&self) -> Option<(Vec3, Vec3)> {
        let mut corners = self
            .triangles
            .iter()
            .flatten()
            .map(|&index| self.positions[index as usize]);
        let first = corners.next()?;
        Some(corners.fold((first, first), |(low, high), p| (low.min(p), high.max(p))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_triangles() {
        let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
        assert!(!is_flat([v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)]));
        assert!(is_flat([v(0., 0., 0.), v(1., 1., 1.), v(2., 2., 2.)]));
        assert!(is_flat([v(1., 2., 3.), v(1., 2., 3.), v(0., 1., 0.)]));
        assert!(!is_flat([v(0., 0., 0.), v(1e-3, 0., 0.), v(0., 1e-3, 0.)]));
    }

    #[test]
    fn unconnected_triangles_get_three_vertices_each() {
        let mesh = TriangleMesh::from_triangles([[Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::ONE]]);
        assert_eq!(mesh.triangle_count(), 2);
        assert_eq!(mesh.corners(1), [Vec3::Z, Vec3::X, Vec3::ONE]);
        assert_eq!(mesh.corner_normals(0), None);
        assert_eq!(mesh.extent(), Some((Vec3::ZERO, Vec3::ONE)));
    }
}
