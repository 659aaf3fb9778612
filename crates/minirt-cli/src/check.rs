//! `minirt check`: validate a scene and print a one-line summary of what it holds.

use crate::args::CheckArgs;
use crate::exit::Failure;
use crate::load::load_scene;
use minirt::scene::{Scene, Shape};

/// Runs `minirt check`.
pub fn run(args: &CheckArgs) -> Result<(), Failure> {
    let scene = load_scene(&args.scene)?;
    println!("{}: ok: {}", args.scene.scene.display(), summary(&scene));
    Ok(())
}

/// "1 camera, 2 lights, 5 objects (3 spheres, 1 plane, 1 cylinder), 2 materials, 1 texture, 0 bump maps".
pub fn summary(scene: &Scene) -> String {
    let mut kinds: Vec<(&str, &str, usize)> = vec![
        ("sphere", "spheres", 0),
        ("plane", "planes", 0),
        ("cylinder", "cylinders", 0),
        ("cone", "cones", 0),
        ("triangle", "triangles", 0),
        ("square", "squares", 0),
    ];
    for object in &scene.objects {
        let index = match object.shape {
            Shape::Sphere { .. } => 0,
            Shape::Plane { .. } => 1,
            Shape::Cylinder { .. } => 2,
            Shape::Cone { .. } => 3,
            Shape::Triangle { .. } => 4,
            Shape::Square { .. } => 5,
        };
        kinds[index].2 += 1;
    }
    let by_kind: Vec<String> = kinds
        .iter()
        .filter(|k| k.2 > 0)
        .map(|&(one, many, n)| count(n, one, many))
        .collect();
    let objects = count(scene.objects.len(), "object", "objects");
    let objects = if by_kind.is_empty() {
        objects
    } else {
        format!("{objects} ({})", by_kind.join(", "))
    };
    [
        count(scene.cameras.len(), "camera", "cameras"),
        count(scene.lights.len(), "light", "lights"),
        objects,
        count(scene.materials.len(), "material", "materials"),
        count(scene.textures.len(), "texture", "textures"),
        count(scene.bumps.len(), "bump map", "bump maps"),
    ]
    .join(", ")
}

fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}
