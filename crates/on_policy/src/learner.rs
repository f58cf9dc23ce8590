//! What every on-policy update shares: the networks and their optimisers,
//! the rollout turned into a batch (values, GAE, standardised advantages,
//! the old policy), minibatch epochs with a KL early stop, and the value
//! regression.

use aec_core::rng::Rng;
use aec_core::{PluginState, Result, Stateful};
use aec_nn::{load_store, save_store, Adam, AdamConfig};
use rand::seq::SliceRandom;
use tch::{nn, Device, Kind, Tensor};

use crate::policy::{GaussianPolicy, Policy, ValueHead};
use crate::rollout::{gae, Rollout, StepEnd};

/// The shared keys an update reads, copied out of the config.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// γ.
    pub gamma: f64,
    /// GAE λ of the reward.
    pub gae_lambda: f64,
    /// γ_c.
    pub cost_gamma: f64,
    /// GAE λ of the cost.
    pub cost_gae_lambda: f64,
    /// Passes over the rollout.
    pub epochs: usize,
    /// Samples per minibatch.
    pub minibatch_size: usize,
    /// The early stop's KL bound.
    pub target_kl: Option<f64>,
    /// Standardise A_r and centre A_c.
    pub standardize_advantages: bool,
    /// Gradient clipping.
    pub max_grad_norm: Option<f64>,
    /// Entropy bonus weight.
    pub entropy_coef: f64,
    /// The value heads' weight decay.
    pub weight_decay: f64,
}

/// The rollout as tensors, ready for the update.
///
/// # Shapes
/// B steps over all envs: `obs [B, O]`, `actions [B, A]` (unclipped, actor
/// units), `log_prob_old`, the advantages and the returns `[B]`; `old` is
/// the policy that collected the rollout (`mean [B, A]`, `log_std [A]`).
#[derive(Debug)]
pub struct Batch {
    /// Normalised observations.
    pub obs: Tensor,
    /// The sampled actions.
    pub actions: Tensor,
    /// log π_old(a|s).
    pub log_prob_old: Tensor,
    /// π_old at every state.
    pub old: Policy,
    /// Reward advantages (standardised when configured).
    pub reward_advantages: Tensor,
    /// Cost advantages (centred when configured).
    pub cost_advantages: Tensor,
    /// Reward value targets.
    pub reward_returns: Tensor,
    /// Cost value targets.
    pub cost_returns: Tensor,
}

impl Batch {
    /// Steps in the batch.
    pub fn len(&self) -> usize {
        self.obs.size()[0] as usize
    }

    /// Whether it is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The rows `index: [b]` of every field.
    pub fn rows(&self, index: &Tensor) -> Batch {
        Batch {
            obs: self.obs.index_select(0, index),
            actions: self.actions.index_select(0, index),
            log_prob_old: self.log_prob_old.index_select(0, index),
            old: Policy {
                mean: self.old.mean.index_select(0, index),
                log_std: self.old.log_std.shallow_clone(),
            },
            reward_advantages: self.reward_advantages.index_select(0, index),
            cost_advantages: self.cost_advantages.index_select(0, index),
            reward_returns: self.reward_returns.index_select(0, index),
            cost_returns: self.cost_returns.index_select(0, index),
        }
    }

    /// π(a|s) / π_old(a|s) for the policy `policy` at these states, `[b]`.
    pub fn ratio(&self, policy: &Policy) -> Tensor {
        (policy.log_prob(&self.actions) - &self.log_prob_old).exp()
    }
}

/// What a run of minibatch epochs did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EpochReport {
    /// Epochs completed (fewer than configured after an early stop).
    pub epochs: usize,
    /// The mean KL(π_old ‖ π) over the batch after the last epoch.
    pub kl: f64,
    /// The actor's loss, mean over the last epoch's minibatches.
    pub actor_loss: f64,
    /// The reward value loss, mean over the last epoch's minibatches.
    pub reward_critic_loss: f64,
    /// The cost value loss, likewise.
    pub cost_critic_loss: f64,
}

/// The networks, their optimisers and the update's random stream.
#[derive(Debug)]
pub struct Learner {
    /// The shared keys.
    pub settings: Settings,
    /// The actor's variables.
    pub actor_store: nn::VarStore,
    /// The Gaussian actor.
    pub actor: GaussianPolicy,
    /// The actor's Adam (its learning rate annealed by the agent).
    pub actor_adam: Adam,
    reward_store: nn::VarStore,
    /// V_r.
    pub reward_value: ValueHead,
    reward_adam: Adam,
    /// The weight decay's gradient coefficients over V_r's buffer, `[P_r]`:
    /// 2λ on the weight matrices, 0 on the biases.
    reward_decay: Tensor,
    cost_store: nn::VarStore,
    /// V_c.
    pub cost_value: ValueHead,
    cost_adam: Adam,
    /// Likewise over V_c's, `[P_c]`.
    cost_decay: Tensor,
    /// Minibatch order.
    pub sampling_rng: Rng,
}

impl Learner {
    /// Builds the actor, then V_r, then V_c, from libtorch's seeded
    /// generator.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        settings: Settings,
        obs_dim: usize,
        act_dim: usize,
        actor: &crate::config::ActorConfig,
        critic: &crate::config::ValueConfig,
        sampling_rng: Rng,
    ) -> Self {
        let actor_store = nn::VarStore::new(Device::Cpu);
        let policy = GaussianPolicy::new(
            &(actor_store.root() / "actor"),
            obs_dim,
            &actor.hidden,
            act_dim,
            actor.init_log_std,
        );
        let reward_store = nn::VarStore::new(Device::Cpu);
        let reward_value = ValueHead::new(&(reward_store.root() / "v_r"), obs_dim, &critic.hidden);
        let cost_store = nn::VarStore::new(Device::Cpu);
        let cost_value = ValueHead::new(&(cost_store.root() / "v_c"), obs_dim, &critic.hidden);
        let adam = |store: &nn::VarStore, lr: f64| {
            Adam::new(store.trainable_variables(), AdamConfig::with_lr(lr))
        };
        let reward_adam = adam(&reward_store, critic.lr);
        let cost_adam = adam(&cost_store, critic.lr);
        // A value head is linear layers: its weight matrices are its 2-D
        // parameters, its biases the 1-D ones.
        let decay = |adam: &Adam| {
            let twice = 2.0 * settings.weight_decay;
            adam.per_element(|i| {
                if adam.params()[i].dim() == 2 {
                    twice
                } else {
                    0.0
                }
            })
        };
        Learner {
            reward_decay: decay(&reward_adam),
            cost_decay: decay(&cost_adam),
            settings,
            actor_adam: adam(&actor_store, actor.lr),
            reward_adam,
            cost_adam,
            actor_store,
            actor: policy,
            reward_store,
            reward_value,
            cost_store,
            cost_value,
            sampling_rng,
        }
    }

    /// The rollout as a batch: values of every state and of the bootstrap
    /// observations, GAE for reward (γ, λ) and cost (γ_c, λ_c), the old
    /// policy's likelihoods, and the advantages standardised (reward) and
    /// centred (cost) over the whole rollout.
    pub fn batch(&self, rollout: &Rollout) -> Batch {
        let (obs_dim, act_dim) = (rollout.obs_dim() as i64, rollout.act_dim() as i64);
        let s = &self.settings;
        let mut obs = Vec::new();
        let mut actions = Vec::new();
        let (mut adv_r, mut adv_c, mut ret_r, mut ret_c) = (vec![], vec![], vec![], vec![]);
        tch::no_grad(|| {
            for part in &rollout.envs {
                let steps = part.len();
                if steps == 0 {
                    continue;
                }
                let states = Tensor::from_slice(&part.obs).view([steps as i64, obs_dim]);
                let next: Vec<f32> = part.bootstrap.iter().flat_map(|(_, o)| o.clone()).collect();
                let next = Tensor::from_slice(&next).view([-1, obs_dim]);
                let values = |head: &ValueHead| -> (Vec<f32>, Vec<f32>) {
                    let v = Vec::<f32>::try_from(head.values(&states)).expect("f32");
                    let boot = Vec::<f32>::try_from(head.values(&next)).expect("f32");
                    (v, boot)
                };
                let chains = |(v, boot): (Vec<f32>, Vec<f32>)| -> (Vec<f32>, Vec<f32>) {
                    let mut next_values = vec![0.0f32; steps];
                    next_values[..steps - 1].copy_from_slice(&v[1..]);
                    for (&(t, _), &b) in part.bootstrap.iter().zip(&boot) {
                        next_values[t] = b;
                    }
                    for (t, end) in part.ends.iter().enumerate() {
                        if *end == StepEnd::Terminated {
                            next_values[t] = 0.0;
                        }
                    }
                    (v, next_values)
                };
                let cut: Vec<bool> = part
                    .ends
                    .iter()
                    .enumerate()
                    .map(|(t, e)| *e != StepEnd::Continues || t + 1 == steps)
                    .collect();
                let (v, nv) = chains(values(&self.reward_value));
                let (a, r) = gae(&part.rewards, &v, &nv, &cut, s.gamma, s.gae_lambda);
                adv_r.extend(a);
                ret_r.extend(r);
                let (v, nv) = chains(values(&self.cost_value));
                let (a, r) = gae(&part.costs, &v, &nv, &cut, s.cost_gamma, s.cost_gae_lambda);
                adv_c.extend(a);
                ret_c.extend(r);
                obs.extend_from_slice(&part.obs);
                actions.extend_from_slice(&part.actions);
            }
        });
        let obs = Tensor::from_slice(&obs).view([-1, obs_dim]);
        let actions = Tensor::from_slice(&actions).view([-1, act_dim]);
        let mut reward_advantages = Tensor::from_slice(&adv_r);
        let mut cost_advantages = Tensor::from_slice(&adv_c);
        if s.standardize_advantages && adv_r.len() > 1 {
            let std = reward_advantages.std(true).double_value(&[]);
            reward_advantages =
                (&reward_advantages - reward_advantages.mean(Kind::Float)) / (std + 1e-8);
            cost_advantages = &cost_advantages - cost_advantages.mean(Kind::Float);
        }
        let old = tch::no_grad(|| self.actor.at(&obs).detach());
        let log_prob_old = tch::no_grad(|| old.log_prob(&actions));
        Batch {
            obs,
            actions,
            log_prob_old,
            old,
            reward_advantages,
            cost_advantages,
            reward_returns: Tensor::from_slice(&ret_r),
            cost_returns: Tensor::from_slice(&ret_c),
        }
    }

    /// Shuffled minibatches of `0..n`, each `[≤ minibatch_size]`.
    pub fn minibatches(&mut self, n: usize) -> Vec<Tensor> {
        let mut order: Vec<i64> = (0..n as i64).collect();
        order.shuffle(&mut self.sampling_rng);
        order
            .chunks(self.settings.minibatch_size.max(1))
            .map(Tensor::from_slice)
            .collect()
    }

    /// The mean over `batch` of KL(π_old ‖ π) under the current actor.
    pub fn kl(&self, batch: &Batch) -> f64 {
        tch::no_grad(|| {
            self.actor
                .at(&batch.obs)
                .kl_from(&batch.old)
                .mean(Kind::Float)
                .double_value(&[])
        })
    }

    /// One gradient step of the actor on `loss`, gradients clipped.
    pub fn actor_step(&mut self, loss: &Tensor) {
        self.actor_adam.zero_grad();
        loss.backward();
        self.step_actor();
    }

    /// The actor's step from the gradients it has, clipped.
    fn step_actor(&mut self) {
        if let Some(max) = self.settings.max_grad_norm {
            self.actor_adam.clip_grad_norm(max);
        }
        self.actor_adam.step();
    }

    /// The squared errors of V_r and V_c to the returns on `mb`, `[]` each.
    fn value_losses(&self, mb: &Batch) -> (Tensor, Tensor) {
        let mse = |head: &ValueHead, target: &Tensor| {
            (head.values(&mb.obs) - target).square().mean(Kind::Float)
        };
        (
            mse(&self.reward_value, &mb.reward_returns),
            mse(&self.cost_value, &mb.cost_returns),
        )
    }

    /// Each value head's step from the gradients of its squared error: the
    /// weight decay's gradient 2λθ added, clipped, Adam.
    fn step_values(&mut self) {
        let decays = self.settings.weight_decay > 0.0;
        let max = self.settings.max_grad_norm;
        for (adam, decay) in [
            (&mut self.reward_adam, &self.reward_decay),
            (&mut self.cost_adam, &self.cost_decay),
        ] {
            if decays {
                adam.add_scaled_params_to_grad(decay);
            }
            if let Some(max) = max {
                adam.clip_grad_norm(max);
            }
            adam.step();
        }
    }

    /// One gradient step of each value head on `mb`: the squared error to
    /// the returns plus `weight_decay` times the squared weights. Returns
    /// the two squared errors.
    pub fn critic_step(&mut self, mb: &Batch) -> (f64, f64) {
        let (r, c) = self.value_losses(mb);
        self.reward_adam.zero_grad();
        self.cost_adam.zero_grad();
        // The heads share no parameter: one backward pass gives each the
        // gradient of its own error.
        (&r + &c).backward();
        self.step_values();
        (r.double_value(&[]), c.double_value(&[]))
    }

    /// `epochs` passes of shuffled minibatches over `batch`. Each minibatch
    /// takes a value step (when `fit_values`) and an actor step on
    /// `loss(minibatch, π)`; after each pass the update stops early when
    /// the mean KL(π_old ‖ π) exceeds `target_kl` (`old` is `batch.old`).
    pub fn epochs(
        &mut self,
        batch: &Batch,
        epochs: usize,
        target_kl: Option<f64>,
        fit_values: bool,
        mut loss: impl FnMut(&Batch, &Policy) -> Tensor,
    ) -> EpochReport {
        let mut report = EpochReport::default();
        for _ in 0..epochs {
            let (mut actor, mut vr, mut vc, mut count) = (0.0, 0.0, 0.0, 0usize);
            for index in self.minibatches(batch.len()) {
                let mb = batch.rows(&index);
                let policy = self.actor.at(&mb.obs);
                let l = loss(&mb, &policy);
                actor += l.double_value(&[]);
                if fit_values {
                    // The actor's loss reads no value head (the advantages
                    // are fixed numbers) and the heads read no actor
                    // parameter, so one backward pass over the sum gives
                    // all three networks their own gradients.
                    let (r, c) = self.value_losses(&mb);
                    self.reward_adam.zero_grad();
                    self.cost_adam.zero_grad();
                    self.actor_adam.zero_grad();
                    (&l + &r + &c).backward();
                    self.step_values();
                    self.step_actor();
                    vr += r.double_value(&[]);
                    vc += c.double_value(&[]);
                } else {
                    self.actor_step(&l);
                }
                count += 1;
            }
            let n = count.max(1) as f64;
            report.epochs += 1;
            report.actor_loss = actor / n;
            if fit_values {
                report.reward_critic_loss = vr / n;
                report.cost_critic_loss = vc / n;
            }
            report.kl = self.kl(batch);
            if target_kl.is_some_and(|bound| report.kl > bound) {
                break;
            }
        }
        report
    }

    /// `epochs` passes of value steps alone (CPO's critics).
    pub fn fit_values(&mut self, batch: &Batch, epochs: usize) -> (f64, f64) {
        let (mut last_r, mut last_c) = (0.0, 0.0);
        for _ in 0..epochs {
            let (mut vr, mut vc, mut count) = (0.0, 0.0, 0usize);
            for index in self.minibatches(batch.len()) {
                let (r, c) = self.critic_step(&batch.rows(&index));
                vr += r;
                vc += c;
                count += 1;
            }
            last_r = vr / count.max(1) as f64;
            last_c = vc / count.max(1) as f64;
        }
        (last_r, last_c)
    }

    /// Saves the networks, the optimisers and the random stream.
    pub fn save_into(&self, state: &mut PluginState) -> Result<()> {
        save_store(state, "actor", &self.actor_store);
        save_store(state, "v_r", &self.reward_store);
        save_store(state, "v_c", &self.cost_store);
        state
            .with_part("actor_adam", self.actor_adam.state()?)
            .with_part("v_r_adam", self.reward_adam.state()?)
            .with_part("v_c_adam", self.cost_adam.state()?)
            .put("sampling_rng", &self.sampling_rng);
        Ok(())
    }

    /// Restores what [`Learner::save_into`] saved.
    pub fn load_from(&mut self, state: &PluginState) -> Result<()> {
        use aec_core::Stateful;
        load_store(state, "actor", &self.actor_store)?;
        load_store(state, "v_r", &self.reward_store)?;
        load_store(state, "v_c", &self.cost_store)?;
        self.actor_adam.load_state(&state.part("actor_adam")?)?;
        self.reward_adam.load_state(&state.part("v_r_adam")?)?;
        self.cost_adam.load_state(&state.part("v_c_adam")?)?;
        self.sampling_rng = state.get("sampling_rng")?;
        Ok(())
    }
}

/// PPO's clipped surrogate loss (Schulman et al. 2017, eq. 7) of
/// advantages `advantages: [b]`: `−mean(min(ρA, clip(ρ, 1 − ε, 1 + ε)A))`.
pub fn clipped_surrogate_loss(ratio: &Tensor, advantages: &Tensor, clip: f64) -> Tensor {
    let unclipped = ratio * advantages;
    let clipped = ratio.clamp(1.0 - clip, 1.0 + clip) * advantages;
    -unclipped.minimum(&clipped).mean(Kind::Float)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A batch of one-dimensional zero states and actions, π_old = N(0, 1),
    /// with the given advantages, for checking losses on fixed numbers.
    pub(crate) fn batch(adv_r: &[f32], adv_c: &[f32]) -> Batch {
        let n = adv_r.len() as i64;
        let zeros = |shape: &[i64]| Tensor::zeros(shape, (Kind::Float, Device::Cpu));
        let old = Policy {
            mean: zeros(&[n, 1]),
            log_std: zeros(&[1]),
        };
        Batch {
            obs: zeros(&[n, 1]),
            actions: zeros(&[n, 1]),
            log_prob_old: old.log_prob(&zeros(&[n, 1])),
            old,
            reward_advantages: Tensor::from_slice(adv_r),
            cost_advantages: Tensor::from_slice(adv_c),
            reward_returns: zeros(&[n]),
            cost_returns: zeros(&[n]),
        }
    }

    #[test]
    fn the_clipped_surrogate_matches_its_formula() {
        let ratio = Tensor::from_slice(&[1.5f32, 0.5, 1.0]);
        let adv = Tensor::from_slice(&[1.0f32, -2.0, 3.0]);
        // min(1.5, 1.2) = 1.2; min(−1, −1.6) = −1.6; 3 → −(1.2 − 1.6 + 3)/3.
        let loss = clipped_surrogate_loss(&ratio, &adv, 0.2).double_value(&[]);
        assert!((loss + 2.6 / 3.0).abs() < 1e-6, "{loss}");
    }
}
