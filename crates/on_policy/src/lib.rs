//! The on-policy learners: PPO-Lagrangian, PPO-PID, CPO, FOCOPS, CUP and
//! P3O, the rows of the paper's Tables 1 and 2 that learn from their own
//! rollouts.
//!
//! One agent ([`OnPolicyAgent`]) holds what they share: a rollout of
//! `rollout_steps` env steps over the `train.envs` vector envs, GAE for the
//! reward and the cost, a Gaussian actor with a state-independent log-std,
//! value heads V_r and V_c, observation normalisation, minibatch epochs with
//! a KL early stop, learning-rate annealing and gradient clipping. Each
//! algorithm is its `update` block ([`UpdateRule`]) and the runtime that
//! updates the policy from the rollout ([`PolicyStep`]). The multipliers are
//! the toolkit's `MultiplierController` plugins, as for the off-policy
//! constraint head; the crate names no plugin.
//!
//! - [`config`]: the shared keys; [`rules`]: the algorithm interface.
//! - [`rollout`], [`normalizer`], [`policy`], [`learner`], [`multiplier`]:
//!   the machinery.
//! - [`ppo_lag`] (and PPO-PID), [`cpo`], [`focops`], [`cup`], [`p3o`].
#![warn(missing_docs)]

pub mod agent;
pub mod config;
pub mod cpo;
pub mod cup;
pub mod focops;
pub mod learner;
pub mod multiplier;
pub mod normalizer;
pub mod p3o;
pub mod policy;
pub mod ppo_lag;
pub mod rollout;
pub mod rules;

use aec_core::plugin::BuildContext;
use aec_core::{Agent, AgentConfig, AgentSpec, Result};

pub use agent::OnPolicyAgent;
pub use config::OnPolicyConfig;
pub use cpo::CpoUpdate;
pub use cup::CupUpdate;
pub use focops::FocopsUpdate;
pub use p3o::P3oUpdate;
pub use ppo_lag::{PpoLagUpdate, PpoPidUpdate};
pub use rules::{CostEstimate, PolicyStep, UpdateRule};

/// `agent: {type: ppo_lag}`.
pub type PpoLagConfig = OnPolicyConfig<PpoLagUpdate>;
/// `agent: {type: ppo_pid}`.
pub type PpoPidConfig = OnPolicyConfig<PpoPidUpdate>;
/// `agent: {type: cpo}`.
pub type CpoConfig = OnPolicyConfig<CpoUpdate>;
/// `agent: {type: focops}`.
pub type FocopsConfig = OnPolicyConfig<FocopsUpdate>;
/// `agent: {type: cup}`.
pub type CupConfig = OnPolicyConfig<CupUpdate>;
/// `agent: {type: p3o}`.
pub type P3oConfig = OnPolicyConfig<P3oUpdate>;

/// The metrics every on-policy agent reports beside `loss/*` and
/// `constraint/*`.
pub mod metric_names {
    /// Mean KL(π_old ‖ π) over the rollout after the update.
    pub const KL: &str = "on_policy/kl";
    /// Epochs the update ran before its early stop.
    pub const EPOCHS: &str = "on_policy/epochs";
    /// The actor's learning rate of the update.
    pub const LR: &str = "on_policy/lr";
    /// The mean of the actor's log σ.
    pub const LOG_STD: &str = "on_policy/log_std";
    /// All of them, in column order.
    pub const ALL: [&str; 4] = [KL, EPOCHS, LR, LOG_STD];
}

/// Declares one on-policy agent: its YAML name, summary and metrics.
macro_rules! on_policy_agent {
    ($name:literal, $config:ty, $summary:literal, [$($metric:literal => $about:literal),* $(,)?]) => {
        aec_core::plugin! {
            name: $name,
            summary: $summary,
            metrics: [
                "on_policy/kl" => "mean KL(π_old ‖ π) over the rollout after the update",
                "on_policy/epochs" => "epochs of the update before its KL early stop",
                "on_policy/lr" => "the actor's learning rate, annealed over the run",
                "on_policy/log_std" => "the mean of the actor's state-independent log σ",
                $($metric => $about),*
            ],
            impl AgentConfig for $config {
                fn build(&self, ctx: &BuildContext, spec: &AgentSpec) -> Result<Box<dyn Agent>> {
                    Ok(Box::new(OnPolicyAgent::new(self, ctx, spec)?))
                }
            }
            impl PluginConfig {
                fn validate(&self, path: &str) -> Result<()> {
                    self.check(path)
                }
            }
        }
    };
}

on_policy_agent!(
    "ppo_lag",
    PpoLagConfig,
    "PPO-Lagrangian (Ray et al. 2019): PPO's clipped surrogate of (A_r − λA_c)/(1 + λ), λ from a MultiplierController (lagrangian) on the rollout's episode cost.",
    []
);
on_policy_agent!(
    "ppo_pid",
    PpoPidConfig,
    "PPO with a PID Lagrangian (Stooke et al. 2020): PPO-Lagrangian with λ from the pid MultiplierController.",
    []
);
on_policy_agent!(
    "cpo",
    CpoConfig,
    "Constrained Policy Optimization (Achiam et al. 2017): a trust-region step from conjugate gradients on Fisher-vector products, the dual of the linearised cost constraint, a backtracking line search.",
    [
        "cpo/case" => "the case of CPO's dual the step took: 4 and 3 the TRPO step, 2 and 1 the constrained step, 0 the recovery",
        "cpo/step_fraction" => "the fraction of the step the line search accepted (0: none)",
        "cpo/lambda" => "λ*, the trust region's dual",
    ]
);
on_policy_agent!(
    "focops",
    FocopsConfig,
    "FOCOPS (Zhang et al. 2020): fits the actor to the optimal non-parametric policy by a KL-weighted loss, ν from the episode cost, a per-state KL early stop.",
    []
);
on_policy_agent!(
    "cup",
    CupConfig,
    "Constrained Update Projection (Yang et al. 2022): a PPO improvement step on the reward, then a projection minimising KL plus the cost surrogate.",
    [
        "cup/projection_epochs" => "epochs of the projection step before its KL early stop",
        "cup/projection_kl" => "mean KL(π_{k+½} ‖ π) after the projection",
    ]
);
on_policy_agent!(
    "p3o",
    P3oConfig,
    "Penalized PPO (Zhang et al. 2022): the clipped reward surrogate plus κ·max(0, clipped cost surrogate + Ĵc − b).",
    []
);

/// Call from a binary to make sure the linker keeps this crate's agent
/// registrations.
pub fn link() {}
