//! Camera-ray throughput, the number to set beside a ray-casting kernel's
//! (e.g. Embree's `rtcIntersect1`): reads and prepares a scene, then casts one
//! ray through every pixel centre and asks only for the nearest hit — no
//! shading, no shadow rays, no image.
//!
//! `cargo run --release --example camera_rays -- SCENE.rt [WIDTH HEIGHT [PASSES [single|packets]]]`
//! (default 1920 1080 5, both ways). Prints the best pass's Mrays/s on all
//! CPUs (rows split over rayon's pool) and how many rays hit something, for
//! single rays and for 2×2 packets (what the renderer casts).

use minirt::geometry::lane_mask;
use minirt::render::PreparedScene;
use rayon::prelude::*;
use std::time::Instant;

const USAGE: &str = "usage: camera_rays SCENE.rt [WIDTH HEIGHT [PASSES [single|packets]]] (numbers at least 1)";

mod support;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let only = args.get(4).map(String::as_str);
    if only.is_some_and(|only| only != "single" && only != "packets") || args.len() > 5 {
        support::usage(USAGE);
    }
    let (scene, width, height, passes) = support::scene_and_size(&args, USAGE);
    let prepared = PreparedScene::new(&scene);
    let camera = prepared.camera();
    let accelerator = prepared.accelerator();
    let ray = |x: u32, y: u32| camera.ray(x as f32 + 0.5, y as f32 + 0.5, width, height);
    let single = |y: u32| {
        (0..width)
            .filter(|&x| accelerator.nearest(&ray(x, y), f32::INFINITY).is_some())
            .count()
    };
    // 2×2 blocks of pixels as packets: rows y and y + 1 (y even).
    let packets = |y: u32| {
        if y % 2 == 1 {
            return 0;
        }
        let (rows, columns) = ((height - y).min(2), width);
        (0..columns)
            .step_by(2)
            .map(|x| {
                let block = [(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)];
                let cast = lane_mask(block.map(|(column, row)| column < columns && row < y + rows));
                let rays = block.map(|(x, y)| ray(x.min(columns - 1), y.min(height - 1)));
                let hits = accelerator.nearest_packet(&rays, cast, f32::INFINITY);
                hits.iter().flatten().count()
            })
            .sum()
    };
    let rays = f64::from(width) * f64::from(height);
    let ways = [
        ("single", "single rays", &single as &(dyn Fn(u32) -> usize + Sync)),
        ("packets", "2x2 packets", &packets),
    ];
    for (_, name, cast) in ways
        .into_iter()
        .filter(|(key, _, _)| only.map_or(true, |only| only == *key))
    {
        let mut best = f64::INFINITY;
        let mut hits = 0;
        for _ in 0..passes {
            let start = Instant::now();
            hits = (0..height).into_par_iter().map(cast).sum::<usize>();
            best = best.min(start.elapsed().as_secs_f64());
        }
        println!(
            "{name}, {width}x{height}: {:.2} Mrays/s on {} threads (best of {passes}: {best:.3} s), {hits} of {rays} rays hit",
            rays / best / 1e6,
            rayon::current_num_threads()
        );
    }
}
