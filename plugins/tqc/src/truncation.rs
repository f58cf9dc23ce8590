//! The `tqc_truncation` reducer: TQC's control of over-estimation. The
//! target atoms of all N1 networks are pooled and sorted, and the
//! `d · N1` largest are dropped.

use aec_core::plugin::BuildContext;
use aec_core::{Error, ReducerSpec, Result, Stateful, TargetReducer, TargetReducerConfig};
use serde::{Deserialize, Serialize};
use tch::Tensor;

// ANCHOR: truncation_config
/// `type: tqc_truncation`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TruncationReducerConfig {
    /// d, the atoms dropped per network (TQC's default: 2 of 25).
    pub drop_per_net: usize,
}

impl Default for TruncationReducerConfig {
    fn default() -> Self {
        TruncationReducerConfig { drop_per_net: 2 }
    }
}
// ANCHOR_END: truncation_config

aec_core::plugin! {
    name: "tqc_truncation",
    summary: "TQC: pools the N1*N2 target atoms, sorts them and keeps the smallest N1*(N2 - drop_per_net).",
    impl TargetReducerConfig for TruncationReducerConfig {
        fn build(&self, ctx: &BuildContext, spec: &ReducerSpec) -> Result<Box<dyn TargetReducer>> {
            if self.drop_per_net >= spec.atoms {
                return Err(Error::OutOfRange {
                    key: ctx.key("drop_per_net"),
                    value: self.drop_per_net.to_string(),
                    expected: format!(
                        "less than the ensemble's {} atoms per member, so that some atoms are kept",
                        spec.atoms
                    ),
                });
            }
            Ok(Box::new(TruncationReducer {
                kept: spec.members * (spec.atoms - self.drop_per_net),
            }))
        }
    }
}

/// The runtime reducer: keeps the `kept` smallest pooled atoms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TruncationReducer {
    kept: usize,
}

impl TruncationReducer {
    /// How many atoms the target keeps: `N1 · (N2 − d)`.
    pub fn kept(&self) -> usize {
        self.kept
    }
}

impl Stateful for TruncationReducer {}

impl TargetReducer for TruncationReducer {
    /// `values: [N1, B, N2]` → the `[B, N1·(N2 − d)]` smallest pooled atoms,
    /// ascending.
    fn reduce(&self, values: &Tensor) -> Tensor {
        let size = values.size();
        debug_assert_eq!(size.len(), 3, "values must be [members, batch, atoms]");
        let pooled = values
            .permute([1, 0, 2])
            .reshape([size[1], size[0] * size[2]]);
        let (sorted, _) = pooled.sort(1, false);
        sorted.narrow(1, 0, self.kept as i64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::registry::{check_default_round_trip, Role};
    use rand::{Rng, SeedableRng};

    #[test]
    fn truncation_equals_a_sort_and_slice_of_each_samples_pooled_atoms() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (n, b, atoms) = (5usize, 3usize, 25usize);
        let values: Vec<f32> = (0..n * b * atoms)
            .map(|_| rng.random_range(-10.0..10.0))
            .collect();
        let tensor = Tensor::from_slice(&values).view([n as i64, b as i64, atoms as i64]);
        for drop in 0..atoms {
            let reducer = TruncationReducerConfig { drop_per_net: drop }
                .build(
                    &aec_core::BuildContext::default(),
                    &ReducerSpec { members: n, atoms },
                )
                .unwrap();
            let got = reducer.reduce(&tensor);
            let kept = n * (atoms - drop);
            assert_eq!(got.size(), vec![b as i64, kept as i64]);
            for j in 0..b {
                let mut pooled: Vec<f32> = (0..n)
                    .flat_map(|i| (0..atoms).map(move |a| (i, a)))
                    .map(|(i, a)| values[(i * b + j) * atoms + a])
                    .collect();
                pooled.sort_by(f32::total_cmp);
                let row = Vec::<f32>::try_from(got.get(j as i64)).unwrap();
                assert_eq!(row, pooled[..kept], "drop {drop}, sample {j}");
            }
        }
    }

    #[test]
    fn dropping_every_atom_is_refused_with_the_key_and_the_limit() {
        let err = TruncationReducerConfig { drop_per_net: 25 }
            .build(
                &aec_core::BuildContext::default(),
                &ReducerSpec {
                    members: 5,
                    atoms: 25,
                },
            )
            .unwrap_err()
            .to_string();
        assert!(err.contains("drop_per_net") && err.contains("25"), "{err}");
    }

    #[test]
    fn default_config_round_trips_through_the_registry() {
        check_default_round_trip(Role::TargetReducer, "tqc_truncation").unwrap();
    }
}
