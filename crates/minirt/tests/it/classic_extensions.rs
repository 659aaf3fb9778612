//! The path mode's elements rendered in classic mode (docs/format.md, "The
//! path mode's elements in classic mode"): a sphere light casts soft shadows as
//! samples add up (a point light's stay hard), a `mat`'s glass shows what
//! lies behind it, its emission is added unlit, and `DOF` blurs what is
//! out of focus while the plane in focus stays sharp.

use minirt::render::{render, NoProgress, PreparedScene, RenderSettings};
use minirt::{Film, Scene};

fn rendered(text: &str) -> Film {
    let scene = Scene::from_str(text, "classic.rt").unwrap_or_else(|error| panic!("{error}"));
    let prepared = PreparedScene::new(&scene);
    render(&prepared, &RenderSettings::from_scene(&scene), &NoProgress)
        .expect("not cancelled")
        .0
}

/// The distinct grey levels (0–255, green channel) of a row of the picture.
fn levels(film: &Film, row: u32) -> Vec<u8> {
    let bytes = film.to_rgb8();
    let mut found: Vec<u8> = (0..film.width)
        .map(|x| bytes[((row * film.width + x) * 3 + 1) as usize])
        .collect();
    found.sort_unstable();
    found.dedup();
    found
}

#[test]
fn a_sphere_light_casts_a_soft_shadow_and_a_point_light_a_hard_one() {
    // Looking straight down at a floor with a pole's shadow across it.
    let scene = |radius: &str| {
        format!(
            "R 60 20\nA 0 0,0,0\nC 0,6,0 0,-1,0 50 64 0\nL -3,3,0 0.9 255,255,255{radius}\n\
             pl 0,0,0 0,1,0 255,255,255\ncy 0,1,0 0,0,1 0.3 10 255,255,255\n"
        )
    };
    let hard = rendered(&scene(""));
    let soft = rendered(&scene(" 1"));
    // A hard shadow's row holds the lit floor's smooth ramp and black;
    // a soft one adds the penumbra's in-between values next to the shadow.
    let hard_levels = levels(&hard, 10);
    let soft_levels = levels(&soft, 10);
    assert!(
        hard_levels.contains(&0),
        "the point light's umbra is black: {hard_levels:?}"
    );
    let bytes = soft.to_rgb8();
    let hard_bytes = hard.to_rgb8();
    let penumbra = (0..60)
        .filter(|&x| {
            let at = |b: &[u8]| b[((10 * 60 + x) * 3 + 1) as usize];
            at(&hard_bytes) == 0 && at(&bytes) > 0
        })
        .count();
    assert!(
        penumbra >= 2,
        "the sphere light lights part of the point light's umbra: {soft_levels:?}"
    );
}

#[test]
fn a_glass_mat_shows_the_wall_behind_it_and_emission_is_added_unlit() {
    // No light at all: only the emission and what the glass lets through.
    let text = "R 21 21\nA 0 0,0,0\nC 0,0,5 0,0,-1 40 1 4\n\
                mat glow 255,255,255 0 1 1 0 1 255,0,0\nmat glass 255,255,255 0 0 1.5 1 0 0,0,0\n\
                pl 0,0,-5 0,0,1 255,255,255 glow\nsp 0,0,0 2 255,255,255 glass\n";
    let film = rendered(text);
    let center = film.pixel(10, 10);
    let corner = film.pixel(0, 0);
    assert!(corner.x > 0.99 && corner.y < 0.01, "the glowing wall is red: {corner}");
    assert!(center.x > 0.9 && center.y < 0.01, "seen through the glass: {center}");
    // Without transmission the sphere would be black (no light, no emission of its own).
    let opaque = rendered(&text.replace("0 0 1.5 1 0 0,0,0", "0 0 1.5 0 0 0,0,0"));
    assert!(opaque.pixel(10, 10).x < 0.05, "{}", opaque.pixel(10, 10));
}

#[test]
fn depth_of_field_blurs_what_is_out_of_focus_only() {
    let base = "R 40 20\nA 1 255,255,255\nC 0,0,5 0,0,-1 40 64 0\n\
                sp -1,0,0 1 255,0,0\nsp 1.5,0,-5 2 0,0,255\n";
    let pinhole = rendered(base);
    let lens = rendered(&format!("{base}DOF 0.3 5\n"));
    let (sharp, blurred) = (pinhole.to_rgb8(), lens.to_rgb8());
    // Left half (the red sphere, in focus at distance 5): nearly unchanged.
    let differing = |x0: u32, x1: u32| {
        (0..20)
            .flat_map(|y| (x0..x1).map(move |x| (y * 40 + x) as usize * 3))
            .filter(|&i| {
                sharp[i..i + 3]
                    .iter()
                    .zip(&blurred[i..i + 3])
                    .any(|(a, b)| a.abs_diff(*b) > 40)
            })
            .count()
    };
    let near_focus = differing(0, 20);
    let far = differing(20, 40);
    assert!(
        far > 3 * near_focus.max(1),
        "out of focus {far} pixels changed, in focus {near_focus}"
    );
}
