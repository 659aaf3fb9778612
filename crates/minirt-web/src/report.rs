//! What checking or loading a scene answers, serialised as JSON for the
//! page: every diagnostic with its line, column and message as the library
//! gives them, plus the offsets an editor needs (CodeMirror counts UTF-16
//! code units, the library's spans count bytes), and, for a good scene, its
//! picture size, samples and camera.

use minirt::diagnostic::render as render_diagnostics;
use minirt::render::RenderSettings;
use minirt::scene::Camera;
use minirt::{Diagnostic, RenderOptions, Severity, Span};
use serde::Serialize;

/// The answer to `check` and `load`.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// True when the scene has no error (it may have warnings).
    pub ok: bool,
    /// The errors and warnings listed, in file order.
    pub diagnostics: Vec<Marker>,
    /// How many more errors and warnings were found but not listed.
    pub omitted: usize,
    /// The listing as `minirt check` prints it (no colors).
    pub text: String,
    /// The scene, when it has no error.
    pub scene: Option<Summary>,
}

/// One diagnostic, placed in the text.
#[derive(Debug, Clone, Serialize)]
pub struct Marker {
    /// `"error"` or `"warning"`.
    pub severity: &'static str,
    /// The library's `DiagnosticKind`, by name.
    pub kind: String,
    /// 1-based line, or 0 for a problem of the whole file.
    pub line: u32,
    /// 1-based column in characters, or 0.
    pub column: u32,
    /// Start, in UTF-16 code units from the start of the text.
    pub from: usize,
    /// End, in UTF-16 code units (equal to `from` for a point).
    pub to: usize,
    /// What is wrong.
    pub message: String,
    /// A likely fix.
    pub help: Option<String>,
    /// Remarks pointing elsewhere, each placed like the diagnostic.
    pub notes: Vec<NoteMarker>,
}

/// A note of a [`Marker`].
#[derive(Debug, Clone, Serialize)]
pub struct NoteMarker {
    /// 1-based line, or 0.
    pub line: u32,
    /// 1-based column, or 0.
    pub column: u32,
    /// Start in UTF-16 code units.
    pub from: usize,
    /// End in UTF-16 code units.
    pub to: usize,
    /// What it says.
    pub message: String,
}

/// A good scene, as the page needs it.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Picture width (`R`, or 1200).
    pub width: u32,
    /// Picture height (`R`, or 800).
    pub height: u32,
    /// Samples per pixel of the converged picture.
    pub samples: u32,
    /// Mirror bounces (classic mode), scattering events (path mode).
    pub bounces: u32,
    /// The mode the scene asks for: `"path"` with a `PT` line, else `"classic"`.
    pub mode: &'static str,
    /// The camera rendered.
    pub camera: CameraSummary,
}

/// A camera's fields as written on its line (the optional ones `null` when absent).
#[derive(Debug, Clone, Serialize)]
pub struct CameraSummary {
    /// Eye position.
    pub position: [f64; 3],
    /// Unit viewing direction.
    pub direction: [f64; 3],
    /// Horizontal field of view in degrees.
    pub fov: f64,
    /// Samples, if the line gave them.
    pub samples: Option<u32>,
    /// Bounces, if the line gave them.
    pub bounces: Option<u32>,
    /// Threads, if the line gave them.
    pub threads: Option<u32>,
    /// The camera line's number.
    pub line: u32,
}

impl Report {
    /// The report on `diagnostics` of `text` (named `file` in the listing),
    /// with the scene's summary when it loaded.
    pub fn new(file: &str, text: &str, diagnostics: &[Diagnostic], omitted: usize, scene: Option<Summary>) -> Report {
        let offsets = Utf16Offsets::new(text);
        let mut listing = render_diagnostics(file, text, diagnostics, RenderOptions::default());
        if omitted > 0 {
            listing.push_str(&format!("... and {omitted} more\n"));
        }
        Report {
            ok: scene.is_some() && !diagnostics.iter().any(Diagnostic::is_error),
            diagnostics: diagnostics.iter().map(|d| marker(d, &offsets)).collect(),
            omitted,
            text: listing,
            scene,
        }
    }

    /// The report as JSON bytes.
    pub fn to_json(&self) -> Vec<u8> {
        // Serialising plain strings and numbers cannot fail; an empty answer
        // would make the page say the module gave no report.
        serde_json::to_vec(self).unwrap_or_default()
    }
}

impl Summary {
    /// The summary of a scene rendered with `settings` through `camera`.
    pub fn new(settings: &RenderSettings, camera: &Camera) -> Summary {
        Summary {
            width: settings.width,
            height: settings.height,
            samples: settings.samples_per_pixel(),
            bounces: settings.bounces,
            mode: settings.mode.name(),
            camera: CameraSummary {
                position: camera.position.to_array(),
                direction: camera.direction.to_array(),
                fov: camera.fov_degrees,
                samples: camera.samples,
                bounces: camera.bounces,
                threads: camera.threads,
                line: camera.span.line,
            },
        }
    }
}

fn marker(diagnostic: &Diagnostic, offsets: &Utf16Offsets<'_>) -> Marker {
    // A problem inside a model file is marked at the `mesh` line that reads
    // it (its first note), its message saying where in the model it is.
    let (span, message) = match (&diagnostic.file, diagnostic.span) {
        (Some(other), Some(at)) => (
            diagnostic.notes.first().and_then(|note| note.span),
            format!("{}:{}:{}: {}", other.name, at.line, at.column, diagnostic.message),
        ),
        (Some(other), None) => (
            diagnostic.notes.first().and_then(|note| note.span),
            format!("{}: {}", other.name, diagnostic.message),
        ),
        (None, span) => (span, diagnostic.message.clone()),
    };
    let (line, column, from, to) = place(span, offsets);
    Marker {
        severity: match diagnostic.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        },
        kind: format!("{:?}", diagnostic.kind),
        line,
        column,
        from,
        to,
        message,
        help: diagnostic.help.clone(),
        notes: diagnostic
            .notes
            .iter()
            .map(|note| {
                let (line, column, from, to) = place(note.span, offsets);
                NoteMarker {
                    line,
                    column,
                    from,
                    to,
                    message: note.message.clone(),
                }
            })
            .collect(),
    }
}

/// Line, column and UTF-16 range of `span` (zeros for none).
fn place(span: Option<Span>, offsets: &Utf16Offsets<'_>) -> (u32, u32, usize, usize) {
    let Some(span) = span else {
        return (0, 0, 0, 0);
    };
    let bytes = span.byte_range().unwrap_or_else(|| offsets.bytes_of(span));
    (
        span.line,
        span.column,
        offsets.utf16(bytes.start),
        offsets.utf16(bytes.end),
    )
}

/// Converts places in a text between bytes, lines and columns, and UTF-16 offsets.
struct Utf16Offsets<'a> {
    text: &'a str,
}

impl<'a> Utf16Offsets<'a> {
    fn new(text: &'a str) -> Self {
        Utf16Offsets { text }
    }

    /// The UTF-16 offset of byte `byte` (cut to the text and to a character boundary).
    fn utf16(&self, byte: usize) -> usize {
        let mut end = byte.min(self.text.len());
        while !self.text.is_char_boundary(end) {
            end -= 1;
        }
        self.text[..end].encode_utf16().count()
    }

    /// The bytes of a span known by line and columns only.
    fn bytes_of(&self, span: Span) -> std::ops::Range<usize> {
        let line_start = self
            .text
            .split_inclusive('\n')
            .take(span.line.saturating_sub(1) as usize)
            .map(str::len)
            .sum::<usize>();
        let line = self.text[line_start..].split('\n').next().unwrap_or("");
        let byte_at = |column: u32| {
            line.char_indices()
                .nth(column.saturating_sub(1) as usize)
                .map_or(line.len(), |(index, _)| index)
        };
        let start = byte_at(span.column);
        let end = byte_at(span.column.saturating_add(span.len)).max(start);
        line_start + start..line_start + end
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf16_offsets_count_code_units() {
        let offsets = Utf16Offsets::new("é😀x");
        assert_eq!(offsets.utf16(0), 0);
        assert_eq!(offsets.utf16(2), 1);
        assert_eq!(offsets.utf16(6), 3);
        assert_eq!(offsets.utf16(7), 4);
        assert_eq!(offsets.utf16(99), 4);
        // Inside a character: the start of that character.
        assert_eq!(offsets.utf16(3), 1);
    }

    #[test]
    fn a_model_error_is_marked_at_the_mesh_line_saying_where_in_the_model() {
        use minirt::diagnostic::OtherFile;
        use minirt::DiagnosticKind;
        let text = "A 1\nmesh bad.obj 0,0,0 0,1,0 1 9,9,9\n";
        let diagnostic = Diagnostic::error(DiagnosticKind::MalformedModel, Some(Span::new(40, 3, 1)), "bad index")
            .in_file(OtherFile {
                name: "bad.obj".into(),
                line_text: "f 1 2 x".into(),
            })
            .with_note(Some(Span::new(2, 1, 4)), "in the model read by this `mesh` line");
        let marker = marker(&diagnostic, &Utf16Offsets::new(text));
        assert_eq!((marker.line, marker.column, marker.from, marker.to), (2, 1, 4, 8));
        assert_eq!(marker.message, "bad.obj:40:3: bad index");
    }

    #[test]
    fn spans_without_bytes_are_found_by_line_and_column() {
        let offsets = Utf16Offsets::new("A 1\nsp é,0 2\n");
        assert_eq!(offsets.bytes_of(Span::new(2, 4, 3)), 7..11);
        assert_eq!(offsets.bytes_of(Span::new(2, 40, 3)), 13..13);
    }
}
