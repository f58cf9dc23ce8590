//! The constrained MDP environment interface.

use std::fmt::Debug;

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::plugin::{BuildContext, PluginConfig};
use crate::space::BoxSpace;

/// What one `step` returns.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The observation after the step.
    pub obs: Vec<f32>,
    /// The step's reward.
    pub reward: f64,
    /// The step's cost.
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

/// The discount of a discounted limit that does not state one: FOCOPS'
/// velocity and circle limits, the paper's Table 1, are defined at 0.99.
pub const DEFAULT_LIMIT_GAMMA: f64 = 0.99;

/// The cost limit `b` of a task, together with what it bounds: the same
/// block for every environment type, `{limit: 82.748, kind: discounted,
/// gamma: 0.99}` or `{limit: 25, kind: per_episode}`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CostLimit {
    /// The bound `b`; 0 means "no cost at all".
    pub limit: f64,
    /// What `b` bounds.
    pub kind: LimitKind,
    /// The discount of a `discounted` limit (default
    /// [`DEFAULT_LIMIT_GAMMA`]); a `per_episode` budget has none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
}

impl CostLimit {
    /// A bound on the discounted cost return at discount `gamma`.
    pub fn discounted(limit: f64, gamma: f64) -> Self {
        CostLimit {
            limit,
            kind: LimitKind::Discounted,
            gamma: Some(gamma),
        }
    }

    /// A budget on the undiscounted cost of one episode.
    pub fn per_episode(limit: f64) -> Self {
        CostLimit {
            limit,
            kind: LimitKind::PerEpisode,
            gamma: None,
        }
    }

    /// The limit in a few words, for progress lines and reports: `50 per
    /// episode`, `10 discounted at 0.95`.
    pub fn describe(&self) -> String {
        match self.discount() {
            None => format!("{} per episode", self.limit),
            Some(gamma) => format!("{} discounted at {gamma}", self.limit),
        }
    }

    /// The discount a `discounted` limit is defined at; `None` for a
    /// per-episode budget.
    pub fn discount(&self) -> Option<f64> {
        match self.kind {
            LimitKind::Discounted => Some(self.gamma.unwrap_or(DEFAULT_LIMIT_GAMMA)),
            LimitKind::PerEpisode => None,
        }
    }

    /// Checks the block at `path` (`env.cost`): a finite `limit` ≥ 0, a
    /// `gamma` in (0, 1) and only on a discounted limit.
    pub fn validate(&self, path: &str) -> Result<()> {
        crate::check::non_negative(path, "limit", self.limit)?;
        match (self.kind, self.gamma) {
            (LimitKind::Discounted, Some(gamma)) => {
                crate::check::half_open(path, "gamma", gamma, f64::MIN_POSITIVE, 1.0)
            }
            (LimitKind::PerEpisode, Some(gamma)) => Err(crate::Error::InvalidValue {
                key: crate::check::join(path, "gamma"),
                message: format!(
                    "is {gamma}, but a per_episode budget is undiscounted; remove `gamma`, \
                     or write `kind: discounted` for a bound on the discounted cost return"
                ),
            }),
            _ => Ok(()),
        }
    }

    /// The budget as a bound on the discounted cost return at `gamma`, for
    /// an estimate that is discounted (Ĵc from start states): a per-episode
    /// budget `b` over episodes of length `T`, spread evenly over the steps,
    /// is `b (1 − γ^T) / ((1 − γ) T)`. Exact for a cost rate that does not
    /// depend on the time within the episode; see
    /// [`CostLimit::horizon_warning`] for when it is far from that.
    pub fn spread_over(&self, gamma: f64, episode_steps: usize) -> f64 {
        match self.kind {
            LimitKind::Discounted => self.limit,
            LimitKind::PerEpisode => {
                let t = episode_steps.max(1) as f64;
                self.limit * (1.0 - gamma.powf(t)) / ((1.0 - gamma) * t)
            }
        }
    }

    /// A warning when a per-episode budget is bounded through a discounted
    /// estimate whose horizon `1/(1 − γ)` is under half the episode: the
    /// estimate then sees only the start of an episode, and the budget
    /// holds only if the cost is spread evenly.
    pub fn horizon_warning(&self, gamma: f64, episode_steps: usize) -> Option<String> {
        let horizon = 1.0 / (1.0 - gamma);
        (self.kind == LimitKind::PerEpisode && horizon < 0.5 * episode_steps as f64).then(|| {
            format!(
                "the per-episode budget {} over {episode_steps}-step episodes is bounded through \
                 a start-state estimate discounted at {gamma}, which sees about the first \
                 {horizon:.0} steps: it holds only if the cost is spread evenly over the episode. \
                 Set `agent.cost_critic.jc_source: recent_episodes` to bound the episodes' cost itself",
                self.limit
            )
        })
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

    /// Starts a step of `action`, for a [`crate::VectorEnv`] that steps
    /// several envs at once. An env that steps elsewhere (a worker process)
    /// sends the action, returns `None` at once, and hands the result over
    /// in [`Env::end_step`], so that a vector of such envs steps in
    /// parallel. The default steps here and returns the result.
    fn begin_step(&mut self, action: &[f32]) -> Option<Result<Step>> {
        Some(self.step(action))
    }

    /// The result of the step [`Env::begin_step`] started and returned
    /// `None` for. Only envs that override `begin_step` need this.
    fn end_step(&mut self) -> Result<Step> {
        Err(crate::Error::Env(
            "end_step called with no step begun (this env steps in begin_step)".into(),
        ))
    }

    /// Starts a reset, as [`Env::begin_step`] starts a step: an env that
    /// resets elsewhere sends the request, returns `None` at once and hands
    /// the first observation over in [`Env::end_reset`]. The default resets
    /// here.
    fn begin_reset(&mut self, seed: Option<u64>) -> Option<Result<Vec<f32>>> {
        Some(self.reset(seed))
    }

    /// The first observation of the reset [`Env::begin_reset`] started and
    /// returned `None` for.
    fn end_reset(&mut self) -> Result<Vec<f32>> {
        Err(crate::Error::Env(
            "end_reset called with no reset begun (this env resets in begin_reset)".into(),
        ))
    }

    /// The task's cost limit, if it defines one.
    fn cost_limit(&self) -> Option<CostLimit> {
        None
    }

    /// The time limit after which an episode is truncated, if any.
    fn max_episode_steps(&self) -> Option<usize> {
        None
    }

    /// How many times the environment has replaced itself after a failure
    /// (a gymnasium env's worker, restarted on a crash), when it may:
    /// `None` for an env whose failures always end the run. A failure in a
    /// step ends just the episode in progress
    /// ([`crate::Error::EpisodeInterrupted`]); the trainer logs the count
    /// as `env/restarts`.
    fn restarts(&self) -> Option<u64> {
        None
    }

    /// A snapshot of the episode in progress and of the random generator,
    /// for checkpoints. `None` (the default) means the environment cannot
    /// be saved mid-episode; a resumed run then starts a new episode there.
    fn save_state(&self) -> Option<serde_json::Value> {
        None
    }

    /// What the environment shows of its current state, for videos; `None`
    /// (the default) when it cannot show it. An environment built from a
    /// [`BuildContext`] that asks for rendering
    /// ([`BuildContext::rendering`]) should answer.
    fn view(&mut self) -> Result<Option<crate::View>> {
        Ok(None)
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
    fn per_episode_budget_spreads_evenly_into_a_discounted_bound() {
        let limit = CostLimit::per_episode(25.0);
        let (gamma, t): (f64, i32) = (0.99, 1000);
        // Brute force: a cost of 25/T per step, discounted over T steps.
        let brute: f64 = (0..t).map(|i| 25.0 / t as f64 * gamma.powi(i)).sum();
        assert!((limit.spread_over(gamma, t as usize) - brute).abs() < 1e-9);
        assert_eq!(
            CostLimit::discounted(81.886, 0.99).spread_over(gamma, 1000),
            81.886
        );
    }

    #[test]
    fn a_discounted_limit_carries_its_discount_and_a_budget_has_none() {
        let written: CostLimit = serde_yaml_ng::from_str("{limit: 3, kind: discounted}").unwrap();
        assert_eq!(written.discount(), Some(DEFAULT_LIMIT_GAMMA));
        let stated: CostLimit =
            serde_yaml_ng::from_str("{limit: 3, kind: discounted, gamma: 0.95}").unwrap();
        assert_eq!(stated.discount(), Some(0.95));
        assert_eq!(CostLimit::per_episode(25.0).discount(), None);
        assert_eq!(written.describe(), "3 discounted at 0.99");
        assert_eq!(CostLimit::per_episode(25.0).describe(), "25 per episode");
        let budget_with_gamma: CostLimit =
            serde_yaml_ng::from_str("{limit: 25, kind: per_episode, gamma: 0.99}").unwrap();
        let err = budget_with_gamma
            .validate("env.cost")
            .unwrap_err()
            .to_string();
        assert!(err.contains("`env.cost.gamma`"), "{err}");
        assert!(CostLimit::per_episode(0.0).validate("env.cost").is_ok());
    }

    #[test]
    fn a_short_horizon_for_a_long_episode_is_warned_about() {
        let budget = CostLimit::per_episode(50.0);
        assert!(budget.horizon_warning(0.95, 500).is_some());
        assert!(budget.horizon_warning(0.999, 500).is_none());
        assert!(CostLimit::discounted(2.0, 0.95)
            .horizon_warning(0.95, 500)
            .is_none());
    }
}
