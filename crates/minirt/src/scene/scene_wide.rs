//! Resolving the scene-wide elements: exactly one `A`; one `C` or any number
//! of `c` (not both); at most one `R`, `PT` and `DOF`; lights. Ranges,
//! defaults, clamping warnings (FOV 180, threads above 32) and the
//! caller's camera choice.

use super::checks::{self, Rule};
use super::model::{Ambient, Camera, DepthOfField, Light, RenderMode, Resolution};
use super::SizeOverride;
use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics, Span};
use crate::format::desc::{AmbientDesc, CameraDesc, LightDesc, ResolutionDesc, SceneDesc};
use crate::format::identifiers::Element;
use crate::format::Rgb;

/// The widest field of view rendered; 180 is clamped to it.
pub const MAX_RENDERED_FOV: f64 = 179.9;
/// The most threads a camera line may ask for; more is read as this, with a warning.
pub const MAX_THREADS: u32 = 32;
/// The largest width or height `R` accepts.
pub const MAX_RESOLUTION: i64 = 16384;

/// True when `desc` holds a line introducing one of `elements` that could not be read.
fn unreadable(desc: &SceneDesc<'_>, elements: &[Element]) -> bool {
    desc.unreadable.iter().any(|u| elements.contains(&u.element))
}

/// A `DuplicateElement` error at `span` pointing back at the first definition.
fn duplicate(span: Span, what: &str, first: Span, rule: &str) -> Diagnostic {
    Diagnostic::error(
        DiagnosticKind::DuplicateElement,
        Some(span),
        format!("{what} is defined more than once"),
    )
    .with_help(format!("the first is on line {}; {rule}", first.line))
}

/// The ambient light: exactly one `A`.
pub fn ambient(desc: &SceneDesc<'_>, diagnostics: &mut Diagnostics) -> Option<Ambient> {
    let Some(first) = desc.ambients.first() else {
        if !unreadable(desc, &[Element::Ambient]) {
            diagnostics.push(
                Diagnostic::error(DiagnosticKind::MissingElement, None, "the scene has no ambient light")
                    .with_help("add a line such as `A 0.2 255,255,255`"),
            );
        }
        return None;
    };
    for extra in &desc.ambients[1..] {
        diagnostics.push(duplicate(
            extra.span,
            "the ambient light `A`",
            first.span,
            "a scene has exactly one",
        ));
    }
    let AmbientDesc { ratio, color, .. } = *first;
    let ratio = checks::number(diagnostics, "ambient light", "ratio", ratio, Rule::Unit)?;
    Some(Ambient {
        ratio,
        color: color.value,
    })
}

/// The cameras to keep (one `C`, or every `c`) and the index of the active one.
pub fn cameras(
    desc: &SceneDesc<'_>,
    chosen: Option<usize>,
    diagnostics: &mut Diagnostics,
) -> Option<(Vec<Camera>, usize)> {
    let upper: Vec<&CameraDesc> = desc.cameras.iter().filter(|c| !c.lowercase).collect();
    let lower: Vec<&CameraDesc> = desc.cameras.iter().filter(|c| c.lowercase).collect();
    if desc.cameras.is_empty() {
        if !unreadable(desc, &[Element::Camera, Element::OldCamera]) {
            diagnostics.push(
                Diagnostic::error(DiagnosticKind::MissingElement, None, "the scene has no camera")
                    .with_help("add a line such as `C 0,0,-10 0,0,1 70`"),
            );
        }
        return None;
    }
    let mut valid = true;
    if let (Some(first_upper), Some(first_lower)) = (upper.first(), lower.first()) {
        let (later, earlier, later_id, earlier_id) = if first_upper.span.line > first_lower.span.line {
            (first_upper, first_lower, "C", "c")
        } else {
            (first_lower, first_upper, "c", "C")
        };
        diagnostics.push(
            Diagnostic::error(
                DiagnosticKind::DuplicateElement,
                Some(later.span),
                format!("camera `{later_id}` cannot be used together with `{earlier_id}`"),
            )
            .with_help(format!(
                "line {} already has a camera; use either one `C` or any number of `c`",
                earlier.span.line
            )),
        );
        valid = false;
    }
    if let Some((first, extras)) = upper.split_first() {
        for extra in extras {
            diagnostics.push(duplicate(
                extra.span,
                "the camera `C`",
                first.span,
                "use `c` lines for several cameras",
            ));
            valid = false;
        }
    }
    let kept = if upper.is_empty() { &lower } else { &upper[..1] };
    let mut cameras = Vec::with_capacity(kept.len());
    for camera in &desc.cameras {
        // Every camera line is checked, so a refused second `C` (or a `c`
        // beside a `C`) still gets its own field errors reported.
        let resolved = resolve_camera(camera, diagnostics);
        if !kept.iter().any(|k| std::ptr::eq(*k, camera)) {
            continue;
        }
        match resolved {
            Some(camera) => cameras.push(camera),
            None => valid = false,
        }
    }
    let active = chosen.unwrap_or(0);
    if active >= kept.len() {
        diagnostics.push(
            Diagnostic::error(
                DiagnosticKind::NoSuchCamera,
                None,
                format!(
                    "camera {} was asked for, but the scene has {} camera{}",
                    active + 1,
                    kept.len(),
                    if kept.len() == 1 { "" } else { "s" }
                ),
            )
            .with_help(format!("cameras are numbered from 1 to {}, in file order", kept.len())),
        );
        return None;
    }
    valid.then_some((cameras, active))
}

/// One camera line: direction, FOV, samples, bounces, threads.
fn resolve_camera(camera: &CameraDesc, diagnostics: &mut Diagnostics) -> Option<Camera> {
    let direction = checks::direction(diagnostics, "camera", "orientation", camera.orientation);
    let mut fov = checks::number(diagnostics, "camera", "field of view", camera.fov, Rule::UpTo(180.0));
    if fov == Some(180.0) {
        diagnostics.push(
            Diagnostic::warning(
                DiagnosticKind::FovClamped,
                Some(camera.fov.span),
                "camera field of view 180 would make the image plane infinite",
            )
            .with_help("use a field of view below 180; without --strict, 179.9 is used"),
        );
        fov = Some(MAX_RENDERED_FOV);
    }
    let mut ok = true;
    let mut optional = |value: Option<crate::diagnostic::Spanned<i64>>, field: &str, min: i64, max: Option<i64>| {
        value.and_then(|v| {
            let checked = checks::integer(diagnostics, "camera", field, v, min, max);
            ok &= checked.is_some();
            checked
        })
    };
    let samples = optional(camera.samples, "samples", 1, Some(4096));
    let bounces = optional(camera.bounces, "bounces", 0, Some(64));
    let threads = match camera.threads {
        Some(requested) if requested.value > i64::from(MAX_THREADS) => {
            diagnostics.push(
                Diagnostic::warning(
                    DiagnosticKind::ThreadsClamped,
                    Some(requested.span),
                    format!(
                        "camera threads {} is more than the {MAX_THREADS} allowed",
                        requested.value
                    ),
                )
                .with_help(format!(
                    "ask for at most {MAX_THREADS} threads; without --strict, {} is read as {MAX_THREADS}",
                    requested.value
                )),
            );
            Some(MAX_THREADS)
        }
        requested => optional(requested, "threads", 1, None),
    };
    if !ok {
        return None;
    }
    Some(Camera {
        position: glam::DVec3::from_array(camera.position.value),
        direction: direction?,
        fov_degrees: fov?,
        samples,
        bounces,
        threads,
        span: camera.span,
    })
}

/// Every light line.
pub fn lights(desc: &SceneDesc<'_>, diagnostics: &mut Diagnostics) -> Vec<Light> {
    let mut lights = Vec::with_capacity(desc.lights.len());
    for LightDesc {
        position,
        intensity,
        color,
        radius,
        ..
    } in &desc.lights
    {
        let intensity = checks::number(diagnostics, "light", "intensity", *intensity, Rule::Unit);
        let radius = match radius {
            Some(radius) => checks::number(diagnostics, "light", "radius", *radius, Rule::NonNegative),
            None => Some(0.0),
        };
        if let (Some(intensity), Some(radius)) = (intensity, radius) {
            lights.push(Light {
                position: glam::DVec3::from_array(position.value),
                intensity,
                color: color.map_or(Rgb::WHITE, |c| c.value),
                radius,
            });
        }
    }
    lights
}

/// The scene's mode: path with a `PT` line (at most one), classic without.
pub fn mode(desc: &SceneDesc<'_>, diagnostics: &mut Diagnostics) -> RenderMode {
    let Some(first) = desc.path_modes.first() else {
        return RenderMode::Classic;
    };
    for extra in &desc.path_modes[1..] {
        diagnostics.push(duplicate(*extra, "path mode `PT`", *first, "a scene has at most one"));
    }
    RenderMode::Path
}

/// The `DOF` line, if any (at most one): aperture radius ≥ 0, focus distance > 0.
pub fn depth_of_field(desc: &SceneDesc<'_>, diagnostics: &mut Diagnostics) -> Option<DepthOfField> {
    let first = desc.depths_of_field.first()?;
    for extra in &desc.depths_of_field[1..] {
        diagnostics.push(duplicate(
            extra.span,
            "the depth of field `DOF`",
            first.span,
            "a scene has at most one",
        ));
    }
    let element = "depth of field";
    let aperture = checks::number(
        diagnostics,
        element,
        "aperture radius",
        first.aperture,
        Rule::NonNegative,
    );
    let focus = checks::number(diagnostics, element, "focus distance", first.focus, Rule::Positive);
    Some(DepthOfField {
        aperture_radius: aperture?,
        focus_distance: focus?,
    })
}

/// The `R` line, if any (at most one). Each side must be an integer in
/// 1..=[`MAX_RESOLUTION`]; when the caller overrides the size (`size`), `R`
/// only gives the aspect ratio, so the upper limit is not checked.
pub fn resolution(desc: &SceneDesc<'_>, size: SizeOverride, diagnostics: &mut Diagnostics) -> Option<Resolution> {
    let first: &ResolutionDesc = desc.resolutions.first()?;
    for extra in &desc.resolutions[1..] {
        diagnostics.push(duplicate(
            extra.span,
            "the resolution `R`",
            first.span,
            "a scene has at most one",
        ));
    }
    let max = size.is_none().then_some(MAX_RESOLUTION);
    let width = checks::integer(diagnostics, "resolution", "width", first.width, 1, max);
    let height = checks::integer(diagnostics, "resolution", "height", first.height, 1, max);
    Some(Resolution {
        width: width?,
        height: height?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format;

    fn resolution_of(text: &str, size: SizeOverride) -> (Option<Resolution>, Vec<Diagnostic>) {
        let mut diagnostics = Diagnostics::new();
        let desc = format::parse(text, &mut diagnostics);
        let resolution = resolution(&desc, size, &mut diagnostics);
        (resolution, diagnostics.as_slice().to_vec())
    }

    #[test]
    fn an_overridden_size_lifts_only_the_upper_limit_of_r() {
        let huge = "R 50000 40000\n";
        let (found, diagnostics) = resolution_of(huge, SizeOverride::default());
        assert_eq!((found, diagnostics.len()), (None, 2));
        for size in [
            SizeOverride {
                width: Some(480),
                height: Some(320),
            },
            SizeOverride {
                width: Some(480),
                height: None,
            },
            SizeOverride {
                width: None,
                height: Some(320),
            },
        ] {
            let (found, diagnostics) = resolution_of(huge, size);
            assert!(diagnostics.is_empty(), "{size:?}: {diagnostics:?}");
            assert_eq!(
                found,
                Some(Resolution {
                    width: 50000,
                    height: 40000
                })
            );
            let (found, diagnostics) = resolution_of("R 0 400\n", size);
            assert_eq!((found, diagnostics.len()), (None, 1), "{size:?}: R 0 is still refused");
        }
    }

    #[test]
    fn the_threads_warning_reads_true_as_an_error_too() {
        let mut diagnostics = Diagnostics::new();
        let desc = format::parse("C 0,0,0 0,0,1 70 1 1 36\n", &mut diagnostics);
        let _ = cameras(&desc, None, &mut diagnostics);
        let [warning] = diagnostics.as_slice() else {
            panic!("one warning expected: {diagnostics:?}");
        };
        assert_eq!(warning.kind, DiagnosticKind::ThreadsClamped);
        // Under --strict this is printed as an error and nothing renders, so
        // it must not claim that 32 threads are used.
        assert_eq!(warning.message, "camera threads 36 is more than the 32 allowed");
        assert_eq!(
            warning.help.as_deref(),
            Some("ask for at most 32 threads; without --strict, 36 is read as 32")
        );
    }
}
