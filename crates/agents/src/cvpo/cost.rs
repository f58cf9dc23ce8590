//! CVPO's cost side: the cost critic (an ensemble and its reducer, any
//! plugins), its discount and the E-step's cost bound q_c, plus the
//! diagnostics the constraint head gives the other agents: Ĵc at start
//! states and the Monte-Carlo bias probe that AEC's K follows.
//!
//! There is no multiplier: the constraint is enforced by the E-step's λ.
//!
//! **The bound q_c.** The E-step bounds `mean_s E_q[Q_c(s, a)]` over
//! replayed states. For a per-episode budget b over T-step episodes, q_c is
//! the discounted value of b spread evenly over the episode,
//! `b (1 − γ_c^T) / ((1 − γ_c) T)` (FSRL's threshold); for a discounted
//! limit, the limit itself.

use aec_core::metrics::names;
use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    AgentSpec, BiasFeedback, BuildContext, ConstraintInfo, CriticSpec, Metrics, PluginState,
    ProbeReport, ProbeSettings, ReplayBuffer, Result, StartStateBuffer, Stateful,
};
use tch::Tensor;

use super::config::CvpoCostConfig;
use crate::constraint::{cost_gamma, estimate_at_start_states, required_limit, SLOT};
use crate::critic::{Critic, CriticConfig};

/// The built cost side of a CVPO agent.
#[derive(Debug)]
pub struct CostCritic {
    pub(crate) critic: Critic,
    start_states: Box<dyn StartStateBuffer>,
    config: CvpoCostConfig,
    gamma: f64,
    /// q_c.
    threshold: f64,
    /// For the relative bias fed to the reducer: q_c, or `1/(1 − γ_c)`
    /// when that is 0.
    bias_scale: f64,
    jc_estimate: Option<f64>,
    updates: u64,
    rng: Rng,
}

impl CostCritic {
    /// Builds the plugins for `spec`; `ctx` is the block's key path
    /// (`agent.cost_critic`), `agent_gamma` γ_c's default for a per-episode
    /// budget.
    pub fn new(
        config: &CvpoCostConfig,
        ctx: &BuildContext,
        spec: &AgentSpec,
        agent_gamma: f64,
    ) -> Result<Self> {
        let limit = required_limit(spec, ctx)?;
        let obs_dim = spec.observation_space.dim();
        let critic_config = CriticConfig {
            ensemble: aec_core::config::clone_via_yaml(&config.ensemble),
            reducer: aec_core::config::clone_via_yaml(&config.reducer),
        };
        let critic = Critic::build(
            &critic_config,
            ctx,
            &CriticSpec {
                obs_dim,
                act_dim: spec.action_space.dim(),
                precision: spec.precision,
            },
            SLOT,
        )?;
        let gamma = cost_gamma(config.gamma, ctx, &limit, agent_gamma)?;
        let threshold = limit.spread_over(gamma, spec.max_episode_steps.unwrap_or(1000));
        Ok(CostCritic {
            critic,
            start_states: config
                .start_states
                .build(&ctx.child("start_states"), obs_dim)?,
            config: config.clone(),
            gamma,
            threshold,
            bias_scale: if threshold > 0.0 {
                threshold
            } else {
                1.0 / (1.0 - gamma)
            },
            jc_estimate: None,
            updates: 0,
            rng: rng::stream(spec.seed, Stream::StartStates),
        })
    }

    /// γ_c.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// q_c, the E-step's bound on the expected cost critic.
    pub fn threshold(&self) -> f64 {
        self.threshold
    }

    /// What CVPO bounds, for `summary.json` and the start of a run.
    pub fn info(&self) -> ConstraintInfo {
        ConstraintInfo {
            measure: format!(
                "E-step bound on E_q[C(s, a)] at replayed states, cost return discounted at {}",
                self.gamma
            ),
            bound: self.threshold,
            cost_gamma: self.gamma,
            per_episode: false,
            warnings: Vec::new(),
        }
    }

    /// Records an episode's first observation.
    pub fn observe_episode_start(&mut self, obs: &[f32]) {
        self.start_states.observe_episode_start(obs);
    }

    /// The probe schedule, or `None` when probing is off.
    pub fn probe_settings(&self) -> Option<ProbeSettings> {
        (self.config.probe_every > 0).then_some(ProbeSettings {
            every: self.config.probe_every,
            horizon: self.config.probe_horizon,
            tail_weight: self.config.probe_tail_weight,
        })
    }

    /// Feeds a probe's bias to the reducer (AEC's K).
    pub fn observe_probe(&mut self, report: &ProbeReport) {
        self.critic.observe_bias(&BiasFeedback {
            bias: report.c_bias,
            mc_mean: report.mc_cost_mean,
            scale: self.bias_scale,
        });
    }

    /// Counts an update; every `jc_every` updates, estimates Ĵc =
    /// mean C(s0, π(s0)) over start states with actions from `policy`
    /// (`[B, O] → [B, A]`), a diagnostic. Logs the reducer's metrics.
    pub fn after_update(
        &mut self,
        replay: &mut ReplayBuffer,
        policy: impl FnOnce(&Tensor) -> Tensor,
        metrics: &mut Metrics,
    ) {
        self.updates += 1;
        if self.updates % self.config.jc_every as u64 == 0 {
            if let Some(jc) = estimate_at_start_states(
                &self.critic,
                self.start_states.as_mut(),
                self.config.jc_batch,
                replay,
                &mut self.rng,
                policy,
            ) {
                self.jc_estimate = Some(jc);
                metrics.push(names::CONSTRAINT_JC_ESTIMATE, jc);
            }
        }
        self.critic.metrics(metrics);
    }

    /// The reducer's metric names under the `cost_critic` slot.
    pub fn metric_names(&self) -> Vec<String> {
        self.critic.metric_names()
    }
}

impl Stateful for CostCritic {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state
            .put("jc_estimate", self.jc_estimate)
            .put("updates", self.updates)
            .put("rng", &self.rng);
        self.critic.save_into(&mut state, "critic", "reducer")?;
        state.with_part("start_states", self.start_states.state()?);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.critic.load_from(state, "critic", "reducer")?;
        self.start_states.load_state(&state.part("start_states")?)?;
        self.jc_estimate = state.get("jc_estimate")?;
        self.updates = state.get("updates")?;
        self.rng = state.get("rng")?;
        Ok(())
    }
}
