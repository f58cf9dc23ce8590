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
//!    `a'` the agent's next action, and [`critic_loss`] (the sum over members
//!    of the squared error, or the quantile Huber loss against the kept
//!    atoms);
//! 2. [`ConstraintHead::actor_loss`]: the actor loss with the cost term
//!    (eq. 10) `E[α log π − Q + β C(s, π(s))]`, C the mean over members;
//! 3. [`ConstraintHead::after_update`]: every `multiplier_every` updates,
//!    `Ĵc = mean C(s, π(s))` over start states and `β ← multiplier(Ĵc, b)`;
//! 4. [`ConstraintHead::update_targets`]: Polyak averaging.

use aec_core::config::clone_via_yaml;
use aec_core::metrics::names;
use aec_core::registry::Role;
use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    check, AgentSpec, Batch, CriticEnsemble, CriticEnsembleConfig, CriticSpec, Error, Metrics,
    MultiplierController, MultiplierControllerConfig, PluginState, ReducerSpec, ReplayBuffer,
    Result, StartStateBuffer, StartStateBufferConfig, Stateful, TargetReducer, TargetReducerConfig,
};
use serde::{Deserialize, Serialize};

use crate::critic_terms::critic_loss;
use tch::{Kind, Tensor};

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
    /// The cost CriticEnsemble. Default: `{type: mlp, members: 10}`.
    pub ensemble: Box<dyn CriticEnsembleConfig>,
    /// The TargetReducer of the cost target. Default: `{type: aec}`.
    pub reducer: Box<dyn TargetReducerConfig>,
    /// The MultiplierController of β. Default: `{type: pid}`.
    pub multiplier: Box<dyn MultiplierControllerConfig>,
    /// Where Ĵc is estimated. Default: `{type: first_c_buffer}`.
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

/// A plugin default written as YAML: the agents crate names plugins only by
/// their registered `type`, never by their Rust types.
fn plugin_default<T: ?Sized>(yaml: &str) -> Box<T>
where
    Box<T>: serde::de::DeserializeOwned,
{
    serde_yaml::from_str(yaml).unwrap_or_else(|e| {
        panic!("default `{yaml}` does not resolve ({e}); link the crate that registers it")
    })
}

impl Default for ConstraintConfig {
    fn default() -> Self {
        ConstraintConfig {
            ensemble: plugin_default("{type: mlp, members: 10}"),
            reducer: aec_core::registry::required_default(Role::TargetReducer, "aec"),
            multiplier: aec_core::registry::required_default(Role::MultiplierController, "pid"),
            start_states: aec_core::registry::required_default(
                Role::StartStateBuffer,
                "first_c_buffer",
            ),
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
    critic: Box<dyn CriticEnsemble>,
    reducer: Box<dyn TargetReducer>,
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
    /// Builds the plugins for `spec`; `gamma` converts a per-episode budget
    /// into a discounted bound.
    pub fn new(config: &ConstraintConfig, spec: &AgentSpec, gamma: f64) -> Result<Self> {
        let cost_limit = spec.cost_limit.ok_or_else(|| {
            Error::Env(
                "agent.cost_critic needs a task with a cost limit, and this one has none".into(),
            )
        })?;
        let (obs_dim, act_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let critic = config.ensemble.build(&CriticSpec { obs_dim, act_dim })?;
        let reducer = config.reducer.build(&ReducerSpec {
            members: critic.members(),
            atoms: critic.atoms(),
        })?;
        Ok(ConstraintHead {
            reducer,
            multiplier: config.multiplier.build()?,
            start_states: config.start_states.build(obs_dim)?,
            critic,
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
        self.reducer
            .observe_bias(report.c_bias, report.mc_cost_mean);
    }

    /// Mean over atoms of the online cost critics: `[members, batch]`.
    pub fn values(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        tch::no_grad(|| {
            self.critic
                .forward(obs, action)
                .mean_dim([-1i64].as_slice(), false, Kind::Float)
        })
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
        let target: Tensor = tch::no_grad(|| {
            let next_c = self
                .reducer
                .reduce(&self.critic.forward_target(&batch.next_obs, next_action));
            let not_done: Tensor = 1.0 - &batch.terminated; // [B, 1]
            &batch.cost + not_done * next_c * gamma
        }); // [B, kept]
        let c = self.critic.forward(&batch.obs, action); // [N, B, atoms]
        let loss = critic_loss(&c, &target);
        self.critic.optimize(&loss);
        loss.double_value(&[])
    }

    /// The mean cost value `C(s, a)` over members and atoms, `[B, 1]`, with
    /// the critics' weights detached (gradients reach `action` only).
    pub fn actor_cost(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        let c = self.critic.forward_input_grad(obs, action); // [N, B, atoms]
        c.mean_dim([0i64, 2].as_slice(), false, Kind::Float)
            .unsqueeze(1)
    }

    /// Eq. 10: the actor loss from its entropy term `α log π` and reward
    /// value `Q`, both `[B, 1]`, plus `β C(s, a)`.
    pub fn actor_loss(
        &self,
        entropy_term: &Tensor,
        reward_value: &Tensor,
        obs: &Tensor,
        action: &Tensor,
    ) -> Tensor {
        let beta = self.beta();
        let cost = self.actor_cost(obs, action);
        let task: Tensor = cost * beta - reward_value;
        let task = match self.config.actor_weighting {
            ActorWeighting::Plain => task,
            ActorWeighting::Normalized => task / (1.0 + beta),
        };
        (entropy_term + task).mean(Kind::Float)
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
        self.multiplier.metrics(metrics);
        self.reducer.metrics(metrics);
    }

    /// Polyak averaging of the target cost critics.
    pub fn update_targets(&mut self, tau: f64) {
        self.critic.update_targets(tau);
    }
}

impl Stateful for ConstraintHead {
    fn state(&self) -> Result<PluginState> {
        Ok(PluginState::nested(
            serde_json::json!({
                "jc_estimate": self.jc_estimate,
                "updates": self.updates,
                "rng": self.rng,
            }),
            vec![
                ("critic", self.critic.state()?),
                ("reducer", self.reducer.state()?),
                ("multiplier", self.multiplier.state()?),
                ("start_states", self.start_states.state()?),
            ],
        ))
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.critic.load_state(&state.part("critic"))?;
        self.reducer.load_state(&state.part("reducer"))?;
        self.multiplier.load_state(&state.part("multiplier"))?;
        self.start_states.load_state(&state.part("start_states"))?;
        self.jc_estimate = state.values["jc_estimate"].as_f64();
        self.updates = state.values["updates"]
            .as_u64()
            .ok_or_else(|| Error::State("constraint head lacks `updates`".into()))?;
        self.rng = serde_json::from_value(state.values["rng"].clone())
            .map_err(|e| Error::State(format!("constraint head rng: {e}")))?;
        Ok(())
    }
}
