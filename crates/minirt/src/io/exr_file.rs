//! OpenEXR output through the `exr` crate: one layer, linear f32 R, G, B,
//! unclamped, in the crate's default encoding (RLE, 64×64 tiles) but with
//! the tiles in increasing order: they are compressed on several threads,
//! and in the default "unspecified" order each is written as soon as it is
//! done, so the same film gave different files. The encoder needs a
//! seekable writer, so the file is built in memory and then copied to the
//! caller's writer.

use crate::render::Film;
use exr::meta::attribute::LineOrder;
use exr::prelude::{Encoding, Image, SpecificChannels, Vec2, WritableImage};
use std::io::{Cursor, Write};

/// Writes `film` as an OpenEXR file with f32 RGB channels.
pub fn encode_exr(film: &Film, out: &mut dyn Write) -> std::io::Result<()> {
    let width = film.width as usize;
    let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
        let pixel = film.pixels[y * width + x];
        (pixel.x, pixel.y, pixel.z)
    });
    let encoding = Encoding {
        line_order: LineOrder::Increasing,
        ..Encoding::FAST_LOSSLESS
    };
    let image = Image::from_encoded_channels((width, film.height as usize), encoding, channels);
    let mut buffer = Cursor::new(Vec::new());
    image.write().to_buffered(&mut buffer).map_err(std::io::Error::other)?;
    out.write_all(buffer.get_ref())?;
    out.flush()
}
