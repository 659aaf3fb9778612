//! The file names of an orbit's frames: an output name with one printf-style
//! frame number in it (`out_%04d.png` → `out_0000.png`, `out_0001.png`, …;
//! `%d` without padding). The number is the 0-based frame index.

use std::path::{Path, PathBuf};

/// An output name with a frame number pattern in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FramePattern {
    /// Text before the `%…d`.
    before: String,
    /// Text after it.
    after: String,
    /// Digits the number is padded to with zeros (0: none).
    width: usize,
}

/// The widest padding accepted (`%09d`); more is a typo.
const MAX_WIDTH: usize = 9;

impl FramePattern {
    /// The pattern in `name`: `Ok(None)` when it has no `%`, an error when its
    /// `%`s are not exactly one `%d`, `%Nd` or `%0Nd` (N at most 9).
    pub fn find(name: &Path) -> Result<Option<FramePattern>, String> {
        let text = name.to_string_lossy();
        let Some(start) = text.find('%') else {
            return Ok(None);
        };
        let rest = &text[start + 1..];
        let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
        let bad = || {
            format!("the output name {text} needs one frame number, %d or %04d (frame 7 → 7 or 0007), and no other `%`")
        };
        if rest.as_bytes().get(digits) != Some(&b'd') {
            return Err(bad());
        }
        let width = if digits == 0 {
            0
        } else {
            rest[..digits].parse::<usize>().map_err(|_| bad())?
        };
        let after = &rest[digits + 1..];
        if width > MAX_WIDTH || after.contains('%') {
            return Err(bad());
        }
        Ok(Some(FramePattern {
            before: text[..start].to_string(),
            after: after.to_string(),
            width,
        }))
    }

    /// The name of frame `index`.
    pub fn name(&self, index: u32) -> PathBuf {
        PathBuf::from(format!(
            "{}{index:0width$}{}",
            self.before,
            self.after,
            width = self.width
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pattern(name: &str) -> Result<Option<FramePattern>, String> {
        FramePattern::find(Path::new(name))
    }

    #[test]
    fn padded_and_plain_numbers() {
        let padded = pattern("renders/out_%04d.png").unwrap().expect("a pattern");
        assert_eq!(padded.name(7), PathBuf::from("renders/out_0007.png"));
        assert_eq!(padded.name(12345), PathBuf::from("renders/out_12345.png"));
        let plain = pattern("f%d.ppm").unwrap().expect("a pattern");
        assert_eq!(plain.name(0), PathBuf::from("f0.ppm"));
        assert_eq!(
            pattern("%3d.png").unwrap().expect("a pattern").name(5),
            PathBuf::from("005.png")
        );
    }

    #[test]
    fn a_name_without_percent_has_no_pattern() {
        assert_eq!(pattern("out.png"), Ok(None));
    }

    #[test]
    fn other_percent_signs_are_refused() {
        for name in ["out_%s.png", "out_%04.png", "a%d_%d.png", "100%.png", "out_%010d.png"] {
            let error = pattern(name).expect_err(name);
            assert!(error.contains("%04d"), "{error}");
        }
    }
}
