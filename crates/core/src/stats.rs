//! Summary statistics shared by evaluations, summaries and tables.

/// Which standard deviation: of the values themselves, or the estimate of a
/// population's from a sample of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Deviation {
    /// Divide by n: the spread of these values (evaluation episodes).
    Population,
    /// Divide by n − 1 (Bessel): the spread estimated from a sample (seeds
    /// of an experiment); 0 for a single value.
    Sample,
}

/// Mean and standard deviation of `values`; `(NaN, NaN)` when empty.
///
/// ```
/// use aec_core::stats::{mean_std, Deviation};
/// let (m, s) = mean_std(&[1.0, 3.0], Deviation::Population);
/// assert_eq!((m, s), (2.0, 1.0));
/// let (_, s) = mean_std(&[1.0, 3.0], Deviation::Sample);
/// assert!((s - 2f64.sqrt()).abs() < 1e-12);
/// ```
pub fn mean_std(values: &[f64], deviation: Deviation) -> (f64, f64) {
    if values.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let squares = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
    let divisor = match deviation {
        Deviation::Population => n,
        Deviation::Sample if values.len() > 1 => n - 1.0,
        Deviation::Sample => return (mean, 0.0),
    };
    (mean, (squares / divisor).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_deviations_match_a_hand_computation() {
        // deviations −2, −1, 0, 3 → squares 14
        let values = [1.0, 2.0, 3.0, 6.0];
        let (m, s) = mean_std(&values, Deviation::Population);
        assert!((m - 3.0).abs() < 1e-12);
        assert!((s - (14.0f64 / 4.0).sqrt()).abs() < 1e-12);
        let (_, s) = mean_std(&values, Deviation::Sample);
        assert!((s - (14.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(mean_std(&[5.0], Deviation::Sample), (5.0, 0.0));
        assert!(mean_std(&[], Deviation::Population).0.is_nan());
    }
}
