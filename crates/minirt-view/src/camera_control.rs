//! Moving the camera from the keyboard and mouse, and printing it back as a
//! ready-to-paste `C` line. Pure functions on `minirt::scene::Camera`.

use glam::DVec3;
use minirt::render::settings::{DEFAULT_BOUNCES, DEFAULT_SAMPLES};
use minirt::scene::Camera;

/// How far the pitch may go from the horizon, in degrees (never straight up or down).
const MAX_PITCH_DEGREES: f64 = 89.0;

/// Moves `camera` by `forward`, `right` and `up` steps of `step` world units,
/// along its viewing direction, its image right and world +Y.
pub fn translate(camera: &mut Camera, forward: f64, right: f64, up: f64, step: f64) {
    let direction = camera.direction.normalize();
    let (right_axis, _) = minirt::render::camera::right_and_up(direction);
    camera.position += (direction * forward + right_axis * right + DVec3::Y * up) * step;
}

/// Turns `camera` by `yaw` degrees to the right (about world +Y) and `pitch`
/// degrees up, keeping it within [`MAX_PITCH_DEGREES`] of the horizon.
pub fn look(camera: &mut Camera, yaw: f64, pitch: f64) {
    let direction = camera.direction.normalize();
    let current_pitch = direction.y.clamp(-1.0, 1.0).asin().to_degrees();
    let heading = direction.x.atan2(-direction.z).to_degrees();
    let new_pitch = (current_pitch + pitch)
        .clamp(-MAX_PITCH_DEGREES, MAX_PITCH_DEGREES)
        .to_radians();
    let new_heading = (heading + yaw).to_radians();
    camera.direction = DVec3::new(
        new_pitch.cos() * new_heading.sin(),
        new_pitch.sin(),
        -new_pitch.cos() * new_heading.cos(),
    );
}

/// The camera as a `C` line: position, orientation (unit length), FOV, and
/// the samples / bounces / threads fields the scene's camera line had.
pub fn c_line(camera: &Camera) -> String {
    let direction = camera.direction.normalize();
    let mut line = format!(
        "C {} {} {}",
        vector(camera.position),
        vector(direction),
        number(camera.fov_degrees)
    );
    let given = if camera.threads.is_some() {
        3
    } else if camera.bounces.is_some() {
        2
    } else {
        usize::from(camera.samples.is_some())
    };
    let fields = [
        camera.samples.unwrap_or(DEFAULT_SAMPLES),
        camera.bounces.unwrap_or(DEFAULT_BOUNCES),
        camera.threads.unwrap_or(1),
    ];
    for field in &fields[..given] {
        line.push_str(&format!(" {field}"));
    }
    line
}

/// `x,y,z` with [`number`] components.
fn vector(value: DVec3) -> String {
    format!("{},{},{}", number(value.x), number(value.y), number(value.z))
}

/// A number with at most six decimals and no trailing zeros (`-0` as `0`).
fn number(value: f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" || text.is_empty() {
        "0".to_string()
    } else {
        text.to_string()
    }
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

    #[test]
    fn c_line_round_trips_through_the_parser() {
        for camera_line in [
            "C -1.5,2,10 0.3,-0.2,-1 70",
            "C 0,1,6 0,0,-1 90 16 4",
            "C 3,3,3 -1,-1,-1 45 8 2 2",
        ] {
            let mut camera = camera_of(&format!("{BASE}{camera_line}\n"));
            look(&mut camera, 17.0, -8.0);
            translate(&mut camera, 0.7, -0.3, 0.2, 1.3);
            let line = c_line(&camera);
            let parsed = camera_of(&format!("{BASE}{line}\n"));
            assert!((parsed.position - camera.position).length() < 1e-5, "{line}");
            assert!(
                (parsed.direction - camera.direction.normalize()).length() < 1e-5,
                "{line}"
            );
            assert_eq!(parsed.fov_degrees, camera.fov_degrees, "{line}");
            assert_eq!(
                (parsed.samples, parsed.bounces, parsed.threads),
                (camera.samples, camera.bounces, camera.threads)
            );
        }
        let camera = camera_of(&format!("{BASE}C 0,0,0 0,0,-1 60 5\n"));
        assert_eq!(c_line(&camera), "C 0,0,0 0,0,-1 60 5");
    }
}
