//! Cost wrappers: what turns a simulated robot's step into a CMDP step.
//!
//! A cost wrapper reads a few quantities of each step (entries of the
//! environment's `info`, the robot's planar position) and gives the step's
//! cost, and may replace its reward (the Circle tasks do). It also carries
//! its task's usual limit, which the env's `cost` block overrides. It does not touch Python: the gymnasium bridge
//! fetches what [`CostWrapper::needs`] asks for, in the same call that steps
//! the environment.

use std::collections::BTreeMap;
use std::fmt::Debug;

use crate::env::CostLimit;
use crate::error::Result;
use crate::plugin::{BuildContext, PluginConfig};

/// The quantities a wrapper reads after every step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Needs {
    /// Scalar `info` entries; a missing key is an error naming it.
    pub info_keys: Vec<String>,
    /// `info` entries read when present (e.g. `y_velocity`, which only
    /// planar robots report).
    pub optional_info_keys: Vec<String>,
    /// The planar position `qpos[0:2]` of the robot's root, before and after
    /// the step, and the step's duration.
    pub position: bool,
}

/// What the bridge read for one step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Readings {
    /// The environment's own reward.
    pub reward: f64,
    /// The requested `info` entries that were present.
    pub info: BTreeMap<String, f64>,
    /// `qpos[0:2]` before and after the step, when requested.
    pub position_before: Option<[f64; 2]>,
    /// `qpos[0:2]` after the step.
    pub position_after: Option<[f64; 2]>,
    /// Seconds of simulated time per step (`env.unwrapped.dt`).
    pub dt: f64,
}

impl Readings {
    /// The `info` entry `key`; an error naming it when absent.
    pub fn info(&self, key: &str) -> Result<f64> {
        self.info.get(key).copied().ok_or_else(|| {
            crate::Error::Env(format!(
                "the environment's info has no `{key}` (it has: {})",
                self.info.keys().cloned().collect::<Vec<_>>().join(", ")
            ))
        })
    }
}

/// The reward and cost a wrapper gives a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shaped {
    /// The reward the wrapper gives.
    pub reward: f64,
    /// The cost the wrapper gives.
    pub cost: f64,
}

/// Turns a robot's step into a CMDP step.
// ANCHOR: trait
pub trait CostWrapper: Send + Debug {
    /// What to read after each step.
    fn needs(&self) -> Needs;

    /// The step's reward and cost from what was read.
    fn apply(&mut self, readings: &Readings) -> Result<Shaped>;

    /// The task's usual cost limit, used when the env's `cost` block does
    /// not state one; `None` for a task without a cost.
    fn default_limit(&self) -> Option<CostLimit>;

    /// Where to put the robot's root at the start of an episode, if the
    /// task has a start of its own (Circle starts on the circle). `draw` is
    /// uniform in [0, 1), from the episode's seeded generator.
    fn start_position(&self, _draw: f64) -> Option<[f64; 2]> {
        None
    }
}
// ANCHOR_END: trait

/// Config of a [`CostWrapper`]: the `wrapper:` block of a `gymnasium` env.
#[typetag::serde(tag = "type")]
pub trait CostWrapperConfig: PluginConfig {
    /// Builds the wrapper.
    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn CostWrapper>>;
}

crate::plugin::role_config!(CostWrapperConfig, CostWrapper, () -> dyn CostWrapper);
