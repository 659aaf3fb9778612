//! Python values to checked Rust values. Every bad value is a `ValueError`
//! (a wrong type a `TypeError`) whose message starts with the argument's
//! name, so `render(scene, width=-5)` says `width must be …, got -5`.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::ops::RangeInclusive;

/// `value` as an integer in `range`, or a `ValueError` naming `name`.
pub fn integer_in(name: &str, value: i64, range: RangeInclusive<i64>) -> PyResult<u32> {
    if !range.contains(&value) {
        return Err(PyValueError::new_err(format!(
            "{name} must be an integer from {} to {}, got {value}",
            range.start(),
            range.end()
        )));
    }
    u32::try_from(value).map_err(|_| PyValueError::new_err(format!("{name} is out of range, got {value}")))
}

/// Three finite numbers from any iterable (tuple, list, numpy array).
pub fn vector3(name: &str, value: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let not_three = || PyValueError::new_err(format!("{name} must be three numbers (x, y, z), got {}", shown(value)));
    let items = value
        .try_iter()
        .map_err(|_| PyTypeError::new_err(format!("{name} must be three numbers (x, y, z), got {}", shown(value))))?;
    let mut numbers = Vec::with_capacity(3);
    for item in items {
        let item = item?;
        let number: f64 = item.extract().map_err(|_| {
            PyTypeError::new_err(format!("{name} must be three numbers (x, y, z), got {}", shown(value)))
        })?;
        numbers.push(number);
        if numbers.len() > 3 {
            return Err(not_three());
        }
    }
    let vector: [f64; 3] = numbers.try_into().map_err(|_| not_three())?;
    if vector.iter().any(|c| !c.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name} must be finite numbers, got {}",
            shown(value)
        )));
    }
    Ok(vector)
}

/// `repr(value)`, for messages.
pub fn shown(value: &Bound<'_, PyAny>) -> String {
    value.repr().map_or_else(|_| "?".to_string(), |text| text.to_string())
}
