//! Role: collapses an ensemble's target values into the learning target.

use std::fmt::Debug;

use tch::Tensor;

use crate::error::Result;
use crate::metrics::Metrics;
use crate::plugin::{BuildContext, PluginConfig};
use crate::state::Stateful;

/// The ensemble a reducer is built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReducerSpec {
    /// N, the ensemble's members.
    pub members: usize,
    /// Atoms per member: 1 for scalar critics.
    pub atoms: usize,
}

/// What a Monte-Carlo probe (eq. 7) tells a reducer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BiasFeedback {
    /// The mean of (critic − Monte-Carlo return) over members and visited
    /// pairs.
    pub bias: f64,
    /// The mean Monte-Carlo return over those pairs.
    pub mc_mean: f64,
    /// A magnitude of the returns that cannot vanish, for controllers that
    /// work on a relative bias: for the cost critic, the limit on the
    /// critic's measure, or the discounted return of a unit cost per step
    /// when the limit is 0.
    pub scale: f64,
    /// The standard error of `bias` across the probe's rollouts; 0 when
    /// unknown (one rollout).
    pub standard_error: f64,
}

/// Config of a [`TargetReducer`]; YAML `type` names the plugin.
#[typetag::serde(tag = "type")]
pub trait TargetReducerConfig: PluginConfig {
    /// Builds the reducer for an ensemble of this shape.
    fn build(&self, ctx: &BuildContext, spec: &ReducerSpec) -> Result<Box<dyn TargetReducer>>;
}

crate::plugin::role_config!(TargetReducerConfig, TargetReducer, (&ReducerSpec) -> dyn TargetReducer);

/// Reduces `[members, batch, atoms]` target values to `[batch, kept]`: the
/// learning target of every member (kept = 1 for a scalar target, more for a
/// distributional one). A reducer may adapt from bias feedback (AEC's K).
///
/// ```
/// use aec_core::{TargetReducer, Stateful};
/// use tch::Tensor;
///
/// /// Keeps the first member's values.
/// #[derive(Debug)]
/// struct First;
/// impl Stateful for First {}
/// impl TargetReducer for First {
///     fn reduce(&self, values: &Tensor) -> Tensor { values.get(0) }
/// }
///
/// let values = Tensor::from_slice(&[1.0f32, 2.0, 3.0, 4.0]).view([2, 2, 1]);
/// let target = First.reduce(&values);
/// assert_eq!(target.size(), vec![2, 1]);
/// assert_eq!(target.double_value(&[1, 0]), 2.0);
/// ```
// ANCHOR: trait
pub trait TargetReducer: Stateful + Send + Debug {
    /// `values: [members, batch, atoms]` → `[batch, kept]`.
    fn reduce(&self, values: &Tensor) -> Tensor;

    /// Feedback from the Monte-Carlo probe (eq. 7). Reducers that do not
    /// adapt ignore it.
    fn observe_bias(&mut self, _feedback: &BiasFeedback) {}

    /// The names [`TargetReducer::metrics`] may report, so that the metrics
    /// file has their columns from the first row. The agent prefixes them
    /// with the slot the reducer fills (`cost_critic/aec/k`).
    fn metric_names(&self) -> Vec<&'static str> {
        Vec::new()
    }

    /// Values to log, under the names of [`TargetReducer::metric_names`]
    /// (e.g. `aec/k`).
    fn metrics(&self, _out: &mut Metrics) {}
}
// ANCHOR_END: trait
