//! Encoding rendered films to files: PNG, binary PPM (P6) and OpenEXR, and
//! animated GIFs ([`GifWriter`]). PNG and PPM hold the clamped 8-bit image
//! ([`Film::to_rgb8`]), also written from those bytes alone
//! ([`encode_rgb8`]); EXR holds the linear, unclamped f32 RGB values.

#[cfg(feature = "exr")]
mod exr_file;
mod gif_file;
#[cfg(feature = "output-files")]
mod output_file;
mod png_file;
mod ppm;
mod streaming;

pub use gif_file::{frame_delay, GifWriter};
#[cfg(feature = "output-files")]
pub use output_file::{OutputFile, OutputFileError, OutputStep};
pub use streaming::{render_to, RenderToError};

use crate::render::Film;
use std::io::Write;
use std::path::Path;

/// The image file formats [`encode`] writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ImageFormat {
    /// PNG, 8-bit RGB.
    Png,
    /// Binary PPM (`P6`), 8-bit RGB.
    Ppm,
    /// OpenEXR, linear f32 RGB.
    Exr,
}

impl ImageFormat {
    /// The format named by `path`'s extension (`.png`, `.ppm`, `.exr`, any
    /// letter case), or `None` for anything else.
    pub fn from_path(path: &Path) -> Option<ImageFormat> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "png" => Some(ImageFormat::Png),
            "ppm" => Some(ImageFormat::Ppm),
            "exr" => Some(ImageFormat::Exr),
            _ => None,
        }
    }

    /// The usual file extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            ImageFormat::Png => "png",
            ImageFormat::Ppm => "ppm",
            ImageFormat::Exr => "exr",
        }
    }
}

/// Writes `film` to `out` in `format`.
pub fn encode(film: &Film, format: ImageFormat, out: &mut dyn Write) -> std::io::Result<()> {
    match format {
        ImageFormat::Png | ImageFormat::Ppm => encode_rgb8(film.width, film.height, &film.to_rgb8(), format, out),
        #[cfg(feature = "exr")]
        ImageFormat::Exr => exr_file::encode_exr(film, out),
        #[cfg(not(feature = "exr"))]
        ImageFormat::Exr => {
            let _ = (film, out);
            Err(std::io::Error::new(
                std::io::ErrorKind::Unsupported,
                "this build of minirt has no OpenEXR support (the `exr` feature); write .png or .ppm",
            ))
        }
    }
}

/// Writes the 8-bit RGB picture `rgb` — `width × height` pixels of three
/// bytes, row 0 at the top, as [`Film::to_rgb8`] gives them — to `out` as
/// a PNG or a PPM: the bytes [`encode`] writes for a film with those bytes.
/// An EXR holds linear floats, not bytes: asking for one, or giving `rgb`
/// of another length, is an [`std::io::ErrorKind::InvalidInput`] error.
pub fn encode_rgb8(
    width: u32,
    height: u32,
    rgb: &[u8],
    format: ImageFormat,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let invalid = |message: String| std::io::Error::new(std::io::ErrorKind::InvalidInput, message);
    let expected = width as usize * height as usize * 3;
    if rgb.len() != expected {
        return Err(invalid(format!(
            "a {width}×{height} picture has {expected} bytes, got {}",
            rgb.len()
        )));
    }
    match format {
        ImageFormat::Png => png_file::encode_png(width, height, rgb, out),
        ImageFormat::Ppm => ppm::encode_ppm(width, height, rgb, out),
        ImageFormat::Exr => Err(invalid(
            "an EXR file holds linear float values, not 8-bit ones: encode the film".to_string(),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn film() -> Film {
        let mut film = Film::new(3, 2);
        film.pixels[0] = Vec3::new(1.0, 0.0, 0.0);
        film.pixels[4] = Vec3::new(0.25, 0.5, 2.0);
        film
    }

    #[test]
    fn formats_from_extensions() {
        assert_eq!(ImageFormat::from_path(Path::new("a/b.png")), Some(ImageFormat::Png));
        assert_eq!(ImageFormat::from_path(Path::new("b.PPM")), Some(ImageFormat::Ppm));
        assert_eq!(ImageFormat::from_path(Path::new("b.Exr")), Some(ImageFormat::Exr));
        assert_eq!(ImageFormat::from_path(Path::new("b.jpg")), None);
        assert_eq!(ImageFormat::from_path(Path::new("png")), None);
    }

    #[test]
    fn png_round_trips_through_the_decoder() {
        let film = film();
        let mut bytes = Vec::new();
        encode(&film, ImageFormat::Png, &mut bytes).unwrap();
        let decoded = image::load_from_memory(&bytes).unwrap().to_rgb8();
        assert_eq!((decoded.width(), decoded.height()), (3, 2));
        assert_eq!(decoded.into_raw(), film.to_rgb8());
    }

    #[test]
    fn bytes_alone_encode_as_their_film_does() {
        let film = film();
        for format in [ImageFormat::Png, ImageFormat::Ppm] {
            let (mut from_film, mut from_bytes) = (Vec::new(), Vec::new());
            encode(&film, format, &mut from_film).unwrap();
            encode_rgb8(3, 2, &film.to_rgb8(), format, &mut from_bytes).unwrap();
            assert_eq!(from_film, from_bytes, "{format:?}");
        }
        let refused = |width, bytes: &[u8], format| encode_rgb8(width, 2, bytes, format, &mut Vec::new()).is_err();
        assert!(refused(3, &film.to_rgb8(), ImageFormat::Exr));
        assert!(refused(4, &film.to_rgb8(), ImageFormat::Png));
    }

    #[test]
    #[cfg(feature = "exr")]
    fn the_same_film_always_makes_the_same_exr_file() {
        // Enough 64×64 tiles, of uneven content, for the threads that
        // compress them to finish in varying order.
        let mut film = Film::new(640, 384);
        for (index, pixel) in film.pixels.iter_mut().enumerate() {
            let noise = (index as u32).wrapping_mul(2_654_435_761) >> 8;
            *pixel = if (index / 640) % 128 < 64 {
                Vec3::splat(0.5)
            } else {
                Vec3::new(noise as f32 / 16_777_216.0, (index % 640) as f32, 1.0)
            };
        }
        let encoded = || {
            let mut bytes = Vec::new();
            encode(&film, ImageFormat::Exr, &mut bytes).unwrap();
            bytes
        };
        let first = encoded();
        for _ in 0..8 {
            assert!(encoded() == first, "two EXR files of one film differ");
        }
    }

    #[test]
    #[cfg(feature = "exr")]
    fn exr_keeps_linear_unclamped_values() {
        let film = film();
        let mut bytes = Vec::new();
        encode(&film, ImageFormat::Exr, &mut bytes).unwrap();
        use exr::prelude::{ReadChannels, ReadLayers};
        type Rows = Vec<Vec<(f32, f32, f32)>>;
        let decoded = exr::prelude::read()
            .no_deep_data()
            .largest_resolution_level()
            .rgb_channels(
                |resolution, _| -> Rows { vec![vec![(0.0, 0.0, 0.0); resolution.width()]; resolution.height()] },
                |rows: &mut Rows, position, (r, g, b): (f32, f32, f32)| rows[position.y()][position.x()] = (r, g, b),
            )
            .first_valid_layer()
            .all_attributes()
            .from_buffered(std::io::Cursor::new(bytes))
            .unwrap();
        let rows = &decoded.layer_data.channel_data.pixels;
        assert_eq!((rows[0].len(), rows.len()), (3, 2));
        assert_eq!(rows[0][0], (1.0, 0.0, 0.0));
        assert_eq!(rows[1][1], (0.25, 0.5, 2.0));
        assert_eq!(rows[1][2], (0.0, 0.0, 0.0));
    }
}
