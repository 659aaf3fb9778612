//! The image must not depend on how it was rendered: 1, 2 and 3 threads give
//! identical bytes, and regions rendered one by one with `render_region` and
//! stitched together equal the full render. The scene is built by hand so
//! this test does not depend on the parser.

use glam::DVec3;
use minirt::render::{render, render_region, NoProgress, PreparedScene, RenderSettings, TileRect};
use minirt::scene::{Material, MaterialId, Rgb, Scene, SceneBuilder};

/// Spheres on a floor, one mirror sphere, two colored lights.
fn scene() -> Scene {
    SceneBuilder::new()
        .name("determinism")
        .camera(DVec3::new(0.0, 1.5, 6.0), DVec3::new(0.0, -0.2, -1.0), 70.0)
        .samples(4)
        .bounces(2)
        .ambient(0.15, Rgb([255, 255, 255]))
        .light(DVec3::new(-4.0, 6.0, 4.0), 0.7, Rgb([255, 220, 200]))
        .light(DVec3::new(5.0, 3.0, 2.0), 0.4, Rgb([120, 160, 255]))
        .plane(DVec3::ZERO, DVec3::Y, Rgb([200, 200, 200]))
        .sphere(DVec3::new(-1.5, 1.0, 0.0), 1.0, Rgb([230, 60, 50]))
        .sphere(DVec3::new(1.2, 0.8, -0.5), 0.8, Rgb([255, 255, 255]))
        .with_material(MaterialId(0))
        .sphere(DVec3::new(0.2, 0.4, 1.5), 0.4, Rgb([60, 200, 90]))
        .material(Material {
            name: "mirror".into(),
            color: Rgb([240, 240, 255]),
            reflection: 0.6,
            diffuse: 0.5,
            specular: 0.8,
            shininess: 40.0,
            physical: None,
        })
        .build()
}

fn settings(threads: usize) -> RenderSettings {
    // 70×50: not a multiple of the tile size, so edge tiles are exercised too.
    RenderSettings {
        width: 70,
        height: 50,
        threads,
        ..RenderSettings::from_scene(&scene())
    }
}

#[test]
fn thread_count_does_not_change_a_single_byte() {
    let prepared = PreparedScene::new(&scene());
    let (one, one_stats) = render(&prepared, &settings(1), &NoProgress).unwrap();
    let (two, two_stats) = render(&prepared, &settings(2), &NoProgress).unwrap();
    let (three, three_stats) = render(&prepared, &settings(3), &NoProgress).unwrap();
    let bits = |film: &minirt::Film| {
        film.pixels
            .iter()
            .flat_map(|p| p.to_array().map(f32::to_bits))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&one), bits(&two));
    assert_eq!(bits(&one), bits(&three));
    assert_eq!(one.to_rgb8(), three.to_rgb8());
    assert_eq!(one_stats, two_stats);
    assert_eq!(one_stats, three_stats);
    assert_eq!(one_stats.camera_rays, 70 * 50 * 4);
    assert!(one_stats.shadow_rays > 0 && one_stats.reflection_rays > 0);
    // The image is not trivially uniform.
    let bytes = one.to_rgb8();
    assert!(bytes.iter().any(|&b| b > 100) && bytes.iter().any(|&b| b < 30));
}

#[test]
fn stitched_rectangles_equal_the_full_render() {
    let prepared = PreparedScene::new(&scene());
    let settings = settings(2);
    let (full, _) = render(&prepared, &settings, &NoProgress).unwrap();
    // Odd rectangle sizes that do not line up with the render's own tiles.
    let (step_x, step_y) = (17, 13);
    for y in (0..settings.height).step_by(step_y) {
        for x in (0..settings.width).step_by(step_x) {
            let rect = TileRect {
                x,
                y,
                width: step_x as u32,
                height: step_y as u32,
            };
            let (part, _) = render_region(&prepared, &settings, rect, &NoProgress).unwrap();
            assert_eq!(part.width, (step_x as u32).min(settings.width - x));
            assert_eq!(part.height, (step_y as u32).min(settings.height - y));
            for row in 0..part.height {
                for column in 0..part.width {
                    assert_eq!(
                        part.pixel(column, row).to_array().map(f32::to_bits),
                        full.pixel(x + column, y + row).to_array().map(f32::to_bits),
                        "pixel ({}, {})",
                        x + column,
                        y + row
                    );
                }
            }
        }
    }
}

#[test]
fn cancelling_stops_the_render() {
    struct CancelAtOnce;
    impl minirt::render::Progress for CancelAtOnce {
        fn is_cancelled(&self) -> bool {
            true
        }
    }
    let prepared = PreparedScene::new(&scene());
    assert!(render(&prepared, &settings(2), &CancelAtOnce).is_err());
}

#[test]
fn progress_reaches_the_total() {
    use std::sync::atomic::{AtomicU64, Ordering};
    struct Counter(AtomicU64, AtomicU64);
    impl minirt::render::Progress for Counter {
        fn advance(&self, done: u64, total: u64) {
            self.0.fetch_max(done, Ordering::SeqCst);
            self.1.store(total, Ordering::SeqCst);
        }
    }
    let counter = Counter(AtomicU64::new(0), AtomicU64::new(0));
    let prepared = PreparedScene::new(&scene());
    render(&prepared, &settings(2), &counter).unwrap();
    assert_eq!(counter.0.load(Ordering::SeqCst), 70 * 50);
    assert_eq!(counter.1.load(Ordering::SeqCst), 70 * 50);
}
