//! Typed field readers: the rules of FORMAT.md §1 for Number, integer, V3,
//! RGB, Name and Path. Each reader turns one field's text into a value or a
//! [`Problem`] that completes the sentence "<element> <field> …".

use crate::diagnostic::DiagnosticKind;
use crate::scene::Rgb;

/// The longest name or path the format allows, in characters.
pub const MAX_NAME_CHARS: usize = 50;

/// Why a field's text is not a valid value.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// The diagnostic kind to report.
    pub kind: DiagnosticKind,
    /// The rest of the message after "<element> <field> " (e.g. "must be a number, found `x`").
    pub detail: String,
    /// A likely fix, when there is one.
    pub help: Option<String>,
}

impl Problem {
    fn new(kind: DiagnosticKind, detail: String) -> Self {
        Problem {
            kind,
            detail,
            help: None,
        }
    }

    fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

/// `text` for a message: cut to 40 characters so a huge field stays readable.
pub fn shown(text: &str) -> String {
    const LIMIT: usize = 40;
    match text.char_indices().nth(LIMIT) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

/// A Number: decimal integer or float with optional sign, fraction and
/// exponent. `nan`, `inf`, hex and values too large for f64 are refused.
pub fn number(text: &str) -> Result<f64, Problem> {
    let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
    if matches!(unsigned.as_bytes().first(), Some(b'0'..=b'9' | b'.')) {
        if let Ok(value) = text.parse::<f64>() {
            if value.is_finite() {
                return Ok(value);
            }
            return Err(Problem::new(
                DiagnosticKind::MalformedNumber,
                format!("is too large to be a number, found `{}`", shown(text)),
            ));
        }
    }
    Err(number_problem(text))
}

/// Why `text` (already known not to be a valid Number) is refused.
fn number_problem(text: &str) -> Problem {
    let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
    let lower = unsigned.to_ascii_lowercase();
    let detail = if lower.starts_with("nan") || lower.starts_with("inf") {
        format!("must be a finite number, found `{}`", shown(text))
    } else if lower.starts_with("0x") {
        format!(
            "must be a decimal number (hex is not accepted), found `{}`",
            shown(text)
        )
    } else {
        format!("must be a number, found `{}`", shown(text))
    };
    Problem::new(DiagnosticKind::MalformedNumber, detail)
}

/// An integer: optional sign and decimal digits. Values beyond i64 saturate
/// (every integer field has a range far inside i64, so the range check refuses them).
pub fn integer(text: &str) -> Result<i64, Problem> {
    let (negative, digits) = match text.as_bytes().first() {
        Some(b'-') => (true, &text[1..]),
        Some(b'+') => (false, &text[1..]),
        _ => (false, text),
    };
    if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
        let magnitude = digits.bytes().fold(0i64, |acc, b| {
            acc.saturating_mul(10).saturating_add(i64::from(b - b'0'))
        });
        return Ok(if negative { -magnitude } else { magnitude });
    }
    if number(text).is_ok() {
        return Err(Problem::new(
            DiagnosticKind::NotAnInteger,
            format!("must be a whole number, found `{}`", shown(text)),
        ));
    }
    Err(number_problem(text))
}

/// The parts of a comma-joined field: where its first two commas are, how
/// many commas it has, and whether blanks are inside (one pass over the bytes).
struct CommaParts {
    commas: [usize; 2],
    count: usize,
    blank: bool,
}

/// Scans `text` once for commas and blanks.
fn comma_parts(text: &str) -> CommaParts {
    let mut parts = CommaParts {
        commas: [0; 2],
        count: 0,
        blank: false,
    };
    for (index, byte) in text.bytes().enumerate() {
        match byte {
            b',' => {
                if parts.count < 2 {
                    parts.commas[parts.count] = index;
                }
                parts.count += 1;
            }
            b' ' | b'\t' => parts.blank = true,
            _ => {}
        }
    }
    parts
}

/// Number of commas in `text`.
pub fn comma_count(text: &str) -> usize {
    text.bytes().filter(|&b| b == b',').count()
}

/// Splits `text` on commas into exactly three parts, or says why not.
fn three_parts<'a>(text: &'a str, parts: &CommaParts, what: &str, example: &str) -> Result<[&'a str; 3], String> {
    if parts.count != 2 {
        let count = parts.count + 1;
        return Err(format!(
            "must be {what} joined by commas (`{example}`), found {count} part{} in `{}`",
            if count == 1 { "" } else { "s" },
            shown(text)
        ));
    }
    let [first, second] = parts.commas;
    Ok([&text[..first], &text[first + 1..second], &text[second + 1..]])
}

/// The help given when blanks split a vector or color into several fields.
pub const BLANKS_AFTER_COMMAS: &str = "remove the blanks after the commas";

/// A V3: three Numbers joined by commas, no blanks inside (`-50.0,0,20`).
pub fn vector(text: &str) -> Result<[f64; 3], Problem> {
    let commas = comma_parts(text);
    if commas.blank {
        return Err(Problem::new(
            DiagnosticKind::MalformedVector,
            format!("has blanks after its commas: `{}`", shown(text)),
        )
        .with_help(format!("{BLANKS_AFTER_COMMAS}: `{}`", shown(&without_blanks(text)))));
    }
    let parts = three_parts(text, &commas, "three numbers", "x,y,z")
        .map_err(|detail| Problem::new(DiagnosticKind::MalformedVector, detail))?;
    let mut values = [0.0; 3];
    for (value, part) in values.iter_mut().zip(parts) {
        *value = number(part).map_err(|problem| {
            Problem::new(
                DiagnosticKind::MalformedVector,
                format!(
                    "must be three numbers `x,y,z`, but `{}` {}",
                    shown(part),
                    detail_tail(&problem)
                ),
            )
        })?;
    }
    Ok(values)
}

/// "found `x`" details rephrased to follow a quoted part ("is not a number").
fn detail_tail(problem: &Problem) -> &'static str {
    match problem.kind {
        DiagnosticKind::NotAnInteger => "is not a whole number",
        _ if problem.detail.contains("finite") => "is not a finite number",
        _ if problem.detail.contains("too large") => "is too large",
        _ => "is not a number",
    }
}

/// `text` with every blank removed.
fn without_blanks(text: &str) -> String {
    text.chars().filter(|c| *c != ' ' && *c != '\t').collect()
}

/// An RGB: three integers in 0..=255 joined by commas (`255,128,0`).
pub fn color(text: &str) -> Result<Rgb, Problem> {
    let malformed = |detail: String| Problem::new(DiagnosticKind::MalformedColor, detail);
    let commas = comma_parts(text);
    if commas.blank {
        return Err(malformed(format!("has blanks after its commas: `{}`", shown(text)))
            .with_help(format!("{BLANKS_AFTER_COMMAS}: `{}`", shown(&without_blanks(text)))));
    }
    let parts = three_parts(text, &commas, "three integers in 0..=255", "r,g,b").map_err(malformed)?;
    let mut channels = [0u8; 3];
    for (channel, part) in channels.iter_mut().zip(parts) {
        *channel = match integer(part) {
            Ok(value) => u8::try_from(value).map_err(|_| {
                malformed(format!(
                    "must be `r,g,b` with each in 0..=255, but `{}` is out of range",
                    shown(part)
                ))
            })?,
            Err(problem) if problem.kind == DiagnosticKind::NotAnInteger => {
                return Err(malformed(format!(
                    "must be `r,g,b` with integers in 0..=255, but `{}` is a fraction",
                    shown(part)
                ))
                .with_help("colors are whole numbers from 0 to 255, e.g. `255,128,0`"));
            }
            Err(_) => {
                return Err(malformed(format!(
                    "must be `r,g,b` with integers in 0..=255, but `{}` is not a number",
                    shown(part)
                )))
            }
        };
    }
    Ok(Rgb(channels))
}

/// A Name: 1–50 characters, not starting with a digit or a sign.
pub fn name(text: &str) -> Result<&str, Problem> {
    check_length(text)?;
    if matches!(text.as_bytes().first(), Some(b'0'..=b'9' | b'+' | b'-' | b'.')) {
        let what = if number(text).is_ok() { "the number" } else { "the text" };
        return Err(Problem::new(
            DiagnosticKind::BadName,
            format!("must be a name, found {what} `{}`", shown(text)),
        )
        .with_help("names do not start with a digit or a sign; is this field in the wrong place?"));
    }
    Ok(text)
}

/// A Path: 1–50 characters.
pub fn path(text: &str) -> Result<&str, Problem> {
    check_length(text)?;
    Ok(text)
}

/// Refuses names and paths over [`MAX_NAME_CHARS`] characters.
fn check_length(text: &str) -> Result<(), Problem> {
    if text.len() > MAX_NAME_CHARS && text.chars().nth(MAX_NAME_CHARS).is_some() {
        let count = text.chars().count();
        return Err(Problem::new(
            DiagnosticKind::BadName,
            format!(
                "is {count} characters long, more than the {MAX_NAME_CHARS} allowed: `{}`",
                shown(text)
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use DiagnosticKind::*;

    fn kind<T: std::fmt::Debug>(result: Result<T, Problem>) -> DiagnosticKind {
        result.expect_err("should be refused").kind
    }

    #[test]
    fn numbers_in_every_spelling() {
        for (text, value) in [
            ("12", 12.0),
            ("-0.5", -0.5),
            (".5", 0.5),
            ("20.60", 20.6),
            ("1e3", 1000.0),
            ("+2", 2.0),
        ] {
            assert_eq!(number(text), Ok(value), "{text}");
        }
        assert_eq!(number("1e308"), Ok(1e308));
    }

    #[test]
    fn non_finite_hex_and_garbage_are_refused() {
        for text in [
            "nan", "NaN", "inf", "-inf", "infinity", "1e400", "0x10", "abc", "", "1.2.3", "--1", "1,2",
        ] {
            assert_eq!(kind(number(text)), MalformedNumber, "{text}");
        }
        assert!(number("nan").unwrap_err().detail.contains("finite"));
        assert!(number("0x1F").unwrap_err().detail.contains("hex"));
    }

    #[test]
    fn integers_refuse_fractions_and_saturate() {
        assert_eq!(integer("200"), Ok(200));
        assert_eq!(integer("-3"), Ok(-3));
        assert_eq!(kind(integer("2.5")), NotAnInteger);
        assert_eq!(kind(integer("1e3")), NotAnInteger);
        assert_eq!(kind(integer("x")), MalformedNumber);
        assert_eq!(integer("99999999999999999999999"), Ok(i64::MAX));
    }

    #[test]
    fn vectors_need_three_numbers_without_blanks() {
        assert_eq!(vector("-50.0,0,20"), Ok([-50.0, 0.0, 20.0]));
        assert_eq!(kind(vector("1,2")), MalformedVector);
        assert_eq!(kind(vector("1,2,3,4")), MalformedVector);
        assert_eq!(kind(vector("1,a,3")), MalformedVector);
        assert_eq!(kind(vector("1,nan,3")), MalformedVector);
        let blanks = vector("0, 0, 1").unwrap_err();
        assert_eq!(blanks.kind, MalformedVector);
        assert!(blanks.help.unwrap().contains("remove the blanks after the commas"));
    }

    #[test]
    fn colors_are_three_bytes() {
        assert_eq!(color("255,128,0"), Ok(Rgb([255, 128, 0])));
        for text in ["255.0,0,0", "256,0,0", "-1,0,0", "1,2", "a,b,c", "1,2,3,4"] {
            assert_eq!(kind(color(text)), MalformedColor, "{text}");
        }
        assert!(color("255.0,0,0").unwrap_err().detail.contains("fraction"));
        assert!(color("300,0,0").unwrap_err().detail.contains("out of range"));
    }

    #[test]
    fn names_and_paths() {
        assert_eq!(name("shiny_red"), Ok("shiny_red"));
        assert_eq!(kind(name("12")), BadName);
        assert_eq!(kind(name("-x")), BadName);
        assert_eq!(name(&"n".repeat(50)).map(str::len), Ok(50));
        assert_eq!(kind(name(&"n".repeat(51))), BadName);
        assert_eq!(path("scenes/assets/earth.png"), Ok("scenes/assets/earth.png"));
        assert_eq!(kind(path(&"p".repeat(51))), BadName);
        assert_eq!(path(&"é".repeat(50)).map(|p| p.chars().count()), Ok(50));
    }

    #[test]
    fn shown_cuts_long_text() {
        assert_eq!(shown("abc"), "abc");
        assert_eq!(shown(&"x".repeat(100)).chars().count(), 41);
    }
}
