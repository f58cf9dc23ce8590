//! Statistics over seeds: mean and sample standard deviation, the
//! interquartile mean, and a percentile-bootstrap confidence interval.

use rand::{Rng as _, SeedableRng as _};

/// Mean and sample standard deviation (0 for one value).
pub fn mean_std(values: &[f64]) -> (f64, f64) {
    aec_core::stats::mean_std(values, aec_core::stats::Deviation::Sample)
}

/// The interquartile mean: the mean of what is left after dropping
/// ⌊n/4⌋ values from each end of the sorted values (the 25% trimmed mean,
/// as rliable computes it). For fewer than 4 values it is the mean.
pub fn iqm(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let cut = sorted.len() / 4;
    let kept = &sorted[cut..sorted.len() - cut];
    kept.iter().sum::<f64>() / kept.len() as f64
}

/// The `level` (e.g. 0.95) percentile-bootstrap interval of `statistic`
/// over `values`: `resamples` resamples with replacement, drawn from a
/// generator seeded with `seed`, so a table is the same every time.
pub fn bootstrap_interval(
    values: &[f64],
    statistic: impl Fn(&[f64]) -> f64,
    resamples: usize,
    level: f64,
    seed: u64,
) -> (f64, f64) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let n = values.len();
    let mut sample = vec![0.0; n];
    let mut stats: Vec<f64> = (0..resamples)
        .map(|_| {
            for slot in sample.iter_mut() {
                *slot = values[rng.random_range(0..n)];
            }
            statistic(&sample)
        })
        .collect();
    stats.sort_by(f64::total_cmp);
    let tail = (1.0 - level) / 2.0;
    (quantile(&stats, tail), quantile(&stats, 1.0 - tail))
}

/// The `q` quantile of sorted `values`, interpolating linearly between
/// order statistics (numpy's default).
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    let position = q * (sorted.len() - 1) as f64;
    let (low, high) = (position.floor() as usize, position.ceil() as usize);
    sorted[low] + (sorted[high] - sorted[low]) * (position - low as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iqm_drops_a_quarter_from_each_end() {
        // 8 values: drop 2 from each end, mean of 3, 4, 5, 6.
        assert_eq!(iqm(&[8.0, 1.0, 7.0, 2.0, 6.0, 3.0, 5.0, 4.0]), 4.5);
        // 5 values: drop 1 from each end (⌊5/4⌋ = 1): mean of 2, 3, 100.
        assert!((iqm(&[1.0, 2.0, 3.0, 100.0, 1000.0]) - 35.0).abs() < 1e-12);
        // Fewer than 4: the mean.
        assert_eq!(iqm(&[1.0, 2.0, 6.0]), 3.0);
    }

    #[test]
    fn quantiles_interpolate_like_numpy() {
        let sorted = [1.0, 2.0, 4.0, 8.0];
        assert_eq!(quantile(&sorted, 0.0), 1.0);
        assert_eq!(quantile(&sorted, 1.0), 8.0);
        // position 0.5 × 3 = 1.5: halfway between 2 and 4.
        assert_eq!(quantile(&sorted, 0.5), 3.0);
    }

    #[test]
    fn bootstrap_interval_matches_the_exact_resampling_distribution() {
        // Three values: all 27 resamples are equally likely, so the exact
        // distribution of the mean is known; many bootstrap draws approach
        // its quantiles.
        let values = [0.0, 3.0, 9.0];
        let mut exact = Vec::new();
        for a in values {
            for b in values {
                for c in values {
                    exact.push((a + b + c) / 3.0);
                }
            }
        }
        exact.sort_by(f64::total_cmp);
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let (low, high) = bootstrap_interval(&values, mean, 200_000, 0.5, 1);
        // The exact 25% and 75% points of the 27 equally likely means.
        let (exact_low, exact_high) = (quantile(&exact, 0.25), quantile(&exact, 0.75));
        assert!(
            (low - exact_low).abs() <= 1.0 + 1e-9,
            "{low} vs {exact_low}"
        );
        assert!(
            (high - exact_high).abs() <= 1.0 + 1e-9,
            "{high} vs {exact_high}"
        );
        // Constant values have a point interval.
        assert_eq!(bootstrap_interval(&[2.0; 5], iqm, 100, 0.95, 0), (2.0, 2.0));
    }
}
