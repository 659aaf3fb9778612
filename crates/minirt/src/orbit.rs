//! Turntables: a camera carried around a vertical axis. Frame `k` of an
//! orbit of `degrees` in `frames` frames is the scene's camera rotated by
//! `degrees · k / frames` about the world +Y axis through a pivot; the
//! position and the viewing direction both turn, so the camera keeps its
//! view of the pivot (and up stays world +Y). The rotation is right-handed:
//! a positive angle turns +Z towards +X. Quarter turns are exact (a frame
//! at 180° is the camera mirrored through the pivot bit for bit).
//!
//! The default pivot is the point on the camera's viewing axis (the whole
//! line through its position along its direction) nearest to the centre of
//! the bounding box of the scene's bounded objects ([`scene_bounds`]);
//! planes are unbounded and left out.
//!
//! The command's `--orbit` and Python's `minirt.orbit_cameras` both use
//! [`Orbit`], so their frames are the same cameras.

pub use crate::scene::{scene_bounds, shape_bounds, Bounds};
use crate::scene::{Camera, Scene};
use glam::DVec3;
use std::fmt;

/// The point on `camera`'s viewing axis (the line through its position along
/// its direction) nearest to `target`.
pub fn nearest_on_axis(camera: &Camera, target: DVec3) -> DVec3 {
    let direction = camera.direction.normalize();
    camera.position + direction * (target - camera.position).dot(direction)
}

/// Why an orbit cannot be made.
#[derive(Debug, Clone, PartialEq)]
pub enum OrbitError {
    /// No pivot was given and the scene has no bounded object to find one from.
    NoBoundedObjects,
    /// An orbit of zero frames.
    NoFrames,
    /// The angle is infinite or NaN.
    AngleNotFinite(f64),
    /// A coordinate of the given pivot is infinite or NaN.
    PivotNotFinite([f64; 3]),
    /// A frame number at or past the number of frames.
    FrameOutOfRange {
        /// The frame asked for (0-based).
        frame: u32,
        /// Frames in the orbit.
        frames: u32,
    },
}

impl fmt::Display for OrbitError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OrbitError::NoBoundedObjects => write!(
                formatter,
                "the scene has no bounded object (only planes) to turn around; give a pivot"
            ),
            OrbitError::NoFrames => write!(formatter, "an orbit needs at least 1 frame"),
            OrbitError::AngleNotFinite(degrees) => {
                write!(
                    formatter,
                    "the orbit's angle must be a finite number of degrees, got {degrees}"
                )
            }
            OrbitError::PivotNotFinite([x, y, z]) => {
                write!(formatter, "the pivot must be three finite numbers, got {x},{y},{z}")
            }
            OrbitError::FrameOutOfRange { frame, frames } => write!(
                formatter,
                "frame {frame} is past the orbit's last frame ({} of {frames} frames, numbered from 0)",
                frames.saturating_sub(1)
            ),
        }
    }
}

impl std::error::Error for OrbitError {}

/// A turntable: `frames` cameras spread over `degrees` about the vertical
/// through `pivot`, frame `k` at `degrees · k / frames` (so 360° in N frames
/// loops without repeating the first).
#[derive(Debug, Clone, PartialEq)]
pub struct Orbit {
    /// The camera of frame 0.
    pub start: Camera,
    /// The point the vertical axis goes through.
    pub pivot: DVec3,
    /// The whole angle, in degrees (negative turns the other way).
    pub degrees: f64,
    /// Frames in the orbit (at least 1).
    pub frames: u32,
}

impl Orbit {
    /// The orbit of `start` (usually the scene's camera) by `degrees` in
    /// `frames` frames, about `pivot` or, without one, the default pivot of
    /// `scene` (see the module's documentation).
    pub fn new(
        scene: &Scene,
        start: &Camera,
        degrees: f64,
        frames: u32,
        pivot: Option<DVec3>,
    ) -> Result<Orbit, OrbitError> {
        if !degrees.is_finite() {
            return Err(OrbitError::AngleNotFinite(degrees));
        }
        if frames == 0 {
            return Err(OrbitError::NoFrames);
        }
        let pivot = match pivot {
            Some(pivot) if !pivot.is_finite() => return Err(OrbitError::PivotNotFinite(pivot.to_array())),
            Some(pivot) => pivot,
            None => {
                let center = scene_bounds(scene).ok_or(OrbitError::NoBoundedObjects)?.center();
                nearest_on_axis(start, center)
            }
        };
        Ok(Orbit {
            start: start.clone(),
            pivot,
            degrees,
            frames,
        })
    }

    /// The camera of frame `frame` (0-based), or why there is no such frame.
    pub fn camera(&self, frame: u32) -> Result<Camera, OrbitError> {
        if frame >= self.frames {
            return Err(OrbitError::FrameOutOfRange {
                frame,
                frames: self.frames,
            });
        }
        Ok(self.camera_at(frame))
    }

    /// Every frame's camera, in order.
    pub fn cameras(&self) -> Vec<Camera> {
        (0..self.frames).map(|frame| self.camera_at(frame)).collect()
    }

    /// The camera of a frame known to exist.
    fn camera_at(&self, frame: u32) -> Camera {
        let angle = self.degrees * f64::from(frame) / f64::from(self.frames);
        turned(&self.start, self.pivot, angle)
    }
}

/// `camera` rotated by `degrees` about the vertical through `pivot` (a
/// whole number of turns gives `camera` itself, bit for bit).
pub fn turned(camera: &Camera, pivot: DVec3, degrees: f64) -> Camera {
    let (sin, cos) = sin_cos_degrees(degrees);
    if (sin, cos) == (0.0, 1.0) {
        return camera.clone();
    }
    let rotate = |v: DVec3| DVec3::new(v.x * cos + v.z * sin, v.y, v.z * cos - v.x * sin);
    Camera {
        position: pivot + rotate(camera.position - pivot),
        direction: rotate(camera.direction),
        ..camera.clone()
    }
}

/// The sine and cosine of an angle in degrees, exact at multiples of 90°.
fn sin_cos_degrees(degrees: f64) -> (f64, f64) {
    let turned = degrees.rem_euclid(360.0);
    let quarter = turned / 90.0;
    if quarter.fract() == 0.0 {
        // 0, 1, 2 or 3 quarter turns (rem_euclid keeps it below 360).
        return match quarter as u8 {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        };
    }
    turned.to_radians().sin_cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Rgb, SceneBuilder};

    const WHITE: Rgb = Rgb([255, 255, 255]);

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    fn scene_seen_from(position: DVec3, direction: DVec3) -> Scene {
        SceneBuilder::new()
            .camera(position, direction, 60.0)
            .plane(DVec3::new(0.0, -1.0, 0.0), DVec3::Y, WHITE)
            .sphere(DVec3::new(2.0, 0.0, 0.0), 1.0, WHITE)
            .sphere(DVec3::new(-2.0, 0.0, 4.0), 1.0, WHITE)
            .build()
    }

    #[test]
    fn the_scene_s_box_leaves_planes_out_and_the_pivot_is_on_the_viewing_axis() {
        let scene = scene_seen_from(DVec3::new(0.0, 1.0, -10.0), DVec3::Z);
        let box_ = scene_bounds(&scene).expect("bounded objects");
        assert_eq!(
            (box_.min, box_.max),
            (DVec3::new(-3.0, -1.0, -1.0), DVec3::new(3.0, 1.0, 5.0))
        );
        let orbit = Orbit::new(&scene, scene.camera(), 360.0, 4, None).expect("orbit");
        assert_eq!(orbit.pivot, DVec3::new(0.0, 1.0, 2.0));
        let only_planes = SceneBuilder::new().plane(DVec3::ZERO, DVec3::Y, WHITE).build();
        assert_eq!(
            Orbit::new(&only_planes, only_planes.camera(), 90.0, 2, None),
            Err(OrbitError::NoBoundedObjects)
        );
        let given = Orbit::new(&only_planes, only_planes.camera(), 90.0, 2, Some(DVec3::ONE)).expect("orbit");
        assert_eq!(given.pivot, DVec3::ONE);
    }

    #[test]
    fn half_way_round_is_the_camera_mirrored_through_the_pivot_exactly() {
        let scene = scene_seen_from(DVec3::new(0.0, 1.0, -10.0), DVec3::new(0.0, -0.6, 0.8));
        let orbit = Orbit::new(&scene, scene.camera(), 360.0, 4, Some(DVec3::new(0.0, 1.0, 0.0))).expect("orbit");
        let half = orbit.camera(2).expect("frame 2");
        assert_eq!(half.position, DVec3::new(0.0, 1.0, 10.0));
        assert_eq!(half.direction, DVec3::new(0.0, -0.6, -0.8));
        let quarter = orbit.camera(1).expect("frame 1");
        assert_eq!(quarter.position, DVec3::new(-10.0, 1.0, 0.0));
        assert_eq!(quarter.direction, DVec3::new(0.8, -0.6, 0.0));
        assert_eq!(orbit.camera(0).expect("frame 0"), *scene.camera());
        // Frame 0 is the camera itself even where pivot + (eye - pivot) would round.
        let odd = Camera {
            position: DVec3::new(0.1, 0.7, -3.3),
            ..scene.camera().clone()
        };
        assert_eq!(turned(&odd, DVec3::new(0.3, 0.0, 1.9), 720.0), odd);
        assert_eq!(orbit.cameras()[2], half);
    }

    #[test]
    fn every_frame_keeps_the_pivot_on_its_viewing_axis_at_the_same_distance() {
        let scene = scene_seen_from(DVec3::new(3.0, 2.0, -7.0), DVec3::new(-0.2, -0.1, 1.0).normalize());
        let orbit = Orbit::new(&scene, scene.camera(), 100.0, 7, None).expect("orbit");
        let distance = (orbit.pivot - scene.camera().position).length();
        for camera in orbit.cameras() {
            assert!(close(nearest_on_axis(&camera, orbit.pivot), orbit.pivot));
            assert!(((orbit.pivot - camera.position).length() - distance).abs() < 1e-12);
            assert_eq!(camera.position.y, scene.camera().position.y);
            assert!((camera.direction.length() - 1.0).abs() < 1e-15);
        }
    }

    #[test]
    fn bad_orbits_are_errors_that_say_why() {
        let scene = scene_seen_from(DVec3::new(0.0, 1.0, -10.0), DVec3::Z);
        let camera = scene.camera();
        assert_eq!(Orbit::new(&scene, camera, 90.0, 0, None), Err(OrbitError::NoFrames));
        assert!(matches!(
            Orbit::new(&scene, camera, f64::NAN, 3, None),
            Err(OrbitError::AngleNotFinite(_))
        ));
        let infinite = Some(DVec3::new(0.0, f64::INFINITY, 0.0));
        assert!(matches!(
            Orbit::new(&scene, camera, 90.0, 3, infinite),
            Err(OrbitError::PivotNotFinite(_))
        ));
        let orbit = Orbit::new(&scene, camera, 90.0, 3, None).expect("orbit");
        let past = orbit.camera(3).expect_err("no frame 3");
        assert_eq!(
            past.to_string(),
            "frame 3 is past the orbit's last frame (2 of 3 frames, numbered from 0)"
        );
    }

    #[test]
    fn quarter_turns_are_exact_and_others_are_the_usual_sine() {
        assert_eq!(sin_cos_degrees(-90.0), (-1.0, 0.0));
        assert_eq!(sin_cos_degrees(720.0), (0.0, 1.0));
        assert_eq!(sin_cos_degrees(540.0), (0.0, -1.0));
        let (sin, cos) = sin_cos_degrees(30.0);
        assert!((sin - 0.5).abs() < 1e-15 && (cos - 0.75f64.sqrt()).abs() < 1e-15);
    }
}
