//! The `min`, `max` and `mean` target reducers: a fixed reduction over the
//! ensemble members, atom by atom; and `ucb`, the members' mean plus k of
//! their standard deviations (CAL's conservative cost estimate).

use aec_core::plugin::BuildContext;
use aec_core::{check, ReducerSpec, Result, Stateful, TargetReducer, TargetReducerConfig};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

/// Which fixed reduction over members.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reduction {
    /// The members' minimum.
    Min,
    /// The members' maximum.
    Max,
    /// The members' mean.
    Mean,
}

impl Stateful for Reduction {}

impl TargetReducer for Reduction {
    /// `values: [members, batch, atoms]` → `[batch, atoms]`.
    fn reduce(&self, values: &Tensor) -> Tensor {
        debug_assert_eq!(values.dim(), 3, "values must be [members, batch, atoms]");
        match self {
            Reduction::Min => values.amin([0i64].as_slice(), false),
            Reduction::Max => values.amax([0i64].as_slice(), false),
            Reduction::Mean => values.mean_dim([0i64].as_slice(), false, Kind::Float),
        }
    }
}

macro_rules! fixed_reducer {
    ($config:ident, $name:literal, $variant:ident, $summary:literal) => {
        #[doc = concat!("`type: ", $name, "`. ", $summary)]
        #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $config {}

        aec_core::plugin! {
            name: $name,
            summary: $summary,
            impl TargetReducerConfig for $config {
                fn build(&self, _ctx: &BuildContext, _spec: &ReducerSpec) -> Result<Box<dyn TargetReducer>> {
                    Ok(Box::new(Reduction::$variant))
                }
            }
        }
    };
}

fixed_reducer!(
    MinReducerConfig,
    "min",
    Min,
    "Minimum over members, atom by atom (SAC's clipped double Q)."
);
fixed_reducer!(
    MaxReducerConfig,
    "max",
    Max,
    "Maximum over members, atom by atom."
);
fixed_reducer!(
    MeanReducerConfig,
    "mean",
    Mean,
    "Mean over members, atom by atom."
);

/// `type: ucb`: `mean + k · std` over the members, atom by atom, the std
/// the sample one (N − 1 in the denominator, PyTorch's default, as CAL's
/// `std_mean`), 0 for one member. With k > 0 it is an upper confidence
/// bound: CAL (Wu et al., ICLR 2024) takes it of the cost critics as the
/// conservative cost the actor and the multiplier read
/// (`agent.cost_critic.policy_reducer`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct UcbReducerConfig {
    /// k, the conservatism: standard deviations above the mean (CAL: 0.5;
    /// 0 is the mean).
    pub k: f64,
}

impl Default for UcbReducerConfig {
    fn default() -> Self {
        UcbReducerConfig { k: 0.5 }
    }
}

/// The runtime `ucb` reducer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UpperConfidenceBound {
    /// Standard deviations above the mean.
    pub k: f64,
}

impl Stateful for UpperConfidenceBound {}

impl TargetReducer for UpperConfidenceBound {
    /// `values: [members, batch, atoms]` → `[batch, atoms]`.
    fn reduce(&self, values: &Tensor) -> Tensor {
        debug_assert_eq!(values.dim(), 3, "values must be [members, batch, atoms]");
        let mean = values.mean_dim([0i64].as_slice(), false, Kind::Float);
        if values.size()[0] < 2 || self.k == 0.0 {
            return mean;
        }
        let std = values.std_correction([0i64].as_slice(), 1, false);
        mean + std * self.k
    }
}

aec_core::plugin! {
    name: "ucb",
    summary: "Mean over members plus k sample standard deviations, atom by atom: an upper confidence bound (CAL's conservative cost, k = 0.5).",
    impl TargetReducerConfig for UcbReducerConfig {
        fn build(&self, _ctx: &BuildContext, _spec: &ReducerSpec) -> Result<Box<dyn TargetReducer>> {
            Ok(Box::new(UpperConfidenceBound { k: self.k }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::non_negative(path, "k", self.k)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// N = 3 members, B = 2 states, one atom, by hand: state 0 has values
    /// 1, 2, 6 (mean 3, sample variance ((−2)² + (−1)² + 3²)/2 = 7), state 1
    /// has 4, 4, 4 (mean 4, std 0). At k = 0.5: 3 + 0.5·√7 and 4.
    #[test]
    fn ucb_is_the_hand_computed_mean_plus_k_sample_stds() {
        let values = Tensor::from_slice(&[1.0f32, 4.0, 2.0, 4.0, 6.0, 4.0]).view([3, 2, 1]);
        let got = UpperConfidenceBound { k: 0.5 }.reduce(&values);
        assert_eq!(got.size(), vec![2, 1]);
        let expected = 3.0 + 0.5 * 7.0f64.sqrt();
        assert!((got.double_value(&[0, 0]) - expected).abs() < 1e-5);
        assert!((got.double_value(&[1, 0]) - 4.0).abs() < 1e-6);
        let one = Tensor::from_slice(&[1.5f32, -2.0]).view([1, 2, 1]);
        let single = UpperConfidenceBound { k: 0.5 }.reduce(&one);
        assert_eq!(
            Vec::<f32>::try_from(single.flatten(0, -1)).unwrap(),
            vec![1.5, -2.0]
        );
    }

    /// Brute force over nested loops on a plain array.
    fn brute_force(values: &[f32], n: usize, b: usize, atoms: usize, how: Reduction) -> Vec<f32> {
        let mut out = Vec::new();
        for j in 0..b {
            for k in 0..atoms {
                let column: Vec<f32> = (0..n).map(|i| values[(i * b + j) * atoms + k]).collect();
                out.push(match how {
                    Reduction::Min => column.iter().cloned().fold(f32::INFINITY, f32::min),
                    Reduction::Max => column.iter().cloned().fold(f32::NEG_INFINITY, f32::max),
                    Reduction::Mean => column.iter().sum::<f32>() / n as f32,
                });
            }
        }
        out
    }

    #[test]
    fn each_reducer_equals_a_brute_force_loop_on_random_values() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(4);
        for &(n, b, atoms) in &[(2, 7, 1), (10, 5, 1), (5, 3, 25), (1, 4, 2)] {
            let values: Vec<f32> = (0..n * b * atoms)
                .map(|_| rng.random_range(-5.0..5.0))
                .collect();
            let tensor = Tensor::from_slice(&values).view([n as i64, b as i64, atoms as i64]);
            for how in [Reduction::Min, Reduction::Max, Reduction::Mean] {
                let got = Vec::<f32>::try_from(how.reduce(&tensor).flatten(0, -1)).unwrap();
                let want = brute_force(&values, n, b, atoms, how);
                assert_eq!(got.len(), b * atoms);
                for (g, w) in got.iter().zip(&want) {
                    assert!((g - w).abs() < 1e-5, "{how:?} n={n}: {g} vs {w}");
                }
            }
        }
    }

    #[test]
    fn default_configs_round_trip_through_the_registry() {
        use aec_core::registry::check_default_round_trip;
        use aec_core::Role;
        for name in ["min", "max", "mean", "ucb"] {
            check_default_round_trip(Role::TargetReducer, name).unwrap();
        }
        check_default_round_trip(Role::CriticEnsemble, "mlp").unwrap();
        check_default_round_trip(Role::MultiplierController, "fixed").unwrap();
        check_default_round_trip(Role::MultiplierController, "lagrangian").unwrap();
        check_default_round_trip(Role::StartStateBuffer, "replay").unwrap();
    }

    #[test]
    fn unknown_keys_in_a_reducer_block_are_rejected() {
        let err = serde_yaml_ng::from_str::<Box<dyn TargetReducerConfig>>("{type: min, k: 3}")
            .unwrap_err()
            .to_string();
        assert!(err.contains("unknown field `k`"), "{err}");
    }
}
