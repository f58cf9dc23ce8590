//! The rollout: `rollout_steps / envs` steps of every env, stored env by
//! env, and generalised advantage estimation (Schulman et al. 2016) for the
//! reward and, with its own γ_c and λ_c, the cost.
//!
//! Truncation is bootstrapped as the replay buffer's targets are: a step
//! cut by a time limit, and the last step of the rollout, take the value of
//! the real next observation; a terminated step takes none.

use aec_core::{PluginState, Result};
use tch::Tensor;

/// How a stored step ended its episode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepEnd {
    /// The episode goes on.
    Continues,
    /// The episode ended in a terminal state: no bootstrap.
    Terminated,
    /// A time limit (or a lost worker) cut it: bootstrap from the next
    /// observation.
    Truncated,
}

impl StepEnd {
    fn code(self) -> u8 {
        match self {
            StepEnd::Continues => 0,
            StepEnd::Terminated => 1,
            StepEnd::Truncated => 2,
        }
    }

    fn from_code(code: u8) -> Self {
        match code {
            1 => StepEnd::Terminated,
            2 => StepEnd::Truncated,
            _ => StepEnd::Continues,
        }
    }
}

/// One env's part of the rollout, in step order. Observations are the
/// normalised ones the policy saw; actions are the actor's unclipped
/// samples, in its (−1, 1) units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EnvRollout {
    /// `[steps · O]`.
    pub obs: Vec<f32>,
    /// `[steps · A]`.
    pub actions: Vec<f32>,
    /// `[steps]`.
    pub rewards: Vec<f32>,
    /// `[steps]`.
    pub costs: Vec<f32>,
    /// `[steps]`.
    pub ends: Vec<StepEnd>,
    /// The step index and normalised next observation of every step whose
    /// value must be bootstrapped: truncated ones, and the rollout's last.
    pub bootstrap: Vec<(usize, Vec<f32>)>,
}

impl EnvRollout {
    /// Steps stored.
    pub fn len(&self) -> usize {
        self.rewards.len()
    }

    /// Whether nothing is stored.
    pub fn is_empty(&self) -> bool {
        self.rewards.is_empty()
    }
}

/// Generalised advantage estimates and value targets of one env's steps.
///
/// `values[t] = V(s_t)`; `next_values[t]` is the value the step bootstraps
/// from: 0 after a terminal state, V of the real next observation after a
/// truncation or at the rollout's end, else `values[t + 1]`. `cut[t]` stops
/// the sum at t (an episode ended there, or the rollout did):
///
/// ```text
/// δ_t = r_t + γ next_values[t] − V(s_t)                    (GAE eq. 10)
/// A_t = δ_t + γλ (1 − cut_t) A_{t+1}                       (GAE eq. 16)
/// R_t = A_t + V(s_t)                                       the value target
/// ```
pub fn gae(
    rewards: &[f32],
    values: &[f32],
    next_values: &[f32],
    cut: &[bool],
    gamma: f64,
    lambda: f64,
) -> (Vec<f32>, Vec<f32>) {
    let n = rewards.len();
    let mut advantages = vec![0.0f32; n];
    let mut running = 0.0f64;
    for t in (0..n).rev() {
        let delta =
            f64::from(rewards[t]) + gamma * f64::from(next_values[t]) - f64::from(values[t]);
        let carry = if cut[t] { 0.0 } else { running };
        running = delta + gamma * lambda * carry;
        advantages[t] = running as f32;
    }
    let returns = advantages.iter().zip(values).map(|(a, v)| a + v).collect();
    (advantages, returns)
}

/// Every env's steps of the rollout in flight.
#[derive(Clone, Debug, PartialEq)]
pub struct Rollout {
    /// One per env.
    pub envs: Vec<EnvRollout>,
    /// Steps of each env in a full rollout.
    pub steps_per_env: usize,
    obs_dim: usize,
    act_dim: usize,
}

impl Rollout {
    /// An empty rollout of `envs` envs, `steps_per_env` steps each.
    pub fn new(envs: usize, steps_per_env: usize, obs_dim: usize, act_dim: usize) -> Self {
        Rollout {
            envs: vec![EnvRollout::default(); envs],
            steps_per_env,
            obs_dim,
            act_dim,
        }
    }

    /// Stores env `env`'s step; `next_obs` (normalised) is kept when the
    /// step must bootstrap from it.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        env: usize,
        obs: &[f32],
        action: &[f32],
        reward: f32,
        cost: f32,
        end: StepEnd,
        next_obs: impl FnOnce() -> Vec<f32>,
    ) {
        let steps_per_env = self.steps_per_env;
        let part = &mut self.envs[env];
        part.obs.extend_from_slice(obs);
        part.actions.extend_from_slice(action);
        part.rewards.push(reward);
        part.costs.push(cost);
        part.ends.push(end);
        let len = part.rewards.len();
        if len > steps_per_env {
            // A step past the rollout's length (the others wait for an env
            // whose step was lost): the previous last step no longer ends
            // the rollout, so it no longer bootstraps.
            if let Some(&(t, _)) = part.bootstrap.last() {
                if t + 2 == len && part.ends[t] == StepEnd::Continues {
                    part.bootstrap.pop();
                }
            }
        }
        let bootstraps = match end {
            StepEnd::Truncated => true,
            StepEnd::Continues => len >= steps_per_env,
            StepEnd::Terminated => false,
        };
        if bootstraps {
            part.bootstrap.push((len - 1, next_obs()));
        }
    }

    /// Ends env `env`'s stored episode at its last step, bootstrapped from
    /// `next_obs`: its next step was lost with its worker.
    pub fn truncate_last(&mut self, env: usize, next_obs: Vec<f32>) {
        let part = &mut self.envs[env];
        let Some(t) = part.len().checked_sub(1) else {
            return;
        };
        if part.ends[t] != StepEnd::Continues {
            return;
        }
        part.ends[t] = StepEnd::Truncated;
        part.bootstrap.retain(|(i, _)| *i != t);
        part.bootstrap.push((t, next_obs));
    }

    /// Whether every env has its steps.
    pub fn is_full(&self) -> bool {
        self.envs.iter().all(|e| e.len() >= self.steps_per_env)
    }

    /// Steps stored, over all envs.
    pub fn len(&self) -> usize {
        self.envs.iter().map(EnvRollout::len).sum()
    }

    /// Whether nothing is stored.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Empties it for the next rollout.
    pub fn clear(&mut self) {
        for e in &mut self.envs {
            *e = EnvRollout::default();
        }
    }

    /// The observation width.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// The action width.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// Saves every env's part as tensors.
    pub fn save_into(&self, state: &mut PluginState) {
        for (i, e) in self.envs.iter().enumerate() {
            let steps = e.len() as i64;
            let codes: Vec<u8> = e.ends.iter().map(|x| x.code()).collect();
            let indices: Vec<i64> = e.bootstrap.iter().map(|(t, _)| *t as i64).collect();
            let next: Vec<f32> = e.bootstrap.iter().flat_map(|(_, o)| o.clone()).collect();
            state
                .put_tensor(
                    &format!("env{i}.obs"),
                    &Tensor::from_slice(&e.obs).view([steps, self.obs_dim as i64]),
                )
                .put_tensor(
                    &format!("env{i}.actions"),
                    &Tensor::from_slice(&e.actions).view([steps, self.act_dim as i64]),
                )
                .put_tensor(&format!("env{i}.rewards"), &Tensor::from_slice(&e.rewards))
                .put_tensor(&format!("env{i}.costs"), &Tensor::from_slice(&e.costs))
                .put_tensor(&format!("env{i}.ends"), &Tensor::from_slice(&codes))
                .put_tensor(
                    &format!("env{i}.bootstrap_steps"),
                    &Tensor::from_slice(&indices),
                )
                .put_tensor(&format!("env{i}.bootstrap_obs"), &Tensor::from_slice(&next));
        }
        state.put("envs", self.envs.len());
    }

    /// Restores what [`Rollout::save_into`] saved.
    pub fn load_from(&mut self, state: &PluginState) -> Result<()> {
        let envs: usize = state.get("envs")?;
        if envs != self.envs.len() {
            return Err(aec_core::Error::State(format!(
                "the saved rollout has {envs} envs, this run {}",
                self.envs.len()
            )));
        }
        let floats = |name: &str| -> Result<Vec<f32>> {
            Ok(Vec::<f32>::try_from(state.tensor(name)?.view([-1])).expect("f32 tensors"))
        };
        for (i, e) in self.envs.iter_mut().enumerate() {
            e.obs = floats(&format!("env{i}.obs"))?;
            e.actions = floats(&format!("env{i}.actions"))?;
            e.rewards = floats(&format!("env{i}.rewards"))?;
            e.costs = floats(&format!("env{i}.costs"))?;
            let codes = Vec::<u8>::try_from(state.tensor(&format!("env{i}.ends"))?).expect("u8");
            e.ends = codes.into_iter().map(StepEnd::from_code).collect();
            let steps = Vec::<i64>::try_from(state.tensor(&format!("env{i}.bootstrap_steps"))?)
                .expect("i64");
            let next = floats(&format!("env{i}.bootstrap_obs"))?;
            e.bootstrap = steps
                .iter()
                .zip(next.chunks(self.obs_dim.max(1)))
                .map(|(&t, o)| (t as usize, o.to_vec()))
                .collect();
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gae_matches_a_hand_computed_episode_with_a_truncation_and_a_termination() {
        // Five steps: an episode truncated at t = 1 (bootstrapping from
        // V(s'_1) = 2), a new one terminated at t = 3, and t = 4 the
        // rollout's last step (bootstrapping from V(s_5) = 1).
        let r = [1.0f32, 2.0, 0.0, 1.0, 3.0];
        let v = [0.5f32, 1.0, 0.0, 0.5, 2.0];
        let next = [1.0f32, 2.0, 0.5, 0.0, 1.0];
        let cut = [false, true, false, true, true];
        let (g, l) = (0.9, 0.5);
        let (adv, ret) = gae(&r, &v, &next, &cut, g, l);
        // δ = (1 + 0.9·1 − 0.5, 2 + 0.9·2 − 1, 0 + 0.9·0.5 − 0, 1 + 0 − 0.5, 3 + 0.9 − 2)
        //   = (1.4, 2.8, 0.45, 0.5, 1.9)
        // A_4 = 1.9; A_3 = 0.5; A_2 = 0.45 + 0.45·0.5 = 0.675;
        // A_1 = 2.8; A_0 = 1.4 + 0.45·2.8 = 2.66.
        let want = [2.66f32, 2.8, 0.675, 0.5, 1.9];
        for (a, w) in adv.iter().zip(want) {
            assert!((a - w).abs() < 1e-5, "{adv:?}");
        }
        for ((r, a), v) in ret.iter().zip(&adv).zip(v) {
            assert!((r - (a + v)).abs() < 1e-6);
        }
    }

    #[test]
    fn a_rollout_keeps_the_next_observation_of_truncated_and_last_steps_only() {
        let mut rollout = Rollout::new(1, 3, 1, 1);
        let next = |x: f32| move || vec![x];
        rollout.push(0, &[0.0], &[0.1], 1.0, 0.0, StepEnd::Truncated, next(9.0));
        rollout.push(0, &[1.0], &[0.1], 1.0, 0.0, StepEnd::Terminated, next(8.0));
        assert!(!rollout.is_full());
        rollout.push(0, &[2.0], &[0.1], 1.0, 1.0, StepEnd::Continues, next(7.0));
        assert!(rollout.is_full());
        assert_eq!(
            rollout.envs[0].bootstrap,
            vec![(0, vec![9.0]), (2, vec![7.0])]
        );
        // A step past the rollout's length (another env's was lost): the
        // step before it no longer ends the rollout, whatever ends this one.
        rollout.push(0, &[3.0], &[0.1], 1.0, 0.0, StepEnd::Terminated, next(6.0));
        assert_eq!(rollout.envs[0].bootstrap, vec![(0, vec![9.0])]);
        let mut state = PluginState::new();
        rollout.save_into(&mut state);
        let mut back = Rollout::new(1, 3, 1, 1);
        back.load_from(&state).unwrap();
        assert_eq!(back, rollout);
    }
}
