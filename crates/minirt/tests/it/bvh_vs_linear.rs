//! The BVH must be an exact optimization: for random scenes of mixed shapes
//! (planes included) and thousands of random rays, `nearest` equals
//! `nearest_linear` (same shape, same distance, same part), `occluded`
//! equals `occluded_linear`, and the four-ray `nearest_packet` gives each ray
//! exactly its `nearest` answer; with this CPU's BVH node width and with
//! four-wide nodes.

use glam::Vec3;
use minirt::geometry::{
    with_bvh_layout, Accelerator, BvhLayout, Cone, Cylinder, Plane, Ray, Shape, Sphere, Square, Triangle, NO_HINT,
};

use crate::common::Rng;

impl Rng {
    /// A unit direction; one time in eight an axis direction (zero components).
    fn direction(&mut self) -> Vec3 {
        if self.next_u64() % 8 == 0 {
            let axes = [Vec3::X, Vec3::NEG_X, Vec3::Y, Vec3::NEG_Y, Vec3::Z, Vec3::NEG_Z];
            axes[(self.next_u64() % 6) as usize]
        } else {
            self.unit()
        }
    }
}

/// One random shape around `center` of size about `size`.
fn random_shape(rng: &mut Rng, center: Vec3, size: f32) -> Shape {
    let scale = size * rng.range(0.1, 1.0);
    match rng.next_u64() % 5 {
        0 => Shape::Sphere(Sphere::new(center, scale)),
        1 => Shape::Cylinder(Cylinder::new(center, rng.unit(), scale * 0.5, scale * 2.0)),
        2 => Shape::Cone(Cone::new(center, rng.unit(), scale * 0.7, scale * 1.5)),
        3 => {
            let a = center + rng.point(scale);
            let b = center + rng.point(scale);
            let c = center + rng.point(scale);
            if (b - a).cross(c - a).length_squared() < 1e-6 * scale * scale * scale * scale {
                Shape::Sphere(Sphere::new(center, scale))
            } else {
                Shape::Triangle(Triangle::new(a, b, c))
            }
        }
        _ => Shape::Square(Square::new(center, rng.unit(), scale * 1.5)),
    }
}

/// `count` random shapes in a cube of half-edge `extent` around `offset`, plus a few planes.
pub(crate) fn random_scene(rng: &mut Rng, count: usize, extent: f32, offset: Vec3, size: f32) -> Vec<Shape> {
    let mut shapes: Vec<Shape> = (0..count)
        .map(|_| {
            let center = offset + rng.point(extent);
            random_shape(rng, center, size)
        })
        .collect();
    for _ in 0..3 {
        let position = rng.range(0.0, count as f32) as usize;
        let plane = Shape::Plane(Plane::new(offset + rng.point(extent), rng.unit()));
        shapes.insert(position.min(shapes.len()), plane);
    }
    // An axis-aligned triangle and an exact duplicate: flat boxes and ties.
    let a = offset + Vec3::new(-size, 0.0, -size);
    let flat = Shape::Triangle(Triangle::new(a, a + Vec3::X * 2.0 * size, a + Vec3::Z * 2.0 * size));
    shapes.push(flat.clone());
    shapes.push(flat);
    shapes
}

/// Compares the BVH, of each width, against the linear scan for
/// `ray_count` random rays.
fn compare(shapes: Vec<Shape>, rng: &mut Rng, ray_count: usize, extent: f32, offset: Vec3) {
    for layout in [BvhLayout::widest(), BvhLayout::Four] {
        let accelerator = with_bvh_layout(layout, || Accelerator::new(shapes.clone()));
        assert_eq!(accelerator.bvh_layout(), layout);
        compare_with(&accelerator, rng, ray_count, extent, offset);
    }
}

/// [`compare`] for one accelerator.
fn compare_with(accelerator: &Accelerator, rng: &mut Rng, ray_count: usize, extent: f32, offset: Vec3) {
    let mut hits = 0;
    for ray_number in 0..ray_count {
        let ray = Ray {
            origin: offset + rng.point(extent * 1.2),
            direction: rng.direction(),
        };
        let t_max = if ray_number % 3 == 0 {
            f32::INFINITY
        } else {
            rng.range(0.0, extent * 2.0)
        };
        let fast = accelerator.nearest(&ray, t_max);
        let slow = accelerator.nearest_linear(&ray, t_max);
        assert_eq!(
            fast, slow,
            "nearest differs for ray {ray_number}: {ray:?}, t_max {t_max}"
        );
        assert_eq!(
            accelerator.occluded(&ray, t_max),
            accelerator.occluded_linear(&ray, t_max),
            "occluded differs for ray {ray_number}: {ray:?}, t_max {t_max}"
        );
        assert_eq!(accelerator.occluded(&ray, t_max), slow.is_some());
        // A hint (any shape, a stale one, or none) never changes the answer, and
        // after a blocked ray it names a shape that really blocks it.
        let shape_count = accelerator.shapes().len() as u32;
        let mut hint = match ray_number % 4 {
            0 => NO_HINT,
            1 => shape_count + 7,
            _ => (rng.range(0.0, 1.0) * shape_count as f32) as u32 % shape_count.max(1),
        };
        let hinted = accelerator.occluded_with_hint(&ray, t_max, &mut hint);
        assert_eq!(hinted, slow.is_some(), "hinted occluded differs for ray {ray_number}");
        if hinted {
            let blocker = &accelerator.shapes()[hint as usize];
            assert!(
                blocker.intersect(&ray, 0.0, t_max).is_some(),
                "hint {hint} does not block"
            );
        }
        if let Some(hit) = slow {
            hits += 1;
            assert!(hit.t > 0.0 && hit.t < t_max);
            // A shadow ray ending exactly at the hit must not count the hit itself.
            assert_eq!(
                accelerator.occluded(&ray, hit.t),
                accelerator.occluded_linear(&ray, hit.t)
            );
        }
    }
    // The scenes are dense enough that a good share of rays hit something.
    assert!(hits > ray_count / 10, "only {hits} of {ray_count} rays hit");
    compare_packets(accelerator, rng, ray_count / 4, extent, offset);
}

/// Packets of four rays — from one origin or from four, in close directions
/// (like a 2×2 block of camera rays), in one axis direction with zero
/// components of either sign, or in random directions — with random lanes
/// left out: each cast ray gets its single-ray
/// answer (nearest hit, and blocked or not within its own limit), each
/// left-out one `None` / not blocked.
fn compare_packets(accelerator: &Accelerator, rng: &mut Rng, packet_count: usize, extent: f32, offset: Vec3) {
    let mut hits = 0;
    for packet_number in 0..packet_count {
        let origin = offset + rng.point(extent * 1.2);
        let base = rng.direction();
        let mut rays: [Ray; 4] = std::array::from_fn(|lane| {
            let direction = match packet_number % 4 {
                0 | 1 => (base + rng.point(0.02)).normalize(),
                // Axis directions with zero components of either sign, all
                // lanes the same (packet_number % 8 == 2) or mixed.
                2 => {
                    let zero = if packet_number % 8 == 2 || lane % 2 == 0 {
                        0.0
                    } else {
                        -0.0
                    };
                    Vec3::new(zero, -zero, if base.z < 0.0 { -1.0 } else { 1.0 })
                }
                _ => rng.direction(),
            };
            // Every other packet has its own origin per ray (shadow rays).
            let origin = if packet_number % 2 == 1 {
                origin + rng.point(extent * 0.05)
            } else {
                origin
            };
            Ray { origin, direction }
        });
        if packet_number % 50 == 7 {
            // A ray from infinitely far: the packet answers it alone.
            rays[1].origin.x = f32::INFINITY;
        }
        let cast = if packet_number % 3 == 0 {
            15
        } else {
            (rng.next_u64() % 16) as u32
        };
        let t_max = if packet_number % 5 == 0 {
            rng.range(0.0, extent * 2.0)
        } else {
            f32::INFINITY
        };
        // Shadow-ray packets: own limit per ray, any hint.
        let limits: [f32; 4] = std::array::from_fn(|_| rng.range(0.0, extent * 2.0));
        let mut hint = (rng.next_u64() % (accelerator.shapes().len() as u64 + 2)) as u32;
        let blocked = accelerator.occluded_packet(&rays, limits, cast | 0x30, &mut hint);
        for (lane, (ray, limit)) in rays.iter().zip(limits).enumerate() {
            let expected = cast & (1 << lane) != 0 && accelerator.occluded(ray, limit);
            assert_eq!(
                blocked & (1 << lane) != 0,
                expected,
                "occluded packet {packet_number} lane {lane}"
            );
        }
        let answers = accelerator.nearest_packet(&rays, cast, t_max);
        // Bits above the four lanes are ignored.
        assert_eq!(accelerator.nearest_packet(&rays, cast | 0xF0, t_max), answers);
        for (lane, (ray, answer)) in rays.iter().zip(answers).enumerate() {
            let expected = if cast & (1 << lane) != 0 {
                accelerator.nearest(ray, t_max)
            } else {
                None
            };
            hits += usize::from(answer.is_some());
            assert_eq!(
                answer, expected,
                "packet {packet_number} lane {lane}: {ray:?}, t_max {t_max}"
            );
        }
    }
    assert!(
        packet_count < 10 || hits > packet_count / 4,
        "only {hits} packet rays hit"
    );
}

#[test]
fn mixed_scenes_near_the_origin() {
    let mut rng = Rng(1);
    for _ in 0..4 {
        let shapes = random_scene(&mut rng, 400, 50.0, Vec3::ZERO, 5.0);
        compare(shapes, &mut rng, 3000, 50.0, Vec3::ZERO);
    }
}

#[test]
fn mixed_scene_at_large_coordinates() {
    let mut rng = Rng(2);
    let offset = Vec3::new(-1.0e4, 1.0e4, 0.5e4);
    let shapes = random_scene(&mut rng, 500, 200.0, offset, 20.0);
    compare(shapes, &mut rng, 4000, 200.0, offset);
}

#[test]
fn small_and_dense_scenes() {
    let mut rng = Rng(3);
    for count in [0, 1, 2, 5, 9, 33] {
        let shapes = random_scene(&mut rng, count, 3.0, Vec3::ZERO, 2.0);
        compare(shapes, &mut rng, 500, 3.0, Vec3::ZERO);
    }
}

#[test]
fn triangle_soup() {
    let mut rng = Rng(4);
    let shapes: Vec<Shape> = (0..5000)
        .map(|_| {
            let center = rng.point(30.0);
            Shape::Triangle(Triangle::new(
                center + rng.point(1.5),
                center + rng.point(1.5),
                center + rng.point(1.5),
            ))
        })
        .collect();
    compare(shapes, &mut rng, 5000, 30.0, Vec3::ZERO);
}

#[test]
fn large_soup_built_in_parallel() {
    // Above the BVH's parallel-build threshold, so the merged subtrees are checked too.
    let mut rng = Rng(5);
    let shapes: Vec<Shape> = (0..70_000)
        .map(|_| {
            let center = rng.point(100.0);
            Shape::Triangle(Triangle::new(
                center + rng.point(1.5),
                center + rng.point(1.5),
                center + rng.point(1.5),
            ))
        })
        .collect();
    compare(shapes, &mut rng, 300, 100.0, Vec3::ZERO);
}
