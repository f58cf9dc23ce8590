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
//! 3. [`ConstraintHead::after_update`]: every `multiplier_every` updates,
//!    `Ĵc = mean C(s, π(s))` over start states and `β ← multiplier(Ĵc, b)`;
//! 4. [`ConstraintHead::update_targets`]: Polyak averaging.

use aec_core::config::clone_via_yaml;
use aec_core::defaults::{self, slots};
use aec_core::metrics::{in_slot, names};
use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    check, AgentSpec, Batch, BuildContext, CriticEnsembleConfig, CriticSpec, Error, Metrics,
    MultiplierController, MultiplierControllerConfig, PluginState, ReplayBuffer, Result,
    StartStateBuffer, StartStateBufferConfig, Stateful, TargetReducerConfig,
};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

use crate::critic::{td_target, Critic, CriticConfig, CriticSlots};

/// The slot the head's plugins fill: their metrics are logged under it.
pub const SLOT: &str = "cost_critic";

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

// ANCHOR: constraint_config
/// `agent.cost_critic`: present, it makes the agent constrained.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConstraintConfig {
    /// The cost CriticEnsemble. Default: the `cost_critic.ensemble` slot's
    /// (`{type: mlp, members: 10}` with the toolkit's default plugins).
    pub ensemble: Box<dyn CriticEnsembleConfig>,
    /// The TargetReducer of the cost target. Default: the
    /// `cost_critic.reducer` slot's (`{type: aec}`).
    pub reducer: Box<dyn TargetReducerConfig>,
    /// The MultiplierController of β. Default: the `cost_critic.multiplier`
    /// slot's (`{type: pid}`).
    pub multiplier: Box<dyn MultiplierControllerConfig>,
    /// Where Ĵc is estimated. Default: the `cost_critic.start_states`
    /// slot's (`{type: first_c_buffer}`).
    pub start_states: Box<dyn StartStateBufferConfig>,
    /// Updates between multiplier updates.
    pub multiplier_every: usize,
    /// Start states per estimate of Ĵc.
    pub multiplier_batch: usize,
    /// How the cost term enters the actor loss.
    pub actor_weighting: ActorWeighting,
    /// Environment steps between Monte-Carlo bias probes (0: never).
    pub probe_every: usize,
    /// Longest probe rollout.
    pub probe_horizon: usize,
    /// A probe keeps pairs whose missing tail weighs at most this.
    pub probe_tail_weight: f64,
}

impl Default for ConstraintConfig {
    fn default() -> Self {
        ConstraintConfig {
            ensemble: defaults::plugin(CriticSlots::COST.ensemble),
            reducer: defaults::plugin(CriticSlots::COST.reducer),
            multiplier: defaults::plugin(slots::COST_MULTIPLIER),
            start_states: defaults::plugin(slots::COST_START_STATES),
            multiplier_every: 100,
            multiplier_batch: 256,
            actor_weighting: ActorWeighting::Plain,
            probe_every: 5_000,
            probe_horizon: 1_000,
            probe_tail_weight: 0.05,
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
        self.multiplier.validate(&check::join(path, "multiplier"))?;
        self.start_states
            .validate(&check::join(path, "start_states"))?;
        check::at_least(path, "multiplier_every", self.multiplier_every, 1)?;
        check::at_least(path, "multiplier_batch", self.multiplier_batch, 1)?;
        check::at_least(path, "probe_horizon", self.probe_horizon, 1)?;
        check::closed(path, "probe_tail_weight", self.probe_tail_weight, 0.0, 1.0)
    }
}

/// The runtime head.
#[derive(Debug)]
pub struct ConstraintHead {
    critic: Critic,
    multiplier: Box<dyn MultiplierController>,
    start_states: Box<dyn StartStateBuffer>,
    config: ConstraintConfig,
    /// The limit as a bound on the discounted cost return.
    limit: f64,
    jc_estimate: Option<f64>,
    updates: u64,
    rng: Rng,
}

impl ConstraintHead {
    /// Builds the plugins for `spec`; `ctx` is the block's key path
    /// (`agent.cost_critic`), and `gamma` converts a per-episode budget into
    /// a discounted bound.
    pub fn new(
        config: &ConstraintConfig,
        ctx: &BuildContext,
        spec: &AgentSpec,
        gamma: f64,
    ) -> Result<Self> {
        let cost_limit = spec.cost_limit.ok_or_else(|| {
            Error::Env(format!(
                "{} needs a task with a cost limit, and this one has none",
                ctx.path()
            ))
        })?;
        let (obs_dim, act_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let critic_config = CriticConfig {
            ensemble: clone_via_yaml(&config.ensemble),
            reducer: clone_via_yaml(&config.reducer),
        };
        let critic = Critic::build(&critic_config, ctx, &CriticSpec { obs_dim, act_dim }, SLOT)?;
        Ok(ConstraintHead {
            critic,
            multiplier: config.multiplier.build(&ctx.child("multiplier"))?,
            start_states: config
                .start_states
                .build(&ctx.child("start_states"), obs_dim)?,
            config: config.clone(),
            limit: cost_limit.discounted(gamma, spec.max_episode_steps.unwrap_or(1000)),
            jc_estimate: None,
            updates: 0,
            rng: rng::stream(spec.seed, Stream::StartStates),
        })
    }

    /// The current β.
    pub fn beta(&self) -> f64 {
        self.multiplier.beta()
    }

    /// The limit as a discounted bound.
    pub fn limit(&self) -> f64 {
        self.limit
    }

    /// The probe schedule, or `None` when probing is off.
    pub fn probe_settings(&self) -> Option<aec_core::ProbeSettings> {
        (self.config.probe_every > 0).then_some(aec_core::ProbeSettings {
            every: self.config.probe_every,
            horizon: self.config.probe_horizon,
            tail_weight: self.config.probe_tail_weight,
        })
    }

    /// Records an episode's first observation.
    pub fn observe_episode_start(&mut self, obs: &[f32]) {
        self.start_states.observe_episode_start(obs);
    }

    /// Feeds a probe's bias to the reducer.
    pub fn observe_probe(&mut self, report: &aec_core::ProbeReport) {
        self.critic.observe_bias(report.c_bias, report.mc_cost_mean);
    }

    /// Mean over atoms of the online cost critics: `[members, batch]`.
    pub fn values(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        self.critic.values(obs, action)
    }

    /// Eq. 9 (eq. 11 for quantile critics): trains the cost critics toward
    /// `c + γ (1 − terminated) reduce(C'(s', a'))`, `[B, kept]`. `action` and
    /// `next_action` are in the actor's units, `[B, A]`. Returns the loss.
    pub fn update_critic(
        &mut self,
        batch: &Batch,
        action: &Tensor,
        next_action: &Tensor,
        gamma: f64,
    ) -> f64 {
        let next_c = self.critic.target(&batch.next_obs, next_action);
        let target = tch::no_grad(|| td_target(&batch.cost, &batch.terminated, &next_c, gamma));
        let loss = self.critic.td_loss(&batch.obs, action, &target);
        self.critic.optimize(&loss)
    }

    /// The head's term of the actor loss, `β C(s, a)` `[B, 1]`: C the mean
    /// over members and atoms, with the critics' weights detached
    /// (gradients reach `action` only). The agent adds it to its own
    /// objective, then applies [`ConstraintHead::weigh`].
    pub fn cost_term(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        self.critic.mean_value(obs, action) * self.beta()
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

    /// Counts an update; every `multiplier_every` updates, estimates Ĵc over
    /// start states with actions from `policy` (`[B, O] → [B, A]`) and
    /// updates β. Logs the constraint metrics.
    pub fn after_update(
        &mut self,
        replay: &mut ReplayBuffer,
        policy: impl FnOnce(&Tensor) -> Tensor,
        metrics: &mut Metrics,
    ) {
        self.updates += 1;
        if self.updates % self.config.multiplier_every as u64 == 0 {
            if let Some(states) =
                self.start_states
                    .sample(self.config.multiplier_batch, replay, &mut self.rng)
            {
                let jc = tch::no_grad(|| {
                    let action = policy(&states);
                    self.values(&states, &action)
                        .mean(Kind::Float)
                        .double_value(&[])
                });
                self.jc_estimate = Some(jc);
                self.multiplier.update(jc, self.limit);
                metrics.push(names::CONSTRAINT_JC_ESTIMATE, jc);
            }
        }
        metrics.push(names::CONSTRAINT_BETA, self.beta());
        metrics.scoped(SLOT, |out| self.multiplier.metrics(out));
        self.critic.metrics(metrics);
    }

    /// The names the head's plugins report, under its slot.
    pub fn metric_names(&self) -> Vec<String> {
        let mut all = self.critic.metric_names();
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
        self.critic.update_targets(tau);
    }
}

impl Stateful for ConstraintHead {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state
            .put("jc_estimate", self.jc_estimate)
            .put("updates", self.updates)
            .put("rng", &self.rng);
        self.critic.save_into(&mut state, "critic", "reducer")?;
        state
            .with_part("multiplier", self.multiplier.state()?)
            .with_part("start_states", self.start_states.state()?);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.critic.load_from(state, "critic", "reducer")?;
        self.multiplier.load_state(&state.part("multiplier")?)?;
        self.start_states.load_state(&state.part("start_states")?)?;
        self.jc_estimate = state.get("jc_estimate")?;
        self.updates = state.get("updates")?;
        self.rng = state.get("rng")?;
        Ok(())
    }
}
