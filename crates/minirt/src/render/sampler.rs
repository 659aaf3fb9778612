//! Sample positions inside a pixel: stratified and jittered, from a
//! generator seeded by a hash of (x, y, sample index) — never thread-local or
//! OS entropy — so a pixel is the same whatever thread renders it.
//!
//! Stratification: `n` samples are laid on a grid of `rows × columns` cells
//! where `rows` is the largest divisor of `n` not above √n and
//! `columns = n / rows` (16 → 4×4, 8 → 2×4, 7 → 1×7: every cell holds exactly
//! one sample, so the weights stay equal and the strata exact). Sample `i`
//! lies in row `i / columns`, column `i % columns`, jittered uniformly inside
//! its cell. One sample is the pixel center, without jitter.

/// The sample layout shared by every pixel: the sample count and its grid,
/// worked out once per render rather than once per ray.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SamplePattern {
    samples: u32,
    grid: (u32, u32),
}

impl SamplePattern {
    /// The pattern of `samples` samples per pixel (grid from [`strata`]).
    pub fn new(samples: u32) -> SamplePattern {
        SamplePattern {
            samples,
            grid: strata(samples),
        }
    }

    /// [`sample_offset`] of sample `index` in pixel (`x`, `y`).
    #[inline]
    pub fn offset(&self, x: u32, y: u32, index: u32) -> (f32, f32) {
        sample_offset(x, y, index, self.samples, self.grid)
    }
}

/// The grid used for `samples` samples: (rows, columns), rows ≤ columns.
pub fn strata(samples: u32) -> (u32, u32) {
    let samples = samples.max(1);
    let mut rows = (samples as f64).sqrt() as u32;
    while rows > 1 && samples % rows != 0 {
        rows -= 1;
    }
    let rows = rows.max(1);
    (rows, samples / rows)
}

/// Offset in [0, 1)² inside pixel (`x`, `y`) of sample `index` out of
/// `samples`, given the grid from [`strata`].
pub fn sample_offset(x: u32, y: u32, index: u32, samples: u32, grid: (u32, u32)) -> (f32, f32) {
    if samples <= 1 {
        return (0.5, 0.5);
    }
    let (rows, columns) = grid;
    let row = index / columns;
    let column = index % columns;
    let bits = hash_pixel_sample(x, y, index);
    let jitter_x = unit_float((bits >> 32) as u32);
    let jitter_y = unit_float(bits as u32);
    let offset_x = (column as f32 + jitter_x) / columns as f32;
    let offset_y = (row as f32 + jitter_y) / rows as f32;
    // Guard against rounding up to exactly 1.0 in f32.
    (offset_x.min(ONE_BELOW), offset_y.min(ONE_BELOW))
}

/// The lens point of sample `index` of pixel (`x`, `y`) with depth of
/// field in classic mode: uniform in [0, 1)², one per anti-aliasing sample
/// (its own hash of the pixel and sample, apart from the pixel offset's).
pub fn lens_offset(x: u32, y: u32, index: u32) -> (f32, f32) {
    let bits = mix64(hash_pixel_sample(x, y, index) ^ 0x2545_F491_4F6C_DD1D);
    (unit_float((bits >> 32) as u32), unit_float(bits as u32))
}

/// The largest f32 below 1.
const ONE_BELOW: f32 = 1.0 - f32::EPSILON / 2.0;

/// A float in [0, 1) from the top 24 bits of `bits`.
fn unit_float(bits: u32) -> f32 {
    (bits >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
}

/// A 64-bit hash of (x, y, sample index): the three values packed and
/// scrambled by the SplitMix64 finalizer, applied twice.
pub fn hash_pixel_sample(x: u32, y: u32, index: u32) -> u64 {
    let packed = (x as u64) | ((y as u64) << 32);
    let first = mix64(packed ^ 0x9E37_79B9_7F4A_7C15);
    mix64(first ^ (index as u64).wrapping_mul(0xD1B5_4A32_D192_ED03))
}

/// The SplitMix64 output function: a bijective 64-bit scrambler.
fn mix64(value: u64) -> u64 {
    let mut z = value.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_use_every_cell_exactly_once() {
        assert_eq!(strata(1), (1, 1));
        assert_eq!(strata(16), (4, 4));
        assert_eq!(strata(8), (2, 4));
        assert_eq!(strata(7), (1, 7));
        assert_eq!(strata(12), (3, 4));
        assert_eq!(strata(100), (10, 10));
        for samples in 1..200 {
            let (rows, columns) = strata(samples);
            assert_eq!(rows * columns, samples);
            assert!(rows <= columns);
        }
    }

    #[test]
    fn one_sample_is_the_pixel_center() {
        assert_eq!(sample_offset(3, 4, 0, 1, strata(1)), (0.5, 0.5));
    }

    #[test]
    fn samples_are_deterministic_per_pixel_and_index() {
        let grid = strata(16);
        for index in 0..16 {
            assert_eq!(
                sample_offset(10, 20, index, 16, grid),
                sample_offset(10, 20, index, 16, grid)
            );
        }
        assert_ne!(sample_offset(10, 20, 0, 16, grid), sample_offset(11, 20, 0, 16, grid));
        assert_ne!(sample_offset(10, 20, 0, 16, grid), sample_offset(10, 21, 0, 16, grid));
        assert_ne!(hash_pixel_sample(1, 2, 3), hash_pixel_sample(2, 1, 3));
    }

    #[test]
    fn each_stratum_holds_exactly_one_sample() {
        for samples in [4u32, 6, 9, 16, 7] {
            let grid = strata(samples);
            let (rows, columns) = grid;
            let mut seen = vec![0; samples as usize];
            for index in 0..samples {
                let (sx, sy) = sample_offset(5, 9, index, samples, grid);
                assert!((0.0..1.0).contains(&sx) && (0.0..1.0).contains(&sy));
                let cell = (sy * rows as f32) as u32 * columns + (sx * columns as f32) as u32;
                seen[cell as usize] += 1;
            }
            assert!(seen.iter().all(|&count| count == 1), "{samples}: {seen:?}");
        }
    }

    #[test]
    fn jitter_is_spread_over_the_cell() {
        // Over many pixels the jitter of sample 0 of 4 must cover its cell, not sit at one spot.
        let grid = strata(4);
        let offsets: Vec<(f32, f32)> = (0..1000).map(|x| sample_offset(x, 7, 0, 4, grid)).collect();
        let mean_x = offsets.iter().map(|o| o.0).sum::<f32>() / 1000.0;
        let mean_y = offsets.iter().map(|o| o.1).sum::<f32>() / 1000.0;
        assert!((mean_x - 0.25).abs() < 0.02, "{mean_x}");
        assert!((mean_y - 0.25).abs() < 0.02, "{mean_y}");
        assert!(offsets.iter().any(|o| o.0 < 0.05) && offsets.iter().any(|o| o.0 > 0.45));
    }
}
