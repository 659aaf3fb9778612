//! Light sources, behind one seam: a closed [`Light`] enum whose variants
//! each answer [`Light::sample`] — from a point, which way the light is, how
//! far, and what radiance arrives. Shading loops over lights through it and
//! knows nothing of point-light geometry. Today's only kind is the point
//! light of FORMAT.md (`L position intensity [rgb]`, no fall-off); an area
//! or directional light would be a new variant with its own `sample`.

use glam::Vec3;

/// A light of the prepared scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Light {
    /// `L`: a point light.
    Point(PointLight),
}

/// A point light in f32 with its intensity folded into its color.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    /// Position.
    pub position: Vec3,
    /// `intensity · rgb / 255`.
    pub radiance: Vec3,
}

/// What a light looks like from one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSample {
    /// Unit direction from the point towards the light.
    pub direction: Vec3,
    /// Distance from the point to the light.
    pub distance: f32,
    /// Where on the light the sample lies (where a shadow ray ends).
    pub position: Vec3,
    /// Radiance arriving at the point when nothing is in between.
    pub radiance: Vec3,
}

impl Light {
    /// The light as seen from `point`, or `None` when `point` is on the light
    /// itself (no direction to it).
    #[inline]
    pub fn sample(&self, point: Vec3) -> Option<LightSample> {
        match self {
            Light::Point(light) => {
                let to_light = light.position - point;
                let distance = to_light.length();
                if distance <= 0.0 {
                    return None;
                }
                Some(LightSample {
                    direction: to_light / distance,
                    distance,
                    position: light.position,
                    radiance: light.radiance,
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_light_is_seen_along_the_line_to_it() {
        let light = Light::Point(PointLight {
            position: Vec3::new(0.0, 3.0, 4.0),
            radiance: Vec3::splat(0.5),
        });
        let sample = light.sample(Vec3::ZERO).expect("away from the light");
        assert_eq!(sample.distance, 5.0);
        assert!((sample.direction - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
        assert_eq!(sample.radiance, Vec3::splat(0.5));
        assert!(light.sample(Vec3::new(0.0, 3.0, 4.0)).is_none());
    }
}
