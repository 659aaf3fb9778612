//! `minirt check`: validate a scene and end with a one-line summary: what it
//! holds (`FILE: ok: 1 camera, …`, or `FILE: ok, 2 warnings: 1 camera, …`
//! after its warnings) or, after its diagnostics, how many problems it has
//! (`FILE: 2 errors, 1 warning`).

use crate::args::CheckArgs;
use crate::exit::{Failure, SCENE_ERRORS};
use crate::load::read_scene;
use minirt::scene::{MeshKind, Scene, Shape, SizeOverride};

/// Runs `minirt check`.
pub fn run(args: &CheckArgs) -> Result<(), Failure> {
    let file = args.scene.scene.display();
    let (scene, warnings) = read_scene(&args.scene, SizeOverride::default()).map_err(|problems| {
        let counts = problem_counts(problems.errors, problems.warnings);
        Failure::new(SCENE_ERRORS, format!("{}{file}: {counts}", problems.report))
    })?;
    println!("{file}: {}: {}", verdict(warnings), summary(&scene));
    Ok(())
}

/// "ok" for a scene without warnings, "ok, 2 warnings" for one with.
fn verdict(warnings: usize) -> String {
    match warnings {
        0 => "ok".to_string(),
        n => format!("ok, {}", count(n, "warning", "warnings")),
    }
}

/// "1 error, 0 warnings", "3 errors, 1 warning".
fn problem_counts(errors: usize, warnings: usize) -> String {
    format!(
        "{}, {}",
        count(errors, "error", "errors"),
        count(warnings, "warning", "warnings")
    )
}

/// "1 camera, 2 lights, 5 objects (3 spheres, 1 plane, 1 cylinder), 2 materials, 1 texture, 0 bump maps,
/// classic mode"; a `mesh` line is one object, "1 mesh of 69,451 triangles"; the mode is the
/// scene's own (`path mode` with a `PT` line).
pub fn summary(scene: &Scene) -> String {
    let mut kinds: Vec<(&str, &str, usize)> = vec![
        ("sphere", "spheres", 0),
        ("plane", "planes", 0),
        ("cylinder", "cylinders", 0),
        ("cone", "cones", 0),
        ("triangle", "triangles", 0),
        ("square", "squares", 0),
        ("mesh", "meshes", 0),
    ];
    let mut mesh_triangles = 0;
    for object in &scene.objects {
        let (index, lines) = match object.shape {
            Shape::Sphere { .. } => (0, 1),
            Shape::Plane { .. } => (1, 1),
            Shape::Cylinder { .. } => (2, 1),
            Shape::Cone { .. } => (3, 1),
            Shape::Square { .. } => (5, 1),
            Shape::Mesh { mesh, kind } => {
                let triangles = scene.meshes.get(mesh.0 as usize).map_or(0, |m| m.triangle_count());
                match kind {
                    MeshKind::Triangles => (4, triangles),
                    MeshKind::Model => {
                        mesh_triangles += triangles;
                        (6, 1)
                    }
                }
            }
        };
        kinds[index].2 += lines;
    }
    let by_kind: Vec<String> = kinds
        .iter()
        .filter(|k| k.2 > 0)
        .map(|&(one, many, n)| match one {
            "mesh" => format!(
                "{} of {}",
                count(n, one, many),
                count(mesh_triangles, "triangle", "triangles")
            ),
            _ => count(n, one, many),
        })
        .collect();
    let objects = count(kinds.iter().map(|k| k.2).sum(), "object", "objects");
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
        format!("{} mode", scene.mode.name()),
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
    fn the_verdict_counts_warnings() {
        assert_eq!(verdict(0), "ok");
        assert_eq!(verdict(1), "ok, 1 warning");
        assert_eq!(verdict(3), "ok, 3 warnings");
    }

    #[test]
    fn problem_counts_are_singular_or_plural() {
        assert_eq!(problem_counts(1, 0), "1 error, 0 warnings");
        assert_eq!(problem_counts(2, 1), "2 errors, 1 warning");
    }
}
