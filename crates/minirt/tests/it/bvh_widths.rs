//! Eight-wide BVH nodes (AVX2) and four-wide ones (SSE, and the browser's
//! `simd128`) must give every ray the same answer: for random scenes of
//! shapes and triangle meshes, built once with each width, random rays
//! (incoherent ones from anywhere, and coherent packets) get the same
//! nearest hit (shape, triangle, distance bits), the same occlusion, and
//! the same packet answers. Many rays are aimed at mesh vertices, the
//! corners of boxes, where a slab test that rounds differently would lose a
//! hit. On a CPU without AVX2 both builds are four-wide
//! and the comparison is trivial; on one with AVX2 the test checks it got
//! eight-wide nodes.

use glam::Vec3;
use minirt::geometry::{with_bvh_layout, Accelerator, BvhLayout, Mesh, Ray, Shape, NO_HINT};
use minirt::mesh::TriangleMesh;
use std::f32::consts::TAU;
use std::sync::Arc;

use crate::bvh_vs_linear::random_scene;
use crate::common::Rng;

/// The torus mesh's size: rings around the axis, sides around the tube.
const RINGS: usize = 200;
/// See [`RINGS`].
const SIDES: usize = 100;

/// Vertex (`ring`, `side`) of the scene's torus.
fn torus_point(ring: usize, side: usize) -> Vec3 {
    let (center, major, minor) = (Vec3::new(5.0, 0.0, -3.0), 20.0, 6.0);
    let (u, v) = (ring as f32 / RINGS as f32 * TAU, side as f32 / SIDES as f32 * TAU);
    let radius = major + minor * v.cos();
    center + Vec3::new(radius * u.cos(), minor * v.sin(), radius * u.sin())
}

/// The scene's torus, [`RINGS`] × [`SIDES`] quads (two triangles each): a
/// closed surface with shared edges, so rays meet edges and ties.
fn torus() -> TriangleMesh {
    let point = torus_point;
    let (rings, sides) = (RINGS, SIDES);
    TriangleMesh::from_triangles((0..rings).flat_map(move |ring| {
        (0..sides).flat_map(move |side| {
            let (a, b) = (point(ring, side), point(ring + 1, side));
            let (c, d) = (point(ring + 1, side + 1), point(ring, side + 1));
            [[a, b, c], [a, c, d]]
        })
    }))
}

/// Random shapes, a torus mesh and a mesh of random triangles (a soup),
/// the same every call; every BVH built with `layout`'s width.
fn scene(seed: u64, layout: BvhLayout) -> Accelerator {
    with_bvh_layout(layout, || {
        let mut rng = Rng(seed);
        let mut shapes = random_scene(&mut rng, 300, 50.0, Vec3::ZERO, 5.0);
        let torus = torus();
        let soup = TriangleMesh::from_triangles((0..20_000).map(|_| {
            let center = rng.point(40.0);
            [0, 1, 2].map(|_| center + rng.point(1.5))
        }));
        shapes.insert(7, Shape::Mesh(Arc::new(Mesh::new(Arc::new(torus)))));
        shapes.push(Shape::Mesh(Arc::new(Mesh::new(Arc::new(soup)))));
        let accelerator = Accelerator::new(shapes);
        assert_eq!(accelerator.bvh_layout(), layout);
        for shape in accelerator.shapes() {
            if let Shape::Mesh(mesh) = shape {
                assert_eq!(mesh.bvh_layout(), layout);
            }
        }
        accelerator
    })
}

/// A random ray from inside or around the scene: an incoherent ray; one in
/// eight along an axis, and one in three aimed at a vertex of the torus
/// (a corner of its triangles' boxes, where the slab test's rounding
/// decides).
fn random_ray(rng: &mut Rng) -> Ray {
    let origin = rng.point(60.0);
    let direction = match rng.next_u64() % 24 {
        0..=2 => [Vec3::X, Vec3::NEG_Y, Vec3::Z][(rng.next_u64() % 3) as usize],
        3..=10 => {
            let vertex = torus_point(
                (rng.next_u64() % RINGS as u64) as usize,
                (rng.next_u64() % SIDES as u64) as usize,
            );
            (vertex - origin).normalize()
        }
        _ => rng.unit(),
    };
    Ray { origin, direction }
}

/// Both accelerators answer `ray` (limit `t_max`) alike: nearest hit to the
/// bit, occlusion, and occlusion with a hint.
fn same_single(eight: &Accelerator, four: &Accelerator, ray: &Ray, t_max: f32, what: &str) -> bool {
    let (wide, narrow) = (eight.nearest(ray, t_max), four.nearest(ray, t_max));
    assert_eq!(wide, narrow, "{what}: nearest differs for {ray:?}, t_max {t_max}");
    assert_eq!(
        wide.map(|hit| hit.t.to_bits()),
        narrow.map(|hit| hit.t.to_bits()),
        "{what}: distance bits differ"
    );
    let limit = wide.map_or(t_max, |hit| hit.t * 1.5);
    assert_eq!(
        eight.occluded(ray, limit),
        four.occluded(ray, limit),
        "{what}: occluded differs for {ray:?}, limit {limit}"
    );
    let (mut hint_eight, mut hint_four) = (NO_HINT, NO_HINT);
    assert_eq!(
        eight.occluded_with_hint(ray, t_max, &mut hint_eight),
        four.occluded_with_hint(ray, t_max, &mut hint_four),
        "{what}: hinted occluded differs for {ray:?}"
    );
    wide.is_some()
}

/// Compares the two widths on `count` incoherent rays and `count / 4`
/// coherent packets of scene `seed`.
fn compare(seed: u64, count: usize) {
    let eight = scene(seed, BvhLayout::widest());
    let four = scene(seed, BvhLayout::Four);
    let mut rng = Rng(seed + 100);
    let mut hits = 0;
    let mut mesh_hits = 0;
    for number in 0..count {
        let ray = random_ray(&mut rng);
        let t_max = if number % 3 == 0 {
            rng.range(0.0, 80.0)
        } else {
            f32::INFINITY
        };
        if same_single(&eight, &four, &ray, t_max, &format!("ray {number}")) {
            hits += 1;
            let hit = eight.nearest(&ray, t_max);
            mesh_hits +=
                usize::from(hit.is_some_and(|hit| matches!(eight.shapes()[hit.shape as usize], Shape::Mesh(_))));
        }
    }
    assert!(
        hits > count / 4 && mesh_hits > count / 20,
        "{hits} hits, {mesh_hits} on meshes, of {count}"
    );
    for number in 0..count / 4 {
        // Camera-like packets: one origin, close directions; every other one
        // with an origin per ray (shadow rays).
        let origin = rng.point(60.0);
        let base = rng.unit();
        let rays: [Ray; 4] = std::array::from_fn(|_| Ray {
            origin: if number % 2 == 1 {
                origin + rng.point(1.0)
            } else {
                origin
            },
            direction: (base + rng.point(0.01)).normalize(),
        });
        let cast = if number % 3 == 0 {
            15
        } else {
            (rng.next_u64() % 16) as u32
        };
        let t_max = if number % 5 == 0 {
            rng.range(0.0, 80.0)
        } else {
            f32::INFINITY
        };
        let what = format!("packet {number}");
        assert_eq!(
            eight.nearest_packet(&rays, cast, t_max),
            four.nearest_packet(&rays, cast, t_max),
            "{what}: nearest_packet differs"
        );
        let limits: [f32; 4] = std::array::from_fn(|_| rng.range(0.0, 80.0));
        let (mut hint_eight, mut hint_four) = (NO_HINT, NO_HINT);
        assert_eq!(
            eight.occluded_packet(&rays, limits, cast, &mut hint_eight),
            four.occluded_packet(&rays, limits, cast, &mut hint_four),
            "{what}: occluded_packet differs"
        );
        for ray in &rays {
            same_single(&eight, &four, ray, t_max, &what);
        }
    }
}

#[test]
fn eight_wide_nodes_answer_like_four_wide_ones() {
    compare(11, 20_000);
}

#[test]
fn eight_wide_nodes_answer_like_four_wide_ones_in_another_scene() {
    compare(12, 8_000);
}
