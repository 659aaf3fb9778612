//! Moving the camera from the keyboard and mouse: pure functions on
//! `minirt::scene::Camera` that keep it one a `C` line can hold (a position
//! within the format's range of numbers, a direction normalized as a scene
//! normalizes its own), so that `c_line` can print it exactly.

use glam::DVec3;
use minirt::format::fields::{LARGEST, SMALLEST};
use minirt::scene::{unit_direction, Camera};

/// How far the pitch may go from the horizon, in degrees (never straight up or down).
const MAX_PITCH_DEGREES: f64 = 89.0;

/// Moves `camera` by `forward`, `right` and `up` steps of `step` world units,
/// along its viewing direction, its image right and world +Y, stopping at
/// the edge of the numbers a scene may hold (±2147483647).
pub fn translate(camera: &mut Camera, forward: f64, right: f64, up: f64, step: f64) {
    let direction = camera.direction.normalize();
    let (right_axis, _) = minirt::render::camera::right_and_up(direction);
    let moved = camera.position + (direction * forward + right_axis * right + DVec3::Y * up) * step;
    camera.position = moved.clamp(DVec3::splat(SMALLEST), DVec3::splat(LARGEST));
}

/// Turns `camera` by `yaw` degrees to the right (about world +Y) and `pitch`
/// degrees up, keeping it within [`MAX_PITCH_DEGREES`] of the horizon; the
/// new direction is normalized as a scene normalizes an orientation.
pub fn look(camera: &mut Camera, yaw: f64, pitch: f64) {
    let direction = camera.direction.normalize();
    let current_pitch = direction.y.clamp(-1.0, 1.0).asin().to_degrees();
    let heading = direction.x.atan2(-direction.z).to_degrees();
    let new_pitch = (current_pitch + pitch)
        .clamp(-MAX_PITCH_DEGREES, MAX_PITCH_DEGREES)
        .to_radians();
    let new_heading = (heading + yaw).to_radians();
    let turned = DVec3::new(
        new_pitch.cos() * new_heading.sin(),
        new_pitch.sin(),
        -new_pitch.cos() * new_heading.cos(),
    );
    camera.direction = unit_direction(turned).unwrap_or(turned);
}

#[cfg(test)]
mod tests {
    use super::*;
    use minirt::Scene;

    fn camera_of(text: &str) -> Camera {
        Scene::from_str(text, "t.rt").expect("valid scene").camera().clone()
    }

    const BASE: &str = "A 0.2 255,255,255\nL 0,5,0 0.5\nsp 0,0,-5 1 255,0,0\n";

    #[test]
    fn moves_follow_the_view() {
        let mut camera = camera_of(&format!("{BASE}C 0,0,0 0,0,-1 60\n"));
        translate(&mut camera, 1.0, 0.0, 0.0, 2.0);
        assert!((camera.position - DVec3::new(0.0, 0.0, -2.0)).length() < 1e-12);
        // Looking along -Z, right is +X.
        translate(&mut camera, 0.0, 1.0, 0.0, 1.0);
        assert!((camera.position - DVec3::new(1.0, 0.0, -2.0)).length() < 1e-12);
        translate(&mut camera, 0.0, 0.0, -1.0, 0.5);
        assert!((camera.position - DVec3::new(1.0, -0.5, -2.0)).length() < 1e-12);
    }

    #[test]
    fn moves_stop_at_the_largest_numbers_a_scene_holds() {
        let mut camera = camera_of(&format!("{BASE}C 2147483000,0,-2147483000 1,0,-1 60\n"));
        translate(&mut camera, 1.0, 0.0, 0.0, 1e6);
        assert_eq!((camera.position.x, camera.position.z), (LARGEST, SMALLEST));
    }

    #[test]
    fn looking_turns_and_stops_short_of_the_pole() {
        let mut camera = camera_of(&format!("{BASE}C 0,0,0 0,0,-1 60\n"));
        look(&mut camera, 90.0, 0.0);
        assert!((camera.direction - DVec3::X).length() < 1e-9, "{:?}", camera.direction);
        look(&mut camera, 0.0, 45.0);
        assert!((camera.direction.y - 45f64.to_radians().sin()).abs() < 1e-9);
        look(&mut camera, 0.0, 500.0);
        let pitch = camera.direction.y.asin().to_degrees();
        assert!((pitch - MAX_PITCH_DEGREES).abs() < 1e-9, "{pitch}");
        assert!((camera.direction.length() - 1.0).abs() < 1e-12);
    }
}
