//! Range and direction checks shared by the resolver: each turns a written
//! value into a valid one or an error naming the element, field and value.

use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics, Spanned};
use glam::DVec3;

/// The ranges number fields use (docs/format.md, "Scene-wide elements", "Objects").
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    /// x > 0.
    Positive,
    /// 0 ≤ x ≤ 1.
    Unit,
    /// 0 < x ≤ max.
    UpTo(f64),
    /// x ≥ 0.
    NonNegative,
    /// min ≤ x ≤ max.
    Within(f64, f64),
}

impl Rule {
    fn holds(self, x: f64) -> bool {
        match self {
            Rule::Positive => x > 0.0,
            Rule::Unit => (0.0..=1.0).contains(&x),
            Rule::UpTo(max) => x > 0.0 && x <= max,
            Rule::NonNegative => x >= 0.0,
            Rule::Within(min, max) => (min..=max).contains(&x),
        }
    }

    fn text(self) -> String {
        match self {
            Rule::Positive => "> 0".to_string(),
            Rule::Unit => "in [0, 1]".to_string(),
            Rule::UpTo(max) => format!("in (0, {}]", number_text(max)),
            Rule::NonNegative => ">= 0".to_string(),
            Rule::Within(min, max) => format!("in [{}, {}]", number_text(min), number_text(max)),
        }
    }
}

/// A number as shown in messages: plain for ordinary magnitudes, with an
/// exponent for huge or tiny ones (`1e308`, not 309 digits).
pub fn number_text(x: f64) -> String {
    let magnitude = x.abs();
    if magnitude != 0.0 && !(1e-4..1e15).contains(&magnitude) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A vector as shown in messages (`1,0,-2`).
pub fn vector_text(v: [f64; 3]) -> String {
    format!("{},{},{}", number_text(v[0]), number_text(v[1]), number_text(v[2]))
}

/// `value` if it follows `rule`, else an `OutOfRange` error.
pub fn number(
    diagnostics: &mut Diagnostics,
    element: &str,
    field: &str,
    value: Spanned<f64>,
    rule: Rule,
) -> Option<f64> {
    if rule.holds(value.value) {
        return Some(value.value);
    }
    diagnostics.push(Diagnostic::error(
        DiagnosticKind::OutOfRange,
        Some(value.span),
        format!(
            "{element} {field} must be {}, found {}",
            rule.text(),
            number_text(value.value)
        ),
    ));
    None
}

/// `value` as u32 if it lies in `min..=max` (`max` None: no upper bound), else an `OutOfRange` error.
pub fn integer(
    diagnostics: &mut Diagnostics,
    element: &str,
    field: &str,
    value: Spanned<i64>,
    min: i64,
    max: Option<i64>,
) -> Option<u32> {
    let below_max = match max {
        Some(max) => value.value <= max,
        None => true,
    };
    let fits = value.value >= min && below_max;
    if fits {
        if let Ok(fitting) = u32::try_from(value.value) {
            return Some(fitting);
        }
    }
    let range = match max {
        Some(max) => format!("in {min}..={max}"),
        None => format!(">= {min}"),
    };
    diagnostics.push(Diagnostic::error(
        DiagnosticKind::OutOfRange,
        Some(value.span),
        format!("{element} {field} must be an integer {range}, found {}", value.value),
    ));
    None
}

/// A direction as written, normalized: every component in [−1, 1], not all zero.
pub fn direction(diagnostics: &mut Diagnostics, element: &str, field: &str, value: Spanned<[f64; 3]>) -> Option<DVec3> {
    let written = DVec3::from_array(value.value);
    if value.value.iter().any(|c| !(-1.0..=1.0).contains(c)) {
        diagnostics.push(
            Diagnostic::error(
                DiagnosticKind::BadDirection,
                Some(value.span),
                format!(
                    "{element} {field} must have every component in [-1, 1], found {}",
                    vector_text(value.value)
                ),
            )
            .with_help("directions are normalized, so only their proportions matter: scale the components down"),
        );
        return None;
    }
    let unit = unit_direction(written);
    if unit.is_none() {
        diagnostics.push(
            Diagnostic::error(
                DiagnosticKind::BadDirection,
                Some(value.span),
                format!(
                    "{element} {field} must not be the zero vector, found {}",
                    vector_text(value.value)
                ),
            )
            .with_help("give the direction it points to, e.g. `0,1,0`"),
        );
    }
    unit
}

/// The unit vector a direction, normal or axis field written as `written`
/// becomes in a scene, or `None` for the zero vector (or a non-finite one).
/// A program that writes a direction back into a scene (the viewer's `C`
/// line) checks its digits with it: they are exact when they give back
/// the very vector it holds.
pub fn unit_direction(written: DVec3) -> Option<DVec3> {
    // Scaling by the largest component first keeps tiny (subnormal) vectors exact.
    let largest = written.abs().max_element();
    if largest == 0.0 || !largest.is_finite() {
        return None;
    }
    let scaled = written / largest;
    Some(scaled / scaled.length())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::Span;

    fn at<T>(value: T) -> Spanned<T> {
        Spanned::new(value, Span::new(1, 4, 2))
    }

    #[test]
    fn rules_and_messages() {
        let mut d = Diagnostics::new();
        assert_eq!(number(&mut d, "sphere", "diameter", at(2.0), Rule::Positive), Some(2.0));
        assert_eq!(number(&mut d, "sphere", "diameter", at(-3.0), Rule::Positive), None);
        assert_eq!(d.as_slice()[0].message, "sphere diameter must be > 0, found -3");
        assert_eq!(d.as_slice()[0].kind, DiagnosticKind::OutOfRange);
        assert_eq!(number(&mut d, "light", "intensity", at(1.0), Rule::Unit), Some(1.0));
        assert_eq!(number(&mut d, "light", "intensity", at(1.5), Rule::Unit), None);
        assert_eq!(
            number(&mut d, "camera", "fov", at(180.0), Rule::UpTo(180.0)),
            Some(180.0)
        );
        assert_eq!(number(&mut d, "camera", "fov", at(0.0), Rule::UpTo(180.0)), None);
        assert_eq!(number(&mut d, "sphere", "diameter", at(-1e308), Rule::Positive), None);
        assert!(d.as_slice().last().is_some_and(|e| e.message.ends_with("found -1e308")));
    }

    #[test]
    fn integers() {
        let mut d = Diagnostics::new();
        assert_eq!(
            integer(&mut d, "camera", "samples", at(4096), 1, Some(4096)),
            Some(4096)
        );
        assert_eq!(
            integer(&mut d, "camera", "samples", at(1_000_000_000), 1, Some(4096)),
            None
        );
        assert_eq!(integer(&mut d, "camera", "threads", at(i64::MAX), 1, None), None);
        assert_eq!(d.len(), 2);
        assert!(d.as_slice()[0].message.contains("1..=4096, found 1000000000"));
    }

    #[test]
    fn directions_are_normalized_or_refused() {
        let mut d = Diagnostics::new();
        let unit = direction(&mut d, "plane", "normal", at([0.0, 1.0, 1.0])).unwrap();
        assert!((unit.length() - 1.0).abs() < 1e-12);
        assert!(direction(&mut d, "plane", "normal", at([0.0, 0.0, 0.0])).is_none());
        assert!(direction(&mut d, "plane", "normal", at([2.0, 0.0, 0.0])).is_none());
        assert!(d.iter().all(|e| e.kind == DiagnosticKind::BadDirection));
        assert_eq!(d.len(), 2);
    }
}
