//! How an algorithm plugs into the on-policy agent: its `update` keys
//! ([`UpdateRule`]) and the runtime that turns a batch into a policy update
//! ([`PolicyStep`]).

use std::fmt::Debug;

use aec_core::{BuildContext, Metrics, Result, Stateful};

use crate::config::{OnPolicyConfig, UpdateKeys};
use crate::learner::{Batch, Learner};

/// The constraint's state at an update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CostEstimate {
    /// Ĵc: the mean cost of the episodes that ended during the rollout
    /// (undiscounted for a per-episode budget, discounted at γ_c from the
    /// episode's start for a discounted limit); the last rollout's when
    /// none ended; `None` before any episode has.
    pub jc: Option<f64>,
    /// The limit b on that measure.
    pub limit: f64,
}

impl CostEstimate {
    /// Ĵc − b; before any episode has ended, −b (no cost seen yet).
    pub fn violation(&self) -> f64 {
        self.jc.unwrap_or(0.0) - self.limit
    }
}

/// An algorithm's `update` block.
pub trait UpdateRule: UpdateKeys {
    /// Its name in messages ("PPO-Lagrangian").
    const TITLE: &'static str;

    /// Changes the shared defaults where the algorithm's own differ
    /// (OmniSafe's CPO: 10 epochs of 128, KL 0.01, critic lr 1e-3).
    fn adjust_defaults(_config: &mut OnPolicyConfig<Self>) {}

    /// Checks ranges under `path` (`agent.update`).
    fn validate(&self, path: &str) -> Result<()>;

    /// Checks the shared keys the algorithm needs (`path` is `agent`).
    fn check_config(_config: &OnPolicyConfig<Self>, _path: &str) -> Result<()> {
        Ok(())
    }

    /// The runtime; `ctx` is the `agent.update` block's path.
    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn PolicyStep>>;
}

/// An algorithm's policy update from a rollout's batch.
pub trait PolicyStep: Stateful + Send + Debug {
    /// Updates the multiplier (if any) from `cost`, then the actor (and,
    /// through `learner`, the value heads) on `batch`; reports
    /// `loss/actor`, the value losses, `constraint/beta` and its own.
    fn update(
        &mut self,
        learner: &mut Learner,
        batch: &Batch,
        cost: &CostEstimate,
        metrics: &mut Metrics,
    ) -> Result<()>;

    /// The names it reports beyond the shared ones, in column order.
    fn metric_names(&self) -> Vec<String> {
        Vec::new()
    }
}
