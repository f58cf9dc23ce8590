//! The running observation normaliser: OmniSafe's and SB3's `VecNormalize`
//! for observations.
//!
//! Every training observation updates the mean and the sum of squared
//! deviations (Welford's update), then is normalised with the updated
//! statistics: `clip((x − mean) / max(std, 0.01), ±clip)`, `std` the sample
//! standard deviation. Evaluation and the final observations used for
//! bootstrapping read the statistics without changing them.

use serde::{Deserialize, Serialize};

/// The smallest standard deviation divided by (OmniSafe's).
pub const STD_FLOOR: f64 = 1e-2;

/// Running statistics of each observation dimension, saved in checkpoints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObsNormalizer {
    count: u64,
    mean: Vec<f64>,
    squared_deviations: Vec<f64>,
    clip: f64,
    enabled: bool,
}

impl ObsNormalizer {
    /// Statistics of `dim` dimensions; `enabled: false` passes observations
    /// through unchanged.
    pub fn new(dim: usize, clip: f64, enabled: bool) -> Self {
        ObsNormalizer {
            count: 0,
            mean: vec![0.0; dim],
            squared_deviations: vec![0.0; dim],
            clip,
            enabled,
        }
    }

    /// The observation width.
    pub fn mean_len(&self) -> usize {
        self.mean.len()
    }

    /// Observations seen.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Adds `obs` to the statistics.
    pub fn update(&mut self, obs: &[f32]) {
        if !self.enabled {
            return;
        }
        self.count += 1;
        let n = self.count as f64;
        for ((mean, m2), &x) in self
            .mean
            .iter_mut()
            .zip(&mut self.squared_deviations)
            .zip(obs)
        {
            let x = f64::from(x);
            let delta = x - *mean;
            *mean += delta / n;
            *m2 += delta * (x - *mean);
        }
    }

    /// `obs` normalised with the current statistics, appended to `out`.
    pub fn normalize_into(&self, obs: &[f32], out: &mut Vec<f32>) {
        if !self.enabled {
            out.extend_from_slice(obs);
            return;
        }
        let n = self.count as f64;
        for ((&mean, &m2), &x) in self.mean.iter().zip(&self.squared_deviations).zip(obs) {
            let std = if self.count > 1 {
                (m2 / (n - 1.0)).sqrt().max(STD_FLOOR)
            } else {
                1.0
            };
            let z = ((f64::from(x) - mean) / std).clamp(-self.clip, self.clip);
            out.push(z as f32);
        }
    }

    /// `obs` normalised, as a new vector.
    pub fn normalize(&self, obs: &[f32]) -> Vec<f32> {
        let mut out = Vec::with_capacity(obs.len());
        self.normalize_into(obs, &mut out);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_equal_the_two_pass_mean_and_sample_variance() {
        let rows = [[1.0f32, -2.0], [3.0, 0.0], [8.0, 4.0], [0.0, 10.0]];
        let mut n = ObsNormalizer::new(2, 5.0, true);
        for r in &rows {
            n.update(r);
        }
        // By hand: column 0 has mean 3 and sample variance (4+0+25+9)/3;
        // column 1 mean 3 and (25+9+1+49)/3.
        let z = n.normalize(&[5.0, 3.0]);
        let std0 = (38.0f64 / 3.0).sqrt();
        assert!((f64::from(z[0]) - 2.0 / std0).abs() < 1e-6);
        assert!(z[1].abs() < 1e-7);
        // Far values are clipped.
        assert_eq!(n.normalize(&[1e6, -1e6]), vec![5.0, -5.0]);
        // Disabled, it passes values through.
        let off = ObsNormalizer::new(2, 5.0, false);
        assert_eq!(off.normalize(&[7.0, -9.0]), vec![7.0, -9.0]);
    }
}
