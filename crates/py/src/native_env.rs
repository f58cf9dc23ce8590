//! A native task (`point_run`, `point_circle`, `point_goal`, or any env
//! block) stepped from Python: what `aec.envs.NativeEnv`, the gymnasium
//! env of the toolkit's tasks, wraps.

use aec_core::config::{load, Source};
use aec_core::{BuildContext, Env};
use pyo3::prelude::*;

use crate::errors::raise;

/// One env built from an `env:` block, in this process.
#[derive(Debug)]
#[pyclass(module = "aec._aec", unsendable)]
pub struct NativeEnv {
    env: Box<dyn Env>,
}

/// A Box space as `(low, high)`.
type Bounds = (Vec<f32>, Vec<f32>);
/// A step as Python sees it: `(obs, reward, cost, terminated, truncated)`.
type PyStep = (Vec<f32>, f64, f64, bool, bool);

#[pymethods]
impl NativeEnv {
    /// Builds the env of `env_yaml` (an `env:` block as YAML text), with the
    /// same checks and messages as a run's config.
    #[new]
    fn new(py: Python<'_>, env_yaml: &str) -> PyResult<Self> {
        let text = format!("env: {env_yaml}\n");
        let build = || -> aec_core::Result<Box<dyn Env>> {
            let config = load(
                Source::Text {
                    name: "the env block",
                    text: &text,
                },
                &[],
            )?;
            config.env.build(&BuildContext::new("env"))
        };
        match build() {
            Ok(env) => Ok(NativeEnv { env }),
            Err(e) => Err(raise(py, &anyhow::Error::from(e), None)),
        }
    }

    /// `(observation bounds, action bounds)`.
    fn spaces(&self) -> (Bounds, Bounds) {
        let (o, a) = (self.env.observation_space(), self.env.action_space());
        (
            (o.low.clone(), o.high.clone()),
            (a.low.clone(), a.high.clone()),
        )
    }

    /// The cost limit as `(limit, kind, gamma)`, if the task has one.
    fn cost_limit(&self) -> Option<(f64, String, Option<f64>)> {
        self.env.cost_limit().map(|l| {
            let kind = serde_json::to_value(l.kind).expect("kinds serialise");
            (
                l.limit,
                kind.as_str().unwrap_or_default().to_string(),
                l.discount(),
            )
        })
    }

    /// The time limit, if any.
    fn max_episode_steps(&self) -> Option<usize> {
        self.env.max_episode_steps()
    }

    /// Starts an episode (`Some(seed)` reseeds the env first).
    #[pyo3(signature = (seed=None))]
    fn reset(&mut self, py: Python<'_>, seed: Option<u64>) -> PyResult<Vec<f32>> {
        self.env
            .reset(seed)
            .map_err(|e| raise(py, &anyhow::Error::from(e), None))
    }

    /// One step: `(obs, reward, cost, terminated, truncated)`.
    fn step(
        &mut self,
        py: Python<'_>,
        action: Vec<f32>,
    ) -> PyResult<(Vec<f32>, f64, f64, bool, bool)> {
        let step = self
            .env
            .step(&action)
            .map_err(|e| raise(py, &anyhow::Error::from(e), None))?;
        Ok((
            step.obs,
            step.reward,
            step.cost,
            step.terminated,
            step.truncated,
        ))
    }

    /// A whole episode stepped in Rust from a reset with `seed`, with
    /// `actions` in turn (until the episode ends or they run out): the
    /// `(obs, reward, cost, terminated, truncated)` of every step, the
    /// reset's observation first (with zeros). What a Python loop over
    /// `step` is checked against.
    fn rollout(
        &mut self,
        py: Python<'_>,
        seed: u64,
        actions: Vec<Vec<f32>>,
    ) -> PyResult<Vec<PyStep>> {
        let fail = |e: aec_core::Error| raise(py, &anyhow::Error::from(e), None);
        let mut steps = vec![(
            self.env.reset(Some(seed)).map_err(fail)?,
            0.0,
            0.0,
            false,
            false,
        )];
        for action in &actions {
            let step = self.env.step(action).map_err(fail)?;
            let done = step.terminated || step.truncated;
            steps.push((
                step.obs,
                step.reward,
                step.cost,
                step.terminated,
                step.truncated,
            ));
            if done {
                break;
            }
        }
        Ok(steps)
    }
}
