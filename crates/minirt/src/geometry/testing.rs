//! Helpers shared by the shapes' unit tests.

use super::{Hit, Ray, SurfacePoint};
use glam::{Vec2, Vec3};

/// A fixed xorshift sequence of numbers in [−1, 1), started from `seed`
/// (for tests that compare a packet with single rays on many random rays).
pub fn numbers(seed: u64) -> impl FnMut() -> f32 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 23) as f32 - 1.0
    }
}

/// A ray from `origin` along `direction` (normalized here).
pub fn ray(origin: [f32; 3], direction: [f32; 3]) -> Ray {
    Ray {
        origin: Vec3::from(origin),
        direction: Vec3::from(direction).normalize(),
    }
}

/// A [`Hit`] on shape 0 from an intersection result.
pub fn hit_from((t, part, extra): (f32, u8, Vec2)) -> Hit {
    Hit {
        t,
        shape: 0,
        primitive: 0,
        part,
        extra,
    }
}

/// Asserts two vectors are within `tolerance` of each other.
pub fn assert_near(actual: Vec3, expected: Vec3, tolerance: f32) {
    assert!(
        (actual - expected).length() <= tolerance,
        "expected {expected}, got {actual}"
    );
}

/// Asserts two numbers are within `tolerance` of each other.
pub fn assert_close(actual: f32, expected: f32, tolerance: f32) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "expected {expected}, got {actual}"
    );
}

/// Asserts the frame of `surface` is well formed: unit normal, tangent and
/// bitangent, both perpendicular to the normal.
pub fn assert_unit_frame(surface: &SurfacePoint) {
    assert_close(surface.normal.length(), 1.0, 1e-5);
    assert_close(surface.tangent.length(), 1.0, 1e-5);
    assert_close(surface.bitangent.length(), 1.0, 1e-5);
    assert!(surface.tangent.dot(surface.normal).abs() < 1e-4, "{surface:?}");
    assert!(surface.bitangent.dot(surface.normal).abs() < 1e-4, "{surface:?}");
}
