//! Animated GIFs that loop forever, frame by frame from 8-bit RGB pictures
//! (`minirt render --orbit … -o turn.gif` and Python's `minirt.save`, the
//! same bytes). GIF holds at most 256 colors per frame: each frame gets its
//! own palette from the `gif` crate (`Frame::from_rgb_speed`: the frame's
//! exact colors when it has 256 or fewer, else a NeuQuant palette, without
//! dithering), so a frame is the PNG's picture with its colors rounded to
//! that palette.

use std::io::{Error, ErrorKind, Write};

/// NeuQuant's sampling step, 1 (best, slowest) to 30; 10 is the crate's
/// suggested balance (a 1200×800 frame in a fraction of a second).
const QUANTIZER_SPEED: i32 = 10;

/// The delay of frame `index` at `fps` frames per second, in hundredths of a
/// second (GIF's unit), rounded so that the delays add up to the right
/// total: 24 fps gives 4, 4, 5, 4, 4, 4, … (24 frames in 100 hundredths).
pub fn frame_delay(index: u32, fps: u32) -> u16 {
    let at = |frame: u32| (u64::from(frame) * 200 + u64::from(fps)) / (2 * u64::from(fps).max(1));
    u16::try_from(at(index + 1) - at(index)).unwrap_or(u16::MAX)
}

/// An animated GIF being written: [`GifWriter::new`], one
/// [`GifWriter::write_frame`] per frame, then [`GifWriter::finish`].
pub struct GifWriter<W: Write> {
    encoder: gif::Encoder<W>,
    width: u16,
    height: u16,
    fps: u32,
    frames: u32,
}

impl<W: Write> GifWriter<W> {
    /// Starts a looping GIF of `width × height` frames shown at `fps`
    /// frames per second (at least 1). A side above 65535 pixels (GIF's
    /// limit) is an [`ErrorKind::InvalidInput`] error.
    pub fn new(out: W, width: u32, height: u32, fps: u32) -> std::io::Result<GifWriter<W>> {
        let side = |pixels: u32| {
            u16::try_from(pixels)
                .map_err(|_| Error::new(ErrorKind::InvalidInput, "a GIF is at most 65535 pixels on a side"))
        };
        let (width, height) = (side(width)?, side(height)?);
        let mut encoder = gif::Encoder::new(out, width, height, &[]).map_err(Error::other)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(Error::other)?;
        Ok(GifWriter {
            encoder,
            width,
            height,
            fps: fps.max(1),
            frames: 0,
        })
    }

    /// Adds the next frame: `rgb` is the picture as 8-bit RGB, three bytes a
    /// pixel, row 0 at the top ([`Film::to_rgb8`](crate::render::Film::to_rgb8)).
    /// Its delay is [`frame_delay`] of its index.
    pub fn write_frame(&mut self, rgb: &[u8]) -> std::io::Result<()> {
        let expected = usize::from(self.width) * usize::from(self.height) * 3;
        if rgb.len() != expected {
            return Err(Error::new(
                ErrorKind::InvalidInput,
                format!(
                    "a {}×{} frame has {expected} bytes, got {}",
                    self.width,
                    self.height,
                    rgb.len()
                ),
            ));
        }
        let mut frame = gif::Frame::from_rgb_speed(self.width, self.height, rgb, QUANTIZER_SPEED);
        frame.delay = frame_delay(self.frames, self.fps);
        self.encoder.write_frame(&frame).map_err(Error::other)?;
        self.frames += 1;
        Ok(())
    }

    /// Ends the file and gives the writer back.
    pub fn finish(self) -> std::io::Result<W> {
        self.encoder.into_inner().map_err(Error::other)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_add_up_to_the_right_time() {
        let delays: Vec<u16> = (0..6).map(|index| frame_delay(index, 24)).collect();
        assert_eq!(delays, [4, 4, 5, 4, 4, 4]);
        let second: u32 = (0..24).map(|index| u32::from(frame_delay(index, 24))).sum();
        assert_eq!(second, 100);
        assert!((0..10).all(|index| frame_delay(index, 10) == 10));
        assert!((0..10).all(|index| frame_delay(index, 100) == 1));
    }

    #[test]
    fn frames_of_few_colors_decode_exactly_with_their_delays() {
        let red_then_blue: Vec<u8> = [[255, 0, 0], [0, 0, 255]].repeat(3).concat();
        let green: Vec<u8> = [0, 255, 0].repeat(6);
        let mut writer = GifWriter::new(Vec::new(), 3, 2, 24).unwrap();
        writer.write_frame(&red_then_blue).unwrap();
        writer.write_frame(&green).unwrap();
        assert!(writer.write_frame(&green[..3]).is_err());
        let bytes = writer.finish().unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(&bytes[..]).unwrap();
        let mut decoded = Vec::new();
        while let Some(frame) = decoder.read_next_frame().unwrap() {
            let rgb: Vec<u8> = frame.buffer.chunks(4).flat_map(|pixel| pixel[..3].to_vec()).collect();
            decoded.push((rgb, frame.delay));
        }
        assert_eq!(decoded, [(red_then_blue, 4), (green, 4)]);
        assert_eq!(decoder.repeat(), gif::Repeat::Infinite);
    }

    #[test]
    fn a_side_above_65535_is_refused() {
        let error = GifWriter::new(Vec::new(), 70_000, 2, 24).err().unwrap();
        assert_eq!(error.kind(), ErrorKind::InvalidInput);
        assert!(error.to_string().contains("65535"), "{error}");
    }
}
