//! End-to-end texture tests: scenes from text (images supplied in memory)
//! rendered through the whole pipeline, compared with what docs/textures.md
//! prescribes, computed here independently from the formulas (camera ray,
//! analytic hit, (u, v), bilinear lookup or checker parity).
//!
//! The scenes use only an ambient light of ratio 1 and color 255,255,255 and
//! one sample per pixel, so a pixel's linear value is exactly the base color
//! of the surface point its center sees.

use glam::{DVec3, Vec3};
use minirt::diagnostic::DiagnosticKind;
use minirt::geometry::{Hit, Ray};
use minirt::render::texturing::Texturing;
use minirt::render::{render, Film, NoProgress, PreparedScene, RenderSettings};
use minirt::scene::{
    self as model, AssetLoader, BumpId, Image, ImageId, LoadOptions, LoadedAsset, Rgb, SceneBuilder, TextureId,
    TextureKind,
};
use minirt::Scene;
use std::f64::consts::PI;

// ---------------------------------------------------------------- support

/// Images by path, in memory.
struct MemoryAssets(Vec<(&'static str, Vec<u8>)>);

impl AssetLoader for MemoryAssets {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        self.0
            .iter()
            .find(|(name, _)| *name == path)
            .map(|(name, bytes)| LoadedAsset {
                resolved: name.to_string(),
                bytes: bytes.clone(),
            })
            .ok_or_else(|| format!("no such test image `{path}`"))
    }
}

fn png(width: u32, height: u32, texel: impl Fn(u32, u32) -> [u8; 3]) -> Vec<u8> {
    let image = image::RgbImage::from_fn(width, height, |x, y| image::Rgb(texel(x, y)));
    let mut bytes = std::io::Cursor::new(Vec::new());
    image
        .write_to(&mut bytes, image::ImageFormat::Png)
        .expect("encoding a test PNG");
    bytes.into_inner()
}

/// 256×256, red = column, green = row: the color tells where it came from.
fn coordinate_png() -> Vec<u8> {
    png(256, 256, |x, y| [x as u8, y as u8, 0])
}

/// 64×64 of fixed pseudo-random gray levels.
fn noise_png() -> Vec<u8> {
    let mut state: u32 = 0x1234_5678;
    let mut levels = Vec::new();
    for _ in 0..64 * 64 {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        levels.push((state >> 24) as u8);
    }
    png(64, 64, |x, y| [levels[(y * 64 + x) as usize]; 3])
}

fn flat_png() -> Vec<u8> {
    png(16, 16, |_, _| [140, 140, 140])
}

fn assets() -> MemoryAssets {
    MemoryAssets(vec![
        ("coords.png", coordinate_png()),
        ("noise.png", noise_png()),
        ("flat.png", flat_png()),
        ("garbage.png", b"this is not an image".to_vec()),
    ])
}

fn load(text: &str) -> Result<Scene, minirt::SceneError> {
    let loader = assets();
    Scene::from_str_with(
        text,
        "textures.rt",
        LoadOptions {
            camera: None,
            loader: &loader,
            ..Default::default()
        },
    )
    .map(|loaded| loaded.scene)
}

fn render_text(text: &str) -> Film {
    let scene = match load(text) {
        Ok(scene) => scene,
        Err(error) => panic!("test scene does not load:\n{error}\n{text}"),
    };
    render_scene(&scene)
}

fn render_scene(scene: &Scene) -> Film {
    let prepared = PreparedScene::new(scene);
    let settings = RenderSettings::from_scene(scene);
    match render(&prepared, &settings, &NoProgress) {
        Ok((film, _)) => film,
        Err(_) => panic!("render cancelled"),
    }
}

/// The primary ray direction through the center of pixel (x, y), from
/// docs/format.md ("Scene-wide elements", "Objects"), in f64.
fn camera_ray(direction: DVec3, fov_degrees: f64, width: u32, height: u32, x: u32, y: u32) -> DVec3 {
    let forward = direction.normalize();
    let world_up = if forward.cross(DVec3::Y).length() < 1e-9 {
        DVec3::Z
    } else {
        DVec3::Y
    };
    let up = (world_up - forward * world_up.dot(forward)).normalize();
    let right = forward.cross(up);
    let half_width = (fov_degrees.to_radians() / 2.0).tan();
    let half_height = half_width * height as f64 / width as f64;
    let horizontal = (2.0 * (x as f64 + 0.5) / width as f64 - 1.0) * half_width;
    let vertical = (1.0 - 2.0 * (y as f64 + 0.5) / height as f64) * half_height;
    (forward + right * horizontal + up * vertical).normalize()
}

/// The coordinate image's bilinear value at image coordinates (x, y) ∈ [0, 1]
/// (y down the rows), clamped in y, as (red, green) in 0..=255 units (valid
/// away from the x seam). Spheres, cylinders and cones use (u, v) as they
/// are: x = u, y = v (row 0 at v = 0); triangles and squares x = u,
/// y = 1 − v (row 0 at v = 1); planes (u, v) / scale tiled.
fn coordinate_texel(x: f64, y: f64) -> (f64, f64) {
    let red = 256.0 * x - 0.5;
    let green = (256.0 * y - 0.5).clamp(0.0, 255.0);
    (red, green)
}

const WIDTH: u32 = 64;
const HEIGHT: u32 = 48;
const FOV: f64 = 50.0;

/// How a test case's base colors are produced.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pipeline {
    /// A hand-built scene, `geometry::Shape::surface` and `Texturing::color`
    /// only (no parser, no renderer).
    SurfaceOnly,
    /// The hand-built scene prepared and rendered (no parser).
    Rendered,
    /// Scene text → parse → resolve → prepare → render (the whole program).
    Parsed,
}

/// One mapping case: a camera, one textured object as scene text and as the
/// resolved model it stands for.
struct Case {
    eye: DVec3,
    direction: DVec3,
    texture_line: &'static str,
    object_line: &'static str,
    shape: TestShape,
    texture: TextureKind,
}

fn v3(value: DVec3) -> String {
    format!("{},{},{}", value.x, value.y, value.z)
}

/// The base color seen through each pixel center (row-major), `None` where
/// nothing is hit (surface-only pipeline) — the rendered pipeline gives the
/// pixel itself, which is the base color under a white ambient light of ratio 1.
fn base_colors(case: &Case, pipeline: Pipeline) -> Vec<Option<Vec3>> {
    match pipeline {
        Pipeline::Parsed => {
            let text = format!(
                "R {WIDTH} {HEIGHT}\nC {} {} {FOV} 1 0 2\nA 1 255,255,255\nM flat 255,255,255 0\n{}\n{} 255,255,255 flat {}\n",
                v3(case.eye),
                v3(case.direction),
                case.texture_line,
                case.object_line,
                case.texture_line.split_whitespace().nth(1).unwrap_or_default()
            );
            render_text(&text).pixels.into_iter().map(Some).collect()
        }
        Pipeline::SurfaceOnly => {
            let scene = hand_scene(case.texture).build();
            let texturing = Texturing::new(&scene);
            let shape = case.shape.prepared();
            let mut colors = Vec::new();
            for y in 0..HEIGHT {
                for x in 0..WIDTH {
                    let ray = Ray {
                        origin: case.eye.as_vec3(),
                        direction: camera_ray(case.direction, FOV, WIDTH, HEIGHT, x, y).as_vec3(),
                    };
                    colors.push(shape.intersect(&ray, 0.0, f32::INFINITY).map(|(t, part, extra)| {
                        let hit = Hit {
                            t,
                            shape: 0,
                            primitive: 0,
                            part,
                            extra,
                        };
                        texturing.color(TextureId(0), &shape.surface(&ray, &hit))
                    }));
                }
            }
            colors
        }
        Pipeline::Rendered => {
            let scene = hand_scene(case.texture)
                .camera(case.eye, case.direction, FOV)
                .resolution(WIDTH, HEIGHT)
                .material(model::Material {
                    name: "flat".into(),
                    color: Rgb::WHITE,
                    reflection: 0.0,
                    diffuse: model::Material::DEFAULT_DIFFUSE,
                    specular: model::Material::DEFAULT_SPECULAR,
                    shininess: model::Material::DEFAULT_SHININESS,
                    physical: None,
                })
                .shape(case.shape, Rgb::WHITE)
                .with_material(model::MaterialId(0))
                .with_texture(TextureId(0))
                .build();
            render_scene(&scene).pixels.into_iter().map(Some).collect()
        }
    }
}

/// A scene seen with one sample and no bounce under a white ambient light of
/// ratio 1, with one texture and the coordinate image as image 0.
fn hand_scene(texture: TextureKind) -> SceneBuilder {
    let mut texels = Vec::new();
    for y in 0..256 {
        for x in 0..256 {
            texels.push([x as f32 / 255.0, y as f32 / 255.0, 0.0]);
        }
    }
    SceneBuilder::new()
        .name("hand")
        .camera(DVec3::ZERO, DVec3::NEG_Z, FOV)
        .samples(1)
        .bounces(0)
        .threads(1)
        .ambient(1.0, Rgb::WHITE)
        .texture("texture", texture)
        .image(Image {
            source: "coords".into(),
            width: 256,
            height: 256,
            texels,
        })
}

/// Checks every 3rd pixel: `expected` gives, for a camera ray direction, the
/// expected (red, green) in 0..=255 units, or `None` to skip the pixel.
/// Returns how many pixels were checked.
fn assert_red_green(case: &Case, pipeline: Pipeline, expected: impl Fn(DVec3) -> Option<(f64, f64)>) -> usize {
    let colors = base_colors(case, pipeline);
    let mut checked = 0;
    for y in (0..HEIGHT).step_by(3) {
        for x in (0..WIDTH).step_by(3) {
            let ray = camera_ray(case.direction, FOV, WIDTH, HEIGHT, x, y);
            let Some((red, green)) = expected(ray) else {
                continue;
            };
            let Some(color) = colors[(y * WIDTH + x) as usize] else {
                panic!("{pipeline:?}: pixel ({x}, {y}) should see the object");
            };
            let color = color * 255.0;
            assert!(
                (color.x as f64 - red).abs() <= 1.5 && (color.y as f64 - green).abs() <= 1.5,
                "{pipeline:?}: pixel ({x}, {y}): r,g = {:.2},{:.2}, expected {red:.2},{green:.2}",
                color.x,
                color.y
            );
            checked += 1;
        }
    }
    checked
}

/// The whole program, from scene text, on every mapping case.
#[test]
fn parsed_scenes_map_textures_as_the_formulas_say() {
    check_sphere_mapping(Pipeline::Parsed);
    check_triangle_mapping(Pipeline::Parsed);
    check_square_mapping(Pipeline::Parsed);
    check_cylinder_mapping(Pipeline::Parsed);
    check_plane_mapping(Pipeline::Parsed);
    check_uv_checker_on_sphere(Pipeline::Parsed);
    check_uv_checker_on_cylinder(Pipeline::Parsed);
    check_solid_checker_on_boundary_plane(Pipeline::Parsed);
}

fn fraction(value: f64) -> f64 {
    value - value.floor()
}

/// Away from the wrap seam of a wrapped texture coordinate, where bilinear
/// filtering blends the last and first texels.
fn off_seam(value: f64) -> bool {
    (2.0 / 256.0..=1.0 - 2.0 / 256.0).contains(&value)
}

/// The unit sphere's outward normal where `ray` from `eye` first meets it.
fn unit_sphere_normal(eye: DVec3, ray: DVec3) -> Option<DVec3> {
    let b = eye.dot(ray);
    let discriminant = b * b - (eye.length_squared() - 1.0);
    (discriminant > 0.0).then(|| (eye + ray * (-b - discriminant.sqrt())).normalize())
}

fn sphere_uv(normal: DVec3) -> (f64, f64) {
    let u = 0.5 - normal.z.atan2(normal.x) / (2.0 * PI);
    let v = normal.y.clamp(-1.0, 1.0).acos() / PI;
    (u, v)
}

const COORDS: TextureKind = TextureKind::Image {
    image: ImageId(0),
    scale: 10.0,
};

// ---------------------------------------------------------- exact mapping

fn sphere_case() -> Case {
    let eye = DVec3::new(0.3, 0.8, 3.0);
    Case {
        eye,
        direction: (-eye).normalize(),
        texture_line: "TF coords coords.png",
        object_line: "sp 0,0,0 2",
        shape: TestShape::Model(model::Shape::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        }),
        texture: COORDS,
    }
}

fn check_sphere_mapping(pipeline: Pipeline) {
    let case = sphere_case();
    let checked = assert_red_green(&case, pipeline, |ray| {
        let normal = unit_sphere_normal(case.eye, ray)?;
        let (u, v) = sphere_uv(normal);
        (normal.dot(-ray) > 0.2 && off_seam(u)).then(|| coordinate_texel(u, v))
    });
    assert!(checked > 30, "only {checked} pixels on the sphere");
}

#[test]
fn image_on_a_sphere_follows_the_equirectangular_formula() {
    check_sphere_mapping(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_image_on_a_sphere_follows_the_equirectangular_formula() {
    check_sphere_mapping(Pipeline::Rendered);
}

fn check_triangle_mapping(pipeline: Pipeline) {
    let [a, b, c] = [
        DVec3::new(-1.2, -1.0, 0.0),
        DVec3::new(1.3, -0.9, 0.2),
        DVec3::new(0.1, 1.1, -0.3),
    ];
    let case = Case {
        eye: DVec3::new(0.0, 0.0, 3.0),
        direction: DVec3::NEG_Z,
        texture_line: "TF coords coords.png",
        object_line: "tr -1.2,-1,0 1.3,-0.9,0.2 0.1,1.1,-0.3",
        shape: TestShape::Triangle([a, b, c]),
        texture: COORDS,
    };
    let checked = assert_red_green(&case, pipeline, |ray| {
        let normal = (b - a).cross(c - a);
        let point = case.eye + ray * ((a - case.eye).dot(normal) / ray.dot(normal));
        // Barycentric weights of b and c, by signed areas.
        let area_squared = normal.length_squared();
        let weight_b = (point - a).cross(c - a).dot(normal) / area_squared;
        let weight_c = (b - a).cross(point - a).dot(normal) / area_squared;
        let inside = 0.02;
        // Row 0 at v = 1, the third vertex (docs/textures.md, round 3): the
        // image reads upright on this triangle, whose third vertex is on top.
        (weight_b > inside && weight_c > inside && weight_b + weight_c < 1.0 - inside)
            .then(|| coordinate_texel(weight_b, 1.0 - weight_c))
    });
    assert!(checked > 30, "only {checked} pixels on the triangle");
}

fn check_square_mapping(pipeline: Pipeline) {
    // A wall facing the camera (+Z): T = +X, B = +Y, side 2 around (0.2, −0.1, 0).
    let center = DVec3::new(0.2, -0.1, 0.0);
    let case = Case {
        eye: DVec3::new(0.0, 0.0, 3.0),
        direction: DVec3::NEG_Z,
        texture_line: "TF coords coords.png",
        object_line: "sq 0.2,-0.1,0 0,0,1 2",
        shape: TestShape::Model(model::Shape::Square {
            center,
            normal: DVec3::Z,
            side: 2.0,
        }),
        texture: COORDS,
    };
    let checked = assert_red_green(&case, pipeline, |ray| {
        let point = case.eye + ray * (case.eye.z / -ray.z);
        // One copy of the image across the square, row 0 at its top (+B) edge.
        let u = 0.5 + (point.x - center.x) / 2.0;
        let v = 0.5 + (point.y - center.y) / 2.0;
        let inside = 0.02;
        (u > inside && u < 1.0 - inside && v > inside && v < 1.0 - inside).then(|| coordinate_texel(u, 1.0 - v))
    });
    assert!(checked > 30, "only {checked} pixels on the square");
}

#[test]
fn image_on_a_square_covers_it_once_upright() {
    check_square_mapping(Pipeline::SurfaceOnly);
    check_square_mapping(Pipeline::Rendered);
}

#[test]
fn image_on_a_triangle_follows_barycentric_weights() {
    check_triangle_mapping(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_image_on_a_triangle_follows_barycentric_weights() {
    check_triangle_mapping(Pipeline::Rendered);
}

/// The vertical unit cylinder of the cylinder cases (axis +Y, y in [−1, 1]).
fn unit_cylinder() -> model::Shape {
    model::Shape::Cylinder {
        center: DVec3::ZERO,
        axis: DVec3::Y,
        radius: 1.0,
        height: 2.0,
    }
}

/// Where `ray` from `eye` first meets the side of [`unit_cylinder`], and its
/// (u, v) by docs/format.md: u = atan2(−z, x) / 2π in [0, 1) (angle 0 is the
/// tangent of the plane frame of the axis, +X for +Y, a quarter turn its
/// bitangent −Z), v = 0 at the top (the end the axis points to), 1 at the
/// bottom. `None` near the caps and the outline.
fn unit_cylinder_side_uv(eye: DVec3, ray: DVec3) -> Option<(f64, f64)> {
    let a = ray.x * ray.x + ray.z * ray.z;
    let b = eye.x * ray.x + eye.z * ray.z;
    let c = eye.x * eye.x + eye.z * eye.z - 1.0;
    let discriminant = b * b - a * c;
    if discriminant <= 0.0 {
        return None;
    }
    let point = eye + ray * ((-b - discriminant.sqrt()) / a);
    if point.y.abs() > 0.97 || DVec3::new(point.x, 0.0, point.z).dot(-ray) < 0.25 {
        return None; // caps, outline
    }
    Some((fraction((-point.z).atan2(point.x) / (2.0 * PI)), (1.0 - point.y) / 2.0))
}

fn check_cylinder_mapping(pipeline: Pipeline) {
    // Image row 0 at the top of the upright cylinder, as on the sphere.
    let eye = DVec3::new(0.0, 0.4, 4.0);
    let case = Case {
        eye,
        direction: DVec3::new(0.0, -0.1, -1.0).normalize(),
        texture_line: "TF coords coords.png",
        object_line: "cy 0,0,0 0,1,0 2 2",
        shape: TestShape::Model(unit_cylinder()),
        texture: COORDS,
    };
    let checked = assert_red_green(&case, pipeline, |ray| {
        let (u, v) = unit_cylinder_side_uv(eye, ray)?;
        off_seam(u).then(|| coordinate_texel(u, v))
    });
    assert!(checked > 30, "only {checked} pixels on the cylinder side");
}

#[test]
fn image_on_a_cylinder_wraps_once_around_with_v_along_the_axis() {
    check_cylinder_mapping(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_image_on_a_cylinder_wraps_once_around_with_v_along_the_axis() {
    check_cylinder_mapping(Pipeline::Rendered);
}

fn check_plane_mapping(pipeline: Pipeline) {
    // Floor through (0,−1,0) with normal +Y: u along +X, v along −Z (the plane
    // tangent frame); one copy of the image every 4 units, wrapping both ways,
    // rows growing with v, i.e. along −Z (the floor's bitangent).
    let eye = DVec3::new(0.7, 2.0, 3.0);
    let case = Case {
        eye,
        direction: DVec3::new(0.1, -0.8, -1.0).normalize(),
        texture_line: "TF coords coords.png 4",
        object_line: "pl 0,-1,0 0,1,0",
        shape: TestShape::Model(model::Shape::Plane {
            point: DVec3::new(0.0, -1.0, 0.0),
            normal: DVec3::Y,
        }),
        texture: TextureKind::Image {
            image: ImageId(0),
            scale: 4.0,
        },
    };
    let checked = assert_red_green(&case, pipeline, |ray| {
        if ray.y >= -0.05 {
            return None;
        }
        let point = eye + ray * ((-1.0 - eye.y) / ray.y);
        let (x, y) = (fraction(point.x / 4.0), fraction(-point.z / 4.0));
        (off_seam(x) && off_seam(y)).then(|| coordinate_texel(x, y))
    });
    assert!(checked > 100, "only {checked} floor pixels");
}

#[test]
fn image_on_a_plane_tiles_every_scale_units() {
    check_plane_mapping(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_image_on_a_plane_tiles_every_scale_units() {
    check_plane_mapping(Pipeline::Rendered);
}

// --------------------------------------------------------------- checkers

const RED: Rgb = Rgb([255, 0, 0]);
const GREEN: Rgb = Rgb([0, 255, 0]);

fn check_uv_checker_on_sphere(pipeline: Pipeline) {
    let eye = DVec3::new(0.0, 1.2, 3.0);
    let cells = 6.0;
    let case = Case {
        eye,
        direction: (-eye).normalize(),
        texture_line: "TUC cells 255,0,0 0,255,0 6",
        object_line: "sp 0,0,0 2",
        shape: TestShape::Model(model::Shape::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        }),
        texture: TextureKind::UvChecker {
            even: RED,
            odd: GREEN,
            scale: cells,
        },
    };
    let checked = assert_red_green(&case, pipeline, |ray| {
        let normal = unit_sphere_normal(eye, ray)?;
        let (u, v) = sphere_uv(normal);
        if normal.dot(-ray) < 0.15 {
            return None;
        }
        uv_checker_expected(u, v, cells)
    });
    assert!(checked > 30);
}

/// The even/odd color of a `TUC` with `cells` cells at (u, v), or `None`
/// near a cell edge (where filtering and rounding may pick either).
fn uv_checker_expected(u: f64, v: f64, cells: f64) -> Option<(f64, f64)> {
    let near_edge = |value: f64| (fraction(value * cells) - 0.5).abs() > 0.45;
    if near_edge(u) || near_edge(v) {
        return None;
    }
    let odd = ((u * cells).floor() + (v * cells).floor()) as i64 % 2 == 1;
    Some(if odd { (0.0, 255.0) } else { (255.0, 0.0) })
}

fn check_uv_checker_on_cylinder(pipeline: Pipeline) {
    // TUC on a cylinder side is a checker in its (u, v), not the solid one.
    let eye = DVec3::new(0.0, 0.4, 4.0);
    let cells = 4.0;
    let case = Case {
        eye,
        direction: DVec3::new(0.0, -0.1, -1.0).normalize(),
        texture_line: "TUC cells 255,0,0 0,255,0 4",
        object_line: "cy 0,0,0 0,1,0 2 2",
        shape: TestShape::Model(unit_cylinder()),
        texture: TextureKind::UvChecker {
            even: RED,
            odd: GREEN,
            scale: cells,
        },
    };
    let checked = assert_red_green(&case, pipeline, |ray| {
        let (u, v) = unit_cylinder_side_uv(eye, ray)?;
        uv_checker_expected(u, v, cells)
    });
    assert!(checked > 30, "only {checked} pixels on the cylinder side");
}

#[test]
fn uv_checker_on_a_cylinder_follows_its_uv() {
    check_uv_checker_on_cylinder(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_uv_checker_on_a_cylinder_follows_its_uv() {
    check_uv_checker_on_cylinder(Pipeline::Rendered);
}

#[test]
fn uv_checker_on_a_sphere_is_clean() {
    check_uv_checker_on_sphere(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_uv_checker_on_a_sphere_is_clean() {
    check_uv_checker_on_sphere(Pipeline::Rendered);
}

fn check_solid_checker_on_boundary_plane(pipeline: Pipeline) {
    // pl 0,0,0 0,1,0 with cube edge 1: every point is on a boundary in y; the
    // nudge along the normal puts them all in layer y = 0 (normal +Y) or
    // y = −1 (normal −Y, parity flipped), so the cell is ⌊x⌋ + ⌊z⌋ (+1).
    let eye = DVec3::new(0.3, 3.0, 4.0);
    for (object_line, normal, flipped) in [
        ("pl 0,0,0 0,1,0", DVec3::Y, false),
        ("pl 0,0,0 0,-1,0", DVec3::NEG_Y, true),
    ] {
        let case = Case {
            eye,
            direction: DVec3::new(0.0, -0.7, -1.0).normalize(),
            texture_line: "TC cubes 255,0,0 0,255,0 1",
            object_line,
            shape: TestShape::Model(model::Shape::Plane {
                point: DVec3::ZERO,
                normal,
            }),
            texture: TextureKind::Checker {
                even: RED,
                odd: GREEN,
                scale: 1.0,
            },
        };
        let checked = assert_red_green(&case, pipeline, |ray| {
            if ray.y >= -0.05 {
                return None;
            }
            let point = eye + ray * (-eye.y / ray.y);
            let near_edge = |value: f64| (fraction(value) - 0.5).abs() > 0.47;
            if near_edge(point.x) || near_edge(point.z) {
                return None;
            }
            let odd = ((point.x.floor() + point.z.floor()) as i64).rem_euclid(2) == 1;
            Some(if odd != flipped { (0.0, 255.0) } else { (255.0, 0.0) })
        });
        assert!(checked > 100, "only {checked} floor pixels");
    }
}

#[test]
fn solid_checker_on_a_plane_lying_on_cell_boundaries_is_clean() {
    check_solid_checker_on_boundary_plane(Pipeline::SurfaceOnly);
}

#[test]
fn rendered_solid_checker_on_a_plane_lying_on_cell_boundaries_is_clean() {
    check_solid_checker_on_boundary_plane(Pipeline::Rendered);
}

// ------------------------------------------------------------------ bumps

/// The same shapes as resolved model values.
fn model_shapes() -> Vec<TestShape> {
    let d = DVec3::new;
    vec![
        TestShape::Model(model::Shape::Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        }),
        TestShape::Model(model::Shape::Plane {
            point: d(0.0, -1.0, 0.0),
            normal: DVec3::Y,
        }),
        TestShape::Model(model::Shape::Cylinder {
            center: DVec3::ZERO,
            axis: d(0.3, 1.0, 0.0).normalize(),
            radius: 0.8,
            height: 1.8,
        }),
        TestShape::Model(model::Shape::Cone {
            apex: d(0.0, 1.0, 0.0),
            axis: d(0.0, -1.0, 0.2).normalize(),
            radius: 1.0,
            height: 2.0,
        }),
        TestShape::Triangle([d(-1.5, -1.0, 0.0), d(1.5, -1.0, 0.3), d(0.0, 1.3, -0.2)]),
        TestShape::Model(model::Shape::Square {
            center: DVec3::ZERO,
            normal: d(0.2, 0.3, 1.0).normalize(),
            side: 2.0,
        }),
    ]
}

/// A shape as these tests write it: a model shape, or a triangle (which the
/// model keeps as a mesh of one, like a `tr` line).
#[derive(Debug, Clone, Copy)]
enum TestShape {
    Model(model::Shape),
    Triangle([DVec3; 3]),
}

impl TestShape {
    /// The render shape, as the prepare stage makes it.
    fn prepared(self) -> minirt::geometry::Shape {
        let scene = SceneBuilder::new().shape(self, Rgb::WHITE).build();
        minirt::render::prepared::shape_of(&scene.objects[0].shape, &scene.meshes)
    }
}

/// Adding a [`TestShape`] to a scene.
trait AddShape {
    fn shape(self, shape: TestShape, color: Rgb) -> Self;
}

impl AddShape for SceneBuilder {
    fn shape(self, shape: TestShape, color: Rgb) -> Self {
        match shape {
            TestShape::Model(shape) => self.object(shape, color),
            TestShape::Triangle(vertices) => self.triangle(vertices, color),
        }
    }
}

/// For every pixel of a 48×36 view that hits `shape`: the normal facing the
/// viewer and the bumped one.
fn bumped_normals(shape: &TestShape, bump_image: Image) -> Vec<(Vec3, Vec3)> {
    let scene = hand_scene(COORDS)
        .image(bump_image)
        .bump("bump", ImageId(1), 3.0)
        .build();
    let texturing = Texturing::new(&scene);
    let shape = shape.prepared();
    let eye = DVec3::new(0.5, 1.5, 4.0);
    let direction = DVec3::new(-0.1, -0.35, -1.0).normalize();
    let mut normals = Vec::new();
    for y in 0..36 {
        for x in 0..48 {
            let ray = Ray {
                origin: eye.as_vec3(),
                direction: camera_ray(direction, 60.0, 48, 36, x, y).as_vec3(),
            };
            let Some((t, part, extra)) = shape.intersect(&ray, 0.0, f32::INFINITY) else {
                continue;
            };
            let hit = Hit {
                t,
                shape: 0,
                primitive: 0,
                part,
                extra,
            };
            let surface = shape.surface(&ray, &hit);
            let facing = if surface.normal.dot(ray.direction) > 0.0 {
                -surface.normal
            } else {
                surface.normal
            };
            normals.push((facing, texturing.bump(BumpId(0), &surface, facing)));
        }
    }
    normals
}

fn gray_image(width: u32, height: u32, level: impl Fn(u32, u32) -> f32) -> Image {
    let mut texels = Vec::new();
    for y in 0..height {
        for x in 0..width {
            texels.push([level(x, y); 3]);
        }
    }
    Image {
        source: "gray".into(),
        width,
        height,
        texels,
    }
}

#[test]
fn a_flat_bump_image_leaves_every_shape_normal_exactly() {
    for shape in model_shapes() {
        let normals = bumped_normals(&shape, gray_image(16, 16, |_, _| 0.55));
        assert!(normals.len() > 50, "{shape:?} is hardly visible");
        for (facing, bumped) in normals {
            assert_eq!(facing, bumped, "{shape:?}");
        }
    }
}

/// 64×64 of fixed pseudo-random gray levels.
fn noise_image() -> Image {
    let mut state: u32 = 0x9e37_79b9;
    let mut levels = Vec::new();
    for _ in 0..64 * 64 {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        levels.push((state >> 24) as f32 / 255.0);
    }
    gray_image(64, 64, |x, y| levels[(y * 64 + x) as usize])
}

#[test]
fn a_noisy_bump_image_tilts_every_shape_normal_and_keeps_it_unit() {
    for shape in model_shapes() {
        let normals = bumped_normals(&shape, noise_image());
        let tilted = normals
            .iter()
            .filter(|(facing, bumped)| facing.dot(*bumped) < 0.9999)
            .count();
        assert!(
            tilted * 2 > normals.len(),
            "{shape:?}: only {tilted} of {} normals tilted",
            normals.len()
        );
        for (facing, bumped) in normals {
            assert!((bumped.length() - 1.0).abs() < 1e-5, "{shape:?}: {bumped} not unit");
            assert!(
                facing.dot(bumped) > 0.0,
                "{shape:?}: {bumped} turned away from {facing}"
            );
        }
    }
}

/// `shape` lit by one light, rendered at 48×36, with the bump image or none.
fn render_lit(shape: &TestShape, bump_image: Option<Image>) -> Film {
    let scene = hand_scene(COORDS)
        .camera(DVec3::new(0.5, 1.5, 4.0), DVec3::new(-0.1, -0.35, -1.0), 60.0)
        .resolution(48, 36)
        .ambient(0.1, Rgb::WHITE)
        .light(DVec3::new(3.0, 4.0, 5.0), 0.9, Rgb::WHITE);
    let scene = match bump_image {
        Some(image) => scene
            .image(image)
            .bump("bump", ImageId(1), 3.0)
            .shape(*shape, Rgb([200, 180, 160]))
            .with_bump(BumpId(0)),
        None => scene.shape(*shape, Rgb([200, 180, 160])),
    };
    render_scene(&scene.build())
}

#[test]
fn rendered_flat_bump_map_changes_nothing_on_any_shape() {
    for shape in model_shapes() {
        let plain = render_lit(&shape, None);
        let bumped = render_lit(&shape, Some(gray_image(16, 16, |_, _| 0.55)));
        let lit = plain.pixels.iter().filter(|p| p.max_element() > 0.2).count();
        assert!(lit > 50, "{shape:?}: only {lit} lit pixels");
        assert!(
            plain.pixels == bumped.pixels,
            "{shape:?}: a flat bump image changed the picture"
        );
    }
}

#[test]
fn rendered_noisy_bump_map_changes_the_shading_of_every_shape() {
    for shape in model_shapes() {
        let plain = render_lit(&shape, None);
        let bumped = render_lit(&shape, Some(noise_image()));
        let changed = plain
            .pixels
            .iter()
            .zip(&bumped.pixels)
            .filter(|(a, b)| (**a - **b).abs().max_element() > 2.0 / 255.0)
            .count();
        assert!(
            changed > 20,
            "{shape:?}: a noisy bump image changed only {changed} pixels"
        );
    }
}

// ----------------------------------------------------------------- errors

fn error_kinds(text: &str) -> Vec<DiagnosticKind> {
    match load(text) {
        Ok(_) => panic!("scene should not load:\n{text}"),
        Err(error) => error.errors().map(|d| d.kind).collect(),
    }
}

const MINIMAL: &str = "C 0,0,3 0,0,-1 60\nA 1 255,255,255\nM flat 255,255,255 0\n";

#[test]
fn a_missing_image_is_an_asset_error_on_its_line() {
    let text = format!("{MINIMAL}TF lost nowhere.png\nsp 0,0,0 2 255,255,255 flat lost\n");
    let error = load(&text).expect_err("missing image must fail");
    let asset = error
        .errors()
        .find(|d| d.kind == DiagnosticKind::Asset)
        .expect("an Asset error");
    assert_eq!(asset.span.map(|s| s.line), Some(4), "{error}");
}

#[test]
fn an_undecodable_image_is_an_asset_error() {
    let text = format!("{MINIMAL}B broken garbage.png\nsp 0,0,0 2 255,255,255 flat broken\n");
    assert!(error_kinds(&text).contains(&DiagnosticKind::Asset));
}

#[test]
fn a_texture_in_the_material_slot_is_an_error_saying_what_it_is() {
    let text = format!("{MINIMAL}TC cubes 255,0,0 0,0,255 1\nsp 0,0,0 2 255,255,255 cubes\n");
    let error = load(&text).expect_err("texture in material slot must fail");
    let wrong = error
        .errors()
        .find(|d| d.kind == DiagnosticKind::WrongNameKind)
        .expect("a WrongNameKind error");
    assert!(wrong.message.contains("texture"), "message: {}", wrong.message);
}

#[test]
fn two_color_textures_on_one_object_are_an_error() {
    let text = format!(
        "{MINIMAL}TC cubes 255,0,0 0,0,255 1\nTUC cells 0,0,0 255,255,255 4\n\
         sp 0,0,0 2 255,255,255 flat cubes cells\n"
    );
    assert!(error_kinds(&text).contains(&DiagnosticKind::DuplicateTexture));
}

#[test]
fn a_color_texture_and_a_bump_map_in_either_order_are_fine() {
    for order in ["cubes bump", "bump cubes"] {
        let text =
            format!("{MINIMAL}TC cubes 255,0,0 0,0,255 1\nB bump noise.png\nsp 0,0,0 2 255,255,255 flat {order}\n");
        let scene = load(&text).unwrap_or_else(|e| panic!("`{order}` should load: {e}"));
        assert!(scene.objects[0].texture.is_some() && scene.objects[0].bump.is_some());
    }
}
