//! Does the camera see anything? Two warnings for scenes that would render
//! an empty picture without a word: the camera lies in a plane (which it
//! then sees edge-on, as nothing), and nothing is in view (no bounded
//! object's box meets the view frustum and no plane lies in front of the
//! camera). The 42 subject's own example scene has both: its camera sits
//! in its plane, and its sphere and cylinder are outside the field of view.
//!
//! The test is conservative: a box counts as seen unless it lies wholly
//! outside one of the frustum's four side planes, so the warning is given
//! only when nothing can be seen.

use super::bounds::{shape_bounds, Bounds};
use super::model::{right_and_up, Camera, Resolution, Scene, Shape};
use crate::diagnostic::{Diagnostic, DiagnosticKind, Span};
use crate::maths;
use glam::DVec3;

/// How close to a plane (in scene units, per unit of the coordinates'
/// magnitude) the camera must be to count as lying in it.
const IN_PLANE: f64 = 1e-9;

/// The warnings for `scene` seen through its active camera in a picture of
/// `size` (for the frustum's aspect ratio).
pub fn warnings(scene: &Scene, size: Resolution) -> Vec<Diagnostic> {
    let camera = scene.camera();
    let frustum = Frustum::of(camera, size);
    let mut found = Vec::new();
    let mut seen = false;
    for object in &scene.objects {
        match object.shape {
            Shape::Plane { point, normal } => {
                let offset = (point - camera.position).dot(normal);
                if offset.abs() <= IN_PLANE * camera.position.abs().max(point.abs()).max_element().max(1.0) {
                    found.push(camera_in_plane(camera, object.span));
                } else {
                    seen |= frustum.corners.iter().any(|corner| corner.dot(normal) * offset > 0.0);
                }
            }
            _ => {
                seen |= shape_bounds(&object.shape, &scene.meshes).is_some_and(|bounds| frustum.meets(&bounds));
            }
        }
    }
    if !seen && !scene.objects.is_empty() {
        found.push(nothing_in_view(scene, camera));
    }
    found
}

/// The view frustum of a camera: its apex and the four inward normals of
/// its side planes, and the directions of its four corner rays.
struct Frustum {
    apex: DVec3,
    inward: [DVec3; 4],
    corners: [DVec3; 4],
}

impl Frustum {
    fn of(camera: &Camera, size: Resolution) -> Frustum {
        let forward = camera.direction.normalize();
        let (right, up) = right_and_up(forward);
        let half_width = maths::tan(camera.fov_degrees.to_radians() * 0.5);
        let half_height = half_width * f64::from(size.height.max(1)) / f64::from(size.width.max(1));
        let sideways = right * half_width;
        let upwards = up * half_height;
        Frustum {
            apex: camera.position,
            inward: [
                forward * half_width - right,
                forward * half_width + right,
                forward * half_height - up,
                forward * half_height + up,
            ],
            corners: [
                forward + sideways + upwards,
                forward + sideways - upwards,
                forward - sideways + upwards,
                forward - sideways - upwards,
            ],
        }
    }

    /// False when `bounds` lies wholly outside one of the side planes.
    fn meets(&self, bounds: &Bounds) -> bool {
        self.inward.iter().all(|normal| {
            // The corner of the box furthest along the normal.
            let far = DVec3::select(normal.cmpge(DVec3::ZERO), bounds.max, bounds.min);
            (far - self.apex).dot(*normal) >= 0.0
        })
    }
}

fn camera_in_plane(camera: &Camera, plane: Span) -> Diagnostic {
    Diagnostic::warning(
        DiagnosticKind::CameraInPlane,
        Some(plane),
        "the camera lies in this plane, so it sees the plane edge-on: the plane will not show",
    )
    .with_help("move the camera off the plane, e.g. a little along the plane's normal")
    .with_note(Some(camera.span), "the camera is here")
}

fn nothing_in_view(scene: &Scene, camera: &Camera) -> Diagnostic {
    let diagnostic = Diagnostic::warning(
        DiagnosticKind::NothingInView,
        Some(camera.span),
        "the camera sees no object: every object is outside its field of view, so the picture will be empty",
    );
    let bounded = scene
        .objects
        .iter()
        .filter_map(|object| shape_bounds(&object.shape, &scene.meshes))
        .reduce(Bounds::union);
    match bounded.and_then(|bounds| towards(camera.position, bounds.center())) {
        Some((direction, center)) => diagnostic.with_help(format!(
            "the objects lie around {center}; to look at them, give the camera the orientation {direction}"
        )),
        None => diagnostic.with_help("turn the camera towards the objects, or widen its field of view"),
    }
}

/// The unit direction from `from` to `to` and `to`, written as `.rt` vectors
/// (`None` when the two points coincide).
fn towards(from: DVec3, to: DVec3) -> Option<(String, String)> {
    let direction = (to - from).try_normalize()?;
    let written = |v: DVec3, digits: usize| {
        [v.x, v.y, v.z]
            .map(|c| {
                let text = format!("{c:.digits$}");
                let text = text.trim_end_matches('0').trim_end_matches('.');
                if text == "-0" || text.is_empty() {
                    "0".to_string()
                } else {
                    text.to_string()
                }
            })
            .join(",")
    };
    Some((written(direction, 3), written(to, 2)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Rgb, SceneBuilder, DEFAULT_RESOLUTION};

    fn kinds(scene: &Scene) -> Vec<DiagnosticKind> {
        warnings(scene, DEFAULT_RESOLUTION).iter().map(|d| d.kind).collect()
    }

    #[test]
    fn an_object_in_front_is_seen_and_one_behind_or_aside_is_not() {
        let seen_from = |direction: DVec3| {
            SceneBuilder::new()
                .camera(DVec3::ZERO, direction, 60.0)
                .sphere(DVec3::new(0.0, 0.0, 10.0), 1.0, Rgb::WHITE)
                .build()
        };
        assert!(kinds(&seen_from(DVec3::Z)).is_empty());
        assert_eq!(kinds(&seen_from(DVec3::NEG_Z)), [DiagnosticKind::NothingInView]);
        assert_eq!(kinds(&seen_from(DVec3::X)), [DiagnosticKind::NothingInView]);
        // Just outside the 60° field of view: its box starts at x = 6.5, beyond 11·tan(30°) = 6.35.
        let aside = SceneBuilder::new()
            .camera(DVec3::ZERO, DVec3::Z, 60.0)
            .sphere(DVec3::new(7.5, 0.0, 10.0), 1.0, Rgb::WHITE)
            .build();
        assert_eq!(kinds(&aside), [DiagnosticKind::NothingInView]);
        let grazing = SceneBuilder::new()
            .camera(DVec3::ZERO, DVec3::Z, 60.0)
            .sphere(DVec3::new(6.6, 0.0, 10.0), 1.0, Rgb::WHITE)
            .build();
        assert!(kinds(&grazing).is_empty());
    }

    #[test]
    fn a_plane_is_seen_when_it_lies_ahead_and_not_when_behind() {
        let floor = |direction: DVec3| {
            SceneBuilder::new()
                .camera(DVec3::new(0.0, 1.0, 0.0), direction, 60.0)
                .plane(DVec3::ZERO, DVec3::Y, Rgb::WHITE)
                .build()
        };
        assert!(kinds(&floor(DVec3::Z)).is_empty(), "the horizon is in view");
        assert_eq!(kinds(&floor(DVec3::Y)), [DiagnosticKind::NothingInView]);
        assert!(kinds(&floor(DVec3::NEG_Y)).is_empty());
    }

    #[test]
    fn the_subject_s_example_scene_gets_both_warnings() {
        // From the 42 subject: the camera at y = 0 in the plane y = 0, the
        // sphere and the cylinder outside its 70° field of view.
        let scene = SceneBuilder::new()
            .camera(DVec3::new(-50.0, 0.0, 20.0), DVec3::Z, 70.0)
            .plane(DVec3::new(0.0, 0.0, -10.0), DVec3::Y, Rgb([0, 0, 225]))
            .sphere(DVec3::new(0.0, 0.0, 20.6), 6.3, Rgb([10, 0, 255]))
            .object(
                Shape::Cylinder {
                    center: DVec3::new(50.0, 0.0, 20.6),
                    axis: DVec3::Z,
                    radius: 7.1,
                    height: 21.42,
                },
                Rgb([10, 0, 255]),
            )
            .build();
        let found = warnings(&scene, DEFAULT_RESOLUTION);
        let kinds: Vec<DiagnosticKind> = found.iter().map(|d| d.kind).collect();
        assert_eq!(kinds, [DiagnosticKind::CameraInPlane, DiagnosticKind::NothingInView]);
        let help = found[1].help.as_deref().unwrap_or("");
        assert!(help.contains("orientation"), "{help}");
    }
}
