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

/// `base` raised to `exponent`.
#[inline]
pub fn powf(base: f32, exponent: f32) -> f32 {
    libm::powf(base, exponent)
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
