//! Soft Actor-Critic (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and
//! Applications"), written against the plugin roles.
//!
//! - [`config`]: the YAML block `agent: { type: sac, … }` and its defaults.
//! - [`update`]: one gradient update, the algorithm itself (eqs. 2–3 of the
//!   AEC paper: the clipped target and the entropy-regularised actor loss).
//! - this file: construction, acting, and saved state (the plumbing).

pub mod config;
pub mod update;

use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    ActMode, Agent, AgentSpec, BoxSpace, CriticEnsemble, CriticSpec, CriticValues, Error, Metrics,
    PluginState, ProbeReport, ProbeSettings, ReducerSpec, ReplayBuffer, Result, Stateful,
    TargetReducer,
};
use aec_nn::{Adam, AdamConfig, SquashedGaussianActor};

use crate::constraint::ConstraintHead;
use tch::{nn, Device, Kind, Tensor};

pub use config::{CriticConfig, EntropyConfig, EntropyTarget, PolicyConfig, SacConfig};

/// A SAC agent: squashed-Gaussian actor, a reward critic ensemble with its
/// target reducer, and a learned (or fixed) entropy coefficient α.
#[derive(Debug)]
pub struct Sac {
    pub(crate) config: SacConfig,
    pub(crate) action_space: BoxSpace,
    /// `(high − low) / 2` and `(high + low) / 2`, `[1, act_dim]`: replay
    /// actions are stored in env units and mapped to the actor's (−1, 1).
    pub(crate) action_scale: Tensor,
    pub(crate) action_offset: Tensor,
    pub(crate) act_dim: usize,
    pub(crate) actor_store: nn::VarStore,
    pub(crate) actor: SquashedGaussianActor,
    pub(crate) actor_adam: Adam,
    pub(crate) critic: Box<dyn CriticEnsemble>,
    pub(crate) reducer: Box<dyn TargetReducer>,
    pub(crate) log_alpha: Tensor,
    pub(crate) alpha_adam: Adam,
    pub(crate) target_entropy: f64,
    pub(crate) exploration_rng: Rng,
    pub(crate) sampling_rng: Rng,
    pub(crate) updates: u64,
    /// The cost critic and multiplier, when `cost_critic` is configured.
    pub(crate) constraint: Option<ConstraintHead>,
}

impl Sac {
    /// Builds the networks from libtorch's seeded generator and the plugins
    /// from their configs.
    pub fn new(config: &SacConfig, spec: &AgentSpec) -> Result<Self> {
        let obs_dim = spec.observation_space.dim();
        let act_dim = spec.action_space.dim();
        if !spec.action_space.is_bounded() {
            return Err(Error::Env(
                "SAC needs a bounded action space (its actor is tanh-squashed)".into(),
            ));
        }
        let actor_store = nn::VarStore::new(Device::Cpu);
        let actor = SquashedGaussianActor::new(
            &(actor_store.root() / "actor"),
            obs_dim,
            &config.actor.hidden,
            act_dim,
        );
        let actor_adam = Adam::new(
            actor_store.trainable_variables(),
            AdamConfig::with_lr(config.actor.lr),
        );
        let critic = config
            .reward_critic
            .ensemble
            .build(&CriticSpec { obs_dim, act_dim })?;
        let reducer = config.reward_critic.reducer.build(&ReducerSpec {
            members: critic.members(),
            atoms: critic.atoms(),
        })?;
        let log_alpha =
            Tensor::from_slice(&[config.entropy.initial_alpha.ln() as f32]).set_requires_grad(true);
        let alpha_adam = Adam::new(
            vec![log_alpha.shallow_clone()],
            AdamConfig::with_lr(config.entropy.lr),
        );
        let target_entropy = match config.entropy.target {
            EntropyTarget::Auto => -(act_dim as f64),
            EntropyTarget::Value(v) => v,
        };
        let low = Tensor::from_slice(&spec.action_space.low).view([1, act_dim as i64]);
        let high = Tensor::from_slice(&spec.action_space.high).view([1, act_dim as i64]);
        Ok(Sac {
            config: config.clone(),
            action_space: spec.action_space.clone(),
            action_scale: (&high - &low) / 2.0,
            action_offset: (&high + &low) / 2.0,
            act_dim,
            actor_store,
            actor,
            actor_adam,
            critic,
            reducer,
            log_alpha,
            alpha_adam,
            target_entropy,
            exploration_rng: rng::stream(spec.seed, Stream::Exploration),
            sampling_rng: rng::stream(spec.seed, Stream::Sampling),
            updates: 0,
            constraint: config
                .cost_critic
                .as_ref()
                .map(|c| ConstraintHead::new(c, spec, config.gamma))
                .transpose()?,
        })
    }

    /// The current entropy coefficient α.
    pub fn alpha(&self) -> f64 {
        self.log_alpha.exp().double_value(&[0])
    }

    /// Env-unit actions `[B, A]` → the actor's (−1, 1) units.
    pub(crate) fn to_unit(&self, action: &Tensor) -> Tensor {
        (action - &self.action_offset) / &self.action_scale
    }
}

impl Agent for Sac {
    fn act(&mut self, obs: &[f32], mode: ActMode) -> Vec<f32> {
        let obs = Tensor::from_slice(obs).view([1, -1]);
        let unit = tch::no_grad(|| match mode {
            ActMode::Deterministic => self.actor.mode(&obs),
            ActMode::Explore => {
                let noise =
                    crate::noise::standard_normal(&mut self.exploration_rng, 1, self.act_dim);
                self.actor.sample(&obs, &noise).action
            }
        });
        let unit = Vec::<f32>::try_from(unit.view([-1])).expect("actor output is f32");
        self.action_space.from_unit(&unit)
    }

    fn observe_episode_start(&mut self, obs: &[f32]) {
        if let Some(head) = &mut self.constraint {
            head.observe_episode_start(obs);
        }
    }

    fn update(&mut self, replay: &mut ReplayBuffer, metrics: &mut Metrics) -> Result<()> {
        let batch = replay.sample(self.config.batch_size, &mut self.sampling_rng);
        update::update(self, &batch, replay, metrics)
    }

    fn gamma(&self) -> f64 {
        self.config.gamma
    }

    fn critic_values(&self, obs: &Tensor, action: &Tensor) -> CriticValues {
        let unit = self.to_unit(action);
        let reward = tch::no_grad(|| {
            self.critic
                .forward(obs, &unit)
                .mean_dim([-1i64].as_slice(), false, Kind::Float)
        });
        CriticValues {
            reward,
            cost: self.constraint.as_ref().map(|h| h.values(obs, &unit)),
        }
    }

    fn probe_settings(&self) -> Option<ProbeSettings> {
        self.constraint
            .as_ref()
            .and_then(ConstraintHead::probe_settings)
    }

    fn observe_probe(&mut self, report: &ProbeReport) {
        if let Some(head) = &mut self.constraint {
            head.observe_probe(report);
        }
    }
}

impl Stateful for Sac {
    fn state(&self) -> Result<PluginState> {
        let mut parts = vec![
            ("actor_adam", self.actor_adam.state()?),
            ("alpha_adam", self.alpha_adam.state()?),
            ("critic", self.critic.state()?),
            ("reducer", self.reducer.state()?),
        ];
        if let Some(head) = &self.constraint {
            parts.push(("constraint", head.state()?));
        }
        let mut state = PluginState::nested(
            serde_json::json!({
                "updates": self.updates,
                "exploration_rng": self.exploration_rng,
                "sampling_rng": self.sampling_rng,
            }),
            parts,
        );
        state.tensors.extend(
            self.actor_store
                .variables()
                .into_iter()
                .map(|(n, t)| (format!("actor.{n}"), t)),
        );
        state
            .tensors
            .push(("log_alpha".into(), self.log_alpha.shallow_clone()));
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        tch::no_grad(|| -> Result<()> {
            for (name, mut t) in self.actor_store.variables() {
                t.copy_(state.tensor(&format!("actor.{name}"))?);
            }
            self.log_alpha
                .shallow_clone()
                .copy_(state.tensor("log_alpha")?);
            Ok(())
        })?;
        self.actor_adam.load_state(&state.part("actor_adam"))?;
        self.alpha_adam.load_state(&state.part("alpha_adam"))?;
        self.critic.load_state(&state.part("critic"))?;
        self.reducer.load_state(&state.part("reducer"))?;
        let rng = |key: &str| -> Result<Rng> {
            serde_json::from_value(state.values[key].clone())
                .map_err(|e| Error::State(format!("SAC `{key}`: {e}")))
        };
        self.exploration_rng = rng("exploration_rng")?;
        self.sampling_rng = rng("sampling_rng")?;
        self.updates = state.values["updates"]
            .as_u64()
            .ok_or_else(|| Error::State("SAC state lacks `updates`".into()))?;
        if let Some(head) = &mut self.constraint {
            head.load_state(&state.part("constraint"))?;
        }
        Ok(())
    }
}

/// The mean over the last dimension, keeping it: `[B, kept]` → `[B, 1]`.
pub(crate) fn mean_over_kept(values: &Tensor) -> Tensor {
    values.mean_dim([-1i64].as_slice(), true, Kind::Float)
}
