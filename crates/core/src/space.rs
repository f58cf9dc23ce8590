//! Continuous spaces.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A box in R^n: `low[i] <= x[i] <= high[i]`. Bounds may be infinite for
/// observation spaces; action spaces must be bounded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoxSpace {
    /// The lower bounds.
    pub low: Vec<f32>,
    /// The upper bounds.
    pub high: Vec<f32>,
}

impl BoxSpace {
    /// A box with the given bounds; fails when their lengths differ or a
    /// lower bound exceeds its upper bound.
    pub fn new(low: Vec<f32>, high: Vec<f32>) -> Result<Self> {
        if low.len() != high.len() {
            return Err(Error::Env(format!(
                "box bounds differ in length: low has {}, high has {}",
                low.len(),
                high.len()
            )));
        }
        if let Some(i) =
            (0..low.len()).find(|&i| low[i].partial_cmp(&high[i]).is_none_or(|o| o.is_gt()))
        {
            return Err(Error::Env(format!(
                "box bound {i}: low {} is not <= high {}",
                low[i], high[i]
            )));
        }
        Ok(BoxSpace { low, high })
    }

    /// The same bounds `[low, high]` in each of `dim` dimensions.
    pub fn uniform(dim: usize, low: f32, high: f32) -> Self {
        BoxSpace {
            low: vec![low; dim],
            high: vec![high; dim],
        }
    }

    /// Number of dimensions.
    pub fn dim(&self) -> usize {
        self.low.len()
    }

    /// Whether every bound is finite.
    pub fn is_bounded(&self) -> bool {
        self.low.iter().chain(&self.high).all(|b| b.is_finite())
    }

    /// Whether `x` has the right length and lies inside the box.
    pub fn contains(&self, x: &[f32]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .zip(self.low.iter().zip(&self.high))
                .all(|(v, (lo, hi))| *v >= *lo && *v <= *hi)
    }

    /// A uniform sample; the box must be bounded.
    pub fn sample(&self, rng: &mut impl rand::Rng) -> Vec<f32> {
        debug_assert!(self.is_bounded(), "sampling an unbounded box");
        self.low
            .iter()
            .zip(&self.high)
            .map(|(lo, hi)| {
                if lo == hi {
                    *lo
                } else {
                    rng.random_range(*lo..*hi)
                }
            })
            .collect()
    }

    /// Maps `u` in [-1, 1]^n affinely onto the box (the squashed actor's output
    /// onto an action space).
    pub fn from_unit(&self, u: &[f32]) -> Vec<f32> {
        u.iter()
            .zip(self.low.iter().zip(&self.high))
            .map(|(u, (lo, hi))| lo + (u.clamp(-1.0, 1.0) + 1.0) * 0.5 * (hi - lo))
            .collect()
    }

    /// The inverse of [`BoxSpace::from_unit`].
    pub fn to_unit(&self, x: &[f32]) -> Vec<f32> {
        x.iter()
            .zip(self.low.iter().zip(&self.high))
            .map(|(x, (lo, hi))| {
                if hi > lo {
                    2.0 * (x - lo) / (hi - lo) - 1.0
                } else {
                    0.0
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn samples_lie_inside_the_box_and_unit_mapping_round_trips() {
        let space = BoxSpace::new(vec![-2.0, 0.0], vec![2.0, 10.0]).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..100 {
            let x = space.sample(&mut rng);
            assert!(space.contains(&x));
            let back = space.from_unit(&space.to_unit(&x));
            for (a, b) in x.iter().zip(&back) {
                assert!((a - b).abs() < 1e-5);
            }
        }
        assert_eq!(space.from_unit(&[-1.0, 1.0]), vec![-2.0, 10.0]);
    }

    #[test]
    fn inverted_bounds_are_rejected() {
        assert!(BoxSpace::new(vec![1.0], vec![0.0]).is_err());
        assert!(BoxSpace::new(vec![1.0], vec![]).is_err());
    }
}
