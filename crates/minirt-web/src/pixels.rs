//! Pixels between the module and the page. Running sums travel as flat
//! little-endian `f32` triples (the page keeps them between passes in
//! `Float32Array`s, and copies their bytes in, so no alignment is assumed);
//! the canvas takes RGBA bytes, made by the library's own conversion
//! ([`Film::from_sums`], encoded as the mode encodes, then
//! [`Film::to_rgb8`]: the average, encoding, clamp, ×255, round of
//! `minirt render`), with an opaque alpha added.

use glam::Vec3;
use minirt::render::film::Encoding;
use minirt::Film;

/// Bytes of flat `[r, g, b, r, g, b, …]` values as colors (a trailing
/// partial color is ignored).
pub fn sums_from_bytes(bytes: &[u8]) -> Vec<Vec3> {
    let value = |bytes: &[u8]| f32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]);
    bytes
        .chunks_exact(12)
        .map(|color| Vec3::new(value(&color[0..4]), value(&color[4..8]), value(&color[8..12])))
        .collect()
}

/// Colors back into the bytes of flat values (as many as `bytes` holds).
pub fn sums_to_bytes(sums: &[Vec3], bytes: &mut [u8]) {
    let values = sums.iter().flat_map(|sum| sum.to_array());
    for (value, out) in values.zip(bytes.chunks_exact_mut(4)) {
        out.copy_from_slice(&value.to_le_bytes());
    }
}

/// The canvas bytes (RGBA, alpha 255) of a `width × height` block whose
/// pixels hold the sums of `samples` samples, turned into bytes by
/// `encoding` (the mode's): the bytes `minirt render` writes for those
/// pixels once `samples` is the scene's count.
pub fn rgba_of_sums(width: u32, height: u32, sums: &[Vec3], samples: u32, encoding: Encoding) -> Vec<u8> {
    let rgb = Film::from_sums(width, height, sums, samples)
        .encoded(encoding)
        .to_rgb8();
    let mut rgba = Vec::with_capacity(rgb.len() / 3 * 4);
    for pixel in rgb.chunks_exact(3) {
        rgba.extend_from_slice(pixel);
        rgba.push(u8::MAX);
    }
    rgba
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_round_trip_and_average_to_bytes() {
        let floats = [2.0f32, 1.0, 0.0, -1.0, 0.5, 8.0];
        let bytes: Vec<u8> = floats.iter().flat_map(|value| value.to_le_bytes()).collect();
        let sums = sums_from_bytes(&bytes);
        assert_eq!(sums, [Vec3::new(2.0, 1.0, 0.0), Vec3::new(-1.0, 0.5, 8.0)]);
        let mut back = vec![0u8; bytes.len()];
        sums_to_bytes(&sums, &mut back);
        assert_eq!(back, bytes);
        assert_eq!(
            rgba_of_sums(2, 1, &sums, 2, Encoding::Linear),
            [255, 128, 0, 255, 0, 64, 255, 255]
        );
        // Path mode's pictures are sRGB-encoded: a linear 0.25 is 137.
        assert_eq!(
            rgba_of_sums(2, 1, &sums, 2, Encoding::Srgb),
            [255, 188, 0, 255, 0, 137, 255, 255]
        );
    }
}
