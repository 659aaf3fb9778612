//! Four-wide against eight-wide BVH nodes, in one run: prepares a scene once
//! with each node width (eight needs AVX2; without it both are four-wide)
//! and measures, on all CPUs (rayon's pool), the nearest-hit throughput of
//! camera rays (one per pixel centre, alone and as 2×2 packets) and of
//! incoherent rays (path-mode style: from points the camera rays hit, in
//! uniformly random directions), and shadow-style occlusion queries on
//! those. Checks that both widths give the same answers. The widths take
//! turns pass by pass, so a busy machine slows both alike.
//!
//! `cargo run --release --example wide_nodes -- SCENE.rt [WIDTH HEIGHT [PASSES]]`
//! (default 1920 1080 5). Prints Mrays/s per width and eight ÷ four.

use glam::Vec3;
use minirt::geometry::warp::uniform_sphere;
use minirt::geometry::{lane_mask, with_bvh_layout, Accelerator, BvhLayout, Ray};
use minirt::render::PreparedScene;
use rayon::prelude::*;
use std::time::Instant;

const USAGE: &str = "usage: wide_nodes SCENE.rt [WIDTH HEIGHT [PASSES]] (numbers at least 1)";

mod support;

/// A unit vector from two 64-bit hashes, uniform on the sphere.
fn direction(seed: u64) -> Vec3 {
    let mix = |mut z: u64| {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let unit = |z: u64| (z >> 40) as f32 / (1u64 << 24) as f32;
    uniform_sphere((unit(mix(seed)), unit(mix(seed ^ 0x5555_5555))))
}

/// The best of `passes` timings of `work` over `0..count` on rayon's pool:
/// seconds, and the sum `work` returns.
fn best_of(passes: u32, count: u32, work: &(dyn Fn(u32) -> usize + Sync)) -> (f64, usize) {
    let mut best = f64::INFINITY;
    let mut sum = 0;
    for _ in 0..passes {
        let start = Instant::now();
        sum = (0..count).into_par_iter().map(work).sum::<usize>();
        best = best.min(start.elapsed().as_secs_f64());
    }
    (best, sum)
}

/// One row of measurements per query: (name, rays, seconds per width, answers per width).
type Rows = Vec<(&'static str, f64, Vec<f64>, Vec<usize>)>;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() > 4 {
        support::usage(USAGE);
    }
    let (scene, width, height, passes) = support::scene_and_size(&args, USAGE);
    let layouts = [BvhLayout::Four, BvhLayout::widest()];
    let prepared: Vec<PreparedScene> = layouts
        .iter()
        .map(|&layout| with_bvh_layout(layout, || PreparedScene::new(&scene)))
        .collect();
    let camera = *prepared[0].camera();
    let camera_ray = |x: u32, y: u32| camera.ray(x as f32 + 0.5, y as f32 + 0.5, width, height);
    // Incoherent rays: from each hit of a camera ray, a random direction.
    let first = prepared[0].accelerator();
    let bounces: Vec<Ray> = (0..height)
        .into_par_iter()
        .flat_map_iter(|y| {
            (0..width).filter_map(move |x| {
                let ray = camera_ray(x, y);
                let hit = first.nearest(&ray, f32::INFINITY)?;
                let origin = ray.origin + ray.direction * (hit.t * (1.0 - 1e-4));
                let direction = direction(u64::from(y) << 32 | u64::from(x));
                Some(Ray { origin, direction })
            })
        })
        .collect();
    let bounce_rows = (bounces.len() as u32).div_ceil(width.max(1)).max(1);
    let bounce_range = |row: u32| {
        let start = (row * width) as usize;
        &bounces[start.min(bounces.len())..(start + width as usize).min(bounces.len())]
    };
    let mut rows: Rows = vec![
        ("camera rays, single", f64::from(width * height), Vec::new(), Vec::new()),
        (
            "camera rays, 2x2 packets",
            f64::from(width * height),
            Vec::new(),
            Vec::new(),
        ),
        ("incoherent rays, nearest", bounces.len() as f64, Vec::new(), Vec::new()),
        (
            "incoherent rays, occluded (limit 10)",
            bounces.len() as f64,
            Vec::new(),
            Vec::new(),
        ),
    ];
    // One query at a time, the widths taking turns pass by pass, so that
    // both see the same machine (other processes come and go).
    for (query, row) in rows.iter_mut().enumerate() {
        row.2 = vec![f64::INFINITY; prepared.len()];
        row.3 = vec![0; prepared.len()];
        for _ in 0..passes {
            for (index, scene) in prepared.iter().enumerate() {
                let accelerator: &Accelerator = scene.accelerator();
                let single = |y: u32| {
                    (0..width)
                        .filter(|&x| accelerator.nearest(&camera_ray(x, y), f32::INFINITY).is_some())
                        .count()
                };
                let packets = |y: u32| {
                    if y % 2 == 1 {
                        return 0;
                    }
                    (0..width)
                        .step_by(2)
                        .map(|x| {
                            let block = [(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)];
                            let cast = lane_mask(block.map(|(column, row)| column < width && row < height));
                            let rays = block.map(|(x, y)| camera_ray(x.min(width - 1), y.min(height - 1)));
                            accelerator
                                .nearest_packet(&rays, cast, f32::INFINITY)
                                .iter()
                                .flatten()
                                .count()
                        })
                        .sum()
                };
                let nearest = |row: u32| {
                    bounce_range(row)
                        .iter()
                        .filter(|ray| accelerator.nearest(ray, f32::INFINITY).is_some())
                        .count()
                };
                let occluded = |row: u32| {
                    bounce_range(row)
                        .iter()
                        .filter(|ray| accelerator.occluded(ray, 10.0))
                        .count()
                };
                let works: [(&(dyn Fn(u32) -> usize + Sync), u32); 4] = [
                    (&single, height),
                    (&packets, height),
                    (&nearest, bounce_rows),
                    (&occluded, bounce_rows),
                ];
                let (work, count) = works[query];
                let (seconds, answers) = best_of(1, count, work);
                row.2[index] = row.2[index].min(seconds);
                row.3[index] = answers;
            }
        }
    }
    println!(
        "{}, {width}x{height}, best of {passes}, {} threads; widths {:?}",
        args[0],
        rayon::current_num_threads(),
        layouts.map(BvhLayout::width)
    );
    for (name, rays, seconds, answers) in rows {
        let rate = seconds.iter().map(|s| rays / s / 1e6).collect::<Vec<_>>();
        let same = if answers.windows(2).all(|pair| pair[0] == pair[1]) {
            "same answers"
        } else {
            "ANSWERS DIFFER"
        };
        println!(
            "{name:38} four {:7.2} Mrays/s, eight {:7.2} Mrays/s, eight/four {:.3} ({same}, {} hits)",
            rate[0],
            rate[1],
            rate[1] / rate[0],
            answers[0]
        );
        if same != "same answers" {
            std::process::exit(1);
        }
    }
}
