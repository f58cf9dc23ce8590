//! The critics every agent holds: a reward ensemble with the reducer of its
//! targets and, for a constrained agent, the constraint head. The parts of
//! an agent that do not depend on how it acts live here once, so SAC, TQC
//! and TD3 share them.

use aec_core::{
    AgentSpec, CriticEnsemble, CriticSpec, CriticValues, PluginState, ProbeReport, ProbeSettings,
    ReducerSpec, Result, Stateful, TargetReducer,
};
use tch::{Kind, Tensor};

use crate::constraint::{ConstraintConfig, ConstraintHead};
use crate::sac::CriticConfig;

/// The reward critic, its reducer and the optional constraint head.
#[derive(Debug)]
pub struct Critics {
    /// The reward CriticEnsemble.
    pub reward: Box<dyn CriticEnsemble>,
    /// The TargetReducer of the reward target.
    pub reducer: Box<dyn TargetReducer>,
    /// The cost critic and multiplier, when `cost_critic` is configured.
    pub constraint: Option<ConstraintHead>,
}

impl Critics {
    /// Builds the plugins for `spec`; `gamma` converts the cost budget.
    pub fn new(
        reward: &CriticConfig,
        cost: Option<&ConstraintConfig>,
        spec: &AgentSpec,
        gamma: f64,
    ) -> Result<Self> {
        let critic_spec = CriticSpec {
            obs_dim: spec.observation_space.dim(),
            act_dim: spec.action_space.dim(),
        };
        let ensemble = reward.ensemble.build(&critic_spec)?;
        let reducer = reward.reducer.build(&ReducerSpec {
            members: ensemble.members(),
            atoms: ensemble.atoms(),
        })?;
        Ok(Critics {
            reward: ensemble,
            reducer,
            constraint: cost
                .map(|c| ConstraintHead::new(c, spec, gamma))
                .transpose()?,
        })
    }

    /// Records an episode's first observation (for the start-state buffer).
    pub fn observe_episode_start(&mut self, obs: &[f32]) {
        if let Some(head) = &mut self.constraint {
            head.observe_episode_start(obs);
        }
    }

    /// The online critics' values, the mean over atoms, `[N, B]` each;
    /// `unit_action` is in the actor's units.
    pub fn values(&self, obs: &Tensor, unit_action: &Tensor) -> CriticValues {
        let reward = tch::no_grad(|| {
            self.reward
                .forward(obs, unit_action)
                .mean_dim([-1i64].as_slice(), false, Kind::Float)
        });
        CriticValues {
            reward,
            cost: self.constraint.as_ref().map(|h| h.values(obs, unit_action)),
        }
    }

    /// The probe schedule of the constraint head, if any.
    pub fn probe_settings(&self) -> Option<ProbeSettings> {
        self.constraint
            .as_ref()
            .and_then(ConstraintHead::probe_settings)
    }

    /// Feeds a probe's report to the constraint head.
    pub fn observe_probe(&mut self, report: &ProbeReport) {
        if let Some(head) = &mut self.constraint {
            head.observe_probe(report);
        }
    }

    /// Polyak averaging of the reward and cost targets.
    pub fn update_targets(&mut self, tau: f64) {
        self.reward.update_targets(tau);
        if let Some(head) = &mut self.constraint {
            head.update_targets(tau);
        }
    }
}

impl Stateful for Critics {
    fn state(&self) -> Result<PluginState> {
        let mut parts = vec![
            ("reward", self.reward.state()?),
            ("reducer", self.reducer.state()?),
        ];
        if let Some(head) = &self.constraint {
            parts.push(("constraint", head.state()?));
        }
        Ok(PluginState::nested(serde_json::json!({}), parts))
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.reward.load_state(&state.part("reward"))?;
        self.reducer.load_state(&state.part("reducer"))?;
        if let Some(head) = &mut self.constraint {
            head.load_state(&state.part("constraint"))?;
        }
        Ok(())
    }
}
