//! Bump mapping: tilting a shading normal by the gradient of a height image
//! (docs/textures.md, `B`).
//!
//! The height h ∈ [0, 1] is the image's luminance. Its gradient (∂h/∂u, ∂h/∂v)
//! is taken in texture coordinates (one copy of the image spans 1), by central
//! differences one texel either side. The relief it describes is a
//! displacement of `strength · RELIEF · h` copies of the image along the
//! outward normal, so the normal tilts by
//!
//! ```text
//! N' = normalize(N − σ · strength · RELIEF · (∂h/∂u · T + ∂h/∂v · B))
//! ```
//!
//! with T, B the surface's tangent and bitangent and σ = +1 when N is the
//! outward normal, −1 when it was flipped to face a viewer behind the surface
//! (so that bright areas always stand out of the surface, seen from either side).

use glam::Vec3;

/// Height of the full 0..1 range of a bump image, in copies of the image:
/// with strength 1, white is raised 1/100 of the image's span above black.
/// This gives a clearly visible but natural relief on a 2048-texel Earth.
pub const RELIEF: f32 = 0.01;

/// The normal `facing` (unit, towards the viewer) tilted by `gradient` = (∂h/∂u, ∂h/∂v)
/// along `tangent` and `bitangent`; `outward` is the surface's outward
/// geometric normal, which tells whether `facing` was flipped. Returns
/// `facing` itself, bit for bit, when the gradient is zero or the result
/// would not be a unit vector.
pub fn tilt_normal(
    facing: Vec3,
    outward: Vec3,
    tangent: Vec3,
    bitangent: Vec3,
    gradient: (f32, f32),
    strength: f32,
) -> Vec3 {
    let (along_u, along_v) = gradient;
    if along_u == 0.0 && along_v == 0.0 {
        return facing;
    }
    let side = if facing.dot(outward) < 0.0 { -1.0 } else { 1.0 };
    let slope = (tangent * along_u + bitangent * along_v) * (strength * RELIEF);
    let tilted = (facing - slope * side).normalize_or_zero();
    if tilted == Vec3::ZERO || !tilted.is_finite() {
        facing
    } else {
        tilted
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_gradient_keeps_the_normal_exactly() {
        let normal = Vec3::new(0.3, 0.4, 0.5).normalize();
        assert_eq!(tilt_normal(normal, normal, Vec3::X, Vec3::Z, (0.0, 0.0), 1.0), normal);
    }

    #[test]
    fn height_rising_along_u_tilts_against_the_tangent() {
        // Floor n = +Y, u along +X: the ground rises towards +X, so the normal leans towards −X.
        let tilted = tilt_normal(Vec3::Y, Vec3::Y, Vec3::X, Vec3::Z, (50.0, 0.0), 1.0);
        assert!((tilted.length() - 1.0).abs() < 1e-6);
        assert!(tilted.x < -0.1 && tilted.y > 0.5 && tilted.z.abs() < 1e-6, "{tilted}");
        let expected = Vec3::new(-0.5, 1.0, 0.0).normalize();
        assert!((tilted - expected).length() < 1e-6);
    }

    #[test]
    fn seen_from_behind_the_tilt_mirrors() {
        let front = tilt_normal(Vec3::Y, Vec3::Y, Vec3::X, Vec3::Z, (50.0, 20.0), 1.0);
        let back = tilt_normal(-Vec3::Y, Vec3::Y, Vec3::X, Vec3::Z, (50.0, 20.0), 1.0);
        assert!((back + front).length() < 1e-6, "front {front} back {back}");
    }

    #[test]
    fn strength_scales_the_tilt() {
        let weak = tilt_normal(Vec3::Y, Vec3::Y, Vec3::X, Vec3::Z, (10.0, 0.0), 1.0);
        let strong = tilt_normal(Vec3::Y, Vec3::Y, Vec3::X, Vec3::Z, (10.0, 0.0), 3.0);
        assert!(strong.x < weak.x && weak.x < 0.0);
    }
}
