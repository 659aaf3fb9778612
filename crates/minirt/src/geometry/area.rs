//! Points spread uniformly over a bounded shape's surface, for emissive
//! objects in path mode (docs/format.md ("Path mode"): they are sampled directly). An
//! [`AreaSampler`] is built once per emissive object: it knows the shape's
//! total area and, for meshes, the running sum of its triangles' areas.
//! Each point comes with the outward normal the shape's hits report there.

use super::frame::tangent_frame;
use super::{warp, Cone, Cylinder, Shape, Sphere, Square};
use crate::maths;
use crate::mesh::TriangleMesh;
use glam::Vec3;
use std::f32::consts::{PI, TAU};
use std::sync::Arc;

/// A point on a surface and its outward normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaSample {
    /// The point.
    pub point: Vec3,
    /// The unit outward normal there.
    pub normal: Vec3,
}

/// Uniform sampling of one shape's surface.
#[derive(Debug, Clone)]
pub struct AreaSampler {
    part: Part,
    area: f32,
}

#[derive(Debug, Clone)]
enum Part {
    Sphere(Sphere),
    /// Side, then each cap, chosen by area.
    Cylinder(Cylinder),
    /// Side, then the base.
    Cone(Cone),
    Square(Square),
    /// Triangles chosen by area: `cumulative[k]` is the area of triangles `0..=k`.
    Triangles {
        mesh: Arc<TriangleMesh>,
        cumulative: Vec<f32>,
    },
}

impl AreaSampler {
    /// The sampler of `shape`; `None` for a plane (unbounded) or a shape
    /// without area.
    pub fn new(shape: &Shape) -> Option<AreaSampler> {
        let (part, area) = match shape {
            Shape::Plane(_) => return None,
            Shape::Sphere(sphere) => (Part::Sphere(*sphere), 4.0 * PI * sphere.radius * sphere.radius),
            Shape::Cylinder(cylinder) => (Part::Cylinder(*cylinder), cylinder_areas(cylinder).iter().sum()),
            Shape::Cone(cone) => (Part::Cone(*cone), cone_areas(cone).iter().sum()),
            Shape::Square(square) => (Part::Square(*square), 4.0 * square.half_side * square.half_side),
            Shape::Triangle(triangle) => {
                let mesh = Arc::new(TriangleMesh::from_triangles([triangle.vertices]));
                triangles(mesh)
            }
            Shape::Mesh(mesh) => triangles(mesh.data().clone()),
        };
        (area > 0.0 && area.is_finite()).then_some(AreaSampler { part, area })
    }

    /// The total area.
    pub fn area(&self) -> f32 {
        self.area
    }

    /// A point uniform in area: `pick` chooses the part (or triangle), `u` the point on it.
    pub fn sample(&self, pick: f32, u: (f32, f32)) -> AreaSample {
        match &self.part {
            Part::Sphere(sphere) => {
                let normal = warp::uniform_sphere(u);
                AreaSample {
                    point: sphere.center + normal * sphere.radius,
                    normal,
                }
            }
            Part::Cylinder(cylinder) => sample_cylinder(cylinder, pick, u),
            Part::Cone(cone) => sample_cone(cone, pick, u),
            Part::Square(square) => {
                let (tangent, bitangent) = square.edges;
                let (a, b) = (
                    (2.0 * u.0 - 1.0) * square.half_side,
                    (2.0 * u.1 - 1.0) * square.half_side,
                );
                AreaSample {
                    point: square.center + tangent * a + bitangent * b,
                    normal: square.normal,
                }
            }
            Part::Triangles { mesh, cumulative } => {
                let target = pick * self.area;
                let k = cumulative
                    .partition_point(|&sum| sum <= target)
                    .min(cumulative.len() - 1);
                let [a, b, c] = mesh.corners(k);
                let (wb, wc) = warp::uniform_triangle(u);
                AreaSample {
                    point: a + (b - a) * wb + (c - a) * wc,
                    normal: (b - a).cross(c - a).normalize_or_zero(),
                }
            }
        }
    }
}

/// The sampler parts of a mesh: its triangles' running areas.
fn triangles(mesh: Arc<TriangleMesh>) -> (Part, f32) {
    let mut total = 0.0f64;
    let cumulative: Vec<f32> = (0..mesh.triangle_count())
        .map(|k| {
            let [a, b, c] = mesh.corners(k);
            total += f64::from(0.5 * (b - a).cross(c - a).length());
            total as f32
        })
        .collect();
    let area = total as f32;
    if cumulative.is_empty() {
        return (
            Part::Triangles {
                mesh,
                cumulative: vec![0.0],
            },
            0.0,
        );
    }
    (Part::Triangles { mesh, cumulative }, area)
}

/// A point of the disc of `radius` around `center` across `normal`.
fn disc_point(center: Vec3, normal: Vec3, radius: f32, u: (f32, f32)) -> Vec3 {
    let (tangent, bitangent) = tangent_frame(normal);
    let radial = radius * u.0.sqrt();
    let (sin, cos) = maths::sin_cos(TAU * u.1);
    center + (tangent * cos + bitangent * sin) * radial
}

/// The areas of a cylinder's side, top cap and bottom cap.
fn cylinder_areas(cylinder: &Cylinder) -> [f32; 3] {
    let cap = PI * cylinder.radius * cylinder.radius;
    [TAU * cylinder.radius * 2.0 * cylinder.half_height, cap, cap]
}

fn sample_cylinder(cylinder: &Cylinder, pick: f32, u: (f32, f32)) -> AreaSample {
    let [side, cap, _] = cylinder_areas(cylinder);
    let total = side + 2.0 * cap;
    let choice = pick * total;
    if choice < side {
        let (tangent, bitangent) = tangent_frame(cylinder.axis);
        let (sin, cos) = maths::sin_cos(TAU * u.1);
        let radial = tangent * cos + bitangent * sin;
        let along = (2.0 * u.0 - 1.0) * cylinder.half_height;
        return AreaSample {
            point: cylinder.center + cylinder.axis * along + radial * cylinder.radius,
            normal: radial,
        };
    }
    let normal = if choice < side + cap {
        cylinder.axis
    } else {
        -cylinder.axis
    };
    let center = cylinder.center + normal * cylinder.half_height;
    AreaSample {
        point: disc_point(center, normal, cylinder.radius, u),
        normal,
    }
}

/// The areas of a cone's side and base.
fn cone_areas(cone: &Cone) -> [f32; 2] {
    let slant = (cone.radius * cone.radius + cone.height * cone.height).sqrt();
    [PI * cone.radius * slant, PI * cone.radius * cone.radius]
}

fn sample_cone(cone: &Cone, pick: f32, u: (f32, f32)) -> AreaSample {
    let [side, base] = cone_areas(cone);
    if pick * (side + base) < side {
        // The side's area grows linearly with the distance from the apex.
        let along = u.0.sqrt();
        let (tangent, bitangent) = tangent_frame(cone.axis);
        let (sin, cos) = maths::sin_cos(TAU * u.1);
        let radial = tangent * cos + bitangent * sin;
        return AreaSample {
            point: cone.apex + (cone.axis * cone.height + radial * cone.radius) * along,
            normal: (radial * cone.height - cone.axis * cone.radius).normalize(),
        };
    }
    AreaSample {
        point: disc_point(cone.apex + cone.axis * cone.height, cone.axis, cone.radius, u),
        normal: cone.axis,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Ray;

    /// The outward normal the shape's own hit reports at `sample.point`,
    /// from a ray arriving along the sample's normal.
    fn hit_normal(shape: &Shape, sample: &AreaSample) -> Option<Vec3> {
        let ray = Ray {
            origin: sample.point + sample.normal * 0.5,
            direction: -sample.normal,
        };
        let (t, part, extra) = shape.intersect(&ray, 0.0, f32::INFINITY)?;
        let hit = crate::geometry::Hit {
            t,
            shape: 0,
            primitive: 0,
            part,
            extra,
        };
        let (point, normal) = shape.point_and_normal(&ray, &hit);
        ((point - sample.point).length() < 1e-3).then_some(normal)
    }

    #[test]
    fn samples_lie_on_the_surface_with_its_outward_normal() {
        let shapes = [
            Shape::Sphere(Sphere::new(Vec3::new(1.0, 2.0, 3.0), 1.5)),
            Shape::Cylinder(Cylinder::new(Vec3::ZERO, Vec3::new(0.0, 0.6, 0.8), 0.7, 2.0)),
            Shape::Cone(Cone::new(Vec3::new(0.0, 2.0, 0.0), Vec3::NEG_Y, 1.0, 2.0)),
            Shape::Square(Square::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), 2.0)),
        ];
        for shape in &shapes {
            let sampler = AreaSampler::new(shape).expect("bounded");
            let mut checked = 0;
            for i in 0..40 {
                let sample = sampler.sample(
                    i as f32 / 40.0,
                    ((i * 7 % 40) as f32 / 40.0 + 0.01, (i * 13 % 40) as f32 / 40.0 + 0.01),
                );
                if let Some(normal) = hit_normal(shape, &sample) {
                    assert!(
                        (normal - sample.normal).length() < 1e-3,
                        "{shape:?}: {normal} vs {}",
                        sample.normal
                    );
                    checked += 1;
                }
            }
            assert!(checked > 30, "{shape:?}: {checked}");
        }
    }

    #[test]
    fn areas_are_the_formulas() {
        let cylinder = AreaSampler::new(&Shape::Cylinder(Cylinder::new(Vec3::ZERO, Vec3::Y, 1.0, 2.0))).unwrap();
        assert!((cylinder.area() - (4.0 * PI + 2.0 * PI)).abs() < 1e-4);
        let cone = AreaSampler::new(&Shape::Cone(Cone::new(Vec3::ZERO, Vec3::Y, 3.0, 4.0))).unwrap();
        assert!((cone.area() - (PI * 3.0 * 5.0 + PI * 9.0)).abs() < 1e-3);
        let mesh = TriangleMesh::from_triangles([
            [Vec3::ZERO, Vec3::X, Vec3::Y],
            [Vec3::ZERO, Vec3::X * 2.0, Vec3::Z * 2.0],
        ]);
        let mesh = AreaSampler::new(&Shape::Mesh(Arc::new(crate::geometry::Mesh::new(Arc::new(mesh))))).unwrap();
        assert!((mesh.area() - 2.5).abs() < 1e-6);
        // The second triangle holds 4/5 of the area, so of the picks.
        let second = (0..1000)
            .filter(|&i| mesh.sample(i as f32 / 1000.0, (0.3, 0.3)).point.z != 0.0)
            .count();
        assert!((795..=805).contains(&second), "{second}");
        assert!(AreaSampler::new(&Shape::Plane(crate::geometry::Plane::new(Vec3::ZERO, Vec3::Y))).is_none());
    }
}
