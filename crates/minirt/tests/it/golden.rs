//! Reference-image tests: each scene in `tests/golden/NAME.rt` shows ONE
//! feature; it is rendered and compared with `tests/golden/NAME.png`.
//!
//! Tolerance: a pixel channel may differ from the reference by at most
//! 2/255 for at least 99.5% of the channel values, and by at most 16/255
//! anywhere. (This absorbs f32 rounding differences between platforms at
//! silhouette and shadow edges, while any real change — a moved light, a
//! flipped axis, a lost highlight — fails.)
//!
//! On failure the rendered image and an amplified difference image are
//! written to `target/golden-diff/NAME-{actual,diff}.png`.
//! `UPDATE_GOLDEN=1 cargo test -p minirt --test it golden` rewrites the references
//! (look at every one before committing it).
//!
//! Each scene is also rendered with four-wide BVH nodes (what CPUs without
//! AVX2 and the browser use), which must give the same bytes.

use minirt::geometry::{with_bvh_layout, BvhLayout};
use minirt::render::{render, NoProgress, PreparedScene, RenderSettings};
use minirt::Scene;
use std::path::{Path, PathBuf};

/// Channel difference (in 1/255 steps) that counts as "equal".
const SMALL_DIFFERENCE: u8 = 2;
/// Fraction of channel values that must be within [`SMALL_DIFFERENCE`].
const MIN_CLOSE_FRACTION: f64 = 0.995;
/// Largest channel difference allowed anywhere.
const MAX_DIFFERENCE: u8 = 16;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn diff_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/golden-diff")
}

/// Renders `tests/golden/NAME.rt` with its own settings (threads: 2) to 8-bit
/// RGB, with this CPU's BVH width and again with four-wide nodes, which
/// must give the same bytes.
fn render_scene(name: &str) -> (u32, u32, Vec<u8>) {
    let picture = render_scene_as(name, BvhLayout::widest());
    let four_wide = render_scene_as(name, BvhLayout::Four);
    assert!(picture == four_wide, "{name}: four-wide BVH nodes change the picture");
    picture
}

/// [`render_scene`] with the BVHs laid out as `layout`.
fn render_scene_as(name: &str, layout: BvhLayout) -> (u32, u32, Vec<u8>) {
    let path = golden_dir().join(format!("{name}.rt"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{}: {error}", path.display()));
    let scene = Scene::from_str(&text, &format!("{name}.rt")).unwrap_or_else(|error| panic!("{name}.rt: {error:?}"));
    let settings = RenderSettings {
        threads: 2,
        ..RenderSettings::from_scene(&scene)
    };
    let prepared = with_bvh_layout(layout, || PreparedScene::new(&scene));
    assert_eq!(prepared.accelerator().bvh_layout(), layout);
    let (film, _) = render(&prepared, &settings, &NoProgress).expect("not cancelled");
    (film.width, film.height, film.to_rgb8())
}

fn save_png(path: &Path, width: u32, height: u32, bytes: &[u8]) {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).unwrap();
    }
    image::save_buffer(path, bytes, width, height, image::ExtendedColorType::Rgb8).unwrap();
}

fn check(name: &str) {
    let (width, height, actual) = render_scene(name);
    let reference_path = golden_dir().join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|value| value == "1") {
        save_png(&reference_path, width, height, &actual);
        return;
    }
    let reference = match image::open(&reference_path) {
        Ok(reference) => reference.to_rgb8(),
        Err(error) => panic!(
            "{}: {error} (run with UPDATE_GOLDEN=1 to create it)",
            reference_path.display()
        ),
    };
    assert_eq!(
        (reference.width(), reference.height()),
        (width, height),
        "{name}: reference size differs"
    );
    let reference = reference.into_raw();
    let differences: Vec<u8> = actual.iter().zip(&reference).map(|(a, b)| a.abs_diff(*b)).collect();
    let close = differences.iter().filter(|&&d| d <= SMALL_DIFFERENCE).count();
    let close_fraction = close as f64 / differences.len() as f64;
    let worst = differences.iter().copied().max().unwrap_or(0);
    if close_fraction < MIN_CLOSE_FRACTION || worst > MAX_DIFFERENCE {
        let directory = diff_dir();
        save_png(&directory.join(format!("{name}-actual.png")), width, height, &actual);
        let amplified: Vec<u8> = differences.iter().map(|d| d.saturating_mul(8)).collect();
        save_png(&directory.join(format!("{name}-diff.png")), width, height, &amplified);
        panic!(
            "{name}: {:.3}% of channels within {SMALL_DIFFERENCE}/255 (need {:.1}%), worst difference {worst}/255 \
             (max {MAX_DIFFERENCE}); see {}",
            close_fraction * 100.0,
            MIN_CLOSE_FRACTION * 100.0,
            directory.display()
        );
    }
}

#[test]
fn sphere_lit_from_the_upper_left() {
    check("sphere_lit");
}

#[test]
fn plane_floor() {
    check("plane");
}

#[test]
fn cylinder_with_caps() {
    check("cylinder_caps");
}

#[test]
fn cone_with_base() {
    check("cone_base");
}

#[test]
fn triangle() {
    check("triangle");
}

#[test]
fn square() {
    check("square");
}

#[test]
fn colored_lights() {
    check("colored_lights");
}

#[test]
fn shadows() {
    check("shadows");
}

#[test]
fn specular_highlight() {
    check("specular");
}

#[test]
fn mirror_reflection_with_bounces() {
    check("mirror_bounces");
}

#[test]
fn antialiasing_16_samples() {
    check("antialiasing");
}

#[test]
fn camera_along_plus_z_has_plus_x_on_the_left() {
    check("camera_plus_z");
}

#[test]
fn camera_along_minus_y_uses_plus_z_as_up() {
    check("camera_minus_y");
}

#[test]
fn subject_scene_with_its_light_on_the_plane() {
    check("subject_light_on_plane");
}

#[test]
fn lights_lying_on_a_sphere_a_cylinder_cap_and_a_triangle() {
    check("lights_on_surfaces");
}
