//! `minirt check`: validate a scene and end with a one-line summary: what it
//! holds (`FILE: ok: 1 camera, …`) or, after its diagnostics, how many
//! problems it has (`FILE: 2 errors, 1 warning`).

use crate::args::CheckArgs;
use crate::exit::{Failure, SCENE_ERRORS};
use crate::load::read_scene;
use minirt::scene::{Scene, Shape, SizeOverride};

/// Runs `minirt check`.
pub fn run(args: &CheckArgs) -> Result<(), Failure> {
    let file = args.scene.scene.display();
    let scene = read_scene(&args.scene, SizeOverride::default()).map_err(|problems| {
        let counts = problem_counts(problems.errors, problems.warnings);
        Failure::new(SCENE_ERRORS, format!("{}{file}: {counts}", problems.report))
    })?;
    println!("{file}: ok: {}", summary(&scene));
    Ok(())
}

/// "1 error, 0 warnings", "3 errors, 1 warning".
fn problem_counts(errors: usize, warnings: usize) -> String {
    format!(
        "{}, {}",
        count(errors, "error", "errors"),
        count(warnings, "warning", "warnings")
    )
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn problem_counts_are_singular_or_plural() {
        assert_eq!(problem_counts(1, 0), "1 error, 0 warnings");
        assert_eq!(problem_counts(2, 1), "2 errors, 1 warning");
    }
}
