//! PNG files, 8-bit RGB, set up in one place so a streamed render
//! ([`render_to`](crate::io::render_to)) and a whole film
//! ([`encode`](crate::io::encode), [`encode_rgb8`](crate::io::encode_rgb8))
//! write the same bytes. Compression is the
//! `png` crate's `Fast` (fdeflate): at 1920×1080 it encodes in ~8 ms where
//! zlib's default level took ~106 ms — a fifth of a typical render — for a
//! file about 1.4× larger.

use std::io::Write;

/// A PNG writer for a `width × height` RGB image, header written.
pub(crate) fn png_writer<W: Write>(out: W, width: u32, height: u32) -> std::io::Result<png::Writer<W>> {
    let mut encoder = png::Encoder::new(out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    encoder.write_header().map_err(std::io::Error::other)
}

/// Writes the 8-bit RGB picture `rgb` (`width × height`, row 0 first) to
/// `out` as a PNG.
pub(crate) fn encode_png(width: u32, height: u32, rgb: &[u8], out: &mut dyn Write) -> std::io::Result<()> {
    let mut writer = png_writer(out, width, height)?;
    let mut stream = writer.stream_writer().map_err(std::io::Error::other)?;
    stream.write_all(rgb)?;
    stream.finish().map_err(std::io::Error::other)?;
    writer.finish().map_err(std::io::Error::other)
}
