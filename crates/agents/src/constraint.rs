//! The constraint head: a cost critic and a Lagrange multiplier that turn any
//! off-policy agent into a constrained one (the paper's "Apply AEC and FCB to
//! Off-Policy Algorithm" section).
//!
//! It holds four plugins: a cost `CriticEnsemble`, its `TargetReducer` (AEC
//! or a fixed reduction), a `MultiplierController` for β, and a
//! `StartStateBuffer` for the estimate Ĵc. An agent calls it at four points
//! of its update:
//!
//! 1. [`ConstraintHead::update_critic`]: the cost target (eq. 9; eq. 11
//!    with quantile critics) `y_c = c + γ (1 − terminated) reduce(C'(s', a'))`,
//!    `a'` the agent's next action, and the critic's loss (the sum over
//!    members of the squared error, or the quantile Huber loss against the
//!    kept atoms);
//! 2. [`ConstraintHead::cost_term`]: the cost term of the actor loss
//!    (eq. 10) `β C(s, π(s))`, C the mean over members and atoms, which the
//!    agent adds to its own objective, then [`ConstraintHead::weigh`];
//! 3. [`ConstraintHead::after_update`]: every `jc_every` updates,
//!    the estimate Ĵc and `β ← multiplier(Ĵc, b)`;
//! 4. [`ConstraintHead::update_targets`]: Polyak averaging.
//!
//! **The cost measure.** The cost critic has its own discount γ_c
//! (`gamma`, FOCOPS' c_gamma), used by its target, the probe's cost returns
//! and Ĵc. Ĵc comes from one of two sources ([`JcSource`]): the critic at
//! start states, `mean C(s0, π(s0))` (FCB, the paper's), a discounted
//! estimate; or the cost of the most recent training episodes, which
//! measures a per-episode budget itself. A discounted limit is compared at
//! its own discount, and a γ_c that differs from it is refused.

use aec_core::config::clone_via_yaml;
use aec_core::defaults::{self, slots};
use aec_core::metrics::{in_slot, names};
use std::collections::VecDeque;

use aec_core::{
    check, AgentSpec, Batch, BuildContext, CriticEnsembleConfig, EpisodeCost, LimitKind, Metrics,
    MultiplierController, MultiplierControllerConfig, PluginState, ProbeReport, ProbeSettings,
    ReplayBuffer, Result, StartStateBufferConfig, Stateful, TargetReducer, TargetReducerConfig,
};
use serde::{Deserialize, Serialize};
use tch::Tensor;

use crate::cost_side::{CostSide, CostSideSettings};
use crate::critic::{CriticConfig, CriticSlots};

pub use crate::cost_side::SLOT;

/// How the cost term enters the actor loss.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActorWeighting {
    /// `α log π − Q + β C` (eq. 10), the default.
    Plain,
    /// `α log π + (−Q + β C) / (1 + β)`: the reward and cost terms keep a
    /// bounded scale however large β grows; the entropy term is not scaled,
    /// so α keeps its meaning.
    Normalized,
}

/// Where the estimate Ĵc that β follows comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JcSource {
    /// `recent_episodes` for a per-episode budget, `start_states` for a
    /// discounted limit.
    Auto,
    /// `mean C(s0, π(s0))` over the start-state buffer's states: a
    /// discounted estimate at γ_c. A per-episode budget is then spread
    /// evenly over the episode (see `CostLimit::spread_over`).
    StartStates,
    /// The mean cost of the last `recent_episodes` training episodes, from
    /// their start: the undiscounted sum for a per-episode budget, the sum
    /// discounted at γ_c for a discounted limit. It measures the training
    /// (stochastic) policy, which is what the budget bounds; OmniSafe's and
    /// FSRL's off-policy Lagrangians update this way.
    RecentEpisodes,
}

// ANCHOR: constraint_config
/// `agent.cost_critic`: present, it makes the agent constrained.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConstraintConfig {
    /// The cost discount γ_c of the critic's target, the probe's cost
    /// returns and Ĵc. Default (`null`): the discount of a discounted limit,
    /// so that Ĵc and the limit are on one measure; for a per-episode
    /// budget, the agent's γ, since β then follows the episodes' own cost
    /// and the critic only shapes the actor's gradient.
    pub gamma: Option<f64>,
    /// Where Ĵc comes from.
    pub jc_source: JcSource,
    /// Episodes averaged by `jc_source: recent_episodes`.
    pub recent_episodes: usize,
    /// The cost CriticEnsemble. Default: the `cost_critic.ensemble` slot's
    /// (`{type: mlp, members: 10}` with the toolkit's default plugins).
    pub ensemble: Box<dyn CriticEnsembleConfig>,
    /// The TargetReducer of the cost target. Default: the
    /// `cost_critic.reducer` slot's (`{type: aec}`).
    pub reducer: Box<dyn TargetReducerConfig>,
    /// The reduction over members of the cost value the actor's term and
    /// the start-state Ĵc read. Default (`null`): the mean over members;
    /// CAL's `{type: ucb, k: 0.5}` makes both conservative without
    /// inflating the critic's own target. Written out only when set.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub policy_reducer: Option<Box<dyn TargetReducerConfig>>,
    /// The MultiplierController of β. Default: the `cost_critic.multiplier`
    /// slot's (`{type: pid}`).
    pub multiplier: Box<dyn MultiplierControllerConfig>,
    /// Where Ĵc is estimated. Default: the `cost_critic.start_states`
    /// slot's (`{type: first_c_buffer}`).
    pub start_states: Box<dyn StartStateBufferConfig>,
    /// Updates between estimates of Ĵc, each followed by an update of β
    /// (`multiplier_every` before; the old name is still read).
    #[serde(alias = "multiplier_every")]
    pub jc_every: usize,
    /// Start states per estimate of Ĵc (`multiplier_batch` before).
    #[serde(alias = "multiplier_batch")]
    pub jc_batch: usize,
    /// How the cost term enters the actor loss.
    pub actor_weighting: ActorWeighting,
    /// Environment steps between Monte-Carlo bias probes (0: never).
    pub probe_every: usize,
    /// Longest probe rollout.
    pub probe_horizon: usize,
    /// A probe keeps pairs whose missing tail weighs at most this.
    pub probe_tail_weight: f64,
    /// Rollouts per probe, each from its own reset; their spread gives the
    /// bias's standard error, which AEC's dead band reads.
    pub probe_episodes: usize,
}

impl Default for ConstraintConfig {
    fn default() -> Self {
        ConstraintConfig {
            gamma: None,
            jc_source: JcSource::Auto,
            recent_episodes: 10,
            ensemble: defaults::plugin(CriticSlots::COST.ensemble),
            reducer: defaults::plugin(CriticSlots::COST.reducer),
            policy_reducer: None,
            multiplier: defaults::plugin(slots::COST_MULTIPLIER),
            start_states: defaults::plugin(slots::COST_START_STATES),
            jc_every: 100,
            jc_batch: 256,
            actor_weighting: ActorWeighting::Plain,
            probe_every: 5_000,
            probe_horizon: 1_000,
            probe_tail_weight: 0.05,
            probe_episodes: 4,
        }
    }
}
// ANCHOR_END: constraint_config

impl Clone for ConstraintConfig {
    fn clone(&self) -> Self {
        clone_via_yaml(self)
    }
}

impl ConstraintConfig {
    /// Checks ranges under `path` (`agent.cost_critic`).
    pub fn validate(&self, path: &str) -> Result<()> {
        self.ensemble.validate(&check::join(path, "ensemble"))?;
        self.reducer.validate(&check::join(path, "reducer"))?;
        if let Some(policy_reducer) = &self.policy_reducer {
            policy_reducer.validate(&check::join(path, "policy_reducer"))?;
        }
        self.multiplier.validate(&check::join(path, "multiplier"))?;
        self.start_states
            .validate(&check::join(path, "start_states"))?;
        if let Some(gamma) = self.gamma {
            check::half_open(path, "gamma", gamma, f64::MIN_POSITIVE, 1.0)?;
        }
        check::at_least(path, "recent_episodes", self.recent_episodes, 1)?;
        check::at_least(path, "jc_every", self.jc_every, 1)?;
        check::at_least(path, "jc_batch", self.jc_batch, 1)?;
        check::at_least(path, "probe_horizon", self.probe_horizon, 1)?;
        check::at_least(path, "probe_episodes", self.probe_episodes, 1)?;
        check::closed(path, "probe_tail_weight", self.probe_tail_weight, 0.0, 1.0)
    }

    /// The keys the head shares with CVPO's cost side.
    pub(crate) fn cost_side(&self) -> CostSideSettings {
        CostSideSettings {
            gamma: self.gamma,
            critic: CriticConfig {
                ensemble: clone_via_yaml(&self.ensemble),
                reducer: clone_via_yaml(&self.reducer),
            },
            start_states: clone_via_yaml(&self.start_states),
            jc_every: self.jc_every,
            jc_batch: self.jc_batch,
            probe: ProbeSettings {
                every: self.probe_every,
                horizon: self.probe_horizon,
                tail_weight: self.probe_tail_weight,
                episodes: self.probe_episodes,
            },
        }
    }
}

/// What the head bounds and how: the limit on the measure Ĵc is on.
#[derive(Clone, Debug, PartialEq)]
pub struct Measure {
    /// γ_c.
    pub gamma: f64,
    /// The source, `auto` resolved.
    pub source: JcSource,
    /// The limit on Ĵc's scale: b itself, or a per-episode budget spread
    /// over the episode for a discounted estimate.
    pub bound: f64,
    /// Whether Ĵc is an undiscounted per-episode cost.
    pub per_episode: bool,
    /// The factor Ĵc and the bound are multiplied by before they reach the
    /// multiplier: 1, or for a per-episode cost `(1 − γ_c^T)/((1 − γ_c) T)`,
    /// which puts an episode's cost on the scale of the discounted critic
    /// (a cost spread evenly over T steps has that discounted value). Both
    /// sides of Ĵc ≤ b scale alike, so the constraint is unchanged, and the
    /// multiplier's gains mean the same whatever the measure.
    pub multiplier_scale: f64,
}

impl Measure {
    /// The measure in words, for `summary.json` and the start of a run.
    pub fn describe(&self, recent_episodes: usize) -> String {
        match (self.source, self.per_episode) {
            (JcSource::RecentEpisodes, true) => {
                format!("cost per episode, mean of the last {recent_episodes} training episodes")
            }
            (JcSource::RecentEpisodes, false) => format!(
                "cost return discounted at {}, mean of the last {recent_episodes} training episodes",
                self.gamma
            ),
            _ => format!(
                "cost return discounted at {}, estimated at start states as C(s0, pi(s0))",
                self.gamma
            ),
        }
    }
}

/// The runtime head.
#[derive(Debug)]
pub struct ConstraintHead {
    /// The cost critic, its start states, Ĵc's schedule and the probe.
    cost: CostSide,
    multiplier: Box<dyn MultiplierController>,
    /// `policy_reducer`, built for the cost ensemble's shape.
    policy_reducer: Option<Box<dyn TargetReducer>>,
    config: ConstraintConfig,
    measure: Measure,
    warnings: Vec<String>,
    recent: VecDeque<EpisodeCost>,
}

impl ConstraintHead {
    /// Builds the plugins for `spec`; `ctx` is the block's key path
    /// (`agent.cost_critic`), and `gamma` the agent's discount, γ_c's
    /// default for a per-episode budget.
    pub fn new(
        config: &ConstraintConfig,
        ctx: &BuildContext,
        spec: &AgentSpec,
        gamma: f64,
    ) -> Result<Self> {
        let cost = CostSide::new(&config.cost_side(), ctx, spec, gamma)?;
        let cost_limit = *cost.limit();
        let cost_gamma = cost.gamma();
        let per_episode_budget = cost_limit.kind == LimitKind::PerEpisode;
        let source = match config.jc_source {
            JcSource::Auto if per_episode_budget => JcSource::RecentEpisodes,
            JcSource::Auto => JcSource::StartStates,
            chosen => chosen,
        };
        let episode_steps = spec.max_episode_steps.unwrap_or(1000);
        let mut warnings = Vec::new();
        let bound = match source {
            JcSource::StartStates => {
                warnings.extend(cost_limit.horizon_warning(cost_gamma, episode_steps));
                cost.discounted_bound()
            }
            _ => cost_limit.limit,
        };
        let policy_reducer = match &config.policy_reducer {
            Some(reducer) => {
                Some(reducer.build(&ctx.child("policy_reducer"), &cost.critic().reducer_spec())?)
            }
            None => None,
        };
        Ok(ConstraintHead {
            multiplier: config.multiplier.build(&ctx.child("multiplier"))?,
            policy_reducer,
            cost,
            config: config.clone(),
            measure: Measure {
                gamma: cost_gamma,
                source,
                bound,
                per_episode: source == JcSource::RecentEpisodes && per_episode_budget,
                multiplier_scale: if source == JcSource::RecentEpisodes && per_episode_budget {
                    let t = episode_steps.max(1) as f64;
                    (1.0 - cost_gamma.powf(t)) / ((1.0 - cost_gamma) * t)
                } else {
                    1.0
                },
            },
            warnings,
            recent: VecDeque::new(),
        })
    }

    /// What the head bounds: γ_c, the source of Ĵc and the limit on it.
    pub fn measure(&self) -> &Measure {
        &self.measure
    }

    /// [`Measure::describe`] with this head's settings.
    pub fn describe_measure(&self) -> String {
        self.measure.describe(self.config.recent_episodes)
    }

    /// Warnings about the configuration, for the start of a run.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Records a finished training episode, for `jc_source: recent_episodes`.
    pub fn observe_episode_end(&mut self, episode: &EpisodeCost) {
        self.recent.push_back(*episode);
        if self.recent.len() > self.config.recent_episodes {
            self.recent.pop_front();
        }
    }

    /// Ĵc from the configured source, or `None` while it has nothing.
    fn estimate(
        &mut self,
        replay: &mut ReplayBuffer,
        policy: impl FnOnce(&Tensor) -> Tensor,
    ) -> Option<f64> {
        match self.measure.source {
            JcSource::RecentEpisodes => {
                let per_episode = self.measure.per_episode;
                let costs: Vec<f64> = self
                    .recent
                    .iter()
                    .map(|e| {
                        if per_episode {
                            e.cost
                        } else {
                            e.discounted_cost
                        }
                    })
                    .collect();
                (!costs.is_empty()).then(|| costs.iter().sum::<f64>() / costs.len() as f64)
            }
            _ => self
                .cost
                .estimate_at_start_states(replay, policy, self.policy_reducer.as_deref()),
        }
    }

    /// The current β.
    pub fn beta(&self) -> f64 {
        self.multiplier.beta()
    }

    /// The limit on Ĵc's measure.
    pub fn limit(&self) -> f64 {
        self.measure.bound
    }

    /// γ_c.
    pub fn gamma(&self) -> f64 {
        self.measure.gamma
    }

    /// The probe schedule, or `None` when probing is off.
    pub fn probe_settings(&self) -> Option<ProbeSettings> {
        self.cost.probe_settings()
    }

    /// Records an episode's first observation.
    pub fn observe_episode_start(&mut self, obs: &[f32]) {
        self.cost.observe_episode_start(obs);
    }

    /// Feeds a probe's bias to the reducer.
    pub fn observe_probe(&mut self, report: &ProbeReport) {
        self.cost.observe_probe(report);
    }

    /// Mean over atoms of the online cost critics: `[members, batch]`.
    pub fn values(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        self.cost.critic().values(obs, action)
    }

    /// Eq. 9 (eq. 11 for quantile critics): trains the cost critics toward
    /// `c + γ_c (1 − terminated) reduce(C'(s', a'))`, `[B, kept]`. `action`
    /// and `next_action` are in the actor's units, `[B, A]`. Returns the loss.
    pub fn update_critic(&mut self, batch: &Batch, action: &Tensor, next_action: &Tensor) -> f64 {
        self.cost.update_critic(batch, action, next_action)
    }

    /// The head's term of the actor loss, `β C(s, a)` `[B, 1]`: C the mean
    /// over members and atoms (or `policy_reducer`'s value), with the
    /// critics' weights detached (gradients reach `action` only). The agent
    /// adds it to its own objective, then applies [`ConstraintHead::weigh`].
    pub fn cost_term(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        let critic = self.cost.critic();
        let value = match &self.policy_reducer {
            Some(reducer) => critic.value_by(reducer.as_ref(), obs, action),
            None => critic.mean_value(obs, action),
        };
        value * self.beta()
    }

    /// The configured weighting of the actor's task objective `β C − V`
    /// (`[B, 1]`): unchanged (`plain`, eq. 10) or divided by `1 + β`
    /// (`normalized`).
    pub fn weigh(&self, objective: Tensor) -> Tensor {
        match self.config.actor_weighting {
            ActorWeighting::Plain => objective,
            ActorWeighting::Normalized => objective / (1.0 + self.beta()),
        }
    }

    /// Counts an update; every `jc_every` updates, estimates Ĵc over
    /// start states with actions from `policy` (`[B, O] → [B, A]`) and
    /// updates β. Logs the constraint metrics.
    pub fn after_update(
        &mut self,
        replay: &mut ReplayBuffer,
        policy: impl FnOnce(&Tensor) -> Tensor,
        metrics: &mut Metrics,
    ) {
        if self.cost.count_update() {
            if let Some(jc) = self.estimate(replay, policy) {
                let scale = self.measure.multiplier_scale;
                self.multiplier
                    .update(jc * scale, self.measure.bound * scale);
                self.cost.record_jc(jc, metrics);
            }
        }
        metrics.push(names::CONSTRAINT_BETA, self.beta());
        metrics.scoped(SLOT, |out| self.multiplier.metrics(out));
        self.cost.critic_metrics(metrics);
    }

    /// The names the head's plugins report, under its slot.
    pub fn metric_names(&self) -> Vec<String> {
        let mut all = self.cost.metric_names();
        all.extend(
            self.multiplier
                .metric_names()
                .into_iter()
                .map(|name| in_slot(SLOT, name)),
        );
        all
    }

    /// Polyak averaging of the target cost critics.
    pub fn update_targets(&mut self, tau: f64) {
        self.cost.update_targets(tau);
    }
}

impl Stateful for ConstraintHead {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        self.cost.save_into(&mut state)?;
        state.put(
            "recent",
            self.recent
                .iter()
                .map(|e| (e.cost, e.discounted_cost, e.steps))
                .collect::<Vec<_>>(),
        );
        state.with_part("multiplier", self.multiplier.state()?);
        if let Some(reducer) = &self.policy_reducer {
            state.with_part("policy_reducer", reducer.state()?);
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.cost.load_from(state)?;
        self.multiplier.load_state(&state.part("multiplier")?)?;
        if let Some(reducer) = &mut self.policy_reducer {
            reducer.load_state(&state.part("policy_reducer")?)?;
        }
        let recent: Vec<(f64, f64, usize)> = state.get("recent")?;
        self.recent = recent
            .into_iter()
            .map(|(cost, discounted_cost, steps)| EpisodeCost {
                cost,
                discounted_cost,
                steps,
            })
            .collect();
        Ok(())
    }
}
