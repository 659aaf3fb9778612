//! Fresnel reflectance of a smooth dielectric interface (unpolarized
//! light), and its hemispherical average, as Mitsuba 3's `fresnel.h`
//! defines them.

/// What light meets at a dielectric interface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fresnel {
    /// Reflected fraction (1 under total internal reflection).
    pub reflectance: f32,
    /// Cosine of the refracted direction with the normal, on the side
    /// opposite the incident one (negative when the incident cosine is positive).
    pub cos_transmitted: f32,
    /// Relative index η_t / η_i in the direction of travel (η entering, 1/η leaving).
    pub eta_it: f32,
    /// Its inverse η_i / η_t.
    pub eta_ti: f32,
}

/// The interface of relative index `eta` (inside over outside) met at
/// `cos_incident` (the cosine of the direction towards the viewer with the
/// outward normal: positive outside, negative inside).
pub fn fresnel(cos_incident: f32, eta: f32) -> Fresnel {
    let outside = cos_incident >= 0.0;
    let (eta_it, eta_ti) = if outside { (eta, 1.0 / eta) } else { (1.0 / eta, eta) };
    let cos_t_squared = 1.0 - eta_ti * eta_ti * (1.0 - cos_incident * cos_incident);
    let cos_i = cos_incident.abs();
    let cos_t = cos_t_squared.max(0.0).sqrt();
    let reflectance = if cos_t_squared <= 0.0 {
        1.0
    } else if eta == 1.0 {
        0.0
    } else if cos_i == 0.0 {
        1.0
    } else {
        let a_s = (cos_i - eta_it * cos_t) / (cos_i + eta_it * cos_t);
        let a_p = (cos_t - eta_it * cos_i) / (cos_t + eta_it * cos_i);
        0.5 * (a_s * a_s + a_p * a_p)
    };
    Fresnel {
        reflectance,
        cos_transmitted: if outside { -cos_t } else { cos_t },
        eta_it,
        eta_ti,
    }
}

/// The Fresnel reflectance averaged over a cosine-weighted hemisphere of
/// incident directions, for relative index `eta` (the fits Mitsuba 3
/// uses: d'Eon and Irving's for η < 1, Egan and Hilgeman's for η ≥ 1).
pub fn diffuse_reflectance(eta: f32) -> f32 {
    if eta < 1.0 {
        -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta
    } else {
        let inv = 1.0 / eta;
        let (inv2, inv3) = (inv * inv, inv * inv * inv);
        let (inv4, inv5) = (inv3 * inv, inv3 * inv2);
        0.919_317 - 3.4793 * inv + 6.753_35 * inv2 - 7.809_89 * inv3 + 4.985_54 * inv4 - 1.368_81 * inv5
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_on_reflectance_is_the_schlick_constant() {
        // ((η − 1) / (η + 1))² = 0.04 for η = 1.5, from either side.
        assert!((fresnel(1.0, 1.5).reflectance - 0.04).abs() < 1e-6);
        assert!((fresnel(-1.0, 1.5).reflectance - 0.04).abs() < 1e-6);
        assert_eq!(fresnel(0.3, 1.0).reflectance, 0.0);
    }

    #[test]
    fn beyond_the_critical_angle_everything_is_reflected() {
        // Leaving glass of 1.5: critical cosine √(1 − 1/2.25) = 0.745.
        assert_eq!(fresnel(-0.7, 1.5).reflectance, 1.0);
        assert!(fresnel(-0.8, 1.5).reflectance < 1.0);
    }

    #[test]
    fn refraction_obeys_snell() {
        let cos_i: f32 = 0.6;
        let f = fresnel(cos_i, 1.5);
        let sin_i = (1.0 - cos_i * cos_i).sqrt();
        let sin_t = (1.0 - f.cos_transmitted * f.cos_transmitted).sqrt();
        assert!((sin_i - 1.5 * sin_t).abs() < 1e-6);
        assert!(f.cos_transmitted < 0.0);
        assert_eq!((f.eta_it, f.eta_ti), (1.5, 1.0 / 1.5));
    }

    #[test]
    fn the_diffuse_reflectance_matches_the_integral() {
        // 2∫ F(μ) μ dμ over [0, 1], by the midpoint rule.
        for eta in [1.33f32, 1.5, 2.0, 1.0 / 1.5] {
            let n = 20_000;
            let integral: f32 = (0..n)
                .map(|i| {
                    let mu = (i as f32 + 0.5) / n as f32;
                    2.0 * fresnel(mu, eta).reflectance * mu / n as f32
                })
                .sum();
            assert!(
                (integral - diffuse_reflectance(eta)).abs() < 0.01,
                "{eta}: {integral} vs {}",
                diffuse_reflectance(eta)
            );
        }
    }
}
