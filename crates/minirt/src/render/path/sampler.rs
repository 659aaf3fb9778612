//! The path mode's sampler: every random number is a pure function of
//! (pixel, sample index, dimension), so a pixel is the same whatever
//! thread, tile, front end or sample range renders it (docs/format.md, "Path mode").
//!
//! The sequence is the first two dimensions of Sobol's, padded: each
//! request (`get_1d`, `get_2d`) is its own "dimension", a 2-D Sobol point
//! whose sample index is shuffled, and whose coordinates are scrambled, by
//! a nested uniform (Owen) scramble seeded by a hash of the pixel and the
//! dimension (Burley, "Practical Hash-based Owen Scrambling", JCGT 2020;
//! pbrt-v4's `PaddedSobolSampler`). Within one dimension the samples of a
//! pixel are a (0, 2)-sequence in base 2 — every power-of-two prefix is
//! stratified in every elementary interval — and different dimensions and
//! pixels are decorrelated by their seeds.

/// The directions of Sobol's second dimension (polynomial x + 1, all
/// initial numbers 1): v₁ = 2³¹, vₖ = vₖ₋₁ ⊕ (vₖ₋₁ ≫ 1). (The first
/// dimension's are 2³¹⁻ᵏ: the bit-reversed index.)
const SECOND_DIMENSION: [u32; 32] = second_dimension_directions();

const fn second_dimension_directions() -> [u32; 32] {
    let mut directions = [0u32; 32];
    directions[0] = 1 << 31;
    let mut k = 1;
    while k < 32 {
        directions[k] = directions[k - 1] ^ (directions[k - 1] >> 1);
        k += 1;
    }
    directions
}

/// The second dimension bit-reversed, a byte of the index at a time:
/// `REVERSED_SECOND[b][v]` is the XOR of the reversed directions of the
/// set bits of `v` placed as byte `b` of the index (so a point is four
/// lookups rather than 32 steps).
static REVERSED_SECOND: [[u32; 256]; 4] = reversed_second_tables();

const fn reversed_second_tables() -> [[u32; 256]; 4] {
    let mut tables = [[0u32; 256]; 4];
    let mut byte = 0;
    while byte < 4 {
        let mut value = 0;
        while value < 256 {
            let mut bits = 0u32;
            let mut k = 0;
            while k < 8 {
                if value & (1 << k) != 0 {
                    bits ^= SECOND_DIMENSION[byte * 8 + k].reverse_bits();
                }
                k += 1;
            }
            tables[byte][value] = bits;
            value += 1;
        }
        byte += 1;
    }
    tables
}

/// Point `index` of Sobol's second dimension, bit-reversed.
fn reversed_sobol_second(index: u32) -> u32 {
    let [b0, b1, b2, b3] = index.to_le_bytes();
    REVERSED_SECOND[0][b0 as usize]
        ^ REVERSED_SECOND[1][b1 as usize]
        ^ REVERSED_SECOND[2][b2 as usize]
        ^ REVERSED_SECOND[3][b3 as usize]
}

/// The random numbers of one sample of one pixel, drawn in order.
#[derive(Debug, Clone)]
pub struct PathSampler {
    /// The pixel's seed.
    pixel: u32,
    /// The sample index within the pixel.
    index: u32,
    /// The next dimension to hand out.
    dimension: u32,
}

impl PathSampler {
    /// The sampler of sample `index` of pixel (`x`, `y`), at its first dimension.
    pub fn new(x: u32, y: u32, index: u32) -> PathSampler {
        let packed = u64::from(x) | (u64::from(y) << 32);
        PathSampler {
            pixel: (mix64(packed ^ 0x5851_F42D_4C95_7F2D) >> 32) as u32,
            index,
            dimension: 0,
        }
    }

    /// The next number in [0, 1).
    pub fn get_1d(&mut self) -> f32 {
        let seed = self.next_seed();
        let shuffled = nested_uniform_scramble(self.index, seed);
        // The first dimension is the bit-reversed index, so its scramble
        // (reverse, permute, reverse) permutes `shuffled` itself.
        unit_float(laine_karras_permutation(shuffled, hash_combine(seed, 1)).reverse_bits())
    }

    /// The next point in [0, 1)².
    pub fn get_2d(&mut self) -> (f32, f32) {
        let seed = self.next_seed();
        let shuffled = nested_uniform_scramble(self.index, seed);
        let first = laine_karras_permutation(shuffled, hash_combine(seed, 1));
        let second = laine_karras_permutation(reversed_sobol_second(shuffled), hash_combine(seed, 2));
        (unit_float(first.reverse_bits()), unit_float(second.reverse_bits()))
    }

    /// The seed of the next dimension.
    fn next_seed(&mut self) -> u32 {
        let dimension = self.dimension;
        self.dimension = self.dimension.wrapping_add(1);
        (mix64((u64::from(self.pixel) << 32) | u64::from(dimension)) >> 32) as u32
    }
}

/// Point `index` of Sobol's second dimension, as 32 fraction bits, step
/// by step (the definition [`reversed_sobol_second`] is checked against).
#[cfg(test)]
fn sobol_second(index: u32) -> u32 {
    let mut bits = index;
    let mut value = 0u32;
    let mut k = 0;
    while bits != 0 {
        if bits & 1 != 0 {
            value ^= SECOND_DIMENSION[k];
        }
        bits >>= 1;
        k += 1;
    }
    value
}

/// A permutation of 32-bit values in which each bit depends only on the
/// bits below it (so, on bit-reversed values, on the bits above: a nested
/// uniform scramble), from Vegdahl's improvement of Laine and Karras' hash.
fn laine_karras_permutation(mut x: u32, seed: u32) -> u32 {
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(seed);
    x = x.wrapping_mul((seed >> 16) | 1);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^= x.wrapping_mul(0x53a2_2864);
    x
}

/// Owen's nested uniform scramble of the binary fraction `x` (bit 31 the
/// first digit), seeded by `seed`.
fn nested_uniform_scramble(x: u32, seed: u32) -> u32 {
    laine_karras_permutation(x.reverse_bits(), seed).reverse_bits()
}

/// Boost's `hash_combine`, a cheap way to derive a seed.
fn hash_combine(seed: u32, value: u32) -> u32 {
    seed ^ (value
        .wrapping_add(0x9e37_79b9)
        .wrapping_add(seed << 6)
        .wrapping_add(seed >> 2))
}

/// The SplitMix64 output function (a bijective scrambler).
fn mix64(value: u64) -> u64 {
    let mut z = value.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A float in [0, 1) from the top 24 bits of a binary fraction.
fn unit_float(bits: u32) -> f32 {
    (bits >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_give_the_second_dimension() {
        let mut state = 12345u32;
        for _ in 0..1000 {
            state = state.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
            assert_eq!(reversed_sobol_second(state), sobol_second(state).reverse_bits());
        }
    }

    #[test]
    fn the_second_dimension_starts_as_sobol_s_does() {
        assert_eq!(
            SECOND_DIMENSION[..5],
            [0x8000_0000, 0xc000_0000, 0xa000_0000, 0xf000_0000, 0x8800_0000]
        );
        // Points 0..4 of dimension 2: 0, 1/2, 3/4, 1/4.
        let points: Vec<u32> = (0..4).map(sobol_second).collect();
        assert_eq!(points, [0, 0x8000_0000, 0xc000_0000, 0x4000_0000]);
    }

    #[test]
    fn a_nested_scramble_is_a_permutation_that_keeps_elementary_intervals() {
        // On 2^k-aligned blocks of fractions it permutes the blocks: the
        // first k bits of the result depend only on the first k bits of x.
        let seed = 0x1234_5678;
        for k in [1u32, 3, 8] {
            let shift = 32 - k;
            for block in 0..(1u32 << k).min(64) {
                let x = block << shift;
                let expected = nested_uniform_scramble(x, seed) >> shift;
                for low in [1u32, 77, (1 << shift) - 1] {
                    assert_eq!(nested_uniform_scramble(x | low, seed) >> shift, expected);
                }
            }
        }
    }

    #[test]
    fn a_power_of_two_of_samples_is_stratified_in_each_dimension() {
        // 64 samples of one pixel: each of 64 intervals of [0, 1) holds one
        // first coordinate, one second coordinate, and each 8×8 cell of the
        // square holds one point (a (0, 6, 2)-net).
        let count = 64u32;
        let mut dimension_points = vec![Vec::new(); 3];
        for index in 0..count {
            let mut sampler = PathSampler::new(17, 5, index);
            dimension_points[0].push(sampler.get_2d());
            dimension_points[1].push(sampler.get_2d());
            let one = sampler.get_1d();
            dimension_points[2].push((one, one));
        }
        for (dimension, points) in dimension_points.iter().enumerate() {
            let mut xs = vec![0; 64];
            let mut ys = vec![0; 64];
            let mut cells = vec![0; 64];
            for &(x, y) in points {
                assert!((0.0..1.0).contains(&x) && (0.0..1.0).contains(&y));
                xs[(x * 64.0) as usize] += 1;
                ys[(y * 64.0) as usize] += 1;
                cells[(y * 8.0) as usize * 8 + (x * 8.0) as usize] += 1;
            }
            assert!(xs.iter().all(|&n| n == 1), "dimension {dimension}: {xs:?}");
            if dimension < 2 {
                assert!(ys.iter().all(|&n| n == 1), "dimension {dimension}");
                assert!(cells.iter().all(|&n| n == 1), "dimension {dimension}: {cells:?}");
            }
        }
    }

    #[test]
    fn values_depend_on_pixel_sample_and_dimension_only() {
        let draw = |x, y, index| {
            let mut sampler = PathSampler::new(x, y, index);
            [sampler.get_2d().0, sampler.get_2d().1, sampler.get_1d()]
        };
        assert_eq!(draw(3, 4, 9), draw(3, 4, 9));
        assert_ne!(draw(3, 4, 9), draw(4, 3, 9));
        assert_ne!(draw(3, 4, 9), draw(3, 4, 10));
        let first = draw(3, 4, 9);
        assert_ne!(first[0], first[2], "dimensions are not alike");
    }

    #[test]
    fn pixels_are_decorrelated() {
        // The first sample of many pixels covers [0, 1) evenly.
        let mut histogram = [0u32; 16];
        for x in 0..64 {
            for y in 0..64 {
                let (u, _) = PathSampler::new(x, y, 0).get_2d();
                histogram[(u * 16.0) as usize] += 1;
            }
        }
        // 4096 values in 16 bins: 256 expected each, binomial σ ≈ 15.5.
        assert!(histogram.iter().all(|&n| (190..=322).contains(&n)), "{histogram:?}");
    }
}
