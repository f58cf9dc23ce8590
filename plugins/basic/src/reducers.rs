//! The `min`, `max` and `mean` target reducers: a fixed reduction over the
//! ensemble members, atom by atom.

use aec_core::plugin::BuildContext;
use aec_core::{ReducerSpec, Result, Stateful, TargetReducer, TargetReducerConfig};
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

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
        for name in ["min", "max", "mean"] {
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
