//! `type: first_c_buffer`, the paper's First C Buffer (FCB): a FIFO of the
//! first observation of every training episode. J_c is then estimated as
//! `E_{s0 ~ FCB}[C(s0, π(s0))]`, which is what the limit b bounds, instead of
//! the mean of C over replay states, most of which are not start states.
#![warn(missing_docs)]

use aec_core::plugin::BuildContext;
use aec_core::rng::Rng;
use aec_core::{
    check, Error, PluginState, ReplayBuffer, Result, StartStateBuffer, StartStateBufferConfig,
    Stateful,
};
use rand::Rng as _;
use serde::{Deserialize, Serialize};
use tch::Tensor;

// ANCHOR: plugin
/// `type: first_c_buffer`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FirstCBufferConfig {
    /// Start states kept; the oldest is dropped first.
    pub capacity: usize,
}

impl Default for FirstCBufferConfig {
    fn default() -> Self {
        FirstCBufferConfig { capacity: 10_000 }
    }
}

aec_core::plugin! {
    name: "first_c_buffer",
    summary: "FCB: a FIFO of the first observation of every episode; J_c is estimated on these states.",
    impl StartStateBufferConfig for FirstCBufferConfig {
        fn build(&self, _ctx: &BuildContext, obs_dim: usize) -> Result<Box<dyn StartStateBuffer>> {
            Ok(Box::new(FirstCBuffer::new(self.capacity, obs_dim)))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::at_least(path, "capacity", self.capacity, 1)
        }
    }
}
// ANCHOR_END: plugin

/// A ring of start observations, `[capacity, obs_dim]` in one array.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstCBuffer {
    capacity: usize,
    obs_dim: usize,
    rows: Vec<f32>,
    len: usize,
    next: usize,
}

impl FirstCBuffer {
    /// An empty buffer.
    pub fn new(capacity: usize, obs_dim: usize) -> Self {
        FirstCBuffer {
            capacity,
            obs_dim,
            rows: vec![0.0; capacity * obs_dim],
            len: 0,
            next: 0,
        }
    }

    /// Stored start states.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether none is stored.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The stored states, oldest first.
    pub fn states(&self) -> Vec<&[f32]> {
        let start = if self.len < self.capacity {
            0
        } else {
            self.next
        };
        (0..self.len)
            .map(|i| {
                let slot = (start + i) % self.capacity;
                &self.rows[slot * self.obs_dim..(slot + 1) * self.obs_dim]
            })
            .collect()
    }
}

impl StartStateBuffer for FirstCBuffer {
    fn observe_episode_start(&mut self, obs: &[f32]) {
        assert_eq!(obs.len(), self.obs_dim, "start observation width");
        let d = self.obs_dim;
        self.rows[self.next * d..(self.next + 1) * d].copy_from_slice(obs);
        self.next = (self.next + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    fn sample(
        &mut self,
        batch: usize,
        _replay: &mut ReplayBuffer,
        rng: &mut Rng,
    ) -> Option<Tensor> {
        if self.len == 0 {
            return None;
        }
        let d = self.obs_dim;
        let mut out = Vec::with_capacity(batch * d);
        for _ in 0..batch {
            let slot = rng.random_range(0..self.len);
            out.extend_from_slice(&self.rows[slot * d..(slot + 1) * d]);
        }
        Some(Tensor::from_slice(&out).view([batch as i64, d as i64]))
    }
}

impl Stateful for FirstCBuffer {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state
            .put("len", self.len)
            .put("next", self.next)
            .put_tensor("rows", &Tensor::from_slice(&self.rows));
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        let rows = Vec::<f32>::try_from(state.tensor("rows")?)?;
        if rows.len() != self.rows.len() {
            return Err(Error::State(format!(
                "first_c_buffer holds {} values, the config needs {}",
                rows.len(),
                self.rows.len()
            )));
        }
        self.rows = rows;
        self.len = state.get("len")?;
        self.next = state.get("next")?;
        Ok(())
    }
}

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations.
pub fn link() {}

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::rng::{stream, Stream};
    use aec_core::Transition;

    #[test]
    fn stores_exactly_the_episode_starts_and_wraps_at_capacity() {
        let mut fcb = FirstCBuffer::new(3, 2);
        let mut replay = ReplayBuffer::new(64, 2, 1);
        // A stream of 20 steps in episodes of 4: starts at t = 0, 4, 8, 12, 16.
        for t in 0..20u32 {
            let obs = [t as f32, -(t as f32)];
            let episode_start = t.is_multiple_of(4);
            if episode_start {
                fcb.observe_episode_start(&obs);
            }
            replay.push(&Transition {
                obs: &obs,
                action: &[0.0],
                reward: 0.0,
                cost: 0.0,
                next_obs: &obs,
                terminated: false,
                truncated: t % 4 == 3,
                episode_start,
            });
        }
        // Capacity 3 keeps the last three starts, oldest first.
        let kept: Vec<f32> = fcb.states().iter().map(|s| s[0]).collect();
        assert_eq!(kept, vec![8.0, 12.0, 16.0]);
        let mut rng = stream(0, Stream::Sampling);
        let sample = fcb.sample(50, &mut replay, &mut rng).unwrap();
        let firsts = Vec::<f32>::try_from(sample.select(1, 0)).unwrap();
        assert!(
            firsts.iter().all(|v| [8.0, 12.0, 16.0].contains(v)),
            "{firsts:?}"
        );
        assert!([8.0, 12.0, 16.0].iter().all(|v| firsts.contains(v)));
    }

    #[test]
    fn an_empty_buffer_samples_nothing_and_state_round_trips() {
        let mut fcb = FirstCBuffer::new(4, 1);
        let mut replay = ReplayBuffer::new(1, 1, 1);
        let mut rng = stream(0, Stream::Sampling);
        assert!(fcb.sample(8, &mut replay, &mut rng).is_none());
        for v in 0..6 {
            fcb.observe_episode_start(&[v as f32]);
        }
        let mut restored = FirstCBuffer::new(4, 1);
        restored.load_state(&fcb.state().unwrap()).unwrap();
        assert_eq!(restored, fcb);
        assert!(FirstCBuffer::new(5, 1)
            .load_state(&fcb.state().unwrap())
            .is_err());
    }

    #[test]
    fn default_config_round_trips_through_the_registry() {
        aec_core::registry::check_default_round_trip(
            aec_core::Role::StartStateBuffer,
            "first_c_buffer",
        )
        .unwrap();
    }
}
