//! Typed field readers: the rules of docs/format.md ("Lexical rules") for Number, integer, V3,
//! RGB, Name and Path. Each reader turns one field's text into a value or a
//! [`Problem`] that completes the sentence "`<element> <field>` …".

use super::Rgb;
use crate::diagnostic::DiagnosticKind;

/// The longest name or path the format allows, in characters.
pub const MAX_NAME_CHARS: usize = 50;

/// Why a field's text is not a valid value.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// The diagnostic kind to report.
    pub kind: DiagnosticKind,
    /// The rest of the message after "`<element> <field> `" (e.g. "must be a number, found `x`").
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

/// The smallest number a field may hold: a C `int`'s range, as the 42
/// parser testers take it (`-2147483648.0` itself is a correct file).
pub const SMALLEST: f64 = -2_147_483_648.0;

/// The largest number a field may hold (a C `int`'s `INT_MAX`).
pub const LARGEST: f64 = 2_147_483_647.0;

/// True when `value` lies in a C `int`'s range, [`SMALLEST`] ..= [`LARGEST`].
fn in_int_range(value: f64) -> bool {
    (SMALLEST..=LARGEST).contains(&value)
}

/// Why a field is not a valid Number or integer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NumberFault {
    /// Not a decimal number at all (`abc`, `1.2.3`, empty).
    NotANumber,
    /// `nan`, `inf` and their spellings.
    NotFinite,
    /// `0x…`.
    Hex,
    /// Outside [`SMALLEST`] ..= [`LARGEST`] (or beyond f64).
    TooLarge,
    /// A fraction or exponent where an integer is required.
    NotAnInteger,
}

impl NumberFault {
    /// Why `text` is not a valid Number: the fault of `text`, which the caller
    /// found unreadable or out of range.
    fn of(text: &str) -> NumberFault {
        let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
        let lower = unsigned.to_ascii_lowercase();
        if lower.starts_with("nan") || lower.starts_with("inf") {
            NumberFault::NotFinite
        } else if lower.starts_with("0x") {
            NumberFault::Hex
        } else {
            NumberFault::NotANumber
        }
    }

    /// The diagnostic kind it is reported as.
    pub fn kind(self) -> DiagnosticKind {
        match self {
            NumberFault::NotAnInteger => DiagnosticKind::NotAnInteger,
            _ => DiagnosticKind::MalformedNumber,
        }
    }

    /// "must be a number, found `x`": the rest of "<element> <field> …".
    fn detail(self, text: &str) -> String {
        let text = shown(text);
        match self {
            NumberFault::NotANumber => format!("must be a number, found `{text}`"),
            NumberFault::NotFinite => format!("must be a finite number, found `{text}`"),
            NumberFault::Hex => format!("must be a decimal number (hex is not accepted), found `{text}`"),
            NumberFault::TooLarge => {
                format!("is too large: numbers must lie in -2147483648 ..= 2147483647 (a C int), found `{text}`")
            }
            NumberFault::NotAnInteger => format!("must be a whole number, found `{text}`"),
        }
    }

    /// The same said of a quoted part ("`x` is not a number").
    fn tail(self) -> &'static str {
        match self {
            NumberFault::NotANumber | NumberFault::Hex => "is not a number",
            NumberFault::NotFinite => "is not a finite number",
            NumberFault::TooLarge => "is too large (outside -2147483648 ..= 2147483647)",
            NumberFault::NotAnInteger => "is not a whole number",
        }
    }

    fn problem(self, text: &str) -> Problem {
        Problem::new(self.kind(), self.detail(text))
    }
}

/// A Number, or why not.
fn read_number(text: &str) -> Result<f64, NumberFault> {
    let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
    if matches!(unsigned.as_bytes().first(), Some(b'0'..=b'9' | b'.')) {
        if let Ok(value) = text.parse::<f64>() {
            return if in_int_range(value) {
                Ok(value)
            } else {
                Err(NumberFault::TooLarge)
            };
        }
    }
    Err(NumberFault::of(text))
}

/// An integer, or why not.
fn read_integer(text: &str) -> Result<i64, NumberFault> {
    let (negative, digits) = match text.as_bytes().first() {
        Some(b'-') => (true, &text[1..]),
        Some(b'+') => (false, &text[1..]),
        _ => (false, text),
    };
    if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
        let magnitude = digits.bytes().fold(0i64, |acc, b| {
            acc.saturating_mul(10).saturating_add(i64::from(b - b'0'))
        });
        let value = if negative { -magnitude } else { magnitude };
        return if in_int_range(value as f64) {
            Ok(value)
        } else {
            Err(NumberFault::TooLarge)
        };
    }
    match read_number(text) {
        Ok(_) => Err(NumberFault::NotAnInteger),
        Err(fault) => Err(fault),
    }
}

/// A Number: decimal integer or float with optional sign, fraction and
/// exponent, in a C `int`'s range. `nan`, `inf`, hex and larger values are refused.
pub fn number(text: &str) -> Result<f64, Problem> {
    read_number(text).map_err(|fault| fault.problem(text))
}

/// An integer: optional sign and decimal digits, in a C `int`'s range.
pub fn integer(text: &str) -> Result<i64, Problem> {
    read_integer(text).map_err(|fault| fault.problem(text))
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
        *value = read_number(part).map_err(|fault| {
            Problem::new(
                DiagnosticKind::MalformedVector,
                format!("must be three numbers `x,y,z`, but `{}` {}", shown(part), fault.tail()),
            )
        })?;
    }
    Ok(values)
}

/// `text` with every blank removed.
fn without_blanks(text: &str) -> String {
    text.chars().filter(|c| *c != ' ' && *c != '\t').collect()
}

/// How far from an integer a color component may be and still count as
/// that integer silently (exporters write `234.000015`).
pub const COLOR_SNAP: f64 = 0.01;

/// The names of a color's components, for messages.
const COMPONENTS: [&str; 3] = ["red", "green", "blue"];

/// An RGB: three numbers in 0..=255 joined by commas (`255,128,0`).
/// Decimals are accepted (`255.000000,183.0,186.0`) when a component is
/// within [`COLOR_SNAP`] of an integer, which it then is; any other
/// fraction (`40.5`) is refused, naming the component: it is nearly always a
/// field written in the wrong slot.
pub fn color(text: &str) -> Result<Rgb, Problem> {
    let malformed = |detail: String| Problem::new(DiagnosticKind::MalformedColor, detail);
    let commas = comma_parts(text);
    if commas.blank {
        return Err(malformed(format!("has blanks after its commas: `{}`", shown(text)))
            .with_help(format!("{BLANKS_AFTER_COMMAS}: `{}`", shown(&without_blanks(text)))));
    }
    let parts = three_parts(text, &commas, "three numbers in 0..=255", "r,g,b").map_err(malformed)?;
    let mut channels = [0u8; 3];
    for ((channel, part), component) in channels.iter_mut().zip(parts).zip(COMPONENTS) {
        let value = read_number(part).map_err(|fault| {
            malformed(format!(
                "must be `r,g,b` with each in 0..=255, but `{}` {}",
                shown(part),
                fault.tail()
            ))
        })?;
        if !(-COLOR_SNAP..=255.0 + COLOR_SNAP).contains(&value) {
            return Err(malformed(format!(
                "must be `r,g,b` with each in 0..=255, but `{}` is out of range",
                shown(part)
            )));
        }
        let nearest = value.round();
        if (value - nearest).abs() > COLOR_SNAP {
            return Err(malformed(format!(
                "must be `r,g,b` with whole numbers in 0..=255, but its {component} component `{}` has a fraction",
                shown(part)
            ))
            .with_help(
                "colors are whole numbers from 0 to 255; is a coordinate or a ratio written where the color goes?",
            ));
        }
        *channel = nearest.clamp(0.0, 255.0) as u8;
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
        assert_eq!(number("2147483647"), Ok(2147483647.0));
        assert_eq!(
            number("-2147483648.0"),
            Ok(-2147483648.0),
            "the rcollas tester's map03.rt"
        );
        assert_eq!(integer("-2147483648"), Ok(-2147483648));
        assert_eq!(integer("2147483647"), Ok(2147483647));
    }

    #[test]
    fn numbers_outside_a_c_int_are_too_large() {
        for text in [
            "2147483648.0",
            "2147483647.5",
            "-2147483648.5",
            "-2147483649",
            "-1e19",
            "2.1e17",
            "1e308",
            "1e400",
        ] {
            let problem = number(text).expect_err(text);
            assert_eq!(problem.kind, MalformedNumber, "{text}");
            assert!(problem.detail.contains("too large"), "{text}: {}", problem.detail);
        }
        assert!(integer("2147483648").unwrap_err().detail.contains("too large"));
        assert!(integer("-2147483649").unwrap_err().detail.contains("too large"));
        assert!(integer("99999999999999999999999")
            .unwrap_err()
            .detail
            .contains("too large"));
        assert!(vector("0,2147483648.0,0").unwrap_err().detail.contains("too large"));
    }

    #[test]
    fn non_finite_hex_and_garbage_are_refused() {
        for text in [
            "nan", "NaN", "inf", "-inf", "infinity", "0x10", "abc", "", "1.2.3", "--1", "1,2",
        ] {
            assert_eq!(kind(number(text)), MalformedNumber, "{text}");
        }
        assert!(number("nan").unwrap_err().detail.contains("finite"));
        assert!(number("0x1F").unwrap_err().detail.contains("hex"));
    }

    #[test]
    fn integers_refuse_fractions() {
        assert_eq!(integer("200"), Ok(200));
        assert_eq!(integer("-3"), Ok(-3));
        assert_eq!(kind(integer("2.5")), NotAnInteger);
        assert_eq!(kind(integer("1e3")), NotAnInteger);
        assert_eq!(kind(integer("x")), MalformedNumber);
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
    fn colors_are_three_numbers_in_0_to_255() {
        assert_eq!(color("255,128,0"), Ok(Rgb([255, 128, 0])));
        for text in [
            "256,0,0",
            "-1,0,0",
            "255.5,0,0",
            "1,2",
            "a,b,c",
            "1,2,3,4",
            "1,nan,0",
            "1,2147483648,0",
        ] {
            assert_eq!(kind(color(text)), MalformedColor, "{text}");
        }
        assert!(color("300,0,0").unwrap_err().detail.contains("out of range"));
    }

    #[test]
    fn decimal_colors_snap_to_near_integers() {
        assert_eq!(color("255.000000,183.000000,186.000000"), Ok(Rgb([255, 183, 186])));
        assert_eq!(color("234.000015,0.004,254.996"), Ok(Rgb([234, 0, 255])));
        assert_eq!(color("255.009,0,-0.009"), Ok(Rgb([255, 0, 0])));
    }

    #[test]
    fn other_color_fractions_are_errors_naming_the_component() {
        for (text, component, part) in [
            ("40.5,0,0", "red", "40.5"),
            ("0,0.1,0", "green", "0.1"),
            ("10,20,20.6", "blue", "20.6"),
            ("0,0,254.98", "blue", "254.98"),
        ] {
            let problem = color(text).expect_err(text);
            assert_eq!(problem.kind, MalformedColor, "{text}");
            assert!(
                problem
                    .detail
                    .contains(&format!("{component} component `{part}` has a fraction")),
                "{text}: {}",
                problem.detail
            );
            assert!(
                problem.help.is_some_and(|help| help.contains("whole numbers")),
                "{text}"
            );
        }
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
