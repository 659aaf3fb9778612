//! Where the viewer's camera is: the scene's camera, the one the user flew
//! to, and the move step. A reload that keeps the scene's view keeps the
//! user's camera; one that changes the `C` line jumps to it.

use crate::camera_control::{look, translate};
use minirt::scene::Camera;

/// The smallest and largest move step, in world units.
const STEP_RANGE: (f64, f64) = (1e-4, 1e6);

/// The camera being flown and the scene camera it started from.
#[derive(Debug, Clone)]
pub struct Navigator {
    base: Camera,
    camera: Camera,
    step: f64,
}

impl Navigator {
    /// Starts at the scene's camera.
    pub fn new(camera: Camera) -> Navigator {
        Navigator {
            step: initial_step(&camera),
            base: camera.clone(),
            camera,
        }
    }

    /// The camera to render through.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// Moves by `forward`, `right` and `up` steps.
    pub fn go(&mut self, forward: f64, right: f64, up: f64) {
        translate(&mut self.camera, forward, right, up, self.step);
    }

    /// Turns by `yaw` degrees right and `pitch` degrees up.
    pub fn turn(&mut self, yaw: f64, pitch: f64) {
        look(&mut self.camera, yaw, pitch);
    }

    /// Multiplies the step by `factor` (within limits); returns the new step.
    pub fn scale_step(&mut self, factor: f64) -> f64 {
        self.step = (self.step * factor).clamp(STEP_RANGE.0, STEP_RANGE.1);
        self.step
    }

    /// Goes back to the scene's camera and its first step.
    pub fn reset(&mut self) {
        self.camera = self.base.clone();
        self.step = initial_step(&self.camera);
    }

    /// Takes the camera of a reloaded scene: jumps to it when its view
    /// changed, else keeps flying but with its samples, bounces and threads.
    pub fn adopt(&mut self, new_camera: Camera) {
        if same_view(&new_camera, &self.base) {
            self.camera.samples = new_camera.samples;
            self.camera.bounces = new_camera.bounces;
            self.camera.threads = new_camera.threads;
        } else {
            self.camera = new_camera.clone();
            self.step = initial_step(&new_camera);
        }
        self.base = new_camera;
    }
}

/// True when both cameras look from the same place the same way.
fn same_view(a: &Camera, b: &Camera) -> bool {
    a.position == b.position && a.direction == b.direction && a.fov_degrees == b.fov_degrees
}

/// The first move step: a twentieth of the camera's distance from the origin, at least 0.1.
fn initial_step(camera: &Camera) -> f64 {
    (camera.position.length() / 20.0).max(0.1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use minirt::Scene;

    fn camera_of(line: &str) -> Camera {
        let text = format!("A 0.2 255,255,255\nL 0,5,0 0.5\nsp 0,0,-5 1 255,0,0\n{line}\n");
        Scene::from_str(&text, "t.rt").expect("valid scene").camera().clone()
    }

    #[test]
    fn the_step_is_a_twentieth_of_the_distance_and_scales_within_limits() {
        let mut navigator = Navigator::new(camera_of("C 0,0,40 0,0,-1 60"));
        assert_eq!(navigator.scale_step(1.0), 2.0);
        assert_eq!(Navigator::new(camera_of("C 0,0,0 0,0,-1 60")).scale_step(1.0), 0.1);
        assert_eq!(navigator.scale_step(1e12), 1e6);
        assert_eq!(navigator.scale_step(1e-20), 1e-4);
    }

    #[test]
    fn reset_returns_to_the_scene_camera() {
        let mut navigator = Navigator::new(camera_of("C 0,0,40 0,0,-1 60"));
        navigator.go(1.0, 0.0, 0.0);
        navigator.turn(30.0, 0.0);
        assert!((navigator.camera().position - DVec3::new(0.0, 0.0, 38.0)).length() < 1e-12);
        navigator.reset();
        assert_eq!(navigator.camera().position, DVec3::new(0.0, 0.0, 40.0));
        assert_eq!(navigator.camera().direction, DVec3::new(0.0, 0.0, -1.0));
    }

    #[test]
    fn a_reload_keeps_the_flown_camera_unless_the_c_line_moved() {
        let mut navigator = Navigator::new(camera_of("C 0,0,40 0,0,-1 60"));
        navigator.go(1.0, 0.0, 0.0);
        navigator.adopt(camera_of("C 0,0,40 0,0,-1 60 7"));
        assert!((navigator.camera().position.z - 38.0).abs() < 1e-12, "kept flying");
        assert_eq!(navigator.camera().samples, Some(7), "took the new samples");
        navigator.adopt(camera_of("C 0,0,20 0,0,-1 60 7"));
        assert_eq!(navigator.camera().position, DVec3::new(0.0, 0.0, 20.0), "jumped");
        assert_eq!(navigator.scale_step(1.0), 1.0, "new step from the new camera");
    }
}
