//! FOCOPS, First Order Constrained Optimization in Policy Space (Zhang,
//! Vuong & Ross 2020). The optimal non-parametric policy of the
//! KL-regularised problem is `π* ∝ π_old exp((A_r − ν A_c)/λ)` (their eq.
//! 8); the actor is fitted to it by minimising, per state,
//!
//! ```text
//! L(s) = KL(π ‖ π_old)[s] − (1/λ) ρ (A_r − ν A_c)          (eq. 12)
//! ```
//!
//! averaged over the states whose KL(π ‖ π_old)[s] is at most η (the
//! per-state early stop of their Algorithm 1), minus the entropy bonus. ν
//! is updated before the policy from the rollout's cost by the
//! `MultiplierController` in `multiplier`: their eq. 13 is the gradient
//! step `ν ← clamp(ν + lr (Ĵc − b), 0, ν_max)` (`optimizer: sgd`); the
//! default steps it by Adam, as OmniSafe does. The update also stops after
//! the epoch whose mean KL exceeds `target_kl`.

use aec_core::defaults::{self, slots};
use aec_core::{
    check, BuildContext, Metrics, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

use crate::learner::{Batch, Learner};
use crate::multiplier::Multiplier;
use crate::policy::Policy;
use crate::ppo_lag::record;
use crate::rules::{CostEstimate, PolicyStep, UpdateRule};

/// `agent.update` of `focops`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FocopsUpdate {
    /// λ, the temperature of the non-parametric policy.
    pub lam: f64,
    /// η, the per-state KL above which a state leaves the loss.
    pub eta: f64,
    /// ν's controller. Default: the `on_policy.bounded_multiplier` slot's
    /// (`{type: lagrangian, lr: 0.035, beta_init: 0.001, beta_max: 2,
    /// optimizer: adam}`).
    pub multiplier: Box<dyn MultiplierControllerConfig>,
}

impl Default for FocopsUpdate {
    fn default() -> Self {
        FocopsUpdate {
            lam: 1.5,
            eta: 0.02,
            multiplier: defaults::plugin(slots::ON_POLICY_BOUNDED_LAGRANGIAN),
        }
    }
}

impl Clone for FocopsUpdate {
    fn clone(&self) -> Self {
        aec_core::config::clone_via_yaml(self)
    }
}

impl UpdateRule for FocopsUpdate {
    const TITLE: &'static str = "FOCOPS";

    fn validate(&self, path: &str) -> Result<()> {
        check::positive(path, "lam", self.lam)?;
        check::positive(path, "eta", self.eta)?;
        self.multiplier.validate(&check::join(path, "multiplier"))
    }

    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn PolicyStep>> {
        Ok(Box::new(Focops {
            lam: self.lam,
            eta: self.eta,
            multiplier: Multiplier::build(self.multiplier.as_ref(), ctx)?,
        }))
    }
}

/// The runtime: λ, η and ν's controller.
#[derive(Debug)]
pub struct Focops {
    lam: f64,
    eta: f64,
    multiplier: Multiplier,
}

/// FOCOPS' loss (eq. 12) on a minibatch under the policy `policy`, ν and
/// λ given: the mean over states of `mask · (KL(π ‖ π_old) − ρ(A_r − νA_c)/λ)`,
/// `mask` 1 where the (detached) KL is at most η.
pub fn focops_loss(mb: &Batch, policy: &Policy, nu: f64, lam: f64, eta: f64) -> Tensor {
    let kl = mb.old.kl_from(policy);
    let mask = kl.detach().le(eta).to_kind(Kind::Float);
    let advantages = &mb.reward_advantages - &mb.cost_advantages * nu;
    let per_state = &kl - mb.ratio(policy) * advantages / lam;
    (per_state * mask).mean(Kind::Float)
}

impl PolicyStep for Focops {
    fn update(
        &mut self,
        learner: &mut Learner,
        batch: &Batch,
        cost: &CostEstimate,
        metrics: &mut Metrics,
    ) -> Result<()> {
        let nu = self.multiplier.step(cost);
        let (lam, eta, entropy) = (self.lam, self.eta, learner.settings.entropy_coef);
        let s = learner.settings.clone();
        let report = learner.epochs(batch, s.epochs, s.target_kl, true, |mb, policy| {
            focops_loss(mb, policy, nu, lam, eta) - policy.entropy() * entropy
        });
        record(metrics, &report);
        self.multiplier.record(metrics, nu);
        Ok(())
    }

    fn metric_names(&self) -> Vec<String> {
        self.multiplier.metric_names()
    }
}

impl Stateful for Focops {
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
    fn focops_loss_matches_its_formula_on_fixed_numbers() {
        // π_old = N(0, 1) at both states; π = N(μ_s, 1) with μ = (0.1, 1),
        // so KL(π ‖ π_old) = μ²/2 = (0.005, 0.5): with η = 0.02 only the
        // first state counts.
        let mut mb = batch(&[1.0, 5.0], &[2.0, 0.0]);
        mb.actions = Tensor::from_slice(&[0.3f32, 0.0]).view([2, 1]);
        mb.log_prob_old = mb.old.log_prob(&mb.actions);
        let policy = Policy {
            mean: Tensor::from_slice(&[0.1f32, 1.0]).view([2, 1]),
            log_std: Tensor::from_slice(&[0.0f32]),
        };
        // ρ at a = 0.3: exp(−(0.3 − 0.1)²/2 + 0.3²/2) = exp(0.025).
        let rho = 0.025f64.exp();
        let (nu, lam) = (0.25, 1.5);
        let first = 0.005 - rho * (1.0 - nu * 2.0) / lam;
        assert!((1.0 - nu * 2.0) > 0.0, "the surrogate term counts");
        let want = first / 2.0;
        let got = focops_loss(&mb, &policy, nu, lam, 0.02).double_value(&[]);
        assert!((got - want).abs() < 1e-6, "{got} vs {want}");
    }
}
