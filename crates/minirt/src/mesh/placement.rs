//! Where a `mesh` line puts its model (docs/format.md, "Scene-wide elements", "Objects"): each vertex v becomes
//! `position + scale · Rot(v)`, Rot being the smallest rotation taking +Y
//! to the orientation. Worked out in f64, rounded to f32 once per vertex.

use super::obj::ObjModel;
use super::TriangleMesh;
use glam::{DQuat, DVec3};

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
    pub fn place(&self, model: &ObjModel) -> TriangleMesh {
        let rotation = self.rotation();
        TriangleMesh {
            positions: model
                .positions
                .iter()
                .map(|&v| (self.position + rotation * v * self.scale).as_vec3())
                .collect(),
            normals: model
                .normals
                .iter()
                .map(|&n| (rotation * n).normalize().as_vec3())
                .collect(),
            uvs: model.uvs.clone(),
            triangles: model.triangles.clone(),
            normal_triangles: model.normal_triangles.clone(),
            uv_triangles: model.uv_triangles.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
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
