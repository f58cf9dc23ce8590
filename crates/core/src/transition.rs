//! One environment transition, and a sampled batch of them as tensors.

use tch::Tensor;

/// One step of experience, borrowed from the trainer's buffers so that
/// pushing it into the replay buffer allocates nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transition<'a> {
    /// The observation the action was taken in.
    pub obs: &'a [f32],
    /// The action, in the env's units.
    pub action: &'a [f32],
    /// The step's reward.
    pub reward: f32,
    /// The step's cost.
    pub cost: f32,
    /// The observation after the step. On truncation it is the last real
    /// observation, not the reset one, so the target can bootstrap from it.
    pub next_obs: &'a [f32],
    /// The episode ended in a terminal state: no bootstrapping.
    pub terminated: bool,
    /// The episode was cut by a time limit: bootstrapping continues.
    pub truncated: bool,
    /// `obs` is the first observation of its episode.
    pub episode_start: bool,
}

/// A batch sampled from the replay buffer.
///
/// # Shapes
/// - `obs`, `next_obs`: `[batch, obs_dim]`
/// - `action`: `[batch, act_dim]`
/// - `reward`, `cost`, `terminated`, `truncated`: `[batch, 1]`, with the two
///   flags as 0.0/1.0 floats so they enter target formulas directly.
#[derive(Debug)]
pub struct Batch {
    /// Observations, `[batch, obs_dim]`.
    pub obs: Tensor,
    /// Actions in the env's units, `[batch, act_dim]`.
    pub action: Tensor,
    /// Rewards, `[batch, 1]`.
    pub reward: Tensor,
    /// Costs, `[batch, 1]`.
    pub cost: Tensor,
    /// Observations after the step, `[batch, obs_dim]`.
    pub next_obs: Tensor,
    /// 1.0 where the episode ended in a terminal state, `[batch, 1]`.
    pub terminated: Tensor,
    /// 1.0 where a time limit cut the episode, `[batch, 1]`.
    pub truncated: Tensor,
}

impl Batch {
    /// Number of transitions in the batch.
    pub fn len(&self) -> usize {
        self.obs.size()[0] as usize
    }

    /// Whether the batch is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
