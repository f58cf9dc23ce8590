//! P3O, Penalized Proximal Policy Optimization (Zhang et al. 2022): PPO's
//! clipped reward surrogate plus an exact ReLU penalty of the clipped cost
//! surrogate (their eq. 9):
//!
//! ```text
//! L = −mean(min(ρA_r, clip(ρ)A_r)) − c_H H(π)
//!     + κ · max(0, mean(max(ρA_c, clip(ρ)A_c)) + Ĵc − b)
//! ```
//!
//! κ is fixed (no multiplier is learned). Ĵc − b is in the limit's units,
//! as OmniSafe's P3O takes it; the paper scales it by (1 − γ).

use aec_core::{check, BuildContext, Metrics, Result, Stateful};
use serde::{Deserialize, Serialize};
use tch::Kind;

use crate::config::OnPolicyConfig;
use crate::learner::{clipped_surrogate_loss, Batch, Learner};
use crate::ppo_lag::record;
use crate::rules::{CostEstimate, PolicyStep, UpdateRule};

/// `agent.update` of `p3o`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct P3oUpdate {
    /// PPO's ε, for both surrogates.
    pub clip: f64,
    /// κ, the penalty's weight.
    pub kappa: f64,
}

impl Default for P3oUpdate {
    fn default() -> Self {
        P3oUpdate {
            clip: 0.2,
            kappa: 20.0,
        }
    }
}

impl UpdateRule for P3oUpdate {
    const TITLE: &'static str = "P3O";

    fn adjust_defaults(config: &mut OnPolicyConfig<Self>) {
        config.epochs = 10;
    }

    fn validate(&self, path: &str) -> Result<()> {
        check::half_open(path, "clip", self.clip, f64::MIN_POSITIVE, 1.0)?;
        check::non_negative(path, "kappa", self.kappa)
    }

    fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn PolicyStep>> {
        Ok(Box::new(P3o {
            config: self.clone(),
        }))
    }
}

/// The runtime: the keys alone.
#[derive(Debug)]
pub struct P3o {
    config: P3oUpdate,
}

/// P3O's loss on a minibatch, given the ratios `ratio: [b]`, the violation
/// Ĵc − b, and the entropy term added outside.
pub fn p3o_loss(
    mb: &Batch,
    ratio: &tch::Tensor,
    clip: f64,
    kappa: f64,
    violation: f64,
) -> tch::Tensor {
    let reward = clipped_surrogate_loss(ratio, &mb.reward_advantages, clip);
    let unclipped = ratio * &mb.cost_advantages;
    let clipped = ratio.clamp(1.0 - clip, 1.0 + clip) * &mb.cost_advantages;
    let cost_surrogate = unclipped.maximum(&clipped).mean(Kind::Float);
    reward + (cost_surrogate + violation).relu() * kappa
}

impl PolicyStep for P3o {
    fn update(
        &mut self,
        learner: &mut Learner,
        batch: &Batch,
        cost: &CostEstimate,
        metrics: &mut Metrics,
    ) -> Result<()> {
        let P3oUpdate { clip, kappa } = self.config;
        let violation = cost.violation();
        let entropy = learner.settings.entropy_coef;
        let s = learner.settings.clone();
        let report = learner.epochs(batch, s.epochs, s.target_kl, true, |mb, policy| {
            p3o_loss(mb, &mb.ratio(policy), clip, kappa, violation) - policy.entropy() * entropy
        });
        record(metrics, &report);
        Ok(())
    }
}

impl Stateful for P3o {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learner::tests::batch;
    use tch::Tensor;

    #[test]
    fn p3o_loss_matches_its_formula_on_fixed_numbers() {
        let mb = batch(&[1.0, -2.0], &[0.5, -1.0]);
        let ratio = Tensor::from_slice(&[1.5f32, 0.5]);
        // Reward: min(1.5·1, 1.2·1) = 1.2; min(0.5·−2, 0.8·−2) = −1.6 →
        // loss −(1.2 − 1.6)/2 = 0.2. Cost: max(0.75, 0.6) = 0.75;
        // max(−0.5, −0.8) = −0.5 → mean 0.125. With Ĵc − b = 0.5, the
        // penalty is 20 · 0.625 = 12.5; with −1, none.
        let loss = p3o_loss(&mb, &ratio, 0.2, 20.0, 0.5).double_value(&[]);
        assert!((loss - 12.7).abs() < 1e-5, "{loss}");
        let safe = p3o_loss(&mb, &ratio, 0.2, 20.0, -1.0).double_value(&[]);
        assert!((safe - 0.2).abs() < 1e-6, "{safe}");
    }
}
