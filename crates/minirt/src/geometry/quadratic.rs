//! Numerically stable roots of `a·t² + 2·half_b·t + c = 0`, shared by the
//! quadric shapes (sphere, cylinder side, cone side).

/// Both real roots in increasing order, or `None` when `discriminant`
/// (`half_b² − a·c`, which the caller computes in the most accurate form it
/// knows) is negative. Uses the form that never subtracts nearly equal
/// numbers: `q = −(half_b + sign(half_b)·√disc)`, roots `c / q` and `q / a`.
/// `a` must not be zero (callers treat that case as a linear equation).
#[inline]
pub fn quadratic_roots(a: f32, half_b: f32, c: f32, discriminant: f32) -> Option<(f32, f32)> {
    if discriminant < 0.0 || !discriminant.is_finite() {
        return None;
    }
    let q = -(half_b + discriminant.sqrt().copysign(half_b));
    if q == 0.0 {
        // half_b = 0 and discriminant = 0, so c = 0 too: a double root at 0.
        return Some((0.0, 0.0));
    }
    let first = c / q;
    let second = q / a;
    Some(if first <= second {
        (first, second)
    } else {
        (second, first)
    })
}

/// The smallest root in the open interval `(t_min, t_max)` that `accept`s,
/// trying the two roots in increasing order.
#[inline]
pub fn first_root_in(roots: (f32, f32), t_min: f32, t_max: f32, mut accept: impl FnMut(f32) -> bool) -> Option<f32> {
    [roots.0, roots.1]
        .into_iter()
        .find(|&t| t > t_min && t < t_max && accept(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_known_polynomials() {
        // (t − 1)(t − 3) = t² − 4t + 3: half_b = −2.
        let (r0, r1) = quadratic_roots(1.0, -2.0, 3.0, 4.0 - 3.0).unwrap();
        assert!((r0 - 1.0).abs() < 1e-6 && (r1 - 3.0).abs() < 1e-6);
        // Negative discriminant: no roots.
        assert!(quadratic_roots(1.0, 0.0, 1.0, -1.0).is_none());
        // Tiny root next to a huge one keeps its precision.
        let (small, big) = quadratic_roots(1.0, -5e3, 1.0, 25e6 - 1.0).unwrap();
        assert!((small - 1e-4).abs() < 1e-9, "{small}");
        assert!((big - 1e4).abs() < 1e-1, "{big}");
    }

    #[test]
    fn first_root_respects_interval_and_filter() {
        assert_eq!(first_root_in((-1.0, 2.0), 0.0, 10.0, |_| true), Some(2.0));
        assert_eq!(first_root_in((1.0, 2.0), 0.0, 10.0, |t| t > 1.5), Some(2.0));
        assert_eq!(first_root_in((1.0, 2.0), 0.0, 2.0, |_| false), None);
        assert_eq!(first_root_in((1.0, 2.0), 0.0, 2.0, |_| true), Some(1.0));
    }
}
