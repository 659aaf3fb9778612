//! Unit tests of [`Texturing`] on hand-built scenes and surface points.

use super::*;
use crate::scene::{Image, Rgb, SceneBuilder, TextureId};

fn scene(textures: Vec<TextureKind>, bumps: Vec<(u32, f64)>, images: Vec<Image>) -> Scene {
    let mut builder = SceneBuilder::new().name("test").ambient(1.0, Rgb::WHITE);
    for (i, kind) in textures.into_iter().enumerate() {
        builder = builder.texture(format!("t{i}"), kind);
    }
    for (i, (image, strength)) in bumps.into_iter().enumerate() {
        builder = builder.bump(format!("b{i}"), ImageId(image), strength);
    }
    for image in images {
        builder = builder.image(image);
    }
    builder.build()
}

/// A `size`×`size` image with red = x/255 and green = y/255.
fn coordinate_image(size: u32) -> Image {
    let mut texels = Vec::new();
    for y in 0..size {
        for x in 0..size {
            texels.push([x as f32 / 255.0, y as f32 / 255.0, 0.0]);
        }
    }
    Image {
        source: "coords".into(),
        width: size,
        height: size,
        texels,
    }
}

fn flat_image(value: f32) -> Image {
    Image {
        source: "flat".into(),
        width: 4,
        height: 4,
        texels: vec![[value; 3]; 16],
    }
}

fn surface(point: Vec3, normal: Vec3, uv: Vec2, mapping: UvMapping) -> SurfacePoint {
    SurfacePoint {
        point,
        normal,
        uv,
        tangent: Vec3::X,
        bitangent: Vec3::Z,
        mapping,
    }
}

const RED: Rgb = Rgb([255, 0, 0]);
const BLUE: Rgb = Rgb([0, 0, 255]);

#[test]
fn image_texture_on_unit_mapping_reads_the_prescribed_texel() {
    let texturing = Texturing::new(&scene(
        vec![TextureKind::Image {
            image: ImageId(0),
            scale: 10.0,
        }],
        vec![],
        vec![coordinate_image(256)],
    ));
    for &(u, v) in &[(0.1, 0.2), (0.5, 0.5), (0.73, 0.91), (0.33, 0.004)] {
        let point = surface(Vec3::ZERO, Vec3::Y, Vec2::new(u, v), UvMapping::Unit);
        let color = texturing.color(TextureId(0), &point);
        // Bilinear between texel centers: x = 256·u − 0.5, y = 256·v − 0.5 (rows grow with v), clamped.
        let expected_x = 256.0 * u - 0.5;
        let expected_y = (256.0 * v - 0.5).clamp(0.0, 255.0);
        assert!((color.x * 255.0 - expected_x).abs() < 1e-2, "u {u}: {color}");
        assert!((color.y * 255.0 - expected_y).abs() < 1e-2, "v {v}: {color}");
    }
}

#[test]
fn image_texture_tiles_planar_coordinates_by_scale() {
    let texturing = Texturing::new(&scene(
        vec![TextureKind::Image {
            image: ImageId(0),
            scale: 4.0,
        }],
        vec![],
        vec![coordinate_image(256)],
    ));
    let at = |u: f32, v: f32| {
        texturing.color(
            TextureId(0),
            &surface(Vec3::ZERO, Vec3::Y, Vec2::new(u, v), UvMapping::Planar),
        )
    };
    let base = at(1.0, 2.0); // (0.25, 1 − 0.5) of one copy
    assert!(
        (base.x * 255.0 - 63.5).abs() < 1e-2 && (base.y * 255.0 - 127.5).abs() < 1e-2,
        "{base}"
    );
    for &(du, dv) in &[(4.0, 0.0), (-8.0, 4.0), (400.0, -40.0)] {
        let moved = at(1.0 + du, 2.0 + dv);
        assert!((moved - base).length() < 2e-3, "shift {du},{dv}: {moved} vs {base}");
    }
}

#[test]
fn solid_checker_alternates_in_world_cells() {
    let texturing = Texturing::new(&scene(
        vec![TextureKind::Checker {
            even: RED,
            odd: BLUE,
            scale: 2.0,
        }],
        vec![],
        vec![],
    ));
    let at = |x: f32, z: f32| {
        texturing.color(
            TextureId(0),
            &surface(Vec3::new(x, 0.0, z), Vec3::Y, Vec2::ZERO, UvMapping::Planar),
        )
    };
    assert_eq!(at(1.0, 1.0), RED.to_unit());
    assert_eq!(at(3.0, 1.0), BLUE.to_unit());
    assert_eq!(at(-1.0, 1.0), BLUE.to_unit());
    assert_eq!(at(-1.0, -1.0), RED.to_unit());
}

#[test]
fn uv_checker_uses_uv_where_it_spans_the_shape_and_the_solid_rule_on_planar_coordinates() {
    let texturing = Texturing::new(&scene(
        vec![TextureKind::UvChecker {
            even: RED,
            odd: BLUE,
            scale: 4.0,
        }],
        vec![],
        vec![],
    ));
    // uv cell (1, 0) is odd; the world point (0.5, 0.5, 0.5) is in the even solid cell of edge 4.
    let point = Vec3::splat(0.5);
    let uv = Vec2::new(0.3, 0.1);
    let on_sphere = texturing.color(TextureId(0), &surface(point, Vec3::Y, uv, UvMapping::Sphere));
    let on_cylinder = texturing.color(TextureId(0), &surface(point, Vec3::Y, uv, UvMapping::Unit));
    assert_eq!(on_sphere, BLUE.to_unit());
    assert_eq!(
        on_cylinder,
        BLUE.to_unit(),
        "cylinder/cone sides and triangles use their (u, v) too"
    );
    let far = Vec3::new(4.5, 0.5, 0.5);
    assert_eq!(
        texturing.color(TextureId(0), &surface(far, Vec3::Y, uv, UvMapping::Planar)),
        BLUE.to_unit()
    );
}

#[test]
fn flat_bump_leaves_the_normal_bit_for_bit() {
    let texturing = Texturing::new(&scene(vec![], vec![(0, 5.0)], vec![flat_image(0.6)]));
    let normal = Vec3::new(0.2, 0.9, -0.1).normalize();
    for mapping in [UvMapping::Sphere, UvMapping::Unit, UvMapping::Planar] {
        for &(u, v) in &[(0.0, 0.0), (0.5, 0.99), (37.0, -12.5)] {
            let point = surface(Vec3::ZERO, normal, Vec2::new(u, v), mapping);
            assert_eq!(texturing.bump(BumpId(0), &point, normal), normal);
            assert_eq!(texturing.bump(BumpId(0), &point, -normal), -normal);
        }
    }
}

#[test]
fn ramp_bump_tilts_by_the_documented_amount() {
    // Height rises 1/255 per texel along u over 256 texels: ∂h/∂u = 256/255.
    let ramp = coordinate_image(256);
    let ramp_red_only = Image {
        texels: ramp.texels.iter().map(|t| [t[0], t[0], t[0]]).collect(),
        ..ramp
    };
    let strength = 20.0;
    let texturing = Texturing::new(&scene(vec![], vec![(0, strength)], vec![ramp_red_only]));
    let point = surface(Vec3::ZERO, Vec3::Y, Vec2::new(0.4, 0.5), UvMapping::Unit);
    let tilted = texturing.bump(BumpId(0), &point, Vec3::Y);
    let slope = strength as f32 * RELIEF * 256.0 / 255.0;
    let expected = Vec3::new(-slope, 1.0, 0.0).normalize();
    assert!((tilted - expected).length() < 1e-4, "{tilted} vs {expected}");
}

#[test]
fn bump_v_direction_follows_the_image_orientation() {
    // Height grows down the image rows. Rows grow with v on every mapping, so
    // the height rises along the bitangent (+Z here) and the normal leans to −Z.
    let rows = coordinate_image(256);
    let rows_green_only = Image {
        texels: rows.texels.iter().map(|t| [t[1], t[1], t[1]]).collect(),
        ..rows
    };
    let texturing = Texturing::new(&scene(vec![], vec![(0, 10.0)], vec![rows_green_only]));
    let lean = |mapping| {
        let point = surface(Vec3::ZERO, Vec3::Y, Vec2::new(0.5, 0.4), mapping);
        texturing.bump(BumpId(0), &point, Vec3::Y).z
    };
    assert!(lean(UvMapping::Sphere) < -0.01);
    assert!(lean(UvMapping::Unit) < -0.01);
    assert!(lean(UvMapping::Planar) < -0.01);
}

#[test]
fn unknown_ids_do_not_panic() {
    let texturing = Texturing::new(&scene(
        vec![TextureKind::Image {
            image: ImageId(7),
            scale: 1.0,
        }],
        vec![(9, 1.0)],
        vec![],
    ));
    let point = surface(Vec3::ZERO, Vec3::Y, Vec2::ZERO, UvMapping::Sphere);
    assert_eq!(texturing.color(TextureId(0), &point), MISSING_TEXTURE_COLOR);
    assert_eq!(texturing.color(TextureId(3), &point), MISSING_TEXTURE_COLOR);
    assert_eq!(texturing.bump(BumpId(0), &point, Vec3::Y), Vec3::Y);
    assert_eq!(texturing.bump(BumpId(5), &point, Vec3::Y), Vec3::Y);
}

#[test]
fn one_image_shared_by_textures_is_converted_once() {
    let texturing = Texturing::new(&scene(
        vec![
            TextureKind::Image {
                image: ImageId(0),
                scale: 1.0,
            },
            TextureKind::Image {
                image: ImageId(0),
                scale: 2.0,
            },
        ],
        vec![(0, 1.0), (0, 2.0)],
        vec![flat_image(0.5)],
    ));
    assert_eq!(texturing.color_maps.len(), 1);
    assert_eq!(texturing.height_maps.len(), 1);
}
