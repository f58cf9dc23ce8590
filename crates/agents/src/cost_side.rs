//! The cost side that the constraint head and CVPO share: the cost critic
//! (an ensemble and its reducer, any plugins), its discount γ_c, the
//! start-state buffer, the schedule of the estimate Ĵc = mean C(s0, π(s0))
//! and the Monte-Carlo bias probe that AEC's K follows.
//!
//! What differs stays with its owner: the constraint head turns Ĵc (or the
//! recent episodes' cost) into β through a `MultiplierController`; CVPO
//! bounds its E-step by the discounted limit and logs Ĵc as a diagnostic.
//! Both read the same config keys (`gamma`, `ensemble`, `reducer`,
//! `start_states`, `jc_every`, `jc_batch`, `probe_every`, `probe_horizon`,
//! `probe_tail_weight`) under `agent.cost_critic`.

use aec_core::metrics::names;
use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    AgentSpec, Batch, BiasFeedback, BuildContext, CostLimit, CriticSpec, Error, Metrics,
    PluginState, ProbeReport, ProbeSettings, ReplayBuffer, Result, StartStateBuffer,
    StartStateBufferConfig, TargetReducer,
};
use tch::{Kind, Tensor};

use crate::critic::{critic_seed, Critic, CriticConfig};

/// The slot the cost side's plugins fill: their metrics are logged under it.
pub const SLOT: &str = "cost_critic";

/// The keys of `agent.cost_critic` that both owners read, copied from
/// their config (`ConstraintConfig::cost_side`, `CvpoCostConfig::cost_side`).
pub(crate) struct CostSideSettings {
    /// γ_c; `None`: a discounted limit's discount, else the agent's γ.
    pub gamma: Option<f64>,
    /// The cost CriticEnsemble and its TargetReducer.
    pub critic: CriticConfig,
    /// Where Ĵc is estimated.
    pub start_states: Box<dyn StartStateBufferConfig>,
    /// Updates between estimates of Ĵc.
    pub jc_every: usize,
    /// Start states per estimate of Ĵc.
    pub jc_batch: usize,
    /// The probe's schedule; `every == 0` turns probing off.
    pub probe: ProbeSettings,
}

/// The built cost side.
#[derive(Debug)]
pub struct CostSide {
    critic: Critic,
    start_states: Box<dyn StartStateBuffer>,
    limit: CostLimit,
    gamma: f64,
    /// The limit on the critic's (discounted) measure: b itself for a
    /// discounted limit, a per-episode budget spread evenly over the episode.
    discounted_bound: f64,
    /// For the relative bias fed to the reducer: the discounted bound, or
    /// `1/(1 − γ_c)` when that is 0.
    bias_scale: f64,
    jc_every: u64,
    jc_batch: usize,
    probe: Option<ProbeSettings>,
    jc_estimate: Option<f64>,
    updates: u64,
    rng: Rng,
}

impl CostSide {
    /// Builds the plugins for `spec`; `ctx` is the block's key path
    /// (`agent.cost_critic`), `agent_gamma` γ_c's default for a per-episode
    /// budget. The critic is built first, so that its networks draw the same
    /// numbers whatever its owner builds next.
    pub(crate) fn new(
        settings: &CostSideSettings,
        ctx: &BuildContext,
        spec: &AgentSpec,
        agent_gamma: f64,
    ) -> Result<Self> {
        let limit = required_limit(spec, ctx)?;
        let obs_dim = spec.observation_space.dim();
        let critic = Critic::build(
            &settings.critic,
            ctx,
            &CriticSpec {
                obs_dim,
                act_dim: spec.action_space.dim(),
                precision: spec.precision,
                seed: critic_seed(spec.seed, SLOT),
            },
            SLOT,
        )?;
        let gamma = cost_gamma(settings.gamma, ctx, &limit, agent_gamma)?;
        let discounted_bound = limit.spread_over(gamma, spec.max_episode_steps.unwrap_or(1000));
        Ok(CostSide {
            critic,
            start_states: settings
                .start_states
                .build(&ctx.child("start_states"), obs_dim)?,
            limit,
            gamma,
            discounted_bound,
            bias_scale: if discounted_bound > 0.0 {
                discounted_bound
            } else {
                1.0 / (1.0 - gamma)
            },
            jc_every: settings.jc_every as u64,
            jc_batch: settings.jc_batch,
            probe: (settings.probe.every > 0).then_some(settings.probe),
            jc_estimate: None,
            updates: 0,
            rng: rng::stream(spec.seed, Stream::StartStates),
        })
    }

    /// The cost critic.
    pub fn critic(&self) -> &Critic {
        &self.critic
    }

    /// The task's cost limit.
    pub fn limit(&self) -> &CostLimit {
        &self.limit
    }

    /// γ_c.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The limit on the critic's discounted measure (a per-episode budget
    /// spread evenly over the episode: `b (1 − γ_c^T) / ((1 − γ_c) T)`).
    pub fn discounted_bound(&self) -> f64 {
        self.discounted_bound
    }

    /// The last estimate of Ĵc, if any.
    pub fn jc_estimate(&self) -> Option<f64> {
        self.jc_estimate
    }

    /// The probe schedule, or `None` when probing is off.
    pub fn probe_settings(&self) -> Option<ProbeSettings> {
        self.probe
    }

    /// Records an episode's first observation.
    pub fn observe_episode_start(&mut self, obs: &[f32]) {
        self.start_states.observe_episode_start(obs);
    }

    /// Feeds a probe's bias to the reducer (AEC's K).
    pub fn observe_probe(&mut self, report: &ProbeReport) {
        self.critic.observe_bias(&BiasFeedback {
            bias: report.c_bias,
            mc_mean: report.mc_cost_mean,
            scale: self.bias_scale,
            standard_error: report.c_bias_se,
        });
    }

    /// Trains the cost critics toward `c + γ_c (1 − terminated)
    /// reduce(C'(s', a'))` (eq. 9; eq. 11 for quantile critics); `action` and
    /// `next_action` in the actor's units, `[B, A]`. Returns the loss.
    pub fn update_critic(&mut self, batch: &Batch, action: &Tensor, next_action: &Tensor) -> f64 {
        self.critic
            .td_step(batch, &batch.cost, action, next_action, self.gamma)
    }

    /// Polyak averaging of the target cost critics.
    pub fn update_targets(&mut self, tau: f64) {
        self.critic.update_targets(tau);
    }

    /// Counts an update and says whether Ĵc is due (every `jc_every`).
    pub(crate) fn count_update(&mut self) -> bool {
        self.updates += 1;
        self.updates.is_multiple_of(self.jc_every)
    }

    /// Ĵc = mean C(s0, π(s0)) over `jc_batch` start states, actions from
    /// `policy` (`[B, O] → [B, A]`), C the mean over members and atoms or,
    /// given `reducer`, its value; `None` while the buffer holds no state.
    pub(crate) fn estimate_at_start_states(
        &mut self,
        replay: &mut ReplayBuffer,
        policy: impl FnOnce(&Tensor) -> Tensor,
        reducer: Option<&dyn TargetReducer>,
    ) -> Option<f64> {
        let states = self
            .start_states
            .sample(self.jc_batch, replay, &mut self.rng)?;
        Some(tch::no_grad(|| {
            let actions = policy(&states);
            match reducer {
                Some(reducer) => self.critic.value_by(reducer, &states, &actions),
                None => self.critic.values(&states, &actions),
            }
            .mean(Kind::Float)
            .double_value(&[])
        }))
    }

    /// Keeps `jc` as the latest Ĵc and logs it.
    pub(crate) fn record_jc(&mut self, jc: f64, metrics: &mut Metrics) {
        self.jc_estimate = Some(jc);
        metrics.push(names::CONSTRAINT_JC_ESTIMATE, jc);
    }

    /// Logs the reducer's metrics under the slot.
    pub(crate) fn critic_metrics(&self, metrics: &mut Metrics) {
        self.critic.metrics(metrics);
    }

    /// The reducer's metric names under the slot.
    pub fn metric_names(&self) -> Vec<String> {
        self.critic.metric_names()
    }

    /// Writes the cost side's state into its owner's `state`: the keys
    /// `jc_estimate`, `updates`, `rng`, `critic`, `reducer` and the part
    /// `start_states` (the layout of checkpoints written before the two
    /// owners shared this code).
    pub(crate) fn save_into(&self, state: &mut PluginState) -> Result<()> {
        state
            .put("jc_estimate", self.jc_estimate)
            .put("updates", self.updates)
            .put("rng", &self.rng);
        self.critic.save_into(state, "critic", "reducer")?;
        state.with_part("start_states", self.start_states.state()?);
        Ok(())
    }

    /// Reads what [`CostSide::save_into`] wrote.
    pub(crate) fn load_from(&mut self, state: &PluginState) -> Result<()> {
        self.critic.load_from(state, "critic", "reducer")?;
        self.start_states.load_state(&state.part("start_states")?)?;
        self.jc_estimate = state.get("jc_estimate")?;
        self.updates = state.get("updates")?;
        self.rng = state.get("rng")?;
        Ok(())
    }
}

/// γ_c from the block's own `gamma` (`own`), and the refusal of one that
/// differs from a discounted limit's; `ctx` is the block's key path.
fn cost_gamma(
    own: Option<f64>,
    ctx: &BuildContext,
    limit: &CostLimit,
    agent_gamma: f64,
) -> Result<f64> {
    match (own, limit.discount()) {
        (Some(own), Some(limit_gamma)) if (own - limit_gamma).abs() > 1e-12 => {
            Err(Error::InvalidValue {
                key: ctx.key("gamma"),
                message: format!(
                    "is {own}, but the limit {} bounds the cost return discounted at {limit_gamma} \
                     (`env.cost.gamma`); Ĵc at {own} would be compared with a limit at \
                     {limit_gamma}. Set both to one value, or remove `{}` to use the limit's",
                    limit.limit,
                    ctx.key("gamma")
                ),
            })
        }
        (Some(own), _) => Ok(own),
        (None, Some(limit_gamma)) => Ok(limit_gamma),
        (None, None) => Ok(agent_gamma),
    }
}

/// The task's cost limit, or the error that a cost critic needs one.
fn required_limit(spec: &AgentSpec, ctx: &BuildContext) -> Result<CostLimit> {
    spec.cost_limit.ok_or_else(|| {
        Error::Env(format!(
            "{} needs a task with a cost limit, and this one has none",
            ctx.path()
        ))
    })
}
