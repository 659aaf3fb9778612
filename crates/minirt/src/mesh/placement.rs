//! Where a `mesh` line puts its model (docs/format.md, "Scene-wide elements", "Objects"): each vertex v becomes
//! `position + scale · Rot(v)`, Rot being the smallest rotation taking +Y
//! to the orientation. Worked out in f64, rounded to f32 once per vertex.

use super::obj::ObjModel;
use super::{CornerIndices, TriangleMesh};
use glam::{DQuat, DVec3};
use std::sync::Arc;

/// The placement of a model: translation, orientation of its +Y, uniform scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// Where the model's origin goes.
    pub position: DVec3,
    /// Unit direction the model's +Y axis is turned to.
    pub orientation: DVec3,
    /// Uniform scale, > 0.
    pub scale: f64,
}

impl Placement {
    /// The smallest rotation taking +Y to the orientation (a half turn about
    /// +X when the orientation is −Y).
    pub fn rotation(&self) -> DQuat {
        if self.orientation.dot(DVec3::Y) < -1.0 + 1e-12 {
            return DQuat::from_rotation_x(std::f64::consts::PI);
        }
        DQuat::from_rotation_arc(DVec3::Y, self.orientation)
    }

    /// Where model point `v` goes.
    pub fn point(&self, v: DVec3) -> DVec3 {
        self.position + self.rotation() * v * self.scale
    }

    /// The model placed in the scene: positions moved, rotated and scaled,
    /// normals rotated (a uniform scale leaves them parallel) and normalized.
    /// The model's (u, v) and index lists are moved into the mesh when no one
    /// else holds the model, copied otherwise.
    pub fn place(&self, model: Arc<ObjModel>) -> TriangleMesh {
        let rotation = self.rotation();
        let positions = model
            .positions
            .iter()
            .map(|&v| (self.position + rotation * v * self.scale).as_vec3())
            .collect();
        let normals = model
            .normals
            .iter()
            .map(|&n| (rotation * n).normalize().as_vec3())
            .collect();
        let (uvs, normal_indices, uv_indices, triangles) = match Arc::try_unwrap(model) {
            Ok(model) => (
                model.uvs,
                CornerIndices::of(model.normal_triangles, &model.triangles),
                CornerIndices::of(model.uv_triangles, &model.triangles),
                model.triangles,
            ),
            Err(shared) => (
                shared.uvs.clone(),
                CornerIndices::copied(&shared.normal_triangles, &shared.triangles),
                CornerIndices::copied(&shared.uv_triangles, &shared.triangles),
                shared.triangles.clone(),
            ),
        };
        TriangleMesh {
            positions,
            normals,
            uvs,
            triangles,
            normal_indices,
            uv_indices,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::NO_INDEX;

    fn near(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn a_model_moved_or_shared_places_the_same_mesh() {
        let model = crate::mesh::read_obj(
            b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\nvt 0 0\n\
              f 1//1 2//2 3//1\nf 2/1 4/1 3/1\n",
        )
        .expect("a model");
        let placement = Placement {
            position: DVec3::new(1.0, 2.0, 3.0),
            orientation: DVec3::X,
            scale: 2.0,
        };
        let moved = placement.place(Arc::new(model.clone()));
        let shared = Arc::new(model);
        let copied = placement.place(Arc::clone(&shared));
        assert_eq!(moved, copied);
        assert_eq!(moved.triangles, shared.triangles);
        assert_eq!(moved.corner_normals(1), None, "the second face has no normals");
        assert!(moved.corner_normals(0).is_some());
        assert_eq!(
            moved.uv_indices,
            CornerIndices::PerTriangle(vec![[NO_INDEX; 3], [0, 0, 0]])
        );
    }

    #[test]
    fn up_is_identity_and_other_orientations_turn_y_onto_them() {
        let keep = Placement {
            position: DVec3::ZERO,
            orientation: DVec3::Y,
            scale: 1.0,
        };
        assert!(near(keep.point(DVec3::new(1.0, 2.0, 3.0)), DVec3::new(1.0, 2.0, 3.0)));
        for orientation in [DVec3::X, DVec3::Z, DVec3::NEG_Y, DVec3::new(1.0, 1.0, 0.0).normalize()] {
            let placement = Placement {
                position: DVec3::new(5.0, -1.0, 2.0),
                orientation,
                scale: 2.0,
            };
            assert!(near(placement.point(DVec3::Y), placement.position + orientation * 2.0));
        }
        // The smallest rotation leaves the axis perpendicular to both unchanged.
        let tipped = Placement {
            position: DVec3::ZERO,
            orientation: DVec3::X,
            scale: 1.0,
        };
        assert!(near(tipped.point(DVec3::Z), DVec3::Z));
        assert!(near(tipped.point(DVec3::X), DVec3::NEG_Y));
    }
}
