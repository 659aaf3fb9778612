//! The render result: a linear, unclamped f32 RGB buffer, and its conversion
//! to 8-bit RGB (clamp to [0, 1], encode — as they are in classic mode,
//! sRGB in path mode — scale by 255, round to nearest).

use crate::maths;
use glam::Vec3;

/// How a film's linear values become 8-bit ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Encoding {
    /// As they are: value × 255 (classic mode, as miniRT does).
    #[default]
    Linear,
    /// The sRGB transfer function of IEC 61966-2-1 (path mode).
    Srgb,
}

impl Encoding {
    /// One linear channel value to a byte: clamp to [0, 1], encode, ×255,
    /// round to nearest (NaN becomes 0).
    pub fn to_u8(self, value: f32) -> u8 {
        match self {
            Encoding::Linear => channel_to_u8(value),
            Encoding::Srgb => channel_to_u8(srgb_encode(value)),
        }
    }
}

/// The sRGB encoding of a linear value in [0, 1] (values outside are
/// clamped; NaN stays NaN): 12.92·x below 0.0031308, else
/// 1.055·x^(1/2.4) − 0.055. `powf` is [`maths::powf`], so every target
/// gives the same bytes.
pub fn srgb_encode(value: f32) -> f32 {
    if value.is_nan() {
        return value;
    }
    let x = value.clamp(0.0, 1.0);
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * maths::powf(x, 1.0 / 2.4) - 0.055
    }
}

/// A rendered image: linear RGB, unclamped, row-major with row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Film {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height` pixels, row-major, row 0 at the top.
    pub pixels: Vec<Vec3>,
    /// How [`Film::to_rgb8`] turns them into bytes.
    pub encoding: Encoding,
}

impl Film {
    /// A black film of the given size, linear encoding.
    pub fn new(width: u32, height: u32) -> Film {
        Film {
            width,
            height,
            pixels: vec![Vec3::ZERO; width as usize * height as usize],
            encoding: Encoding::Linear,
        }
    }

    /// This film, turned into bytes by `encoding`.
    pub fn encoded(mut self, encoding: Encoding) -> Film {
        self.encoding = encoding;
        self
    }

    /// The picture of running sums (row-major, `width × height`): each
    /// pixel is its sum of `samples` samples divided by `samples` (at least
    /// 1). Every scheduler (tiles, the progressive passes, the browser's
    /// workers) turns sums into pixels here, so they give the same bytes.
    pub fn from_sums(width: u32, height: u32, sums: &[Vec3], samples: u32) -> Film {
        Film {
            width,
            height,
            pixels: sums.iter().map(|&sum| average(sum, samples)).collect(),
            encoding: Encoding::Linear,
        }
    }

    /// The pixel at column `x`, row `y` (row 0 at the top); panics when out of range.
    pub fn pixel(&self, x: u32, y: u32) -> Vec3 {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Interleaved 8-bit RGB bytes, row-major: each channel clamped to
    /// [0, 1], encoded by [`Film::encoding`], times 255, rounded to nearest
    /// (NaN becomes 0).
    pub fn to_rgb8(&self) -> Vec<u8> {
        let encoding = self.encoding;
        self.pixels
            .iter()
            .flat_map(|pixel| pixel.to_array())
            .map(|value| encoding.to_u8(value))
            .collect()
    }
}

/// A pixel's color from the sum of its `samples` samples (at least 1).
pub fn average(sum: Vec3, samples: u32) -> Vec3 {
    sum / samples.max(1) as f32
}

/// One linear channel value to a byte: clamp to [0, 1], ×255, round to nearest.
pub fn channel_to_u8(value: f32) -> u8 {
    if value.is_nan() {
        return 0;
    }
    (value.clamp(0.0, 1.0) * 255.0).round() as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_clamp_and_round() {
        assert_eq!(channel_to_u8(-0.5), 0);
        assert_eq!(channel_to_u8(0.0), 0);
        assert_eq!(channel_to_u8(1.0), 255);
        assert_eq!(channel_to_u8(7.0), 255);
        assert_eq!(channel_to_u8(0.5), 128);
        assert_eq!(channel_to_u8(0.4 / 255.0), 0);
        assert_eq!(channel_to_u8(0.6 / 255.0), 1);
        assert_eq!(channel_to_u8(f32::NAN), 0);
    }

    #[test]
    fn srgb_follows_the_standard_s_two_pieces() {
        assert_eq!(Encoding::Srgb.to_u8(0.0), 0);
        assert_eq!(Encoding::Srgb.to_u8(1.0), 255);
        assert_eq!(Encoding::Srgb.to_u8(2.0), 255);
        assert_eq!(Encoding::Srgb.to_u8(f32::NAN), 0);
        // Linear 0.5 is sRGB 0.7354 → 188; 0.2159 is sRGB 128/255; 0.002 is 12.92 · 0.002 → 7.
        assert_eq!(Encoding::Srgb.to_u8(0.5), 188);
        assert_eq!(Encoding::Srgb.to_u8(0.215_861), 128);
        assert_eq!(Encoding::Srgb.to_u8(0.214_041), 127);
        assert_eq!(Encoding::Srgb.to_u8(0.002), 7);
        // Every byte is reached, in order.
        let bytes: Vec<u8> = (0..=4096).map(|i| Encoding::Srgb.to_u8(i as f32 / 4096.0)).collect();
        assert!(bytes.windows(2).all(|pair| pair[0] <= pair[1]));
        let mut seen = [false; 256];
        for byte in (0..=65536).map(|i| Encoding::Srgb.to_u8(i as f32 / 65536.0)) {
            seen[byte as usize] = true;
        }
        assert!(seen.iter().all(|&s| s));
    }

    #[test]
    fn rgb8_is_row_major_interleaved() {
        let mut film = Film::new(2, 1);
        film.pixels[0] = Vec3::new(1.0, 0.0, 0.0);
        film.pixels[1] = Vec3::new(0.0, 0.0, 1.0);
        assert_eq!(film.to_rgb8(), vec![255, 0, 0, 0, 0, 255]);
        assert_eq!(film.pixel(1, 0), Vec3::new(0.0, 0.0, 1.0));
    }
}
