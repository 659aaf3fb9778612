//! The one tangent-frame convention for flat parametrizations: planes,
//! squares, cylinder and cone caps, and the angle origin around cylinder and
//! cone axes.

use crate::maths;
use glam::Vec3;

/// Below this squared length of `reference × normal` the normal counts as
/// parallel to ±Y and the fallback reference is used.
const PARALLEL_LIMIT: f32 = 1e-8;

/// The tangent frame `(tangent, bitangent)` of a plane with unit `normal`.
///
/// The rule mirrors the camera's (docs/format.md, "Scene-wide elements", "Objects"): picture a viewer
/// looking at the surface against its normal (along `−normal`) with world +Y
/// as "up", or −Z when the normal is parallel to ±Y. The tangent (direction of
/// increasing u) is that viewer's "right": `tangent = normalize(up × normal)`;
/// the bitangent (increasing v) is `normal × tangent`, so that
/// `(tangent, bitangent, normal)` is right-handed.
///
/// Consequences: a wall facing +Z gets u along +X and v along +Y; a floor
/// (normal +Y) gets u along +X and v along −Z (away from a default camera
/// looking along −Z); a ceiling (normal −Y) gets u along −X and v along −Z.
pub fn tangent_frame(normal: Vec3) -> (Vec3, Vec3) {
    let mut tangent = Vec3::Y.cross(normal);
    if tangent.length_squared() < PARALLEL_LIMIT {
        tangent = Vec3::NEG_Z.cross(normal);
    }
    let tangent = tangent.normalize();
    let bitangent = normal.cross(tangent).normalize();
    (tangent, bitangent)
}

/// The angle of `radial` (a unit vector perpendicular to the unit `axis`)
/// around `axis`, as a fraction of a turn in `[0, 1)`. Angle 0 is the
/// tangent of [`tangent_frame`]`(axis)`, a quarter turn its bitangent, so the
/// angle grows counter-clockwise seen from the tip of `axis`.
pub fn turn_fraction(axis: Vec3, radial: Vec3) -> f32 {
    let (reference, quarter) = tangent_frame(axis);
    let fraction = maths::atan2(radial.dot(quarter), radial.dot(reference)) / std::f32::consts::TAU;
    let wrapped = if fraction < 0.0 { fraction + 1.0 } else { fraction };
    if wrapped >= 1.0 {
        0.0
    } else {
        wrapped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_close(a: Vec3, b: Vec3) {
        assert!((a - b).length() < 1e-6, "{a} != {b}");
    }

    #[test]
    fn floor_gets_u_along_plus_x() {
        let (t, b) = tangent_frame(Vec3::Y);
        assert_close(t, Vec3::X);
        assert_close(b, Vec3::NEG_Z);
    }

    #[test]
    fn wall_facing_the_default_camera_gets_u_to_the_right_and_v_up() {
        let (t, b) = tangent_frame(Vec3::Z);
        assert_close(t, Vec3::X);
        assert_close(b, Vec3::Y);
    }

    #[test]
    fn ceiling_and_oblique_frames_are_orthonormal_and_right_handed() {
        for normal in [
            Vec3::NEG_Y,
            Vec3::X,
            Vec3::NEG_Z,
            Vec3::new(1.0, 2.0, -3.0).normalize(),
            Vec3::new(0.0, 1.0, 1e-5).normalize(),
        ] {
            let (t, b) = tangent_frame(normal);
            assert!((t.length() - 1.0).abs() < 1e-6);
            assert!((b.length() - 1.0).abs() < 1e-6);
            assert!(t.dot(normal).abs() < 1e-6 && b.dot(normal).abs() < 1e-6 && t.dot(b).abs() < 1e-6);
            assert_close(t.cross(b), normal);
        }
        assert_close(tangent_frame(Vec3::NEG_Y).0, Vec3::NEG_X);
    }

    #[test]
    fn turn_fraction_starts_at_the_tangent_and_wraps() {
        // Axis +Y: reference +X, quarter turn −Z.
        assert_eq!(turn_fraction(Vec3::Y, Vec3::X), 0.0);
        assert!((turn_fraction(Vec3::Y, Vec3::NEG_Z) - 0.25).abs() < 1e-6);
        assert!((turn_fraction(Vec3::Y, Vec3::NEG_X) - 0.5).abs() < 1e-6);
        assert!((turn_fraction(Vec3::Y, Vec3::Z) - 0.75).abs() < 1e-6);
        let just_below = Vec3::new(1.0, 0.0, 1e-7).normalize();
        let f = turn_fraction(Vec3::Y, just_below);
        assert!((0.0..1.0).contains(&f));
    }
}
