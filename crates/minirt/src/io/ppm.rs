//! Binary PPM (`P6`): a text header `P6\n<width> <height>\n255\n` followed by
//! the 8-bit RGB bytes, row 0 first.

use crate::render::Film;
use std::io::Write;

/// Writes `film` as a binary PPM.
pub fn encode_ppm(film: &Film, out: &mut dyn Write) -> std::io::Result<()> {
    write!(out, "P6\n{} {}\n255\n", film.width, film.height)?;
    out.write_all(&film.to_rgb8())?;
    out.flush()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn header_then_bytes() {
        let mut film = Film::new(2, 1);
        film.pixels[1] = Vec3::new(1.0, 0.5, 0.0);
        let mut bytes = Vec::new();
        encode_ppm(&film, &mut bytes).unwrap();
        let mut expected = b"P6\n2 1\n255\n".to_vec();
        expected.extend_from_slice(&[0, 0, 0, 255, 128, 0]);
        assert_eq!(bytes, expected);
    }
}
