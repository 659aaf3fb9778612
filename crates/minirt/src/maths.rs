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

/// `base` raised to `exponent`, for `base` ≥ 0, worked out in f64 and
/// rounded to f32 once. A whole exponent up to [`MAX_SQUARED_EXPONENT`]
/// (shininess is usually one: the default is 5) goes by repeated squaring,
/// a few exact-to-an-f64-ulp products; any other by `2^(exponent · log2
/// base)` from `libm`'s `exp2` and `log2`. Against an f64 reference the
/// squaring is off by one f32 ulp in 0 of 20 M samples per exponent (the
/// `exp2` form: 556 at exponent 2, 2 at 5; `libm::powf`: ~9 %) and about 4×
/// cheaper than the `exp2` form, itself twice as cheap as `libm::powf`,
/// which cost the typical benchmark scene a quarter of its time
/// (`docs/benchmarks.md`, sessions 5 and 6). The test below holds the
/// accuracy.
#[inline]
pub fn powf(base: f32, exponent: f32) -> f32 {
    let whole = exponent as u32;
    if whole as f32 == exponent && whole <= MAX_SQUARED_EXPONENT {
        return powi(f64::from(base), whole) as f32;
    }
    libm::exp2(f64::from(exponent) * libm::log2(f64::from(base))) as f32
}

/// The largest exponent [`powf`] works out by squaring (docs/format.md caps
/// shininess at 10000): at most 17 products.
pub const MAX_SQUARED_EXPONENT: u32 = 65_536;

/// `base^exponent` by repeated squaring.
#[inline]
fn powi(base: f64, mut exponent: u32) -> f64 {
    let mut result = 1.0;
    let mut square = base;
    loop {
        if exponent & 1 == 1 {
            result *= square;
        }
        exponent >>= 1;
        if exponent == 0 {
            return result;
        }
        square *= square;
    }
}

/// Each component of `base` raised to `exponent`.
#[inline]
pub fn powf_vec(base: Vec3, exponent: f32) -> Vec3 {
    Vec3::new(powf(base.x, exponent), powf(base.y, exponent), powf(base.z, exponent))
}

/// The sine and cosine of `x` radians.
#[inline]
pub fn sin_cos(x: f32) -> (f32, f32) {
    libm::sincosf(x)
}

/// The tangent of `x` radians, in f64.
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bases in [0, 1): a fixed xorshift sequence.
    fn bases(count: usize) -> impl Iterator<Item = f32> {
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        (0..count).map(move |_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32
        })
    }

    #[test]
    fn powf_is_at_least_as_accurate_as_libm_powf_against_an_f64_reference() {
        let mut ours_off = 0;
        let mut libm_off = 0;
        let exponents = [
            0.5f32, 1.0, 2.0, 2.5, 5.0, 10.0, 37.0, 60.0, 100.0, 1000.0, 10000.0, 70000.0,
        ];
        for exponent in exponents {
            for base in bases(20_000) {
                let reference = (f64::from(base)).powf(f64::from(exponent)) as f32;
                ours_off += usize::from(powf(base, exponent) != reference);
                libm_off += usize::from(libm::powf(base, exponent) != reference);
            }
        }
        assert!(ours_off <= libm_off, "ours off {ours_off} times, libm::powf {libm_off}");
        assert!(ours_off * 10_000 < 240_000, "ours off {ours_off} times in 240000");
        assert_eq!((powf(0.0, 5.0), powf(1.0, 37.0), powf(0.25, 0.5)), (0.0, 1.0, 0.5));
    }

    #[test]
    fn whole_exponents_by_squaring_are_never_further_off_than_the_exp2_form() {
        for exponent in [1u32, 2, 3, 5, 7, 32, 37, 100, 255, 1000, 10000, MAX_SQUARED_EXPONENT] {
            let (mut squared_off, mut exp2_off) = (0, 0);
            for base in bases(50_000) {
                let reference = (f64::from(base)).powf(f64::from(exponent)) as f32;
                let exp2_form = libm::exp2(f64::from(exponent) * libm::log2(f64::from(base))) as f32;
                squared_off += usize::from(powf(base, exponent as f32) != reference);
                exp2_off += usize::from(exp2_form != reference);
            }
            assert!(
                squared_off <= exp2_off,
                "exponent {exponent}: {squared_off} against {exp2_off}"
            );
        }
        assert_eq!(powf(0.5, 3.0), 0.125);
        assert_eq!(powf(0.9, 10000.0), 0.0, "underflows to zero like the reference");
    }
}
