//! Element functions for the scene-wide lines: `A`, `C`/`c`, `L`/`l`, `R`,
//! `PT`, `DOF`. Each reads its fields in order; ranges are checked by the
//! resolver.

use super::desc::{AmbientDesc, CameraDesc, DepthOfFieldDesc, LightDesc, ResolutionDesc, SceneDesc};
use super::reader::LineReader;
use super::ElementResult;
use crate::diagnostic::Span;

/// `A ratio rgb` — ambient light, exactly one per scene.
///
/// - ratio: Number in [0, 1]
/// - rgb: RGB
pub fn ambient<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let ratio = r.number();
    let color = r.color();
    if let (true, Some(ratio), Some(color)) = (r.finish(), ratio, color) {
        desc.ambients.push(AmbientDesc { span, ratio, color });
        return Ok(());
    }
    Err(None)
}

/// `C position orientation fov [samples] [bounces] [threads]` — the camera
/// (exactly one `C`); `c` is the older subject's camera, which may repeat.
///
/// - position: V3
/// - orientation: V3, each component in [−1, 1], not zero (normalized)
/// - fov: Number, degrees, 0 < fov ≤ 180 (180 becomes 179.9 with a warning)
/// - samples: integer 1..=4096 (default 100)
/// - bounces: integer 0..=64 (default 3)
/// - threads: integer ≥ 1, above 32 clamped to 32 with a warning (default: CPU count)
pub fn camera<'a>(
    mut r: LineReader<'a, '_>,
    span: Span,
    desc: &mut SceneDesc<'a>,
    lowercase: bool,
) -> ElementResult<'a> {
    let position = r.vector();
    let orientation = r.vector();
    let fov = r.number();
    let samples = r.optional_integer();
    let bounces = r.optional_integer();
    let threads = r.optional_integer();
    if let (true, Some(position), Some(orientation), Some(fov)) = (r.finish(), position, orientation, fov) {
        desc.cameras.push(CameraDesc {
            span,
            lowercase,
            position,
            orientation,
            fov,
            samples,
            bounces,
            threads,
        });
        return Ok(());
    }
    Err(None)
}

/// `L position intensity [rgb] [radius]` — a light, any number (`l` is the same).
///
/// - position: V3
/// - intensity: Number in [0, 1]
/// - rgb: RGB (default 255,255,255)
/// - radius: Number ≥ 0 (default 0: a point light; more: a sphere light)
pub fn light<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let position = r.vector();
    let intensity = r.number();
    let color = r.optional_color_before_number();
    let radius = r.optional_number();
    if let (true, Some(position), Some(intensity)) = (r.finish(), position, intensity) {
        desc.lights.push(LightDesc {
            span,
            position,
            intensity,
            color,
            radius,
        });
        return Ok(());
    }
    Err(None)
}

/// `R width height` — image size (older subject), at most one.
///
/// - width, height: integers 1..=16384 (default 1200 × 800)
pub fn resolution<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let width = r.integer();
    let height = r.integer();
    if let (true, Some(width), Some(height)) = (r.finish(), width, height) {
        desc.resolutions.push(ResolutionDesc { span, width, height });
        return Ok(());
    }
    Err(None)
}

/// `PT` — the scene renders in path mode (at most one; no fields).
pub fn path_mode<'a>(r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    if r.finish() {
        desc.path_modes.push(span);
        return Ok(());
    }
    Err(None)
}

/// `DOF aperture_radius focus_distance` — a thin lens (at most one).
///
/// - aperture_radius: Number ≥ 0, the lens disc's radius (0: a pinhole)
/// - focus_distance: Number > 0, along the view direction
pub fn depth_of_field<'a>(mut r: LineReader<'a, '_>, span: Span, desc: &mut SceneDesc<'a>) -> ElementResult<'a> {
    let aperture = r.number();
    let focus = r.number();
    if let (true, Some(aperture), Some(focus)) = (r.finish(), aperture, focus) {
        desc.depths_of_field.push(DepthOfFieldDesc { span, aperture, focus });
        return Ok(());
    }
    Err(None)
}
