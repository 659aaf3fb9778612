//! The viewer's progressive accumulation must converge to exactly the batch
//! render: same kernel, same order of summation, same bits. And the kernel's
//! packets must change nothing: the picture equals one traced ray by ray.

use minirt::geometry::{with_bvh_layout, BvhLayout};
use minirt::render::camera::camera_ray;
use minirt::render::sampler::SamplePattern;
use minirt::render::shade::trace;
use minirt::render::{render, Accumulator, NoProgress, PreparedScene, RenderSettings, TraceContext};
use minirt::Scene;

const SCENE: &str = "R 37 23\nA 0.2 255,255,255\nC 0,1,6 0,-0.2,-1 70 5 2 2\nL -3,4,4 0.8 255,240,220\nL 4,3,2 0.5 180,200,255\n\
cy -1.5,-0.5,1.5 0,1,0 0.4 2 220,180,40\nM mirror 230,230,230 0.8\nsp 0,0.5,0 2 200,40,40\nsp 2,0.5,-1 1 40,200,40 mirror\npl 0,-0.5,0 0,1,0 120,120,200\n";

fn settings_and_scene() -> (Scene, RenderSettings) {
    let scene = Scene::from_str(SCENE, "progressive.rt").expect("the test scene is valid");
    let settings = RenderSettings::from_scene(&scene);
    (scene, settings)
}

#[test]
fn all_passes_equal_the_batch_render_bit_for_bit() {
    let (scene, settings) = settings_and_scene();
    assert_eq!((settings.width, settings.height, settings.samples), (37, 23, 5));
    let prepared = PreparedScene::new(&scene);
    let (batch, batch_stats) = render(&prepared, &settings, &NoProgress).expect("not cancelled");

    let mut accumulator = Accumulator::new(settings.width, settings.height);
    let mut stats = minirt::render::RenderStats::default();
    while !accumulator.is_complete(&settings) {
        stats.add(
            &accumulator
                .add_pass(&prepared, &settings, &NoProgress)
                .expect("not cancelled"),
        );
    }
    assert_eq!(accumulator.samples_done(), 5);
    assert_eq!(stats, batch_stats);
    assert!(stats.shadow_rays > 0 && stats.reflection_rays > 0);
    let progressive = accumulator.film();
    assert_eq!(progressive.pixels.len(), batch.pixels.len());
    for (index, (a, b)) in progressive.pixels.iter().zip(&batch.pixels).enumerate() {
        assert_eq!(
            a.to_array().map(f32::to_bits),
            b.to_array().map(f32::to_bits),
            "pixel {index}"
        );
    }
    // Extra passes change nothing once complete.
    accumulator
        .add_pass(&prepared, &settings, &NoProgress)
        .expect("not cancelled");
    assert_eq!(accumulator.film(), batch);
}

/// A scene of every shape, several materials (no highlight, whole and
/// fractional shininess, mirrors), a checker texture and a light lying on
/// the floor, for the packets-against-single-rays test.
const MIXED: &str = "R 41 27\nA 0.15 255,255,255\nC 0,2.5,9 0,-0.25,-1 60 3 3 2\n\
L -4,5,3 0.7 255,230,200\nL 3,0,2 0.5 180,200,255\nL 0,6,-3 0.4\n\
MA dull 200,90,40 0 0.8 0 5\nMA shiny 90,200,90 0.2 0.6 0.9 37.5\nMA glossy 220,220,250 0.5 0.5 0.5 120\n\
M floor 230,230,230 0.2\nTC check 255,255,255 30,30,30 1.5\n\
pl 0,0,0 0,1,0 230,230,230 floor check\npl 0,0,-12 0,0,1 120,140,160\n\
sp -2,1,0 2 255,0,0 shiny\nsp 2,0.75,1 1.5 0,0,255 glossy\ncy -3.5,0,2 0,1,0 1 2 60,90,220 dull\n\
co 3.5,2.5,-1 0,-1,0 1.2 2.5 180,60,200\nsq 0,1.5,-4 0,0,1 2 250,250,0 glossy\n\
tr -1,0,3 1,0,3 0,1.5,3.5 250,250,250 shiny\ntr 1,0,3 0,1.5,3.5 0.5,0,4 250,250,250 shiny\n";

#[test]
fn packets_give_the_picture_of_single_rays_bit_for_bit() {
    let (scene, settings) = settings_and_scene();
    packets_equal_single_rays(&scene, &settings);
    let mixed = Scene::from_str(MIXED, "mixed.rt").expect("the mixed scene is valid");
    packets_equal_single_rays(&mixed, &RenderSettings::from_scene(&mixed));
    // The path mode's elements in classic mode: sphere lights (a target per
    // lane), glass, emission and a thin lens.
    let extended = format!(
        "{MIXED}L 1,4,2 0.6 255,255,255 0.8\nDOF 0.1 8\nmat glass 250,250,255 0 0 1.5 0.8 0 0,0,0\n\
         mat lamp 255,255,255 0 1 1 0 0.7 255,200,100\nsp 0,1,2 1 255,255,255 glass\nsp -1,3,-1 0.6 255,255,255 lamp\n"
    );
    let extended = Scene::from_str(&extended, "extended.rt").expect("the extended scene is valid");
    packets_equal_single_rays(&extended, &RenderSettings::from_scene(&extended));
}

/// The batch render (2×2 packets, shadow and mirror packets) of `scene`
/// equals tracing every sample ray by ray, bit for bit, and counts the same
/// rays; with this CPU's BVH width and with four-wide nodes.
fn packets_equal_single_rays(scene: &Scene, settings: &RenderSettings) {
    let best = packets_equal_single_rays_as(scene, settings, BvhLayout::widest());
    let four_wide = packets_equal_single_rays_as(scene, settings, BvhLayout::Four);
    assert!(best == four_wide, "four-wide BVH nodes change the picture");
}

/// [`packets_equal_single_rays`] with the BVHs laid out as `layout`; returns
/// the picture's bits.
fn packets_equal_single_rays_as(scene: &Scene, settings: &RenderSettings, layout: BvhLayout) -> Vec<u32> {
    let settings = *settings;
    let prepared = with_bvh_layout(layout, || PreparedScene::new(scene));
    assert_eq!(prepared.accelerator().bvh_layout(), layout);
    let (batch, batch_stats) = render(&prepared, &settings, &NoProgress).expect("not cancelled");
    let pattern = SamplePattern::new(settings.samples_per_pixel());
    let mut context = TraceContext::new();
    for y in 0..settings.height {
        for x in 0..settings.width {
            let mut sum = glam::Vec3::ZERO;
            for index in 0..settings.samples_per_pixel() {
                let ray = camera_ray(prepared.camera(), &settings, &pattern, x, y, index);
                context.stats.camera_rays += 1;
                sum += trace(&prepared, &ray, settings.bounces, &mut context);
            }
            let single = sum / settings.samples_per_pixel() as f32;
            assert_eq!(
                single.to_array().map(f32::to_bits),
                batch.pixel(x, y).to_array().map(f32::to_bits),
                "pixel ({x}, {y})"
            );
        }
    }
    assert_eq!(context.stats, batch_stats);
    (0..settings.height)
        .flat_map(|y| (0..settings.width).map(move |x| (x, y)))
        .flat_map(|(x, y)| batch.pixel(x, y).to_array().map(f32::to_bits))
        .collect()
}

#[test]
fn a_partial_accumulation_differs_and_cancel_leaves_it_untouched() {
    let (scene, settings) = settings_and_scene();
    let prepared = PreparedScene::new(&scene);
    let (batch, _) = render(&prepared, &settings, &NoProgress).expect("not cancelled");
    let mut accumulator = Accumulator::new(settings.width, settings.height);
    accumulator
        .add_pass(&prepared, &settings, &NoProgress)
        .expect("not cancelled");
    assert_eq!(accumulator.samples_done(), 1);
    assert_ne!(accumulator.film(), batch, "one jittered sample cannot equal five");

    struct Stop;
    impl minirt::render::Progress for Stop {
        fn is_cancelled(&self) -> bool {
            true
        }
    }
    let before = accumulator.clone();
    assert!(accumulator.add_pass(&prepared, &settings, &Stop).is_err());
    assert_eq!(accumulator, before);
}

#[test]
fn set_camera_equals_preparing_again() {
    let (mut scene, settings) = settings_and_scene();
    let mut prepared = PreparedScene::new(&scene);
    scene.cameras[0].position.x += 1.5;
    prepared.set_camera(scene.camera());
    let fresh = PreparedScene::new(&scene);
    assert_eq!(prepared.camera(), fresh.camera());
    let (moved, _) = render(&prepared, &settings, &NoProgress).expect("not cancelled");
    let (again, _) = render(&fresh, &settings, &NoProgress).expect("not cancelled");
    assert_eq!(moved, again);
}
