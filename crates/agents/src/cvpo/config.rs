//! `agent: { type: cvpo, … }`: every key and its default.
//!
//! The defaults of the CVPO-specific keys are FSRL's (`fsrl/policy/cvpo.py`
//! and `fsrl/config/cvpo_cfg.py`): K = 16 samples, E-step KL 0.02 with
//! duals up to 20, M-step KL 0.005 (mean) and 0.0005 (std) with
//! multipliers up to 0.5 stepped by Adam at rate 0.1 and reset with each
//! refresh of π_old, one cost critic, τ = 0.05, actor lr 5e-4, hidden
//! [128, 128]. FSRL refreshes π_old once per collection round of ten
//! episodes, after `round(0.2 · 10 · T)` gradient steps (T the episode
//! length): 1000 for 500-step episodes, the default of `old_policy_every`;
//! the presets state theirs. The E-step's dual is solved exactly by
//! default; `e_step.solver: adam` takes FSRL's one Adam step (rate 0.02)
//! per update. The book's CVPO chapter lists where the toolkit departs
//! from FSRL, and why.

use aec_core::defaults::{self, slots};
use aec_core::plugin::BuildContext;
use aec_core::{
    check, Agent, AgentConfig, AgentSpec, CriticEnsembleConfig, Result, StartStateBufferConfig,
    TargetReducerConfig,
};
use serde::{Deserialize, Deserializer, Serialize};

use super::Cvpo;
use crate::actor::PolicyConfig;
use crate::critic::{CriticConfig, CriticSlots};

// ANCHOR: cvpo_config
/// CVPO's config (Liu et al. 2022).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CvpoConfig {
    /// Discount γ of the reward critic.
    pub gamma: f64,
    /// Polyak coefficient τ of the target critics.
    pub tau: f64,
    /// Transitions per gradient update.
    pub batch_size: usize,
    /// The Gaussian policy: tanh-bounded mean, state-dependent std.
    pub actor: PolicyConfig,
    /// The reward critic. Default: `mlp` with 2 members and `min`.
    #[serde(deserialize_with = "reward_critic")]
    pub reward_critic: CriticConfig,
    /// The cost critic, its discount and its diagnostics.
    pub cost_critic: CvpoCostConfig,
    /// The E-step: sampled actions and the KL bound of the variational
    /// policy.
    pub e_step: EStepConfig,
    /// The M-step: the decoupled trust regions of the policy fit.
    pub m_step: MStepConfig,
    /// Updates between refreshes of the old policy π_old (a copy of the
    /// actor) that the E-step samples from and the M-step's KL is measured
    /// against: a block. FSRL refreshes it after each collection round,
    /// `round(0.2 · 10 · T)` updates for T-step episodes; default 1000 (T =
    /// 500). 1 refreshes it before every update, which leaves the M-step's
    /// trust region nothing to bind across.
    pub old_policy_every: usize,
}

impl Default for CvpoConfig {
    fn default() -> Self {
        CvpoConfig {
            gamma: 0.99,
            tau: 0.05,
            batch_size: 256,
            actor: PolicyConfig {
                hidden: vec![128, 128],
                lr: 5e-4,
            },
            reward_critic: CriticConfig::defaults(CriticSlots::REWARD),
            cost_critic: CvpoCostConfig::default(),
            e_step: EStepConfig::default(),
            m_step: MStepConfig::default(),
            old_policy_every: 1000,
        }
    }
}

/// `agent.cost_critic`: CVPO's cost critic. The constraint is CVPO's own
/// (the E-step's λ), so there is no multiplier here; `ensemble` and
/// `reducer` take any plugin, `{type: aec}` included (AEC-CVPO).
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CvpoCostConfig {
    /// The cost discount γ_c. Default (`null`): a discounted limit's
    /// discount, or the agent's γ for a per-episode budget.
    pub gamma: Option<f64>,
    /// The cost CriticEnsemble. Default: `mlp` with 1 member (FSRL's one
    /// cost critic).
    pub ensemble: Box<dyn CriticEnsembleConfig>,
    /// The TargetReducer of the cost target. Default: `min`.
    pub reducer: Box<dyn TargetReducerConfig>,
    /// Where the diagnostic Ĵc = mean C(s0, π(s0)) is estimated. Default:
    /// `first_c_buffer`.
    pub start_states: Box<dyn StartStateBufferConfig>,
    /// Updates between estimates of Ĵc.
    pub jc_every: usize,
    /// Start states per estimate of Ĵc.
    pub jc_batch: usize,
    /// Environment steps between Monte-Carlo bias probes (0: never). AEC's
    /// K follows them.
    pub probe_every: usize,
    /// Longest probe rollout.
    pub probe_horizon: usize,
    /// A probe keeps pairs whose missing tail weighs at most this.
    pub probe_tail_weight: f64,
    /// Rollouts per probe, each from its own reset.
    pub probe_episodes: usize,
}

impl Default for CvpoCostConfig {
    fn default() -> Self {
        CvpoCostConfig {
            gamma: None,
            ensemble: defaults::plugin(slots::CVPO_COST_ENSEMBLE),
            reducer: defaults::plugin(slots::CVPO_COST_REDUCER),
            start_states: defaults::plugin(slots::COST_START_STATES),
            jc_every: 100,
            jc_batch: 256,
            probe_every: 5_000,
            probe_horizon: 1_000,
            probe_tail_weight: 0.05,
            probe_episodes: 4,
        }
    }
}

/// How the E-step's dual over (η, λ) is solved at each update.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DualSolver {
    /// To tolerance, by nested Newton iterations warm-started at the last
    /// solution: the weights' KL is ε and their expected cost q_c whenever
    /// the duals are interior.
    Exact,
    /// FSRL's: one Adam step on (η, λ) at rate `dual_lr` per update, from
    /// (`initial_eta`, 0), η clamped to [1e-6, `max_dual`] and λ to
    /// [0, `max_dual`] after it; λ takes about `max_dual / dual_lr`
    /// updates to cross its range.
    Adam,
}

/// How the M-step's KL multipliers step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KlDualOptimizer {
    /// FSRL's: Adam at rate `dual_lr` on the loss `α (ε − KL)`, the raw α
    /// unbounded and clipped to [0, `max_dual`] where the loss uses it.
    Adam,
    /// `α ← clip(α + lr (KL − ε), 0, max_dual)`: steps in proportion to
    /// the excess KL, which at KLs of order ε are about `lr · ε`.
    Sgd,
}

/// `agent.e_step`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EStepConfig {
    /// K: actions sampled from π_old per state.
    pub samples: usize,
    /// ε: the bound on mean_s KL(q(·|s) ‖ π_old(·|s)).
    pub kl: f64,
    /// Upper bound of the temperature η and of the cost multiplier λ.
    pub max_dual: f64,
    /// η at the first update; later updates start from the last solution.
    pub initial_eta: f64,
    /// How the dual is solved.
    pub solver: DualSolver,
    /// Adam's rate for `solver: adam` (FSRL: 0.02); unused by `exact`.
    pub dual_lr: f64,
}

impl Default for EStepConfig {
    fn default() -> Self {
        EStepConfig {
            samples: 16,
            kl: 0.02,
            max_dual: 20.0,
            initial_eta: 1.0,
            solver: DualSolver::Exact,
            dual_lr: 0.02,
        }
    }
}

/// `agent.m_step`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MStepConfig {
    /// ε_μ: the bound on the mean's KL from π_old.
    pub kl_mean: f64,
    /// ε_σ: the bound on the standard deviation's KL from π_old.
    pub kl_std: f64,
    /// The multipliers of both KL terms stay in [0, max_dual].
    pub max_dual: f64,
    /// Step size of the multipliers' updates.
    pub dual_lr: f64,
    /// How the multipliers step.
    pub dual_optimizer: KlDualOptimizer,
    /// Whether the multipliers (and their Adam moments) restart from 0 at
    /// each refresh of π_old, as FSRL's do at each collection round.
    pub reset_duals: bool,
    /// Gradient steps of the policy fit per update.
    pub iterations: usize,
}

impl Default for MStepConfig {
    fn default() -> Self {
        MStepConfig {
            kl_mean: 0.005,
            kl_std: 0.0005,
            max_dual: 0.5,
            dual_lr: 0.1,
            dual_optimizer: KlDualOptimizer::Adam,
            reset_duals: true,
            iterations: 1,
        }
    }
}
// ANCHOR_END: cvpo_config

impl Clone for CvpoCostConfig {
    fn clone(&self) -> Self {
        aec_core::config::clone_via_yaml(self)
    }
}

/// `reward_critic` with the reward slots' defaults for what it leaves out.
fn reward_critic<'de, D: Deserializer<'de>>(
    deserializer: D,
) -> std::result::Result<CriticConfig, D::Error> {
    CriticConfig::deserialize_with_defaults(deserializer, CriticSlots::REWARD)
}

impl CvpoConfig {
    /// Checks every range under `path` (`agent`).
    pub fn check(&self, path: &str) -> Result<()> {
        check::half_open(path, "gamma", self.gamma, 0.0, 1.0)?;
        check::closed(path, "tau", self.tau, 0.0, 1.0)?;
        check::at_least(path, "batch_size", self.batch_size, 1)?;
        check::at_least(path, "old_policy_every", self.old_policy_every, 1)?;
        self.actor.validate(&check::join(path, "actor"))?;
        self.reward_critic
            .validate(&check::join(path, "reward_critic"))?;
        let cost = check::join(path, "cost_critic");
        let c = &self.cost_critic;
        c.ensemble.validate(&check::join(&cost, "ensemble"))?;
        c.reducer.validate(&check::join(&cost, "reducer"))?;
        c.start_states
            .validate(&check::join(&cost, "start_states"))?;
        if let Some(gamma) = c.gamma {
            check::half_open(&cost, "gamma", gamma, f64::MIN_POSITIVE, 1.0)?;
        }
        check::at_least(&cost, "jc_every", c.jc_every, 1)?;
        check::at_least(&cost, "jc_batch", c.jc_batch, 1)?;
        check::at_least(&cost, "probe_horizon", c.probe_horizon, 1)?;
        check::at_least(&cost, "probe_episodes", c.probe_episodes, 1)?;
        check::closed(&cost, "probe_tail_weight", c.probe_tail_weight, 0.0, 1.0)?;
        let e = check::join(path, "e_step");
        check::at_least(&e, "samples", self.e_step.samples, 2)?;
        check::positive(&e, "kl", self.e_step.kl)?;
        check::positive(&e, "max_dual", self.e_step.max_dual)?;
        check::positive(&e, "dual_lr", self.e_step.dual_lr)?;
        check::closed(
            &e,
            "initial_eta",
            self.e_step.initial_eta,
            super::e_step::ETA_MIN,
            self.e_step.max_dual,
        )?;
        let m = check::join(path, "m_step");
        check::positive(&m, "kl_mean", self.m_step.kl_mean)?;
        check::positive(&m, "kl_std", self.m_step.kl_std)?;
        check::non_negative(&m, "max_dual", self.m_step.max_dual)?;
        check::non_negative(&m, "dual_lr", self.m_step.dual_lr)?;
        check::at_least(&m, "iterations", self.m_step.iterations, 1)
    }
}

aec_core::plugin! {
    name: "cvpo",
    summary: "Constrained Variational Policy Optimization: an E-step over sampled actions (dual over η, λ), an M-step fitting a Gaussian policy within KL trust regions; with `cost_critic.reducer: {type: aec}`, AEC-CVPO.",
    metrics: [
        "cvpo/eta" => "the E-step's temperature η",
        "cvpo/lambda" => "the E-step's cost multiplier λ",
        "cvpo/e_step_kl" => "mean KL of the variational policy from π_old: ε when η is interior",
        "cvpo/e_step_cost" => "mean E_q[Q_c] under the variational policy: q_c when λ is interior",
        "cvpo/ess" => "the E-step weights' mean effective sample size 1/Σ w², between 1 and K",
        "cvpo/kl_mean" => "the M-step's KL of the mean from π_old",
        "cvpo/kl_std" => "the M-step's KL of the standard deviation from π_old",
        "cvpo/alpha_mean" => "the multiplier of the mean's KL term",
        "cvpo/alpha_std" => "the multiplier of the standard deviation's KL term",
    ],
    impl AgentConfig for CvpoConfig {
        fn build(&self, ctx: &BuildContext, spec: &AgentSpec) -> Result<Box<dyn Agent>> {
            Ok(Box::new(Cvpo::new(self, ctx, spec)?))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            self.check(path)
        }
    }
}
