//! A light lying exactly on a surface (a plane, a sphere, a cylinder cap, a
//! triangle) must light the scene as if it were a hair off that surface: a
//! shadow ray counts only occluders strictly between the point and the
//! light. Regression test for the speckled false shadow on the 42 subject's
//! scene, whose light `-40,0,30` is on the plane `y = 0`.

use minirt::render::{render, NoProgress, PreparedScene, RenderSettings};
use minirt::Scene;

/// Renders `text` at its own settings (one thread) to 8-bit RGB.
fn render_text(text: &str) -> Vec<u8> {
    let scene = Scene::from_str(text, "lights.rt").unwrap_or_else(|error| panic!("{error}"));
    let settings = RenderSettings {
        threads: 1,
        ..RenderSettings::from_scene(&scene)
    };
    let (film, _) = render(&PreparedScene::new(&scene), &settings, &NoProgress).expect("not cancelled");
    film.to_rgb8()
}

/// How many pixels of two 8-bit RGB pictures differ by more than 2 levels
/// in some channel.
fn differing_pixels(a: &[u8], b: &[u8]) -> usize {
    a.chunks(3)
        .zip(b.chunks(3))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(a, b)| a.abs_diff(*b) > 2))
        .count()
}

/// Asserts that `differing` of `pixels` is at most one in a thousand: moving
/// a light by a thousandth changes shading by well under one level, so only
/// a handful of pixels exactly on a real shadow's edge may differ more.
fn assert_few(differing: usize, pixels: usize, what: &str) {
    assert!(
        differing * 1000 <= pixels,
        "{differing} of {pixels} pixels differ {what}: false shadows"
    );
}

/// Asserts that the scene with `light` on a surface looks like the same
/// scene with the light `lifted` 0.001 off the surface, towards the side the
/// camera sees.
fn assert_lit_as_if_lifted(scene: &str, light: &str, lifted: &str) {
    let on_surface = render_text(&scene.replace("LIGHT", light));
    let off_surface = render_text(&scene.replace("LIGHT", lifted));
    let what = format!("with the light at {light} instead of {lifted}");
    assert_few(differing_pixels(&on_surface, &off_surface), on_surface.len() / 3, &what);
}

#[test]
fn a_light_on_a_plane_casts_no_false_shadow() {
    // The subject's scene and camera, both on the plane y = 0 (the horizon
    // is the middle of the picture). A light on the plane lights both sides
    // of it: above the horizon the picture must match the light lifted
    // 0.001 above the plane, below it the light lowered 0.001 below.
    let (width, height) = (120, 80);
    let scene = format!(
        "R {width} {height}\nA 0.2 255,255,255\nC -50,0,20 1,0,0 70 1 0\nL LIGHT 0.7 255,255,255\n\
         pl 0,0,0 0,1.0,0 255,0,225\nsp 0,0,20 20 255,0,0\ncy 50.0,0.0,20.6 0,0,1.0 14.2 21.42 10,0,255\n"
    );
    let on_plane = render_text(&scene.replace("LIGHT", "-40,0,30"));
    let above = render_text(&scene.replace("LIGHT", "-40,0.001,30"));
    let below = render_text(&scene.replace("LIGHT", "-40,-0.001,30"));
    // The rows wholly above and wholly below the horizon (one row each side left out).
    let half = (height / 2 - 1) * width * 3;
    let upper = ..half;
    let lower = on_plane.len() - half..;
    let pixels = half / 3;
    assert_few(
        differing_pixels(&on_plane[upper], &above[upper]),
        pixels,
        "above the horizon from the light lifted above the plane",
    );
    assert_few(
        differing_pixels(&on_plane[lower.clone()], &below[lower]),
        pixels,
        "below the horizon from the light lowered below the plane",
    );
}

/// A floor lit by one light on the underside of a floating object.
const FLOOR_UNDER: &str = "R 120 80\nA 0.1 255,255,255\nC 0,7,9 0,-0.6,-1 60 1 0\nL LIGHT 0.8 255,255,255\n\
                           pl 0,0,0 0,1,0 230,230,230\n";

#[test]
fn a_light_on_a_sphere_casts_no_false_shadow() {
    let scene = format!("{FLOOR_UNDER}sp 0,2,0 2 200,200,200\n");
    assert_lit_as_if_lifted(&scene, "0,1,0", "0,0.999,0");
}

#[test]
fn a_light_on_a_cylinder_cap_casts_no_false_shadow() {
    let scene = format!("{FLOOR_UNDER}cy 0,2,0 0,1,0 1.6 2 200,200,200\n");
    assert_lit_as_if_lifted(&scene, "0.3,1,0.2", "0.3,0.999,0.2");
}

#[test]
fn a_light_on_a_triangle_casts_no_false_shadow() {
    let scene = format!("{FLOOR_UNDER}tr -1,1,-1 1,1,-1 0,1,1.5 200,200,200\n");
    assert_lit_as_if_lifted(&scene, "0,1,0", "0,0.999,0");
}
