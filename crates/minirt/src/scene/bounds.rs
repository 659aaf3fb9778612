//! Where a scene's objects are: the axis-aligned box of each bounded shape
//! and of all of them, in scene units (f64, as written), from
//! [`crate::extent`]. The turntable's default pivot (`orbit`), the path
//! mode's light units and the check that the camera sees something use it.
//! Planes are unbounded and left out.

use super::model::{Scene, Shape};
use crate::extent;
pub use crate::extent::Bounds;
use crate::mesh::TriangleMesh;
use std::sync::Arc;

/// The bounding box of one shape, `None` for an unbounded one (a plane);
/// a mesh's vertices are in `meshes` (the scene's). A new shape adds its
/// arm here (and its extent in [`crate::extent`]). Spheres, cylinders,
/// cones and meshes (`tr` lines, models) get their exact box; a square the
/// box of the circle through its corners.
pub fn shape_bounds(shape: &Shape, meshes: &[Arc<TriangleMesh>]) -> Option<Bounds> {
    match *shape {
        Shape::Sphere { center, radius } => Some(extent::sphere(center, radius)),
        Shape::Plane { .. } => None,
        Shape::Cylinder {
            center,
            axis,
            radius,
            height,
        } => Some(extent::cylinder(center, axis, radius, height)),
        Shape::Cone {
            apex,
            axis,
            radius,
            height,
        } => Some(extent::cone(apex, axis, radius, height)),
        Shape::Mesh { mesh, .. } => {
            let (low, high) = meshes.get(mesh.0 as usize)?.extent()?;
            Bounds::of_points(&[low.as_dvec3(), high.as_dvec3()])
        }
        Shape::Square { center, normal, side } => Some(extent::square(center, normal, side)),
    }
}

/// The bounding box of all of the scene's bounded objects (every object
/// but planes), or `None` when it has none.
pub fn scene_bounds(scene: &Scene) -> Option<Bounds> {
    scene
        .objects
        .iter()
        .filter_map(|object| shape_bounds(&object.shape, &scene.meshes))
        .reduce(Bounds::union)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Rgb, SceneBuilder};
    use glam::DVec3;

    const WHITE: Rgb = Rgb([255, 255, 255]);

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    fn bounds(shape: Shape) -> Bounds {
        shape_bounds(&shape, &[]).expect("bounded")
    }

    #[test]
    fn every_bounded_shape_has_its_box_and_a_plane_none() {
        let sphere = bounds(Shape::Sphere {
            center: DVec3::new(1.0, 2.0, 3.0),
            radius: 2.0,
        });
        assert_eq!(
            (sphere.min, sphere.max),
            (DVec3::new(-1.0, 0.0, 1.0), DVec3::new(3.0, 4.0, 5.0))
        );
        let upright = bounds(Shape::Cylinder {
            center: DVec3::ZERO,
            axis: DVec3::Y,
            radius: 1.0,
            height: 4.0,
        });
        assert_eq!(
            (upright.min, upright.max),
            (DVec3::new(-1.0, -2.0, -1.0), DVec3::new(1.0, 2.0, 1.0))
        );
        let cone = bounds(Shape::Cone {
            apex: DVec3::ZERO,
            axis: DVec3::NEG_Y,
            radius: 1.0,
            height: 3.0,
        });
        assert_eq!(
            (cone.min, cone.max),
            (DVec3::new(-1.0, -3.0, -1.0), DVec3::new(1.0, 0.0, 1.0))
        );
        let scene = SceneBuilder::new()
            .triangle(
                [DVec3::ZERO, DVec3::new(2.0, -1.0, 0.0), DVec3::new(0.0, 1.0, 5.0)],
                WHITE,
            )
            .build();
        let triangle = shape_bounds(&scene.objects[0].shape, &scene.meshes).expect("bounded");
        assert_eq!(
            (triangle.min, triangle.max),
            (DVec3::new(0.0, -1.0, 0.0), DVec3::new(2.0, 1.0, 5.0))
        );
        let floor_tile = bounds(Shape::Square {
            center: DVec3::ZERO,
            normal: DVec3::Y,
            side: 2.0,
        });
        assert!(close(floor_tile.max, DVec3::new(2f64.sqrt(), 0.0, 2f64.sqrt())));
        assert_eq!(
            shape_bounds(
                &Shape::Plane {
                    point: DVec3::ZERO,
                    normal: DVec3::Y
                },
                &[]
            ),
            None
        );
    }

    #[test]
    fn a_tilted_cylinder_s_box_holds_its_cap_rims_exactly() {
        let axis = DVec3::new(1.0, 1.0, 0.0).normalize();
        let box_ = bounds(Shape::Cylinder {
            center: DVec3::ZERO,
            axis,
            radius: 1.0,
            height: 2.0,
        });
        // The rim of the top cap reaches furthest along +x at the cap's centre
        // plus the radius along the cap's direction closest to +x.
        let towards_x = (DVec3::X - axis * axis.x).normalize();
        assert!((box_.max.x - (axis.x + towards_x.x)).abs() < 1e-12);
        assert!((box_.max.z - 1.0).abs() < 1e-12);
    }
}
