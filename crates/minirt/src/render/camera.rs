//! The camera of docs/format.md ("Scene-wide elements", "Objects"): right-handed, looking along its
//! direction, "up" = world +Y projected onto the image plane (world +Z when
//! the direction is parallel to ±Y), "right" = direction × up, horizontal
//! field of view. Pixel (x, y) has y growing downwards. A pinhole, or with
//! a `DOF` line a thin lens (docs/format.md, "Depth of field"; Mitsuba's `thinlens`): each ray
//! starts at a point of a disc of the aperture radius around the camera
//! position, across its direction, and passes through the point the
//! pinhole ray reaches on the plane in focus (at the focus distance along
//! the direction).

use crate::geometry::{warp, Ray};
use crate::maths;
use crate::render::sampler::{lens_offset, SamplePattern};
use crate::render::settings::RenderSettings;
pub use crate::scene::right_and_up;
use crate::scene::{Camera, DepthOfField};
use glam::Vec3;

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
    /// The thin lens, if the scene has one.
    pub lens: Option<Lens>,
}

/// A thin lens in f32.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lens {
    /// Radius of the aperture disc (> 0).
    pub aperture_radius: f32,
    /// Distance of the plane in focus along the viewing direction.
    pub focus_distance: f32,
}

impl CameraBasis {
    /// The frame of a resolved camera (its direction is already unit
    /// length), a pinhole.
    pub fn new(camera: &Camera) -> CameraBasis {
        CameraBasis::with_lens(camera, None)
    }

    /// The frame of `camera` seen through the lens of `depth_of_field` (a
    /// pinhole when it has none, or a radius of 0).
    pub fn with_lens(camera: &Camera, depth_of_field: Option<DepthOfField>) -> CameraBasis {
        let forward = camera.direction.normalize();
        let (right, up) = right_and_up(forward);
        CameraBasis {
            origin: camera.position.as_vec3(),
            forward: forward.as_vec3(),
            right: right.as_vec3(),
            up: up.as_vec3(),
            half_width: maths::tan(camera.fov_degrees.to_radians() * 0.5) as f32,
            lens: depth_of_field
                .filter(|lens| lens.aperture_radius > 0.0)
                .map(|lens| Lens {
                    aperture_radius: lens.aperture_radius as f32,
                    focus_distance: lens.focus_distance as f32,
                }),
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

    /// The ray through image point (`px`, `py`) (as [`CameraBasis::ray`])
    /// from the lens point that `lens` ∈ [0, 1)² picks (uniform over the
    /// aperture disc); the pinhole ray without a lens.
    pub fn ray_through_lens(&self, px: f32, py: f32, width: u32, height: u32, lens: (f32, f32)) -> Ray {
        let pinhole = self.ray(px, py, width, height);
        let Some(Lens {
            aperture_radius,
            focus_distance,
        }) = self.lens
        else {
            return pinhole;
        };
        let on_lens = warp::concentric_disc(lens) * aperture_radius;
        let origin = self.origin + self.right * on_lens.x + self.up * on_lens.y;
        let in_focus = pinhole.at(focus_distance / pinhole.direction.dot(self.forward));
        Ray {
            origin,
            direction: (in_focus - origin).normalize(),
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
    let (px, py) = (x as f32 + offset_x, y as f32 + offset_y);
    match camera.lens {
        None => camera.ray(px, py, settings.width, settings.height),
        Some(_) => camera.ray_through_lens(px, py, settings.width, settings.height, lens_offset(x, y, index)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::Span;
    use glam::DVec3;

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
