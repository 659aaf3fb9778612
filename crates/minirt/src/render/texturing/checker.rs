//! Checkerboards: the solid (3-D) checker of `TC` and the (u, v)
//! checker of `TUC` (docs/textures.md). Both only decide a cell's parity; the
//! caller picks the even or odd color.

use glam::{Vec2, Vec3};

/// Fraction of the cube edge by which the point is pushed along the outward
/// normal before finding its cell, so that a surface lying exactly on a cell
/// boundary (`pl 0,0,0 0,1,0` with edge 1) falls cleanly into one layer.
pub const SOLID_NUDGE: f32 = 1e-3;

/// Whether `point`, nudged by [`SOLID_NUDGE`]·`edge` along `outward_normal`,
/// lies in an odd cell of the solid checker with cube edge `edge`:
/// ⌊x/s⌋ + ⌊y/s⌋ + ⌊z/s⌋ odd.
pub fn solid_is_odd(point: Vec3, outward_normal: Vec3, edge: f32) -> bool {
    let nudged = point + outward_normal * (SOLID_NUDGE * edge);
    let cells = (nudged / edge).floor();
    let sum = cell_index(cells.x) + cell_index(cells.y) + cell_index(cells.z);
    sum.rem_euclid(2) == 1
}

/// Whether (u, v) lies in an odd cell of a checker with `cells` cells per
/// unit of u and of v: ⌊u·s⌋ + ⌊v·s⌋ odd.
pub fn uv_is_odd(uv: Vec2, cells: f32) -> bool {
    let scaled = (uv * cells).floor();
    (cell_index(scaled.x) + cell_index(scaled.y)).rem_euclid(2) == 1
}

/// A floored coordinate as an integer (non-finite values count as cell 0).
fn cell_index(floored: f32) -> i64 {
    if floored.is_finite() {
        floored as i64
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origin_cell_is_even_and_neighbours_odd() {
        let up = Vec3::Y;
        assert!(!solid_is_odd(Vec3::new(0.5, 0.5, 0.5), up, 1.0));
        assert!(solid_is_odd(Vec3::new(1.5, 0.5, 0.5), up, 1.0));
        assert!(solid_is_odd(Vec3::new(-0.5, 0.5, 0.5), up, 1.0));
        assert!(!solid_is_odd(Vec3::new(-0.5, -0.5, 0.5), up, 1.0));
        assert!(solid_is_odd(Vec3::new(2.5, 4.5, 4.5), up, 2.0)); // cells 1 + 2 + 2
        assert!(!solid_is_odd(Vec3::new(2.5, 4.5, 6.5), up, 2.0)); // cells 1 + 2 + 3
    }

    #[test]
    fn plane_on_a_cell_boundary_follows_its_normal() {
        // y = 0 exactly: nudged up into cell y = 0, or down into y = −1.
        for i in 0..50 {
            let point = Vec3::new(i as f32 * 0.37 - 9.0, 0.0, i as f32 * 0.61 - 15.0);
            let expected_up = (point.x.floor() as i64 + point.z.floor() as i64).rem_euclid(2) == 1;
            assert_eq!(solid_is_odd(point, Vec3::Y, 1.0), expected_up, "{point}");
            assert_eq!(solid_is_odd(point, -Vec3::Y, 1.0), !expected_up, "{point}");
        }
    }

    #[test]
    fn uv_cells() {
        assert!(!uv_is_odd(Vec2::new(0.05, 0.05), 10.0));
        assert!(uv_is_odd(Vec2::new(0.15, 0.05), 10.0));
        assert!(uv_is_odd(Vec2::new(0.05, 0.95), 10.0));
        assert!(!uv_is_odd(Vec2::new(0.95, 0.95), 10.0));
        assert!(!uv_is_odd(Vec2::new(0.3, 0.3), 1.0));
    }

    #[test]
    fn non_finite_points_do_not_panic() {
        let _ = solid_is_odd(Vec3::splat(f32::NAN), Vec3::Y, 1.0);
        let _ = uv_is_odd(Vec2::splat(f32::INFINITY), 4.0);
    }
}
