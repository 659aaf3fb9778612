//! The render result: a linear, unclamped f32 RGB buffer, and its conversion
//! to 8-bit RGB (clamp to [0, 1], scale by 255, round to nearest).

use glam::Vec3;

/// A rendered image: linear RGB, unclamped, row-major with row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Film {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height` pixels, row-major, row 0 at the top.
    pub pixels: Vec<Vec3>,
}

impl Film {
    /// A black film of the given size.
    pub fn new(width: u32, height: u32) -> Film {
        Film {
            width,
            height,
            pixels: vec![Vec3::ZERO; width as usize * height as usize],
        }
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
        }
    }

    /// The pixel at column `x`, row `y` (row 0 at the top); panics when out of range.
    pub fn pixel(&self, x: u32, y: u32) -> Vec3 {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Interleaved 8-bit RGB bytes, row-major: each channel clamped to
    /// [0, 1], times 255, rounded to nearest (NaN becomes 0).
    pub fn to_rgb8(&self) -> Vec<u8> {
        self.pixels
            .iter()
            .flat_map(|pixel| pixel.to_array())
            .map(channel_to_u8)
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
    fn rgb8_is_row_major_interleaved() {
        let mut film = Film::new(2, 1);
        film.pixels[0] = Vec3::new(1.0, 0.0, 0.0);
        film.pixels[1] = Vec3::new(0.0, 0.0, 1.0);
        assert_eq!(film.to_rgb8(), vec![255, 0, 0, 0, 0, 255]);
        assert_eq!(film.pixel(1, 0), Vec3::new(0.0, 0.0, 1.0));
    }
}
