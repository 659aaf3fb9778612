//! The resolve stage: [`SceneDesc`] → [`Scene`]. Checks what syntax cannot:
//! ranges, counts of scene-wide elements, directions, names (forward
//! references allowed) and images; fills defaults. Reports every problem.

use super::images::ImageCache;
use super::model::{Material, MeshId, MeshKind, Object, Resolution, Scene, Shape, DEFAULT_RESOLUTION};
use super::models::ModelCache;
use super::names::Names;
use super::shapes::Geometry;
use super::{scene_wide, shapes, view, LoadOptions};
use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics};
use crate::format::desc::SceneDesc;
use crate::mesh::TriangleMesh;
use glam::Vec3;
use std::sync::Arc;

/// Resolves `desc` (the scene called `name`). Returns the scene when no
/// error was found; every error and warning is appended to `diagnostics`.
pub fn resolve(
    desc: &SceneDesc<'_>,
    name: &str,
    options: LoadOptions<'_>,
    diagnostics: &mut Diagnostics,
) -> Option<Scene> {
    let errors_before = diagnostics.error_count();
    let ambient = scene_wide::ambient(desc, diagnostics);
    let cameras = scene_wide::cameras(desc, options.camera, diagnostics);
    let lights = scene_wide::lights(desc, diagnostics);
    let mode = scene_wide::mode(desc, diagnostics);
    let depth_of_field = scene_wide::depth_of_field(desc, diagnostics);
    let resolution = scene_wide::resolution(desc, options.size_override, diagnostics);
    let mut images = ImageCache::new(options.loader);
    let names = Names::resolve(desc, &mut images, diagnostics);
    let mut models = ModelCache::new(options.loader, desc.mesh_paths.iter().map(|path| path.value));
    let (objects, meshes) = objects(desc, &names, &mut models, diagnostics);
    if desc.objects.is_empty() && desc.partial_shapes.is_empty() && diagnostics.error_count() == 0 {
        diagnostics.push(
            Diagnostic::warning(
                DiagnosticKind::NothingToRender,
                None,
                "the scene has no objects: nothing to render; the picture will be black",
            )
            .with_help("add an object line such as `sp 0,0,0 2 255,0,0`"),
        );
    }
    for shape in &desc.partial_shapes {
        let _ = shapes::geometry(shape, diagnostics);
    }
    let errors_after = diagnostics.error_count();
    let (Some(ambient), Some((cameras, active_camera)), true) = (ambient, cameras, errors_after == errors_before)
    else {
        return None;
    };
    let scene = Scene {
        name: name.to_string(),
        cameras,
        active_camera,
        ambient,
        lights,
        mode,
        depth_of_field,
        resolution,
        objects,
        materials: names.resolved_materials,
        textures: names.resolved_textures,
        bumps: names.resolved_bumps,
        images: images.images,
        meshes,
    };
    let size = match (options.size_override.width, options.size_override.height) {
        (Some(width), Some(height)) => Resolution { width, height },
        _ => scene.resolution.unwrap_or(DEFAULT_RESOLUTION),
    };
    for warning in view::warnings(&scene, size) {
        diagnostics.push(warning);
    }
    Some(scene)
}

/// Every object line: its shape and its name slots; and the meshes of the
/// runs of `tr` lines and of the `mesh` lines.
fn objects(
    desc: &SceneDesc<'_>,
    names: &Names<'_>,
    models: &mut ModelCache<'_>,
    diagnostics: &mut Diagnostics,
) -> (Vec<Object>, Vec<Arc<TriangleMesh>>) {
    let mut objects = Vec::with_capacity(desc.objects.len());
    let mut meshes = Vec::new();
    for object in &desc.objects {
        let geometry = shapes::geometry(&object.shape, diagnostics);
        let slots = names.slots(object.shape.element(), object.names.of(desc), diagnostics);
        let (Some(geometry), Ok(slots)) = (geometry, slots) else {
            continue;
        };
        let Some(shape) = shape_of(geometry, desc, object.span, models, &mut meshes, diagnostics) else {
            continue;
        };
        if let (Some((_, texture_span)), Some(material)) = (slots.texture, slots.material) {
            if names.reflection(material) >= 1.0 {
                diagnostics.push(ineffective_on_mirror(
                    object.shape.element(),
                    texture_span,
                    names.material_name(material),
                ));
            }
        }
        objects.push(Object {
            shape,
            color: object.color.value,
            material: slots.material,
            texture: slots.texture.map(|(id, _)| id),
            bump: slots.bump,
            span: object.span,
        });
    }
    (objects, meshes)
}

/// The scene shape of checked `geometry`: an analytic shape as it is, a run
/// of `tr` lines or a `mesh` line's placed model as a new entry of `meshes`;
/// `None` when the model could not be had (reported).
fn shape_of(
    geometry: Geometry,
    desc: &SceneDesc<'_>,
    line: crate::diagnostic::Span,
    models: &mut ModelCache<'_>,
    meshes: &mut Vec<Arc<TriangleMesh>>,
    diagnostics: &mut Diagnostics,
) -> Option<Shape> {
    let (mesh, kind) = match geometry {
        Geometry::Shape(shape) => return Some(shape),
        Geometry::Triangles { first, count } => {
            let run = desc.triangles.get(first as usize..(first + count) as usize)?;
            let corners = run.iter().map(|corners| corners.map(Vec3::from_array));
            (TriangleMesh::from_triangles(corners), MeshKind::Triangles)
        }
        Geometry::Model { path, placement } => {
            let path = *desc.mesh_paths.get(path as usize)?;
            let model = models.get(path, line, diagnostics)?;
            (placement.place(model), MeshKind::Model)
        }
    };
    let id = MeshId(u32::try_from(meshes.len()).ok()?);
    meshes.push(Arc::new(mesh));
    Some(Shape::Mesh { mesh: id, kind })
}

/// The warning for a color texture on a perfect mirror (reflection 1), whose
/// local color is weighted by 1 − reflection = 0 and so never seen.
fn ineffective_on_mirror(element: &str, span: crate::diagnostic::Span, material: &str) -> Diagnostic {
    Diagnostic::warning(
        DiagnosticKind::IneffectiveTexture,
        Some(span),
        format!("this texture has no effect on the {element}: its material `{material}` is a perfect mirror (reflection 1)"),
    )
    .with_help(format!(
        "a mirror shows only what it reflects; lower the reflection of `{material}` below 1 to see the texture (default {})",
        Material::DEFAULT_REFLECTION
    ))
}
