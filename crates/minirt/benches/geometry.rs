//! Geometry benchmarks: one intersection per shape kind, BVH construction
//! over large triangle soups, and nearest / any-hit traversal throughput.
//!
//! Run with `cargo bench -p minirt --bench geometry`.

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use glam::Vec3;
use minirt::geometry::{Accelerator, Cone, Cylinder, Plane, Ray, Shape, Sphere, Square, Triangle};

/// A small deterministic generator (SplitMix64).
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn range(&mut self, low: f32, high: f32) -> f32 {
        low + (high - low) * ((self.next_u64() >> 40) as f32 / (1u64 << 24) as f32)
    }

    fn point(&mut self, extent: f32) -> Vec3 {
        Vec3::new(
            self.range(-extent, extent),
            self.range(-extent, extent),
            self.range(-extent, extent),
        )
    }

    fn unit(&mut self) -> Vec3 {
        loop {
            let v = self.point(1.0);
            if v.length_squared() > 1e-4 && v.length_squared() <= 1.0 {
                return v.normalize();
            }
        }
    }
}

/// `count` small random triangles in a cube of half-edge 100.
fn triangle_soup(count: usize, seed: u64) -> Vec<Shape> {
    let mut rng = Rng(seed);
    (0..count)
        .map(|_| {
            let center = rng.point(100.0);
            Shape::Triangle(Triangle::new(
                center + rng.point(1.0),
                center + rng.point(1.0),
                center + rng.point(1.0),
            ))
        })
        .collect()
}

/// Rays from random points on a sphere of radius 150 towards random points inside the soup.
fn rays(count: usize, seed: u64) -> Vec<Ray> {
    let mut rng = Rng(seed);
    (0..count)
        .map(|_| {
            let origin = rng.unit() * 150.0;
            let target = rng.point(50.0);
            Ray {
                origin,
                direction: (target - origin).normalize(),
            }
        })
        .collect()
}

fn per_shape_intersection(c: &mut Criterion) {
    let shapes = [
        ("sphere", Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0))),
        ("plane", Shape::Plane(Plane::new(Vec3::new(0.0, -1.0, 0.0), Vec3::Y))),
        (
            "cylinder",
            Shape::Cylinder(Cylinder::new(
                Vec3::new(0.0, 0.0, -5.0),
                Vec3::new(0.3, 1.0, 0.1).normalize(),
                1.0,
                2.0,
            )),
        ),
        (
            "cone",
            Shape::Cone(Cone::new(
                Vec3::new(0.0, 1.0, -5.0),
                Vec3::new(0.1, -1.0, 0.2).normalize(),
                1.0,
                2.0,
            )),
        ),
        (
            "triangle",
            Shape::Triangle(Triangle::new(
                Vec3::new(-1.0, -1.0, -5.0),
                Vec3::new(1.0, -1.0, -5.0),
                Vec3::new(0.0, 1.0, -5.0),
            )),
        ),
        (
            "square",
            Shape::Square(Square::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z, 2.0)),
        ),
    ];
    let mut rng = Rng(11);
    let rays: Vec<Ray> = (0..1024)
        .map(|_| Ray {
            origin: Vec3::ZERO,
            direction: (Vec3::new(0.0, 0.0, -5.0) + rng.point(1.5)).normalize(),
        })
        .collect();
    let mut group = c.benchmark_group("intersect");
    group.throughput(Throughput::Elements(rays.len() as u64));
    for (name, shape) in shapes {
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut hits = 0u32;
                for ray in &rays {
                    hits += black_box(&shape).intersect(ray, 0.0, f32::INFINITY).is_some() as u32;
                }
                hits
            })
        });
    }
    group.finish();
}

fn bvh_build(c: &mut Criterion) {
    let mut group = c.benchmark_group("bvh_build");
    group.sample_size(10);
    for count in [100_000usize, 1_000_000] {
        let soup = triangle_soup(count, 1);
        group.throughput(Throughput::Elements(count as u64));
        group.bench_function(format!("triangles_{count}"), |b| {
            b.iter_batched(|| soup.clone(), Accelerator::new, BatchSize::LargeInput)
        });
    }
    group.finish();
}

fn traversal(c: &mut Criterion) {
    let accelerator = Accelerator::new(triangle_soup(200_000, 2));
    let rays = rays(10_000, 3);
    let mut group = c.benchmark_group("traversal_200k_triangles");
    group.throughput(Throughput::Elements(rays.len() as u64));
    group.bench_function("nearest", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|ray| accelerator.nearest(ray, f32::INFINITY).is_some())
                .count()
        })
    });
    group.bench_function("occluded", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|ray| accelerator.occluded(ray, f32::INFINITY))
                .count()
        })
    });
    group.finish();
}

/// Coherent rays, row-major over a `side × side` grid: from a pinhole at
/// z = −150 through an image plane that covers the soup (camera rays), or
/// from the points of a plane at z = −120 to one point light (shadow rays).
fn grid_rays(side: usize, towards_light: bool) -> Vec<(Ray, f32)> {
    let light = Vec3::new(30.0, 200.0, -60.0);
    let mut rays = Vec::with_capacity(side * side);
    for row in 0..side {
        for column in 0..side {
            let u = (column as f32 + 0.5) / side as f32 * 2.0 - 1.0;
            let v = (row as f32 + 0.5) / side as f32 * 2.0 - 1.0;
            rays.push(if towards_light {
                let origin = Vec3::new(u * 100.0, v * 100.0, -120.0);
                let to_light = light - origin;
                let ray = Ray {
                    origin,
                    direction: to_light.normalize(),
                };
                (ray, to_light.length())
            } else {
                let direction = Vec3::new(u * 0.7, v * 0.7, 1.0).normalize();
                (
                    Ray {
                        origin: Vec3::new(0.0, 0.0, -150.0),
                        direction,
                    },
                    f32::INFINITY,
                )
            });
        }
    }
    rays
}

/// The rays of 2×2 blocks of a `side × side` grid (side even), as packets.
fn blocks(rays: &[(Ray, f32)], side: usize) -> Vec<([Ray; 4], [f32; 4])> {
    let mut packets = Vec::with_capacity(rays.len() / 4);
    for row in (0..side).step_by(2) {
        for column in (0..side).step_by(2) {
            let lanes = [
                (row, column),
                (row, column + 1),
                (row + 1, column),
                (row + 1, column + 1),
            ];
            let pick = lanes.map(|(row, column)| rays[row * side + column]);
            packets.push((pick.map(|(ray, _)| ray), pick.map(|(_, limit)| limit)));
        }
    }
    packets
}

/// Single rays against packets of four for coherent rays: what the renderer
/// does with the camera rays and shadow rays of 2×2 pixel blocks.
fn coherent_traversal(c: &mut Criterion) {
    const SIDE: usize = 200;
    let accelerator = Accelerator::new(triangle_soup(200_000, 2));
    let camera = grid_rays(SIDE, false);
    let shadow = grid_rays(SIDE, true);
    let (camera_packets, shadow_packets) = (blocks(&camera, SIDE), blocks(&shadow, SIDE));
    let mut group = c.benchmark_group("coherent_200k_triangles");
    group.throughput(Throughput::Elements((SIDE * SIDE) as u64));
    group.bench_function("camera_single", |b| {
        b.iter(|| {
            camera
                .iter()
                .filter(|(ray, limit)| accelerator.nearest(ray, *limit).is_some())
                .count()
        })
    });
    group.bench_function("camera_packets", |b| {
        b.iter(|| {
            camera_packets
                .iter()
                .map(|(rays, _)| {
                    accelerator
                        .nearest_packet(rays, 0b1111, f32::INFINITY)
                        .iter()
                        .flatten()
                        .count()
                })
                .sum::<usize>()
        })
    });
    group.bench_function("shadow_single", |b| {
        b.iter(|| {
            let mut hint = minirt::geometry::NO_HINT;
            shadow
                .iter()
                .filter(|(ray, limit)| accelerator.occluded_with_hint(ray, *limit, &mut hint))
                .count()
        })
    });
    group.bench_function("shadow_packets", |b| {
        b.iter(|| {
            let mut hint = minirt::geometry::NO_HINT;
            shadow_packets
                .iter()
                .map(|(rays, limits)| {
                    accelerator
                        .occluded_packet(rays, *limits, 0b1111, &mut hint)
                        .count_ones()
                })
                .sum::<u32>()
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    per_shape_intersection,
    bvh_build,
    traversal,
    coherent_traversal
);
criterion_main!(benches);
