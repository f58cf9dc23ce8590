//! `type: trimmed_mean`: a TargetReducer between `min` and `mean`. For each
//! sample and atom it sorts the N members' values, drops the `trim` lowest
//! and the `trim` highest, and averages the rest.

use aec_core::plugin::BuildContext;
use aec_core::{ReducerSpec, Result, Stateful, TargetReducer, TargetReducerConfig};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

// ANCHOR: config
/// The YAML block `{type: trimmed_mean, trim: 1}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrimmedMeanConfig {
    /// Members dropped from each end; 2·trim must be less than N.
    pub trim: usize,
}

impl Default for TrimmedMeanConfig {
    fn default() -> Self {
        TrimmedMeanConfig { trim: 1 }
    }
}
// ANCHOR_END: config

// ANCHOR: register
aec_core::plugin! {
    name: "trimmed_mean",
    summary: "Mean over members after dropping the `trim` lowest and highest, atom by atom.",
    impl TargetReducerConfig for TrimmedMeanConfig {
        fn build(&self, ctx: &BuildContext, spec: &ReducerSpec) -> Result<Box<dyn TargetReducer>> {
            if 2 * self.trim >= spec.members {
                let why = format!("2·trim must be below the ensemble's {} members", spec.members);
                return Err(ctx.invalid("trim", why));
            }
            Ok(Box::new(TrimmedMean {
                trim: self.trim,
                kept: spec.members - 2 * self.trim,
            }))
        }
    }
}
// ANCHOR_END: register

// ANCHOR: runtime
/// The runtime reducer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TrimmedMean {
    trim: usize,
    kept: usize,
}

/// Nothing to save: the reducer does not adapt.
impl Stateful for TrimmedMean {}

impl TargetReducer for TrimmedMean {
    /// `values: [N, B, atoms]` → `[B, atoms]`.
    fn reduce(&self, values: &Tensor) -> Tensor {
        let (sorted, _) = values.sort(0, false);
        sorted
            .narrow(0, self.trim as i64, self.kept as i64)
            .mean_dim([0i64].as_slice(), false, Kind::Float)
    }
}
// ANCHOR_END: runtime

#[cfg(test)]
mod tests {
    use super::*;

    fn build(trim: usize, members: usize) -> Result<Box<dyn TargetReducer>> {
        let ctx = BuildContext::new("agent.cost_critic.reducer");
        TrimmedMeanConfig { trim }.build(&ctx, &ReducerSpec { members, atoms: 1 })
    }

    #[test]
    fn trimmed_mean_drops_each_end_and_averages_the_rest() {
        // One sample, five members 7, −3, 100, 2, 4: without −3 and 100 the
        // mean is (2 + 4 + 7)/3.
        let values = Tensor::from_slice(&[7.0f32, -3.0, 100.0, 2.0, 4.0]).view([5, 1, 1]);
        let got = build(1, 5).unwrap().reduce(&values).double_value(&[0, 0]);
        assert!((got - 13.0 / 3.0).abs() < 1e-6, "{got}");
        // trim 0 is the plain mean.
        let got = build(0, 5).unwrap().reduce(&values).double_value(&[0, 0]);
        assert!((got - 22.0).abs() < 1e-6, "{got}");
    }

    #[test]
    fn trimming_every_member_is_refused_with_the_key() {
        let err = build(2, 4).unwrap_err().to_string();
        assert!(
            err.contains("`agent.cost_critic.reducer.trim`") && err.contains("4 members"),
            "{err}"
        );
    }
}
