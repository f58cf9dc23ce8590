//! The learner interface, and its config registry (`agent.type`).

use std::fmt::Debug;

use crate::env::CostLimit;
use crate::error::Result;
use crate::metrics::Metrics;
use crate::replay::ReplayBuffer;
use crate::space::BoxSpace;
use crate::state::Stateful;

/// What an agent is built for.
#[derive(Clone, Debug, PartialEq)]
pub struct AgentSpec {
    pub observation_space: BoxSpace,
    pub action_space: BoxSpace,
    /// The task's cost limit; constrained agents need it.
    pub cost_limit: Option<CostLimit>,
    /// The task's time limit, used to convert per-episode budgets.
    pub max_episode_steps: Option<usize>,
    /// Seed of the agent's own random streams.
    pub seed: u64,
}

/// Config of an [`Agent`]: the YAML `agent:` block with a registered `type`.
#[typetag::serde(tag = "type")]
pub trait AgentConfig: Debug + Send + Sync {
    /// Builds the agent: networks, optimisers and plugins.
    fn build(&self, spec: &AgentSpec) -> Result<Box<dyn Agent>>;

    /// Checks value ranges; `path` is this block's key path (`agent`).
    fn validate(&self, _path: &str) -> Result<()> {
        Ok(())
    }
}

/// How to choose an action.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActMode {
    /// Sample from the policy (training).
    Explore,
    /// The policy's mode (evaluation).
    Deterministic,
}

/// An off-policy learner driven by the trainer.
pub trait Agent: Stateful + Send + Debug {
    /// An action for `obs`, in action-space units.
    fn act(&mut self, obs: &[f32], mode: ActMode) -> Vec<f32>;

    /// Called with the first observation of every training episode.
    fn observe_episode_start(&mut self, _obs: &[f32]) {}

    /// One gradient update from `replay`; reports losses and coefficients.
    fn update(&mut self, replay: &mut ReplayBuffer, metrics: &mut Metrics) -> Result<()>;

    /// The discount γ of the agent's critics; evaluation discounts the cost
    /// return with it (`eval/discounted_cost`).
    fn gamma(&self) -> f64;

    /// Names this agent reports beyond [`crate::metrics::names::ALL`], so the
    /// metrics file can give them columns from the first row.
    fn extra_metric_names(&self) -> Vec<String> {
        Vec::new()
    }
}
