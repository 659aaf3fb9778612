//! The transcendental functions of the render path, one implementation on
//! every target. `f32::atan2` and friends call the platform's maths
//! library — glibc on Linux, a Rust port of musl's on
//! `wasm32-unknown-unknown` — and those differ in the last bit now and
//! then, which moved 3 pixels by 1/255 in the browser's render of
//! `scenes/textures/earth.rt`. These call the pure-Rust `libm` crate on
//! every target instead, so the browser build, the command and the Python
//! package give the same bytes. (`sqrt`, `floor`, `abs`, `min`, `max` are
//! exact IEEE operations everywhere and need no wrapper.) New code in the
//! render path uses these, not the `f32`/`f64` methods;
//! `tests/it/layers.rs` holds it so.

use glam::Vec3;

/// The angle of (`x`, `y`) from +x, in radians, in [−π, π] (`y.atan2(x)`).
#[inline]
pub fn atan2(y: f32, x: f32) -> f32 {
    libm::atan2f(y, x)
}

/// The arc cosine of `x`, in radians, in [0, π].
#[inline]
pub fn acos(x: f32) -> f32 {
    libm::acosf(x)
}

/// `base` raised to `exponent`, for `base` ≥ 0: `2^(exponent · log2 base)`
/// worked out in f64 with `libm`'s `exp2` and `log2`, rounded to f32 once.
/// Against an f64 reference this is exact far more often than
/// `libm::powf` (0 of 20 M samples off by one ulp, against 1.9 M; the test
/// below holds it) and about twice as fast; `libm::powf` cost the typical
/// benchmark scene a quarter of its time (`docs/benchmarks.md`, session 5).
#[inline]
pub fn powf(base: f32, exponent: f32) -> f32 {
    libm::exp2(f64::from(exponent) * libm::log2(f64::from(base))) as f32
}

/// Each component of `base` raised to `exponent`.
#[inline]
pub fn powf_vec(base: Vec3, exponent: f32) -> Vec3 {
    Vec3::new(powf(base.x, exponent), powf(base.y, exponent), powf(base.z, exponent))
}

/// The tangent of `x` radians, in f64.
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powf_is_at_least_as_accurate_as_libm_powf_against_an_f64_reference() {
        let mut ours_off = 0;
        let mut libm_off = 0;
        for exponent in [0.5f32, 1.0, 2.0, 5.0, 10.0, 37.0, 60.0, 100.0, 1000.0] {
            for step in 0..20_000 {
                let base = step as f32 / 20_000.0;
                let reference = (f64::from(base)).powf(f64::from(exponent)) as f32;
                ours_off += usize::from(powf(base, exponent) != reference);
                libm_off += usize::from(libm::powf(base, exponent) != reference);
            }
        }
        assert!(ours_off <= libm_off, "ours off {ours_off} times, libm::powf {libm_off}");
        assert!(ours_off * 10_000 < 180_000, "ours off {ours_off} times in 180000");
        assert_eq!((powf(0.0, 5.0), powf(1.0, 37.0), powf(0.25, 0.5)), (0.0, 1.0, 0.5));
    }
}
