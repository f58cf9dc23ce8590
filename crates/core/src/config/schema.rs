//! The typed schema of a run config: [`RunConfig`] and [`TrainConfig`].

use serde::{Deserialize, Serialize};

use crate::agent::AgentConfig;
use crate::check;
use crate::defaults::{self, slots};
use crate::env::EnvConfig;
use crate::error::Result;
use crate::precision::Precision;

/// A whole run: the YAML file `aec train` reads.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// Seed of every random stream of the run (networks, exploration,
    /// sampling, environments). Default 0.
    #[serde(default)]
    pub seed: u64,
    /// The task. Default: the `env` slot's (the native `point_run` with
    /// the toolkit's default plugins).
    #[serde(default = "default_env")]
    pub env: Box<dyn EnvConfig>,
    /// The learner. Default: the `agent` slot's (`sac` with the toolkit's
    /// default plugins).
    #[serde(default = "default_agent")]
    pub agent: Box<dyn AgentConfig>,
    /// The training loop.
    #[serde(default)]
    pub train: TrainConfig,
}

fn default_env() -> Box<dyn EnvConfig> {
    defaults::plugin(slots::ENV)
}

fn default_agent() -> Box<dyn AgentConfig> {
    defaults::plugin(slots::AGENT)
}

// ANCHOR: train_config
/// The training loop's settings (`train:`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrainConfig {
    /// Environment steps in total, summed over the envs: a multiple of
    /// `envs`.
    pub steps: usize,
    /// Copies of the task stepped together, each with its own episode. Env
    /// `i` has the random streams a one-env run seeded `seed + i` would
    /// have; native envs step one after the other in the trainer, gymnasium
    /// envs in parallel in one worker process each. Every step, period and
    /// budget of `train` counts the steps of all envs.
    pub envs: usize,
    /// Steps of uniformly random actions before learning starts.
    pub warmup_steps: usize,
    /// Gradient updates per environment step once warm; a fraction makes
    /// one update every few steps. A vector step of `envs` steps is
    /// followed by `updates_per_step × envs` updates (rounded so that they
    /// add up over the run): 1 keeps one update per transition, as the
    /// paper does, at any number of envs.
    #[serde(serialize_with = "whole_numbers_as_integers")]
    pub updates_per_step: f64,
    /// Replay buffer capacity in transitions.
    pub replay_capacity: usize,
    /// Steps between evaluations (0: only the final one).
    pub eval_every: usize,
    /// Episodes per evaluation, of the deterministic policy and again of
    /// the stochastic one.
    pub eval_episodes: usize,
    /// Evaluation envs whose episodes play side by side, the policy acting
    /// for all of them in one forward pass: up to this many of an
    /// evaluation's episodes at once, and as many of the bias probe's
    /// rollouts (`probe_episodes`). 1 plays them one after another; more
    /// is much faster for native tasks (each a few kilobytes) and costs a
    /// worker process each for gymnasium ones. An episode plays the same
    /// either way: its start state and its stochastic policy's noise are
    /// its own (up to the last bits of a batched matmul).
    pub eval_envs: usize,
    /// Steps between rows of `metrics.csv`.
    pub log_every: usize,
    /// libtorch intra-op threads. 1 is the safe choice on a small machine:
    /// threads that contend with another run's for the cores slow a step
    /// down far more than they gain.
    pub threads: usize,
    /// Steps between checkpoints in `checkpoints/` (0: none during the run).
    /// A checkpoint is also written at the end and when the run is
    /// interrupted (Ctrl-C, SIGTERM).
    pub checkpoint_every: usize,
    /// How many of the newest checkpoints to keep; older ones are removed
    /// once a newer one is complete.
    pub checkpoint_keep: usize,
    /// Steps between videos of one deterministic evaluation episode, written
    /// to `videos/step-<k>.gif` in the run directory (0: none). The episode
    /// runs on an environment of its own, so training and its evaluations
    /// are unchanged.
    pub video_every: usize,
    /// The hidden layers' matmuls: `fp32`, or `bf16` (fast on CPUs with
    /// AMX; weights, optimiser, output layers and losses stay fp32). A run
    /// may resume in the other precision.
    pub precision: Precision,
    /// Where every log row goes: `csv` (`metrics.csv`, which resume,
    /// tables and plots read, so always), `tensorboard` (`tb/`) and
    /// `mlflow` (a tracking server, see `mlflow`).
    pub trackers: Vec<Tracker>,
    /// The MLflow server and how a run is named there, when `trackers`
    /// holds `mlflow`.
    pub mlflow: MlflowConfig,
}

/// Writes a whole number as an integer (`1`, not `1.0`), so that resolved
/// configs read as they were written.
fn whole_numbers_as_integers<S: serde::Serializer>(
    value: &f64,
    serializer: S,
) -> std::result::Result<S::Ok, S::Error> {
    if value.fract() == 0.0 && value.abs() < 9.0e15 {
        serializer.serialize_i64(*value as i64)
    } else {
        serializer.serialize_f64(*value)
    }
}

/// A destination of a run's log rows (`train.trackers`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Tracker {
    /// `metrics.csv`.
    Csv,
    /// TensorBoard event files under `tb/`.
    Tensorboard,
    /// An MLflow tracking server, through its REST API.
    Mlflow,
}

/// `train.mlflow`: where an MLflow-tracked run is logged. Empty strings
/// take the defaults.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MlflowConfig {
    /// The server, `http://host:port` (default: `$MLFLOW_TRACKING_URI`).
    pub tracking_uri: String,
    /// The experiment, created when missing (default: the grid's name for
    /// a grid's run, `aec` otherwise).
    pub experiment: String,
    /// The run's name (default: the grid's run id, or the run folder's
    /// name).
    pub run_name: String,
    /// Tags added to the run's own (`aec.run_dir`, and for a grid's run
    /// `aec.grid`, `aec.task`, `aec.algorithm`, `aec.variant`, `aec.seed`).
    pub tags: std::collections::BTreeMap<String, String>,
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            steps: 100_000,
            envs: 1,
            warmup_steps: 5_000,
            updates_per_step: 1.0,
            replay_capacity: 1_000_000,
            eval_every: 10_000,
            eval_episodes: 10,
            eval_envs: 1,
            log_every: 1_000,
            threads: 1,
            checkpoint_every: 50_000,
            checkpoint_keep: 2,
            video_every: 0,
            precision: Precision::Fp32,
            trackers: vec![Tracker::Csv, Tracker::Tensorboard],
            mlflow: MlflowConfig::default(),
        }
    }
}
// ANCHOR_END: train_config

impl TrainConfig {
    /// Checks value ranges under `path` (`train`).
    pub fn validate(&self, path: &str) -> Result<()> {
        check::at_least(path, "steps", self.steps, 1)?;
        check::at_least(path, "envs", self.envs, 1)?;
        if !self.steps.is_multiple_of(self.envs) {
            return Err(crate::Error::InvalidValue {
                key: check::join(path, "steps"),
                message: format!(
                    "is {}, not a multiple of `{}` ({}): every vector step adds {} steps; \
                     give {} or {}",
                    self.steps,
                    check::join(path, "envs"),
                    self.envs,
                    self.envs,
                    self.steps / self.envs * self.envs,
                    (self.steps / self.envs + 1) * self.envs
                ),
            });
        }
        check::positive(path, "updates_per_step", self.updates_per_step)?;
        check::at_least(path, "replay_capacity", self.replay_capacity, 1)?;
        check::at_least(path, "eval_episodes", self.eval_episodes, 1)?;
        check::at_least(path, "eval_envs", self.eval_envs, 1)?;
        check::at_least(path, "log_every", self.log_every, 1)?;
        check::at_least(path, "threads", self.threads, 1)?;
        check::at_least(path, "checkpoint_keep", self.checkpoint_keep, 1)?;
        self.validate_trackers(path)
    }

    fn validate_trackers(&self, path: &str) -> Result<()> {
        let invalid = |field: &str, message: String| crate::Error::InvalidValue {
            key: check::join(path, field),
            message,
        };
        if !self.trackers.contains(&Tracker::Csv) {
            return Err(invalid(
                "trackers",
                "must hold `csv`: metrics.csv is the run's own record, which resume, \
                 `aec table` and `aec plot` read; add `tensorboard` or `mlflow` beside it"
                    .into(),
            ));
        }
        for (i, tracker) in self.trackers.iter().enumerate() {
            if self.trackers[..i].contains(tracker) {
                return Err(invalid("trackers", format!("names {tracker:?} twice")));
            }
        }
        let uri = self.mlflow.tracking_uri.trim();
        if !uri.is_empty() && !uri.starts_with("http://") {
            return Err(invalid(
                "mlflow.tracking_uri",
                format!(
                    "is `{uri}`; the toolkit speaks plain HTTP to MLflow's REST API: give \
                     `http://host:port` (a server behind HTTPS through a local proxy)"
                ),
            ));
        }
        Ok(())
    }
}

impl RunConfig {
    /// Checks every value range, naming the full key of the first bad one.
    pub fn validate(&self) -> Result<()> {
        self.env.validate("env")?;
        self.agent.validate("agent")?;
        self.train.validate("train")
    }

    /// Values that are valid but probably not what was meant; `aec train`
    /// prints each as a warning before it starts.
    pub fn warnings(&self) -> Vec<String> {
        let mut found = self.train.warnings();
        if self.train.precision == Precision::Bf16 {
            found.extend(crate::precision::CpuBf16Support::this_machine().slow_bf16_warning());
        }
        found.extend(self.few_readings_for_k());
        found
    }

    /// AEC's controller of K acts on the probe's readings of the cost
    /// critics' bias, one per `probe_every` steps after the warm-up: with
    /// fewer than [`RunConfig::K_READINGS`] of them it can hardly move K
    /// (every preset gives at least that many). Read from the config's
    /// YAML, since the reducer is a plugin: an `aec` reducer without
    /// `k_fixed`, in the agent's `cost_critic`.
    fn few_readings_for_k(&self) -> Option<String> {
        let tree = serde_yaml_ng::to_value(self).ok()?;
        let cost = &tree["agent"]["cost_critic"];
        let reducer = &cost["reducer"];
        if reducer["type"].as_str() != Some("aec") || !reducer["k_fixed"].is_null() {
            return None;
        }
        let every = cost["probe_every"].as_u64().filter(|&e| e > 0)?;
        let after_warm_up = self.train.steps.saturating_sub(self.train.warmup_steps) as u64;
        let readings = after_warm_up / every;
        (readings < Self::K_READINGS).then(|| {
            format!(
                "`agent.cost_critic.probe_every` ({every}): AEC's controller of K gets {readings} \
                 reading(s) of the cost critics' bias after the warm-up (`train.steps` {} − \
                 `train.warmup_steps` {}), too few to move K (the presets give at least {}); \
                 lower probe_every or raise train.steps",
                self.train.steps,
                self.train.warmup_steps,
                Self::K_READINGS
            )
        })
    }

    /// The probe readings after warm-up below which a run is warned that
    /// its controller of K has too few to act on.
    pub const K_READINGS: u64 = 20;

    /// The resolved config as YAML, defaults filled in: enough to reproduce
    /// the run.
    pub fn to_yaml(&self) -> String {
        serde_yaml_ng::to_string(self).expect("run configs serialise to YAML")
    }
}

impl TrainConfig {
    /// What in these keys alone runs but is likely not meant.
    pub fn warnings(&self) -> Vec<String> {
        let mut found = Vec::new();
        if self.warmup_steps >= self.steps {
            found.push(format!(
                "`train.warmup_steps` ({}) >= `train.steps` ({}): every action is random and \
                 the agent is never updated",
                self.warmup_steps, self.steps
            ));
        }
        // A row of metrics.csv holds the mean of what was recorded since
        // the row before, evaluations included.
        if self.eval_every > 0 && self.eval_every < self.log_every {
            found.push(format!(
                "`train.eval_every` ({}) < `train.log_every` ({}): the evaluations between two \
                 rows of metrics.csv are averaged into one row, so curves and `--last-evals` \
                 see one point per row; set `train.log_every` to {} for a point per evaluation",
                self.eval_every, self.log_every, self.eval_every
            ));
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn train(yaml: &str) -> TrainConfig {
        serde_yaml_ng::from_str(yaml).unwrap()
    }

    #[test]
    fn no_envs_steps_that_do_not_divide_and_no_updates_are_refused_by_key() {
        let err = train("{envs: 0}")
            .validate("train")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("`train.envs`") && err.contains(">= 1"),
            "{err}"
        );
        let err = train("{envs: 4, steps: 1001}")
            .validate("train")
            .unwrap_err()
            .to_string();
        assert!(err.contains("`train.steps`"), "{err}");
        assert!(err.contains("`train.envs` (4)"), "{err}");
        assert!(err.contains("give 1000 or 1004"), "{err}");
        let err = train("{updates_per_step: 0}")
            .validate("train")
            .unwrap_err()
            .to_string();
        assert!(err.contains("`train.updates_per_step`"), "{err}");
        assert!(train("{envs: 4, steps: 1000, updates_per_step: 0.25}")
            .validate("train")
            .is_ok());
    }

    #[test]
    fn evaluations_more_often_than_rows_are_warned_of_as_averaged() {
        let warned = |yaml: &str| train(yaml).warnings().join("\n");
        let w = warned("{steps: 20480, warmup_steps: 0, eval_every: 1024, log_every: 4096}");
        assert!(
            w.contains("`train.eval_every` (1024) < `train.log_every` (4096)")
                && w.contains("set `train.log_every` to 1024"),
            "{w}"
        );
        // A row per evaluation, or evaluations rarer than rows: no warning.
        for yaml in [
            "{steps: 20480, warmup_steps: 0, eval_every: 1024, log_every: 1024}",
            "{steps: 20480, warmup_steps: 0, eval_every: 5000, log_every: 1000}",
            "{steps: 20480, warmup_steps: 0, eval_every: 0, log_every: 1000}",
        ] {
            assert_eq!(warned(yaml), "", "{yaml}");
        }
        assert!(warned("{steps: 100, warmup_steps: 100}").contains("never updated"));
    }
}
