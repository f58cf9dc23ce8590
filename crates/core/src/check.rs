//! Range checks for config values, each naming the key it checks.
//!
//! Config types call these from their `validate(path)` method, passing the
//! full key path, so an out-of-range value is reported as
//! `` `agent.gamma` = 1.5 is out of range: expected 0 <= value < 1 ``.

use crate::error::{Error, Result};

/// Joins a parent key path and a field name: `join("agent", "gamma")`.
pub fn join(path: &str, field: &str) -> String {
    if path.is_empty() {
        field.to_string()
    } else {
        format!("{path}.{field}")
    }
}

fn out_of_range(key: String, value: impl ToString, expected: String) -> Error {
    Error::OutOfRange {
        key,
        value: value.to_string(),
        expected,
    }
}

/// `value > 0` and finite.
pub fn positive(path: &str, field: &str, value: f64) -> Result<()> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            value,
            "a finite value > 0".into(),
        ))
    }
}

/// `value >= 0` and finite.
pub fn non_negative(path: &str, field: &str, value: f64) -> Result<()> {
    if value >= 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            value,
            "a finite value >= 0".into(),
        ))
    }
}

/// `value >= min` and finite.
pub fn no_less(path: &str, field: &str, value: f64, min: f64) -> Result<()> {
    if value >= min && value.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            value,
            format!("a finite value >= {min}"),
        ))
    }
}

/// `low <= value < high`.
pub fn half_open(path: &str, field: &str, value: f64, low: f64, high: f64) -> Result<()> {
    if value >= low && value < high {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            value,
            format!("{low} <= value < {high}"),
        ))
    }
}

/// `low <= value <= high`.
pub fn closed(path: &str, field: &str, value: f64, low: f64, high: f64) -> Result<()> {
    if value >= low && value <= high {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            value,
            format!("{low} <= value <= {high}"),
        ))
    }
}

/// An integer `value >= min`.
pub fn at_least(path: &str, field: &str, value: usize, min: usize) -> Result<()> {
    if value >= min {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            value,
            format!("an integer >= {min}"),
        ))
    }
}

/// A list of layer widths, each at least 1 (an empty list is a linear model).
pub fn layer_widths(path: &str, field: &str, widths: &[usize]) -> Result<()> {
    if widths.iter().all(|&w| w >= 1) {
        Ok(())
    } else {
        Err(out_of_range(
            join(path, field),
            format!("{widths:?}"),
            "widths >= 1".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_range_error_names_the_full_key_and_the_bounds() {
        let err = half_open("agent", "gamma", 1.5, 0.0, 1.0).unwrap_err();
        let text = err.to_string();
        assert!(text.contains("`agent.gamma`"), "{text}");
        assert!(text.contains("1.5"), "{text}");
        assert!(text.contains("0 <= value < 1"), "{text}");
    }

    #[test]
    fn values_inside_the_range_pass() {
        assert!(half_open("a", "b", 0.99, 0.0, 1.0).is_ok());
        assert!(positive("a", "b", 1e-9).is_ok());
        assert!(positive("a", "b", 0.0).is_err());
        assert!(non_negative("a", "b", f64::NAN).is_err());
        assert!(at_least("a", "b", 2, 1).is_ok());
        assert!(at_least("a", "b", 0, 1).is_err());
        assert!(layer_widths("a", "b", &[0, 3]).is_err());
    }
}
