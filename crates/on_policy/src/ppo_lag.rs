//! PPO-Lagrangian (Ray, Achiam & Amodei 2019) and PPO-PID (Stooke, Achiam
//! & Abbeel 2020): PPO's clipped surrogate (Schulman et al. 2017, eq. 7) of
//! the penalised advantage, scaled so that its size does not grow with λ:
//!
//! ```text
//! A = (A_r − λ A_c) / (1 + λ)
//! L = −mean(min(ρA, clip(ρ, 1 − ε, 1 + ε)A)) − c_H H(π)
//! ```
//!
//! λ comes from a `MultiplierController` fed with the rollout's Ĵc before
//! the policy update: `lagrangian` for PPO-Lagrangian (OmniSafe's PPOLag),
//! `pid` for PPO-PID (OmniSafe's CPPOPID). The same roles serve the
//! off-policy constraint head.

use aec_core::defaults::{self, slots};
use aec_core::metrics::names;
use aec_core::{
    check, BuildContext, Metrics, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use serde::{Deserialize, Serialize};

use crate::learner::{clipped_surrogate_loss, Batch, Learner};
use crate::multiplier::Multiplier;
use crate::rules::{CostEstimate, PolicyStep, UpdateRule};

/// `agent.update` of `ppo_lag`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PpoLagUpdate {
    /// PPO's ε.
    pub clip: f64,
    /// λ's controller. Default: the `on_policy.multiplier` slot's
    /// (`{type: lagrangian, lr: 0.035, beta_init: 0.001, optimizer: adam}`).
    pub multiplier: Box<dyn MultiplierControllerConfig>,
}

/// `agent.update` of `ppo_pid`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PpoPidUpdate {
    /// PPO's ε.
    pub clip: f64,
    /// λ's controller. Default: the `on_policy.pid` slot's (`{type: pid,
    /// beta_init: 0.001}`: OmniSafe's gains 0.1, 0.01, 0.01, delay 10).
    pub multiplier: Box<dyn MultiplierControllerConfig>,
}

impl Default for PpoLagUpdate {
    fn default() -> Self {
        PpoLagUpdate {
            clip: 0.2,
            multiplier: defaults::plugin(slots::ON_POLICY_LAGRANGIAN),
        }
    }
}

impl Default for PpoPidUpdate {
    fn default() -> Self {
        PpoPidUpdate {
            clip: 0.2,
            multiplier: defaults::plugin(slots::ON_POLICY_PID),
        }
    }
}

impl Clone for PpoLagUpdate {
    fn clone(&self) -> Self {
        aec_core::config::clone_via_yaml(self)
    }
}

impl Clone for PpoPidUpdate {
    fn clone(&self) -> Self {
        aec_core::config::clone_via_yaml(self)
    }
}

/// Checks the clip and the multiplier under `path`.
pub(crate) fn check_penalty(
    path: &str,
    clip: f64,
    multiplier: &dyn MultiplierControllerConfig,
) -> Result<()> {
    check::half_open(path, "clip", clip, f64::MIN_POSITIVE, 1.0)?;
    multiplier.validate(&check::join(path, "multiplier"))
}

impl UpdateRule for PpoLagUpdate {
    const TITLE: &'static str = "PPO-Lagrangian";

    fn validate(&self, path: &str) -> Result<()> {
        check_penalty(path, self.clip, self.multiplier.as_ref())
    }

    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn PolicyStep>> {
        PenalizedPpo::build(self.clip, self.multiplier.as_ref(), ctx)
    }
}

impl UpdateRule for PpoPidUpdate {
    const TITLE: &'static str = "PPO-PID";

    fn validate(&self, path: &str) -> Result<()> {
        check_penalty(path, self.clip, self.multiplier.as_ref())
    }

    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn PolicyStep>> {
        PenalizedPpo::build(self.clip, self.multiplier.as_ref(), ctx)
    }
}

/// The runtime of both: ε and λ's controller.
#[derive(Debug)]
pub struct PenalizedPpo {
    clip: f64,
    multiplier: Multiplier,
}

impl PenalizedPpo {
    /// The runtime of `ppo_lag` and `ppo_pid` alike.
    fn build(
        clip: f64,
        multiplier: &dyn MultiplierControllerConfig,
        ctx: &BuildContext,
    ) -> Result<Box<dyn PolicyStep>> {
        Ok(Box::new(PenalizedPpo {
            clip,
            multiplier: Multiplier::build(multiplier, ctx)?,
        }))
    }
}

/// The penalised advantage `(A_r − λ A_c) / (1 + λ)`, `[b]`.
pub fn penalized_advantages(mb: &Batch, lambda: f64) -> tch::Tensor {
    (&mb.reward_advantages - &mb.cost_advantages * lambda) / (1.0 + lambda)
}

/// Records an epoch report's shared metrics.
pub(crate) fn record(metrics: &mut Metrics, report: &crate::learner::EpochReport) {
    metrics.push(names::LOSS_ACTOR, report.actor_loss);
    metrics.push(names::LOSS_REWARD_CRITIC, report.reward_critic_loss);
    metrics.push(names::LOSS_COST_CRITIC, report.cost_critic_loss);
    metrics.push(crate::metric_names::KL, report.kl);
    metrics.push(crate::metric_names::EPOCHS, report.epochs as f64);
}

impl PolicyStep for PenalizedPpo {
    fn update(
        &mut self,
        learner: &mut Learner,
        batch: &Batch,
        cost: &CostEstimate,
        metrics: &mut Metrics,
    ) -> Result<()> {
        let lambda = self.multiplier.step(cost);
        let (clip, entropy) = (self.clip, learner.settings.entropy_coef);
        let s = learner.settings.clone();
        let report = learner.epochs(batch, s.epochs, s.target_kl, true, |mb, policy| {
            let advantages = penalized_advantages(mb, lambda);
            clipped_surrogate_loss(&mb.ratio(policy), &advantages, clip)
                - policy.entropy() * entropy
        });
        record(metrics, &report);
        self.multiplier.record(metrics, lambda);
        Ok(())
    }

    fn metric_names(&self) -> Vec<String> {
        self.multiplier.metric_names()
    }
}

impl Stateful for PenalizedPpo {
    fn state(&self) -> Result<PluginState> {
        self.multiplier.state()
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.multiplier.load_state(state)
    }
}
