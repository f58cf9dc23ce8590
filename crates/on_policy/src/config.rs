//! `agent: { type: ppo_lag | ppo_pid | cpo | focops | cup | p3o, … }`: the
//! keys every on-policy agent shares, and its algorithm's own under
//! `update`.
//!
//! The defaults are OmniSafe's on-policy configs
//! (`omnisafe/configs/on-policy/<Algo>.yaml`): rollouts of 20 480 steps
//! (OmniSafe's 20 000 in whole minibatches), 40
//! epochs of minibatches of 64 (CPO 10 of 128, P3O 10), early stop at a KL
//! of 0.02 (CUP and CPO 0.01), clip 0.2, actor and critics [64, 64] with
//! tanh, learning rate 3e-4 annealed linearly to 0 (the actor's), critic
//! weight decay 0.001, gradients clipped at norm 40, γ = γ_c = 0.99, GAE
//! λ = 0.95 for both, observations normalised. The book's "On-policy
//! baselines" chapter tables where the toolkit departs from them.

use aec_core::{check, Result};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::rules::UpdateRule;

// ANCHOR: on_policy_config
/// An on-policy agent's config: the shared keys, and `update`, the
/// algorithm's own.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default, bound = "U: UpdateRule")]
pub struct OnPolicyConfig<U> {
    /// Discount γ of the reward.
    pub gamma: f64,
    /// GAE's λ of the reward advantage.
    pub gae_lambda: f64,
    /// Env steps per rollout, over all `train.envs` envs (OmniSafe's
    /// `steps_per_epoch`): a multiple of `train.envs` and of
    /// `minibatch_size`.
    pub rollout_steps: usize,
    /// Passes over the rollout per update (OmniSafe's `update_iters`).
    pub epochs: usize,
    /// Samples per minibatch.
    pub minibatch_size: usize,
    /// After each epoch, the update stops when the mean KL(π_old ‖ π) over
    /// the rollout exceeds this (`null`: never).
    pub target_kl: Option<f64>,
    /// Standardise the reward advantages over the rollout, and centre the
    /// cost advantages (OmniSafe's `standardized_rew_adv` and
    /// `standardized_cost_adv`).
    pub standardize_advantages: bool,
    /// Normalise observations by a running mean and standard deviation
    /// (saved in checkpoints), clipped to ±`obs_clip`.
    pub normalize_obs: bool,
    /// The bound of normalised observations.
    pub obs_clip: f64,
    /// Anneal the actor's learning rate linearly to 0 over `train.steps`.
    pub anneal_lr: bool,
    /// Clip the gradients of every network at this L2 norm (`null`: never).
    pub max_grad_norm: Option<f64>,
    /// Weight of the entropy bonus in the actor's loss.
    pub entropy_coef: f64,
    /// The Gaussian actor.
    pub actor: ActorConfig,
    /// The value heads V_r(s) and V_c(s).
    pub critic: ValueConfig,
    /// The cost side: its own discount and GAE λ.
    pub cost: CostAdvantageConfig,
    /// The algorithm's own keys.
    pub update: U,
}

/// `agent.actor`: a Gaussian whose mean is an MLP of the (normalised)
/// observation and whose log standard deviation is one learned vector,
/// independent of the state (OmniSafe's `gaussian_learning`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActorConfig {
    /// Hidden widths of the mean's MLP (tanh between layers).
    pub hidden: Vec<usize>,
    /// Adam's learning rate (CPO steps by its trust region instead).
    pub lr: f64,
    /// log σ before training.
    pub init_log_std: f64,
}

/// `agent.critic`: the reward and cost value heads, each an MLP to one
/// number, each with its own Adam.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ValueConfig {
    /// Hidden widths (tanh between layers).
    pub hidden: Vec<usize>,
    /// Adam's learning rate, constant.
    pub lr: f64,
    /// Weight of the squared weights (not the biases) added to the value
    /// loss (OmniSafe's `critic_norm_coef`, which also counts the biases).
    pub weight_decay: f64,
}

/// `agent.cost`: the cost advantage.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CostAdvantageConfig {
    /// γ_c of the cost returns and of the discounted episode cost a
    /// discounted limit bounds. `null`: the limit's discount, or γ.
    pub gamma: Option<f64>,
    /// GAE's λ of the cost advantage.
    pub gae_lambda: f64,
}
// ANCHOR_END: on_policy_config

impl Default for ActorConfig {
    fn default() -> Self {
        ActorConfig {
            hidden: vec![64, 64],
            lr: 3e-4,
            init_log_std: 0.0,
        }
    }
}

impl Default for ValueConfig {
    fn default() -> Self {
        ValueConfig {
            hidden: vec![64, 64],
            lr: 3e-4,
            weight_decay: 0.001,
        }
    }
}

impl Default for CostAdvantageConfig {
    fn default() -> Self {
        CostAdvantageConfig {
            gamma: None,
            gae_lambda: 0.95,
        }
    }
}

impl<U: UpdateRule> Default for OnPolicyConfig<U> {
    fn default() -> Self {
        let mut config = OnPolicyConfig {
            gamma: 0.99,
            gae_lambda: 0.95,
            rollout_steps: 20_480,
            epochs: 40,
            minibatch_size: 64,
            target_kl: Some(0.02),
            standardize_advantages: true,
            normalize_obs: true,
            obs_clip: 5.0,
            anneal_lr: true,
            max_grad_norm: Some(40.0),
            entropy_coef: 0.0,
            actor: ActorConfig::default(),
            critic: ValueConfig::default(),
            cost: CostAdvantageConfig::default(),
            update: U::default(),
        };
        U::adjust_defaults(&mut config);
        config
    }
}

impl<U: UpdateRule> OnPolicyConfig<U> {
    /// Checks every range under `path` (`agent`).
    pub fn check(&self, path: &str) -> Result<()> {
        check::half_open(path, "gamma", self.gamma, 0.0, 1.0)?;
        check::closed(path, "gae_lambda", self.gae_lambda, 0.0, 1.0)?;
        check::at_least(path, "rollout_steps", self.rollout_steps, 2)?;
        check::at_least(path, "epochs", self.epochs, 1)?;
        check::at_least(path, "minibatch_size", self.minibatch_size, 1)?;
        if !self.rollout_steps.is_multiple_of(self.minibatch_size) {
            return Err(aec_core::Error::InvalidValue {
                key: check::join(path, "rollout_steps"),
                message: format!(
                    "is {}, which does not divide into minibatches of `minibatch_size` {}: \
                     use a multiple of it, such as {} or {}",
                    self.rollout_steps,
                    self.minibatch_size,
                    (self.rollout_steps / self.minibatch_size).max(1) * self.minibatch_size,
                    (self.rollout_steps / self.minibatch_size + 1) * self.minibatch_size
                ),
            });
        }
        if let Some(kl) = self.target_kl {
            check::positive(path, "target_kl", kl)?;
        }
        check::positive(path, "obs_clip", self.obs_clip)?;
        if let Some(norm) = self.max_grad_norm {
            check::positive(path, "max_grad_norm", norm)?;
        }
        check::non_negative(path, "entropy_coef", self.entropy_coef)?;
        let actor = check::join(path, "actor");
        check::layer_widths(&actor, "hidden", &self.actor.hidden)?;
        check::positive(&actor, "lr", self.actor.lr)?;
        check::closed(&actor, "init_log_std", self.actor.init_log_std, -20.0, 2.0)?;
        let critic = check::join(path, "critic");
        check::layer_widths(&critic, "hidden", &self.critic.hidden)?;
        check::positive(&critic, "lr", self.critic.lr)?;
        check::non_negative(&critic, "weight_decay", self.critic.weight_decay)?;
        let cost = check::join(path, "cost");
        if let Some(gamma) = self.cost.gamma {
            check::half_open(&cost, "gamma", gamma, f64::MIN_POSITIVE, 1.0)?;
        }
        check::closed(&cost, "gae_lambda", self.cost.gae_lambda, 0.0, 1.0)?;
        self.update.validate(&check::join(path, "update"))
    }
}

/// What an algorithm's `update` block must be: YAML with defaults, checked
/// ranges, and the runtime it builds.
pub trait UpdateKeys:
    Serialize + DeserializeOwned + Default + Clone + std::fmt::Debug + Send + Sync + 'static
{
}

impl<T> UpdateKeys for T where
    T: Serialize + DeserializeOwned + Default + Clone + std::fmt::Debug + Send + Sync + 'static
{
}
