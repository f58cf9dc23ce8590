//! `agent: { type: td3, … }`: every key and its default.

use aec_core::plugin::BuildContext;
use aec_core::{check, Agent, AgentConfig, AgentSpec, Result};
use serde::{Deserialize, Deserializer, Serialize};

use super::Td3;
use crate::actor::PolicyConfig;
use crate::constraint::ConstraintConfig;
use crate::critic::{ActorValue, CriticConfig, CriticSlots};

// ANCHOR: td3_config
/// TD3's config. Defaults follow Fujimoto et al. 2018 and CleanRL.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Td3Config {
    /// Discount γ of returns and cost returns.
    pub gamma: f64,
    /// Polyak coefficient τ of the target actor and critics.
    pub tau: f64,
    /// Transitions per gradient update.
    pub batch_size: usize,
    /// The deterministic policy network.
    pub actor: PolicyConfig,
    /// Standard deviation of the Gaussian exploration noise, in the actor's
    /// (−1, 1) units.
    pub exploration_noise: f64,
    /// Standard deviation of the target policy smoothing noise.
    pub policy_noise: f64,
    /// The smoothing noise is clipped to ±`noise_clip`.
    pub noise_clip: f64,
    /// Critic updates per actor update; the targets move with the actor.
    pub policy_delay: usize,
    /// Which reward value the actor maximises: `first` (TD3's Q_1),
    /// `reduced` or `mean`.
    pub actor_value: ActorValue,
    /// The reward critic. Default: `mlp` with 2 members and `min`, the
    /// clipped double Q.
    #[serde(deserialize_with = "reward_critic")]
    pub reward_critic: CriticConfig,
    /// The constraint head: TD3Lag, AECTD3 and relatives when present.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost_critic: Option<ConstraintConfig>,
}

impl Default for Td3Config {
    fn default() -> Self {
        Td3Config {
            gamma: 0.99,
            tau: 0.005,
            batch_size: 256,
            actor: PolicyConfig::default(),
            exploration_noise: 0.1,
            policy_noise: 0.2,
            noise_clip: 0.5,
            policy_delay: 2,
            actor_value: ActorValue::First,
            reward_critic: CriticConfig::defaults(CriticSlots::REWARD),
            cost_critic: None,
        }
    }
}
// ANCHOR_END: td3_config

/// `reward_critic` with the reward slots' defaults for what it leaves out.
fn reward_critic<'de, D: Deserializer<'de>>(
    deserializer: D,
) -> std::result::Result<CriticConfig, D::Error> {
    CriticConfig::deserialize_with_defaults(deserializer, CriticSlots::REWARD)
}

aec_core::plugin! {
    name: "td3",
    summary: "Twin Delayed DDPG: deterministic actor, target policy smoothing, delayed actor updates; with `cost_critic`, TD3Lag / AECTD3.",
    impl AgentConfig for Td3Config {
        fn build(&self, ctx: &BuildContext, spec: &AgentSpec) -> Result<Box<dyn Agent>> {
            Ok(Box::new(Td3::new(self, ctx, spec)?))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::half_open(path, "gamma", self.gamma, 0.0, 1.0)?;
            check::closed(path, "tau", self.tau, 0.0, 1.0)?;
            check::at_least(path, "batch_size", self.batch_size, 1)?;
            self.actor.validate(&check::join(path, "actor"))?;
            check::non_negative(path, "exploration_noise", self.exploration_noise)?;
            check::non_negative(path, "policy_noise", self.policy_noise)?;
            check::non_negative(path, "noise_clip", self.noise_clip)?;
            check::at_least(path, "policy_delay", self.policy_delay, 1)?;
            self.reward_critic
                .validate(&check::join(path, "reward_critic"))?;
            if let Some(cost) = &self.cost_critic {
                cost.validate(&check::join(path, "cost_critic"))?;
            }
            Ok(())
        }
    }
}
