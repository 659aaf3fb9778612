//! The pinhole camera of FORMAT.md section 2: right-handed, looking along its
//! direction, "up" = world +Y projected onto the image plane (world +Z when
//! the direction is parallel to ±Y), "right" = direction × up, horizontal
//! field of view. Pixel (x, y) has y growing downwards.

use crate::geometry::Ray;
use crate::maths;
use crate::render::sampler::SamplePattern;
use crate::render::settings::RenderSettings;
use crate::scene::Camera;
use glam::{DVec3, Vec3};

/// An orthonormal camera frame plus the image-plane scale, in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraBasis {
    /// Eye position.
    pub origin: Vec3,
    /// Unit viewing direction.
    pub forward: Vec3,
    /// Unit image "right" (direction × up).
    pub right: Vec3,
    /// Unit image "up".
    pub up: Vec3,
    /// tan(horizontal FOV / 2): half the image plane's width at distance 1.
    pub half_width: f32,
}

impl CameraBasis {
    /// The frame of a resolved camera (its direction is already unit length).
    pub fn new(camera: &Camera) -> CameraBasis {
        let forward = camera.direction.normalize();
        let (right, up) = right_and_up(forward);
        CameraBasis {
            origin: camera.position.as_vec3(),
            forward: forward.as_vec3(),
            right: right.as_vec3(),
            up: up.as_vec3(),
            half_width: maths::tan(camera.fov_degrees.to_radians() * 0.5) as f32,
        }
    }

    /// The primary ray through image point (`px`, `py`) in pixel units
    /// (`px` in [0, width], `py` in [0, height], y down; the center of pixel
    /// (x, y) is (x + 0.5, y + 0.5)).
    pub fn ray(&self, px: f32, py: f32, width: u32, height: u32) -> Ray {
        let half_height = self.half_width * height as f32 / width as f32;
        let horizontal = (2.0 * px / width as f32 - 1.0) * self.half_width;
        let vertical = (1.0 - 2.0 * py / height as f32) * half_height;
        let direction = (self.forward + horizontal * self.right + vertical * self.up).normalize();
        Ray {
            origin: self.origin,
            direction,
        }
    }
}

/// The camera ray of sample `index` of pixel (`x`, `y`) of a
/// `settings.width × settings.height` image; `pattern` is `settings`' sample
/// pattern (`SamplePattern::new(settings.samples_per_pixel())`).
#[inline]
pub fn camera_ray(
    camera: &CameraBasis,
    settings: &RenderSettings,
    pattern: &SamplePattern,
    x: u32,
    y: u32,
    index: u32,
) -> Ray {
    let (offset_x, offset_y) = pattern.offset(x, y, index);
    camera.ray(
        x as f32 + offset_x,
        y as f32 + offset_y,
        settings.width,
        settings.height,
    )
}

/// The image's (right, up) for a unit viewing direction: up is world +Y made
/// perpendicular to the direction, or world +Z when the direction is parallel
/// to ±Y; right = direction × up.
pub fn right_and_up(forward: DVec3) -> (DVec3, DVec3) {
    let world_up = if forward.cross(DVec3::Y).length_squared() < 1e-12 {
        DVec3::Z
    } else {
        DVec3::Y
    };
    let up = (world_up - forward * world_up.dot(forward)).normalize();
    let right = forward.cross(up);
    (right, up)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::Span;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-9
    }

    fn camera(direction: DVec3, fov_degrees: f64) -> Camera {
        Camera {
            position: DVec3::new(1.0, 2.0, 3.0),
            direction,
            fov_degrees,
            samples: None,
            bounces: None,
            threads: None,
            span: Span::default(),
        }
    }

    #[test]
    fn looking_along_minus_z_has_plus_x_on_the_right() {
        let (right, up) = right_and_up(DVec3::NEG_Z);
        assert!(close(right, DVec3::X));
        assert!(close(up, DVec3::Y));
    }

    #[test]
    fn looking_along_plus_z_has_plus_x_on_the_left() {
        let (right, up) = right_and_up(DVec3::Z);
        assert!(close(right, DVec3::NEG_X));
        assert!(close(up, DVec3::Y));
    }

    #[test]
    fn looking_straight_down_uses_plus_z_as_up() {
        let (right, up) = right_and_up(DVec3::NEG_Y);
        assert!(close(up, DVec3::Z));
        // (0,-1,0) × (0,0,1) = (-1, 0, 0)
        assert!(close(right, DVec3::NEG_X));
        let (right, up) = right_and_up(DVec3::Y);
        assert!(close(up, DVec3::Z));
        assert!(close(right, DVec3::X));
    }

    #[test]
    fn tilted_direction_projects_world_up() {
        let forward = DVec3::new(0.0, -1.0, -1.0).normalize();
        let (right, up) = right_and_up(forward);
        assert!(close(right, DVec3::X));
        assert!(close(up, DVec3::new(0.0, 1.0, -1.0).normalize()));
        assert!(up.dot(forward).abs() < 1e-12);
    }

    #[test]
    fn pixel_center_rays() {
        // 90° horizontal FOV, 4×2 image looking along -Z.
        let basis = CameraBasis::new(&camera(DVec3::NEG_Z, 90.0));
        let center = basis.ray(2.0, 1.0, 4, 2);
        assert!((center.direction - Vec3::NEG_Z).length() < 1e-6);
        assert_eq!(center.origin, Vec3::new(1.0, 2.0, 3.0));
        // Center of pixel (3, 0): x = (2·3.5/4 − 1)·1 = 0.75, y = (1 − 2·0.5/2)·0.5 = 0.25.
        let corner = basis.ray(3.5, 0.5, 4, 2);
        let expected = Vec3::new(0.75, 0.25, -1.0).normalize();
        assert!((corner.direction - expected).length() < 1e-6, "{:?}", corner.direction);
        // The left image edge is at 45° for a 90° horizontal FOV.
        let edge = basis.ray(0.0, 1.0, 4, 2);
        assert!((edge.direction - Vec3::new(-1.0, 0.0, -1.0).normalize()).length() < 1e-6);
    }
}
