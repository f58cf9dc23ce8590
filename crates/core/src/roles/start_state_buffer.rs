//! Role: supplies the states on which Ĵc = E[C(s, π(s))] is estimated.

use std::fmt::Debug;

use tch::Tensor;

use crate::error::Result;
use crate::plugin::{BuildContext, PluginConfig};
use crate::replay::ReplayBuffer;
use crate::rng::Rng;
use crate::state::Stateful;

/// Config of a [`StartStateBuffer`]; YAML `type` names the plugin.
#[typetag::serde(tag = "type")]
pub trait StartStateBufferConfig: PluginConfig {
    /// Builds the buffer for observations of width `obs_dim`.
    fn build(&self, ctx: &BuildContext, obs_dim: usize) -> Result<Box<dyn StartStateBuffer>>;
}

crate::plugin::role_config!(StartStateBufferConfig, StartStateBuffer, (usize) -> dyn StartStateBuffer);

/// A source of states for the cost estimate: the first states of episodes
/// (FCB) or plain replay states (the usual baseline).
///
/// ```
/// use aec_core::{ReplayBuffer, StartStateBuffer, Stateful};
/// use aec_core::rng::{stream, Rng, Stream};
/// use tch::Tensor;
///
/// /// Always the last episode start seen.
/// #[derive(Debug, Default)]
/// struct LastStart { obs: Vec<f32> }
/// impl Stateful for LastStart {}
/// impl StartStateBuffer for LastStart {
///     fn observe_episode_start(&mut self, obs: &[f32]) { self.obs = obs.to_vec(); }
///     fn sample(&mut self, batch: usize, _: &mut ReplayBuffer, _: &mut Rng) -> Option<Tensor> {
///         if self.obs.is_empty() { return None; }
///         Some(Tensor::from_slice(&self.obs).view([1, -1]).repeat([batch as i64, 1]))
///     }
/// }
///
/// let mut buffer = LastStart::default();
/// let mut replay = ReplayBuffer::new(1, 2, 1);
/// let mut rng = stream(0, Stream::Sampling);
/// assert!(buffer.sample(4, &mut replay, &mut rng).is_none());
/// buffer.observe_episode_start(&[0.5, -0.5]);
/// assert_eq!(buffer.sample(4, &mut replay, &mut rng).unwrap().size(), vec![4, 2]);
/// ```
// ANCHOR: trait
pub trait StartStateBuffer: Stateful + Send + Debug {
    /// Called with the first observation of every training episode.
    fn observe_episode_start(&mut self, _obs: &[f32]) {}

    /// `batch` states, `[batch, obs_dim]`, or `None` while there are none.
    fn sample(&mut self, batch: usize, replay: &mut ReplayBuffer, rng: &mut Rng) -> Option<Tensor>;
}
// ANCHOR_END: trait
