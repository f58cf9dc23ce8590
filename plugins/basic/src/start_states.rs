//! The `replay` start-state buffer: plain replay states, the "w/o FCB"
//! baseline (the usual estimate E_{s~D}[C(s, π(s))]).

use aec_core::plugin::BuildContext;
use aec_core::rng::Rng;
use aec_core::{ReplayBuffer, Result, StartStateBuffer, StartStateBufferConfig, Stateful};
use serde::{Deserialize, Serialize};
use tch::Tensor;

/// `type: replay`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReplayStartStatesConfig {}

aec_core::plugin! {
    name: "replay",
    summary: "States drawn uniformly from the replay buffer (the w/o FCB baseline).",
    impl StartStateBufferConfig for ReplayStartStatesConfig {
        fn build(&self, _ctx: &BuildContext, _obs_dim: usize) -> Result<Box<dyn StartStateBuffer>> {
            Ok(Box::new(ReplayStartStates))
        }
    }
}

/// The runtime `replay` source; it keeps nothing of its own.
#[derive(Clone, Copy, Debug, Default)]
pub struct ReplayStartStates;

impl Stateful for ReplayStartStates {}

impl StartStateBuffer for ReplayStartStates {
    fn sample(&mut self, batch: usize, replay: &mut ReplayBuffer, rng: &mut Rng) -> Option<Tensor> {
        (!replay.is_empty()).then(|| replay.sample_obs(batch, rng))
    }
}
