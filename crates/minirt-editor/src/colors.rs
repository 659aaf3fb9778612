//! Colors: every well-formed RGB field of the file (for swatches), and the
//! text a color picker writes back (`r,g,b`, whole numbers 0..=255).

use crate::analysis::{Analysis, Role};
use minirt::format::elements::FieldKind;
use minirt::format::fields;
use std::ops::Range;

/// One RGB field.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColorSite {
    /// Its bytes.
    pub range: Range<usize>,
    /// Its value as the parser reads it.
    pub rgb: [u8; 3],
}

/// The most colors reported for one file (editors show a few hundred swatches at most).
pub const MAX_COLORS: usize = 10_000;

/// The well-formed colors of the analysed text, in order.
pub fn colors(analysis: &Analysis) -> Vec<ColorSite> {
    let mut found = Vec::new();
    for line in analysis.lines() {
        for token in line.fields() {
            let Role::Field { doc, .. } = token.role else { continue };
            if doc.kind != FieldKind::Color {
                continue;
            }
            if let Ok(read) = fields::color(analysis.slice(&token.range)) {
                found.push(ColorSite {
                    range: token.range.clone(),
                    rgb: read.0,
                });
                if found.len() == MAX_COLORS {
                    return found;
                }
            }
        }
    }
    found
}

/// The field text of a color given as red, green and blue in [0, 1] (a
/// color picker's): each scaled to 0..=255 and rounded.
pub fn presentation(red: f64, green: f64, blue: f64) -> String {
    let channel = |value: f64| {
        if value.is_nan() {
            0
        } else {
            (value.clamp(0.0, 1.0) * 255.0).round() as u8
        }
    };
    format!("{},{},{}", channel(red), channel(green), channel(blue))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_readable_color_field_is_found() {
        let text = "A 0.2 255,255,255\nsp 0,0,0 1 255,0,0\nTC t 1,2,3 4,5,6 1\nL 0,0,0 1 300,0,0\nsp 255,255,255 1 x\n";
        let found = colors(&Analysis::new(text));
        let texts: Vec<&str> = found.iter().map(|c| &text[c.range.clone()]).collect();
        assert_eq!(
            texts,
            ["255,255,255", "255,0,0", "1,2,3", "4,5,6"],
            "not a center, not 300"
        );
        assert_eq!(found[1].rgb, [255, 0, 0]);
    }

    #[test]
    fn a_picked_color_is_written_as_whole_numbers() {
        assert_eq!(presentation(1.0, 0.5, 0.0), "255,128,0");
        assert_eq!(presentation(-1.0, 2.0, f64::NAN), "0,255,0");
    }
}
