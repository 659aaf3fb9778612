//! Path mode against answers known in closed form (docs/format.md, "Path mode"), with
//! tolerances from the measured noise of each pixel (the samples are
//! deterministic, so each run gives the same numbers; the bounds are
//! several standard errors wide):
//!
//! - white furnace: in a sky of radiance 1, a white diffuse sphere is
//!   invisible (every pixel 1), and every other opaque lobe, smooth or
//!   rough, gives at most 1;
//! - a smooth glass sphere in a uniform sky is invisible too;
//! - a diffuse plane under a point light shows E · albedo / π;
//! - a small sphere light far away gives the picture of the point light
//!   of the same intensity;
//!
//! and path-mode pictures that must not depend on how they were rendered
//! (threads, tiles, bands, progressive passes).

use glam::{DVec3, Vec3};
use minirt::render::path::integrator::pixel_sample;
use minirt::render::{
    render, render_bands, Accumulator, NoProgress, PreparedScene, RenderSettings, TileRect, TraceContext,
};
use minirt::scene::RenderMode;
use minirt::{Film, Scene};
use std::f64::consts::PI;

/// The scene of `text`, which must load.
fn scene(text: &str) -> Scene {
    Scene::from_str(text, "path.rt").unwrap_or_else(|error| panic!("{error}"))
}

/// Each pixel's mean and the standard error of that mean, over `samples`
/// path samples, one channel (green).
struct Estimate {
    width: u32,
    means: Vec<f64>,
    errors: Vec<f64>,
}

impl Estimate {
    fn of(scene: &Scene, width: u32, height: u32, samples: u32) -> Estimate {
        let prepared = PreparedScene::new(scene);
        let settings = RenderSettings {
            width,
            height,
            samples,
            mode: RenderMode::Path,
            ..RenderSettings::from_scene(scene)
        };
        let mut context = TraceContext::new();
        let (mut means, mut errors) = (Vec::new(), Vec::new());
        for y in 0..height {
            for x in 0..width {
                let (mut sum, mut squares) = (0.0f64, 0.0f64);
                for index in 0..samples {
                    let value = f64::from(pixel_sample(&prepared, &settings, x, y, index, &mut context).y);
                    sum += value;
                    squares += value * value;
                }
                let mean = sum / f64::from(samples);
                let variance = (squares / f64::from(samples) - mean * mean).max(0.0);
                means.push(mean);
                errors.push((variance / f64::from(samples)).sqrt());
            }
        }
        Estimate { width, means, errors }
    }

    fn at(&self, x: u32, y: u32) -> (f64, f64) {
        let index = (y * self.width + x) as usize;
        (self.means[index], self.errors[index])
    }

    /// Asserts every pixel is `expected` within `sigmas` standard errors
    /// (plus `slack`), and that the picture's mean is within 5 of its own.
    fn assert_all(&self, expected: f64, sigmas: f64, slack: f64, what: &str) {
        for (index, (&mean, &error)) in self.means.iter().zip(&self.errors).enumerate() {
            assert!(
                (mean - expected).abs() <= sigmas * error + slack,
                "{what}: pixel {index} is {mean:.4} ± {error:.4}, expected {expected}"
            );
        }
        let count = self.means.len() as f64;
        let mean = self.means.iter().sum::<f64>() / count;
        let error = (self.errors.iter().map(|e| e * e).sum::<f64>()).sqrt() / count;
        assert!(
            (mean - expected).abs() <= 5.0 * error + slack,
            "{what}: mean {mean:.5} ± {error:.5}, expected {expected}"
        );
    }
}

/// A sphere of radius 1 at the origin filling most of a 16×12 view, in a
/// sky of radiance 1 (`A 1 255,255,255`), no light, many bounces.
fn furnace(material: &str) -> Scene {
    scene(&format!(
        "R 16 12\nA 1 255,255,255\nC 0,0,3.2 0,0,-1 45 1 64\n{material}\nsp 0,0,0 2 255,255,255 probe\n"
    ))
}

#[test]
fn a_white_diffuse_sphere_vanishes_in_a_white_furnace() {
    // A pure Lambertian of albedo 1: reflection 0, diffuse 1, specular 0.
    let estimate = Estimate::of(&furnace("MA probe 255,255,255 0 1 0 1"), 16, 12, 256);
    estimate.assert_all(1.0, 5.0, 1e-4, "white diffuse");
}

#[test]
fn every_opaque_lobe_reflects_at_most_what_arrives_in_a_white_furnace() {
    for (name, material) in [
        ("mirror", "M probe 255,255,255 1"),
        ("classic glossy", "MA probe 255,255,255 0 0 1 1"),
        ("classic default", "M probe 255,255,255 0"),
        ("smooth metal", "mat probe 255,255,255 1 0 1.5 0 0 0,0,0"),
        ("rough metal", "mat probe 255,255,255 1 1 1.5 0 0 0,0,0"),
        ("smooth plastic", "mat probe 255,255,255 0 0 1.5 0 0 0,0,0"),
        ("rough plastic", "mat probe 255,255,255 0 1 1.5 0 0 0,0,0"),
    ] {
        let estimate = Estimate::of(&furnace(material), 16, 12, 128);
        for y in 0..12 {
            for x in 0..16 {
                let (mean, error) = estimate.at(x, y);
                assert!(
                    mean <= 1.0 + 5.0 * error + 1e-4,
                    "{name}: pixel ({x}, {y}) is {mean:.4} ± {error:.4} > 1"
                );
                assert!(mean > 0.2, "{name}: pixel ({x}, {y}) is {mean:.4}: light lost");
            }
        }
    }
    // The perfect mirror loses nothing: exactly the sky everywhere.
    let mirror = Estimate::of(&furnace("M probe 255,255,255 1"), 16, 12, 16);
    mirror.assert_all(1.0, 0.0, 1e-5, "mirror");
}

#[test]
fn a_smooth_glass_sphere_vanishes_in_a_uniform_sky() {
    let estimate = Estimate::of(&furnace("mat probe 255,255,255 0 0 1.5 1 0 0,0,0"), 16, 12, 256);
    estimate.assert_all(1.0, 5.0, 2e-3, "glass");
}

#[test]
fn a_diffuse_plane_under_a_point_light_shows_irradiance_times_albedo_over_pi() {
    // The only finite object is a tiny sphere far below the floor, so the
    // scene's bounds centre is (0, −50, 0) and D is the light's distance to it.
    let text = "R 24 18\nA 0 0,0,0\nC 0,3,4 0,-0.6,-0.8 60 1 0\nL 0.5,2,-0.3 0.8 255,255,255\n\
                MA grey 153,153,153 0 1 0 1\nMA black 0,0,0 0 1 0 1\n\
                pl 0,0,0 0,1,0 255,255,255 grey\nsp 0,-50,0 0.01 0,0,0 black\n";
    let scene = scene(text);
    let estimate = Estimate::of(&scene, 24, 18, 16);
    let light = DVec3::new(0.5, 2.0, -0.3);
    let d = (light - DVec3::new(0.0, -50.0, 0.0)).length();
    let intensity = PI * 0.8 * d * d;
    let albedo = 153.0 / 255.0;
    let camera = minirt::render::camera::CameraBasis::new(scene.camera());
    let mut checked = 0;
    for (x, y) in [(3, 10), (12, 9), (20, 14), (6, 16), (18, 11)] {
        let ray = camera.ray(x as f32 + 0.5, y as f32 + 0.5, 24, 18);
        let (origin, direction) = (ray.origin.as_dvec3(), ray.direction.as_dvec3());
        let point = origin + direction * (-origin.y / direction.y);
        let to_light = light - point;
        let irradiance = intensity * (to_light.y / to_light.length()) / to_light.length_squared();
        let expected = irradiance * albedo / PI;
        let (mean, error) = estimate.at(x, y);
        // The pixel averages a footprint of the floor: allow the variation across it.
        assert!(
            (mean - expected).abs() <= 5.0 * error + 0.02 * expected,
            "pixel ({x}, {y}): {mean:.4} ± {error:.4}, expected {expected:.4}"
        );
        checked += 1;
    }
    assert_eq!(checked, 5);
}

#[test]
fn a_small_far_sphere_light_gives_the_point_light_s_picture() {
    let base = "R 20 15\nA 0 0,0,0\nC 0,2,5 0,-0.3,-1 60 1 1\nMA white 255,255,255 0 1 0 1\n\
                pl 0,0,0 0,1,0 200,200,200 white\nsp 0,1,0 2 255,120,80 white\n";
    let point = Estimate::of(&scene(&format!("{base}L -30,40,20 0.7 255,255,255\n")), 20, 15, 64);
    let sphere = Estimate::of(&scene(&format!("{base}L -30,40,20 0.7 255,255,255 0.5\n")), 20, 15, 64);
    let (mut total_point, mut total_sphere, mut variance) = (0.0, 0.0, 0.0);
    for y in 0..15 {
        for x in 0..20 {
            let ((a, ea), (b, eb)) = (point.at(x, y), sphere.at(x, y));
            total_point += a;
            total_sphere += b;
            variance += ea * ea + eb * eb;
        }
    }
    let difference = (total_point - total_sphere).abs();
    assert!(
        difference <= 5.0 * variance.sqrt() + 0.01 * total_point,
        "point light {total_point:.3}, sphere light {total_sphere:.3}, difference {difference:.3} (σ {:.3})",
        variance.sqrt()
    );
}

/// A small path-mode scene of every kind of light and several materials.
fn mixed_scene() -> Scene {
    scene(
        "R 37 23\nA 0.3 200,220,255\nC 0,1.5,5 0,-0.2,-1 60 6 3\nPT\nDOF 0.05 5\n\
         L -3,4,2 0.8 255,230,200\nL 2,3,1 0.5 255,255,255 0.4\n\
         mat glass 255,255,255 0 0.1 1.5 1 0 0,0,0\nmat lamp 255,255,255 0 1 1 0 3 255,200,120\n\
         mat gold 255,200,80 1 0.3 1.5 0 0 0,0,0\nmat clay 200,120,90 0 0.5 1.5 0 0 0,0,0\n\
         pl 0,0,0 0,1,0 180,180,180\nsp -1.2,0.6,0 1.2 255,255,255 glass\nsp 1,0.5,-0.5 1 255,255,255 gold\n\
         cy 0,0.3,1 0,1,0 0.4 0.6 255,255,255 lamp\nsq 0,1,-2 0,0,1 1.5 255,255,255 clay\n",
    )
}

fn bits(film: &Film) -> Vec<u32> {
    film.pixels
        .iter()
        .flat_map(|p| p.to_array().map(f32::to_bits))
        .collect()
}

#[test]
fn path_pictures_do_not_depend_on_threads_tiles_bands_or_passes() {
    let scene = mixed_scene();
    assert_eq!(scene.mode, RenderMode::Path);
    let prepared = PreparedScene::new(&scene);
    let settings = |threads| RenderSettings {
        threads,
        ..RenderSettings::from_scene(&scene)
    };
    let (one, _) = render(&prepared, &settings(1), &NoProgress).expect("rendered");
    let (two, _) = render(&prepared, &settings(2), &NoProgress).expect("rendered");
    assert_eq!(bits(&one), bits(&two), "1 and 2 threads");
    assert!(one.pixels.iter().any(|p| p.max_element() > 0.05), "something is lit");
    // Bands of whole rows.
    let mut banded = Film::new(one.width, one.height);
    render_bands(
        &prepared,
        &settings(2),
        TileRect::whole(one.width, one.height),
        &NoProgress,
        |band, first| {
            let start = (first * band.width) as usize;
            banded.pixels[start..start + band.pixels.len()].copy_from_slice(&band.pixels);
            Ok::<(), minirt::render::Cancelled>(())
        },
    )
    .expect("bands");
    assert_eq!(bits(&one), bits(&banded), "bands");
    // One sample index per pass, as the viewer renders.
    let mut accumulator = Accumulator::new(one.width, one.height);
    while !accumulator.is_complete(&settings(2)) {
        accumulator
            .add_pass(&prepared, &settings(2), &NoProgress)
            .expect("pass");
    }
    let progressive = accumulator.film();
    assert_eq!(bits(&one), bits(&progressive), "progressive passes");
    assert_eq!(progressive.to_rgb8(), one.to_rgb8(), "the same sRGB bytes");
    assert_ne!(one.encoding, minirt::render::film::Encoding::Linear);
}

#[test]
fn path_mode_writes_srgb_and_classic_mode_does_not() {
    let scene = mixed_scene();
    let prepared = PreparedScene::new(&scene);
    let settings = RenderSettings {
        width: 8,
        height: 6,
        ..RenderSettings::from_scene(&scene)
    };
    let (film, _) = render(&prepared, &settings, &NoProgress).expect("rendered");
    let srgb = film.to_rgb8();
    let linear = film.clone().encoded(minirt::render::film::Encoding::Linear).to_rgb8();
    for (s, l) in srgb.iter().zip(&linear) {
        assert!(s >= l, "sRGB brightens every value below 1");
    }
    assert_ne!(srgb, linear);
    let classic = RenderSettings {
        mode: RenderMode::Classic,
        ..settings
    };
    let (film, _) = render(&prepared, &classic, &NoProgress).expect("rendered");
    assert_eq!(film.encoding, minirt::render::film::Encoding::Linear);
    let _ = Vec3::ZERO;
}

#[test]
fn glass_of_index_one_lets_the_sky_through_rough_or_smooth() {
    for roughness in ["0", "0.5"] {
        let estimate = Estimate::of(
            &furnace(&format!("mat probe 255,255,255 0 {roughness} 1 1 0 0,0,0")),
            16,
            12,
            16,
        );
        estimate.assert_all(1.0, 5.0, 1e-3, &format!("glass of ior 1, roughness {roughness}"));
    }
}
