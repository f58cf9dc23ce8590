//! What every agent of this crate shares, whatever its policy: the action
//! units, the two random streams, the update counter, the reward critic and
//! the optional constraint head, and the agent-trait methods that only
//! forward to them. SAC, TQC and TD3 each hold one [`AgentCore`].

use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    AgentSpec, BuildContext, ConstraintInfo, CriticSpec, CriticValues, EpisodeCost, PluginState,
    ProbeReport, ProbeSettings, Result,
};
use tch::Tensor;

use crate::action_units::ActionUnits;
use crate::constraint::{ConstraintConfig, ConstraintHead};
use crate::critic::{critic_seed, Critic, CriticConfig};

/// The slot of the reward critic: its reducer's metrics are logged under it.
pub const REWARD_SLOT: &str = "reward_critic";

/// The parts of an agent that do not depend on how it acts.
#[derive(Debug)]
pub struct AgentCore {
    /// Env units ↔ the actor's (−1, 1) units.
    pub units: ActionUnits,
    /// The action's dimension A.
    pub act_dim: usize,
    /// Exploration noise of training actions.
    pub exploration_rng: Rng,
    /// Replay sampling and the noise of updates.
    pub sampling_rng: Rng,
    /// Gradient updates done.
    pub updates: u64,
    /// The reward critic.
    pub reward: Critic,
    /// The cost critic and multiplier, when `cost_critic` is configured.
    pub constraint: Option<ConstraintHead>,
}

impl AgentCore {
    /// Builds the critics for `spec` (after the agent has built its actor,
    /// so that libtorch's seeded generator initialises the networks in a
    /// fixed order); `agent` names the agent in errors, `ctx` is the `agent`
    /// block's key path, and `gamma` converts the cost budget.
    pub fn new(
        agent: &str,
        ctx: &BuildContext,
        reward: &CriticConfig,
        cost: Option<&ConstraintConfig>,
        spec: &AgentSpec,
        gamma: f64,
    ) -> Result<Self> {
        let units = ActionUnits::new(&spec.action_space, agent)?;
        let critic_spec = CriticSpec {
            obs_dim: spec.observation_space.dim(),
            act_dim: spec.action_space.dim(),
            precision: spec.precision,
            seed: critic_seed(spec.seed, "reward_critic"),
        };
        let reward = Critic::build(
            reward,
            &ctx.child("reward_critic"),
            &critic_spec,
            REWARD_SLOT,
        )?;
        let constraint = cost
            .map(|c| ConstraintHead::new(c, &ctx.child("cost_critic"), spec, gamma))
            .transpose()?;
        Ok(AgentCore {
            units,
            act_dim: spec.action_space.dim(),
            exploration_rng: rng::stream(spec.seed, Stream::Exploration),
            sampling_rng: rng::stream(spec.seed, Stream::Sampling),
            updates: 0,
            reward,
            constraint,
        })
    }

    /// Records an episode's first observation (for the start-state buffer).
    pub fn observe_episode_start(&mut self, obs: &[f32]) {
        if let Some(head) = &mut self.constraint {
            head.observe_episode_start(obs);
        }
    }

    /// The online critics' values at env-unit `action`, the mean over atoms,
    /// `[N, B]` each.
    pub fn critic_values(&self, obs: &Tensor, action: &Tensor) -> CriticValues {
        let unit_action = self.units.to_unit(action);
        CriticValues {
            reward: self.reward.values(obs, &unit_action),
            cost: self
                .constraint
                .as_ref()
                .map(|h| h.values(obs, &unit_action)),
        }
    }

    /// The probe schedule of the constraint head, if any.
    pub fn probe_settings(&self) -> Option<ProbeSettings> {
        self.constraint
            .as_ref()
            .and_then(ConstraintHead::probe_settings)
    }

    /// Records a finished training episode (for `jc_source: recent_episodes`).
    pub fn observe_episode_end(&mut self, episode: &EpisodeCost) {
        if let Some(head) = &mut self.constraint {
            head.observe_episode_end(episode);
        }
    }

    /// What the constraint head bounds.
    pub fn constraint(&self) -> Option<ConstraintInfo> {
        self.constraint.as_ref().map(|head| ConstraintInfo {
            measure: head.describe_measure(),
            bound: head.limit(),
            cost_gamma: head.gamma(),
            per_episode: head.measure().per_episode,
            warnings: head.warnings().to_vec(),
        })
    }

    /// Feeds a probe's report to the constraint head.
    pub fn observe_probe(&mut self, report: &ProbeReport) {
        if let Some(head) = &mut self.constraint {
            head.observe_probe(report);
        }
    }

    /// Every plugin metric the critics may report, under their slots.
    pub fn metric_names(&self) -> Vec<String> {
        let mut names = self.reward.metric_names();
        if let Some(head) = &self.constraint {
            names.extend(head.metric_names());
        }
        names
    }

    /// Polyak averaging of the reward and cost targets.
    pub fn update_targets(&mut self, tau: f64) {
        self.reward.update_targets(tau);
        if let Some(head) = &mut self.constraint {
            head.update_targets(tau);
        }
    }

    /// Adds the shared state to `state`: the counter, both streams, and the
    /// critics as the part `critics`.
    pub fn save_into(&self, state: &mut PluginState) -> Result<()> {
        let mut critics = PluginState::new();
        self.reward.save_into(&mut critics, "reward", "reducer")?;
        if let Some(head) = &self.constraint {
            critics.with_part("constraint", aec_core::Stateful::state(head)?);
        }
        state
            .put("updates", self.updates)
            .put("exploration_rng", &self.exploration_rng)
            .put("sampling_rng", &self.sampling_rng)
            .with_part("critics", critics);
        Ok(())
    }

    /// Restores what [`AgentCore::save_into`] saved.
    pub fn load_from(&mut self, state: &PluginState) -> Result<()> {
        let critics = state.part("critics")?;
        self.reward.load_from(&critics, "reward", "reducer")?;
        if let Some(head) = &mut self.constraint {
            aec_core::Stateful::load_state(head, &critics.part("constraint")?)?;
        }
        self.exploration_rng = state.get("exploration_rng")?;
        self.sampling_rng = state.get("sampling_rng")?;
        self.updates = state.get("updates")?;
        Ok(())
    }
}

/// The seven `Agent` methods that an agent built on an [`AgentCore`] in a
/// field named `core` answers from it: the episode and probe observations,
/// the constraint, the critics' values and the core's metric names. Used
/// inside `impl Agent for …` (SAC and TQC, TD3).
macro_rules! forward_to_agent_core {
    () => {
        fn observe_episode_end(&mut self, episode: &aec_core::EpisodeCost) {
            self.core.observe_episode_end(episode);
        }

        fn constraint(&self) -> Option<aec_core::ConstraintInfo> {
            self.core.constraint()
        }

        fn observe_episode_start(&mut self, obs: &[f32]) {
            self.core.observe_episode_start(obs);
        }

        fn critic_values(&self, obs: &tch::Tensor, action: &tch::Tensor) -> aec_core::CriticValues {
            self.core.critic_values(obs, action)
        }

        fn probe_settings(&self) -> Option<aec_core::ProbeSettings> {
            self.core.probe_settings()
        }

        fn observe_probe(&mut self, report: &aec_core::ProbeReport) {
            self.core.observe_probe(report);
        }

        fn extra_metric_names(&self) -> Vec<String> {
            self.core.metric_names()
        }
    };
}
pub(crate) use forward_to_agent_core;
