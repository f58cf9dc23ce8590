//! What the bridge adds to a gymnasium step: the same number of random steps
//! of one task, timed in a plain Python loop (in the embedded interpreter),
//! through [`GymEnv`] in that interpreter, and through [`GymEnv`] in a
//! worker process.

use std::time::Instant;

use aec_core::{CostWrapperConfig, Env, Result};
use pyo3::prelude::*;
use rand::{Rng as _, SeedableRng};

use crate::bridge::{CostSource, GymEnv, MakeSpec, Process};
use crate::python::{env_error, shim};

/// Seconds for `steps` steps, each way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overhead {
    /// Stepping in Python alone.
    pub python_s: f64,
    /// Stepping through the bridge in this process.
    pub in_process_s: f64,
    /// Stepping through the bridge in a worker process.
    pub worker_s: f64,
}

impl Overhead {
    /// In-process bridge time over Python time: 1.15 means 15% slower.
    pub fn in_process_ratio(&self) -> f64 {
        self.in_process_s / self.python_s
    }

    /// Worker time over in-process bridge time.
    pub fn worker_ratio(&self) -> f64 {
        self.worker_s / self.in_process_s
    }
}

/// Seconds for `steps` random steps of `env` from Rust, resetting at
/// episode ends.
fn time_steps(env: &mut GymEnv, steps: usize) -> Result<f64> {
    let space = env.action_space().clone();
    let mut rng = aec_core::rng::Rng::seed_from_u64(0);
    let actions: Vec<Vec<f32>> = (0..steps).map(|_| space.sample(&mut rng)).collect();
    env.reset(Some(rng.random()))?;
    let started = Instant::now();
    for action in &actions {
        let step = env.step(action)?;
        if step.terminated || step.truncated {
            env.reset(None)?;
        }
    }
    Ok(started.elapsed().as_secs_f64())
}

/// Times `steps` random steps of gymnasium's `id` (with `cost`) in Python,
/// through the bridge in this process and through a worker.
pub fn measure(id: &str, cost: &dyn CostWrapperConfig, steps: usize) -> Result<Overhead> {
    let spec = MakeSpec {
        kind: "gymnasium",
        id: id.to_string(),
        kwargs_json: "{}".into(),
        max_episode_steps: None,
        imports: Vec::new(),
        render: false,
        factory: None,
    };
    let wrapper = || -> Result<CostSource> {
        Ok(CostSource::Wrapper(
            cost.build(&aec_core::BuildContext::new("env.wrapper"))?,
        ))
    };
    let mut in_process = GymEnv::make(&spec, wrapper()?, Process::InProcess)?;
    let python_s = crate::python::exclusive(|py| -> Result<f64> {
        let env = in_process.py_env().expect("made in this process");
        shim(py)?
            .call_method1("raw_step_loop", (env.bind(py), steps, 0u64))
            .and_then(|v| v.extract())
            .map_err(|e| env_error(py, "the Python step loop", &e))
    })?;
    let in_process_s = time_steps(&mut in_process, steps)?;
    let process = Process::Worker {
        interpreter: crate::worker::interpreter(None)?,
        restart_on_crash: 0,
    };
    let mut worker = GymEnv::make(&spec, wrapper()?, process)?;
    let worker_s = time_steps(&mut worker, steps)?;
    Ok(Overhead {
        python_s,
        in_process_s,
        worker_s,
    })
}
