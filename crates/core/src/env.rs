//! The constrained MDP environment interface.

use std::fmt::Debug;

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::plugin::{BuildContext, PluginConfig};
use crate::space::BoxSpace;

/// What one `step` returns.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub obs: Vec<f32>,
    pub reward: f64,
    pub cost: f64,
    /// A terminal state was reached (no bootstrapping past it).
    pub terminated: bool,
    /// The episode was cut by a time limit (its value still bootstraps).
    pub truncated: bool,
}

/// Which quantity a cost limit bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LimitKind {
    /// A bound on the discounted cost return `E[sum_t gamma^t c_t]`, as in
    /// FOCOPS' velocity tasks and the paper's Table 1.
    Discounted,
    /// A bound on the undiscounted cost summed over one episode, as in
    /// Safety-Gymnasium's usual budget of 25.
    PerEpisode,
}

/// The cost limit `b` of a task, together with what it bounds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CostLimit {
    /// The bound `b`.
    pub limit: f64,
    /// What `b` bounds.
    pub kind: LimitKind,
}

impl CostLimit {
    /// Reads a limit written in full (`{limit: 81.886, kind: discounted}`)
    /// or as a bare number (`81.886`), which then bounds what the cost
    /// wrapper's task bounds by convention (`default_kind`). Use it through
    /// `#[serde(deserialize_with = …)]` with a function that names the kind.
    pub fn deserialize_or_number<'de, D>(
        deserializer: D,
        default_kind: LimitKind,
    ) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        use serde::de::Error as _;
        let written = serde_yaml_ng::Value::deserialize(deserializer)?;
        if let Some(limit) = written.as_f64() {
            return Ok(CostLimit {
                limit,
                kind: default_kind,
            });
        }
        if !written.is_mapping() {
            return Err(D::Error::custom(format!(
                "expected a number or {{limit: <number>, kind: discounted | per_episode}}, found {}",
                serde_yaml_ng::to_string(&written).unwrap_or_default().trim()
            )));
        }
        serde_yaml_ng::from_value(written).map_err(D::Error::custom)
    }

    /// The limit as a bound on the discounted cost return with discount
    /// `gamma`, which is what `C(s0, pi(s0))` estimates. A per-episode budget
    /// `b` over episodes of length `T` spreads evenly over the steps:
    /// `b (1 - gamma^T) / ((1 - gamma) T)`.
    pub fn discounted(&self, gamma: f64, episode_steps: usize) -> f64 {
        match self.kind {
            LimitKind::Discounted => self.limit,
            LimitKind::PerEpisode => {
                let t = episode_steps.max(1) as f64;
                self.limit * (1.0 - gamma.powf(t)) / ((1.0 - gamma) * t)
            }
        }
    }
}

/// A constrained MDP with continuous observations and actions.
///
/// ```
/// use aec_core::{BoxSpace, Env, Step};
///
/// /// A one-step task: reward is the action, cost its square.
/// #[derive(Debug)]
/// struct Bandit { obs_space: BoxSpace, act_space: BoxSpace }
///
/// impl Env for Bandit {
///     fn observation_space(&self) -> &BoxSpace { &self.obs_space }
///     fn action_space(&self) -> &BoxSpace { &self.act_space }
///     fn reset(&mut self, _seed: Option<u64>) -> aec_core::Result<Vec<f32>> { Ok(vec![0.0]) }
///     fn step(&mut self, action: &[f32]) -> aec_core::Result<Step> {
///         let a = action[0] as f64;
///         Ok(Step { obs: vec![0.0], reward: a, cost: a * a, terminated: true, truncated: false })
///     }
/// }
///
/// let mut env = Bandit { obs_space: BoxSpace::uniform(1, -1.0, 1.0), act_space: BoxSpace::uniform(1, -1.0, 1.0) };
/// env.reset(Some(0)).unwrap();
/// assert_eq!(env.step(&[0.5]).unwrap().cost, 0.25);
/// ```
pub trait Env: Send + Debug {
    /// The observation space.
    fn observation_space(&self) -> &BoxSpace;

    /// The action space; always bounded.
    fn action_space(&self) -> &BoxSpace;

    /// Starts a new episode. `Some(seed)` reseeds the environment's random
    /// generator first; `None` continues its stream.
    fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>>;

    /// Applies `action` (in action-space units) and advances one step.
    fn step(&mut self, action: &[f32]) -> Result<Step>;

    /// The task's cost limit, if it defines one.
    fn cost_limit(&self) -> Option<CostLimit> {
        None
    }

    /// The time limit after which an episode is truncated, if any.
    fn max_episode_steps(&self) -> Option<usize> {
        None
    }

    /// A snapshot of the episode in progress and of the random generator,
    /// for checkpoints. `None` (the default) means the environment cannot
    /// be saved mid-episode; a resumed run then starts a new episode there.
    fn save_state(&self) -> Option<serde_json::Value> {
        None
    }

    /// Restores a snapshot made by [`Env::save_state`].
    fn load_state(&mut self, _state: &serde_json::Value) -> Result<()> {
        Err(crate::Error::State(
            "this environment cannot restore a saved episode".into(),
        ))
    }
}

/// Implements [`Env::save_state`] and [`Env::load_state`] for an environment
/// whose mutable state is the listed fields, each a serde type; the snapshot
/// is a JSON object keyed by field name.
#[macro_export]
macro_rules! env_state_fields {
    ($($field:ident),+ $(,)?) => {
        fn save_state(&self) -> Option<serde_json::Value> {
            let mut fields = serde_json::Map::new();
            $(fields.insert(stringify!($field).to_string(), serde_json::to_value(&self.$field).ok()?);)+
            Some(serde_json::Value::Object(fields))
        }

        fn load_state(&mut self, state: &serde_json::Value) -> $crate::Result<()> {
            $(
                let value = state.get(stringify!($field)).ok_or_else(|| {
                    $crate::Error::State(format!("environment state lacks `{}`", stringify!($field)))
                })?;
                self.$field = serde_json::from_value(value.clone()).map_err(|e| {
                    $crate::Error::State(format!("environment state `{}`: {e}", stringify!($field)))
                })?;
            )+
            Ok(())
        }
    };
}

/// The config of an environment: a YAML `env:` block with a registered `type`.
#[typetag::serde(tag = "type")]
pub trait EnvConfig: PluginConfig {
    /// Builds one environment instance.
    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn Env>>;
}

crate::plugin::role_config!(EnvConfig, Env, () -> dyn Env);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_episode_budget_converts_to_a_discounted_bound_by_spreading_cost_evenly() {
        let limit = CostLimit {
            limit: 25.0,
            kind: LimitKind::PerEpisode,
        };
        let (gamma, t): (f64, i32) = (0.99, 1000);
        // Brute force: a cost of 25/T per step, discounted over T steps.
        let brute: f64 = (0..t).map(|i| 25.0 / t as f64 * gamma.powi(i)).sum();
        assert!((limit.discounted(gamma, t as usize) - brute).abs() < 1e-9);
        let discounted = CostLimit {
            limit: 81.886,
            kind: LimitKind::Discounted,
        };
        assert_eq!(discounted.discounted(gamma, 1000), 81.886);
    }
}
