//! Binary PPM (`P6`): a text header `P6\n<width> <height>\n255\n` followed by
//! the 8-bit RGB bytes, row 0 first.

use std::io::Write;

/// Writes the 8-bit RGB picture `rgb` (`width × height`, row 0 first) as a
/// binary PPM.
pub fn encode_ppm(width: u32, height: u32, rgb: &[u8], out: &mut dyn Write) -> std::io::Result<()> {
    write!(out, "P6\n{width} {height}\n255\n")?;
    out.write_all(rgb)?;
    out.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_then_bytes() {
        let mut bytes = Vec::new();
        encode_ppm(2, 1, &[0, 0, 0, 255, 128, 0], &mut bytes).unwrap();
        let mut expected = b"P6\n2 1\n255\n".to_vec();
        expected.extend_from_slice(&[0, 0, 0, 255, 128, 0]);
        assert_eq!(bytes, expected);
    }
}
