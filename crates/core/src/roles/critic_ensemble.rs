//! Role: an ensemble of N critics evaluated in one batched call.

use std::fmt::Debug;

use tch::Tensor;

use crate::error::Result;
use crate::plugin::{BuildContext, PluginConfig};
use crate::precision::Precision;
use crate::state::Stateful;

/// What a critic ensemble is built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CriticSpec {
    /// The observation's dimension.
    pub obs_dim: usize,
    /// The action's dimension.
    pub act_dim: usize,
    /// The hidden layers' matmuls (`train.precision`).
    pub precision: Precision,
    /// A seed for the ensemble's own random draws after initialisation
    /// (bootstrap masks), distinct for each critic of a run.
    pub seed: u64,
}

/// Config of a [`CriticEnsemble`]; YAML `type` names the plugin.
#[typetag::serde(tag = "type")]
pub trait CriticEnsembleConfig: PluginConfig {
    /// Builds the online networks, their target copies and their optimiser.
    fn build(&self, ctx: &BuildContext, spec: &CriticSpec) -> Result<Box<dyn CriticEnsemble>>;
}

crate::plugin::role_config!(CriticEnsembleConfig, CriticEnsemble, (&CriticSpec) -> dyn CriticEnsemble);

/// N critics `(s, a) → atoms` with a target copy each, trained by their own
/// optimiser.
///
/// # Shapes
/// - `obs`: `[batch, obs_dim]`, `act`: `[batch, act_dim]`
/// - every forward returns `[members, batch, atoms]` (`atoms` = 1 for scalar
///   critics)
// ANCHOR: trait
pub trait CriticEnsemble: Stateful + Send + Debug {
    /// N, the number of members.
    fn members(&self) -> usize;

    /// Values per member and sample (1 for scalar critics).
    fn atoms(&self) -> usize;

    /// The online critics, differentiable in their parameters and inputs.
    fn forward(&self, obs: &Tensor, act: &Tensor) -> Tensor;

    /// The online critics with their parameters detached: gradients reach
    /// only the inputs. The actor loss needs nothing else, and skipping the
    /// weight gradients saves their computation.
    fn forward_input_grad(&self, obs: &Tensor, act: &Tensor) -> Tensor;

    /// The target critics, outside the autograd graph.
    fn forward_target(&self, obs: &Tensor, act: &Tensor) -> Tensor;

    /// One optimiser step on `loss` (a scalar): zero the gradients,
    /// back-propagate, update.
    fn optimize(&mut self, loss: &Tensor);

    /// Polyak averaging of the targets: `θ' ← (1 − τ) θ' + τ θ`.
    fn update_targets(&mut self, tau: f64);

    /// Per-member weights of the rows of the next loss, `[members, batch,
    /// 1]`, drawn afresh for each batch of `batch` rows: a bootstrap mask,
    /// so that the members learn from different data and their errors are
    /// less alike (Theorem 1 assumes them independent). `None`, the default:
    /// every member learns from every row.
    fn loss_weights(&mut self, _batch: usize) -> Option<Tensor> {
        None
    }
}
// ANCHOR_END: trait
