//! The viewer's speed: how long one progressive pass (one sample per pixel
//! over the whole picture, [`Accumulator::add_pass`]) takes, the number
//! behind the viewer's refresh rate, to set beside `minirt render`'s time
//! per sample.
//!
//! `cargo run --release --example viewer_pass -- SCENE.rt [WIDTH HEIGHT [PASSES]]`
//! (default: the scene's size, 8 passes). Runs on rayon's global pool (all
//! CPUs) and prints the median and best pass time in milliseconds.

use minirt::render::{Accumulator, NoProgress, PreparedScene, RenderSettings};
use std::time::Instant;

const USAGE: &str = "usage: viewer_pass SCENE.rt [WIDTH HEIGHT [PASSES]] (numbers at least 1)";

/// Stops with the usage line.
fn usage() -> ! {
    eprintln!("{USAGE}");
    std::process::exit(2);
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else { usage() };
    if args.len() > 4 {
        usage();
    }
    let number = |index: usize| {
        args.get(index)
            .map(|text| text.parse::<u32>().ok().filter(|&n| n >= 1).unwrap_or_else(|| usage()))
    };
    let scene = match minirt::Scene::from_file(path) {
        Ok(scene) => scene,
        Err(error) => {
            eprintln!("{error}");
            std::process::exit(1);
        }
    };
    let mut settings = RenderSettings::from_scene(&scene);
    if let (Some(width), Some(height)) = (number(1), number(2)) {
        settings.width = width;
        settings.height = height;
    }
    let passes = number(3).unwrap_or(8);
    settings.samples = passes;
    let prepared = PreparedScene::new(&scene);
    let mut accumulator = Accumulator::new(settings.width, settings.height);
    let mut times = Vec::new();
    for _ in 0..passes {
        let started = Instant::now();
        if accumulator.add_pass(&prepared, &settings, &NoProgress).is_err() {
            unreachable!("NoProgress never cancels");
        }
        times.push(started.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{path}: {}x{}, {passes} passes: median {:.2} ms, best {:.2} ms per pass",
        settings.width,
        settings.height,
        times[times.len() / 2],
        times[0]
    );
}
