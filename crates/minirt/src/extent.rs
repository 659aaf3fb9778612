//! The extent of each analytic shape, in f64: the one place that knows
//! how far a sphere, a cylinder, a cone or a square reaches along the
//! axes. The scene's boxes (`scene::shape_bounds`: the turntable's pivot,
//! the path mode's light distance, the view check) and the BVH's f32 boxes
//! (`geometry`, rounded and padded outward) both come from here.

use glam::DVec3;

/// An axis-aligned box in scene units (f64, as the scene is written).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Smallest corner.
    pub min: DVec3,
    /// Largest corner.
    pub max: DVec3,
}

impl Bounds {
    /// The box reaching `reach` (non-negative per axis) on either side of `center`.
    pub fn around(center: DVec3, reach: DVec3) -> Bounds {
        Bounds {
            min: center - reach,
            max: center + reach,
        }
    }

    /// The smallest box holding every point of `points` (`None` when there is none).
    pub fn of_points(points: &[DVec3]) -> Option<Bounds> {
        let (first, rest) = points.split_first()?;
        Some(rest.iter().fold(Bounds::around(*first, DVec3::ZERO), |bounds, &point| {
            bounds.union(Bounds::around(point, DVec3::ZERO))
        }))
    }

    /// The smallest box holding both.
    pub fn union(self, other: Bounds) -> Bounds {
        Bounds {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The centre point.
    pub fn center(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }
}

/// The reach, per axis, of a disk of `radius` perpendicular to the unit
/// `normal`: `radius · sqrt(1 − nᵢ²)` (the exact box of a circle).
fn disk_reach(normal: DVec3, radius: f64) -> DVec3 {
    let across = |component: f64| (1.0 - component * component).max(0.0).sqrt();
    DVec3::new(across(normal.x), across(normal.y), across(normal.z)) * radius
}

/// The exact box of a sphere.
pub fn sphere(center: DVec3, radius: f64) -> Bounds {
    Bounds::around(center, DVec3::splat(radius))
}

/// The exact box of a closed cylinder around the unit `axis` through its
/// middle `center`.
pub fn cylinder(center: DVec3, axis: DVec3, radius: f64, height: f64) -> Bounds {
    Bounds::around(center, axis.abs() * (height * 0.5) + disk_reach(axis, radius))
}

/// The exact box of a closed cone from `apex` along the unit `axis` to its base.
pub fn cone(apex: DVec3, axis: DVec3, radius: f64, height: f64) -> Bounds {
    let base = Bounds::around(apex + axis * height, disk_reach(axis, radius));
    base.union(Bounds::around(apex, DVec3::ZERO))
}

/// The box of the circle through a square's corners: exact when its edges
/// are diagonal to the axes, a little larger otherwise, with the same centre
/// (it needs no edge directions).
pub fn square(center: DVec3, normal: DVec3, side: f64) -> Bounds {
    Bounds::around(center, disk_reach(normal, side * std::f64::consts::FRAC_1_SQRT_2))
}
