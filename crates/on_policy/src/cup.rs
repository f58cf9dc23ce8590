//! CUP, Constrained Update Projection (Yang et al. 2022), two steps per
//! rollout:
//!
//! 1. **Improvement**: PPO's clipped surrogate of the reward advantage
//!    alone, with the value heads' steps, to π_{k+½} (their eq. 12);
//! 2. **Projection**: from π_{k+½}, minimise
//!    `mean(ν · (1 − γλ)/(1 − γ) · ρ A_c + KL(π ‖ π_{k+½})[s])`
//!    (their eq. 13), ρ the ratio to the policy that collected the
//!    rollout, ν from the `MultiplierController` (updated from Ĵc first),
//!    stopping after the epoch whose mean KL(π_{k+½} ‖ π) exceeds
//!    `target_kl`.

use aec_core::defaults::{self, slots};
use aec_core::{BuildContext, Metrics, MultiplierControllerConfig, PluginState, Result, Stateful};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

use crate::config::OnPolicyConfig;
use crate::learner::{clipped_surrogate_loss, Batch, Learner};
use crate::multiplier::Multiplier;
use crate::policy::Policy;
use crate::ppo_lag::record;
use crate::rules::{CostEstimate, PolicyStep, UpdateRule};

/// CUP's own metrics.
pub mod metric_names {
    /// Epochs of the projection step.
    pub const PROJECTION_EPOCHS: &str = "cup/projection_epochs";
    /// Mean KL(π_{k+½} ‖ π) after the projection.
    pub const PROJECTION_KL: &str = "cup/projection_kl";
}

/// `agent.update` of `cup`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CupUpdate {
    /// PPO's ε of the improvement step.
    pub clip: f64,
    /// ν's controller. Default: the `on_policy.bounded_multiplier` slot's
    /// (`{type: lagrangian, lr: 0.035, beta_init: 0.001, beta_max: 2,
    /// optimizer: adam}`).
    pub multiplier: Box<dyn MultiplierControllerConfig>,
}

impl Default for CupUpdate {
    fn default() -> Self {
        CupUpdate {
            clip: 0.2,
            multiplier: defaults::plugin(slots::ON_POLICY_BOUNDED_LAGRANGIAN),
        }
    }
}

impl Clone for CupUpdate {
    fn clone(&self) -> Self {
        aec_core::config::clone_via_yaml(self)
    }
}

impl UpdateRule for CupUpdate {
    const TITLE: &'static str = "CUP";

    fn adjust_defaults(config: &mut OnPolicyConfig<Self>) {
        config.target_kl = Some(0.01);
    }

    fn validate(&self, path: &str) -> Result<()> {
        crate::ppo_lag::check_penalty(path, self.clip, self.multiplier.as_ref())
    }

    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn PolicyStep>> {
        Ok(Box::new(Cup {
            clip: self.clip,
            multiplier: Multiplier::build(self.multiplier.as_ref(), ctx)?,
        }))
    }
}

/// The runtime: ε and ν's controller.
#[derive(Debug)]
pub struct Cup {
    clip: f64,
    multiplier: Multiplier,
}

/// The projection's loss (eq. 13) on a minibatch whose `old` is π_{k+½}:
/// `mean(ν coef ρ A_c + KL(π ‖ π_{k+½}))`, ρ against the rollout's policy.
pub fn projection_loss(mb: &Batch, policy: &Policy, nu: f64, coef: f64) -> Tensor {
    let cost = mb.ratio(policy) * &mb.cost_advantages * (nu * coef);
    (cost + mb.old.kl_from(policy)).mean(Kind::Float)
}

impl PolicyStep for Cup {
    fn update(
        &mut self,
        learner: &mut Learner,
        batch: &Batch,
        cost: &CostEstimate,
        metrics: &mut Metrics,
    ) -> Result<()> {
        let nu = self.multiplier.step(cost);
        let (clip, entropy) = (self.clip, learner.settings.entropy_coef);
        let s = learner.settings.clone();
        let improvement = learner.epochs(batch, s.epochs, s.target_kl, true, |mb, policy| {
            clipped_surrogate_loss(&mb.ratio(policy), &mb.reward_advantages, clip)
                - policy.entropy() * entropy
        });
        // π_{k+½} is the projection's reference; the ratio stays the
        // rollout policy's.
        let halfway = Batch {
            old: tch::no_grad(|| learner.actor.at(&batch.obs).detach()),
            obs: batch.obs.shallow_clone(),
            actions: batch.actions.shallow_clone(),
            log_prob_old: batch.log_prob_old.shallow_clone(),
            reward_advantages: batch.reward_advantages.shallow_clone(),
            cost_advantages: batch.cost_advantages.shallow_clone(),
            reward_returns: batch.reward_returns.shallow_clone(),
            cost_returns: batch.cost_returns.shallow_clone(),
        };
        let coef = (1.0 - s.gamma * s.gae_lambda) / (1.0 - s.gamma);
        let projection = learner.epochs(&halfway, s.epochs, s.target_kl, false, |mb, policy| {
            projection_loss(mb, policy, nu, coef)
        });
        record(metrics, &improvement);
        self.multiplier.record(metrics, nu);
        metrics.push(metric_names::PROJECTION_EPOCHS, projection.epochs as f64);
        metrics.push(metric_names::PROJECTION_KL, projection.kl);
        Ok(())
    }

    fn metric_names(&self) -> Vec<String> {
        let mut all = vec![
            metric_names::PROJECTION_EPOCHS.to_string(),
            metric_names::PROJECTION_KL.to_string(),
        ];
        all.extend(self.multiplier.metric_names());
        all
    }
}

impl Stateful for Cup {
    fn state(&self) -> Result<PluginState> {
        self.multiplier.state()
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.multiplier.load_state(state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learner::tests::batch;

    #[test]
    fn the_projection_loss_matches_its_formula_on_fixed_numbers() {
        // At π = π_{k+½} = the rollout's policy, ρ = 1 and the KL is 0:
        // the loss is ν coef mean(A_c) = 0.5 · 5.95 · 1.5.
        let mb = batch(&[0.0, 0.0], &[1.0, 2.0]);
        let same = mb.old.detach();
        let got = projection_loss(&mb, &same, 0.5, 5.95).double_value(&[]);
        assert!((got - 0.5 * 5.95 * 1.5).abs() < 1e-5, "{got}");
        // Moving the mean by 1 adds KL(N(1, 1) ‖ N(0, 1)) = ½ at each state,
        // and ρ at a = 0 becomes e^{−½}.
        let moved = Policy {
            mean: Tensor::from_slice(&[1.0f32, 1.0]).view([2, 1]),
            log_std: Tensor::from_slice(&[0.0f32]),
        };
        let rho = (-0.5f64).exp();
        let want = 0.5 * 5.95 * rho * 1.5 + 0.5;
        let got = projection_loss(&mb, &moved, 0.5, 5.95).double_value(&[]);
        assert!((got - want).abs() < 1e-5, "{got} vs {want}");
    }
}
